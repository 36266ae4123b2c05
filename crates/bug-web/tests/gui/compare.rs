//! Run → Compare…: two or more runs on the same map from the same start,
//! stepped in lockstep, each row of the results table equal to the run of
//! the same scenario alone; a second parameter set; what edits and Close do;
//! `bugsim.compare([...])`.

use crate::common::*;
use bug_core::prelude::*;
use bug_web::Action;
use bug_web::action::MapEdit;
use egui_kittest::kittest::Queryable as _;

/// A fresh window on the default map with step 1 (short runs).
fn quick() -> egui_kittest::Harness<'static, bug_web::BugApp> {
    let mut h = harness();
    let mut params = h.state().doc().params.clone();
    params.step = 1.0;
    apply(&mut h, Action::SetParams(params));
    h
}

/// The report of the document's scenario run alone with `kind` and `params`.
fn alone(h: &egui_kittest::Harness<'_, bug_web::BugApp>, kind: AlgorithmKind, params: &Params) -> Report {
    let mut scenario = h.state().doc().scenario();
    scenario.algorithm = kind;
    scenario.params = params.clone();
    Simulation::new(scenario).expect("the default scenario runs").run()
}

#[test]
fn run_compare_runs_both_patent_algorithms_in_lockstep_and_each_row_is_its_run_alone() {
    let mut h = quick();
    menu_click(&mut h, "Run", "Compare…");
    assert!(h.state().compare_dialog().is_open(), "Run → Compare… opens the dialog");
    h.get_by_label("Compare").click();
    frames(&mut h, 3);
    let app = h.state();
    let c = app.comparison().expect("Compare opened a comparison");
    let kinds: Vec<AlgorithmKind> = c.entries().iter().map(|e| e.algorithm).collect();
    assert_eq!(kinds, vec![AlgorithmKind::PolylineBug, AlgorithmKind::ArcBug]);
    assert!(c.is_running() || c.finished(), "it starts at once");
    assert!(app.runner().sim().is_none(), "the single run is reset");
    // Lockstep: a run still going is at the cycle of every other run still going.
    let going: Vec<u64> = c
        .sims()
        .filter(|s| s.outcome().is_none())
        .map(Simulation::steps)
        .collect();
    assert!(going.windows(2).all(|w| w[0] == w[1]), "lockstep: {going:?}");
    assert!(c.sims().all(|s| s.steps() > 0), "both advanced");

    apply(&mut h, Action::RunToEnd);
    let params = h.state().doc().params.clone();
    let rows = h.state().comparison().expect("open").rows();
    for (row, kind) in rows.iter().zip(kinds) {
        let solo = alone(&h, kind, &params);
        assert_eq!(row.outcome.as_deref(), Some(solo.outcome.name()), "{}", row.label);
        assert_eq!(row.steps, solo.steps, "{}", row.label);
        assert_eq!(row.path_length, solo.path_length, "{}", row.label);
        assert_eq!((row.hits, row.leaves), (solo.hits.len(), solo.leaves.len()));
        assert_eq!(row.min_clearance, solo.min_clearance);
        // The shortest path is the core's, independent of the run.
        let reach = bug_core::reach::reach_scenario(&h.state().doc().scenario()).expect("reach");
        assert_eq!(row.shortest, reach.shortest);
        if solo.outcome == Outcome::Goal {
            let ratio = row.ratio.expect("a goal has a ratio");
            assert!((ratio - solo.path_length / reach.shortest.expect("reachable")).abs() < 1e-12);
        }
    }
    frames(&mut h, 2);
    assert!(shows(&h, "comparing 2 runs: finished"), "the status bar says so");
    assert!(shows(&h, "÷ shortest"), "the table is shown");
    assert!(shows(&h, "arc-bug"));
}

