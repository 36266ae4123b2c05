//! The parameter dialog, mouse sizing, drawing tools with undo/redo,
//! start and goal placement — driven through the window with real input.

use crate::common::*;
use bug_core::prelude::*;
use bug_web::Action;
use bug_web::sizing::SizingKind;
use bug_web::tools::Tool;
use egui_kittest::kittest::Queryable as _;

/// The core's message for `name = text` on the defaults.
fn core_message(name: &str, text: &str) -> String {
    let mut p = Params::default();
    match p.set(name, text) {
        Err(e) => e.to_string(),
        Ok(()) => p.validate().expect_err("the case must be invalid").to_string(),
    }
}

#[test]
fn parameter_dialog_rejects_each_invalid_value_with_the_core_message() {
    let cases = [
        ("car_length", "-3"),
        ("car_width", "wide"),
        ("sensor_range", "0"),
        ("fov_deg", "400"),
        ("sensor_resolution_deg", "200"),
        ("range_noise", "-1"),
        ("noise_seed", "-5"),
        ("step", "10"),
        ("small_arc_radius", "30"),
        ("large_arc_radius", "NaN"),
        ("rect_width", "10"),
        ("rho", "1"),
        ("min_turn_radius", "-60"),
        ("tentacles_per_side", "0"),
        ("tentacle_spacing", "500"),
        ("small_rect_width", "40"),
        ("approach_angle_deg", "720"),
        ("leave_margin", "-1"),
        ("goal_tolerance", "0"),
        ("max_steps", "0"),
        ("trace_every", "1.5"),
    ];
    let mut h = harness();
    menu_click(&mut h, "Run", "Parameters…");
    for (name, bad) in cases {
        let old = h.state().doc().params.clone();
        let want = core_message(name, bad);
        h.state_mut().params_dialog_mut().set_field(name, bad);
        frames(&mut h, 1);
        h.get_by_label("Apply").click();
        frames(&mut h, 2);
        assert_eq!(h.state().doc().params, old, "{name} = {bad}: the old value stays");
        assert_eq!(
            h.state().params_dialog().error(name),
            Some(want.as_str()),
            "{name} = {bad}"
        );
        assert!(shows(&h, &want), "{name} = {bad}: '{want}' is shown");
        assert_eq!(
            h.state().params_dialog().field(name),
            Some(bug_web::params_dialog::value_text(&old, name).as_str()),
            "{name}: the field shows the value in force again"
        );
    }
    // A valid value is applied; Reset to defaults puts the patent's back.
    h.state_mut().params_dialog_mut().set_field("rho", "1.5");
    frames(&mut h, 1);
    h.get_by_label("Apply").click();
    frames(&mut h, 2);
    assert_eq!(h.state().doc().params.rho, 1.5);
    h.get_by_label("Reset to defaults").click();
    frames(&mut h, 2);
    assert_eq!(h.state().doc().params, Params::default());
    assert_eq!(h.state().params_dialog().field("rho"), Some("1.3"));
}

#[test]
fn parameter_dialog_accepts_typed_text() {
    let mut h = harness();
    menu_click(&mut h, "Run", "Parameters…");
    // Found by its human label with the unit, from the core's table.
    let spec = bug_core::params::param_spec("sensor_range").expect("a parameter");
    let label = bug_web::params_dialog::field_label(spec);
    assert_eq!(label, "Sensor range (cells)");
    let field = h.get_by_label(&label);
    field.focus();
    field.type_text("0");
    frames(&mut h, 2);
    assert_eq!(h.state().params_dialog().field("sensor_range"), Some("1500"));
    h.get_by_label("Apply").click();
    frames(&mut h, 2);
    assert_eq!(h.state().doc().params.sensor_range, 1500.0);
}

/// World point `local` in the car frame of the default start (120, 200, 0°).
fn car(x: f64, y: f64) -> Point {
    Point::new(120.0 + x, 200.0 + y)
}

