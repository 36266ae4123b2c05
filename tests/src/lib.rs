//! Shared fixtures for bugsim's workspace scenario tests: the shipped maps,
//! the standard scenarios on them, traced runs, the random maps, the island
//! maps of the guarantees suite, and an
//! independent overlap checker.

pub mod checker;
pub mod families;
pub mod islands;
pub mod random;

use std::path::{Path, PathBuf};

use bug_core::io::load_image_map;
use bug_core::prelude::*;

/// The repository root.
pub fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_else(|| PathBuf::from("."))
}

/// `maps/` of the repository.
pub fn maps_dir() -> PathBuf {
    repo_root().join("maps")
}

/// `../shared/data` beside the repository, when present.
pub fn shared_data() -> Option<PathBuf> {
    let p = repo_root().join("../shared/data");
    p.is_dir().then_some(p)
}

/// Loads `maps/<name>.png`.
pub fn load_map(name: &str) -> OccupancyGrid {
    let path = maps_dir().join(format!("{name}.png"));
    load_image_map(&path).unwrap_or_else(|e| panic!("{e}"))
}

/// Names of the small test maps (400 × 240; start (60, 120) heading 0°,
/// goal (340, 120)).
pub const TEST_MAPS: &[&str] = &[
    "empty",
    "single_box",
    "wall_gap",
    "pocket",
    "u_trap",
    "enclosed_goal",
    "narrow_slit",
    "cluttered",
];

/// Start and goal of the standard scenario on map `name`: the default map
/// uses (120, 200) → (400, 200), the test maps (60, 120) → (340, 120); both
/// 280 apart, the patent's walk distance.
pub fn standard_start_goal(name: &str) -> (Pose, Point) {
    if name == "default" {
        (Pose::new(120.0, 200.0, 0.0), Point::new(400.0, 200.0))
    } else {
        (Pose::new(60.0, 120.0, 0.0), Point::new(340.0, 120.0))
    }
}

/// The standard scenario on `name` with the patent defaults but `step`.
pub fn standard_scenario(name: &str, algorithm: AlgorithmKind, step: f64) -> Scenario {
    let (start, goal) = standard_start_goal(name);
    let params = Params {
        step,
        ..Params::default()
    };
    Scenario::new(load_map(name), start, goal, params, algorithm)
}

/// A finished run: its report, its trace and the scenario it ran.
#[derive(Debug, Clone)]
pub struct Run {
    /// The run's report.
    pub report: Report,
    /// Every step's pose and mode.
    pub trace: Trace,
    /// The scenario as given.
    pub scenario: Scenario,
}

/// Runs `scenario` to its end, tracing every step.
pub fn run(scenario: Scenario) -> Run {
    let mut sim = Simulation::new(scenario.clone()).expect("valid scenario").with_trace();
    let report = sim.run();
    let trace = sim.trace().cloned().expect("traced");
    Run {
        report,
        trace,
        scenario,
    }
}

/// No step both moves and turns, and the mode says which one it did.
pub fn assert_piecewise_straight(trace: &Trace) {
    for w in trace.rows.windows(2) {
        let (a, b) = (w[0].pose, w[1].pose);
        let moved = a.x != b.x || a.y != b.y;
        let turned = a.theta != b.theta;
        assert!(!(moved && turned), "step {} both moves and turns", w[1].step);
        match w[1].mode {
            Mode::Align | Mode::AvoidTurn | Mode::ApproachTurn => {
                assert!(!moved, "step {}: {} moved", w[1].step, w[1].mode.name())
            }
            Mode::GoToGoal | Mode::Straight => assert!(!turned, "step {}: {} turned", w[1].step, w[1].mode.name()),
            Mode::Stopped => assert!(!moved && !turned, "step {}: stopped but changed", w[1].step),
            other => panic!("step {}: a point-turn vehicle has no mode {}", w[1].step, other.name()),
        }
    }
}
