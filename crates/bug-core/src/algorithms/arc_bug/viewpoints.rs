//! The scans the car has looked from, kept while near it, so that backing
//! up goes only where the car has seen free space.

use alloc::vec::Vec;

use crate::geom::{Point, Pose, distance, vector_heading, wrap_angle};
use crate::maxrange::Scan;

use super::{ArcBug, SEEN_MARGIN, TRAIL_CAP, TRAIL_SPACING, VIEWPOINT_CAP, VIEWPOINT_SPACING, VIEWPOINT_TURN};

/// One scan kept for [`ArcBug::seen`]: where it was taken from and how far
/// each ray went, so the space each ray crossed is known to be free.
#[derive(Debug, Clone)]
pub(super) struct Viewpoint {
    pub(super) pose: Pose,
    pub(super) angle_min: f64,
    pub(super) angle_increment: f64,
    pub(super) ranges: Vec<f32>,
}

impl Viewpoint {
    /// Whether the world point `q` lies on a ray of this scan short of
    /// where the ray stopped (by [`SEEN_MARGIN`]), on both rays around its
    /// bearing.
    pub(super) fn sees(&self, q: Point) -> bool {
        let d = q - self.pose.position();
        let r = libm::sqrt(d.x * d.x + d.y * d.y);
        if self.angle_increment.is_nan() || self.angle_increment <= 0.0 {
            return false;
        }
        let at = (wrap_angle(vector_heading(d) - self.pose.theta) - self.angle_min) / self.angle_increment;
        if at < 0.0 {
            return false;
        }
        let (i, j) = (libm::floor(at) as usize, libm::ceil(at) as usize);
        match (self.ranges.get(i), self.ranges.get(j)) {
            (Some(&a), Some(&b)) => r + SEEN_MARGIN < f64::from(a.min(b)),
            _ => false,
        }
    }
}

impl ArcBug {
    /// Keeps `scan` as a viewpoint unless one from a like pose is kept;
    /// drops those too far to see the body near the car.
    pub(super) fn look_from(&mut self, scan: &Scan) {
        let pose = scan.pose;
        let far = self.sizes.sensor_range + self.sizes.plan.half_diagonal() + self.sizes.slack;
        self.viewpoints
            .retain(|vp| distance(vp.pose.position(), pose.position()) <= far);
        let alike = self.viewpoints.iter().any(|vp| {
            distance(vp.pose.position(), pose.position()) < VIEWPOINT_SPACING
                && libm::fabs(wrap_angle(vp.pose.theta - pose.theta)) < VIEWPOINT_TURN
        });
        if !alike {
            self.viewpoints.push(Viewpoint {
                pose,
                angle_min: scan.angle_min,
                angle_increment: scan.angle_increment,
                ranges: scan.ranges.iter().map(|&r| r as f32).collect(),
            });
        }
        if self.viewpoints.len() > VIEWPOINT_CAP {
            let excess = self.viewpoints.len() - VIEWPOINT_CAP;
            self.viewpoints.drain(..excess);
        }
    }

    /// Keeps `pose` on the trail unless a kept pose is near; drops those
    /// too far to matter for backing up.
    pub(super) fn walk(&mut self, pose: &Pose) {
        let far = self.sizes.sensor_range + self.sizes.plan.half_diagonal() + self.sizes.slack;
        let first = self.trail.is_empty();
        self.trail.retain(|t| distance(t.position(), pose.position()) <= far);
        if first
            || self
                .trail
                .iter()
                .all(|t| distance(t.position(), pose.position()) >= TRAIL_SPACING)
        {
            self.trail.push(*pose);
        }
        if self.trail.len() > TRAIL_CAP {
            let excess = self.trail.len() - TRAIL_CAP;
            self.trail.drain(..excess);
        }
    }
}
