//! The application: [`BugApp`], its persisted settings and the actions the
//! menus, tool bar, keyboard and JavaScript API share.
//!
//! Layout, as the patent's window (claims 5–6): menu bar and tool bar on
//! top, status bar at the bottom, legend on the right, the animated
//! display in the middle; dialogs and the help browser float above.

use alloc::sync::Arc;
use std::sync::Mutex;

use bug_core::prelude::*;
use serde::{Deserialize, Serialize};

use crate::document::{Document, Mark, blank_map};
use crate::files::{FileKind, Files, Incoming};
use crate::help::HelpBrowser;
use crate::history::History;
use crate::notice::Notices;
use crate::params_dialog::ParamsDialog;
use crate::run::{Runner, Speed};
use crate::sizing_window::SizingWindow;
use crate::tools::Tool;
use crate::view::{ViewCache, ViewSettings};

/// Storage key of the persisted settings (eframe's app key).
pub const SETTINGS_KEY: &str = eframe::APP_KEY;
/// Storage key of the persisted document (the scenario file JSON).
pub const DOCUMENT_KEY: &str = "bugsim.scenario";

/// Settings that persist across reloads, besides the document.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Settings {
    /// Zoom, pan, rotation and what is shown.
    pub view: ViewSettings,
    /// The current tool.
    pub tool: Tool,
    /// Brush and eraser radius, world units.
    pub brush_radius: f64,
    /// Wall thickness of the polygon/line tool, world units.
    pub wall_width: f64,
    /// Simulation speed.
    pub speed: Speed,
    /// Whether the legend panel is shown.
    pub show_legend: bool,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            view: ViewSettings::default(),
            tool: Tool::Brush,
            brush_radius: 6.0,
            wall_width: 4.0,
            speed: Speed::default(),
            show_legend: true,
        }
    }
}

/// The New map dialog's fields.
#[derive(Debug, Clone, PartialEq)]
pub struct NewMapDialog {
    /// Width text.
    pub width: String,
    /// Height text.
    pub height: String,
    /// The last error.
    pub error: Option<String>,
}

impl Default for NewMapDialog {
    fn default() -> Self {
        Self {
            width: "640".into(),
            height: "400".into(),
            error: None,
        }
    }
}

/// A mark waiting for its label.
#[derive(Debug, Clone, PartialEq)]
pub struct PendingMark {
    /// Where it goes.
    pub at: Point,
    /// The label being typed.
    pub label: String,
}

/// The window's state; see the module docs.
#[derive(Debug)]
pub struct BugApp {
    /// Persisted settings.
    pub settings: Settings,
    /// The scenario being edited.
    pub doc: Document,
    /// Bumped on every change of `doc`.
    pub doc_version: u64,
    /// The `doc_version` last written to storage.
    pub saved_version: u64,
    /// The current run.
    pub runner: Runner,
    /// Undo/redo of map edits.
    pub history: History,
    /// Error banner and toasts.
    pub notices: Notices,
    /// Parameters dialog.
    pub params_dialog: ParamsDialog,
    /// Mouse sizing window.
    pub sizing: SizingWindow,
    /// New map dialog, when open.
    pub new_map: Option<NewMapDialog>,
    /// A mark being labelled.
    pub pending_mark: Option<PendingMark>,
    /// Help browser.
    pub help: HelpBrowser,
    /// File picking, saving, printing for this platform.
    pub files: Files,
    /// Textures and per-frame state of the display.
    pub view_cache: ViewCache,
    /// Whether an export picture screenshot has been requested.
    pub screenshot_pending: bool,
    /// Where the screenshot callback leaves the picture.
    pub screenshot_slot: Arc<Mutex<Option<Arc<egui::ColorImage>>>>,
}

impl Default for BugApp {
    fn default() -> Self {
        Self {
            settings: Settings::default(),
            doc: Document::default(),
            doc_version: 1,
            saved_version: 1,
            runner: Runner::default(),
            history: History::default(),
            notices: Notices::default(),
            params_dialog: ParamsDialog::default(),
            sizing: SizingWindow::default(),
            new_map: None,
            pending_mark: None,
            help: HelpBrowser::default(),
            files: Files::default(),
            view_cache: ViewCache::default(),
            screenshot_pending: false,
            screenshot_slot: Arc::default(),
        }
    }
}