#[test]
fn a_kept_parameter_set_runs_beside_the_document_s_own() {
    let mut h = quick();
    apply(&mut h, Action::OpenCompare);
    frames(&mut h, 2);
    let kept = h.state().doc().params.clone();
    click_last(&mut h, "Keep the document's parameters as a set");
    let mut shorter = kept.clone();
    shorter.sensor_range = 90.0;
    apply(&mut h, Action::SetParams(shorter.clone()));
    apply(&mut h, Action::OpenCompare);
    let dialog = h.state_mut().compare_dialog_mut();
    assert!(dialog.choose_algorithm(1, AlgorithmKind::PolylineBug));
    assert!(dialog.choose_set(1, "set A"), "the kept set is offered");
    assert!(!dialog.choose_set(1, "set Z"), "an unknown set is not");
    frames(&mut h, 2);
    h.get_by_label("Compare").click();
    frames(&mut h, 2);
    apply(&mut h, Action::RunToEnd);
    let c = h.state().comparison().expect("open");
    let labels: Vec<String> = c.rows().iter().map(|r| r.label.clone()).collect();
    assert_eq!(
        labels,
        vec!["polyline-bug".to_string(), "polyline-bug · set A".to_string()]
    );
    let ranges: Vec<f64> = c.sims().map(|s| s.params().sensor_range).collect();
    assert_eq!(
        ranges,
        vec![90.0, kept.sensor_range],
        "the document's now, and the kept copy"
    );
    let rows = c.rows();
    let solo = alone(&h, AlgorithmKind::PolylineBug, &kept);
    assert_eq!((rows[1].steps, rows[1].path_length), (solo.steps, solo.path_length));
}

#[test]
fn an_edit_sends_the_cars_back_space_drives_the_comparison_and_close_ends_it() {
    // The patent's step: runs of tens of thousands of cycles, still going
    // after a few frames.
    let mut h = harness();
    let entries = vec![
        bug_web::compare::CompareEntry::on_document(AlgorithmKind::Bug2),
        bug_web::compare::CompareEntry::on_document(AlgorithmKind::DistBug),
    ];
    apply(&mut h, Action::StartCompare(entries));
    apply(&mut h, Action::Stop);
    apply(&mut h, Action::Step);
    let at: Vec<u64> = h
        .state()
        .comparison()
        .expect("open")
        .sims()
        .map(Simulation::steps)
        .collect();
    assert!(at.iter().all(|&n| n > 0), "{at:?}");
    apply(
        &mut h,
        Action::EditMap(MapEdit::Rect(Point::new(10.0, 10.0), Point::new(30.0, 30.0))),
    );
    let c = h.state().comparison().expect("still open");
    assert_eq!(
        c.sims().count(),
        0,
        "the runs ran on the old map: the cars are back at S"
    );
    assert_eq!(c.entries().len(), 2, "the runs asked for stay");
    h.key_press(egui::Key::Space);
    frames(&mut h, 2);
    assert!(h.state().is_stepping(), "Space starts the comparison");
    assert!(h.state().comparison().is_some_and(|c| c.sims().count() == 2));
    assert!(h.state().runner().sim().is_none(), "not the single run");
    h.key_press(egui::Key::Space);
    frames(&mut h, 1);
    assert!(!h.state().is_stepping(), "Space pauses it");
    click_last(&mut h, "Close");
    assert!(h.state().comparison().is_none());
    apply(&mut h, Action::Step);
    assert_eq!(
        h.state().runner().sim().map(Simulation::steps),
        Some(1),
        "the single run is back"
    );
}

#[test]
fn bugsim_compare_takes_names_and_parameter_sets_and_names_what_is_wrong() {
    let mut h = quick();
    let app = h.state_mut();
    app.api_compare(r#"["bug2", {"algorithm": "bug2", "params": {"sensor_range": 90}, "name": "short"}]"#)
        .expect("a valid comparison");
    let state = app.api_state();
    let compare = state.compare.expect("open");
    assert_eq!(compare.state, "running");
    let labels: Vec<&str> = compare.rows.iter().map(|r| r.label.as_str()).collect();
    assert_eq!(labels, vec!["bug2", "bug2 · short"]);
    let ranges: Vec<f64> = app
        .comparison()
        .expect("open")
        .sims()
        .map(|s| s.params().sensor_range)
        .collect();
    assert_eq!(ranges[1], 90.0);

    let e = app.api_compare(r#"["bug2", "bug9"]"#).expect_err("unknown algorithm");
    assert!(e.contains("bug9") && e.contains("polyline-bug"), "{e}");
    let e = app
        .api_compare(r#"["bug2", {"algorithm": "bug2", "params": {"range": 90}}]"#)
        .expect_err("unknown parameter");
    assert!(e.starts_with("Cannot compare: run 2: unknown field `range`"), "{e}");
    let e = app.api_compare(r#"["bug2"]"#).expect_err("one run");
    assert_eq!(e, "Cannot compare: a comparison needs two or more runs, not 1");
    let e = app.api_compare("{").expect_err("not JSON");
    assert!(e.starts_with("Cannot compare: the runs are not a list"), "{e}");
    assert_eq!(
        app.api_state()
            .compare
            .expect("the first comparison is still open")
            .rows
            .len(),
        2
    );
}
