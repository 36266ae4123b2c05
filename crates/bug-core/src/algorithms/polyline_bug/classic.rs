//! The follower's side of the classic rules (`algorithms::classic`): the
//! leave test measured on this cycle's view, Bug1's end of the
//! circumnavigation and the turn round at a remembered point.

use core::f64::consts::PI;

use crate::action::Mode;
use crate::algorithms::classic::{Rule, closest_along};
use crate::algorithms::{Circuit, LeaveView};
use crate::drive::Motion;
use crate::geom::{Pose, distance};

use super::{PolylineBug, State, View};

impl PolylineBug {
    /// The classic rule's leave test at X: the way toward T measured as
    /// polyline Bug measures it (pass and go toward T while T lies in the
    /// leave cone), then the rule, then the align-turn the leave needs.
    /// The rule records X afterwards (closest point, Q).
    pub(super) fn classic_leave(&mut self, v: &View, c: &Circuit) -> bool {
        let in_view = v.toward_in_view();
        // TangentBug leaves for its aim, in view or not: its first step
        // there is always checked.
        let tangent = matches!(self.rule, Rule::TangentBug(_));
        let (sight, reach) = if in_view {
            (v.pass(self), v.go(self))
        } else {
            (0.0, 0.0)
        };
        let view = LeaveView {
            position: v.pose.position(),
            goal: v.goal,
            goal_distance: v.d_goal,
            path: v.d_goal,
            sight,
            reach,
            hit_distance: c.hit_distance,
            last_leave_distance: self.last_leave_distance,
        };
        // A car beside a wall often cannot turn on the spot toward T; it
        // may still leave if it can step ahead: `align` then steers out,
        // turning where it can and stepping where it cannot.
        let leaves = self.rule.leaves(&view, in_view, v.tangent_reach)
            && (self.can_rotate(&v.pose, v.aim_error) || self.depart_step(v).is_some())
            && (!in_view && !tangent || self.first_step_toward_goal(v) && !self.near_failed_leave(v));
        self.rule.observe(&view);
        leaves
    }

    /// Bug1 back at H: the circumnavigation is over; head back to the
    /// closest point the shorter way round (turning round if that is the
    /// way the car came). A later return to H changes nothing.
    pub(super) fn circumnavigated(&mut self, v: &View, c: Circuit) -> State {
        let Rule::Bug1(bug1) = &mut self.rule else {
            return self.state;
        };
        if bug1.lapped {
            return self.state;
        }
        bug1.lapped = true;
        let back = closest_along(&self.lap, v.goal).is_some_and(|(_, to, all)| to > all / 2.0);
        if back {
            return self.turn_round_here(v, c);
        }
        self.state
    }

    /// A step ahead along the heading that the following would allow: how
    /// a classic rule's leave steers out where it cannot turn.
    pub(super) fn depart_step(&self, v: &View) -> Option<(Motion, Mode)> {
        self.walk_length(v, self.step)
            .and_then(|d| self.straight(&v.pose, d, Mode::Straight))
    }

    /// Whether the guard lets go-to-goal take its first step toward T from
    /// X once aligned. A rule that read the way toward T free from the scan
    /// (DistBug, Bug0, Alg2) must not leave where that step is refused: the
    /// leave would be a hit at once, at the same place, and again
    /// (cluttered map: 1 150 hits and leaves at one point).
    fn first_step_toward_goal(&self, v: &View) -> bool {
        let aligned = Pose::new(v.pose.x, v.pose.y, v.pose.theta + v.aim_error);
        self.straight(&aligned, v.d_aim.min(self.step), Mode::GoToGoal)
            .is_some()
    }

    /// Whether X lies within the lap radius of a leave point where
    /// go-to-goal hit at once: the scan read the way toward T free there
    /// and the drive found it was not (what it read changed as the car
    /// turned), so leaving there again would repeat it.
    fn near_failed_leave(&self, v: &View) -> bool {
        self.failed_leave
            .is_some_and(|f| distance(f, v.pose.position()) <= self.lap_radius)
    }

    /// Follows the other way from here (keeping H), starting a new lap.
    pub(super) fn turn_round_here(&mut self, v: &View, c: Circuit) -> State {
        let mut round = c;
        round.turn_round();
        self.circuit = Some(round);
        self.lap.clear();
        self.lap.push(v.pose.position());
        // The car heads along the boundary with it on the old side: where
        // the guard lets it, it turns round (half a turn at least) before
        // it walks, else it would walk on with the boundary on the wrong
        // side and approach-turn toward open space. Where it cannot turn
        // (a large car beside a wall) it walks on as it did before.
        let turned = if self.can_rotate(&v.pose, round.avoid_side().sign() * PI) {
            -PI
        } else {
            0.0
        };
        State::AvoidTurn { turned }
    }
}
