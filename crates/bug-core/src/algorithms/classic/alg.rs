//! Alg1 and Alg2 (Sankaranarayanan & Vidyasagar, "A new path planning
//! algorithm for moving a point object amidst unknown obstacles in a
//! plane", IEEE ICRA 1990; "Path planning for moving a point object amidst
//! unknown obstacles in a plane: a new algorithm and a general theory for
//! algorithm development", IEEE CDC 1990): Bug2 and a DistBug-like rule
//! with a memory of every hit and leave point.
//!
//! - **Alg1** leaves at a point X of the m-line S–T closer to T than every
//!   m-line point visited so far (not only H) from which it can move
//!   toward T.
//! - **Alg2** leaves at any point X closer to T than every point visited so
//!   far, Q = min d(·, T), from which it can move toward T.
//! - Both remember their hit and leave points: following a boundary back to
//!   one of them, the car turns round and follows the other way, which
//!   keeps them from going round the same loop again.
//!
//! # Reading on a sampled car
//! - "On the m-line" is Bug2's half step; "closer" is strictly closer
//!   (Q moves with the car, so no margin), hit points still approach T.
//! - "Can move toward T": Alg1 lets go-to-goal's hit test find out (a touch
//!   sensor); Alg2 reads it from the scan as DistBug does (T within the
//!   30° leave cone and go-to-goal's free length more than its contact
//!   slack).
//! - "Back at a remembered point" is within the lap radius of one that
//!   lies more than twice that from the current H; the following turns
//!   round once per circuit. "Back at H: unreachable" is polyline Bug's lap
//!   rule (two laps from H that separate the car from T).

use alloc::vec::Vec;

use crate::algorithms::{LeaveView, MLine};
use crate::geom::{Point, distance};

use super::Tuning;
use super::bug2::m_line_tolerance;

/// Which of the two algorithms.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variant {
    /// Alg1: the m-line rule with memory.
    Alg1,
    /// Alg2: the least-distance rule with memory.
    Alg2,
}

/// Alg1's or Alg2's memory and rule (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct Alg {
    variant: Variant,
    /// The start S, once known.
    pub start: Option<Point>,
    /// Every hit and leave point so far.
    points: Vec<Point>,
    /// Q: the least d(·, T) seen (on the m-line for Alg1).
    least: f64,
    /// This circuit has turned round at a remembered point.
    turned: bool,
    tolerance: f64,
    min_reach: f64,
}

impl Alg {
    /// The algorithm `variant` for `tuning`.
    pub fn new(tuning: Tuning, variant: Variant) -> Self {
        Self {
            variant,
            start: None,
            points: Vec::new(),
            least: f64::INFINITY,
            turned: false,
            tolerance: m_line_tolerance(tuning.step),
            min_reach: tuning.min_reach,
        }
    }

    /// Alg1 or Alg2.
    pub fn variant(&self) -> Variant {
        self.variant
    }