impl BugApp {
    /// Builds the app, restoring settings and the document from storage.
    pub fn new(cc: &eframe::CreationContext<'_>) -> Self {
        let mut app = Self::default();
        if let Some(storage) = cc.storage {
            app.restore(storage);
        }
        app.files.set_context(&cc.egui_ctx);
        app
    }

    /// Restores settings and the document from `storage`; a stored document
    /// that no longer reads is reported and kept under a backup key.
    pub fn restore(&mut self, storage: &dyn eframe::Storage) {
        if let Some(settings) = eframe::get_value::<Settings>(storage, SETTINGS_KEY) {
            self.settings = settings;
        }
        if let Some(text) = storage.get_string(DOCUMENT_KEY) {
            match Document::from_json(&text) {
                Ok(doc) => {
                    self.doc = doc;
                    self.doc_version += 1;
                    self.saved_version = self.doc_version;
                }
                Err(e) => self.notices.error(format!(
                    "The saved scenario could not be restored ({e}); the default scenario is open."
                )),
            }
        }
    }

    /// Writes settings and the document to `storage`.
    pub fn persist(&mut self, storage: &mut dyn eframe::Storage) {
        eframe::set_value(storage, SETTINGS_KEY, &self.settings);
        storage.set_string(DOCUMENT_KEY, self.doc.to_json());
        storage.flush();
        self.saved_version = self.doc_version;
    }

    /// Marks the document changed: the run is reset (it ran on the old
    /// document) and the change will be saved.
    pub fn touch(&mut self) {
        self.doc_version += 1;
        self.runner.reset();
    }

    // ----- Run menu ---------------------------------------------------

    /// Start (or resume); reports the core's message if the scenario cannot run.
    pub fn start(&mut self) -> Result<(), String> {
        self.runner.start(&self.doc).map_err(|e| self.fail(e.to_string()))
    }

    /// Stop (pause).
    pub fn stop(&mut self) {
        self.runner.stop();
    }

    /// Step: one cycle.
    pub fn step(&mut self) -> Result<(), String> {
        self.runner.step_once(&self.doc).map_err(|e| self.fail(e.to_string()))
    }

    /// Reset: back to the start.
    pub fn reset(&mut self) {
        self.runner.reset();
    }

    /// Selects the algorithm Start runs.
    pub fn set_algorithm(&mut self, kind: AlgorithmKind) {
        if self.doc.algorithm != kind {
            self.doc.algorithm = kind;
            self.touch();
        }
    }

    /// Replaces the parameters (already validated by the caller).
    pub fn set_params(&mut self, params: Params) {
        if self.doc.params != params {
            self.doc.params = params;
            self.touch();
        }
    }

    /// Places the start, if the car fits there (else the core's message).
    pub fn place_start(&mut self, start: crate::document::StartPose) -> Result<(), String> {
        self.doc.check_start(start).map_err(|e| self.fail(e.to_string()))?;
        self.doc.start = start;
        self.touch();
        Ok(())
    }

    /// Places the goal, if it is a free cell (else the core's message).
    pub fn place_goal(&mut self, goal: Point) -> Result<(), String> {
        self.doc.check_goal(goal).map_err(|e| self.fail(e.to_string()))?;
        self.doc.goal = goal;
        self.touch();
        Ok(())
    }

    /// Places the goal the walk distance ahead of the start.
    pub fn goal_from_walk(&mut self) -> Result<(), String> {
        let goal = self.doc.goal_from_walk().map_err(|e| self.fail(e.to_string()))?;
        self.place_goal(goal)
    }

    /// Adds a labelled mark (the run goes on: marks do not change it).
    pub fn add_mark(&mut self, mark: Mark) {
        self.doc.marks.push(mark);
        self.doc_version += 1;
    }

    /// Removes mark `index`, if there is one.
    pub fn remove_mark(&mut self, index: usize) {
        if index < self.doc.marks.len() {
            self.doc.marks.remove(index);
            self.doc_version += 1;
        }
    }

    // ----- Map editing ------------------------------------------------

    /// Records the map for undo before an edit.
    pub fn begin_edit(&mut self) {
        self.history.record(&self.doc.map);
    }

    /// Clears the map (undoable).
    pub fn clear_map(&mut self) {
        self.begin_edit();
        if crate::tools::clear_map(&mut self.doc.map) {
            self.touch();
        }
    }

