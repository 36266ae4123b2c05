//! Shared helpers of the GUI tests: a harness around the whole window,
//! mouse input in world coordinates, and an in-memory eframe storage.

use std::collections::HashMap;

use bug_core::prelude::*;
use bug_web::BugApp;
use egui::{Event, PointerButton, Pos2};
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT as _, Queryable as _};

/// The window size of every test.
pub const SIZE: egui::Vec2 = egui::vec2(1400.0, 900.0);

/// A harness showing the whole window on a fresh app.
pub fn harness() -> Harness<'static, BugApp> {
    harness_with(BugApp::default())
}

/// A harness showing the whole window on `app`.
pub fn harness_with(app: BugApp) -> Harness<'static, BugApp> {
    let mut h = Harness::builder()
        .with_size(SIZE)
        .with_max_steps(16)
        .build_ui_state(|ui, app: &mut BugApp| app.show(ui), app);
    h.run_steps(2);
    h
}

/// Runs a few frames (a running simulation keeps asking for more, so
/// `Harness::run` would never settle).
pub fn frames(h: &mut Harness<'_, BugApp>, n: usize) {
    h.run_steps(n);
}

/// Screen position of a world point on the display.
pub fn screen(h: &Harness<'_, BugApp>, p: Point) -> Pos2 {
    let t = h.state().view_transform().expect("the display has been shown");
    t.to_screen(p)
}

fn pointer(h: &Harness<'_, BugApp>, at: Pos2, pressed: bool) {
    h.event(Event::PointerButton {
        pos: at,
        button: PointerButton::Primary,
        pressed,
        modifiers: egui::Modifiers::NONE,
    });
}

/// A left click at world point `p`.
pub fn click_world(h: &mut Harness<'_, BugApp>, p: Point) {
    let at = screen(h, p);
    h.event(Event::PointerMoved(at));
    frames(h, 1);
    pointer(h, at, true);
    frames(h, 1);
    pointer(h, at, false);
    frames(h, 2);
}

/// A left drag from world point `a` to `b`, in a few moves.
pub fn drag_world(h: &mut Harness<'_, BugApp>, a: Point, b: Point) {
    let (sa, sb) = (screen(h, a), screen(h, b));
    h.event(Event::PointerMoved(sa));
    frames(h, 1);
    pointer(h, sa, true);
    frames(h, 1);
    for k in 1..=4 {
        let t = k as f32 / 4.0;
        h.event(Event::PointerMoved(sa + (sb - sa) * t));
        frames(h, 1);
    }
    pointer(h, sb, false);
    frames(h, 2);
}

/// Opens top-level menu `menu`.
pub fn open_menu(h: &mut Harness<'_, BugApp>, menu: &str) {
    h.get_by_label(menu).click();
    frames(h, 2);
}

/// Clicks the widget labelled `label` drawn last (a menu entry over a
/// tool-bar button of the same name).
/// A menu entry with a shortcut is labelled "entry shortcut".
pub fn click_last(h: &mut Harness<'_, BugApp>, label: &str) {
    let prefix = format!("{label} ");
    let node = h
        .get_all_by_label_contains(label)
        .rfind(|n| {
            n.accesskit_node()
                .label()
                .is_some_and(|l| l == label || l.starts_with(&prefix))
        })
        .unwrap_or_else(|| panic!("no widget labelled {label}"));
    node.click();
    frames(h, 2);
}

/// Clicks menu entry `entry` of top-level menu `menu`.
pub fn menu_click(h: &mut Harness<'_, BugApp>, menu: &str, entry: &str) {
    open_menu(h, menu);
    click_last(h, entry);
}

/// Hovers sub-menu `sub` of `menu` and clicks `entry` in it.
pub fn submenu_click(h: &mut Harness<'_, BugApp>, menu: &str, sub: &str, entry: &str) {
    open_menu(h, menu);
    h.get_by_label(sub).hover();
    frames(h, 3);
    click_last(h, entry);
}

/// Whether some widget's label contains `text`.
pub fn shows(h: &Harness<'_, BugApp>, text: &str) -> bool {
    h.query_all_by_label_contains(text).next().is_some()
}

/// Applies `action` at once, as the JavaScript API does; panics on failure.
pub fn apply(h: &mut Harness<'_, BugApp>, action: bug_web::Action) {
    h.state_mut().apply(action).expect("the action applies");
    frames(h, 1);
}

/// Replaces the map by a free 640 × 400 one, as File → New map does.
pub fn free_map(h: &mut Harness<'_, BugApp>) {
    apply(
        h,
        bug_web::Action::NewMap {
            width: 640,
            height: 400,
        },
    );
}

/// An eframe storage in memory.
#[derive(Debug, Default)]
pub struct MemoryStorage(pub HashMap<String, String>);

impl eframe::Storage for MemoryStorage {
    fn get_string(&self, key: &str) -> Option<String> {
        self.0.get(key).cloned()
    }

    fn set_string(&mut self, key: &str, value: String) {
        self.0.insert(key.to_string(), value);
    }

    fn remove_string(&mut self, key: &str) {
        self.0.remove(key);
    }

    fn flush(&mut self) {}
}

/// The cell under world point `p` is an obstacle.
pub fn occupied(app: &BugApp, p: Point) -> bool {
    app.doc().map.is_occupied_at(p)
}
