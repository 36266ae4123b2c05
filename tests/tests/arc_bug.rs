//! Arc Bug (issue 4) on the shipped maps with step 1.0 and the patent's
//! step 0.02: outcomes, the independent overlap checker on every traced
//! pose, car-like motion (reversing included), the narrow slit beside
//! polyline Bug, the tentacle block by hand, the turning radius's effect,
//! and 500 random rectangle maps (the same maps as polyline Bug's suite,
//! both algorithms side by side).
//!
//! With the patent's R_min = 60 some maps leave no forward way on: in
//! cluttered the start is 35 in front of a box, less than the 58.6 a car
//! needs to turn away from it; in u_trap and enclosed_goal the car meets
//! pockets narrower than its U-turn, 2·√((R + W/2)² + (L/2)²) = 147. The
//! car reverses there (multi-point turns, see the module documentation of
//! `bug_core::algorithms::arc_bug`), so no map ends `stuck`.

extern crate alloc;

use alloc::collections::BTreeMap;
use core::cell::RefCell;
use std::time::Instant;

use bug_core::algorithms::arc_bug::car_path_to_point;
use bug_core::antenna::AntennaShape;
use bug_core::collision::Body;
use bug_core::geom::wrap_angle;
use bug_core::prelude::*;
use bug_core::tentacle::{TentacleSet, predict};
use bug_tests::checker::assert_no_overlap;
use bug_tests::random::random_scenario;
use bug_tests::{Run, TEST_MAPS, run, standard_scenario, standard_start_goal};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};

/// The patent's step (distance per sensor reading).
const PATENT_STEP: f64 = 0.02;
/// Relative tolerance on curvature measured from the trace. A step along a
/// circle of radius r that turns the heading by Δθ has the chord
/// 2r·sin(|Δθ|/2), so κ = 2·sin(|Δθ|/2)/chord is its curvature exactly; the
/// tolerance only covers floating-point rounding.
const CURVATURE_TOLERANCE: f64 = 1e-9;

fn run_map(name: &str, step: f64) -> Run {
    run(standard_scenario(name, AlgorithmKind::ArcBug, step))
}

/// Tolerance on the direction of a step's chord: for a step along a
/// circle the chord points along θ + Δθ/2 (forwards) or its opposite
/// (backwards), exactly but for rounding.
const CHORD_TOLERANCE: f64 = 1e-6;

/// Every traced step moves (no turn on the spot) along a circle of radius
/// at least R_min, forwards or backwards: κ = 2·sin(|Δθ|/2) / chord ≤ (1 +
/// tolerance)/R_min, and the chord points along θ + Δθ/2 or against it (no
/// sideways slip). Returns the number of reversing steps.
fn assert_car_like(trace: &Trace, params: &Params) -> usize {
    let kappa_max = (1.0 + CURVATURE_TOLERANCE) / params.min_turn_radius;
    let mut reversing = 0;
    for w in trace.rows.windows(2) {
        let (a, b) = (w[0].pose, w[1].pose);
        if w[1].mode == Mode::Stopped && a == b {
            continue;
        }
        let (dx, dy) = (b.x - a.x, b.y - a.y);
        let chord = (dx * dx + dy * dy).sqrt();
        assert!(chord > 0.0, "step {} does not move ({})", w[1].step, w[1].mode.name());
        let turn = wrap_angle(b.theta - a.theta);
        let kappa = 2.0 * (turn.abs() / 2.0).sin() / chord;
        assert!(kappa <= kappa_max, "step {}: curvature {kappa} > 1/R_min", w[1].step);
        let off = wrap_angle(dy.atan2(dx) - (a.theta + turn / 2.0));
        let backwards = off.abs() > core::f64::consts::FRAC_PI_2;
        let slip = if backwards {
            core::f64::consts::PI - off.abs()
        } else {
            off.abs()
        };
        assert!(
            slip < CHORD_TOLERANCE,
            "step {} slips sideways by {slip} rad",
            w[1].step
        );
        reversing += usize::from(backwards);
        assert_ne!(w[1].mode, Mode::Align, "step {} aligns on the spot", w[1].step);
    }
    reversing
}

/// The checks every scenario run gets; returns the reversing steps.
fn assert_sound(name: &str, r: &Run) -> usize {
    assert_no_overlap(&r.scenario.map, &r.trace, &r.scenario.params);
    assert!(r.report.min_clearance > 0.0, "{name}: touched an obstacle");
    let o = r.report.outcome;
    assert!(
        !matches!(o, Outcome::Collision | Outcome::StepLimit | Outcome::Stuck),
        "{name}: ended {}",
        o.name()
    );
    assert_car_like(&r.trace, &r.scenario.params)
}

