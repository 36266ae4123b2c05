//! The legend (图例): what each symbol on the display means, always shown
//! beside it, plus the car's parts and the current start, goal and marks.
//!
//! Entry point: [`legend`]. Removing a mark is an action.

use egui::{Sense, Stroke, vec2};

use crate::action::{Action, Actions};
use crate::document::Document;
use crate::markers::{self, Symbol};

fn line_entry(ui: &mut egui::Ui, color: egui::Color32, width: f32, label: &str) {
    ui.horizontal(|ui| {
        let (rect, _) = ui.allocate_exact_size(vec2(24.0, 16.0), Sense::hover());
        ui.painter().line_segment(
            [
                rect.left_center() + vec2(2.0, 0.0),
                rect.right_center() - vec2(2.0, 0.0),
            ],
            Stroke::new(width, color),
        );
        ui.label(label);
    });
}

/// Shows the legend panel.
pub fn legend(d: &Document, ui: &mut egui::Ui, out: &mut Actions) {
    ui.heading("Legend");
    for symbol in Symbol::ALL {
        ui.horizontal(|ui| {
            let (rect, _) = ui.allocate_exact_size(vec2(24.0, 18.0), Sense::hover());
            markers::paint_symbol(ui.painter(), symbol, rect.center(), 10.0);
            ui.label(symbol.label());
        });
    }
    ui.separator();
    ui.horizontal(|ui| {
        let (rect, _) = ui.allocate_exact_size(vec2(24.0, 16.0), Sense::hover());
        ui.painter()
            .rect_filled(rect.shrink2(vec2(3.0, 3.0)), 0.0, markers::BODY.gamma_multiply(0.85));
        ui.label("Car body");
    });
    line_entry(ui, markers::ANTENNA, 1.5, "Antenna");
    line_entry(ui, markers::ANTENNA_HIT, 1.5, "Antenna touching");
    line_entry(ui, markers::TENTACLE, 2.5, "Tentacle ahead");
    line_entry(ui, markers::SCAN_POINT, 1.0, "Sensor ray / hit");
    ui.separator();
    egui::Grid::new("legend_values").num_columns(2).show(ui, |ui| {
        ui.label("S");
        ui.label(format!(
            "({:.1}, {:.1}) {:.0}°",
            d.start.x, d.start.y, d.start.theta_deg
        ));
        ui.end_row();
        ui.label("T");
        ui.label(format!("({:.1}, {:.1})", d.goal.x, d.goal.y));
        ui.end_row();
        ui.label("S to T");
        ui.label(format!("{:.1}", d.scenario().straight_distance()));
        ui.end_row();
    });
    if !d.marks.is_empty() {
        ui.separator();
        ui.label("Marks");
        for (i, m) in d.marks.iter().enumerate() {
            ui.horizontal(|ui| {
                ui.label(format!("{} ({:.0}, {:.0})", m.label, m.x, m.y));
                let remove = ui.small_button("×").on_hover_text("Remove this mark").clicked();
                out.push_if(remove, Action::RemoveMark(i));
            });
        }
    }
}
