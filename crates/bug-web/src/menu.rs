//! The menu bar (File, Run, View, Help) and the keyboard shortcuts.
//!
//! Entry points: [`menu_bar`], [`shortcuts`]. Every entry pushes an
//! [`Action`], the same ones the tool bar and the JavaScript API use.

use bug_core::params::Preset;
use bug_core::prelude::*;
use egui::{Key, KeyboardShortcut, Modifiers};

use crate::action::{Action, Actions, Export, MapEdit};
use crate::app::BugApp;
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

/// The keyboard shortcuts pressed this frame, as actions (the single
/// keys not while typing into a text field).
pub fn shortcuts(app: &BugApp, ctx: &egui::Context, out: &mut Actions) {
    for (shortcut, action) in [
        (UNDO, Action::Undo),
        (REDO, Action::Redo),
        (SAVE, Action::Save(Export::Scenario)),
        (OPEN, Action::PickFile(FileKind::Scenario)),
    ] {
        out.push_if(ctx.input_mut(|i| i.consume_shortcut(&shortcut)), action);
    }
    if ctx.egui_wants_keyboard_input() {
        return;
    }
    let pressed = |k: Key| ctx.input(|i| i.key_pressed(k) && i.modifiers.is_none());
    let start_stop = if app.is_stepping() { Action::Stop } else { Action::Start };
    out.push_if(pressed(Key::Space), start_stop);
    if app.comparison().is_none()
        && crate::timeline::shown(app.runner())
        && let Some(last) = app.runner().sim().map(|s| s.steps())
    {
        // ← and → move the timeline one cycle.
        let at = app.runner().replay_step().unwrap_or(last);
        if pressed(Key::ArrowLeft) && at > 0 {
            out.push(Action::ReplayAt(Some(at - 1)));
        }
        if pressed(Key::ArrowRight) && at < last {
            out.push(Action::ReplayAt(Some(at + 1)));
        }
    }
    out.push_if(pressed(Key::Period), Action::Step);
    out.push_if(pressed(Key::R), Action::Reset);
    out.push_if(pressed(Key::Plus) || pressed(Key::Equals), Action::ZoomIn);
    out.push_if(pressed(Key::Minus), Action::ZoomOut);
    out.push_if(pressed(Key::F), Action::FitView);
    out.push_if(pressed(Key::F1), Action::OpenHelp(crate::help::CONTENTS.to_string()));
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
        out.push_if(pressed(key), Action::SelectTool(tool));
    }
}

fn shortcut_button(ui: &mut egui::Ui, label: &str, shortcut: &KeyboardShortcut) -> egui::Response {
    let text = ui.ctx().format_shortcut(shortcut);
    ui.add(egui::Button::new(label).shortcut_text(text))
}

fn key_button(ui: &mut egui::Ui, label: &str, key: &str) -> egui::Response {
    ui.add(egui::Button::new(label).shortcut_text(key))
}

/// A radio entry that selects `tool`.
fn tool_radio(app: &BugApp, ui: &mut egui::Ui, out: &mut Actions, tool: Tool, label: &str) {
    let clicked = ui.radio(app.settings().tool == tool, label).clicked();
    out.push_if(clicked, Action::SelectTool(tool));
}

/// Shows the menu bar.
pub fn menu_bar(app: &BugApp, ui: &mut egui::Ui, out: &mut Actions) {
    egui::MenuBar::new().ui(ui, |ui| {
        ui.menu_button("File", |ui| file_menu(ui, out));
        ui.menu_button("Run", |ui| run_menu(app, ui, out));
        ui.menu_button("View", |ui| view_menu(app, ui, out));
        ui.menu_button("Help", |ui| help_menu(ui, out));
    });
}

fn file_menu(ui: &mut egui::Ui, out: &mut Actions) {
    out.push_if(ui.button("New map…").clicked(), Action::OpenNewMap);
    out.push_if(ui.button("Open map…").clicked(), Action::PickFile(FileKind::Map));
    out.push_if(ui.button("Save map (PNG)").clicked(), Action::Save(Export::Map));
    ui.separator();
    out.push_if(
        shortcut_button(ui, "Open scenario…", &OPEN).clicked(),
        Action::PickFile(FileKind::Scenario),
    );
    out.push_if(
        shortcut_button(ui, "Save scenario", &SAVE).clicked(),
        Action::Save(Export::Scenario),
    );
    out.push_if(ui.button("Copy link").clicked(), Action::CopyShareLink);
    ui.separator();
    out.push_if(
        ui.button("Export picture (PNG)").clicked(),
        Action::Save(Export::Picture),
    );
    out.push_if(
        ui.button("Export run report (JSON)").clicked(),
        Action::Save(Export::Report),
    );
    out.push_if(
        ui.button("Export run trace (CSV)").clicked(),
        Action::Save(Export::Trace),
    );
    out.push_if(ui.button("Print…").clicked(), Action::Print);
}

