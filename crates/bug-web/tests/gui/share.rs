//! File → Copy link and opening a share link (`#s=…`): the link opens the
//! very scenario that was copied; a damaged one changes nothing.

use crate::common::*;
use bug_core::prelude::*;
use bug_web::Action;
use bug_web::action::MapEdit;
use bug_web::document::Mark;
use egui_kittest::kittest::Queryable as _;

/// A harness on a scenario worth sharing: a wall drawn on the default map,
/// arc Bug, a mark and a changed parameter.
fn edited() -> egui_kittest::Harness<'static, bug_web::BugApp> {
    let mut h = harness();
    let wall = MapEdit::Wall {
        points: vec![
            Point::new(250.0, 60.0),
            Point::new(250.0, 150.0),
            Point::new(300.0, 150.0),
        ],
        width: 4.0,
    };
    apply(&mut h, Action::EditMap(wall));
    let arc = AlgorithmKind::from_name("arc-bug").unwrap_or(AlgorithmKind::GoToGoal);
    apply(&mut h, Action::SetAlgorithm(arc));
    apply(
        &mut h,
        Action::AddMark(Mark {
            x: 300.0,
            y: 100.0,
            label: "door".into(),
        }),
    );
    let mut params = h.state().doc().params.clone();
    params.rho = 1.5;
    apply(&mut h, Action::SetParams(params));
    h
}

#[test]
fn file_copy_link_opens_the_same_scenario_in_a_new_window() {
    let mut h = edited();
    menu_click(&mut h, "File", "Copy link");
    let link = h.state().share_dialog().link().expect("the link is shown").to_string();
    assert!(shows(&h, "Link copied to the clipboard"), "the window says so");
    assert!(link.starts_with("#s="), "natively the link is its fragment: {link}");
    assert_eq!(Ok(link.clone()), h.state().share_link());

    // A new window opened on the link, as a browser tab would be.
    let mut other = harness();
    other.state_mut().files_mut().set_location_hash(&link);
    frames(&mut other, 2);
    assert_eq!(other.state().notices().last_error(), None);
    assert_eq!(other.state().doc(), h.state().doc(), "the scenario is the one copied");
    assert_eq!(other.state().doc().to_json(), h.state().doc().to_json());
    assert_eq!(
        other.state().files().location_hash().as_deref(),
        Some(""),
        "once opened the fragment is removed, so a reload keeps later edits"
    );
    assert!(shows(&other, "Opened the scenario of the link"));

    h.get_by_label("Close").click();
    frames(&mut h, 2);
    assert!(h.state().share_dialog().link().is_none(), "Close closes the window");
}

#[test]
fn a_malformed_link_shows_a_notice_and_keeps_the_map() {
    let good = edited().state().share_link().expect("a link");
    let mut h = harness();
    let before = h.state().doc().clone();
    for (bad, why) in [
        ("s=garbage!".to_string(), "the link is damaged"),
        (good[1..good.len() / 2].to_string(), "the link is damaged"),
        ("s=AgAA".to_string(), "link format 2"),
    ] {
        h.state_mut().files_mut().set_location_hash(&bad);
        frames(&mut h, 2);
        let error = h.state().notices().last_error().expect("an error is shown").to_string();
        assert!(error.starts_with("This link does not open: "), "{error}");
        assert!(
            error.contains(why) && error.ends_with("the scenario is unchanged."),
            "{error}"
        );
        assert!(!error.contains('\n'), "one line: {error}");
        assert!(shows(&h, "This link does not open"), "the banner shows it");
        assert_eq!(h.state().doc(), &before, "the document is unchanged");
    }
    // The same refusal when a link is handed over directly.
    let e = h
        .state_mut()
        .apply(Action::OpenShareLink("#s=".into()))
        .expect_err("empty");
    assert!(e.contains("empty"), "{e}");
    assert_eq!(h.state().doc(), &before);
}