    /// Undoes the last map edit.
    pub fn undo(&mut self) {
        if self.history.undo(&mut self.doc.map) {
            self.touch();
        }
    }

    /// Redoes the last undone map edit.
    pub fn redo(&mut self) {
        if self.history.redo(&mut self.doc.map) {
            self.touch();
        }
    }

    /// Replaces the map (new or imported; undoable). Start and goal stay
    /// where they still fit; one that does not is moved to the nearest free
    /// place and a message says so, so a new map never leaves a scenario
    /// that cannot run.
    pub fn replace_map(&mut self, map: OccupancyGrid) {
        self.begin_edit();
        self.doc.map = map;
        for moved in self.doc.fit_to_map() {
            self.notices.info(moved);
        }
        self.settings.view.fit();
        self.touch();
    }

    /// File → New map with the given size, or the core's message.
    pub fn new_map(&mut self, width: u32, height: u32) -> Result<(), String> {
        let map = blank_map(width, height).map_err(|e| self.fail(e.to_string()))?;
        self.replace_map(map);
        Ok(())
    }

    // ----- Files ------------------------------------------------------

    /// Opens a map file's bytes (by extension); on failure the message is
    /// shown and the map is left as it was.
    pub fn open_map_bytes(&mut self, name: &str, bytes: &[u8]) -> Result<(), String> {
        let map = crate::files::decode_map(name, bytes).map_err(|e| self.fail(e))?;
        self.notices.info(format!("Opened map {name}"));
        self.replace_map(map);
        Ok(())
    }

    /// Opens a scenario file's text; on failure the message is shown and
    /// nothing changes.
    pub fn open_scenario_text(&mut self, name: &str, text: &str) -> Result<(), String> {
        let doc = Document::from_json(text).map_err(|e| self.fail(format!("{name}: {e}")))?;
        doc.params
            .validate()
            .map_err(|e| self.fail(format!("{name}: invalid parameter: {e}")))?;
        self.history.record(&self.doc.map);
        self.doc = doc;
        self.settings.view.fit();
        self.params_dialog.close();
        self.touch();
        Ok(())
    }

    /// Handles files picked or dropped together: a ROS `.yaml` is paired
    /// with the picture it names; every other file is handled alone.
    pub fn receive_all(&mut self, files: Vec<Incoming>) {
        let is_yaml = |f: &Incoming| {
            let n = f.name.to_ascii_lowercase();
            n.ends_with(".yaml") || n.ends_with(".yml")
        };
        let (yamls, mut rest): (Vec<Incoming>, Vec<Incoming>) = files.into_iter().partition(is_yaml);
        for y in yamls {
            let text = String::from_utf8_lossy(&y.bytes).into_owned();
            let wanted = bug_core::io::parse_ros_yaml(&text, &y.name)
                .map(|m| crate::files::base_name(&m.image.display().to_string()).to_string());
            let picture = match &wanted {
                Ok(w) => rest.iter().position(|f| f.name == *w),
                Err(_) => None,
            };
            let result = match (wanted, picture) {
                (Err(e), _) => Err(e.to_string()),
                (Ok(w), None) => Err(format!(
                    "{}: a ROS map needs its picture {w} too: open or drop both files together",
                    y.name
                )),
                (Ok(_), Some(i)) => {
                    let img = rest.remove(i);
                    crate::files::decode_ros_map(&y.name, &text, &img.bytes)
                }
            };
            match result {
                Ok(map) => {
                    self.replace_map(map);
                    self.notices.info(format!("Opened ROS map {}", y.name));
                }
                Err(e) => {
                    self.fail(e);
                }
            }
        }
        for f in rest {
            self.receive(f);
        }
    }

    /// Handles a file picked or dropped.
    pub fn receive(&mut self, file: Incoming) {
        let kind = file.kind.unwrap_or_else(|| FileKind::guess(&file.name));
        let _ = match kind {
            FileKind::Scenario => match core::str::from_utf8(&file.bytes) {
                Ok(text) => self.open_scenario_text(&file.name, text),
                Err(_) => Err(self.fail(format!("{}: not a bugsim scenario: not UTF-8 text", file.name))),
            },
            FileKind::Map => self.open_map_bytes(&file.name, &file.bytes),
        };
    }

