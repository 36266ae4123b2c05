//! One function per [`State`]: go to goal, avoid-turn, straight leg,
//! approach-turn, with the hit, leave and lap bookkeeping they share.

use alloc::vec::Vec;
use core::f64::consts::PI;

use crate::action::{Event, Mode, Outcome};
use crate::drive::Motion;
use crate::geom::{Point, Pose, distance, wrap_angle};

use super::{ArcBug, Choice, Flow, State, View};
use crate::algorithms::LeaveView;
use crate::algorithms::{Circuit, Transition};

impl ArcBug {
    /// g(m): the straight leg's length (module documentation).
    pub(super) fn straight_leg(&self, local: &[Point]) -> State {
        let m = local
            .iter()
            .map(|&p| self.sizes.real.distance_local(p))
            .fold(f64::INFINITY, f64::min);
        let factor = (2.0 - m / self.sizes.side_reach).clamp(0.5, 2.0);
        State::Straight {
            travelled: 0.0,
            target: self.sizes.straight_distance * factor,
        }
    }

    /// Starts a boundary following at X: hit point H and the obstacle side.
    /// A hit no closer to T than the H of the circuit last left resumes that
    /// circuit instead (same H, its turning kept), so leaving and hitting
    /// again without progress cannot go on for ever. The resumed circuit
    /// must go away from H again before coming back closes its lap: a
    /// pursuit arc that swung back to near H is no lap round anything
    /// (den312d #44 ended `unreachable` so, with T reachable).
    pub(super) fn hit(&mut self, v: &View<'_>, events: &mut Vec<Event>) {
        let x = v.pose.position();
        let d = distance(x, v.goal);
        let follow = self.follow_side(v, None);
        match self.left.take() {
            Some(c) if d >= c.hit_distance - self.sizes.leave_margin => {
                self.circuit = Some(Circuit {
                    obstacle: follow,
                    went_away: false,
                    ..c
                });
            }
            _ => {
                self.circuit = Some(Circuit::new(x, v.goal, follow));
                self.backed = 0.0;
                events.push(Event::Hit(x));
            }
        }
    }

    /// Enters an avoid-turn away from the obstacle now in the way. By
    /// default the side is judged anew whenever an antenna touches (\[0128\]
    /// judges it at each avoid-turn): an obstacle seen farther ahead is
    /// part of the one being followed. With `arc_side_fixed` the side
    /// judged at H is kept until L.
    pub(super) fn avoid_again(&mut self, v: &View<'_>) -> Flow {
        let current = self.circuit.map(|c| c.obstacle);
        let touched = (v.outer.hit || v.inner.hit) && !(self.sizes.side_fixed && current.is_some());
        let follow = if touched {
            Some(self.follow_side(v, current))
        } else {
            current
        };
        if let (Some(c), Some(f)) = (self.circuit.as_mut(), follow) {
            c.obstacle = f;
        }
        Transition::Enter(State::AvoidTurn)
    }

    /// The leave condition (module documentation).
    pub(super) fn leave_holds(&self, v: &View<'_>) -> bool {
        let Some(c) = self.circuit else {
            return false;
        };
        let s = &self.sizes;
        let d = distance(v.pose.position(), v.goal);
        let (motion, path) = self.pursuit(&v.pose, v.goal);
        if !path.is_finite() {
            // No direct arc (T behind or inside the turning circle): no
            // leave. Leaving for a manoeuvre toward a T behind sent the car
            // wandering through clutter; following on brings T ahead.
            return false;
        }
        let free = self.motion_free(&v.local, motion, path.min(s.sight));
        let at = LeaveView {
            position: v.pose.position(),
            goal: v.goal,
            goal_distance: d,
            path,
            sight: free,
            // F counts only what is driven before a new hit can trigger.
            reach: free - s.turn_room - s.slack,
            hit_distance: c.hit_distance,
            last_leave_distance: self.last_leave_distance,
        };
        // Leaving only to hit again at once would cycle.
        self.leave.holds(&at) && !self.blocked(v, motion, path)
    }

    /// Whether going on along the pursuit `motion` (path length `path`) is
    /// a hit: the way to T not free and the turn deadline reached, a Drecs
    /// contact with a wall, or no way out at the deadline.
    pub(super) fn blocked(&self, v: &View<'_>, motion: Motion, path: f64) -> bool {
        let s = &self.sizes;
        if !path.is_finite() {
            // A manoeuvre, chosen free for the tentacle length: blocked when
            // there was none, or when Drecs touches a wall.
            let free = self.motion_free(&v.local, motion, s.horizon);
            return free < s.horizon || self.contact(v, free, f64::INFINITY);
        }
        let free = self.motion_free(&v.local, motion, path.min(s.lookahead));
        // A free way to T is never blocked, whatever the antennae touch beyond it.
        free < path && (free < s.turn_room + s.slack || self.contact(v, free, path) || self.doomed(v, motion, free))
    }

