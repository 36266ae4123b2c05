//! The application: [`BugApp`], its persisted [`Settings`], and its frame.
//!
//! Layout, as the patent's window (claims 5–6): menu bar and tool bar on
//! top, status bar at the bottom, legend on the right, the animated
//! display in the middle; dialogs and the help browser float above.
//!
//! Every panel and dialog only reads the app and pushes
//! [`Action`](crate::action::Action)s; at the end of the frame
//! [`BugApp::apply`] (in `apply.rs`, with the file actions in `io.rs`)
//! carries them out in order. Tests and the JavaScript API read the app
//! through the accessors below and change it with `apply`.

mod apply;
mod io;

use alloc::sync::Arc;
use std::sync::Mutex;

use bug_core::prelude::*;
use serde::{Deserialize, Serialize};

use crate::action::{Action, Actions};
use crate::compare::Comparison;
use crate::compare_window::CompareDialog;
use crate::dialogs::{MarkDialog, NewMapDialog, ShareDialog};
use crate::document::Document;
use crate::files::Files;
use crate::help::HelpBrowser;
use crate::history::History;
use crate::notice::Notices;
use crate::params_dialog::ParamsDialog;
use crate::reach_readout::ReachReadout;
use crate::run::{Runner, Speed};
use crate::sizing_window::SizingWindow;
use crate::tools::Tool;
use crate::view::{Scene, ViewCache, ViewSettings, ViewTransform};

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

/// The window's state; see the module docs.
#[derive(Debug)]
pub struct BugApp {
    /// Persisted settings.
    settings: Settings,
    /// The scenario being edited.
    doc: Document,
    /// Bumped on every change of `doc` (the display's caches follow it).
    doc_version: u64,
    /// The `doc_version` last written to storage.
    saved_version: u64,
    /// The current run.
    runner: Runner,
    /// Run → Compare's runs, while the comparison is open (it then takes
    /// Start, Stop, Step and Reset, and the display shows its runs).
    compare: Option<Comparison>,
    /// Run → Compare….
    compare_dialog: CompareDialog,
    /// Undo/redo of map edits.
    history: History,
    /// Error banner and toasts.
    notices: Notices,
    /// Run → Parameters….
    params_dialog: ParamsDialog,
    /// Run → Size car and antennae with the mouse.
    sizing: SizingWindow,
    /// File → New map….
    new_map: NewMapDialog,
    /// The label of a new mark.
    mark_dialog: MarkDialog,
    /// File → Copy link's window.
    share_dialog: ShareDialog,
    /// The URL fragment last looked at for a share link.
    seen_hash: Option<String>,
    /// Help browser.
    help: HelpBrowser,
    /// File picking, saving, printing for this platform.
    files: Files,
    /// Textures and per-frame state of the display.
    view_cache: ViewCache,
    /// The status bar's "reachable: …" readout.
    reach: ReachReadout,
    /// Actions asked for by the floating windows or outside a frame,
    /// applied with the next frame's.
    queue: Actions,
    /// Whether an export picture screenshot has been requested.
    screenshot_pending: bool,
    /// Where the screenshot callback leaves the picture.
    screenshot_slot: Arc<Mutex<Option<Arc<egui::ColorImage>>>>,
}