    /// File → Save map (PNG).
    pub fn save_map(&mut self) {
        match bug_core::io::map_to_png_bytes(&self.doc.map) {
            Ok(png) => self.files.save("map.png", "image/png", png),
            Err(e) => {
                self.fail(e.to_string());
            }
        }
    }

    /// File → Save scenario (JSON).
    pub fn save_scenario(&mut self) {
        let json = self.doc.to_json();
        self.files.save("scenario.json", "application/json", json.into_bytes());
    }

    /// File → Export run → report (JSON), as `bugsim run --json` writes it.
    pub fn export_report(&mut self) {
        let Some(sim) = self.runner.sim() else {
            self.fail("There is no run to export yet: press Start first.".to_string());
            return;
        };
        match serde_json::to_string_pretty(&sim.report()) {
            Ok(json) => self
                .files
                .save("report.json", "application/json", (json + "\n").into_bytes()),
            Err(e) => {
                self.fail(e.to_string());
            }
        }
    }

    /// File → Export run → trace (CSV), as `bugsim run --trace` writes it.
    pub fn export_trace(&mut self) {
        let Some(trace) = self.runner.sim().and_then(Simulation::trace) else {
            self.fail("There is no run to export yet: press Start first.".to_string());
            return;
        };
        let csv = trace.to_csv();
        self.files.save("trace.csv", "text/csv", csv.into_bytes());
    }

    /// File → Export picture: asks for a screenshot; it is saved when it arrives.
    pub fn export_picture(&mut self, ctx: &egui::Context) {
        self.screenshot_pending = true;
        let slot = self.screenshot_slot.clone();
        let wake = ctx.clone();
        ctx.request_screenshot(move |image| {
            if let Ok(mut s) = slot.lock() {
                *s = Some(image);
            }
            wake.request_repaint();
        });
    }

    /// File → Print.
    pub fn print(&mut self, ctx: &egui::Context) {
        if !self.files.print() {
            // No print dialog natively: export the picture instead, to print it.
            self.notices
                .info("Printing needs the browser; the picture is exported as PNG instead.");
            self.export_picture(ctx);
        }
    }

    /// Shows `message` in the error banner and returns it.
    pub fn fail(&mut self, message: String) -> String {
        self.notices.error(message.clone());
        message
    }

    // ----- Frame ------------------------------------------------------

    /// Shows the whole window for one frame (what `eframe::App::ui` does,
    /// minus storage; tests call this directly).
    pub fn show(&mut self, ui: &mut egui::Ui) {
        let ctx = ui.ctx().clone();
        self.files.set_context(&ctx);
        let incoming = self.files.take_incoming();
        if !incoming.is_empty() {
            self.receive_all(incoming);
        }
        self.receive_dropped(&ctx);
        self.receive_screenshot(&ctx);
        crate::menu::shortcuts(self, &ctx);
        self.help.sync_with_location(&ctx, &mut self.files);

        egui::Panel::top("menu_bar").show(ui, |ui| crate::menu::menu_bar(self, ui));
        egui::Panel::top("tool_bar").show(ui, |ui| crate::toolbar::tool_bar(self, ui));
        egui::Panel::bottom("status_bar").show(ui, |ui| crate::status::status_bar(self, ui));
        if self.settings.show_legend {
            egui::Panel::right("legend")
                .resizable(false)
                .default_size(170.0)
                .show(ui, |ui| crate::legend::legend(self, ui));
        }
        egui::CentralPanel::default_margins().show(ui, |ui| {
            crate::view::display(self, ui);
        });
        // Messages float over the bottom of the display, so it never moves under the mouse.
        let rect = self.view_cache.display_rect;
        if rect.is_positive() && !self.notices.items().is_empty() {
            egui::Area::new(egui::Id::unique("bugsim_notices"))
                .pivot(egui::Align2::LEFT_BOTTOM)
                .fixed_pos(rect.left_bottom() + egui::vec2(8.0, -8.0))
                .order(egui::Order::Foreground)
                .show(&ctx, |ui| {
                    ui.set_max_width(rect.width() - 16.0);
                    self.notices.show(ui);
                });
        }

        crate::params_dialog::show(self, &ctx);
        crate::sizing_window::show(self, &ctx);
        self.new_map_dialog(&ctx);
        self.mark_dialog(&ctx);
        crate::help::show(self, &ctx);
        self.files.show_dialogs(&ctx, &mut self.notices);

        let steps = self.runner.advance(self.settings.speed);
        if self.runner.is_running() || steps > 0 {
            ctx.request_repaint();
        }
    }

