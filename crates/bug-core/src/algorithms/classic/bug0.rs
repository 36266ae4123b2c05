//! Bug0: head for T; at an obstacle follow its boundary until the way
//! toward T is free again, then head for T. The folklore baseline of the
//! family (named so by Choset et al., *Principles of Robot Motion*, MIT
//! Press 2005, ch. 2; compared in McGuire, de Croon & Tuyls, "A
//! comparative study of bug algorithms for robot navigation", Robotics and
//! Autonomous Systems 121, 2019).
//!
//! **Incomplete**: it remembers nothing, so it can circle for ever between
//! two obstacles or in a trap (the u_trap map): bugsim never ends a Bug0
//! run `unreachable`, only at the step limit. A closed lap means nothing
//! to it (it follows on the same way round).
//!
//! # Sensor reading at 180°
//! "The way toward T is free" is read from the scan: T lies within the
//! leave cone (30°) of the heading and go-to-goal could drive at least one
//! step toward it (or T is in sight with the body's corridor free).

use crate::algorithms::LeaveView;

use super::Tuning;

/// Bug0's leave rule (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct Bug0 {
    /// The free length toward T that counts as "free": one step.
    free: f64,
}

impl Bug0 {
    /// Bug0 for `tuning`.
    pub fn new(tuning: Tuning) -> Self {
        Self {
            free: tuning.step.max(tuning.min_reach),
        }
    }

    /// Leaves when the way toward T is free for a step.
    pub fn leaves(&self, v: &LeaveView, in_view: bool) -> bool {
        in_view && (v.sight >= v.path || v.reach >= self.free)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::Point;

    fn view(sight: f64, reach: f64) -> LeaveView {
        LeaveView {
            position: Point::new(100.0, 0.0),
            goal: Point::new(0.0, 0.0),
            goal_distance: 100.0,
            path: 100.0,
            sight,
            reach,
            hit_distance: 50.0,
            last_leave_distance: 10.0,
        }
    }

    #[test]
    fn leaves_when_a_step_toward_t_is_free_whatever_h_and_l() {
        let b = Bug0::new(Tuning {
            step: 2.0,
            margin: 1.0,
            min_reach: 0.5,
            follow_band: 2.0,
        });
        // Farther from T than H and than L(n−1): Bug0 does not care.
        assert!(b.leaves(&view(0.0, 2.0), true));
        assert!(!b.leaves(&view(0.0, 1.9), true));
        assert!(b.leaves(&view(100.0, 0.0), true), "T in sight");
        assert!(!b.leaves(&view(100.0, 50.0), false), "T out of the cone");
    }
}