    /// The CLI name.
    pub fn name(&self) -> &'static str {
        match self.variant {
            Variant::Alg1 => "alg1",
            Variant::Alg2 => "alg2",
        }
    }

    fn m_line(&self) -> Option<MLine> {
        self.start.map(|start| MLine {
            start,
            tolerance: self.tolerance,
            margin: 0.0,
        })
    }

    /// A hit point: remembered, and part of Q.
    pub fn on_hit(&mut self, hit: Point, hit_distance: f64) {
        self.points.push(hit);
        self.least = self.least.min(hit_distance);
        self.turned = false;
    }

    /// A leave point: remembered.
    pub fn on_leave(&mut self, leave: Point) {
        self.points.push(leave);
    }

    /// Leaves closer to T than Q (on the m-line for Alg1). Strictly closer,
    /// not by a margin: Q follows the car along the boundary, so a point
    /// a margin closer than every point before it would never come.
    pub fn leaves(&self, v: &LeaveView, in_view: bool) -> bool {
        let closer = v.goal_distance < self.least;
        closer
            && match self.variant {
                Variant::Alg1 => self.m_line().is_some_and(|m| m.meets(v.position, v.goal)),
                Variant::Alg2 => in_view && v.reach > self.min_reach,
            }
    }

    /// Keeps Q.
    pub fn observe(&mut self, v: &LeaveView) {
        let counts = match self.variant {
            Variant::Alg1 => self.m_line().is_some_and(|m| m.meets(v.position, v.goal)),
            Variant::Alg2 => true,
        };
        if counts {
            self.least = self.least.min(v.goal_distance);
        }
    }

    /// Whether the car, at `here` on the circuit from `hit`, is back at a
    /// remembered point (once per circuit).
    pub fn turns_round(&mut self, here: Point, hit: Point, radius: f64) -> bool {
        if self.turned {
            return false;
        }
        let back = self
            .points
            .iter()
            .any(|&p| distance(p, hit) > 2.0 * radius && distance(p, here) <= radius);
        self.turned = back;
        back
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tuning() -> Tuning {
        Tuning {
            step: 1.0,
            margin: 1.0,
            min_reach: 0.25,
            follow_band: 2.0,
        }
    }

    fn at(x: f64, y: f64, reach: f64) -> LeaveView {
        let goal = Point::new(0.0, 0.0);
        let position = Point::new(x, y);
        LeaveView {
            position,
            goal,
            goal_distance: distance(position, goal),
            path: distance(position, goal),
            sight: 0.0,
            reach,
            hit_distance: 1000.0,
            last_leave_distance: f64::INFINITY,
        }
    }

    #[test]
    fn alg1_leaves_on_the_m_line_closer_than_every_m_line_point() {
        let mut a = Alg::new(tuning(), Variant::Alg1);
        a.start = Some(Point::new(200.0, 0.0));
        a.on_hit(Point::new(100.0, 0.0), 100.0);
        assert!(a.leaves(&at(90.0, 0.0, 0.0), false));
        // An m-line point 80.0006 from T visited (0.3 off the line): 85 and
        // 80.1 no longer qualify, 79.9 does.
        a.observe(&at(80.0, 0.3, 0.0));
        assert!(!a.leaves(&at(85.0, 0.0, 0.0), false));
        assert!(!a.leaves(&at(80.1, 0.0, 0.0), false));
        assert!(a.leaves(&at(79.9, 0.0, 0.0), false));
        // Off the line, nearer T: neither counted nor a leave.
        a.observe(&at(10.0, 30.0, 0.0));
        assert!(!a.leaves(&at(10.0, 30.0, 0.0), false));
        assert!(a.leaves(&at(78.5, 0.0, 0.0), false));
    }

    #[test]
    fn alg2_leaves_closer_than_every_point_when_it_can_move_toward_t() {
        let mut a = Alg::new(tuning(), Variant::Alg2);
        a.on_hit(Point::new(100.0, 0.0), 100.0);
        a.observe(&at(60.0, 60.0, 0.0)); // 84.9 from T
        assert!(!a.leaves(&at(0.0, 85.0, 5.0), true), "not below Q");
        assert!(a.leaves(&at(0.0, 84.8, 5.0), true));
        assert!(!a.leaves(&at(0.0, 83.0, 0.2), true), "cannot move toward T");
        assert!(!a.leaves(&at(0.0, 83.0, 5.0), false), "T out of the cone");
    }

    #[test]
    fn turns_round_once_at_a_remembered_point_away_from_h() {
        let mut a = Alg::new(tuning(), Variant::Alg2);
        a.on_hit(Point::new(0.0, 0.0), 50.0);
        a.on_leave(Point::new(10.0, 0.0));
        a.on_hit(Point::new(100.0, 0.0), 40.0);
        let hit = Point::new(100.0, 0.0);
        // Near the current H only: no turn.
        assert!(!a.turns_round(Point::new(101.0, 0.0), hit, 5.0));
        assert!(a.turns_round(Point::new(12.0, 3.0), hit, 5.0));
        assert!(!a.turns_round(Point::new(12.0, 3.0), hit, 5.0), "once per circuit");
    }
}