    fn receive_dropped(&mut self, ctx: &egui::Context) {
        let dropped = ctx.input(|i| i.raw.dropped_files.clone());
        if !dropped.is_empty() {
            self.files.receive_dropped(dropped);
        }
    }

    fn receive_screenshot(&mut self, ctx: &egui::Context) {
        if !self.screenshot_pending {
            return;
        }
        let image = self.screenshot_slot.lock().ok().and_then(|mut s| s.take());
        if let Some(image) = image {
            self.screenshot_pending = false;
            let crop = self.view_cache.display_rect;
            let ppp = ctx.pixels_per_point();
            match crate::files::screenshot_png(&image, crop, ppp) {
                Ok(png) => self.files.save("bugsim.png", "image/png", png),
                Err(e) => {
                    self.fail(e);
                }
            }
        }
    }

    fn new_map_dialog(&mut self, ctx: &egui::Context) {
        let Some(mut dlg) = self.new_map.take() else {
            return;
        };
        let mut keep = true;
        egui::Window::new("New map")
            .collapsible(false)
            .resizable(false)
            .show(ctx, |ui| {
                egui::Grid::new("new_map_grid").show(ui, |ui| {
                    ui.label("Width (cells)");
                    ui.text_edit_singleline(&mut dlg.width);
                    ui.end_row();
                    ui.label("Height (cells)");
                    ui.text_edit_singleline(&mut dlg.height);
                    ui.end_row();
                });
                if let Some(e) = &dlg.error {
                    ui.colored_label(egui::Color32::RED, e);
                }
                ui.horizontal(|ui| {
                    if ui.button("Create").clicked() {
                        match (dlg.width.trim().parse::<u32>(), dlg.height.trim().parse::<u32>()) {
                            (Ok(w), Ok(h))
                                if w <= bug_core::io::MAX_IMAGE_SIDE && h <= bug_core::io::MAX_IMAGE_SIDE =>
                            {
                                match self.new_map(w, h) {
                                    Ok(()) => keep = false,
                                    Err(e) => dlg.error = Some(e),
                                }
                            }
                            (Ok(_), Ok(_)) => {
                                dlg.error =
                                    Some(format!("a side may be at most {} cells", bug_core::io::MAX_IMAGE_SIDE))
                            }
                            _ => dlg.error = Some("width and height must be whole numbers".to_string()),
                        }
                    }
                    if ui.button("Cancel").clicked() {
                        keep = false;
                    }
                });
            });
        if keep {
            self.new_map = Some(dlg);
        }
    }

    fn mark_dialog(&mut self, ctx: &egui::Context) {
        let Some(mut pending) = self.pending_mark.take() else {
            return;
        };
        let mut keep = true;
        egui::Window::new("New mark")
            .collapsible(false)
            .resizable(false)
            .show(ctx, |ui| {
                ui.label(format!("Mark at ({:.1}, {:.1})", pending.at.x, pending.at.y));
                let r = ui.add(egui::TextEdit::singleline(&mut pending.label).hint_text("label"));
                let enter = r.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
                ui.horizontal(|ui| {
                    if ui.button("Add mark").clicked() || enter {
                        let label = if pending.label.trim().is_empty() {
                            format!("M{}", self.doc.marks.len() + 1)
                        } else {
                            pending.label.trim().to_string()
                        };
                        self.add_mark(Mark {
                            x: pending.at.x,
                            y: pending.at.y,
                            label,
                        });
                        keep = false;
                    }
                    if ui.button("Cancel").clicked() {
                        keep = false;
                    }
                });
            });
        if keep {
            self.pending_mark = Some(pending);
        }
    }
}

impl eframe::App for BugApp {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        self.show(ui);
        let pointer_down = ui.input(|i| i.pointer.any_down());
        if self.doc_version != self.saved_version
            && !pointer_down
            && let Some(storage) = frame.storage_mut()
        {
            self.persist(storage);
        }
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        self.persist(storage);
    }

    #[cfg(target_arch = "wasm32")]
    fn as_any_mut(&mut self) -> Option<&mut dyn core::any::Any> {
        Some(&mut *self)
    }
}
