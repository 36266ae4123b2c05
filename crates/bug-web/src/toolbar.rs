//! The tool bar: save, print/export, zoom, pan, rotate, mark (the patent's
//! tool bar), then the drawing tools and the run controls with the speed.
//!
//! Entry point: [`tool_bar`]. Like the menus, it only pushes actions.

use crate::action::{Action, Actions, Export};
use crate::app::BugApp;
use crate::tools::Tool;

fn tool_button(app: &BugApp, ui: &mut egui::Ui, out: &mut Actions, tool: Tool) {
    let r = ui
        .selectable_label(app.settings().tool == tool, tool.label())
        .on_hover_text(tool.hint());
    if r.clicked() {
        out.push(Action::SelectTool(tool));
        if tool != Tool::Polyline {
            out.push(Action::CancelPolyline);
        }
    }
}

/// A button with a tooltip that asks for `action` when clicked.
fn action_button(ui: &mut egui::Ui, out: &mut Actions, label: &str, hint: &str, action: Action) {
    out.push_if(ui.button(label).on_hover_text(hint).clicked(), action);
}

/// Shows the tool bar: one row of view and drawing tools, one row of run
/// controls with the speed and the active tool's size (two fixed rows, so
/// no button moves when a slider comes and goes).
pub fn tool_bar(app: &BugApp, ui: &mut egui::Ui, out: &mut Actions) {
    ui.horizontal_wrapped(|ui| {
        action_button(
            ui,
            out,
            "Save",
            "Save the scenario (map, start, goal, parameters, marks)",
            Action::Save(Export::Scenario),
        );
        action_button(ui, out, "Print", "Print the view", Action::Print);
        action_button(
            ui,
            out,
            "Export",
            "Export the view as a PNG picture",
            Action::Save(Export::Picture),
        );
        ui.separator();
        action_button(ui, out, "Zoom +", "Zoom in", Action::ZoomIn);
        action_button(ui, out, "Zoom −", "Zoom out", Action::ZoomOut);
        action_button(ui, out, "Fit", "Fit the map to the view", Action::FitView);
        for tool in [Tool::Pan, Tool::Rotate, Tool::Mark] {
            tool_button(app, ui, out, tool);
        }
        ui.separator();
        for tool in [
            Tool::Brush,
            Tool::Eraser,
            Tool::Rectangle,
            Tool::Polyline,
            Tool::Start,
            Tool::Goal,
        ] {
            tool_button(app, ui, out, tool);
        }
        ui.separator();
        let history = app.history();
        let undo = ui
            .add_enabled(history.can_undo(), egui::Button::new("Undo"))
            .on_hover_text("Undo map edit (Ctrl+Z)");
        out.push_if(undo.clicked(), Action::Undo);
        let redo = ui
            .add_enabled(history.can_redo(), egui::Button::new("Redo"))
            .on_hover_text("Redo map edit (Ctrl+Y)");
        out.push_if(redo.clicked(), Action::Redo);
    });
    ui.horizontal_wrapped(|ui| {
        run_controls(app, ui, out);
        let settings = app.settings();
        match settings.tool {
            Tool::Brush | Tool::Eraser => {
                ui.separator();
                let mut radius = settings.brush_radius;
                let slider = egui::Slider::new(&mut radius, 1.0..=40.0)
                    .text(format!("{} size", settings.tool.label()))
                    .integer();
                if ui.add(slider).changed() {
                    out.push(Action::SetBrushRadius(radius));
                }
            }
            Tool::Polyline => {
                ui.separator();
                let mut width = settings.wall_width;
                let slider = egui::Slider::new(&mut width, 1.0..=20.0).text("wall width").integer();
                if ui.add(slider).changed() {
                    out.push(Action::SetWallWidth(width));
                }
            }
            _ => {}
        }
    });
}

fn run_controls(app: &BugApp, ui: &mut egui::Ui, out: &mut Actions) {
    action_button(ui, out, "Start", "Start or resume the run (Space)", Action::Start);
    action_button(ui, out, "Stop", "Pause the run (Space)", Action::Stop);
    action_button(ui, out, "Step", "Run one cycle (.)", Action::Step);
    action_button(ui, out, "Reset", "Back to the start (R)", Action::Reset);
    let mut speed = app.settings().speed;
    ui.checkbox(&mut speed.max, "max speed")
        .on_hover_text("Run as many steps as fit in each frame");
    ui.add_enabled(
        !speed.max,
        egui::Slider::new(&mut speed.steps_per_frame, 1..=100_000)
            .logarithmic(true)
            .text("steps/frame"),
    );
    if speed != app.settings().speed {
        out.push(Action::SetSpeed(speed));
    }
}
