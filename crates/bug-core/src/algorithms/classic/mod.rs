//! The classic Bug family on polyline Bug's boundary follower: Bug0, Bug1,
//! Bug2, DistBug, Alg1, Alg2 and TangentBug, each a [`Rule`] the follower
//! reads.
//!
//! Entry point: [`Rule`], built for an [`AlgorithmKind`] by
//! [`Rule::for_kind`] and driven by
//! [`PolylineBug::with_rule`](crate::algorithms::polyline_bug::PolylineBug::with_rule).
//! The papers assume a point robot with a perfect wall follower; bugsim
//! runs them on the same simulated car, range sensor, collision and drive
//! blocks as the patent algorithms, as a point-turn vehicle. So the way
//! round an obstacle (hit point H, avoid-turns, straight segments,
//! approach-turns, doorways, the guard) is polyline Bug's, and what makes
//! each algorithm itself is written here, one module each:
//! - when the car leaves the boundary (its leave rule, [`crate::algorithms::leave`]);
//! - what it remembers (closest point, hit and leave points, the least
//!   distance to T);
//! - what a closed lap means ([`Laps`]);
//! - where motion to goal heads: T, but for TangentBug's tangent points.
//!
//! # The sensor
//! The field of view is `fov_deg` (default 180°, the patent's). The papers'
//! "can move toward T" is read from the range scan along the direction to
//! T while T lies within 30° of the heading (polyline Bug's leave cone); at
//! 180° that is where the sensor sees the way toward T, and with
//! `fov_deg=360` nothing changes but what the remembered points hold.
//! Touch-sensor rules (Bug1, Bug2) leave where their rule says and let
//! go-to-goal's own hit test find out whether the way toward T is free.

use crate::action::Outcome;
use crate::algorithms::LeaveView;
use crate::geom::Point;
use crate::params::{AlgorithmKind, Params};

pub mod alg;
pub mod bug0;
pub mod bug1;
pub mod bug2;
pub mod dist_bug;
pub mod tangent_bug;

/// What a closed lap round H means to an algorithm.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Laps {
    /// Polyline Bug's rule: every closed lap turns the following round,
    /// and the second lap from one H that separates the car from T ends
    /// the run `unreachable`.
    Separating,
    /// Bug1: the first lap is the circumnavigation; then return to the
    /// closest point the shorter way round.
    Circumnavigate,
    /// Bug0: laps mean nothing; it follows on.
    Ignore,
}

/// The rule a classic Bug algorithm adds to the shared follower.
#[derive(Debug, Clone, PartialEq)]
pub enum Rule {
    /// The patent's polyline Bug: VisBug or DistBug, closer than L(n−1).
    Patent,
    /// [`bug0::Bug0`].
    Bug0(bug0::Bug0),
    /// [`bug1::Bug1`].
    Bug1(bug1::Bug1),
    /// [`bug2::Bug2`].
    Bug2(bug2::Bug2),
    /// [`dist_bug::DistBugRule`].
    DistBug(dist_bug::DistBugRule),
    /// [`alg::Alg`] (Alg1 or Alg2).
    Alg(alg::Alg),
    /// [`tangent_bug::TangentBug`].
    TangentBug(tangent_bug::TangentBug),
}

/// What a rule needs of the run's parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tuning {
    /// The step: how far one cycle drives.
    pub step: f64,
    /// The leave margin (DistBug's Step).
    pub margin: f64,
    /// The free length toward T below which the car cannot move toward T.
    pub min_reach: f64,
    /// How far the follower's distance from a boundary wanders: Dscb's
    /// radius less Dscs's (it hits where Dscs touches and walks off where
    /// Dscb clears).
    pub follow_band: f64,
}

impl Tuning {
    /// The tuning for `params`, with `min_reach` the follower's contact
    /// slack.
    pub fn new(params: &Params, min_reach: f64) -> Self {
        Self {
            step: params.step,
            margin: params.leave_margin,
            min_reach,
            follow_band: (params.large_arc_radius - params.small_arc_radius).max(0.0),
        }
    }
}

impl Rule {
    /// The rule of algorithm `kind` (the patent's for polyline Bug and for
    /// kinds that are not classic).
    pub fn for_kind(kind: AlgorithmKind, tuning: Tuning) -> Self {
        match kind {
            AlgorithmKind::Bug0 => Rule::Bug0(bug0::Bug0::new(tuning)),
            AlgorithmKind::Bug1 => Rule::Bug1(bug1::Bug1::new(tuning)),
            AlgorithmKind::Bug2 => Rule::Bug2(bug2::Bug2::new(tuning)),
            AlgorithmKind::DistBug => Rule::DistBug(dist_bug::DistBugRule::new(tuning)),
            AlgorithmKind::Alg1 => Rule::Alg(alg::Alg::new(tuning, alg::Variant::Alg1)),
            AlgorithmKind::Alg2 => Rule::Alg(alg::Alg::new(tuning, alg::Variant::Alg2)),
            AlgorithmKind::TangentBug => Rule::TangentBug(tangent_bug::TangentBug::new(tuning)),
            _ => Rule::Patent,
        }
    }

