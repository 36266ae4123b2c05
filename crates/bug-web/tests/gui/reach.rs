//! The status bar's "reachable: …" readout: shown for the document,
//! recomputed in a later frame than the edit that changed it, and readable
//! for bad input. The expected verdicts come from the drawn geometry.

use crate::common::*;
use bug_core::prelude::*;
use bug_web::Action;
use bug_web::action::MapEdit;
use bug_web::tools::Tool;
use egui_kittest::Harness;

/// The readout's text, checked to be on screen in the status bar.
fn readout(h: &Harness<'_, bug_web::BugApp>) -> String {
    let text = h.state().reach_text();
    assert!(shows(h, &text), "'{text}' is shown");
    text
}

fn rect(h: &mut Harness<'_, bug_web::BugApp>, a: (f64, f64), b: (f64, f64)) {
    apply(
        h,
        Action::EditMap(MapEdit::Rect(Point::new(a.0, a.1), Point::new(b.0, b.1))),
    );
}

#[test]
fn the_readout_follows_the_map_and_closing_the_doorway_makes_it_no() {
    let mut h = harness();
    apply(
        &mut h,
        Action::NewMap {
            width: 640,
            height: 400,
        },
    );
    // A wall across the blank map at x 250..262 with a doorway y 190..250,
    // 60 wide: the 30 × 24 car's circumscribed disk (19.2, plus the check's
    // √2-cell margin) needs 41.3 of it. S (120, 200) and T (400, 200) stay
    // where the new map keeps them.
    rect(&mut h, (250.0, 0.0), (262.0, 190.0));
    rect(&mut h, (250.0, 250.0), (262.0, 400.0));
    frames(&mut h, 3);
    let doc = h.state().doc();
    assert_eq!(
        (doc.start.x, doc.start.y, doc.goal),
        (120.0, 200.0, Point::new(400.0, 200.0))
    );
    let text = readout(&h);
    let shortest: f64 = text
        .strip_prefix("reachable: yes, shortest ")
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("a yes with a length: {text}"));
    // At least the straight 280; at most the polyline S → (250, 220) →
    // (262, 220) → T (it keeps 29 or more from the wall) times the 8-connected
    // bound 1.0824, plus a cell's diagonal at each end.
    let polyline = 130.0f64.hypot(20.0) + 12.0 + 138.0f64.hypot(20.0);
    assert!((280.0..=1.0824 * polyline + 3.0).contains(&shortest), "{text}");

    // Closing the doorway with the mouse: the Rectangle tool over it.
    apply(&mut h, Action::SelectTool(Tool::Rectangle));
    drag_world(&mut h, Point::new(248.0, 185.0), Point::new(264.0, 255.0));
    assert!(
        h.state().doc().map.is_occupied_at(Point::new(256.0, 220.0)),
        "the doorway is filled"
    );
    frames(&mut h, 1);
    assert_eq!(readout(&h), "reachable: no");

    // Undo opens it again; the frame of the change only marks the readout
    // out of date, a later one computes it.
    h.state_mut().apply(Action::Undo).expect("undo applies");
    frames(&mut h, 1);
    assert!(readout(&h).ends_with("(updating)"), "{}", readout(&h));
    frames(&mut h, 2);
    assert_eq!(readout(&h), text);
}

#[test]
fn a_start_painted_over_reads_as_a_reason_not_a_panic() {
    let mut h = harness();
    frames(&mut h, 2);
    assert!(
        readout(&h).starts_with("reachable: yes, shortest "),
        "the default scenario: {}",
        readout(&h)
    );
    // Paint over S (120, 200).
    rect(&mut h, (100.0, 180.0), (140.0, 220.0));
    frames(&mut h, 2);
    let text = readout(&h);
    assert!(
        text.starts_with("reachable: — (") && text.contains("inside an obstacle"),
        "{text}"
    );
}
