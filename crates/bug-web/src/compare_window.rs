//! The compare windows: Run → Compare… (which runs to compare) and the
//! results panel beside the map while a comparison is open.
//!
//! Entry points: [`CompareDialog`] (its `show` hands back the runs the user
//! asked for, which the app turns into `Action::StartCompare`),
//! [`compare_panel`], [`run_colour`].

use bug_core::prelude::*;
use egui::{Color32, RichText, Sense, vec2};

use crate::action::{Action, Actions};
use crate::compare::{CompareEntry, Comparison, MAX_RUNS, ParamSource};

/// The colour of the comparison's run `i` (trail, car, H/L, table swatch):
/// Tableau's ten, which stay apart for the colour-blind.
pub fn run_colour(i: usize) -> Color32 {
    const PALETTE: [Color32; 10] = [
        Color32::from_rgb(31, 119, 180),
        Color32::from_rgb(255, 127, 14),
        Color32::from_rgb(44, 160, 44),
        Color32::from_rgb(214, 39, 40),
        Color32::from_rgb(148, 103, 189),
        Color32::from_rgb(140, 86, 75),
        Color32::from_rgb(227, 119, 194),
        Color32::from_rgb(127, 127, 127),
        Color32::from_rgb(188, 189, 34),
        Color32::from_rgb(23, 190, 207),
    ];
    PALETTE[i % PALETTE.len()]
}

/// A parameter set the dialog offers besides the document's.
#[derive(Debug, Clone, PartialEq)]
struct NamedSet {
    name: String,
    params: Params,
}

/// Run → Compare…: a list of runs, each an algorithm and a parameter set
/// (the document's, the defaults, or a copy of the document's saved here).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct CompareDialog {
    open: bool,
    /// Each run: the algorithm and the index of its set (0 = the document's,
    /// 1.. = `sets[i - 1]`).
    runs: Vec<(AlgorithmKind, usize)>,
    sets: Vec<NamedSet>,
}

impl CompareDialog {
    /// Opens on `current`'s runs if a comparison is open, else on the
    /// document's algorithm and the other patent algorithm.
    pub fn open(&mut self, algorithm: AlgorithmKind, current: Option<&[CompareEntry]>) {
        if self.sets.is_empty() {
            self.sets.push(NamedSet {
                name: "defaults".to_string(),
                params: Params::default(),
            });
        }
        self.runs = match current {
            Some(entries) => entries
                .iter()
                .map(|e| (e.algorithm, self.set_index(&e.params)))
                .collect(),
            None => {
                let other = if algorithm == AlgorithmKind::PolylineBug {
                    AlgorithmKind::ArcBug
                } else {
                    AlgorithmKind::PolylineBug
                };
                vec![(algorithm, 0), (other, 0)]
            }
        };
        self.open = true;
    }

    fn set_index(&mut self, source: &ParamSource) -> usize {
        match source {
            ParamSource::Document => 0,
            ParamSource::Set { name, params } => {
                let set = NamedSet {
                    name: name.clone(),
                    params: (**params).clone(),
                };
                let i = match self.sets.iter().position(|s| *s == set) {
                    Some(i) => i,
                    None => {
                        self.sets.push(set);
                        self.sets.len() - 1
                    }
                };
                i + 1
            }
        }
    }

    /// Whether it is shown.
    pub fn is_open(&self) -> bool {
        self.open
    }

    /// Closes it.
    pub fn close(&mut self) {
        self.open = false;
    }

    /// Adds a run of `algorithm` on the document's parameters (as the Add
    /// button does).
    pub fn add_run(&mut self, algorithm: AlgorithmKind) {
        if self.runs.len() < MAX_RUNS {
            self.runs.push((algorithm, 0));
        }
    }

    /// Saves a copy of `params` as a set named "set A", "set B", … and
    /// returns its name (the "Keep the document's parameters" button).
    pub fn save_set(&mut self, params: &Params) -> String {
        let saved = self.sets.len() - 1;
        let name = format!("set {}", char::from(b'A' + (saved % 26) as u8));
        self.sets.push(NamedSet {
            name: name.clone(),
            params: params.clone(),
        });
        name
    }

    /// Gives run `i` the algorithm `kind` (as its drop-down does); false if
    /// there is no such run.
    pub fn choose_algorithm(&mut self, i: usize, kind: AlgorithmKind) -> bool {
        self.runs.get_mut(i).map(|run| run.0 = kind).is_some()
    }

    /// Gives run `i` the set called `name` (`document` for the document's);
    /// false if there is no such run or set.
    pub fn choose_set(&mut self, i: usize, name: &str) -> bool {
        let index = if name == "document" {
            Some(0)
        } else {
            self.sets.iter().position(|s| s.name == name).map(|i| i + 1)
        };
        match (self.runs.get_mut(i), index) {
            (Some(run), Some(index)) => {
                run.1 = index;
                true
            }
            _ => false,
        }
    }

    /// The runs as the comparison takes them.
    pub fn entries(&self) -> Vec<CompareEntry> {
        self.runs
            .iter()
            .map(|&(algorithm, set)| CompareEntry {
                algorithm,
                params: match set.checked_sub(1).and_then(|i| self.sets.get(i)) {
                    None => ParamSource::Document,
                    Some(s) => ParamSource::Set {
                        name: s.name.clone(),
                        params: Box::new(s.params.clone()),
                    },
                },
            })
            .collect()
    }

    fn set_name(&self, index: usize) -> &str {
        match index.checked_sub(1).and_then(|i| self.sets.get(i)) {
            None => "document",
            Some(s) => &s.name,
        }
    }

