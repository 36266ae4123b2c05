//! The timeline under the display: any cycle of a finished or paused run
//! shown as the run drew it (checked against the same scenario stepped
//! alone to that cycle), ← and →, Live, and what Start and edits do.

use crate::common::*;
use bug_core::prelude::*;
use bug_web::Action;
use bug_web::action::MapEdit;

/// The default scenario at step 1, run to its end.
fn finished() -> egui_kittest::Harness<'static, bug_web::BugApp> {
    let mut h = harness();
    let mut params = h.state().doc().params.clone();
    params.step = 1.0;
    apply(&mut h, Action::SetParams(params));
    apply(&mut h, Action::RunToEnd);
    frames(&mut h, 2);
    h
}

/// The frame of the document's scenario stepped alone to cycle `k`.
fn alone_at(h: &egui_kittest::Harness<'_, bug_web::BugApp>, k: u64) -> Frame {
    let mut sim = Simulation::new(h.state().doc().scenario()).expect("runs");
    while sim.steps() < k && sim.step().is_none() {}
    sim.frame()
}

#[test]
fn any_cycle_of_a_finished_run_shows_what_the_run_drew_then() {
    let mut h = finished();
    let last = h.state().runner().sim().map(Simulation::steps).expect("a run");
    assert!(last > 300, "a run of some length: {last}");
    assert!(shows(&h, "Replay"), "the timeline is shown under the display");
    for k in [0, 1, 137, last / 2, last - 1] {
        apply(&mut h, Action::ReplayAt(Some(k)));
        let app = h.state();
        assert_eq!(app.runner().replay_step(), Some(k));
        let shown = app.runner().replay_frame().expect("a replayed frame");
        let then = alone_at(&h, k);
        assert_eq!(shown.pose, then.pose, "cycle {k}");
        assert_eq!(shown.mode, then.mode, "cycle {k}");
        assert_eq!(shown.scan_points, then.scan_points, "cycle {k}");
        assert_eq!(shown.tentacle, then.tentacle, "cycle {k}");
        assert_eq!(shown.trail, then.trail, "cycle {k}");
        assert_eq!(shown.hits, then.hits, "cycle {k}");
        let hits: Vec<bool> = shown.antennae.iter().map(|a| a.hit).collect();
        let hits_then: Vec<bool> = then.antennae.iter().map(|a| a.hit).collect();
        assert_eq!(hits, hits_then, "cycle {k}");
        assert_eq!(app.api_state().replay_step, Some(k));
        assert_eq!(app.api_state().steps, last, "the run itself is unchanged");
    }
}

#[test]
fn arrow_keys_move_one_cycle_and_live_comes_back() {
    let mut h = finished();
    let last = h.state().runner().sim().map(Simulation::steps).expect("a run");
    h.key_press(egui::Key::ArrowLeft);
    frames(&mut h, 2);
    assert_eq!(h.state().runner().replay_step(), Some(last - 1));
    h.key_press(egui::Key::ArrowLeft);
    frames(&mut h, 2);
    assert_eq!(h.state().runner().replay_step(), Some(last - 2));
    h.key_press(egui::Key::ArrowRight);
    frames(&mut h, 2);
    assert_eq!(h.state().runner().replay_step(), Some(last - 1));
    click_last(&mut h, "Live");
    assert_eq!(h.state().runner().replay_step(), None, "Live shows the run as it is");
    h.key_press(egui::Key::ArrowLeft);
    frames(&mut h, 2);
    h.key_press(egui::Key::ArrowRight);
    frames(&mut h, 2);
    assert_eq!(h.state().runner().replay_step(), None, "→ onto the last cycle is live");
}

#[test]
fn scrubbing_pauses_a_run_start_goes_on_from_where_it_was_and_an_edit_clears_it() {
    let mut h = harness();
    apply(&mut h, Action::Start);
    frames(&mut h, 3);
    let at = h.state().runner().sim().map(Simulation::steps).expect("running");
    assert!(at > 10, "{at}");
    apply(&mut h, Action::ReplayAt(Some(5)));
    assert!(!h.state().runner().is_running(), "scrubbing pauses the run");
    assert_eq!(h.state().runner().replay_step(), Some(5));
    let paused_at = h.state().runner().sim().map(Simulation::steps).expect("paused");
    apply(&mut h, Action::Start);
    assert_eq!(h.state().runner().replay_step(), None);
    frames(&mut h, 2);
    let now = h.state().runner().sim().map(Simulation::steps).expect("running");
    assert!(
        now > paused_at,
        "Start goes on from cycle {paused_at}, not from 5: {now}"
    );
    apply(&mut h, Action::Stop);
    apply(&mut h, Action::ReplayAt(Some(3)));
    apply(
        &mut h,
        Action::EditMap(MapEdit::Rect(Point::new(5.0, 5.0), Point::new(20.0, 20.0))),
    );
    assert!(h.state().runner().sim().is_none(), "an edit resets the run");
    assert_eq!(h.state().runner().replay_step(), None);
    assert!(!shows(&h, "Replay"), "no timeline without a run");
}
