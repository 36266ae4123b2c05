//! Decision block (行动决策): the [`Algorithm`] trait every Bug algorithm
//! implements, and the values it takes and gives.
//!
//! Entry points: [`Algorithm`], [`Perception`], [`Needs`], [`Decision`],
//! [`Mode`], [`Event`], [`Outcome`]. An algorithm is an explicit state
//! machine with a pure `decide`: the same perceptions in the same order give
//! the same decisions, on every target.

use alloc::boxed::Box;
use alloc::vec::Vec;

use crate::antenna::{Antenna, AntennaReading};
use crate::drive::Motion;
use crate::geom::{Point, Pose};
use crate::maxrange::Scan;
use crate::params::Params;
use crate::tentacle::{TentaclePrediction, TentacleSet};

/// What the algorithm is doing this cycle (trace `mode` column).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
#[non_exhaustive]
pub enum Mode {
    /// Rotating on the spot toward the goal (align-turn).
    Align,
    /// Driving toward the goal (go to goal).
    GoToGoal,
    /// Boundary following: turning away from the obstacle (avoid-turn).
    AvoidTurn,
    /// Boundary following: straight segment away from the obstacle.
    Straight,
    /// Boundary following: turning back toward the obstacle (approach-turn).
    ApproachTurn,
    /// Not moving (finished).
    Stopped,
}

impl Mode {
    /// The snake_case name used in traces and reports.
    pub fn name(self) -> &'static str {
        match self {
            Mode::Align => "align",
            Mode::GoToGoal => "go_to_goal",
            Mode::AvoidTurn => "avoid_turn",
            Mode::Straight => "straight",
            Mode::ApproachTurn => "approach_turn",
            Mode::Stopped => "stopped",
        }
    }

    /// Parses a name written by [`Mode::name`].
    pub fn from_name(name: &str) -> Option<Mode> {
        [
            Mode::Align,
            Mode::GoToGoal,
            Mode::AvoidTurn,
            Mode::Straight,
            Mode::ApproachTurn,
            Mode::Stopped,
        ]
        .into_iter()
        .find(|m| m.name() == name)
    }
}

/// How a run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
#[non_exhaustive]
pub enum Outcome {
    /// The reference point reached the goal within tolerance.
    Goal,
    /// The body overlapped an obstacle (the collision flag).
    Collision,
    /// The step limit was reached.
    StepLimit,
    /// No progress: the pose stopped changing.
    Stuck,
    /// The algorithm proved the goal cannot be reached.
    Unreachable,
}

impl Outcome {
    /// The snake_case name used in reports.
    pub fn name(self) -> &'static str {
        match self {
            Outcome::Goal => "goal",
            Outcome::Collision => "collision",
            Outcome::StepLimit => "step_limit",
            Outcome::Stuck => "stuck",
            Outcome::Unreachable => "unreachable",
        }
    }
}

/// A notable point of the run.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum Event {
    /// Hit point H (相遇点): boundary following starts here.
    Hit(Point),
    /// Leave point L (离开点): boundary following ends here.
    Leave(Point),
}

/// Which perception the next `decide` needs, so the loop skips the rest.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Needs {
    /// A sensor scan.
    pub scan: bool,
    /// Antenna readings (implies a scan).
    pub antennae: bool,
    /// Tentacle predictions (implies a scan).
    pub tentacles: bool,
}

impl Needs {
    /// Everything.
    pub const ALL: Needs = Needs {
        scan: true,
        antennae: true,
        tentacles: true,
    };
    /// Nothing.
    pub const NONE: Needs = Needs {
        scan: false,
        antennae: false,
        tentacles: false,
    };
}

/// Everything the decision block sees in one cycle.
#[derive(Debug, Clone, Copy)]
pub struct Perception<'a> {
    /// Current pose X.
    pub pose: Pose,
    /// Goal T.
    pub goal: Point,
    /// Cycle number, from 0.
    pub step: u64,
    /// This cycle's scan, when asked for.
    pub scan: Option<&'a Scan>,
    /// One reading per antenna of [`Algorithm::antennae`], when asked for.
    pub antennae: &'a [AntennaReading],
    /// One prediction per tentacle of the set, when asked for.
    pub tentacles: &'a [TentaclePrediction],
    /// The tentacle set the predictions refer to.
    pub tentacle_set: &'a TentacleSet,
    /// Run parameters.
    pub params: &'a Params,
}

/// What the decision block outputs for one cycle.
#[derive(Debug, Clone, PartialEq)]
pub struct Decision {
    /// Motion for the drive block.
    pub motion: Motion,
    /// Mode this cycle.
    pub mode: Mode,
    /// Hit and leave points reached this cycle.
    pub events: Vec<Event>,
    /// Ends the run when set (e.g. `Unreachable`).
    pub finish: Option<Outcome>,
    /// Index of the tentacle being driven, for drawing it live.
    pub tentacle: Option<usize>,
}

impl Decision {
    /// A decision with no events, no finish and no tentacle.
    pub fn new(motion: Motion, mode: Mode) -> Self {
        Self {
            motion,
            mode,
            events: Vec::new(),
            finish: None,
            tentacle: None,
        }
    }

    /// A decision that ends the run.
    pub fn finish(outcome: Outcome) -> Self {
        Self {
            finish: Some(outcome),
            ..Self::new(Motion::Stop, Mode::Stopped)
        }
    }
}

/// Cloning a boxed algorithm, implemented for every `Algorithm + Clone`, so
/// a whole [`crate::sim::Simulation`] can be snapshotted (GUI step-back,
/// benchmarks).
pub trait AlgorithmClone {
    /// A boxed copy of this algorithm in its current state.
    fn clone_box(&self) -> Box<dyn Algorithm>;
}

impl<T: Algorithm + Clone + 'static> AlgorithmClone for T {
    fn clone_box(&self) -> Box<dyn Algorithm> {
        Box::new(self.clone())
    }
}

impl Clone for Box<dyn Algorithm> {
    fn clone(&self) -> Self {
        self.clone_box()
    }
}

/// A Bug-family algorithm: a state machine fed one perception per cycle.
/// Implementors derive `Clone` (see [`AlgorithmClone`]).
pub trait Algorithm: AlgorithmClone + core::fmt::Debug + Send {
    /// The CLI name (`polyline-bug`, ...).
    fn name(&self) -> &'static str;
    /// The antennae whose readings `decide` receives, in order.
    fn antennae(&self) -> &[Antenna];
    /// The antenna (index into [`Algorithm::antennae`]) whose clearing the
    /// tentacle prediction measures, if the algorithm uses tentacles.
    fn tentacle_antenna(&self) -> Option<usize> {
        None
    }
    /// Clearance the tentacle prediction keeps: the body is grown by this
    /// much on every side before it is tested against sensed points, so a
    /// tentacle predicted free passes every sensed point at least this far
    /// from the real body. Non-positive or NaN means none.
    fn tentacle_margin(&self) -> f64 {
        0.0
    }
    /// Which perception the next cycle needs.
    fn needs(&self) -> Needs;
    /// Decides this cycle's motion.
    fn decide(&mut self, perception: &Perception<'_>) -> Decision;
}
