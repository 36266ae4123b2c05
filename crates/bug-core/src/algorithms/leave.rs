//! The leave rules (脱离条件) of the Bug family as values, one
//! implementation each: when may the car leave the boundary at X and head
//! for T?
//!
//! Every rule reads a [`LeaveView`], the facts at X that the algorithm
//! measures its own way (a car that turns on the spot drives a straight
//! line to T; a car-like one a pursuit arc):
//! - [`MLine`] (Bug2, Lumelsky & Stepanov 1987): X lies on the segment S–T
//!   and is closer to T than H;
//! - [`DistBug`] (Kamon & Rivlin, IEEE Trans. Robotics and Automation
//!   13(6), 1997): d(X, T) − F ≤ d(H, T) − Step, with F the free length
//!   toward T: the next hit point would be closer to T than H;
//! - [`VisBug`] (Lumelsky & Skewis, IEEE Trans. SMC 20(5), 1990): the whole
//!   way to T is in sight and free;
//! - [`ClosestPoint`] (Bug1): after a full lap, leave at the point of the
//!   circuit closest to T;
//! - [`VisOrDist`]: the patent algorithms' rule, VisBug or DistBug, at a
//!   point X with d(X, T) ≤ d(L(n−1), T) − margin.
//!
//! # One reading of the L(n−1) clause
//! The patent names L(n−1), the previous leave point, in both algorithms
//! (\[0121\], \[0126\]) but prints the leave condition only in its figures,
//! so where the clause applies is ours to read. Both patent algorithms
//! require it of every leave, VisBug or DistBug: each leave point is then
//! a margin closer to T than the one before, so there are at most
//! d(S, T) / margin + 1 of them and hit and leave points cannot cycle,
//! whatever the sensing. Exempting VisBug leaves (arc Bug's former
//! reading) assumes that a way seen free to T is driven to T without
//! another hit; on a sampled map it is not always (the antennae read what
//! the free-length test missed), and polyline Bug with that exemption hit
//! and left 99 441 times in one doorway run (seed 79 of the doorway
//! family) until its step limit.

use crate::geom::{Point, distance};

/// What the car knows at X about the way to T.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LeaveView {
    /// The car's position X.
    pub position: Point,
    /// The goal T.
    pub goal: Point,
    /// d(X, T).
    pub goal_distance: f64,
    /// |P|: the length of the path the car would drive to T.
    pub path: f64,
    /// The length of P the sensor vouches free (in sight and clear).
    pub sight: f64,
    /// F: how far along P the car drives before it would hit again.
    pub reach: f64,
    /// d(H, T) of the current circuit.
    pub hit_distance: f64,
    /// d(L(n−1), T) of the last leave point; infinite before the first.
    pub last_leave_distance: f64,
}

/// VisBug: leave when the whole path to T is in sight and free, F ≥ |P|.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct VisBug;

impl VisBug {
    /// Whether the rule holds at `v`.
    pub fn holds(&self, v: &LeaveView) -> bool {
        v.sight >= v.path
    }
}

/// DistBug: leave when the free way toward T ends at least `margin` (the
/// paper's Step) closer to T than H: F > `min_reach` and |P| − F ≤
/// d(H, T) − `margin`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DistBug {
    /// Step: how much closer than H the next hit must be.
    pub margin: f64,
    /// F must exceed this (a car touching the obstacle has no free way).
    pub min_reach: f64,
}

impl DistBug {
    /// Whether the rule holds at `v`.
    pub fn holds(&self, v: &LeaveView) -> bool {
        v.reach > self.min_reach && v.path - v.reach <= v.hit_distance - self.margin
    }
}

/// Bug2's m-line rule: leave where the boundary meets the segment S–T
/// (within `tolerance`) at least `margin` closer to T than H.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MLine {
    /// The start S.
    pub start: Point,
    /// How far from the segment S–T counts as on it.
    pub tolerance: f64,
    /// How much closer to T than H the leave point must be.
    pub margin: f64,
}

impl MLine {
    /// Whether the rule holds at `v` (its goal is T).
    pub fn holds(&self, v: &LeaveView) -> bool {
        self.meets(v.position, v.goal) && v.goal_distance <= v.hit_distance - self.margin
    }

    /// Whether `position` lies on the m-line S–`goal` (within `tolerance`).
    pub fn meets(&self, position: Point, goal: Point) -> bool {
        segment_distance(position, self.start, goal) <= self.tolerance
    }
}

/// Distance from `p` to the segment `a`–`b`.
fn segment_distance(p: Point, a: Point, b: Point) -> f64 {
    let ab = b - a;
    let len2 = ab.dot(&ab);
    let t = if len2 > 0.0 {
        ((p - a).dot(&ab) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    distance(p, a + ab * t)
}

/// Bug1's rule: go round the whole obstacle, remembering the point of the
/// circuit closest to T, then leave when back there (within `tolerance`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClosestPoint {
    /// How near the closest point counts as there.
    pub tolerance: f64,
    /// The closest point seen on this circuit and its d(·, T).
    pub best: Option<(Point, f64)>,
}

impl ClosestPoint {
    /// A rule with nothing seen yet.
    pub fn new(tolerance: f64) -> Self {
        Self { tolerance, best: None }
    }

    /// Records X (call on every cycle of the circuit).
    pub fn observe(&mut self, v: &LeaveView) {
        if self.best.is_none_or(|(_, d)| v.goal_distance < d) {
            self.best = Some((v.position, v.goal_distance));
        }
    }

    /// Whether the car may leave at `v`: the lap is closed (`lap_closed`,
    /// e.g. from [`crate::algorithms::Circuit::observe`]) and X is the
    /// closest point.
    pub fn holds(&self, v: &LeaveView, lap_closed: bool) -> bool {
        lap_closed
            && self
                .best
                .is_some_and(|(p, _)| distance(v.position, p) <= self.tolerance)
    }
}

/// The patent algorithms' leave rule: [`VisBug`] or [`DistBug`], at a point
/// a margin closer to T than the last leave point L(n−1) (the DistBug
/// margin; module documentation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VisOrDist {
    /// The DistBug branch.
    pub dist: DistBug,
}

