//! The state behind `window.bugsim`, persistence across a reload, and the
//! default scenario run as `bugsim run` runs it.

mod common;

use bug_core::prelude::*;
use bug_web::{BugApp, Document};
use common::*;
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
    app.start().expect("runs");
    assert!(app.api_state().running);
    assert_eq!(app.api_state().outcome, None, "null while running");
    app.stop();
    assert!(!app.api_state().running);
    app.reset();
    assert_eq!(app.api_state().steps, 0);
}

#[test]
fn scenario_and_load_scenario_round_trip_and_bad_json_changes_nothing() {
    let mut app = BugApp::default();
    app.doc.params.rho = 1.7;
    app.doc.map.edit(|e| e.fill_rect(300, 100, 320, 140, true));
    let json = app.doc.to_json();
    let mut other = BugApp::default();
    other.open_scenario_text("api", &json).expect("loads");
    assert_eq!(other.doc, app.doc);
    let before = other.doc.clone();
    assert!(other.open_scenario_text("api", "{\"format\": 3}").is_err());
    let mut bad = app.doc.to_file();
    bad.params.rho = 0.2;
    let e = other
        .open_scenario_text("api", &serde_json::to_string(&bad).expect("json"))
        .expect_err("invalid parameter");
    assert_eq!(
        e,
        "api: invalid parameter: rho = 0.2 is out of range: must be greater than 1"
    );
    assert_eq!(other.doc, before, "nothing changed");
}

#[test]
fn map_params_and_marks_survive_a_reload() {
    let mut h = harness();
    h.state_mut().settings.tool = bug_web::tools::Tool::Rectangle;
    frames(&mut h, 1);
    drag_world(&mut h, Point::new(200.0, 300.0), Point::new(260.0, 260.0));
    h.state_mut().doc.params.sensor_range = 120.0;
    h.state_mut().add_mark(bug_web::Mark {
        x: 10.0,
        y: 20.0,
        label: "dock".into(),
    });
    h.state_mut().settings.view.zoom = 2.0;
    let mut storage = MemoryStorage::default();
    h.state_mut().save(&mut storage);
    let mut reloaded = BugApp::default();
    reloaded.restore(&storage);
    assert_eq!(reloaded.doc, h.state().doc);
    assert_eq!(reloaded.settings, h.state().settings);
    assert!(reloaded.doc.map.is_occupied_at(Point::new(230.0, 280.0)));

    // A damaged store is reported, and the default scenario opens.
    storage.0.insert(bug_web::app::DOCUMENT_KEY.into(), "{ not json".into());
    let mut damaged = BugApp::default();
    damaged.restore(&storage);
    assert_eq!(damaged.doc, Document::default());
    assert!(
        damaged
            .notices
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
        assert_eq!(app.doc.scenario(), cli_scenario(kind), "{}", kind.name());
    }
}

#[test]
fn the_gui_run_of_the_default_scenario_equals_the_engine_run() {
    // Stepping frame by frame gives the report a single `run` gives.
    let kind = AlgorithmKind::GoToGoal;
    let mut app = BugApp::default();
    app.api_set_algorithm(kind.name()).expect("known");
    app.start().expect("runs");
    let speed = bug_web::run::Speed {
        steps_per_frame: 997,
        max: false,
    };
    while app.runner.advance(speed) > 0 {}
    let want = Simulation::new(cli_scenario(kind)).expect("valid").run();
    let s = app.api_state();
    assert_eq!(s.outcome.as_deref(), Some(want.outcome.name()));
    assert_eq!(s.steps, want.steps);
    assert_eq!(s.path_length, want.path_length);
}
