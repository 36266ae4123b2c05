//! Bug2 (Lumelsky & Stepanov, "Path-planning strategies for a point mobile
//! automaton moving amidst unknown obstacles of arbitrary shape",
//! Algorithmica 2, 1987): head for T along the m-line S–T; at a hit point
//! H follow the boundary until the m-line is met again closer to T than H,
//! and there head for T again.
//!
//! # Reading on a sampled car
//! - "On the m-line" is within half a step of the segment S–T: a straight
//!   step of at most one step that crosses the line ends or starts within
//!   that distance of it, so no crossing is missed.
//! - "Closer than H" is by the leave margin (1), so H itself never
//!   qualifies and hit points strictly approach T.
//! - The paper's "if the way toward T is blocked at the m-line point,
//!   follow on" is go-to-goal's own hit test: a blocked leave is a new hit
//!   point at once, a margin closer than the last, so this cannot cycle.
//! - A touch sensor needs no view, so the rule is read at any heading.
//! - "Back at H without a leave point: unreachable" is polyline Bug's lap
//!   rule (two laps from H that separate the car from T), which a
//!   follower slipping onto a neighbouring wall cannot fool.
//!
//! # Guarantee
//! For a point robot the path is at most D + ½ Σ nᵢ pᵢ (D = |ST|, pᵢ the
//! perimeter of obstacle i, nᵢ the m-line's crossings of it).

use crate::algorithms::{LeaveView, MLine};
use crate::geom::Point;

use super::Tuning;

/// Bug2's m-line rule with S, which the first cycle records.
#[derive(Debug, Clone, PartialEq)]
pub struct Bug2 {
    /// The start S, once known.
    pub start: Option<Point>,
    /// Half a step: how near the segment S–T counts as on it.
    tolerance: f64,
    /// How much closer to T than H a leave point must be.
    margin: f64,
}

impl Bug2 {
    /// Bug2 for `tuning`.
    pub fn new(tuning: Tuning) -> Self {
        Self {
            start: None,
            tolerance: m_line_tolerance(tuning.step),
            margin: tuning.margin,
        }
    }

    /// Leaves on the m-line a margin closer to T than H.
    pub fn leaves(&self, v: &LeaveView) -> bool {
        self.start.is_some_and(|start| {
            MLine {
                start,
                tolerance: self.tolerance,
                margin: self.margin,
            }
            .holds(v)
        })
    }
}

/// How near the m-line counts as on it for a car stepping `step`.
pub fn m_line_tolerance(step: f64) -> f64 {
    0.5 * step + 1e-9
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn leaves_only_on_the_m_line_and_closer_than_h() {
        let mut b = Bug2::new(Tuning {
            step: 1.0,
            margin: 1.0,
            min_reach: 0.25,
            follow_band: 2.0,
        });
        let on = LeaveView {
            position: Point::new(50.0, 0.4),
            goal: Point::new(0.0, 0.0),
            goal_distance: 50.0,
            path: 50.0,
            sight: 0.0,
            reach: 0.0,
            hit_distance: 80.0,
            last_leave_distance: 1.0,
        };
        assert!(!b.leaves(&on), "S not known yet");
        b.start = Some(Point::new(100.0, 0.0));
        assert!(b.leaves(&on), "0.4 off the line, 30 closer than H");
        let off = LeaveView {
            position: Point::new(50.0, 0.6),
            ..on
        };
        assert!(!b.leaves(&off));
        let near_h = LeaveView {
            hit_distance: 50.5,
            ..on
        };
        assert!(!b.leaves(&near_h));
    }
}
