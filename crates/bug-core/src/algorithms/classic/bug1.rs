//! Bug1 (Lumelsky & Stepanov, "Path-planning strategies for a point mobile
//! automaton moving amidst unknown obstacles of arbitrary shape",
//! Algorithmica 2, 1987): head for T; at a hit point H go once round the
//! whole obstacle, remembering the point of the boundary closest to T,
//! return there the shorter way and head for T. If the way toward T is
//! blocked there, T is unreachable.
//!
//! # Reading on a sampled car
//! - The circumnavigation ends when the car is back within the lap radius
//!   of H after having been twice that far ([`crate::algorithms::Circuit::observe`]).
//! - The closest point is the car's own position on the lap closest to T;
//!   the way back is the shorter of the two ways round along the lap path
//!   the car drove, and the car leaves at the first point of it no farther
//!   from T than that closest point plus the leave margin (or a step if
//!   that is more) plus the follower's band (Dscb's radius less Dscs's).
//!   The way back is driven again, not replayed, and often the other way
//!   round: it passes the closest point as near as the follower repeats
//!   itself, which is within its band, not within a step. A tolerance of
//!   a step (0.5) made a 2 × 2 car pass 0.56–0.9 farther than the closest
//!   distance and drive one or two more laps (tests/tests/guarantees.rs,
//!   seeds 48, 270); the margin alone made the default car on maps/pocket,
//!   coming back the other way, pass 1.2 farther and drive three more laps
//!   (path 2 190; with the band 825.5). The margin is the rules' own unit of
//!   "closer to T"; the band is how far the follower's distance from the
//!   boundary wanders between a Dscs contact and Dscb clearing.
//! - "Blocked toward T" is go-to-goal's hit test: a hit point less than a
//!   leave margin closer to T than the leave point just left ends the run
//!   `unreachable`.
//!
//! # Guarantee
//! For a point robot the path is at most D + 1.5 Σ pᵢ (D = |ST|, pᵢ the
//! perimeter of obstacle i met).

use crate::action::Outcome;
use crate::algorithms::{ClosestPoint, LeaveView};

use super::Tuning;

/// Bug1's circumnavigation state (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct Bug1 {
    /// The closest point of this circuit so far.
    closest: ClosestPoint,
    /// The circumnavigation is over: on the way back.
    pub lapped: bool,
    /// How much farther from T than the closest point a leave may be.
    tolerance: f64,
    margin: f64,
}

impl Bug1 {
    /// Bug1 for `tuning`.
    pub fn new(tuning: Tuning) -> Self {
        let tolerance = tuning.margin.max(tuning.step) + tuning.follow_band;
        Self {
            closest: ClosestPoint::new(tolerance),
            lapped: false,
            tolerance,
            margin: tuning.margin,
        }
    }

    /// A hit point at d(H, T) = `hit_distance`: unreachable if leaving at
    /// L(n−1) (`last_leave`) gained less than a margin; else a new circuit.
    pub fn on_hit(&mut self, hit_distance: f64, last_leave: f64) -> Option<Outcome> {
        if hit_distance > last_leave - self.margin {
            return Some(Outcome::Unreachable);
        }
        self.on_leave();
        None
    }

    /// A new circuit begins with nothing seen.
    pub fn on_leave(&mut self) {
        self.closest = ClosestPoint::new(self.tolerance);
        self.lapped = false;
    }

    /// Remembers X while going round.
    pub fn observe(&mut self, v: &LeaveView) {
        if !self.lapped {
            self.closest.observe(v);
        }
    }

    /// After the lap, leaves where d(X, T) is within the tolerance (the
    /// margin, or a step if more, plus the follower's band) of the closest.
    pub fn leaves(&self, v: &LeaveView) -> bool {
        self.lapped
            && self
                .closest
                .best
                .is_some_and(|(_, d)| v.goal_distance <= d + self.closest.tolerance)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::Point;

    fn at(d: f64) -> LeaveView {
        LeaveView {
            position: Point::new(d, 0.0),
            goal: Point::new(0.0, 0.0),
            goal_distance: d,
            path: d,
            sight: 0.0,
            reach: 0.0,
            hit_distance: 100.0,
            last_leave_distance: f64::INFINITY,
        }
    }

    #[test]
    fn goes_round_first_then_leaves_at_the_closest_distance() {
        let mut b = Bug1::new(Tuning {
            step: 1.0,
            margin: 1.0,
            min_reach: 0.25,
            follow_band: 0.0,
        });
        assert_eq!(b.on_hit(100.0, f64::INFINITY), None);
        for d in [100.0, 80.0, 60.0, 90.0] {
            b.observe(&at(d));
            assert!(!b.leaves(&at(60.0)), "not before the lap");
        }
        b.lapped = true;
        b.observe(&at(10.0)); // after the lap: not remembered
        assert!(b.leaves(&at(61.0)));
        assert!(!b.leaves(&at(61.1)));
        // The follower's band widens the tolerance by as much.
        let mut banded = Bug1::new(Tuning {
            step: 1.0,
            margin: 1.0,
            min_reach: 0.25,
            follow_band: 2.0,
        });
        banded.observe(&at(60.0));
        banded.lapped = true;
        assert!(banded.leaves(&at(63.0)));
        assert!(!banded.leaves(&at(63.1)));
        // Left at 60 and hit again at 59.5: no progress, unreachable.
        assert_eq!(b.on_hit(59.5, 60.0), Some(Outcome::Unreachable));
        assert_eq!(b.on_hit(58.9, 60.0), None);
        assert!(!b.lapped);
    }

    #[test]
    fn a_short_step_still_leaves_within_the_margin_of_the_closest() {
        // guarantees.rs seed 270 (2 x 2 car, step 0.5): the way back came
        // within 0.76 of the closest distance and went round once more.
        let mut b = Bug1::new(Tuning {
            step: 0.5,
            margin: 1.0,
            min_reach: 0.125,
            follow_band: 0.0,
        });
        assert_eq!(b.on_hit(100.0, f64::INFINITY), None);
        b.observe(&at(60.0));
        b.lapped = true;
        assert!(b.leaves(&at(60.76)));
        assert!(!b.leaves(&at(61.1)));
    }
}