impl VisOrDist {
    /// Whether the rule holds at `v`.
    pub fn holds(&self, v: &LeaveView) -> bool {
        let progress = v.goal_distance <= v.last_leave_distance - self.dist.margin;
        (VisBug.holds(v) || self.dist.holds(v)) && progress
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// X on the x axis, T at the origin side: d(X, T) = `d`, straight path.
    fn at(d: f64, sight: f64, reach: f64) -> LeaveView {
        LeaveView {
            position: Point::new(d, 0.0),
            goal: Point::new(0.0, 0.0),
            goal_distance: d,
            path: d,
            sight,
            reach,
            hit_distance: 100.0,
            last_leave_distance: f64::INFINITY,
        }
    }

    #[test]
    fn visbug_needs_the_whole_path_in_sight() {
        assert!(VisBug.holds(&at(120.0, 120.0, 0.0)));
        assert!(!VisBug.holds(&at(120.0, 119.9, 0.0)));
    }

    #[test]
    fn distbug_needs_the_next_hit_a_step_closer_than_h() {
        let rule = DistBug {
            margin: 1.0,
            min_reach: 0.0,
        };
        // 130 − 31 = 99 = d(H, T) − 1 holds; 130 − 30 = 100 does not.
        assert!(rule.holds(&at(130.0, 0.0, 31.0)));
        assert!(!rule.holds(&at(130.0, 0.0, 30.0)));
        // No free way: no leave even at X closer than H.
        assert!(!rule.holds(&at(90.0, 0.0, 0.0)));
        let touching = DistBug {
            margin: 1.0,
            min_reach: 0.25,
        };
        assert!(!touching.holds(&at(90.0, 0.0, 0.25)));
        assert!(touching.holds(&at(90.0, 0.0, 0.26)));
    }

    #[test]
    fn mline_needs_x_on_segment_s_t_and_closer_than_h() {
        // S = (200, 0), T = (0, 0): the m-line is the x axis.
        let rule = MLine {
            start: Point::new(200.0, 0.0),
            tolerance: 0.5,
            margin: 1.0,
        };
        assert!(rule.holds(&at(99.0, 0.0, 0.0)));
        assert!(!rule.holds(&at(99.5, 0.0, 0.0)), "not a margin closer than H");
        let off = LeaveView {
            position: Point::new(50.0, 0.6),
            ..at(50.0, 0.0, 0.0)
        };
        assert!(!rule.holds(&off), "0.6 off the line");
        // Beyond S the nearest point of the segment is S itself.
        assert_eq!(
            segment_distance(Point::new(203.0, 4.0), rule.start, Point::new(0.0, 0.0)),
            5.0
        );
    }

    #[test]
    fn closest_point_leaves_there_after_the_lap() {
        let mut rule = ClosestPoint::new(0.5);
        for d in [120.0, 80.0, 90.0, 110.0] {
            rule.observe(&at(d, 0.0, 0.0));
        }
        assert_eq!(rule.best, Some((Point::new(80.0, 0.0), 80.0)));
        assert!(!rule.holds(&at(80.0, 0.0, 0.0), false), "before the lap");
        assert!(rule.holds(&at(80.4, 0.0, 0.0), true));
        assert!(!rule.holds(&at(81.0, 0.0, 0.0), true));
    }

    #[test]
    fn the_l_clause_binds_every_leave() {
        let rule = VisOrDist {
            dist: DistBug {
                margin: 1.0,
                min_reach: 0.0,
            },
        };
        let with_last = |v: LeaveView, last: f64| LeaveView {
            last_leave_distance: last,
            ..v
        };
        // DistBug holds at 130 with F = 31 (130 − 31 = 99 ≤ d(H, T) − 1).
        let dist = at(130.0, 0.0, 31.0);
        assert!(rule.holds(&with_last(dist, f64::INFINITY)), "no leave point yet");
        assert!(rule.holds(&with_last(dist, 131.0)), "130 = 131 − 1 is progress enough");
        assert!(!rule.holds(&with_last(dist, 130.5)), "130 > 130.5 − 1");
        // VisBug at the same X: the same clause.
        let vis = at(130.0, 130.0, 0.0);
        assert!(rule.holds(&with_last(vis, 131.0)));
        assert!(!rule.holds(&with_last(vis, 100.0)), "L(n−1) nearer to T than X");
        assert!(
            !rule.holds(&with_last(at(130.0, 129.0, 0.0), 131.0)),
            "T not quite in sight"
        );
    }
}
