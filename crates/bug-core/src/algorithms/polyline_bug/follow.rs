//! One function per [`State`]: align, go to goal, and the boundary
//! following's avoid-turn, straight segment and approach-turn. Each returns
//! the [`Step`] with the state it leads to; `decide` applies it.

use alloc::vec::Vec;
use core::f64::consts::PI;

use crate::action::{Event, Mode, Outcome};
use crate::algorithms::classic::{Laps, Rule};
use crate::algorithms::go_to_goal::ALIGN_TOLERANCE;
use crate::algorithms::{Circuit, LeaveView, Transition};
use crate::drive::Motion;
use crate::geom::{Side, distance};

use super::view::OPEN_SIDE_FIRST;
use super::{DRIVE_TOLERANCE, GO_QUANTUM, PolylineBug, RETRACE_TURN, State, Step, TANGENT_DRIVE_TOLERANCE, View};

impl PolylineBug {
    /// The leave check and lap bookkeeping of the boundary following,
    /// then the current state's logic; the returned step carries the state
    /// that both lead to.
    pub(super) fn decide_state(&mut self, v: &View, events: &mut Vec<Event>) -> Step {
        let mut state = self.state;
        if matches!(
            state,
            State::AvoidTurn { .. } | State::Straight { .. } | State::ApproachTurn { .. } | State::Retrace
        ) && let Some(c) = self.circuit
        {
            // Both a leave and a turn round begin with a turn on the spot,
            // which a car backed up to where it could not turn when it was
            // there first must not take: the guard's memory of that place
            // may be gone (`retrace`).
            let may_turn = state != State::Retrace || self.retraced_to_turnable;
            let leave = may_turn
                && match self.rule {
                    Rule::Patent => self.leave_holds(v, &c),
                    _ => self.classic_leave(v, &c),
                };
            if leave {
                events.push(Event::Leave(v.pose.position()));
                self.rule.on_leave(v.pose.position());
                self.last_leave = Some(v.pose.position());
                self.last_leave_distance = v.d_goal;
                self.left = self.circuit.take();
                state = State::Align;
            } else if self.rule.laps() != Laps::Ignore && self.lap_closed(v) {
                state = match self.rule.laps() {
                    Laps::Circumnavigate => self.circumnavigated(v, c),
                    _ => self.close_lap(v, c),
                };
            } else if may_turn && self.rule.turns_round(v.pose.position(), c.hit, self.lap_radius) {
                state = self.turn_round_here(v, c);
            }
        }
        match (state, self.circuit) {
            (State::Align, _) => self.align(v, events),
            (State::GoToGoal, _) => self.go_to_goal(v, events),
            (State::AvoidTurn { turned }, Some(c)) => self.avoid_turn(v, c, turned),
            (State::Straight { walked }, Some(_)) => self.straight_segment(v, walked),
            (State::ApproachTurn { turned, into_gap }, Some(c)) => self.approach_turn(v, c, turned, into_gap),
            (State::Retrace, Some(_)) => self.retrace(v),
            // Boundary following always has its circuit; without one, head
            // for the goal again.
            (State::AvoidTurn { .. } | State::Straight { .. } | State::ApproachTurn { .. } | State::Retrace, None) => {
                Transition::Enter(State::Align)
            }
            (State::Finished(_), _) => Transition::Enter(state),
        }
    }

    /// Align-turn toward T; aligned, go to goal. A refused turn is stuck,
    /// but for a classic rule's leave: it steps ahead where it cannot turn
    /// (steering out from beside a wall), and where it can do neither the
    /// way toward T is blocked, a hit point here.
    pub(super) fn align(&mut self, v: &View, events: &mut Vec<Event>) -> Step {
        if libm::fabs(v.aim_error) <= ALIGN_TOLERANCE {
            return Transition::Enter(State::GoToGoal);
        }
        let angle = v.aim_error.clamp(-self.max_turn, self.max_turn);
        match self.turn(&v.pose, angle, Mode::Align) {
            Some(act) => Transition::Act(act, State::Align),
            // A classic rule's leave beside a wall steers out.
            None => match (&self.rule, self.depart_step(v)) {
                (Rule::Patent, _) => Transition::Enter(State::Finished(Outcome::Stuck)),
                (_, Some(act)) => Transition::Act(act, State::Align),
                (_, None) => self.hit(v, events),
            },
        }
    }

