//! Every menu entry exists and does what it says (egui_kittest, headless).

use crate::common::*;
use bug_core::prelude::*;
use bug_web::run::RunState;
use bug_web::tools::Tool;
use bug_web::{Action, Document};
use egui_kittest::kittest::Queryable as _;

#[test]
fn file_menu_new_map_and_saves() {
    let mut h = harness();
    menu_click(&mut h, "File", "New map…");
    assert!(h.state().new_map_dialog().is_open(), "the New map dialog opens");
    assert!(shows(&h, "Width (cells)"));
    assert_eq!(
        h.state().new_map_dialog().size_text(),
        ("640", "400"),
        "default 640 × 400"
    );
    h.state_mut().new_map_dialog_mut().set_size_text("100", "50");
    frames(&mut h, 1);
    h.get_by_label("Create").click();
    frames(&mut h, 2);
    let map = &h.state().doc().map;
    assert_eq!((map.width(), map.height()), (100, 50));
    assert!(!h.state().new_map_dialog().is_open());

    menu_click(&mut h, "File", "Save map (PNG)");
    assert!(shows(&h, "Path:"), "natively a path prompt asks where");
    h.get_by_label("Cancel").click();
    frames(&mut h, 2);
    let (name, png) = h.state().files().last_saved.clone().expect("saved");
    assert_eq!(name, "map.png");
    let back = bug_core::io::load_image_map_bytes(&png, "map.png", 8192).expect("a PNG");
    assert_eq!((back.width(), back.height()), (100, 50));

    menu_click(&mut h, "File", "Save scenario");
    let (name, json) = h.state().files().last_saved.clone().expect("saved");
    assert_eq!(name, "scenario.json");
    let doc = Document::from_json(core::str::from_utf8(&json).expect("text")).expect("a scenario");
    assert_eq!(&doc, h.state().doc());
}

#[test]
fn file_menu_open_prompts_read_files_and_exports_need_a_run() {
    let mut h = harness();
    menu_click(&mut h, "File", "Open map…");
    assert!(shows(&h, "Path:"), "natively a path prompt stands in for the picker");
    h.get_by_label("Cancel").click();
    frames(&mut h, 2);
    menu_click(&mut h, "File", "Open scenario…");
    assert!(shows(&h, "Path:"));
    h.get_by_label("Cancel").click();
    frames(&mut h, 2);

    menu_click(&mut h, "File", "Export run report (JSON)");
    assert!(shows(&h, "There is no run to export yet"), "an error banner explains");
    assert!(h.state().files().last_saved.is_none());

    // A short go-to-goal run on an empty map, then both exports.
    free_map(&mut h);
    apply(&mut h, Action::SetAlgorithm(AlgorithmKind::GoToGoal));
    let mut params = h.state().doc().params.clone();
    params.step = 2.0;
    apply(&mut h, Action::SetParams(params));
    apply(&mut h, Action::RunToEnd);
    let report = h.state().runner().sim().expect("a run").report();
    assert_eq!(report.outcome, Outcome::Goal);
    menu_click(&mut h, "File", "Export run report (JSON)");
    let (name, json) = h.state().files().last_saved.clone().expect("saved");
    assert_eq!(name, "report.json");
    let v: serde_json::Value = serde_json::from_slice(&json).expect("json");
    assert_eq!(v["outcome"], "goal");
    assert_eq!(v["steps"], report.steps);
    h.get_by_label("Cancel").click();
    frames(&mut h, 2);
    menu_click(&mut h, "File", "Export run trace (CSV)");
    let (name, csv) = h.state().files().last_saved.clone().expect("saved");
    assert_eq!(name, "trace.csv");
    assert!(csv.starts_with(b"step,x,y,theta_deg,mode\n0,120,200,0,"));
    h.get_by_label("Cancel").click();
    frames(&mut h, 2);

    // The screenshot is requested; where the harness delivers one, it is saved.
    let requested = |h: &egui_kittest::Harness<'_, bug_web::BugApp>| {
        h.state().screenshot_pending() || h.state().files().saved.last().map(String::as_str) == Some("bugsim.png")
    };
    menu_click(&mut h, "File", "Export picture (PNG)");
    assert!(requested(&h), "a screenshot of the view is requested");
    // Print on a fresh window, so the request seen is Print's own.
    let mut h = harness();
    menu_click(&mut h, "File", "Print…");
    assert!(requested(&h), "natively Print exports the picture to print");
}

