//! Go to goal: rotate on the spot until aligned with T, then drive straight
//! to it. No obstacle avoidance; it exercises the loop and is the first phase
//! of both Bug algorithms.

use crate::action::{Algorithm, Decision, Mode, Needs, Perception};
use crate::antenna::Antenna;
use crate::drive::Motion;
use crate::geom::{Vector, distance, vector_heading, wrap_angle};
use crate::params::Params;

/// Heading error below which the car counts as aligned with the goal.
pub(crate) const ALIGN_TOLERANCE: f64 = 1e-9;

/// The go-to-goal algorithm.
#[derive(Debug, Clone)]
pub struct GoToGoal {
    max_turn: f64,
}

impl GoToGoal {
    /// A go-to-goal driver for `params`.
    pub fn new(params: &Params) -> Self {
        Self {
            max_turn: params.turn_per_step(),
        }
    }
}

impl Algorithm for GoToGoal {
    fn name(&self) -> &'static str {
        "go-to-goal"
    }

    fn antennae(&self) -> &[Antenna] {
        &[]
    }

    fn needs(&self) -> Needs {
        Needs::NONE
    }

    fn decide(&mut self, p: &Perception<'_>) -> Decision {
        let to_goal: Vector = p.goal - p.pose.position();
        let error = wrap_angle(vector_heading(to_goal) - p.pose.theta);
        if libm::fabs(error) > ALIGN_TOLERANCE {
            let angle = error.clamp(-self.max_turn, self.max_turn);
            return Decision::new(Motion::Turn { angle }, Mode::Align);
        }
        let d = distance(p.pose.position(), p.goal);
        Decision::new(Motion::Straight { distance: d }, Mode::GoToGoal)
    }
}
