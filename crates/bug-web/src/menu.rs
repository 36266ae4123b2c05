//! The menu bar (File, Run, View, Help) and the keyboard shortcuts.
//!
//! Entry points: [`menu_bar`], [`shortcuts`]. Every entry calls one of the
//! actions on `BugApp`, the same ones the tool bar and the JavaScript API use.

use bug_core::prelude::*;
use egui::{Key, KeyboardShortcut, Modifiers};

use crate::app::{BugApp, NewMapDialog};
use crate::files::FileKind;
use crate::sizing::SizingKind;
use crate::tools::Tool;

/// Ctrl+Z: undo.
pub const UNDO: KeyboardShortcut = KeyboardShortcut::new(Modifiers::COMMAND, Key::Z);
/// Ctrl+Y: redo.
pub const REDO: KeyboardShortcut = KeyboardShortcut::new(Modifiers::COMMAND, Key::Y);
/// Ctrl+S: save scenario.
pub const SAVE: KeyboardShortcut = KeyboardShortcut::new(Modifiers::COMMAND, Key::S);
/// Ctrl+O: open scenario.
pub const OPEN: KeyboardShortcut = KeyboardShortcut::new(Modifiers::COMMAND, Key::O);

/// Handles the keyboard shortcuts (not while typing into a text field).
pub fn shortcuts(app: &mut BugApp, ctx: &egui::Context) {
    if ctx.input_mut(|i| i.consume_shortcut(&UNDO)) {
        app.undo();
    }
    if ctx.input_mut(|i| i.consume_shortcut(&REDO)) {
        app.redo();
    }
    if ctx.input_mut(|i| i.consume_shortcut(&SAVE)) {
        app.save_scenario();
    }
    if ctx.input_mut(|i| i.consume_shortcut(&OPEN)) {
        app.files.open(FileKind::Scenario);
    }
    if ctx.egui_wants_keyboard_input() {
        return;
    }
    let pressed = |k: Key| ctx.input(|i| i.key_pressed(k) && i.modifiers.is_none());
    if pressed(Key::Space) {
        if app.runner.is_running() {
            app.stop();
        } else {
            let _ = app.start();
        }
    }
    if pressed(Key::Period) {
        let _ = app.step();
    }
    if pressed(Key::R) {
        app.reset();
    }
    if pressed(Key::Plus) || pressed(Key::Equals) {
        app.settings.view.zoom_by(1.25);
    }
    if pressed(Key::Minus) {
        app.settings.view.zoom_by(0.8);
    }
    if pressed(Key::F) {
        app.settings.view.fit();
    }
    if pressed(Key::F1) {
        app.help.open_page(crate::help::CONTENTS);
    }
    for (key, tool) in [
        (Key::H, Tool::Pan),
        (Key::B, Tool::Brush),
        (Key::E, Tool::Eraser),
        (Key::G, Tool::Rectangle),
        (Key::L, Tool::Polyline),
        (Key::S, Tool::Start),
        (Key::T, Tool::Goal),
        (Key::M, Tool::Mark),
    ] {
        if pressed(key) {
            app.settings.tool = tool;
        }
    }
}

fn shortcut_button(ui: &mut egui::Ui, label: &str, shortcut: &KeyboardShortcut) -> egui::Response {
    let text = ui.ctx().format_shortcut(shortcut);
    ui.add(egui::Button::new(label).shortcut_text(text))
}

fn key_button(ui: &mut egui::Ui, label: &str, key: &str) -> egui::Response {
    ui.add(egui::Button::new(label).shortcut_text(key))
}

/// Shows the menu bar.
pub fn menu_bar(app: &mut BugApp, ui: &mut egui::Ui) {
    egui::MenuBar::new().ui(ui, |ui| {
        ui.menu_button("File", |ui| file_menu(app, ui));
        ui.menu_button("Run", |ui| run_menu(app, ui));
        ui.menu_button("View", |ui| view_menu(app, ui));
        ui.menu_button("Help", |ui| help_menu(app, ui));
    });
}

fn file_menu(app: &mut BugApp, ui: &mut egui::Ui) {
    if ui.button("New map…").clicked() {
        app.new_map = Some(NewMapDialog::default());
    }
    if ui.button("Open map…").clicked() {
        app.files.open(FileKind::Map);
    }
    if ui.button("Save map (PNG)").clicked() {
        app.save_map();
    }
    ui.separator();
    if shortcut_button(ui, "Open scenario…", &OPEN).clicked() {
        app.files.open(FileKind::Scenario);
    }
    if shortcut_button(ui, "Save scenario", &SAVE).clicked() {
        app.save_scenario();
    }
    ui.separator();
    if ui.button("Export picture (PNG)").clicked() {
        app.export_picture(ui.ctx());
    }
    if ui.button("Export run report (JSON)").clicked() {
        app.export_report();
    }
    if ui.button("Export run trace (CSV)").clicked() {
        app.export_trace();
    }
    if ui.button("Print…").clicked() {
        app.print(ui.ctx());
    }
}