#[test]
fn mouse_sizing_writes_hand_computed_numbers() {
    let mut h = harness();
    free_map(&mut h);
    submenu_click(&mut h, "Run", "Size car and antennae with the mouse", "Polyline Bug…");
    // Corner (20, −9): 40 × 18. Small tip (18, 24): W1 = 30. Large tip
    // (−21, 28): W2 = 35, rect width 70. Rectangle front x = 90: 90.
    for (x, y) in [(20.0, -9.0), (18.0, 24.0), (-21.0, 28.0), (90.0, 0.0)] {
        click_world(&mut h, car(x, y));
    }
    assert_eq!(h.state().sizing().clicks().len(), 4);
    h.get_by_label("Write into parameters").click();
    frames(&mut h, 2);
    let p = &h.state().doc().params;
    assert_eq!((p.car_length, p.car_width), (40.0, 18.0));
    assert_eq!(
        (p.small_arc_radius, p.large_arc_radius, p.rect_width, p.rect_length),
        (30.0, 35.0, 70.0, 90.0)
    );

    submenu_click(&mut h, "Run", "Size car and antennae with the mouse", "Arc Bug…");
    // Corner (15, 12): 30 × 24. Small corner (70, 17): width 34, length 70.
    // Large side (40, −22): width 44.
    for (x, y) in [(15.0, 12.0), (70.0, 17.0), (40.0, -22.0)] {
        click_world(&mut h, car(x, y));
    }
    assert_eq!(
        h.state().sizing().clicks().len(),
        3,
        "{:?}",
        h.state().notices().items()
    );
    h.get_by_label("Write into parameters").click();
    frames(&mut h, 2);
    let p = &h.state().doc().params;
    assert_eq!(
        (p.car_length, p.car_width),
        (30.0, 24.0),
        "{:?}",
        h.state().notices().items()
    );
    assert_eq!(
        (p.small_rect_width, p.large_rect_width, p.rect_antenna_length),
        (34.0, 44.0, 70.0)
    );
}

#[test]
fn mouse_sizing_that_cannot_run_is_refused_with_the_core_message() {
    let mut h = harness();
    let before = h.state().doc().params.clone();
    apply(&mut h, Action::BeginSizing(SizingKind::Arc));
    // Small antenna wider than the large one: not nested.
    for (x, y) in [(15.0, 12.0), (65.0, 25.0), (40.0, -10.0)] {
        click_world(&mut h, car(x, y));
    }
    h.get_by_label("Write into parameters").click();
    frames(&mut h, 2);
    assert_eq!(h.state().doc().params, before);
    let pts = [Point::new(15.0, 12.0), Point::new(65.0, 25.0), Point::new(40.0, -10.0)];
    let candidate = bug_web::sizing::SizingClicks::from_points(&pts).apply(SizingKind::Arc, &before);
    let want = candidate.validate().expect_err("not nested").to_string();
    assert_eq!(
        h.state().notices().last_error(),
        Some(format!("These sizes cannot run: {want}").as_str())
    );
}

fn select_tool(h: &mut egui_kittest::Harness<'_, bug_web::BugApp>, tool: Tool) {
    apply(h, Action::SelectTool(tool));
}

