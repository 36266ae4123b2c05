//! DistBug (Kamon & Rivlin, "Sensory-based motion planning with global
//! proofs", IEEE Trans. Robotics and Automation 13(6), 1997): head for T;
//! at a hit point H follow the boundary, and leave at X when T is visible
//! or when d(X, T) − F ≤ d(H, T) − Step, F being the free range toward T:
//! the next hit point will be at least Step closer to T than H.
//!
//! # Reading on a sampled car
//! - F is go-to-goal's free length toward T (where its next hit point
//!   would be), read while T lies within the leave cone (30°) of the
//!   heading, where a 180° sensor sees the way; "T visible" is the body's
//!   corridor to T free all the way. `fov_deg=360` is the paper's sensor.
//! - Step is the leave margin (1).
//! - Unlike the patent algorithms there is no L(n−1) clause: the paper's
//!   rule alone.
//! - "Back at H: unreachable" is polyline Bug's lap rule (two laps from H
//!   that separate the car from T).

use crate::algorithms::{DistBug, LeaveView, VisBug};

use super::Tuning;

/// DistBug's leave rule (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct DistBugRule {
    rule: DistBug,
}

impl DistBugRule {
    /// DistBug for `tuning`.
    pub fn new(tuning: Tuning) -> Self {
        Self {
            rule: DistBug {
                margin: tuning.margin,
                min_reach: tuning.min_reach,
            },
        }
    }

    /// Leaves when T is visible or the next hit would be Step closer than H.
    pub fn leaves(&self, v: &LeaveView, in_view: bool) -> bool {
        in_view && (VisBug.holds(v) || self.rule.holds(v))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::Point;

    #[test]
    fn leaves_by_the_papers_rule_alone() {
        let b = DistBugRule::new(Tuning {
            step: 1.0,
            margin: 1.0,
            min_reach: 0.25,
            follow_band: 2.0,
        });
        let at = |sight: f64, reach: f64| LeaveView {
            position: Point::new(130.0, 0.0),
            goal: Point::new(0.0, 0.0),
            goal_distance: 130.0,
            path: 130.0,
            sight,
            reach,
            hit_distance: 100.0,
            // A leave point nearer T than X does not forbid the leave.
            last_leave_distance: 20.0,
        };
        assert!(b.leaves(&at(0.0, 31.0), true), "130 − 31 = 99 ≤ 100 − 1");
        assert!(!b.leaves(&at(0.0, 30.0), true));
        assert!(b.leaves(&at(130.0, 0.0), true), "T visible");
        assert!(!b.leaves(&at(130.0, 31.0), false), "T out of the cone");
    }
}
