//! Drawing block (绘图): the state of one cycle as a [`Frame`] of plain data
//! — body, antennae, the tentacle about to be driven, trail and markers.
//!
//! Entry points: [`Frame`], [`DrawInput`], [`draw`]. No pixels here: the
//! renderers in bug-cli (SVG/PNG/GIF) and bug-web (egui) draw a `Frame`.

use alloc::string::String;
use alloc::vec::Vec;

use crate::action::{Mode, Outcome};
use crate::antenna::{Antenna, AntennaReading};
use crate::collision::{Body, body_polygon};
use crate::drive::Motion;
use crate::geom::{Point, Pose};
use crate::tentacle::{Tentacle, TentacleSet};

/// Samples of the drawn arc, at most this far apart (map units).
const ARC_SPACING: f64 = 2.0;

/// The arc `motion` drives from `pose`, `length` of path (backwards when
/// the motion reverses), as world points from the car; `None` for a motion
/// that is no arc or a length that is not positive.
pub fn planned_arc(pose: &Pose, motion: Motion, length: f64) -> Option<Vec<Point>> {
    let Motion::Arc { side, radius, distance } = motion else {
        return None;
    };
    if !(length > 0.0 && length.is_finite() && radius.is_finite()) {
        return None;
    }
    let n = libm::ceil(length / ARC_SPACING).max(1.0) as usize;
    let sign = if distance < 0.0 { -1.0 } else { 1.0 };
    let points = (0..=n)
        .map(|k| {
            let s = sign * length * k as f64 / n as f64;
            pose.to_world(Tentacle::pose_at(side, radius, s).position())
        })
        .collect();
    Some(points)
}

/// One antenna's outline in the world, and whether it touches an obstacle.
#[derive(Debug, Clone, PartialEq)]
pub struct AntennaOutline {
    /// The antenna's name.
    pub name: String,
    /// Closed polygon in the world frame.
    pub polygon: Vec<Point>,
    /// Its hit flag this cycle.
    pub hit: bool,
}

/// Everything a renderer needs to draw one moment of a run.
#[derive(Debug, Clone, PartialEq)]
pub struct Frame {
    /// Cycle number.
    pub step: u64,
    /// Current pose.
    pub pose: Pose,
    /// Mode this cycle.
    pub mode: Mode,
    /// Body corners, counter-clockwise from front-left.
    pub body: [Point; 4],
    /// Antenna outlines.
    pub antennae: Vec<AntennaOutline>,
    /// The path about to be driven, in world points from the car: the
    /// chosen tentacle, or else, when this cycle's motion is an arc (a
    /// pursuit arc, a reversing arc), that arc for the tentacle length —
    /// backwards from the car when it reverses ([`planned_arc`]).
    pub tentacle: Option<Vec<Point>>,
    /// Sensed obstacle points of the last scan.
    pub scan_points: Vec<Point>,
    /// Reference-point trail so far.
    pub trail: Vec<Point>,
    /// Start S.
    pub start: Pose,
    /// Goal T.
    pub goal: Point,
    /// Hit points H.
    pub hits: Vec<Point>,
    /// Leave points L.
    pub leaves: Vec<Point>,
    /// Where the body collided, if it did.
    pub collision: Option<Point>,
    /// How the run ended, once it has.
    pub outcome: Option<Outcome>,
}

/// The drawing block's inputs.
#[derive(Debug, Clone, Copy)]
pub struct DrawInput<'a> {
    /// Cycle number.
    pub step: u64,
    /// Current pose.
    pub pose: Pose,
    /// Mode this cycle.
    pub mode: Mode,
    /// The body.
    pub body: &'a Body,
    /// Antennae and their latest readings (readings may be empty).
    pub antennae: &'a [Antenna],
    /// Latest readings, parallel to `antennae`.
    pub readings: &'a [AntennaReading],
    /// The tentacle set and the chosen tentacle's index.
    pub tentacle: Option<(&'a TentacleSet, usize)>,
    /// This cycle's motion and how far ahead to draw it (the tentacle
    /// length), shown when no tentacle is chosen and it is an arc.
    pub motion: Option<(Motion, f64)>,
    /// Sensed points of the last scan.
    pub scan_points: &'a [Point],
    /// Trail so far.
    pub trail: &'a [Point],
    /// Start S.
    pub start: Pose,
    /// Goal T.
    pub goal: Point,
    /// Hit points.
    pub hits: &'a [Point],
    /// Leave points.
    pub leaves: &'a [Point],
    /// Collision point.
    pub collision: Option<Point>,
    /// Outcome, once ended.
    pub outcome: Option<Outcome>,
}

/// Builds the frame for one cycle.
pub fn draw(input: &DrawInput<'_>) -> Frame {
    let antennae = input
        .antennae
        .iter()
        .enumerate()
        .map(|(i, a)| AntennaOutline {
            name: String::from(a.name),
            polygon: a
                .shape
                .outline_local()
                .into_iter()
                .map(|p| input.pose.to_world(p))
                .collect(),
            hit: input.readings.get(i).is_some_and(|r| r.hit),
        })
        .collect();
    let tentacle = input
        .tentacle
        .and_then(|(set, i)| set.tentacles.get(i).map(|t| t.world_points(&input.pose)))
        .or_else(|| input.motion.and_then(|(m, length)| planned_arc(&input.pose, m, length)));
    Frame {
        step: input.step,
        pose: input.pose,
        mode: input.mode,
        body: body_polygon(&input.pose, input.body),
        antennae,
        tentacle,
        scan_points: input.scan_points.to_vec(),
        trail: input.trail.to_vec(),
        start: input.start,
        goal: input.goal,
        hits: input.hits.to_vec(),
        leaves: input.leaves.to_vec(),
        collision: input.collision,
        outcome: input.outcome,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::Side;

    #[test]
    fn a_reversing_arc_is_drawn_behind_the_car_on_its_circle() {
        let pose = Pose::new(10.0, 20.0, 0.0);
        let back = Motion::Arc {
            side: Side::Left,
            radius: 60.0,
            distance: -0.5,
        };
        let points = planned_arc(&pose, back, 30.0).expect("an arc");
        assert_eq!(points[0], Point::new(10.0, 20.0), "from the reference point");
        for p in &points[1..] {
            assert!(p.x < 10.0, "behind the car: {p:?}");
            // On the circle of radius 60 round the centre (10, 80), left of the car.
            let r = libm::hypot(p.x - 10.0, p.y - 80.0);
            assert!((r - 60.0).abs() < 1e-9, "{r}");
        }
        let end = points[points.len() - 1];
        let chord = libm::hypot(end.x - 10.0, end.y - 20.0);
        assert!(
            (chord - 2.0 * 60.0 * libm::sin(30.0 / 120.0)).abs() < 1e-9,
            "30 of path: {chord}"
        );
    }

    #[test]
    fn only_arcs_are_drawn() {
        let pose = Pose::new(0.0, 0.0, 0.0);
        assert!(planned_arc(&pose, Motion::Straight { distance: 1.0 }, 30.0).is_none());
        assert!(planned_arc(&pose, Motion::Turn { angle: 0.1 }, 30.0).is_none());
        let arc = Motion::Arc {
            side: Side::Right,
            radius: 90.0,
            distance: 1.0,
        };
        assert!(planned_arc(&pose, arc, 0.0).is_none(), "no length, nothing to draw");
        let ahead = planned_arc(&pose, arc, 30.0).expect("an arc");
        assert!(ahead[1..].iter().all(|p| p.x > 0.0 && p.y < 0.0), "ahead, to the right");
    }
}