impl Default for BugApp {
    fn default() -> Self {
        Self {
            settings: Settings::default(),
            doc: Document::default(),
            doc_version: 1,
            saved_version: 1,
            runner: Runner::default(),
            compare: None,
            compare_dialog: CompareDialog::default(),
            history: History::default(),
            notices: Notices::default(),
            params_dialog: ParamsDialog::default(),
            sizing: SizingWindow::default(),
            new_map: NewMapDialog::default(),
            mark_dialog: MarkDialog::default(),
            share_dialog: ShareDialog::default(),
            seen_hash: None,
            help: HelpBrowser::default(),
            files: Files::default(),
            view_cache: ViewCache::default(),
            reach: ReachReadout::default(),
            queue: Actions::default(),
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
    /// that no longer reads is reported and the default scenario stays open.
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

    // ----- Reading the app ---------------------------------------------

    /// The scenario being edited.
    pub fn doc(&self) -> &Document {
        &self.doc
    }

    /// The persisted settings: view, tool, sizes, speed.
    pub fn settings(&self) -> &Settings {
        &self.settings
    }

    /// The current run.
    pub fn runner(&self) -> &Runner {
        &self.runner
    }

    /// The open comparison, if any.
    pub fn comparison(&self) -> Option<&Comparison> {
        self.compare.as_ref()
    }

    /// Run → Compare….
    pub fn compare_dialog(&self) -> &CompareDialog {
        &self.compare_dialog
    }

    /// Run → Compare…, to choose runs as clicking would.
    pub fn compare_dialog_mut(&mut self) -> &mut CompareDialog {
        &mut self.compare_dialog
    }

    /// Whether the comparison, if one is open, or else the single run is
    /// stepping (what Space toggles).
    pub fn is_stepping(&self) -> bool {
        match &self.compare {
            Some(c) => c.is_running(),
            None => self.runner.is_running(),
        }
    }

    /// Undo/redo of map edits.
    pub fn history(&self) -> &History {
        &self.history
    }

    /// The error banner and toasts.
    pub fn notices(&self) -> &Notices {
        &self.notices
    }

    /// Run → Parameters….
    pub fn params_dialog(&self) -> &ParamsDialog {
        &self.params_dialog
    }

    /// Run → Parameters…, to fill its fields as typing would.
    pub fn params_dialog_mut(&mut self) -> &mut ParamsDialog {
        &mut self.params_dialog
    }

    /// The mouse sizing window.
    pub fn sizing(&self) -> &SizingWindow {
        &self.sizing
    }

    /// File → New map….
    pub fn new_map_dialog(&self) -> &NewMapDialog {
        &self.new_map
    }

    /// File → New map…, to fill its fields as typing would.
    pub fn new_map_dialog_mut(&mut self) -> &mut NewMapDialog {
        &mut self.new_map
    }

    /// The new mark's label dialog.
    pub fn mark_dialog(&self) -> &MarkDialog {
        &self.mark_dialog
    }

    /// The new mark's label dialog, to type the label as typing would.
    pub fn mark_dialog_mut(&mut self) -> &mut MarkDialog {
        &mut self.mark_dialog
    }

    /// File → Copy link's window.
    pub fn share_dialog(&self) -> &ShareDialog {
        &self.share_dialog
    }

    /// The help browser.
    pub fn help(&self) -> &HelpBrowser {
        &self.help
    }

    /// Opening, saving and printing on this platform.
    pub fn files(&self) -> &Files {
        &self.files
    }

    /// Opening and saving, to fill the native path prompt as typing would.
    pub fn files_mut(&mut self) -> &mut Files {
        &mut self.files
    }

    /// The display's world ↔ screen mapping of the last frame, once shown.
    pub fn view_transform(&self) -> Option<ViewTransform> {
        self.view_cache.transform
    }

    /// The world point under the pointer on the display, if it is there.
    pub fn hover(&self) -> Option<Point> {
        self.view_cache.hover
    }

    /// The status bar's reachability readout ("reachable: yes, shortest
    /// 412"), `(updating)` until the frame after a change computes it.
    pub fn reach_text(&self) -> String {
        self.reach.text(self.doc_version)
    }

    /// Whether an Export picture waits for its screenshot.
    pub fn screenshot_pending(&self) -> bool {
        self.screenshot_pending
    }

    /// Queues `action` for the end of the next frame (as a widget would).
    pub fn send(&mut self, action: Action) {
        self.queue.push(action);
    }

    // ----- Frame ------------------------------------------------------

    /// Shows the whole window for one frame (what `eframe::App::ui` does,
    /// minus storage; tests call this directly), applying the actions the
    /// frame asks for.
    pub fn show(&mut self, ui: &mut egui::Ui) {
        let ctx = ui.ctx().clone();
        let mut actions = core::mem::take(&mut self.queue);
        self.files.set_context(&ctx);
        let incoming = self.files.take_incoming();
        if !incoming.is_empty() {
            actions.push(Action::OpenFiles(incoming));
        }
        self.receive_dropped(&ctx);
        self.receive_screenshot(&ctx);
        crate::menu::shortcuts(self, &ctx, &mut actions);
        self.help.sync_with_location(&ctx, &mut self.files);
        self.follow_share_link(&mut actions);

        egui::Panel::top("menu_bar").show(ui, |ui| crate::menu::menu_bar(self, ui, &mut actions));
        egui::Panel::top("tool_bar").show(ui, |ui| crate::toolbar::tool_bar(self, ui, &mut actions));
        egui::Panel::bottom("status_bar").show(ui, |ui| crate::status::status_bar(self, ui));
        if self.compare.is_none() && crate::timeline::shown(&self.runner) {
            egui::Panel::bottom("timeline").show(ui, |ui| crate::timeline::timeline(&self.runner, ui, &mut actions));
        }
        if let Some(c) = &self.compare {
            egui::Panel::right("compare")
                .resizable(true)
                .default_size(540.0)
                .show(ui, |ui| crate::compare_window::compare_panel(c, ui, &mut actions));
        }
        if self.settings.show_legend {
            egui::Panel::right("legend")
                .resizable(false)
                .default_size(170.0)
                .show(ui, |ui| crate::legend::legend(&self.doc, ui, &mut actions));
        }
        egui::CentralPanel::default_margins().show(ui, |ui| {
            let scene = Scene {
                doc: &self.doc,
                doc_version: self.doc_version,
                settings: &self.settings,
                sim: self.runner.sim(),
                replay: self.runner.replay_frame(),
                compare: self.compare.as_ref(),
                sizing: &self.sizing,
            };
            crate::view::display(ui, &mut self.view_cache, &scene, &mut actions);
        });
        // The one place a frame's actions take effect: after the panels and
        // before the floating windows, so a window a menu opens is drawn in
        // this frame and a failure shows in this frame's banner. What the
        // windows answer is queued and applied here in the next frame.
        let asked = !actions.is_empty();
        for action in actions.take() {
            // A failure is already in the error banner; nothing else to do.
            let _ = self.apply(action);
        }
        self.show_notices(&ctx);
        self.show_dialogs(&ctx);
        let reach_due = self.reach.refresh(&self.doc, self.doc_version);

        let steps = self.advance_run();
        if asked || reach_due || !self.queue.is_empty() || self.is_stepping() || steps > 0 {
            ctx.request_repaint();
        }
    }

    /// Runs what a frame runs of a running simulation (or comparison), at
    /// the set speed; returns the steps (rounds) run (tests step a run
    /// frame by frame with it).
    pub fn advance_run(&mut self) -> u64 {
        match self.compare.as_mut() {
            Some(c) => c.advance(self.settings.speed),
            None => self.runner.advance(self.settings.speed),
        }
    }

    /// Messages float over the bottom of the display, so it never moves
    /// under the mouse.
    fn show_notices(&mut self, ctx: &egui::Context) {
        let rect = self.view_cache.display_rect;
        if rect.is_positive() && !self.notices.items().is_empty() {
            egui::Area::new(egui::Id::unique("bugsim_notices"))
                .pivot(egui::Align2::LEFT_BOTTOM)
                .fixed_pos(rect.left_bottom() + egui::vec2(8.0, -8.0))
                .order(egui::Order::Foreground)
                .show(ctx, |ui| {
                    ui.set_max_width(rect.width() - 16.0);
                    self.notices.show(ui);
                });
        }
    }

    /// The floating windows; each owns its state and hands back what the
    /// user asked for, which is queued for the next frame.
    fn show_dialogs(&mut self, ctx: &egui::Context) {
        let actions = &mut self.queue;
        if let Some(params) = self.params_dialog.show(ctx, &self.doc.params) {
            actions.push(Action::SetParams(params));
            match self.params_dialog.verdict() {
                Ok(note) => self.notices.info(note),
                Err(e) => self.notices.error(e),
            }
        }
        let start = self.doc.start.pose();
        let hover = self.view_cache.hover;
        if let Some(sizes) = self.sizing.show(ctx, &start, &self.doc.params, hover) {
            actions.push(Action::SetSizes(sizes));
        }
        if let Some((width, height)) = self.new_map.show(ctx) {
            actions.push(Action::NewMap { width, height });
        }
        if let Some(mark) = self.mark_dialog.show(ctx, self.doc.marks.len()) {
            actions.push(Action::AddMark(mark));
        }
        if let Some(entries) = self.compare_dialog.show(ctx, &self.doc.params) {
            actions.push(Action::StartCompare(entries));
        }
        self.share_dialog.show(ctx);
        self.help.show(ctx);
        self.files.show_dialogs(ctx, &mut self.notices);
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
