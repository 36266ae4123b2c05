//! Run → Parameters…: every parameter of `bug_core::params::Params` in one
//! dialog, laid out from the core's parameter table and checked field by
//! field with the core's own rules and messages.
//!
//! Entry points: [`ParamsDialog`] (its `show` hands back the parameters to
//! put in force), [`field_label`], [`value_text`]. Each row of
//! `bug_core::params::PARAM_TABLE` is one field, under its group's
//! heading, labelled with its human name and unit ("Car length (cells)");
//! the key and the doc line are in the tooltip, the valid range beside the
//! field. On opening, each field shows the value in force (the patent
//! defaults on a fresh window). Apply takes the fields in table order: a
//! field is accepted only if the core parses it and `Params::validate`
//! accepts the parameters with it; a rejected field keeps its old value and
//! shows the core's message. Reset to defaults puts the patent defaults back;
//! a preset button writes that preset's values over the fields in force
//! (`bug_core::params::Preset`). Parameters changed elsewhere while the
//! dialog is open (the Run menu's preset, undo) reload its fields.

use bug_core::params::{PARAM_TABLE, ParamGroup, ParamSpec, Preset, param_spec};
use bug_core::prelude::*;

/// The label of a parameter's field: its human name, and its unit in
/// brackets when it has one ("Car length (cells)", "Rho").
pub fn field_label(spec: &ParamSpec) -> String {
    if spec.unit.is_empty() {
        spec.label.to_string()
    } else {
        format!("{} ({})", spec.label, spec.unit)
    }
}

/// The tooltip of a parameter's field: the key files and the command line
/// use, and the doc line.
fn field_hint(spec: &ParamSpec) -> String {
    format!("{} — {}", spec.key, without_cjk_terms(spec.doc))
}

/// `doc` without the patent's Chinese terms in brackets (" (车身长)"): the
/// app's fonts have no CJK glyphs, so they would show as empty boxes.
fn without_cjk_terms(doc: &str) -> String {
    let mut out = String::with_capacity(doc.len());
    let mut rest = doc;
    while let Some(open) = rest.find(" (") {
        let Some(len) = rest[open..].find(')') else {
            break;
        };
        let inner = &rest[open + 2..open + len];
        out.push_str(&rest[..open]);
        if !inner.chars().any(|c| c >= '\u{2E80}') {
            out.push_str(&rest[open..=open + len]);
        }
        rest = &rest[open + len + 1..];
    }
    out.push_str(rest);
    out
}

/// The text of parameter `key` as the dialog shows it (empty for an
/// unknown key).
pub fn value_text(p: &Params, key: &str) -> String {
    param_spec(key).map(|s| format!("{}", s.get(p))).unwrap_or_default()
}

/// Why `text` cannot be the value of `spec` on top of `base`, in the
/// core's words; `None` if it can.
fn check_field(base: &Params, spec: &ParamSpec, text: &str) -> Option<String> {
    let mut trial = base.clone();
    if let Err(e) = spec.set_text(&mut trial, text) {
        return Some(e.to_string());
    }
    trial.validate().err().map(|e| e.to_string())
}