    pub(super) fn leave(&mut self, v: &View<'_>, events: &mut Vec<Event>) -> Flow {
        let x = v.pose.position();
        events.push(Event::Leave(x));
        self.last_leave_distance = distance(x, v.goal);
        self.left = self.circuit.take();
        self.backed = 0.0;
        Transition::Enter(State::GoToGoal)
    }

    pub(super) fn go_to_goal(&mut self, v: &View<'_>, events: &mut Vec<Event>) -> Flow {
        let s = &self.sizes;
        let (motion, path, tentacle) = self.toward_goal(v);
        let free = self.motion_free(&v.local, motion, path.min(s.lookahead));
        self.want_tentacles = free < path.min(s.lookahead) || v.outer.hit || !path.is_finite();
        if self.blocked(v, motion, path) {
            self.hit(v, events);
            return self.try_via(v, events).unwrap_or(Transition::Enter(State::AvoidTurn));
        }
        let choice = Choice {
            motion,
            mode: Mode::GoToGoal,
            tentacle,
        };
        Transition::Act(choice, State::GoToGoal)
    }

    pub(super) fn avoid_turn(&mut self, v: &View<'_>, events: &mut Vec<Event>) -> Flow {
        let Some(c) = self.circuit else {
            return Transition::Enter(State::GoToGoal);
        };
        if let Some(flow) = self.try_via(v, events) {
            return flow;
        }
        self.want_tentacles = true;
        let ahead = self.straight_free(&v.local, self.sizes.lookahead);
        let straight = Motion::Straight {
            distance: self.sizes.step,
        };
        let room = ahead >= self.sizes.turn_room + self.sizes.slack && !self.doomed(v, straight, ahead);
        if !v.outer.hit && room {
            return Transition::Enter(self.straight_leg(&v.local));
        }
        let away = c.avoid_side();
        match self.tightest(v, away, true) {
            Some((i, r)) => Transition::Act(self.arc(away, r, Mode::AvoidTurn, Some(i)), State::AvoidTurn),
            // The avoid direction no longer passes: stop turning.
            None if room => Transition::Enter(self.straight_leg(&v.local)),
            None => self.manoeuvre(v, c.obstacle),
        }
    }

    pub(super) fn straight(&mut self, v: &View<'_>, travelled: f64, target: f64, events: &mut Vec<Event>) -> Flow {
        if self.leave_holds(v) {
            return self.leave(v, events);
        }
        if let Some(flow) = self.try_via(v, events) {
            return flow;
        }
        let s = &self.sizes;
        let free = self.straight_free(&v.local, s.lookahead);
        let motion = Motion::Straight { distance: s.step };
        if free < s.turn_room + s.slack || self.contact(v, free, f64::INFINITY) || self.doomed(v, motion, free) {
            return self.avoid_again(v);
        }
        if travelled >= target {
            return Transition::Enter(State::ApproachTurn { turned: 0.0 });
        }
        self.want_tentacles =
            travelled + 2.0 * s.step >= target || free < s.turn_room + 3.0 * s.slack || v.inner.hit || v.outer.hit;
        let next = State::Straight {
            travelled: travelled + s.step,
            target,
        };
        Transition::Act(self.straight_choice(Mode::Straight), next)
    }

    pub(super) fn approach_turn(&mut self, v: &View<'_>, turned: f64, events: &mut Vec<Event>) -> Flow {
        let Some(c) = self.circuit else {
            return Transition::Enter(State::GoToGoal);
        };
        if self.leave_holds(v) {
            return self.leave(v, events);
        }
        if let Some(flow) = self.try_via(v, events) {
            return flow;
        }
        self.want_tentacles = true;
        let ahead = self.straight_free(&v.local, self.sizes.lookahead);
        if self.contact(v, ahead, f64::INFINITY) {
            return self.avoid_again(v);
        }
        if turned >= self.sizes.approach_angle {
            return Transition::Enter(self.straight_leg(&v.local));
        }
        match self
            .tightest(v, c.approach_side(), false)
            .filter(|&(i, _)| self.end_escapes(v, i))
        {
            Some((i, r)) => {
                let next = State::ApproachTurn {
                    turned: turned + self.sizes.step / r,
                };
                Transition::Act(self.arc(c.approach_side(), r, Mode::ApproachTurn, Some(i)), next)
            }
            None if ahead >= self.sizes.turn_room + self.sizes.slack => Transition::Enter(self.straight_leg(&v.local)),
            None => self.avoid_again(v),
        }
    }

    /// Heading bookkeeping of the boundary following; `Some` ends the run.
    pub(super) fn track(&mut self, pose: &Pose) -> Option<Outcome> {
        let turned = self.last_theta.map_or(0.0, |t| wrap_angle(pose.theta - t));
        self.last_theta = Some(pose.theta);
        let r = self.return_radius();
        let c = self.circuit.as_mut()?;
        c.turn_by(turned);
        let lap = c.observe(pose.position(), r) && libm::fabs(c.turned) >= PI;
        (lap || libm::fabs(c.turned) >= 4.0 * PI).then_some(Outcome::Unreachable)
    }
}
