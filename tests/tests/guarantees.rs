//! Issue 13's "guarantees tested, not assumed": the classic Bug family's
//! guarantees on 300 seeded island maps per algorithm
//! (`bug_tests::islands`: 2–8 disjoint rectangles 8–60 a side on 320 ×
//! 240, a closed ring round T or S on every fourth seed) with a point-like
//! 2 × 2 car at `fov_deg = 360`, step 0.5 (`point_car_params`).
//!
//! - **Bug1**: path ≤ D + 1.5 Σ pᵢ over the obstacles met.
//! - **Bug2**: path ≤ D + ½ Σ nᵢ pᵢ, nᵢ the m-line's crossings of obstacle i.
//! - **Completeness**: every algorithm of [`COMPLETE`] ends `goal` on every
//!   map `bug_core::reach` calls reachable (`Yes`), and `unreachable` on
//!   every map it calls unreachable (`No`, where `goal` is never allowed);
//!   `Unsure` maps are counted and skipped.
//!
//! # What the bounds are measured from
//! Everything is computed here from the generated rectangles and the
//! trace, not from the algorithm's report: the path length is the sum of
//! the traced steps, D = |ST|, and the obstacle geometry is the map's own.
//! The papers' robot is a point on the boundary; the car's reference point
//! follows the obstacle at a clearance. Its follower's documented
//! clearances are: a hit point where Dscs (radius r_s = 4) touches, an
//! avoid-turn until Dscb (r_b = 5) sees nothing ahead. So the point robot's
//! world is taken to be the obstacles grown by d = r_b, the outer of the
//! two, chosen before any run (islands keep 2r_b + `straight_distance` = 14
//! apart and from the border, so the grown ones stay disjoint and convex):
//! a grown rectangle w × h has the perimeter pᵢ = 2(w + h) + 2πd exactly;
//! obstacle i is met when a traced step comes within d of it; the m-line
//! crosses its grown boundary twice when the segment S–T passes within d of
//! it (S and T keep 2d from it), else not at all. Every trace also goes
//! through the independent overlap checker.
//!
//! # What used to fail
//! Until the follower turned round properly after a closed lap
//! (`PolylineBug::turn_round_here`), the runs inside a ring (round S) or
//! round one (round T) ended at the step limit: the car walked on with the
//! boundary on the side it had just given up, approach-turned toward open
//! space and curled there (94 of 95 step limits spent their last 3000
//! poses in a box under 4 × 4). Bug1 went over its bound when its way back
//! passed the closest point farther than the one-step tolerance it had;
//! the tolerance is now the leave margin (`classic::bug1`). Nothing fails
//! now, and [`assert_none_fails`] holds every algorithm to that.

use core::f64::consts::PI;

use bug_core::prelude::*;
use bug_core::reach::{Reachable, reach_scenario};
use bug_tests::checker::assert_no_overlap;
use bug_tests::islands::{Clearances, IslandMap, island_map, point_car_params};
use bug_tests::random::{Rect, rect_distance};
use bug_tests::run;

/// Maps per algorithm.
const MAPS: u64 = 300;

/// The complete algorithms: each reaches every reachable goal and reports
/// every unreachable one. A new one is one more line.
const COMPLETE: &[AlgorithmKind] = &[
    AlgorithmKind::Bug1,
    AlgorithmKind::Bug2,
    AlgorithmKind::DistBug,
    AlgorithmKind::Alg1,
    AlgorithmKind::Alg2,
    AlgorithmKind::TangentBug,
];

/// The worst-case path bound an algorithm promises.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Bound {
    /// D + 1.5 Σ pᵢ over the obstacles met.
    Bug1,
    /// D + ½ Σ nᵢ pᵢ over the obstacles the m-line crosses.
    Bug2,
}

fn distance(a: Point, b: Point) -> f64 {
    ((a.x - b.x).powi(2) + (a.y - b.y).powi(2)).sqrt()
}

/// Distance from the segment `a`–`b` to rectangle `r` (0 when they meet),
/// written here: 0 if the segment clipped to the rectangle is not empty,
/// else the least of the ends' distances to `r` and the corners' to the
/// segment.
fn segment_rect_distance(a: Point, b: Point, r: &Rect) -> f64 {
    let (dx, dy) = (b.x - a.x, b.y - a.y);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    let mut meets = true;
    for (p, q) in [(-dx, a.x - r.0), (dx, r.1 - a.x), (-dy, a.y - r.2), (dy, r.3 - a.y)] {
        if p == 0.0 {
            meets &= q >= 0.0;
        } else if p < 0.0 {
            t0 = t0.max(q / p);
        } else {
            t1 = t1.min(q / p);
        }
    }
    if meets && t0 <= t1 {
        return 0.0;
    }
    let corner = |x: f64, y: f64| {
        let c = Point::new(x, y);
        let len2 = dx * dx + dy * dy;
        let t = if len2 == 0.0 {
            0.0
        } else {
            (((c.x - a.x) * dx + (c.y - a.y) * dy) / len2).clamp(0.0, 1.0)
        };
        distance(c, Point::new(a.x + t * dx, a.y + t * dy))
    };
    [
        rect_distance(a, r),
        rect_distance(b, r),
        corner(r.0, r.2),
        corner(r.0, r.3),
        corner(r.1, r.2),
        corner(r.1, r.3),
    ]
    .into_iter()
    .fold(f64::INFINITY, f64::min)
}