fn check_map(name: &str, step: f64) -> Report {
    let r = run_map(name, step);
    let reversing = assert_sound(name, &r);
    let rep = &r.report;
    let (start, goal) = standard_start_goal(name);
    let straight = (goal - start.position()).norm();
    match name {
        "empty" => {
            assert_eq!(rep.outcome, Outcome::Goal);
            assert!((rep.path_length - straight).abs() < 1.0, "{}", rep.path_length);
            assert!(rep.hits.is_empty() && rep.leaves.is_empty());
        }
        "narrow_slit" => {
            assert_eq!(rep.outcome, Outcome::Goal);
            let y = crossing_y(&r.trace, 198.0).expect("crosses the wall's middle");
            assert!(SLIT.contains(&y), "crosses at y = {y}");
        }
        "single_box" | "wall_gap" | "pocket" | "cluttered" | "default" => {
            assert_eq!(rep.outcome, Outcome::Goal, "{name}");
            assert!(!rep.hits.is_empty() && !rep.leaves.is_empty(), "{name}: {rep:?}");
            assert!(
                rep.path_length > straight,
                "{name}: a detour is longer than the straight line"
            );
            if name == "cluttered" {
                // 35 in front of the box at the start, it must back up.
                assert!(reversing > 0, "cluttered: no reversing step");
            }
        }
        "u_trap" => {
            assert!(
                matches!(rep.outcome, Outcome::Goal | Outcome::Unreachable),
                "{}",
                rep.outcome.name()
            );
            assert!(!rep.hits.is_empty());
        }
        "enclosed_goal" => {
            assert_eq!(rep.outcome, Outcome::Unreachable);
            assert!(!rep.hits.is_empty());
        }
        other => panic!("no expectation for map {other}"),
    }
    rep.clone()
}

macro_rules! map_tests {
    ($($name:literal => $fast:ident, $patent:ident;)*) => {
        $(
            #[test]
            fn $fast() {
                check_map($name, 1.0);
            }

            #[test]
            fn $patent() {
                check_map($name, PATENT_STEP);
            }
        )*
    };
}

map_tests! {
    "empty" => empty_step_1, empty_patent_step;
    "single_box" => single_box_step_1, single_box_patent_step;
    "wall_gap" => wall_gap_step_1, wall_gap_patent_step;
    "pocket" => pocket_step_1, pocket_patent_step;
    "u_trap" => u_trap_step_1, u_trap_patent_step;
    "enclosed_goal" => enclosed_goal_step_1, enclosed_goal_patent_step;
    "narrow_slit" => narrow_slit_step_1, narrow_slit_patent_step;
    "cluttered" => cluttered_step_1, cluttered_patent_step;
    "default" => default_step_1, default_patent_step;
}

#[test]
fn every_test_map_is_covered() {
    // `check_map` panics on a map it has no expectation for.
    let covered = [
        "empty",
        "single_box",
        "wall_gap",
        "pocket",
        "u_trap",
        "enclosed_goal",
        "narrow_slit",
        "cluttered",
    ];
    for name in TEST_MAPS {
        assert!(covered.contains(name), "{name} has no test");
    }
}

#[test]
fn same_scenario_gives_the_same_run() {
    let a = run_map("default", 1.0);
    let b = run_map("default", 1.0);
    assert_eq!(a.report, b.report);
    assert_eq!(a.trace, b.trace);
}

/// Where the trace crosses the vertical line x = `x`, first.
fn crossing_y(trace: &Trace, x: f64) -> Option<f64> {
    trace.rows.windows(2).find_map(|w| {
        let (a, b) = (w[0].pose, w[1].pose);
        (a.x < x && b.x >= x).then(|| a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x))
    })
}

/// The slit of maps/narrow_slit.png: y ∈ [128, 162] in the wall x ∈ [190,
/// 206], 34 wide = 1.4 × the car's 24, its middle 25 above the S–T line.
const SLIT: core::ops::Range<f64> = 128.0..162.0;

