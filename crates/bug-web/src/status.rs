//! The status bar: run state, algorithm, mode, step, path length, distance
//! to goal, outcome, whether the goal is reachable for this car, and the
//! pointer position.
//!
//! Entry point: [`status_bar`].

use crate::app::BugApp;
use crate::run::RunState;

/// Shows the status bar.
pub fn status_bar(app: &BugApp, ui: &mut egui::Ui) {
    let s = app.api_state();
    ui.horizontal_wrapped(|ui| {
        if let Some(c) = &s.compare {
            ui.strong(format!("comparing {} runs: {}", c.rows.len(), c.state));
            ui.separator();
            ui.label(format!("step {}", c.rows.iter().map(|r| r.steps).max().unwrap_or(0)));
            ui.separator();
            ui.label(app.reach_text());
            ui.separator();
            ui.label(format!("map {} × {}", s.map.width, s.map.height));
            return;
        }
        let state = match app.runner().state() {
            RunState::Idle => "ready".to_string(),
            RunState::Running => "running".to_string(),
            RunState::Paused => "paused".to_string(),
            RunState::Finished(o) => format!("finished: {}", o.name()),
        };
        ui.strong(state);
        ui.separator();
        ui.label(format!("algorithm {}", s.algorithm));
        ui.separator();
        ui.label(format!("mode {}", s.mode));
        ui.separator();
        ui.label(format!("step {}", s.steps));
        ui.separator();
        ui.label(format!("path {:.2}", s.path_length));
        ui.separator();
        ui.label(format!("distance to goal {:.2}", s.distance_to_goal));
        ui.separator();
        ui.label(format!("outcome {}", s.outcome.as_deref().unwrap_or("—")));
        ui.separator();
        ui.label(format!("H {} L {}", s.hits, s.leaves));
        ui.separator();
        ui.label(app.reach_text());
        if let Some(h) = app.hover() {
            ui.separator();
            ui.label(format!("x {:.1} y {:.1}", h.x, h.y));
        }
        ui.separator();
        ui.label(format!("map {} × {}", s.map.width, s.map.height));
    });
}