#[test]
fn file_open_reads_a_map_and_a_corrupt_file_leaves_the_map_alone() {
    let mut h = harness();
    let before = h.state().doc().map.clone();
    let dir = std::env::temp_dir().join(format!("bugweb-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let corrupt = dir.join("corrupt.png");
    std::fs::write(&corrupt, b"\x89PNG\r\n\x1a\n this is not a picture").expect("write");
    menu_click(&mut h, "File", "Open map…");
    h.state_mut()
        .files_mut()
        .set_prompt_path(&corrupt.display().to_string());
    frames(&mut h, 1);
    h.get_by_label("Open").click();
    frames(&mut h, 3);
    assert!(shows(&h, "corrupt.png: not a readable image"), "the error is shown");
    assert_eq!(h.state().doc().map, before, "the map is unchanged");

    let pocket = concat!(env!("CARGO_MANIFEST_DIR"), "/../../maps/pocket.png");
    menu_click(&mut h, "Run", "Import map…");
    h.state_mut().files_mut().set_prompt_path(pocket);
    frames(&mut h, 1);
    h.get_by_label("Open").click();
    frames(&mut h, 3);
    let want = bug_core::io::load_image_map(std::path::Path::new(pocket)).expect("pocket.png");
    assert_eq!(h.state().doc().map.cells(), want.cells());
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn run_menu_algorithms_start_stop_step_reset() {
    let mut h = harness();
    for &kind in AlgorithmKind::ALL {
        submenu_click(&mut h, "Run", "Algorithm", kind.name());
        assert_eq!(h.state().doc().algorithm, kind, "{}", kind.name());
    }
    apply(&mut h, Action::SetAlgorithm(AlgorithmKind::GoToGoal));
    menu_click(&mut h, "Run", "Step one cycle");
    assert_eq!(h.state().runner().state(), RunState::Paused);
    assert_eq!(h.state().api_state().steps, 1);
    menu_click(&mut h, "Run", "Start run");
    assert!(h.state().runner().is_running() || matches!(h.state().runner().state(), RunState::Finished(_)));
    menu_click(&mut h, "Run", "Stop (pause)");
    assert!(!h.state().runner().is_running());
    let steps = h.state().api_state().steps;
    assert!(steps > 1, "frames ran steps while running");
    frames(&mut h, 3);
    assert_eq!(h.state().api_state().steps, steps, "stopped: no more steps");
    menu_click(&mut h, "Run", "Reset to start");
    assert_eq!(h.state().runner().state(), RunState::Idle);
    assert_eq!(h.state().api_state().steps, 0);
}

#[test]
fn run_menu_dialogs_tools_and_start_goal() {
    let mut h = harness();
    menu_click(&mut h, "Run", "Parameters…");
    assert!(h.state().params_dialog().is_open());
    assert_eq!(
        h.state().params_dialog().field("walk_distance"),
        Some("280"),
        "patent default shown"
    );
    h.state_mut().params_dialog_mut().close();
    frames(&mut h, 1);

    submenu_click(&mut h, "Run", "Size car and antennae with the mouse", "Arc Bug…");
    assert!(h.state().sizing().is_open());
    assert_eq!(h.state().sizing().kind(), bug_web::sizing::SizingKind::Arc);
    h.get_by_label("Close window").click();
    frames(&mut h, 2);
    assert!(!h.state().sizing().is_open());

    for (entry, tool) in [
        ("Brush", Tool::Brush),
        ("Eraser", Tool::Eraser),
        ("Rectangle", Tool::Rectangle),
        ("Polygon/line", Tool::Polyline),
    ] {
        open_menu(&mut h, "Run");
        h.get_by_label("Map drawing").hover();
        frames(&mut h, 3);
        // The radio entry of the sub-menu (the tool bar has a button of the same name).
        h.get_by_role_and_label(egui::accesskit::Role::RadioButton, entry)
            .click();
        frames(&mut h, 2);
        assert_eq!(h.state().settings().tool, tool, "{entry}");
    }
    submenu_click(&mut h, "Run", "Map drawing", "Clear map");
    assert!(h.state().doc().map.cells().iter().all(|&c| !c), "cleared");
    submenu_click(&mut h, "Run", "Map drawing", "Undo map edit");
    assert_eq!(h.state().doc().map, bug_web::document::default_map(), "undo restores");
    submenu_click(&mut h, "Run", "Map drawing", "Redo map edit");
    assert!(h.state().doc().map.cells().iter().all(|&c| !c), "redo clears again");

    submenu_click(&mut h, "Run", "Start and goal", "Place start (click, drag for heading)");
    assert_eq!(h.state().settings().tool, Tool::Start);
    submenu_click(&mut h, "Run", "Start and goal", "Place goal (click)");
    assert_eq!(h.state().settings().tool, Tool::Goal);
    apply(&mut h, Action::PlaceGoal(Point::new(10.0, 10.0)));
    let mut params = h.state().doc().params.clone();
    params.walk_distance = 100.0;
    apply(&mut h, Action::SetParams(params.clone()));
    submenu_click(&mut h, "Run", "Start and goal", "Goal from walk distance");
    assert_eq!(h.state().doc().goal, Point::new(220.0, 200.0));
    params.walk_distance = 900.0;
    apply(&mut h, Action::SetParams(params));
    submenu_click(&mut h, "Run", "Start and goal", "Goal from walk distance");
    assert!(shows(&h, "walk_distance = 900 leaves the map"), "the core's message");
    assert_eq!(h.state().doc().goal, Point::new(220.0, 200.0), "goal unchanged");
}

#[test]
fn view_menu_zoom_fit_rotate_pan_and_switches() {
    let mut h = harness();
    menu_click(&mut h, "View", "Zoom in");
    assert!((h.state().settings().view.zoom - 1.25).abs() < 1e-9);
    menu_click(&mut h, "View", "Zoom out");
    assert!((h.state().settings().view.zoom - 1.0).abs() < 1e-9);
    menu_click(&mut h, "View", "Rotate view left 15°");
    assert_eq!(h.state().settings().view.rotation_deg, 15.0);
    menu_click(&mut h, "View", "Rotate view right 15°");
    menu_click(&mut h, "View", "Rotate view right 15°");
    assert_eq!(h.state().settings().view.rotation_deg, -15.0);
    let mut view = h.state().settings().view.clone();
    view.pan = [5.0, 5.0];
    apply(&mut h, Action::SetView(view));
    menu_click(&mut h, "View", "Fit map");
    assert_eq!(h.state().settings().view, bug_web::view::ViewSettings::default());
    menu_click(&mut h, "View", "Pan tool (drag the map)");
    assert_eq!(h.state().settings().tool, Tool::Pan);
    menu_click(&mut h, "View", "Rotate tool (drag sideways)");
    assert_eq!(h.state().settings().tool, Tool::Rotate);
    for (entry, get) in [
        (
            "Sensor rays",
            (|a: &bug_web::BugApp| a.settings().view.show_rays) as fn(&bug_web::BugApp) -> bool,
        ),
        ("Antennae", |a| a.settings().view.show_antennae),
        ("Tentacles", |a| a.settings().view.show_tentacle),
        ("Trail", |a| a.settings().view.show_trail),
        ("Marks", |a| a.settings().view.show_marks),
        ("Legend", |a| a.settings().show_legend),
    ] {
        let before = get(h.state());
        open_menu(&mut h, "View");
        h.get_by_role_and_label(egui::accesskit::Role::CheckBox, entry).click();
        frames(&mut h, 2);
        assert_eq!(get(h.state()), !before, "{entry} toggles");
    }
}

#[test]
fn help_menu_opens_the_sections_and_links_navigate() {
    let mut h = harness();
    menu_click(&mut h, "Help", "Help contents");
    assert!(h.state().help().is_open());
    assert_eq!(h.state().help().page(), "contents");
    for (id, title) in bug_web::help::SECTIONS {
        // Close the help window first: its contents tree names the sections too.
        apply(&mut h, Action::CloseHelp);
        menu_click(&mut h, "Help", title);
        assert_eq!(h.state().help().page(), *id);
    }
    apply(&mut h, Action::CloseHelp);
    menu_click(&mut h, "Help", "Help contents");
    // Follow a hyperlink in the page text.
    // "the seven blocks" is a link of the contents page (the tree says "The seven blocks").
    h.get_by_label("the seven blocks").click();
    frames(&mut h, 2);
    assert_eq!(h.state().help().page(), "blocks");
    h.get_by_label("Back").click();
    frames(&mut h, 2);
    assert_eq!(h.state().help().page(), "contents");
}

#[test]
fn tool_bar_has_the_patent_tools() {
    let mut h = harness();
    for label in [
        "Save", "Print", "Export", "Zoom +", "Zoom −", "Fit", "Pan", "Rotate", "Mark",
    ] {
        assert!(h.query_all_by_label(label).next().is_some(), "tool bar entry {label}");
    }
    h.get_all_by_label("Mark").next().expect("the tool bar's Mark").click();
    frames(&mut h, 2);
    assert_eq!(h.state().settings().tool, Tool::Mark);
    click_world(&mut h, Point::new(300.0, 100.0));
    assert!(h.state().mark_dialog().is_open(), "a label is asked for");
    h.state_mut().mark_dialog_mut().set_label("door");
    frames(&mut h, 1);
    h.get_by_label("Add mark").click();
    frames(&mut h, 2);
    let m = &h.state().doc().marks;
    assert_eq!(m.len(), 1);
    assert_eq!((m[0].label.as_str(), m[0].x, m[0].y), ("door", 300.0, 100.0));
    assert!(
        h.state().doc().to_json().contains("\"door\""),
        "saved with the scenario"
    );
    for label in [
        "Trail",
        "Start S",
        "Goal T",
        "Hit point H",
        "Leave point L",
        "Collision",
    ] {
        assert!(h.query_all_by_label(label).next().is_some(), "legend entry {label}");
    }
}