#[test]
fn narrow_slit_is_threaded_by_both_patent_algorithms() {
    // The wall spans the whole height, so the slit is the only way. Drecb
    // (38) touches both of its edges; the tentacles' body prediction shows
    // that the 25-wide planning body passes. Polyline Bug, which counts only
    // the body's corridor (24 + 2 × 2) while following since issue 12,
    // threads it too.
    for step in [1.0, PATENT_STEP] {
        let r = run_map("narrow_slit", step);
        assert_sound("narrow_slit", &r);
        assert_eq!(r.report.outcome, Outcome::Goal);
        let y = crossing_y(&r.trace, 198.0).expect("crosses the wall's middle");
        assert!(SLIT.contains(&y), "crosses at y = {y}");
        // Through the slit the detour is short: within 2 % of the polygon
        // from S to the slit's middle and on to T, 2 · √(140² + 25²) = 284.4
        // (the car rounds its corners).
        let bound = 1.02 * 2.0 * (140.0f64.powi(2) + 25.0f64.powi(2)).sqrt();
        assert!(r.report.path_length < bound, "{}", r.report.path_length);
        let p = run(standard_scenario("narrow_slit", AlgorithmKind::PolylineBug, step));
        assert_no_overlap(&p.scenario.map, &p.trace, &p.scenario.params);
        assert_eq!(p.report.outcome, Outcome::Goal);
        let y = crossing_y(&p.trace, 198.0).expect("polyline Bug crosses the wall's middle");
        assert!(SLIT.contains(&y), "polyline Bug crosses at y = {y}");
    }
}

#[test]
fn tentacle_radii_follow_rho_for_the_patent_defaults() {
    let set = TentacleSet::from_params(&Params::default());
    // r_k = 60 · 1.3^k, k = 0 … 7, by hand.
    let radii = [60.0, 78.0, 101.4, 131.82, 171.366, 222.7758, 289.60854, 376.491102];
    assert_eq!(set.tentacles.len(), 16);
    for (k, r) in radii.iter().enumerate() {
        for side in [Side::Left, Side::Right] {
            let t = &set.tentacles[set.index(side, k)];
            assert_eq!(t.side, side);
            assert!((t.radius - r).abs() < 1e-9 * r, "k = {k}: {} vs {r}", t.radius);
            // 120 long, a sample every 2.
            assert_eq!(t.samples.len(), 60);
        }
    }
    // The tightest left tentacle's last sample, 120 along a circle of 60:
    // turned by 2 rad, at (60·sin 2, 60·(1 − cos 2)).
    let end = set.tentacles[0].samples[59];
    assert!((end.x - 60.0 * 2f64.sin()).abs() < 1e-9 && (end.y - 60.0 * (1.0 - 2f64.cos())).abs() < 1e-9);
    assert!((end.theta - 2.0).abs() < 1e-12);
}

/// The first sample arc length (multiples of `spacing`) strictly past `s`.
fn first_sample_after(s: f64, spacing: f64) -> f64 {
    spacing * ((s / spacing).floor() + 1.0)
}

#[test]
fn tentacle_prediction_of_single_points_matches_hand_computation() {
    // The tightest tentacles (R = 60, 60 long, samples every 2), Drecb
    // (65 × 38) and the body (30 × 24) of a car at (100, 50) heading 30°.
    let pose = Pose::new(100.0, 50.0, 30f64.to_radians());
    let set = TentacleSet::new(60.0, 1.3, 1, 60.0, 2.0);
    let drecb = AntennaShape::front_rectangle(65.0, 38.0);
    let body = Body::new(30.0, 24.0);
    let (hl, hw, half) = (15.0f64, 12.0f64, 19.0f64);
    // Turning left about (0, 60) of the car frame, a point at distance ρ and
    // bearing ψ from the centre is, after a turn φ, at (ρ·cos δ, 60 − ρ·sin δ)
    // with δ = φ − ψ.
    let polar = |x: f64, y: f64| ((x * x + (y - 60.0) * (y - 60.0)).sqrt(), (y - 60.0).atan2(x));
    let predict_at = |x: f64, y: f64| predict(&pose, &[pose.to_world(Point::new(x, y))], &set, &drecb, &body);

    // Dead ahead, 40 out. The body first reaches it when ρ·cos δ drops to
    // 15, at δ = acos(15/ρ), where 60 − ρ·sin δ is inside ±12; Drecb holds
    // it until then (δ < 90°): no clearing.
    let (rho, psi) = polar(40.0, 0.0);
    let enter = (hl / rho).acos();
    assert!((60.0 - rho * enter.sin()).abs() < hw);
    let hit = first_sample_after(60.0 * (enter + psi), 2.0);
    let p = predict_at(40.0, 0.0);
    assert_eq!(p[0].free_length, hit - 2.0);
    assert_eq!(p[0].clear_distance, None);
    assert_eq!(hit, 24.0);
    // The right tentacle is the mirror image.
    assert_eq!(p[0], p[1]);

    // 40 out and 15 to the right: it leaves Drecb through its right edge
    // when 60 − ρ·sin δ drops below −19; it never enters the body, which
    // it could only do with ρ·cos δ < 15, i.e. δ > acos(15/ρ), where it is
    // already more than 12 to the right.
    let (rho, psi) = polar(40.0, -15.0);
    assert!(60.0 - rho * (hl / rho).acos().sin() < -hw);
    let clear = first_sample_after(60.0 * (((60.0 + half) / rho).asin() + psi), 2.0);
    let p = predict_at(40.0, -15.0);
    assert_eq!(p[0].free_length, 60.0);
    assert_eq!(p[0].clear_distance, Some(clear));
    assert_eq!(clear, 8.0);
}