fn run_menu(app: &BugApp, ui: &mut egui::Ui, out: &mut Actions) {
    ui.menu_button("Algorithm", |ui| {
        for &kind in AlgorithmKind::ALL {
            let clicked = ui
                .radio(app.doc().algorithm == kind, kind.name())
                .on_hover_text(kind.summary())
                .clicked();
            out.push_if(clicked, Action::SetAlgorithm(kind));
        }
    });
    out.push_if(ui.button("Parameters…").clicked(), Action::OpenParams);
    ui.menu_button("Size car and antennae with the mouse", |ui| {
        for kind in [SizingKind::Polyline, SizingKind::Arc] {
            let clicked = ui.button(format!("{}…", kind.label())).clicked();
            out.push_if(clicked, Action::BeginSizing(kind));
        }
    });
    out.push_if(ui.button("Import map…").clicked(), Action::PickFile(FileKind::Map));
    ui.menu_button("Map drawing", |ui| {
        for tool in [Tool::Brush, Tool::Eraser, Tool::Rectangle, Tool::Polyline] {
            tool_radio(app, ui, out, tool, tool.label());
        }
        ui.separator();
        out.push_if(ui.button("Clear map").clicked(), Action::EditMap(MapEdit::Clear));
        let undo = egui::Button::new("Undo map edit").shortcut_text(ui.ctx().format_shortcut(&UNDO));
        out.push_if(ui.add_enabled(app.history().can_undo(), undo).clicked(), Action::Undo);
        let redo = egui::Button::new("Redo map edit").shortcut_text(ui.ctx().format_shortcut(&REDO));
        out.push_if(ui.add_enabled(app.history().can_redo(), redo).clicked(), Action::Redo);
    });
    ui.menu_button("Start and goal", |ui| {
        tool_radio(app, ui, out, Tool::Start, "Place start (click, drag for heading)");
        tool_radio(app, ui, out, Tool::Goal, "Place goal (click)");
        out.push_if(ui.button("Goal from walk distance").clicked(), Action::GoalFromWalk);
    });
    ui.separator();
    out.push_if(key_button(ui, "Start run", "Space").clicked(), Action::Start);
    out.push_if(key_button(ui, "Stop (pause)", "Space").clicked(), Action::Stop);
    out.push_if(key_button(ui, "Step one cycle", ".").clicked(), Action::Step);
    out.push_if(key_button(ui, "Reset to start", "R").clicked(), Action::Reset);
    ui.separator();
    // Below the run entries, so the rows above keep their places (the
    // browser tests click them by position).
    ui.menu_button("Parameter preset", |ui| preset_menu(app, ui, out));
    out.push_if(ui.button("Compare…").clicked(), Action::OpenCompare);
}

/// Run → Parameter preset: one radio per preset, checked when the
/// parameters are in it; choosing one writes its values over the
/// parameters in force (the others stay), like any parameter change
/// (persisted; undo covers map edits only).
fn preset_menu(app: &BugApp, ui: &mut egui::Ui, out: &mut Actions) {
    let current = Preset::of(&app.doc().params);
    for &preset in Preset::ALL {
        let mut params = app.doc().params.clone();
        preset.apply(&mut params);
        // A preset that cannot run with the other parameters in force
        // (an antenna from the front beyond the sensor) is greyed out.
        let refused = params.validate().err().map(|e| e.to_string());
        let radio = egui::RadioButton::new(current == Some(preset), format!("Preset: {}", preset.label()));
        let clicked = ui
            .add_enabled(refused.is_none(), radio)
            .on_hover_text(preset_hint(preset))
            .on_disabled_hover_text(refused.unwrap_or_default())
            .clicked();
        out.push_if(clicked, Action::SetParams(params));
    }
}

/// What a preset sets, one line per value, for its tooltip.
pub fn preset_hint(preset: Preset) -> String {
    match preset.values() {
        [] => "bugsim's reading: the parameter table's defaults".to_string(),
        values => values
            .iter()
            .map(|v| format!("{} = {} — {}", v.key, v.value, v.why))
            .collect::<Vec<_>>()
            .join("\n"),
    }
}

fn view_menu(app: &BugApp, ui: &mut egui::Ui, out: &mut Actions) {
    out.push_if(key_button(ui, "Zoom in", "+").clicked(), Action::ZoomIn);
    out.push_if(key_button(ui, "Zoom out", "-").clicked(), Action::ZoomOut);
    out.push_if(key_button(ui, "Fit map", "F").clicked(), Action::FitView);
    out.push_if(ui.button("Rotate view left 15°").clicked(), Action::RotateView(15.0));
    out.push_if(ui.button("Rotate view right 15°").clicked(), Action::RotateView(-15.0));
    tool_radio(app, ui, out, Tool::Pan, "Pan tool (drag the map)");
    tool_radio(app, ui, out, Tool::Rotate, "Rotate tool (drag sideways)");
    ui.separator();
    // The switches edit a copy; a changed copy is sent as one action.
    let mut v = app.settings().view.clone();
    ui.checkbox(&mut v.show_rays, "Sensor rays");
    ui.checkbox(&mut v.show_antennae, "Antennae");
    ui.checkbox(&mut v.show_tentacle, "Tentacles");
    ui.checkbox(&mut v.show_trail, "Trail");
    ui.checkbox(&mut v.show_marks, "Marks");
    if v != app.settings().view {
        out.push(Action::SetView(v));
    }
    let mut legend = app.settings().show_legend;
    if ui.checkbox(&mut legend, "Legend").changed() {
        out.push(Action::ShowLegend(legend));
    }
}

fn help_menu(ui: &mut egui::Ui, out: &mut Actions) {
    let contents = key_button(ui, "Help contents", "F1").clicked();
    out.push_if(contents, Action::OpenHelp(crate::help::CONTENTS.to_string()));
    ui.separator();
    for (id, title) in crate::help::SECTIONS {
        out.push_if(ui.button(*title).clicked(), Action::OpenHelp((*id).to_string()));
    }
}
