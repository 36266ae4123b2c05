//! The loop's own scenario: go to goal on the empty default-sized map.

use bug_core::prelude::*;
use bug_tests::checker::assert_no_overlap;

#[test]
fn go_to_goal_on_empty_map_walks_280_with_patent_defaults() {
    let map = OccupancyGrid::new(640, 400, 1.0, Vector::zeros()).expect("map");
    let params = Params::default();
    let start = Pose::new(120.0, 200.0, 0.5);
    let scenario = Scenario::with_walk(map.clone(), start, params.clone(), AlgorithmKind::GoToGoal).expect("scenario");
    // The goal 280 ahead, then a quarter turn of the start so the car must align first.
    let goal = scenario.goal;
    let scenario = Scenario::new(
        map.clone(),
        Pose::new(120.0, 200.0, 2.0),
        goal,
        params.clone(),
        AlgorithmKind::GoToGoal,
    );
    let mut sim = Simulation::new(scenario).expect("valid").with_trace();
    let report = sim.run();
    assert_eq!(report.outcome, Outcome::Goal);
    assert!((report.path_length - 280.0).abs() < 1.0, "{}", report.path_length);
    assert!(report.hits.is_empty() && report.leaves.is_empty());
    let trace = sim.trace().expect("traced");
    assert_no_overlap(&map, trace, &params);
    // Aligning came first, then straight driving only.
    let first_straight = trace.rows.iter().position(|r| r.mode == Mode::GoToGoal).expect("drove");
    assert!(
        trace.rows[..first_straight]
            .iter()
            .skip(1)
            .all(|r| r.mode == Mode::Align)
    );
}

#[test]
fn same_scenario_gives_identical_traces() {
    let map = OccupancyGrid::new(640, 400, 1.0, Vector::zeros()).expect("map");
    let params = Params {
        step: 0.5,
        ..Params::default()
    };
    let make = || {
        let s = Scenario::with_walk(
            map.clone(),
            Pose::new(100.0, 100.0, 0.3),
            params.clone(),
            AlgorithmKind::GoToGoal,
        )
        .expect("s");
        let mut sim = Simulation::new(s).expect("valid").with_trace();
        let report = sim.run();
        (report, sim.trace().cloned())
    };
    let (a, ta) = make();
    let (b, tb) = make();
    assert_eq!(a, b);
    assert_eq!(ta, tb);
}