#[test]
fn tentacle_prediction_of_a_wall_matches_hand_computation() {
    // A dense wall of points across the heading at x = 70 (car frame). On the
    // tightest left tentacle the body's front-right corner (15, −12) leads:
    // it is at x = 72·sin φ + 15·cos φ after a turn φ, which reaches 70 at
    // φ* = asin(70/√(72² + 15²)) − atan(15/72).
    let pose = Pose::new(0.0, 0.0, 0.0);
    let wall: Vec<Point> = (-2000..=2000).map(|i| Point::new(70.0, f64::from(i) * 0.05)).collect();
    let set = TentacleSet::new(60.0, 1.3, 1, 120.0, 2.0);
    let drecb = AntennaShape::front_rectangle(65.0, 38.0);
    let phi = (70.0 / (72f64.powi(2) + 15f64.powi(2)).sqrt()).asin() - (15.0f64 / 72.0).atan();
    let hit = first_sample_after(60.0 * phi, 2.0);
    let p = predict(&pose, &wall, &set, &drecb, &Body::new(30.0, 24.0));
    assert_eq!(p[0].free_length, hit - 2.0);
    assert_eq!(hit, 64.0);
    // Drecb reaches x = 65 < 70 at the start: it holds nothing, clear at 0.
    assert_eq!(p[0].clear_distance, Some(0.0));
}

#[test]
fn car_path_to_a_point_is_the_dubins_turn_then_straight() {
    // From the origin heading +X with R = 60, a point 120 to the left is the
    // far end of a half circle: 60·π. A point straight ahead is just the
    // distance. A point 20 to the side lies inside that side's circle and is
    // reached round the other one: turn until the tangent, then straight.
    let o = Pose::new(0.0, 0.0, 0.0);
    assert!((car_path_to_point(&o, Point::new(0.0, 120.0), 60.0) - 60.0 * core::f64::consts::PI).abs() < 1e-9);
    assert!((car_path_to_point(&o, Point::new(50.0, 0.0), 60.0) - 50.0).abs() < 1e-9);
    // (0, 20): right circle centre (0, −60), 80 away; tangent √(80² − 60²);
    // the car turns clockwise from the top of the circle to where that
    // tangent leaves it.
    let (dc, r) = (80.0f64, 60.0f64);
    let tangent = (dc * dc - r * r).sqrt();
    let leave = core::f64::consts::FRAC_PI_2 + tangent.atan2(r);
    let turn = (core::f64::consts::FRAC_PI_2 - leave).rem_euclid(2.0 * core::f64::consts::PI);
    assert!((car_path_to_point(&o, Point::new(0.0, 20.0), 60.0) - (r * turn + tangent)).abs() < 1e-9);
}

#[test]
fn a_larger_turning_radius_turns_wider_around_the_same_box() {
    // A 60 × 60 box on the way from (100, 200) to (540, 200) in an open map.
    let mut map = OccupancyGrid::new(640, 400, 1.0, Vector::zeros()).expect("map");
    map.edit(|e| e.fill_rect(290, 170, 349, 229, true));
    let face = 290.0;
    let mut last: Option<(f64, f64)> = None;
    for radius in [60.0, 90.0, 120.0] {
        let params = Params {
            step: 1.0,
            min_turn_radius: radius,
            ..Params::default()
        };
        let scenario = Scenario::new(
            map.clone(),
            Pose::new(100.0, 200.0, 0.0),
            Point::new(540.0, 200.0),
            params,
            AlgorithmKind::ArcBug,
        );
        let r = run(scenario);
        assert_sound("box", &r);
        assert_eq!(r.report.outcome, Outcome::Goal, "R_min {radius}");
        // The avoid-turn starts earlier: the car needs √((R + 12.5)² + 15.5²)
        // − 15.5 ahead of its front to turn away.
        let hit = r.report.hits.first().expect("a hit point")[0];
        let room = ((radius + 12.5f64).powi(2) + 15.5f64.powi(2)).sqrt() - 15.5;
        assert!(face - hit >= room + 15.0, "R_min {radius}: hit at {hit}");
        // …and the tightest turn of the run is the tightest tentacle, R_min.
        let tightest = r
            .trace
            .rows
            .windows(2)
            .filter_map(|w| {
                let turn = wrap_angle(w[1].pose.theta - w[0].pose.theta).abs();
                (turn > 0.0).then(|| (w[1].pose.position() - w[0].pose.position()).norm() / turn)
            })
            .fold(f64::INFINITY, f64::min);
        assert!(
            (tightest / radius - 1.0).abs() < 0.01,
            "R_min {radius}: tightest {tightest}"
        );
        if let Some((h, t)) = last {
            assert!(hit < h && tightest > t, "R_min {radius} turns no wider");
        }
        last = Some((hit, tightest));
    }
}