    /// The algorithm's CLI name.
    pub fn name(&self) -> &'static str {
        match self {
            Rule::Patent => "polyline-bug",
            Rule::Bug0(_) => "bug0",
            Rule::Bug1(_) => "bug1",
            Rule::Bug2(_) => "bug2",
            Rule::DistBug(_) => "dist-bug",
            Rule::Alg(a) => a.name(),
            Rule::TangentBug(_) => "tangent-bug",
        }
    }

    /// Whether a leave after which go-to-goal hits at once, at the leave
    /// point, is taken back: DistBug's proof needs every hit point a Step
    /// closer to T than the last, and such a hit is not. The car follows on
    /// round the same H and does not leave near there again.
    pub fn takes_back_failed_leaves(&self) -> bool {
        matches!(self, Rule::DistBug(_) | Rule::TangentBug(_))
    }

    /// Whether a loop of the following that closes away from H (the
    /// follower slipped onto a neighbouring obstacle and circles it)
    /// starts the following afresh there. TangentBug's d_followed belongs
    /// to the obstacle followed: carried over from the one left behind,
    /// it can forbid every leave from the one now circled.
    pub fn restarts_on_loops(&self) -> bool {
        matches!(self, Rule::TangentBug(_))
    }

    /// What a closed lap means.
    pub fn laps(&self) -> Laps {
        match self {
            Rule::Bug0(_) => Laps::Ignore,
            Rule::Bug1(_) => Laps::Circumnavigate,
            _ => Laps::Separating,
        }
    }

    /// Called every cycle with the car's position: the first one is S.
    pub fn start(&mut self, position: Point) {
        let start = match self {
            Rule::Bug2(b) => &mut b.start,
            Rule::Alg(a) => &mut a.start,
            _ => return,
        };
        start.get_or_insert(position);
    }

    /// Go-to-goal stopped at hit point `hit`, d(H, T) = `hit_distance`,
    /// with d(L(n−1), T) = `last_leave`: the outcome if the rule ends the
    /// run here.
    pub fn on_hit(&mut self, hit: Point, hit_distance: f64, last_leave: f64) -> Option<Outcome> {
        match self {
            Rule::Bug1(b) => b.on_hit(hit_distance, last_leave),
            Rule::Alg(a) => {
                a.on_hit(hit, hit_distance);
                None
            }
            Rule::TangentBug(t) => {
                t.on_hit(hit_distance);
                None
            }
            _ => None,
        }
    }

    /// The car left the boundary at `leave`.
    pub fn on_leave(&mut self, leave: Point) {
        match self {
            Rule::Bug1(b) => b.on_leave(),
            Rule::Alg(a) => a.on_leave(leave),
            Rule::TangentBug(t) => t.on_leave(),
            _ => {}
        }
    }

    /// Whether the car leaves at X (classic rules only; `in_view`: T lies
    /// where the scan measures the way toward it, so `v.sight` and
    /// `v.reach` are measured, else 0; `tangent_reach`: the least d(O, T)
    /// of the reachable tangent points, read by TangentBug alone).
    pub fn leaves(&self, v: &LeaveView, in_view: bool, tangent_reach: f64) -> bool {
        match self {
            Rule::Patent => false,
            Rule::Bug0(b) => b.leaves(v, in_view),
            Rule::Bug1(b) => b.leaves(v),
            Rule::Bug2(b) => b.leaves(v),
            Rule::DistBug(b) => b.leaves(v, in_view),
            Rule::Alg(a) => a.leaves(v, in_view),
            Rule::TangentBug(t) => t.leaves(tangent_reach),
        }
    }

    /// Records X after the leave test (closest point, least distances).
    pub fn observe(&mut self, v: &LeaveView) {
        match self {
            Rule::Bug1(b) => b.observe(v),
            Rule::Alg(a) => a.observe(v),
            Rule::TangentBug(t) => t.observe(v),
            _ => {}
        }
    }

    /// Whether the following turns round here, at `here` on the circuit
    /// from `hit` (Alg1/Alg2: back at a remembered hit or leave point).
    pub fn turns_round(&mut self, here: Point, hit: Point, radius: f64) -> bool {
        match self {
            Rule::Alg(a) => a.turns_round(here, hit, radius),
            _ => false,
        }
    }
}

/// The index of the point of `path` closest to `goal` and the path's
/// length up to it and in all (Bug1's way back).
pub fn closest_along(path: &[Point], goal: Point) -> Option<(usize, f64, f64)> {
    let mut best: Option<(usize, f64, f64)> = None;
    let mut along = 0.0;
    let mut prev: Option<Point> = None;
    for (i, &p) in path.iter().enumerate() {
        if let Some(q) = prev {
            along += crate::geom::distance(p, q);
        }
        prev = Some(p);
        let d = crate::geom::distance(p, goal);
        if best.is_none_or(|(_, bd, _)| d < bd) {
            best = Some((i, d, along));
        }
    }
    best.map(|(i, _, s)| (i, s, along))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn closest_along_gives_the_arc_length_to_the_closest_point() {
        let path = [
            Point::new(0.0, 0.0),
            Point::new(10.0, 0.0),
            Point::new(10.0, 10.0),
            Point::new(0.0, 10.0),
        ];
        // T = (12, 12) is nearest (10, 10), 20 along a path 30 long.
        assert_eq!(closest_along(&path, Point::new(12.0, 12.0)), Some((2, 20.0, 30.0)));
        assert_eq!(closest_along(&[], Point::new(0.0, 0.0)), None);
    }
}