/// Perimeter of rectangle `r` grown by `d`.
fn grown_perimeter(r: &Rect, d: f64) -> f64 {
    2.0 * ((r.1 - r.0) + (r.3 - r.2)) + 2.0 * PI * d
}

/// The traced path: its length and its positions.
fn path(trace: &Trace) -> (f64, Vec<Point>) {
    let points: Vec<Point> = trace.rows.iter().map(|r| r.pose.position()).collect();
    let length = points.windows(2).map(|w| distance(w[0], w[1])).sum();
    (length, points)
}

/// The bound `bound` for the run along `points` on `map`, and the sum of
/// the grown perimeters it counts.
fn bound_of(bound: Bound, map: &IslandMap, points: &[Point]) -> (f64, f64) {
    let grown = Clearances::of(&map.scenario.params).follow;
    let (s, t) = (map.scenario.start.position(), map.scenario.goal);
    let d = distance(s, t);
    match bound {
        Bound::Bug1 => {
            let met = |r: &Rect| {
                points.len() == 1 && rect_distance(points[0], r) <= grown
                    || points.windows(2).any(|w| segment_rect_distance(w[0], w[1], r) <= grown)
            };
            let sum: f64 = map
                .islands
                .iter()
                .filter(|r| met(r))
                .map(|r| grown_perimeter(r, grown))
                .sum();
            (d + 1.5 * sum, sum)
        }
        Bound::Bug2 => {
            let crossings = |r: &Rect| {
                if segment_rect_distance(s, t, r) < grown {
                    2.0
                } else {
                    0.0
                }
            };
            let sum: f64 = map
                .islands
                .iter()
                .map(|r| crossings(r) * grown_perimeter(r, grown))
                .sum();
            (d + 0.5 * sum, sum)
        }
    }
}

/// What went wrong on one map.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Failure {
    /// A reachable goal not reached.
    Missed,
    /// An unreachable goal not reported `unreachable`.
    Unreported,
    /// The path longer than the bound.
    OverBound,
}

/// One algorithm's counts over the maps.
#[derive(Debug, Default)]
struct Tally {
    maps: usize,
    reachable: usize,
    unreachable_maps: usize,
    unsure: usize,
    goal: usize,
    unreachable: usize,
    /// Runs whose bound counted at least one obstacle.
    bounded: usize,
    /// Cycles of the longest run that reached the goal.
    longest_goal: u64,
    worst_ratio: f64,
    worst_seed: u64,
    /// Seeds, what went wrong, and how.
    failures: Vec<(Failure, String)>,
}

impl Tally {
    fn count(&self, f: Failure) -> usize {
        self.failures.iter().filter(|(g, _)| *g == f).count()
    }
}

/// Runs `kind` with the car of `params` on every map and counts.
fn check(kind: AlgorithmKind, params: &Params) -> Tally {
    let bound = bound_for(kind);
    let mut tally = Tally::default();
    for seed in 0..MAPS {
        let map = island_map(seed, kind, params);
        let verdict = reach_scenario(&map.scenario).expect("S and T on the map").verdict;
        let r = run(map.scenario.clone());
        assert_no_overlap(&r.scenario.map, &r.trace, &r.scenario.params);
        let outcome = r.report.outcome;
        tally.maps += 1;
        tally.goal += usize::from(outcome == Outcome::Goal);
        if outcome == Outcome::Goal {
            tally.longest_goal = tally.longest_goal.max(r.report.steps);
        }
        tally.unreachable += usize::from(outcome == Outcome::Unreachable);
        match verdict {
            Reachable::Yes => {
                tally.reachable += 1;
                if outcome != Outcome::Goal {
                    let what = format!("seed {seed}: reachable, ended {}", outcome.name());
                    tally.failures.push((Failure::Missed, what));
                    continue;
                }
                let Some(bound) = bound else { continue };
                let (length, points) = path(&r.trace);
                let (limit, obstacles) = bound_of(bound, &map, &points);
                let ratio = length / limit;
                if obstacles > 0.0 {
                    tally.bounded += 1;
                    if ratio > tally.worst_ratio {
                        (tally.worst_ratio, tally.worst_seed) = (ratio, seed);
                    }
                }
                if ratio > 1.0 {
                    let what = format!("seed {seed}: path {length:.1} > bound {limit:.1}");
                    tally.failures.push((Failure::OverBound, what));
                }
            }
            Reachable::No => {
                tally.unreachable_maps += 1;
                assert_ne!(
                    outcome,
                    Outcome::Goal,
                    "{} seed {seed}: reached an unreachable goal",
                    kind.name()
                );
                if outcome != Outcome::Unreachable {
                    let what = format!("seed {seed}: unreachable, ended {}", outcome.name());
                    tally.failures.push((Failure::Unreported, what));
                }
            }
            Reachable::Unsure => tally.unsure += 1,
        }
    }
    tally
}