fn run_menu(app: &mut BugApp, ui: &mut egui::Ui) {
    ui.menu_button("Algorithm", |ui| {
        for &kind in AlgorithmKind::ALL {
            if ui.radio(app.doc.algorithm == kind, kind.name()).clicked() {
                app.set_algorithm(kind);
            }
        }
    });
    if ui.button("Parameters…").clicked() {
        app.params_dialog.open(&app.doc.params);
    }
    ui.menu_button("Size car and antennae with the mouse", |ui| {
        for kind in [SizingKind::Polyline, SizingKind::Arc] {
            if ui.button(format!("{}…", kind.label())).clicked() {
                app.sizing.begin(kind);
            }
        }
    });
    if ui.button("Import map…").clicked() {
        app.files.open(FileKind::Map);
    }
    ui.menu_button("Map drawing", |ui| {
        for tool in [Tool::Brush, Tool::Eraser, Tool::Rectangle, Tool::Polyline] {
            if ui.radio(app.settings.tool == tool, tool.label()).clicked() {
                app.settings.tool = tool;
            }
        }
        ui.separator();
        if ui.button("Clear map").clicked() {
            app.clear_map();
        }
        if ui
            .add_enabled(
                app.history.can_undo(),
                egui::Button::new("Undo map edit").shortcut_text(ui.ctx().format_shortcut(&UNDO)),
            )
            .clicked()
        {
            app.undo();
        }
        if ui
            .add_enabled(
                app.history.can_redo(),
                egui::Button::new("Redo map edit").shortcut_text(ui.ctx().format_shortcut(&REDO)),
            )
            .clicked()
        {
            app.redo();
        }
    });
    ui.menu_button("Start and goal", |ui| {
        if ui
            .radio(
                app.settings.tool == Tool::Start,
                "Place start (click, drag for heading)",
            )
            .clicked()
        {
            app.settings.tool = Tool::Start;
        }
        if ui
            .radio(app.settings.tool == Tool::Goal, "Place goal (click)")
            .clicked()
        {
            app.settings.tool = Tool::Goal;
        }
        if ui.button("Goal from walk distance").clicked() {
            let _ = app.goal_from_walk();
        }
    });
    ui.separator();
    if key_button(ui, "Start run", "Space").clicked() {
        let _ = app.start();
    }
    if key_button(ui, "Stop (pause)", "Space").clicked() {
        app.stop();
    }
    if key_button(ui, "Step one cycle", ".").clicked() {
        let _ = app.step();
    }
    if key_button(ui, "Reset to start", "R").clicked() {
        app.reset();
    }
}

fn view_menu(app: &mut BugApp, ui: &mut egui::Ui) {
    let v = &mut app.settings.view;
    if key_button(ui, "Zoom in", "+").clicked() {
        v.zoom_by(1.25);
    }
    if key_button(ui, "Zoom out", "-").clicked() {
        v.zoom_by(0.8);
    }
    if key_button(ui, "Fit map", "F").clicked() {
        v.fit();
    }
    if ui.button("Rotate view left 15°").clicked() {
        v.rotate_by(15.0);
    }
    if ui.button("Rotate view right 15°").clicked() {
        v.rotate_by(-15.0);
    }
    if ui
        .radio(app.settings.tool == Tool::Pan, "Pan tool (drag the map)")
        .clicked()
    {
        app.settings.tool = Tool::Pan;
    }
    if ui
        .radio(app.settings.tool == Tool::Rotate, "Rotate tool (drag sideways)")
        .clicked()
    {
        app.settings.tool = Tool::Rotate;
    }
    ui.separator();
    let v = &mut app.settings.view;
    ui.checkbox(&mut v.show_rays, "Sensor rays");
    ui.checkbox(&mut v.show_antennae, "Antennae");
    ui.checkbox(&mut v.show_tentacle, "Tentacles");
    ui.checkbox(&mut v.show_trail, "Trail");
    ui.checkbox(&mut v.show_marks, "Marks");
    ui.checkbox(&mut app.settings.show_legend, "Legend");
}

fn help_menu(app: &mut BugApp, ui: &mut egui::Ui) {
    if key_button(ui, "Help contents", "F1").clicked() {
        app.help.open_page(crate::help::CONTENTS);
    }
    ui.separator();
    for (id, title) in crate::help::SECTIONS {
        if ui.button(*title).clicked() {
            app.help.open_page(id);
        }
    }
}