    pub(super) fn go_to_goal(&mut self, v: &View, events: &mut Vec<Event>) -> Step {
        let tolerance = if v.aim == v.goal {
            DRIVE_TOLERANCE
        } else {
            TANGENT_DRIVE_TOLERANCE
        };
        if libm::fabs(v.aim_error) > tolerance {
            return Transition::Enter(State::Align);
        }
        // Out of the cone the way toward the aim is not measured: pass = go = 0.
        let ahead = v.aim_in_view();
        if ahead
            && v.d_aim <= v.pass(self)
            && let Some(act) = self.straight(&v.pose, v.d_aim.min(self.step), Mode::GoToGoal)
        {
            return Transition::Act(act, State::GoToGoal);
        }
        let go = if ahead { v.go(self) } else { 0.0 };
        if go > self.contact_slack()
            && let Some(act) = self.straight(&v.pose, go.min(self.step), Mode::GoToGoal)
        {
            return Transition::Act(act, State::GoToGoal);
        }
        self.hit(v, events)
    }

    /// Hit point H here: the classic rule may end the run (Bug1 blocked at
    /// its leave point); else the following starts.
    fn hit(&mut self, v: &View, events: &mut Vec<Event>) -> Step {
        let here = v.pose.position();
        let failed = self.last_leave.filter(|l| distance(*l, here) <= self.step);
        if let (Some(_), Some(left), true) = (failed, self.left, self.rule.takes_back_failed_leaves()) {
            // The scan read the way toward T free and the drive found it
            // was not: no leave after all. Follow on round the same H and
            // do not leave near here again.
            self.failed_leave = failed;
            self.circuit = Some(left);
            return Transition::Enter(State::AvoidTurn { turned: 0.0 });
        }
        events.push(Event::Hit(here));
        if let Some(outcome) = self.rule.on_hit(v.pose.position(), v.d_goal, self.last_leave_distance) {
            return Transition::Enter(State::Finished(outcome));
        }
        self.start_following(v);
        Transition::Enter(State::AvoidTurn { turned: 0.0 })
    }

    /// Hit point H: the obstacle's side decides the avoid-turn (obstacle
    /// left → turn right), fixed with the approach direction until L.
    fn start_following(&mut self, v: &View) {
        let (l, r) = (v.left, v.right);
        let obstacle_left = if libm::fabs(l.0 - r.0) > 1e-9 {
            l.0 < r.0
        } else if l.1 != r.1 {
            // Ties (a wall met square on) go by the number of points, then
            // away from the side the scan finds more closed in, then right.
            l.1 > r.1
        } else {
            let open = v.open();
            open.0 <= open.1
        };
        let local = if obstacle_left { Side::Left } else { Side::Right };
        // TangentBug follows toward its last tangent point, where the
        // guard lets its avoid-turn (away from that side) turn a right
        // angle: in a doorway the jamb on the other side may forbid it.
        let toward = match &self.rule {
            Rule::TangentBug(t) => t.follow_side(),
            _ => None,
        };
        let obstacle = toward
            .filter(|side| self.can_rotate(&v.pose, side.opposite().sign() * PI / 2.0))
            .unwrap_or(local);
        self.circuit = Some(Circuit::new(v.pose.position(), v.goal, obstacle));
        self.separating_laps = 0;
        self.lap.clear();
        self.lap.push(v.pose.position());
    }

    pub(super) fn avoid_turn(&mut self, v: &View, c: Circuit, turned: f64) -> Step {
        // A contact: the boundary is found again.
        self.opening_missed = false;
        let full = 2.0 * PI;
        // The cheap tests first: all three are pure, so their order
        // changes no answer.
        let can_walk = || {
            self.walk_length(v, self.straight_distance)
                .and_then(|d| self.straight(&v.pose, d, Mode::Straight))
                .is_some()
        };
        if turned >= 0.0 && (turned >= full || !v.outer_hit(self)) && can_walk() {
            return Transition::Enter(State::Straight { walked: 0.0 });
        }
        if turned >= 2.0 * full {
            return Transition::Enter(State::Finished(Outcome::Stuck));
        }
        let angle = c.avoid_side().sign() * self.max_turn;
        match self.turn(&v.pose, angle, Mode::AvoidTurn) {
            Some(act) => Transition::Act(
                act,
                State::AvoidTurn {
                    turned: turned + self.max_turn,
                },
            ),
            None => self.unwedge(v, turned),
        }
    }

    pub(super) fn straight_segment(&mut self, v: &View, walked: f64) -> Step {
        if v.contact {
            return Transition::Enter(State::AvoidTurn { turned: 0.0 });
        }
        let left = self.straight_distance - walked;
        // The boundary opens on the obstacle's side (a doorway's mouth, a
        // corner): approach-turn now, not after the rest of the segment.
        if left <= 1e-12 {
            self.opening_missed = false;
        }
        if left <= 1e-12 || (walked > 0.0 && !self.opening_missed && v.side_open(self)) {
            return Transition::Enter(State::ApproachTurn {
                turned: 0.0,
                into_gap: v.side_open(self),
            });
        }
        let Some(d) = self.walk_length(v, left) else {
            return Transition::Enter(State::AvoidTurn { turned: 0.0 });
        };
        match self.straight(&v.pose, d, Mode::Straight) {
            Some(act) => Transition::Act(act, State::Straight { walked: walked + d }),
            None => Transition::Enter(State::AvoidTurn { turned: 0.0 }),
        }
    }

