//! What one cycle's perception gives, in the car frame: the sensed points
//! near enough to matter and the remembered ones behind the car, the two
//! antennae's readings and the tentacle predictions.

use alloc::vec::Vec;

use crate::action::Perception;
use crate::antenna::AntennaReading;
use crate::geom::{Point, Pose};
use crate::maxrange::Scan;
use crate::tentacle::{TentaclePrediction, TentacleSet};

use super::{ArcBug, INNER, OUTER};

/// What one cycle's perception gives, in the car frame.
pub(super) struct View<'a> {
    pub(super) pose: Pose,
    pub(super) goal: Point,
    /// Sensed and remembered points near enough to matter, car frame.
    pub(super) local: Vec<Point>,
    /// Remembered points only, car frame.
    pub(super) remembered: Vec<Point>,
    pub(super) inner: AntennaReading,
    pub(super) outer: AntennaReading,
    pub(super) predictions: &'a [TentaclePrediction],
    pub(super) set: &'a TentacleSet,
    /// This cycle's scan, if any.
    pub(super) scan: Option<&'a Scan>,
}

impl ArcBug {
    /// Keeps the sensed points near the car, which it will not see again
    /// once they are beside or behind it.
    pub(super) fn remember(&mut self, pose: &Pose, points: &[Point]) {
        self.memory.remember(pose.position(), self.sizes.memory_radius, points);
    }

    /// The view of perception `p`.
    pub(super) fn view<'a>(&self, p: &Perception<'a>) -> View<'a> {
        let points: &[Point] = p.scan.map_or(&[], |s| &s.points);
        let reach = self.sizes.reach;
        // Remembered points the sensor can still see are in the scan.
        let remembered: Vec<Point> = self
            .memory
            .points()
            .map(|q| p.pose.to_local(q))
            .filter(|q| q.x < 0.0)
            .collect();
        let mut local: Vec<Point> = points
            .iter()
            .map(|&q| p.pose.to_local(q))
            .filter(|q| q.x * q.x + q.y * q.y <= reach * reach)
            .collect();
        local.extend_from_slice(&remembered);
        let reading = |i: usize| p.antennae.get(i).copied().unwrap_or(AntennaReading::CLEAR);
        View {
            pose: p.pose,
            goal: p.goal,
            local,
            remembered,
            inner: reading(INNER),
            outer: reading(OUTER),
            predictions: p.tentacles,
            set: p.tentacle_set,
            scan: p.scan,
        }
    }
}
