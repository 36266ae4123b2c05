//! The state behind `window.bugsim`, persistence across a reload, and the
//! default scenario run as `bugsim run` runs it.

use bug_core::prelude::*;
use bug_web::Action;
use bug_web::{BugApp, Document};

use crate::common::*;
use eframe::App as _;

#[test]
fn state_reports_the_fields_the_api_promises() {
    let mut app = BugApp::default();
    let s: serde_json::Value = serde_json::from_str(&app.api_state_json()).expect("json");
    for key in [
        "algorithm",
        "algorithms",
        "running",
        "steps",
        "path_length",
        "mode",
        "outcome",
        "map",
    ] {
        assert!(s.get(key).is_some(), "state() has {key}");
    }
    assert_eq!(s["map"]["width"], 640);
    assert_eq!(s["map"]["height"], 400);
    assert_eq!(s["outcome"], serde_json::Value::Null);
    assert_eq!(s["running"], false);

    app.api_set_algorithm("go-to-goal").expect("known");
    assert_eq!(app.api_state().algorithm, "go-to-goal");
    let e = app.api_set_algorithm("warp").expect_err("unknown");
    assert!(e.starts_with("unknown algorithm 'warp' (known: "), "{e}");
    app.apply(Action::Start).expect("runs");
    assert!(app.api_state().running);
    assert_eq!(app.api_state().outcome, None, "null while running");
    app.apply(Action::Stop).expect("stops");
    assert!(!app.api_state().running);
    app.apply(Action::Reset).expect("resets");
    assert_eq!(app.api_state().steps, 0);
}

#[test]
fn scenario_and_load_scenario_round_trip_and_bad_json_changes_nothing() {
    let mut doc = Document::default();
    doc.params.rho = 1.7;
    doc.map.edit(|e| e.fill_rect(300, 100, 320, 140, true));
    let load = |json: String| Action::LoadScenario {
        name: "api".into(),
        json,
    };
    let mut other = BugApp::default();
    other.apply(load(doc.to_json())).expect("loads");
    assert_eq!(other.doc(), &doc);
    let before = other.doc().clone();
    assert!(other.apply(load("{\"format\": 3}".into())).is_err());
    let mut bad = doc.to_file();
    bad.params.rho = 0.2;
    let e = other
        .apply(load(serde_json::to_string(&bad).expect("json")))
        .expect_err("invalid parameter");
    assert_eq!(
        e,
        "api: invalid parameter: rho = 0.2 is out of range: must be greater than 1"
    );
    assert_eq!(other.doc(), &before, "nothing changed");
}

#[test]
fn map_params_and_marks_survive_a_reload() {
    let mut h = harness();
    apply(&mut h, Action::SelectTool(bug_web::tools::Tool::Rectangle));
    drag_world(&mut h, Point::new(200.0, 300.0), Point::new(260.0, 260.0));
    let mut params = h.state().doc().params.clone();
    params.sensor_range = 120.0;
    apply(&mut h, Action::SetParams(params));
    apply(
        &mut h,
        Action::AddMark(bug_web::Mark {
            x: 10.0,
            y: 20.0,
            label: "dock".into(),
        }),
    );
    apply(&mut h, Action::ZoomIn);
    let mut storage = MemoryStorage::default();
    h.state_mut().save(&mut storage);
    let mut reloaded = BugApp::default();
    reloaded.restore(&storage);
    assert_eq!(reloaded.doc(), h.state().doc());
    assert_eq!(reloaded.settings(), h.state().settings());
    assert_eq!(reloaded.settings().view.zoom, 1.25);
    assert_eq!(reloaded.doc().params.sensor_range, 120.0);
    assert!(reloaded.doc().map.is_occupied_at(Point::new(230.0, 280.0)));

    // A damaged store is reported, and the default scenario opens.
    storage.0.insert(bug_web::app::DOCUMENT_KEY.into(), "{ not json".into());
    let mut damaged = BugApp::default();
    damaged.restore(&storage);
    assert_eq!(damaged.doc(), &Document::default());
    assert!(
        damaged
            .notices()
            .last_error()
            .is_some_and(|e| e.contains("could not be restored"))
    );
}

/// The default scenario exactly as `bugsim run --map maps/default.png
/// --algo NAME --start 120,200,0 --goal 400,200` builds it.
fn cli_scenario(kind: AlgorithmKind) -> Scenario {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../maps/default.png");
    let map = bug_core::io::load_map_file(std::path::Path::new(path)).expect("default map");
    let start = Pose::new(120.0, 200.0, 0.0_f64.to_radians());
    Scenario::new(map, start, Point::new(400.0, 200.0), Params::default(), kind)
}

#[test]
fn the_default_scenario_is_the_cli_default_scenario() {
    for &kind in AlgorithmKind::ALL {
        let mut app = BugApp::default();
        app.api_set_algorithm(kind.name()).expect("known");
        assert_eq!(app.doc().scenario(), cli_scenario(kind), "{}", kind.name());
    }
}

#[test]
fn the_gui_run_of_the_default_scenario_equals_the_engine_run() {
    // Stepping frame by frame gives the report a single `run` gives.
    let kind = AlgorithmKind::GoToGoal;
    let mut app = BugApp::default();
    app.api_set_algorithm(kind.name()).expect("known");
    let speed = bug_web::run::Speed {
        steps_per_frame: 997,
        max: false,
    };
    app.apply(Action::SetSpeed(speed)).expect("speed");
    app.apply(Action::Start).expect("runs");
    while app.advance_run() > 0 {}
    let want = Simulation::new(cli_scenario(kind)).expect("valid").run();
    let s = app.api_state();
    assert_eq!(s.outcome.as_deref(), Some(want.outcome.name()));
    assert_eq!(s.steps, want.steps);
    assert_eq!(s.path_length, want.path_length);
}