    /// Wedged (the avoid-turn would sweep the body onto a point): a step
    /// ahead where the corridor is free makes room; else retrace.
    fn unwedge(&mut self, v: &View, turned: f64) -> Step {
        match self
            .walk_length(v, self.step)
            .and_then(|d| self.straight(&v.pose, d, Mode::Straight))
        {
            Some(act) => Transition::Act(act, State::AvoidTurn { turned }),
            None => {
                // Here the memory judges: nothing undone yet.
                self.retraced_to_turnable = true;
                Transition::Enter(State::Retrace)
            }
        }
    }

    /// Undoes the last motion of the following (the way in, which the body
    /// swept clear) until the car can turn freely — now, and when it was
    /// first there: backing up, the sensor does not see where the car goes,
    /// and the memory may have forgotten what it saw there before (a room
    /// map: an align-turn swung the rear into a wall 62 behind) — then
    /// avoid-turns at least `RETRACE_TURN`; stuck when nothing is left to
    /// undo.
    pub(super) fn retrace(&mut self, v: &View) -> Step {
        if self.retraced_to_turnable && self.turnable_at(v.pose.position()) {
            return Transition::Enter(State::AvoidTurn { turned: -RETRACE_TURN });
        }
        let undone = self.retrace.pop();
        let back = match undone {
            Some((Motion::Straight { distance }, _)) => self.straight(&v.pose, -distance, Mode::Straight),
            Some((Motion::Turn { angle }, _)) => self.turn(&v.pose, -angle, Mode::AvoidTurn),
            _ => None,
        };
        match back {
            Some(act) => {
                self.retracing = true;
                self.retraced_to_turnable = undone.is_some_and(|(_, turnable)| turnable);
                Transition::Act(act, State::Retrace)
            }
            None => Transition::Enter(State::Finished(Outcome::Stuck)),
        }
    }

    /// How far a straight step of the following may go, at most `left`:
    /// by F, and never to a place where the car cannot turn unless a place
    /// to turn lies further ahead (through a doorway the body fits). None
    /// when the car must avoid-turn instead.
    pub(super) fn walk_length(&self, v: &View, left: f64) -> Option<f64> {
        if v.contact {
            return None;
        }
        let d = self.step.min(left).min(v.free);
        let next = v.pose.position() + v.pose.forward() * d;
        if self.turnable_at(next) || v.go_ahead(self) > d {
            return Some(d);
        }
        // go is ill-conditioned (a square root near zero at the edge of a
        // turning circle): walk it rounded down to `GO_QUANTUM`, so the last
        // bits of the scan (a HIL client's ranges) do not change the step.
        let go = libm::floor(v.go_ahead(self) / GO_QUANTUM) * GO_QUANTUM;
        (go > self.contact_slack()).then_some(go)
    }

    pub(super) fn approach_turn(&mut self, v: &View, c: Circuit, turned: f64, into_gap: bool) -> Step {
        if v.contact {
            return Transition::Enter(State::AvoidTurn { turned: 0.0 });
        }
        let remaining = self.approach_angle - turned;
        if remaining <= 1e-12 || (into_gap && turned >= OPEN_SIDE_FIRST && v.ahead_open(self)) {
            self.opening_missed = into_gap && remaining <= 1e-12;
            return Transition::Enter(State::Straight { walked: 0.0 });
        }
        let sign = c.approach_side().sign();
        let angle = self.max_turn.min(remaining);
        match self.turn(&v.pose, sign * angle, Mode::ApproachTurn) {
            Some(act) => Transition::Act(
                act,
                State::ApproachTurn {
                    turned: turned + angle,
                    into_gap,
                },
            ),
            None => Transition::Enter(State::Straight { walked: 0.0 }),
        }
    }

    /// The leave condition at X, measured toward T (module docs): the
    /// shared VisBug-or-DistBug rule on the straight line to T, with F the
    /// corridor for VisBug and go for DistBug; never while T lies outside
    /// `LEAVE_CONE` of the heading.
    pub(super) fn leave_holds(&self, v: &View, c: &Circuit) -> bool {
        if !v.toward_in_view() {
            return false;
        }
        let rule = self.leave.holds(&LeaveView {
            position: v.pose.position(),
            goal: v.goal,
            goal_distance: v.d_goal,
            path: v.d_goal,
            sight: v.pass(self),
            reach: v.go(self),
            hit_distance: c.hit_distance,
            last_leave_distance: self.last_leave_distance,
        });
        // Leaving means an align-turn first: not where the car cannot turn
        // (between the jambs of a doorway). Asked last: the guard's check of
        // every intermediate heading is the dearest test, and both are pure.
        rule && self.can_rotate(&v.pose, v.goal_error)
    }
}
