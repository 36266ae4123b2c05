//! The patent-literal preset (issue 15 item 6) beside the default, checked
//! from the trace and the drawn geometry, not from the algorithm's state:
//! the literal arc Bug never backs up where the default does, stays off
//! every obstacle on every shipped map, and its rectangle antennae reach
//! `rect_antenna_length` past the body's front ([0106]) instead of past
//! its centre.

use bug_core::params::Preset;
use bug_core::prelude::*;
use bug_tests::checker::{assert_no_overlap, car_corners};
use bug_tests::{Run, TEST_MAPS, run, standard_scenario};

/// Steps whose displacement points against the heading (the chord of a
/// step along a circle points along θ + Δθ/2 when driven forwards).
fn backward_steps(trace: &Trace) -> usize {
    trace
        .rows
        .windows(2)
        .filter(|w| {
            let (a, b) = (w[0].pose, w[1].pose);
            let (dx, dy) = (b.x - a.x, b.y - a.y);
            let turn = bug_core::geom::wrap_angle(b.theta - a.theta);
            let along = dx * (a.theta + turn / 2.0).cos() + dy * (a.theta + turn / 2.0).sin();
            along < 0.0
        })
        .count()
}

fn run_with(name: &str, preset: Preset, step: f64) -> Run {
    let mut scenario = standard_scenario(name, AlgorithmKind::ArcBug, step);
    preset.apply(&mut scenario.params);
    run(scenario)
}

#[test]
fn the_literal_arc_bug_never_backs_up_where_the_default_does() {
    // cluttered: the start is 35 in front of a box, short of the 58.6 a
    // car needs to turn away, so the default backs up there.
    let default = run_with("cluttered", Preset::Default, 1.0);
    assert!(backward_steps(&default.trace) > 0, "the default reverses on cluttered");
    let literal = run_with("cluttered", Preset::PatentLiteral, 1.0);
    assert_eq!(backward_steps(&literal.trace), 0, "the literal preset never reverses");
    assert_no_overlap(&literal.scenario.map, &literal.trace, &literal.scenario.params);
    assert_ne!(literal.report.outcome, Outcome::Collision);
}

#[test]
fn the_literal_arc_bug_never_reverses_nor_touches_on_any_shipped_map() {
    for &name in TEST_MAPS.iter().chain(&["default"]) {
        let r = run_with(name, Preset::PatentLiteral, 1.0);
        assert_eq!(backward_steps(&r.trace), 0, "{name}: a backward step");
        assert_no_overlap(&r.scenario.map, &r.trace, &r.scenario.params);
        assert!(r.report.min_clearance > 0.0, "{name}: touched an obstacle");
        assert!(
            !matches!(r.report.outcome, Outcome::Collision | Outcome::StepLimit),
            "{name}: ended {}",
            r.report.outcome.name()
        );
    }
}

/// How far each drawn rectangle antenna reaches past the body's front,
/// measured along the heading of a car at heading 0 in the first frame.
fn reach_past_front(preset: Preset) -> Vec<f64> {
    let mut scenario = standard_scenario("empty", AlgorithmKind::ArcBug, 1.0);
    preset.apply(&mut scenario.params);
    let p = &scenario.params;
    let pose = scenario.start;
    assert_eq!(pose.theta, 0.0, "the standard start looks along +x");
    let front = car_corners(&pose, p.car_length, p.car_width)
        .iter()
        .map(|c| c.0)
        .fold(f64::NEG_INFINITY, f64::max);
    let frame = Simulation::new(scenario.clone()).expect("valid").frame();
    frame
        .antennae
        .iter()
        .map(|a| a.polygon.iter().map(|q| q.x).fold(f64::NEG_INFINITY, f64::max) - front)
        .collect()
}

#[test]
fn the_literal_antennae_reach_65_past_the_front_and_the_default_50() {
    for reach in reach_past_front(Preset::PatentLiteral) {
        assert!((reach - 65.0).abs() < 1e-9, "literal: {reach}");
    }
    for reach in reach_past_front(Preset::Default) {
        assert!((reach - 50.0).abs() < 1e-9, "default: {reach} (65 from the centre)");
    }
}

/// The drawbot shows every path about to be driven (issue 15 item 6
/// (e)): on cluttered the default car backs up, and the frames of those
/// cycles draw a path that starts at the car and runs behind it.
#[test]
fn the_drawbot_draws_the_reversing_arc_behind_the_car() {
    let scenario = standard_scenario("cluttered", AlgorithmKind::ArcBug, 1.0);
    let mut sim = Simulation::new(scenario).expect("valid");
    let mut behind = 0;
    for _ in 0..400 {
        if sim.step().is_some() {
            break;
        }
        let f = sim.frame();
        let Some(path) = f.tentacle else { continue };
        let (c, s) = (f.pose.theta.cos(), f.pose.theta.sin());
        let along = |p: &Point| (p.x - f.pose.x) * c + (p.y - f.pose.y) * s;
        if path.len() > 2 && path[1..].iter().all(|p| along(p) < 0.0) {
            behind += 1;
        }
    }
    assert!(behind > 0, "no frame drew a path behind the car");
}