/// The bound `kind` promises, if it promises one here.
fn bound_for(kind: AlgorithmKind) -> Option<Bound> {
    match kind {
        AlgorithmKind::Bug1 => Some(Bound::Bug1),
        AlgorithmKind::Bug2 => Some(Bound::Bug2),
        _ => None,
    }
}

/// One algorithm's line of the table.
fn row(kind: AlgorithmKind, t: &Tally) -> String {
    let worst = if bound_for(kind).is_some() {
        format!("{:.3} (seed {}, {} runs)", t.worst_ratio, t.worst_seed, t.bounded)
    } else {
        "-".to_string()
    };
    format!(
        "{:<9} {:>4} {:>9} {:>4} {:>6} | {:>4} {:>11} {:>7} | {:>6} {:>10} {:>10} | {worst}",
        kind.name(),
        t.maps,
        t.reachable,
        t.unreachable_maps,
        t.unsure,
        t.goal,
        t.unreachable,
        t.longest_goal,
        t.count(Failure::Missed),
        t.count(Failure::Unreported),
        t.count(Failure::OverBound),
    )
}

/// Every algorithm of [`COMPLETE`] with the car of `params`, one thread
/// each (the runs are independent); prints the table and every failure.
fn check_all(params: &Params) -> Vec<Tally> {
    let tallies: Vec<Tally> = std::thread::scope(|scope| {
        let handles: Vec<_> = COMPLETE
            .iter()
            .map(|&kind| scope.spawn(move || check(kind, params)))
            .collect();
        handles.into_iter().map(|h| h.join().expect("no panic")).collect()
    });
    eprintln!(
        "car {} x {}, {MAPS} maps: algorithm maps reachable no unsure | goal unreachable longest | missed unreported over-bound | worst path/bound",
        params.car_length, params.car_width
    );
    for (&kind, t) in COMPLETE.iter().zip(&tallies) {
        eprintln!("{}", row(kind, t));
    }
    for (&kind, t) in COMPLETE.iter().zip(&tallies) {
        for (_, f) in &t.failures {
            eprintln!("  {} {f}", kind.name());
        }
    }
    tallies
}

/// Runs every algorithm of [`COMPLETE`] with the car of `params` and
/// asserts that none misses a reachable goal, leaves an unreachable one
/// unreported, or drives past its bound.
fn assert_none_fails(params: &Params) {
    let tallies = check_all(params);
    for (&kind, t) in COMPLETE.iter().zip(&tallies) {
        let first = t.failures.first().map_or(String::new(), |(_, f)| f.clone());
        assert!(
            t.failures.is_empty(),
            "{}: {} missed, {} unreported, {} over the bound; first: {first}",
            kind.name(),
            t.count(Failure::Missed),
            t.count(Failure::Unreported),
            t.count(Failure::OverBound),
        );
        // The maps test something: both verdicts occur, and the bounds
        // count obstacles on some runs.
        assert!(t.reachable > 0 && t.unreachable_maps > 0, "{}", kind.name());
        assert!(bound_for(kind).is_none() || t.bounded > 0, "{}", kind.name());
    }
}

#[test]
fn the_complete_algorithms_keep_their_guarantees() {
    assert_none_fails(&point_car_params());
}

#[test]
fn segment_rect_distance_by_hand() {
    let r = (0.0, 10.0, 0.0, 10.0);
    // Crossing, touching, beside, and past a corner.
    assert_eq!(
        segment_rect_distance(Point::new(-5.0, 5.0), Point::new(15.0, 5.0), &r),
        0.0
    );
    assert_eq!(
        segment_rect_distance(Point::new(-5.0, 10.0), Point::new(15.0, 10.0), &r),
        0.0
    );
    assert_eq!(
        segment_rect_distance(Point::new(-5.0, 13.0), Point::new(15.0, 13.0), &r),
        3.0
    );
    let d = segment_rect_distance(Point::new(12.0, 16.0), Point::new(16.0, 12.0), &r);
    // (10, 10) lies 8 / √2 from the line x + y = 28, beside the segment.
    assert!((d - 4.0 * 2f64.sqrt()).abs() < 1e-9, "{d}");
    assert!((grown_perimeter(&r, 1.0) - (40.0 + 2.0 * PI)).abs() < 1e-12);
}
