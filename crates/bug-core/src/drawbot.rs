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
use crate::geom::{Point, Pose};
use crate::tentacle::TentacleSet;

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
    /// The tentacle being driven (world points from the car forward).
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
        .and_then(|(set, i)| set.tentacles.get(i).map(|t| t.world_points(&input.pose)));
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
