//! Polyline Bug (issue 3) on the shipped maps, with the patent's step 0.02
//! and with step 1.0. Each run's outcome is checked against the map's
//! geometry, every traced pose against the independent overlap checker,
//! and the trace for being piecewise straight. Random rectangle maps come
//! last.
//!
//! First hit points are computed by hand: the car starts on the obstacle's
//! axis heading at it, so Dscs (radius 24) first touches the face at
//! x_face − 24 (the car stops within a quarter step of the touch).

extern crate alloc;

use alloc::collections::BTreeMap;
use core::cell::RefCell;

use bug_core::prelude::*;
use bug_tests::checker::assert_no_overlap;
use bug_tests::random::random_scenario;
use bug_tests::{Run, TEST_MAPS, assert_piecewise_straight, run, standard_scenario, standard_start_goal};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};

/// The patent's step (distance per sensor reading).
const PATENT_STEP: f64 = 0.02;

fn run_map(name: &str, step: f64) -> Run {
    run(standard_scenario(name, AlgorithmKind::PolylineBug, step))
}

/// Checks every run must pass, whatever the map: no overlap, a piecewise
/// straight trace, every leave a margin closer to T than the one before.
fn assert_sound(name: &str, r: &Run) {
    assert_no_overlap(&r.scenario.map, &r.trace, &r.scenario.params);
    assert_piecewise_straight(&r.trace);
    let o = r.report.outcome;
    assert!(
        !matches!(o, Outcome::Collision | Outcome::StepLimit),
        "{name}: ended {}",
        o.name()
    );
    let goal = r.scenario.goal;
    let d = |p: &[f64; 2]| ((p[0] - goal.x).powi(2) + (p[1] - goal.y).powi(2)).sqrt();
    for w in r.report.leaves.windows(2) {
        assert!(
            d(&w[1]) <= d(&w[0]) - r.scenario.params.leave_margin + 1e-9,
            "{name}: leave {:?} not closer than {:?}",
            w[1],
            w[0]
        );
    }
    // A leave always ends a following that a hit started.
    assert!(
        r.report.leaves.len() <= r.report.hits.len(),
        "{name}: more leaves than hits"
    );
}

/// The first hit lies where Dscs meets the face at `face_x`, on the start's axis.
fn assert_first_hit(name: &str, r: &Run, face_x: f64) {
    let (start, _) = standard_start_goal(name);
    let h = r.report.hits.first().unwrap_or_else(|| panic!("{name}: no hit"));
    let step = r.scenario.params.step;
    let expect = face_x - r.scenario.params.small_arc_radius;
    assert!(
        (h[0] - expect).abs() <= 0.25 * step + 1e-6 && (h[1] - start.y).abs() < 1e-6,
        "{name}: first hit {h:?}, expected ({expect}, {})",
        start.y
    );
}

/// The maps where the car must arrive after going round something, with
/// the x of the face it meets first.
const DETOURS: &[(&str, f64)] = &[
    ("single_box", 170.0),
    ("wall_gap", 190.0),
    ("pocket", 223.0),
    ("cluttered", 110.0),
    ("default", 190.0),
];

fn check_map(name: &str, step: f64) -> Report {
    let r = run_map(name, step);
    assert_sound(name, &r);
    let rep = &r.report;
    let o = rep.outcome;
    match name {
        "empty" => {
            assert_eq!(o, Outcome::Goal);
            assert!((rep.path_length - 280.0).abs() < 1.0, "{}", rep.path_length);
            assert!(rep.hits.is_empty() && rep.leaves.is_empty());
        }
        // The slit (34 wide at y 128..162) is narrower than the Dscs
        // diameter 48 but wider than the body's corridor (24 + 2 × 2); the
        // wall spans the whole height, so reaching T means threading the
        // slit, and the overlap checker (assert_sound) says it was done
        // without touching its sides.
        "narrow_slit" => {
            assert_eq!(o, Outcome::Goal);
            assert_first_hit(name, &r, 190.0);
        }
        "u_trap" => {
            assert!(matches!(o, Outcome::Goal | Outcome::Unreachable), "{}", o.name());
            assert_first_hit(name, &r, 245.0);
        }
        "enclosed_goal" => {
            assert_eq!(o, Outcome::Unreachable);
            assert_first_hit(name, &r, 290.0);
            assert!(rep.leaves.is_empty());
        }
        _ => {
            let &(_, face) = DETOURS.iter().find(|(n, _)| *n == name).expect("known map");
            assert_eq!(o, Outcome::Goal, "{name}");
            assert!(!rep.hits.is_empty() && !rep.leaves.is_empty(), "{name}: {rep:?}");
            assert_first_hit(name, &r, face);
        }
    }
    rep.clone()
}