#[test]
fn drawing_tools_change_the_expected_cells_and_undo_redo_restore_them() {
    let mut h = harness();
    free_map(&mut h);

    // Rectangle: drag from (300, 330) to (340, 310) fills those cells.
    select_tool(&mut h, Tool::Rectangle);
    drag_world(&mut h, Point::new(300.0, 330.0), Point::new(340.0, 310.0));
    let app = h.state();
    assert!(occupied(app, Point::new(320.0, 320.0)));
    assert!(occupied(app, Point::new(301.0, 311.0)) && occupied(app, Point::new(339.0, 329.0)));
    assert!(!occupied(app, Point::new(298.0, 320.0)) && !occupied(app, Point::new(320.0, 333.0)));
    let filled = app.doc().map.cells().iter().filter(|&&c| c).count();
    assert!((780..=840).contains(&filled), "about 40 × 20 cells, got {filled}");
    let after_rect = app.doc().map.clone();

    // Brush click, then eraser drag over part of it.
    select_tool(&mut h, Tool::Brush);
    apply(&mut h, Action::SetBrushRadius(5.0));
    click_world(&mut h, Point::new(500.0, 100.0));
    assert!(occupied(h.state(), Point::new(500.0, 100.0)));
    assert!(occupied(h.state(), Point::new(503.0, 100.0)) && !occupied(h.state(), Point::new(507.0, 100.0)));
    select_tool(&mut h, Tool::Eraser);
    drag_world(&mut h, Point::new(490.0, 100.0), Point::new(510.0, 100.0));
    assert!(!occupied(h.state(), Point::new(500.0, 100.0)), "erased");

    // Polygon/line: three clicks and Enter draw a wall through them.
    select_tool(&mut h, Tool::Polyline);
    for p in [
        Point::new(100.0, 50.0),
        Point::new(200.0, 50.0),
        Point::new(200.0, 120.0),
    ] {
        click_world(&mut h, p);
    }
    h.key_press(egui::Key::Enter);
    frames(&mut h, 2);
    assert!(occupied(h.state(), Point::new(150.0, 50.0)) && occupied(h.state(), Point::new(200.0, 90.0)));
    assert!(!occupied(h.state(), Point::new(150.0, 90.0)));

    // The distance field follows the edits.
    let i = h.state().doc().map.index(150, 400 - 1 - 50).expect("inside");
    assert_eq!(h.state().doc().map.distance_cells(i), 0.0);

    // Undo three times: polyline, eraser, brush → back to just the rectangle.
    for _ in 0..3 {
        h.get_by_label("Undo").click();
        frames(&mut h, 2);
    }
    assert_eq!(h.state().doc().map, after_rect, "undo restores the cells");
    h.get_by_label("Redo").click();
    frames(&mut h, 2);
    assert!(
        occupied(h.state(), Point::new(500.0, 100.0)),
        "redo repaints the brush dot"
    );
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    frames(&mut h, 2);
    assert_eq!(h.state().doc().map, after_rect, "Ctrl+Z undoes too");
}

#[test]
fn start_by_click_and_drag_goal_by_click_and_rejections() {
    let mut h = harness();
    select_tool(&mut h, Tool::Start);
    // Drag from (150, 150) toward +Y: heading 90°.
    drag_world(&mut h, Point::new(150.0, 150.0), Point::new(150.0, 190.0));
    let s = h.state().doc().start;
    assert_eq!((s.x, s.y, s.theta_deg), (150.0, 150.0, 90.0));
    // A start inside the map border is refused with the core's message.
    click_world(&mut h, Point::new(3.0, 3.0));
    assert_eq!(h.state().doc().start, s);
    assert!(shows(&h, "start (3.00, 3.00) is inside an obstacle or outside the map"));
    select_tool(&mut h, Tool::Goal);
    click_world(&mut h, Point::new(450.0, 250.0));
    assert_eq!(h.state().doc().goal, Point::new(450.0, 250.0));
}

#[test]
fn a_dropped_corrupt_file_shows_its_message_and_changes_nothing() {
    #[derive(Debug)]
    struct Dropped(std::path::PathBuf, Vec<u8>);
    impl egui::DroppedFile for Dropped {
        fn path(&self) -> &std::path::Path {
            &self.0
        }
        fn bytes(&self) -> Result<Vec<u8>, String> {
            Ok(self.1.clone())
        }
    }
    let mut h = harness();
    let before = h.state().doc().clone();
    h.input_mut().dropped_files.push(alloc::sync::Arc::new(Dropped(
        "broken.bmp".into(),
        b"BM garbage".to_vec(),
    )));
    frames(&mut h, 3);
    assert!(shows(&h, "broken.bmp: not a readable image"));
    assert_eq!(h.state().doc(), &before);
    let png = std::fs::read(concat!(env!("CARGO_MANIFEST_DIR"), "/../../maps/u_trap.png")).expect("map");
    h.input_mut()
        .dropped_files
        .push(alloc::sync::Arc::new(Dropped("u_trap.png".into(), png.clone())));
    frames(&mut h, 3);
    let want = bug_core::io::load_image_map_bytes(&png, "u_trap.png", 8192).expect("map");
    assert_eq!(h.state().doc().map.cells(), want.cells());
}