/// Medians of path length and wall time of one algorithm's runs.
#[derive(Default)]
struct Runs {
    /// (path length, wall time in ms) of the runs that reached the goal.
    goal: Vec<(f64, f64)>,
    /// Wall time in ms of every run.
    time: Vec<f64>,
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v.get(v.len() / 2).copied().unwrap_or(f64::NAN)
}

/// Runs `scenario`, timed (a measurement printed for BENCHMARKS.md, never
/// asserted).
fn timed(scenario: Scenario, runs: &RefCell<Runs>) -> Run {
    let t = Instant::now();
    let r = run(scenario);
    let ms = t.elapsed().as_secs_f64() * 1e3;
    let mut runs = runs.borrow_mut();
    runs.time.push(ms);
    if r.report.outcome == Outcome::Goal {
        runs.goal.push((r.report.path_length, ms));
    }
    r
}

/// 500 random maps: every arc Bug run ends in `goal`, `unreachable` or
/// `stuck`, never in a collision or at the step limit, no traced pose
/// overlaps an obstacle and every step is car-like. polyline Bug runs on
/// each map too; both goal shares, the median path length over the runs
/// reaching the goal and the median wall time are printed (`--nocapture`).
/// The arc share must stay above 75 %, a guard against regressions.
#[test]
fn random_rectangle_maps_end_well_and_never_collide() {
    let config = Config {
        cases: 500,
        failure_persistence: None,
        ..Config::default()
    };
    let mut runner = TestRunner::new_with_rng(config, TestRng::deterministic_rng(RngAlgorithm::ChaCha));
    let outcomes = RefCell::new(BTreeMap::<(&'static str, &'static str), u32>::new());
    let (arc_runs, polyline_runs) = (RefCell::new(Runs::default()), RefCell::new(Runs::default()));
    let result = runner.run(&random_scenario(AlgorithmKind::ArcBug), |scenario| {
        let arc = timed(scenario.clone(), &arc_runs);
        let o = arc.report.outcome;
        prop_assert!(
            matches!(o, Outcome::Goal | Outcome::Unreachable | Outcome::Stuck),
            "ended {} after {} steps",
            o.name(),
            arc.report.steps
        );
        prop_assert!(arc.report.steps < arc.scenario.params.max_steps);
        assert_no_overlap(&arc.scenario.map, &arc.trace, &arc.scenario.params);
        assert_car_like(&arc.trace, &arc.scenario.params);
        let polyline = timed(
            Scenario {
                algorithm: AlgorithmKind::PolylineBug,
                ..scenario
            },
            &polyline_runs,
        );
        let mut counts = outcomes.borrow_mut();
        *counts.entry(("arc-bug", o.name())).or_default() += 1;
        *counts
            .entry(("polyline-bug", polyline.report.outcome.name()))
            .or_default() += 1;
        Ok(())
    });
    result.expect("every random map ends well");
    let outcomes = outcomes.into_inner();
    let share = |algo: &str| {
        let total: u32 = outcomes.iter().filter(|((a, _), _)| *a == algo).map(|(_, n)| n).sum();
        f64::from(outcomes.get(&(algo, "goal")).copied().unwrap_or(0)) / f64::from(total)
    };
    for (algo, runs) in [("arc-bug", arc_runs), ("polyline-bug", polyline_runs)] {
        let runs = runs.into_inner();
        let n = runs.goal.len();
        let (paths, goal_ms): (Vec<f64>, Vec<f64>) = runs.goal.into_iter().unzip();
        println!(
            "{algo} on 500 random maps: goal share {:.1}%; median path {:.1} and wall time {:.2} ms over \
             its {n} goal runs; median wall time {:.2} ms over all runs",
            100.0 * share(algo),
            median(paths),
            median(goal_ms),
            median(runs.time)
        );
    }
    println!("{outcomes:?}");
    assert!(
        share("arc-bug") > 0.75,
        "goal share {:.3} ({outcomes:?})",
        share("arc-bug")
    );
}
