//! Run → Parameters…: every parameter of `bug_core::params::Params` in one
//! dialog, checked field by field with the core's own rules and messages.
//!
//! Entry points: [`ParamsDialog`] (its `show` hands back the parameters to
//! put in force), [`GROUPS`]. On opening, each
//! field shows the value in force (the patent defaults on a fresh window).
//! Apply takes the fields in order: a field is accepted only if
//! `Params::set` parses it and `Params::validate` accepts the parameters
//! with it; a rejected field keeps its old value and shows the core's
//! message. Reset to defaults puts the patent defaults back.

use bug_core::params::PARAM_NAMES;
use bug_core::prelude::*;

/// The dialog's groups: (title, [(parameter name, what it is)]). Together
/// they list every name of `bug_core::params::PARAM_NAMES` once.
pub const GROUPS: &[(&str, &[(&str, &str)])] = &[
    (
        "Scenario",
        &[
            ("walk_distance", "start-to-goal distance for Goal from walk distance"),
            ("step", "distance per sensor reading (one cycle)"),
            ("goal_tolerance", "the run ends this close to the goal"),
        ],
    ),
    (
        "Car and sensor",
        &[
            ("car_length", "body length"),
            ("car_width", "body width"),
            ("sensor_range", "laser range (also the free-walk check)"),
            ("fov_deg", "field of view, degrees"),
            ("sensor_resolution_deg", "angle between rays, degrees"),
            ("range_noise", "Gaussian range noise σ (0 = exact)"),
            ("noise_seed", "seed of the range noise"),
        ],
    ),
    (
        "Polyline Bug antennae",
        &[
            ("small_arc_radius", "small semicircle Dscs radius W1"),
            ("large_arc_radius", "large semicircle Dscb radius W2"),
            ("rect_length", "front rectangle length"),
            ("rect_width", "front rectangle width (= 2·W2)"),
        ],
    ),
    (
        "Arc Bug antennae and tentacles",
        &[
            ("small_rect_width", "small rectangle Drecs width"),
            ("large_rect_width", "large rectangle Drecb width"),
            ("rect_antenna_length", "rectangle length from the centre"),
            ("min_turn_radius", "minimum turning radius"),
            ("rho", "ρ: tentacle spread (> 1)"),
            ("tentacles_per_side", "tentacles on each side"),
            ("tentacle_length", "arc length of a tentacle"),
            ("tentacle_spacing", "spacing of tentacle samples"),
        ],
    ),
    (
        "Boundary following",
        &[
            ("straight_distance", "straight phase length"),
            ("approach_angle_deg", "approach-turn angle limit, degrees"),
            ("leave_margin", "a leave point must be this much closer"),
        ],
    ),
    (
        "Run limits",
        &[
            ("max_steps", "step limit"),
            ("stuck_steps", "cycles without motion before stuck"),
            ("trace_every", "keep every Nth pose in the trace"),
        ],
    ),
];

/// The text of parameter `name` as the dialog shows it.
pub fn value_text(p: &Params, name: &str) -> String {
    p.get(name).map(|v| format!("{v}")).unwrap_or_default()
}

/// Why `text` cannot be the value of `name` on top of `base`, in the
/// core's words; `None` if it can.
pub fn check_field(base: &Params, name: &str, text: &str) -> Option<String> {
    let mut trial = base.clone();
    if let Err(e) = trial.set(name, text) {
        return Some(e.to_string());
    }
    trial.validate().err().map(|e| e.to_string())
}

