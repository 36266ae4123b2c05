//! The timeline under the display: a slider over the cycles of a paused or
//! finished run that shows any cycle's car, antennae, tentacle and sensor
//! rays (from the run's checkpoints, [`crate::replay`]), and *Live* to come
//! back to the run as it is.
//!
//! Entry points: [`shown`], [`timeline`]. Moving the slider is
//! `Action::ReplayAt`.

use crate::action::{Action, Actions};
use crate::run::Runner;

/// Whether the timeline is shown: a run with cycles to scrub, not stepping.
pub fn shown(runner: &Runner) -> bool {
    !runner.is_running() && runner.sim().is_some_and(|s| s.steps() > 0)
}

/// Shows the timeline.
pub fn timeline(runner: &Runner, ui: &mut egui::Ui, out: &mut Actions) {
    let Some(sim) = runner.sim() else {
        return;
    };
    let last = sim.steps();
    let shown = runner.replay_step().unwrap_or(last);
    ui.horizontal(|ui| {
        ui.label("Replay");
        let mut at = shown;
        ui.spacing_mut().slider_width = (ui.available_width() - 330.0).max(120.0);
        let slider = egui::Slider::new(&mut at, 0..=last)
            .show_value(true)
            .clamping(egui::SliderClamping::Always)
            .text("cycle");
        if ui.add(slider).changed() && at != shown {
            out.push(Action::ReplayAt((at < last).then_some(at)));
        }
        let mode = runner.replay_frame().map_or(sim.mode(), |f| f.mode);
        ui.label(format!("of {last} · mode {}", mode.name()));
        let live = ui
            .add_enabled(runner.replay_step().is_some(), egui::Button::new("Live"))
            .on_hover_text("Back to the run as it is now");
        out.push_if(live.clicked(), Action::ReplayAt(None));
    });
}
