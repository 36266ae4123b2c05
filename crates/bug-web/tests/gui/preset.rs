//! Run → Parameter preset and the parameter dialog's preset buttons:
//! choosing the patent-literal preset changes the document's parameters
//! (its three switches, nothing else), and default undoes it.

use crate::common::*;
use bug_core::params::Preset;
use bug_core::prelude::*;
use bug_web::Action;
use egui_kittest::kittest::Queryable as _;

#[test]
fn the_run_menus_literal_preset_sets_its_switches_and_keeps_the_rest() {
    let mut h = harness();
    let mut step_one = Params::default();
    step_one.set("step", "1").expect("a step");
    apply(&mut h, Action::SetParams(step_one.clone()));
    submenu_click(&mut h, "Run", "Parameter preset", "Preset: patent (literal)");
    frames(&mut h, 2);
    let p = h.state().doc().params.clone();
    assert!(!p.arc_reverse, "the literal arc Bug never reverses");
    assert!(p.rect_antenna_from_front, "the antenna length counts from the front");
    assert!(p.arc_side_fixed, "the obstacle side is fixed from H to L");
    assert_eq!(p.step, 1.0, "the other parameters stay");
    let back = Params {
        arc_reverse: true,
        rect_antenna_from_front: false,
        arc_side_fixed: false,
        ..p
    };
    assert_eq!(back, step_one, "only the three switches changed");

    submenu_click(&mut h, "Run", "Parameter preset", "Preset: default");
    frames(&mut h, 2);
    assert_eq!(h.state().doc().params, step_one, "default puts bugsim's values back");
}

#[test]
fn the_dialogs_preset_button_fills_the_fields_and_a_menu_choice_reloads_them() {
    let mut h = harness();
    menu_click(&mut h, "Run", "Parameters…");
    assert_eq!(h.state().params_dialog().field("arc_reverse"), Some("1"));
    h.get_by_label("patent (literal)").click();
    frames(&mut h, 2);
    assert_eq!(h.state().doc().params, Preset::PatentLiteral.params());
    assert_eq!(h.state().params_dialog().field("arc_reverse"), Some("0"));
    assert_eq!(h.state().params_dialog().field("rect_antenna_from_front"), Some("1"));
    // Chosen elsewhere while the dialog is open: its fields follow, so an
    // Apply does not write the stale switches back.
    apply(&mut h, Action::SetParams(Params::default()));
    frames(&mut h, 1);
    assert_eq!(h.state().params_dialog().field("arc_reverse"), Some("1"));
    h.get_by_label("Apply").click();
    frames(&mut h, 2);
    assert_eq!(h.state().doc().params, Params::default());
}

#[test]
fn a_literal_preset_that_cannot_run_is_refused_with_the_core_message() {
    let mut h = harness();
    let mut long = Params::default();
    long.set("rect_antenna_length", "140").expect("a length");
    apply(&mut h, Action::SetParams(long.clone()));
    menu_click(&mut h, "Run", "Parameters…");
    h.get_by_label("patent (literal)").click();
    frames(&mut h, 2);
    assert_eq!(h.state().doc().params, long, "15 + 140 reaches beyond the sensor's 150");
    let verdict = h.state().params_dialog().verdict().expect_err("refused");
    assert!(
        verdict.contains("car_length / 2 + rect_antenna_length = 155"),
        "{verdict}"
    );
}