macro_rules! map_tests {
    ($($fast:ident, $patent:ident: $name:expr;)*) => {
        $(
            #[test]
            fn $fast() {
                check_map($name, 1.0);
            }

            /// With the patent's defaults (step 0.02): 50 times the cycles.
            #[test]
            fn $patent() {
                check_map($name, PATENT_STEP);
            }
        )*
    };
}

map_tests! {
    empty_step_1, empty_patent_step: "empty";
    single_box_step_1, single_box_patent_step: "single_box";
    wall_gap_step_1, wall_gap_patent_step: "wall_gap";
    pocket_step_1, pocket_patent_step: "pocket";
    u_trap_step_1, u_trap_patent_step: "u_trap";
    enclosed_goal_step_1, enclosed_goal_patent_step: "enclosed_goal";
    narrow_slit_step_1, narrow_slit_patent_step: "narrow_slit";
    cluttered_step_1, cluttered_patent_step: "cluttered";
    default_step_1, default_patent_step: "default";
}

#[test]
fn every_test_map_is_covered() {
    for name in TEST_MAPS {
        assert!(
            ["empty", "u_trap", "enclosed_goal", "narrow_slit"].contains(name)
                || DETOURS.iter().any(|(n, _)| n == name),
            "{name} has no expectation"
        );
    }
}

#[test]
fn same_scenario_gives_the_same_run() {
    let a = run_map("single_box", 1.0);
    let b = run_map("single_box", 1.0);
    assert_eq!(a.report, b.report);
    assert_eq!(a.trace, b.trace);
}

/// 500 random maps: every run ends in `goal`, `unreachable` or `stuck`
/// within the step limit, never in a collision, and no traced pose
/// overlaps an obstacle. The share reaching the goal is printed (run with
/// `--nocapture`) and must stay above 85%, a guard against regressions.
#[test]
fn random_rectangle_maps_end_well_and_never_collide() {
    let config = Config {
        cases: 500,
        failure_persistence: None,
        ..Config::default()
    };
    let mut runner = TestRunner::new_with_rng(config, TestRng::deterministic_rng(RngAlgorithm::ChaCha));
    let outcomes = RefCell::new(BTreeMap::<&'static str, u32>::new());
    let result = runner.run(&random_scenario(AlgorithmKind::PolylineBug), |scenario| {
        let r = run(scenario);
        let o = r.report.outcome;
        *outcomes.borrow_mut().entry(o.name()).or_default() += 1;
        prop_assert!(
            matches!(o, Outcome::Goal | Outcome::Unreachable | Outcome::Stuck),
            "ended {} after {} steps",
            o.name(),
            r.report.steps
        );
        prop_assert!(r.report.steps < r.scenario.params.max_steps);
        assert_no_overlap(&r.scenario.map, &r.trace, &r.scenario.params);
        assert_piecewise_straight(&r.trace);
        Ok(())
    });
    result.expect("every random map ends well");
    let outcomes = outcomes.into_inner();
    let total: u32 = outcomes.values().sum();
    let goal = outcomes.get("goal").copied().unwrap_or(0);
    let share = f64::from(goal) / f64::from(total);
    println!(
        "polyline-bug on {total} random maps: {outcomes:?}, goal share {:.1}%",
        100.0 * share
    );
    assert_eq!(total, 500);
    assert!(share > 0.85, "goal share {share:.3} ({outcomes:?})");
}