/// The dialog's state.
#[derive(Debug, Clone)]
pub struct ParamsDialog {
    open: bool,
    /// The text of each field, by name.
    fields: Vec<(&'static str, String)>,
    /// The message of each field rejected by the last Apply.
    errors: Vec<(&'static str, String)>,
    /// What the last Apply or Reset did, for the status: a note, or the
    /// error naming the first rejected field.
    verdict: Result<String, String>,
}

impl Default for ParamsDialog {
    fn default() -> Self {
        Self {
            open: false,
            fields: Vec::new(),
            errors: Vec::new(),
            verdict: Ok(String::new()),
        }
    }
}

impl ParamsDialog {
    /// Opens the dialog on the values in force.
    pub fn open(&mut self, params: &Params) {
        self.open = true;
        self.load(params);
    }

    /// Closes it.
    pub fn close(&mut self) {
        self.open = false;
        self.errors.clear();
    }

    /// Whether it is shown.
    pub fn is_open(&self) -> bool {
        self.open
    }

    fn load(&mut self, params: &Params) {
        self.fields = PARAM_NAMES.iter().map(|&n| (n, value_text(params, n))).collect();
        self.errors.clear();
    }

    /// The text of field `name`.
    pub fn field(&self, name: &str) -> Option<&str> {
        self.fields.iter().find(|(n, _)| *n == name).map(|(_, t)| t.as_str())
    }

    /// Sets the text of field `name` (as typing would).
    pub fn set_field(&mut self, name: &str, text: &str) {
        if let Some((_, t)) = self.fields.iter_mut().find(|(n, _)| *n == name) {
            *t = text.to_string();
        }
    }

    /// The message shown under field `name`, if it was rejected.
    pub fn error(&self, name: &str) -> Option<&str> {
        self.errors.iter().find(|(n, _)| *n == name).map(|(_, e)| e.as_str())
    }

    /// What the last Apply or Reset to defaults did: `Ok` with a note, or
    /// `Err` with how many fields kept their old value and why the first did.
    pub fn verdict(&self) -> Result<&str, &str> {
        self.verdict.as_deref().map_err(String::as_str)
    }

    /// Applies the fields to `params` in order; returns the accepted
    /// parameters (always valid if `params` was). Rejected fields keep
    /// their old value and their message is kept for display.
    pub fn apply(&mut self, params: &Params) -> Params {
        let mut accepted = params.clone();
        self.errors.clear();
        for (name, text) in &self.fields {
            if value_text(&accepted, name) == text.trim() {
                continue;
            }
            match check_field(&accepted, name, text) {
                None => {
                    let _ = accepted.set(name, text);
                }
                Some(e) => self.errors.push((name, e)),
            }
        }
        // Fields show what is now in force; rejected ones their old value.
        let errors = core::mem::take(&mut self.errors);
        self.load(&accepted);
        self.errors = errors;
        self.verdict = match self.errors.first() {
            None => Ok("Parameters applied".to_string()),
            Some((n, e)) => Err(format!(
                "{} parameter(s) kept their old value — {n}: {e}",
                self.errors.len()
            )),
        };
        accepted
    }

    /// Shows the dialog when open, on the parameters in force; returns the
    /// parameters to put in force when the user presses Apply (the fields
    /// the core accepts) or Reset to defaults. [`ParamsDialog::verdict`]
    /// then says what happened.
    pub fn show(&mut self, ctx: &egui::Context, current: &Params) -> Option<Params> {
        if !self.open {
            return None;
        }
        let mut open = true;
        let mut apply = false;
        let mut reset = false;
        egui::Window::new("Parameters")
            .open(&mut open)
            .default_width(460.0)
            .default_pos([24.0, 110.0])
            .default_height(520.0)
            .show(ctx, |ui| {
                ui.label("Values in force; the patent's defaults on a fresh window. Apply checks each field with the engine's rules.");
                ui.horizontal(|ui| {
                    apply = ui.button("Apply").clicked();
                    reset = ui.button("Reset to defaults").clicked();
                });
                ui.separator();
                egui::ScrollArea::vertical().show(ui, |ui| self.groups(ui, current));
            });
        if !open {
            self.close();
        }
        if apply {
            return Some(self.apply(current));
        }
        if reset {
            self.load(&Params::default());
            self.verdict = Ok("Parameters reset to the patent defaults".to_string());
            return Some(Params::default());
        }
        None
    }

    fn groups(&mut self, ui: &mut egui::Ui, current: &Params) {
        for (title, fields) in GROUPS {
            egui::CollapsingHeader::new(*title).default_open(true).show(ui, |ui| {
                egui::Grid::new(*title).num_columns(3).striped(true).show(ui, |ui| {
                    for (name, what) in *fields {
                        let label = ui.label(*name).on_hover_text(*what);
                        if let Some((_, text)) = self.fields.iter_mut().find(|(n, _)| n == name) {
                            ui.add(egui::TextEdit::singleline(text).desired_width(90.0).id_salt(*name))
                                .labelled_by(label.id);
                            let live = check_field(current, name, text);
                            ui.label(egui::RichText::new(*what).small().weak());
                            ui.end_row();
                            let shown = self
                                .errors
                                .iter()
                                .find(|(n, _)| n == name)
                                .map(|(_, e)| e.clone())
                                .or(live);
                            if let Some(e) = shown {
                                ui.label("");
                                ui.colored_label(egui::Color32::from_rgb(255, 90, 90), e);
                                ui.end_row();
                            }
                        }
                    }
                });
            });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn groups_list_every_parameter_once() {
        let mut names: Vec<&str> = GROUPS.iter().flat_map(|(_, f)| f.iter().map(|(n, _)| *n)).collect();
        names.sort_unstable();
        let mut all: Vec<&str> = PARAM_NAMES.to_vec();
        all.sort_unstable();
        assert_eq!(names, all);
    }
}