    /// Shows the dialog; returns the runs when the user presses Compare.
    pub fn show(&mut self, ctx: &egui::Context, doc_params: &Params) -> Option<Vec<CompareEntry>> {
        if !self.open {
            return None;
        }
        let mut open = true;
        let mut asked = None;
        egui::Window::new("Compare runs")
            .open(&mut open)
            .resizable(false)
            .collapsible(false)
            .show(ctx, |ui| {
                ui.label("The same map, start and goal; each run its own algorithm and parameters.");
                ui.add_space(4.0);
                let mut remove = None;
                egui::Grid::new("compare_runs")
                    .num_columns(4)
                    .striped(true)
                    .show(ui, |ui| {
                        for i in 0..self.runs.len() {
                            let (rect, _) = ui.allocate_exact_size(vec2(14.0, 14.0), Sense::hover());
                            ui.painter().rect_filled(rect, 2.0, run_colour(i));
                            let (mut kind, mut set) = self.runs[i];
                            egui::ComboBox::from_id_salt(("compare_algorithm", i))
                                .selected_text(kind.name())
                                .show_ui(ui, |ui| {
                                    for &k in AlgorithmKind::ALL {
                                        ui.selectable_value(&mut kind, k, k.name());
                                    }
                                });
                            egui::ComboBox::from_id_salt(("compare_set", i))
                                .selected_text(self.set_name(set).to_string())
                                .show_ui(ui, |ui| {
                                    for s in 0..=self.sets.len() {
                                        ui.selectable_value(&mut set, s, self.set_name(s).to_string());
                                    }
                                });
                            self.runs[i] = (kind, set);
                            let can_remove = self.runs.len() > 2;
                            if ui.add_enabled(can_remove, egui::Button::new("×")).clicked() {
                                remove = Some(i);
                            }
                            ui.end_row();
                        }
                    });
                if let Some(i) = remove {
                    self.runs.remove(i);
                }
                ui.horizontal(|ui| {
                    let more = self.runs.len() < MAX_RUNS;
                    if ui.add_enabled(more, egui::Button::new("Add a run")).clicked() {
                        let next = AlgorithmKind::ALL
                            .iter()
                            .find(|k| !self.runs.iter().any(|(r, _)| r == *k))
                            .copied()
                            .unwrap_or(AlgorithmKind::PolylineBug);
                        self.add_run(next);
                    }
                    let keep = ui
                        .button("Keep the document's parameters as a set")
                        .on_hover_text("A copy of the parameters in force now; change them and compare the two");
                    if keep.clicked() {
                        self.save_set(doc_params);
                    }
                });
                ui.separator();
                if ui.button(RichText::new("Compare").strong()).clicked() {
                    asked = Some(self.entries());
                }
            });
        if !open {
            self.open = false;
        }
        if asked.is_some() {
            self.open = false;
        }
        asked
    }
}

/// Formats an optional figure, `–` when there is none.
fn figure(v: Option<f64>, digits: usize) -> String {
    v.map_or_else(|| "–".to_string(), |v| format!("{v:.digits$}"))
}

/// The results panel: the table, one row per run in its colour, and the
/// comparison's own Start/Pause, Step, Reset, Copy CSV and Close.
pub fn compare_panel(c: &Comparison, ui: &mut egui::Ui, out: &mut Actions) {
    ui.heading("Compare");
    ui.horizontal_wrapped(|ui| {
        let (label, action) = if c.is_running() {
            ("Pause", Action::Stop)
        } else {
            ("Start", Action::Start)
        };
        out.push_if(ui.button(label).clicked(), action);
        out.push_if(ui.button("Step").clicked(), Action::Step);
        out.push_if(ui.button("Reset").clicked(), Action::Reset);
        out.push_if(ui.button("Runs…").clicked(), Action::OpenCompare);
        out.push_if(ui.button("Copy CSV").clicked(), Action::CopyCompareCsv);
        out.push_if(ui.button("Close").clicked(), Action::CloseCompare);
    });
    ui.separator();
    egui::ScrollArea::both().show(ui, |ui| {
        egui::Grid::new("compare_results")
            .striped(true)
            .num_columns(9)
            .show(ui, |ui| {
                for head in [
                    "",
                    "run",
                    "outcome",
                    "steps",
                    "path",
                    "÷ shortest",
                    "H",
                    "L",
                    "clearance",
                ] {
                    ui.label(RichText::new(head).strong());
                }
                ui.end_row();
                for (i, r) in c.rows().iter().enumerate() {
                    let (rect, _) = ui.allocate_exact_size(vec2(14.0, 14.0), Sense::hover());
                    ui.painter().rect_filled(rect, 2.0, run_colour(i));
                    ui.label(&r.label);
                    ui.label(
                        r.outcome
                            .as_deref()
                            .unwrap_or(if r.steps > 0 { "running" } else { "–" }),
                    );
                    ui.label(r.steps.to_string());
                    ui.label(format!("{:.1}", r.path_length));
                    let ratio = match (r.ratio, r.shortest) {
                        (Some(x), _) => format!("{x:.2}"),
                        (None, Some(s)) => format!("– (of {s:.0})"),
                        (None, None) => format!("– ({})", r.reachable.as_deref().unwrap_or("–")),
                    };
                    ui.label(ratio);
                    ui.label(r.hits.to_string());
                    ui.label(r.leaves.to_string());
                    ui.label(figure(r.min_clearance.is_finite().then_some(r.min_clearance), 2));
                    ui.end_row();
                }
            });
    });
}
