//! The tool bar: save, print/export, zoom, pan, rotate, mark (the patent's
//! tool bar), then the drawing tools and the run controls with the speed.
//!
//! Entry point: [`tool_bar`].

use crate::app::BugApp;
use crate::tools::Tool;

fn tool_button(app: &mut BugApp, ui: &mut egui::Ui, tool: Tool) {
    let r = ui
        .selectable_label(app.settings.tool == tool, tool.label())
        .on_hover_text(tool.hint());
    if r.clicked() {
        app.settings.tool = tool;
        if tool != Tool::Polyline {
            app.view_cache.polyline.clear();
        }
    }
}

/// Shows the tool bar: one row of view and drawing tools, one row of run
/// controls with the speed and the active tool's size (two fixed rows, so
/// no button moves when a slider comes and goes).
pub fn tool_bar(app: &mut BugApp, ui: &mut egui::Ui) {
    ui.horizontal_wrapped(|ui| {
        if ui
            .button("Save")
            .on_hover_text("Save the scenario (map, start, goal, parameters, marks)")
            .clicked()
        {
            app.save_scenario();
        }
        if ui.button("Print").on_hover_text("Print the view").clicked() {
            app.print(ui.ctx());
        }
        if ui
            .button("Export")
            .on_hover_text("Export the view as a PNG picture")
            .clicked()
        {
            app.export_picture(ui.ctx());
        }
        ui.separator();
        if ui.button("Zoom +").on_hover_text("Zoom in").clicked() {
            app.settings.view.zoom_by(1.25);
        }
        if ui.button("Zoom −").on_hover_text("Zoom out").clicked() {
            app.settings.view.zoom_by(0.8);
        }
        if ui.button("Fit").on_hover_text("Fit the map to the view").clicked() {
            app.settings.view.fit();
        }
        tool_button(app, ui, Tool::Pan);
        tool_button(app, ui, Tool::Rotate);
        tool_button(app, ui, Tool::Mark);
        ui.separator();
        for tool in [
            Tool::Brush,
            Tool::Eraser,
            Tool::Rectangle,
            Tool::Polyline,
            Tool::Start,
            Tool::Goal,
        ] {
            tool_button(app, ui, tool);
        }
        ui.separator();
        if ui
            .add_enabled(app.history.can_undo(), egui::Button::new("Undo"))
            .on_hover_text("Undo map edit (Ctrl+Z)")
            .clicked()
        {
            app.undo();
        }
        if ui
            .add_enabled(app.history.can_redo(), egui::Button::new("Redo"))
            .on_hover_text("Redo map edit (Ctrl+Y)")
            .clicked()
        {
            app.redo();
        }
    });
    ui.horizontal_wrapped(|ui| {
        run_controls(app, ui);
        match app.settings.tool {
            Tool::Brush | Tool::Eraser => {
                ui.separator();
                ui.add(
                    egui::Slider::new(&mut app.settings.brush_radius, 1.0..=40.0)
                        .text(format!("{} size", app.settings.tool.label()))
                        .integer(),
                );
            }
            Tool::Polyline => {
                ui.separator();
                ui.add(
                    egui::Slider::new(&mut app.settings.wall_width, 1.0..=20.0)
                        .text("wall width")
                        .integer(),
                );
            }
            _ => {}
        }
    });
}

fn run_controls(app: &mut BugApp, ui: &mut egui::Ui) {
    if ui
        .button("Start")
        .on_hover_text("Start or resume the run (Space)")
        .clicked()
    {
        let _ = app.start();
    }
    if ui.button("Stop").on_hover_text("Pause the run (Space)").clicked() {
        app.stop();
    }
    if ui.button("Step").on_hover_text("Run one cycle (.)").clicked() {
        let _ = app.step();
    }
    if ui.button("Reset").on_hover_text("Back to the start (R)").clicked() {
        app.reset();
    }
    let speed = &mut app.settings.speed;
    ui.checkbox(&mut speed.max, "max speed")
        .on_hover_text("Run as many steps as fit in each frame");
    ui.add_enabled(
        !speed.max,
        egui::Slider::new(&mut speed.steps_per_frame, 1..=100_000)
            .logarithmic(true)
            .text("steps/frame"),
    );
}