/// The dialog's state.
#[derive(Debug, Clone)]
pub struct ParamsDialog {
    open: bool,
    /// The text of each field, in table order.
    fields: Vec<(&'static ParamSpec, String)>,
    /// The message of each field rejected by the last Apply, by key.
    errors: Vec<(&'static str, String)>,
    /// What the last Apply or Reset did, for the status: a note, or the
    /// error naming the first rejected field.
    verdict: Result<String, String>,
    /// The parameters the fields were loaded from.
    loaded: Params,
}

impl Default for ParamsDialog {
    fn default() -> Self {
        Self {
            open: false,
            fields: Vec::new(),
            errors: Vec::new(),
            verdict: Ok(String::new()),
            loaded: Params::default(),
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
        self.fields = PARAM_TABLE.iter().map(|s| (s, format!("{}", s.get(params)))).collect();
        self.errors.clear();
        self.loaded = params.clone();
    }

    /// The text of the field of parameter `key`.
    pub fn field(&self, key: &str) -> Option<&str> {
        self.fields.iter().find(|(s, _)| s.key == key).map(|(_, t)| t.as_str())
    }

    /// Sets the text of the field of parameter `key` (as typing would).
    pub fn set_field(&mut self, key: &str, text: &str) {
        if let Some((_, t)) = self.fields.iter_mut().find(|(s, _)| s.key == key) {
            *t = text.to_string();
        }
    }

    /// The message shown under the field of `key`, if it was rejected.
    pub fn error(&self, key: &str) -> Option<&str> {
        self.errors.iter().find(|(k, _)| *k == key).map(|(_, e)| e.as_str())
    }

    /// What the last Apply or Reset to defaults did: `Ok` with a note, or
    /// `Err` with how many fields kept their old value and why the first did.
    pub fn verdict(&self) -> Result<&str, &str> {
        self.verdict.as_deref().map_err(String::as_str)
    }

    /// Applies the fields to `params` in table order; returns the accepted
    /// parameters (always valid if `params` was). Rejected fields keep
    /// their old value and their message is kept for display.
    pub fn apply(&mut self, params: &Params) -> Params {
        let mut accepted = params.clone();
        let mut errors = Vec::new();
        for (spec, text) in &self.fields {
            if format!("{}", spec.get(&accepted)) == text.trim() {
                continue;
            }
            match check_field(&accepted, spec, text) {
                None => {
                    let _ = spec.set_text(&mut accepted, text);
                }
                Some(e) => errors.push((spec.key, e)),
            }
        }
        // Fields show what is now in force; rejected ones their old value.
        self.load(&accepted);
        self.verdict = match errors.first() {
            None => Ok("Parameters applied".to_string()),
            Some((key, e)) => Err(format!(
                "{} parameter(s) kept their old value — {key}: {e}",
                errors.len()
            )),
        };
        self.errors = errors;
        accepted
    }

    /// Writes `preset`'s values over `current` and shows them; returns the
    /// parameters to put in force: those, or `current` unchanged (and the
    /// core's message in the verdict) when they cannot run.
    pub fn choose(&mut self, preset: Preset, current: &Params) -> Option<Params> {
        let mut params = current.clone();
        preset.apply(&mut params);
        if let Err(e) = params.validate() {
            self.verdict = Err(format!("Preset {} cannot run here: {e}", preset.label()));
            return Some(current.clone());
        }
        self.load(&params);
        self.verdict = Ok(format!("Preset {} applied", preset.label()));
        Some(params)
    }

    /// Shows the dialog when open, on the parameters in force; returns the
    /// parameters to put in force when the user presses Apply (the fields
    /// the core accepts) or Reset to defaults. [`ParamsDialog::verdict`]
    /// then says what happened.
    pub fn show(&mut self, ctx: &egui::Context, current: &Params) -> Option<Params> {
        if !self.open {
            return None;
        }
        if self.loaded != *current {
            self.load(current);
        }
        let mut open = true;
        let mut apply = false;
        let mut reset = false;
        let mut chosen = None;
        egui::Window::new("Parameters")
            .open(&mut open)
            .default_width(460.0)
            .default_pos([24.0, 110.0])
            .default_height(520.0)
            .show(ctx, |ui| {
                ui.label(
                    "Values in force; the patent's defaults on a fresh window. Apply checks each field with the \
                     engine's rules. Hover a name for its key and what it does.",
                );
                ui.horizontal(|ui| {
                    apply = ui.button("Apply").clicked();
                    reset = ui.button("Reset to defaults").clicked();
                });
                ui.horizontal(|ui| {
                    ui.label("Preset:");
                    let now = Preset::of(current);
                    for &preset in Preset::ALL {
                        let hint = crate::menu::preset_hint(preset);
                        if ui
                            .selectable_label(now == Some(preset), preset.label())
                            .on_hover_text(hint)
                            .clicked()
                        {
                            chosen = Some(preset);
                        }
                    }
                });
                ui.separator();
                egui::ScrollArea::vertical().show(ui, |ui| {
                    for &group in ParamGroup::ALL.iter() {
                        self.group(ui, group, current);
                    }
                });
            });
        if !open {
            self.close();
        }
        if apply {
            return Some(self.apply(current));
        }
        if let Some(preset) = chosen {
            return self.choose(preset, current);
        }
        if reset {
            self.load(&Params::default());
            self.verdict = Ok("Parameters reset to the patent defaults".to_string());
            return Some(Params::default());
        }
        None
    }

    /// One group's heading and its fields: label, text field, valid range,
    /// and the message of a value the core refuses.
    fn group(&mut self, ui: &mut egui::Ui, group: ParamGroup, current: &Params) {
        let title = group.label();
        egui::CollapsingHeader::new(title).default_open(true).show(ui, |ui| {
            egui::Grid::new(title).num_columns(3).striped(true).show(ui, |ui| {
                for (spec, text) in self.fields.iter_mut().filter(|(s, _)| s.group == group) {
                    let hint = field_hint(spec);
                    let label = ui.label(field_label(spec)).on_hover_text(&hint);
                    ui.add(egui::TextEdit::singleline(text).desired_width(90.0).id_salt(spec.key))
                        .labelled_by(label.id)
                        .on_hover_text(&hint);
                    ui.label(egui::RichText::new(spec.range_text()).small().weak());
                    ui.end_row();
                    let live = check_field(current, spec, text);
                    let shown = self
                        .errors
                        .iter()
                        .find(|(k, _)| *k == spec.key)
                        .map(|(_, e)| e.clone())
                        .or(live);
                    if let Some(e) = shown {
                        ui.label("");
                        ui.colored_label(egui::Color32::from_rgb(255, 90, 90), e);
                        ui.end_row();
                    }
                }
            });
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_parameter_has_one_field_under_its_group() {
        let mut d = ParamsDialog::default();
        d.open(&Params::default());
        assert_eq!(d.fields.len(), PARAM_TABLE.len());
        for spec in PARAM_TABLE {
            assert!(ParamGroup::ALL.contains(&spec.group), "{} has a shown group", spec.key);
            assert_eq!(
                d.field(spec.key),
                Some(value_text(&Params::default(), spec.key).as_str())
            );
        }
    }

    #[test]
    fn labels_carry_the_unit_and_the_tooltip_the_key() {
        let spec = param_spec("car_length").expect("a parameter");
        assert!(field_label(spec).starts_with(spec.label));
        if !spec.unit.is_empty() {
            assert!(field_label(spec).ends_with(&format!("({})", spec.unit)));
        }
        assert!(field_hint(spec).starts_with("car_length — "));
    }

    #[test]
    fn tooltips_drop_the_chinese_terms_the_fonts_lack() {
        assert_eq!(
            without_cjk_terms("body length (车身长), centred on the reference point"),
            "body length, centred on the reference point"
        );
        assert_eq!(
            without_cjk_terms("spread (> 1) of tentacles (触角)"),
            "spread (> 1) of tentacles"
        );
        for spec in PARAM_TABLE {
            assert!(!field_hint(spec).chars().any(|c| c >= '\u{2E80}'), "{}", spec.key);
        }
    }
}
