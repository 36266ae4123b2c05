//! Every algorithm, chosen in Run → Algorithm with the mouse and started
//! from the Run menu on the map the window opens on, ends as the engine
//! ends the same scenario headless: same outcome, same step count, same
//! path length to the last bit. The list is `AlgorithmKind::ALL`, so an
//! algorithm added to the core is covered here without an edit.
//!
//! The reference run is built straight from bug-core (the map read from
//! `maps/default.png`, the start and goal `bugsim run` is given in
//! `cargo xtask e2e`, the patent's parameters but step 1), not through the
//! GUI's document, so a drift in what the window runs shows here.
//!
//! Step 1, typed into Run → Parameters…, not the patent's 0.02: at 0.02
//! Bug0, Bug1 and DistBug run to the 2 000 000-step limit on this map
//! (BENCHMARKS.md, "The classic Bug family"), minutes of stepping each;
//! at step 1 every algorithm of the family reaches T in a few thousand
//! steps. The browser tests run the patent's step (`cargo xtask e2e`).

use std::path::Path;

use crate::common::*;
use bug_core::prelude::*;
use bug_web::BugApp;
use bug_web::run::RunState;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;

/// The algorithms that need not reach the goal: go-to-goal does not avoid
/// (on the default map it drives into the first box), Bug0 is incomplete.
/// They are still run and compared; every other one must end `goal`.
const MAY_FAIL: &[AlgorithmKind] = &[AlgorithmKind::GoToGoal, AlgorithmKind::Bug0];

/// The step the runs use (the Parameters dialog's `step` field).
const STEP: &str = "1";

/// The default scenario of `kind` at [`STEP`], from the core alone.
fn headless(kind: AlgorithmKind) -> Report {
    let png = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../maps/default.png");
    let map = bug_core::io::load_image_map(&png).expect("maps/default.png");
    let start = Pose::new(120.0, 200.0, 0.0f64.to_radians());
    let params = Params {
        step: STEP.parse().expect("a number"),
        ..Params::default()
    };
    let scenario = Scenario::new(map, start, Point::new(400.0, 200.0), params, kind);
    Simulation::new(scenario).expect("the default scenario is valid").run()
}

/// Picks `kind` in Run → Algorithm, starts the run with Run → Start run,
/// and draws frames until it ends; returns the frames drawn.
fn run_through_the_menus(h: &mut Harness<'_, BugApp>, kind: AlgorithmKind, reference: &Report) -> u64 {
    submenu_click(h, "Run", "Algorithm", kind.name());
    assert_eq!(h.state().doc().algorithm, kind, "{} is selected", kind.name());
    menu_click(h, "Run", "Reset to start");
    assert_eq!(h.state().runner().state(), RunState::Idle);
    menu_click(h, "Run", "Start run");
    // At maximum speed a frame that does not end the run steps at least 16
    // cycles (the runner reads the clock every 16), so this bounds the
    // frames without timing anything.
    let most = reference.steps / 16 + 50;
    let mut drawn = 0;
    while !matches!(h.state().runner().state(), RunState::Finished(_)) {
        assert!(
            drawn < most,
            "{}: not finished after {drawn} frames ({:?}, step {})",
            kind.name(),
            h.state().runner().state(),
            h.state().api_state().steps
        );
        frames(h, 1);
        drawn += 1;
    }
    frames(h, 1);
    drawn
}

#[test]
fn each_algorithm_chosen_in_the_menu_ends_as_the_headless_engine_on_the_default_map() {
    // The references run on a second thread, one ahead of the window: the
    // window steps by wall-clock budget, so sharing the cores changes how
    // many frames it draws, never what it computes.
    let (send, references) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        for &kind in AlgorithmKind::ALL {
            if send.send((kind, headless(kind))).is_err() {
                return;
            }
        }
    });
    let mut h = harness();
    assert!(h.state().settings().speed.max, "the window opens at maximum speed");
    menu_click(&mut h, "Run", "Parameters…");
    h.state_mut().params_dialog_mut().set_field("step", STEP);
    frames(&mut h, 1);
    h.get_by_label("Apply").click();
    frames(&mut h, 2);
    assert_eq!(h.state().doc().params.step, 1.0, "the step is applied");
    h.state_mut().params_dialog_mut().close();
    frames(&mut h, 1);
    let mut results = Vec::new();
    for (kind, reference) in references {
        let frames_drawn = run_through_the_menus(&mut h, kind, &reference);
        let gui = h.state().runner().sim().expect("a run").report();
        let state = h.state().api_state();
        let name = kind.name();
        assert_eq!(gui.outcome, reference.outcome, "{name}: outcome");
        assert_eq!(gui.steps, reference.steps, "{name}: steps");
        assert_eq!(gui.path_length, reference.path_length, "{name}: path length");
        assert_eq!(gui.hits, reference.hits, "{name}: hit points");
        assert_eq!(gui.leaves, reference.leaves, "{name}: leave points");
        assert_eq!(state.algorithm, name);
        assert_eq!(
            state.outcome.as_deref(),
            Some(reference.outcome.name()),
            "{name}: bugsim.state()"
        );
        assert_eq!(
            (state.steps, state.path_length),
            (reference.steps, reference.path_length)
        );
        let finished = format!("finished: {}", reference.outcome.name());
        assert!(shows(&h, &finished), "{name}: the status bar says {finished}");
        if !MAY_FAIL.contains(&kind) {
            assert_eq!(reference.outcome, Outcome::Goal, "{name} is complete: it must reach T");
        }
        results.push(format!(
            "{name} {} in {} steps, {frames_drawn} frames",
            reference.outcome.name(),
            gui.steps
        ));
    }
    assert_eq!(results.len(), AlgorithmKind::ALL.len(), "every reference run ended");
    println!("{}", results.join("\n"));
}
