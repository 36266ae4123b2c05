//! [`BugApp::apply`]: the one place the app changes, action by action,
//! and [`BugApp::edit_map`], the one way the map changes.

use bug_core::prelude::*;

use super::BugApp;
use crate::action::{Action, Export, MapEdit};
use crate::compare::{CompareEntry, Comparison};
use crate::document::{Document, StartPose, blank_map};
use crate::tools;

/// Whether a map edit begins an undo step or joins the last one.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum UndoStep {
    /// Record the map as it is now, so undo comes back here.
    Begin,
    /// Continue the step begun by an earlier edit (the rest of a brush stroke).
    Join,
}

impl BugApp {
    /// Carries out `action`. A failure is shown in the error banner with
    /// the core's message, and that message is returned (the JavaScript
    /// API throws it); nothing else changes then.
    pub fn apply(&mut self, action: Action) -> Result<(), String> {
        if let Some(c) = self.compare.as_mut() {
            let done = match action {
                Action::Start => Some(c.start(&self.doc)),
                Action::Stop => {
                    c.stop();
                    Some(Ok(()))
                }
                Action::Step => Some(c.step_once(&self.doc)),
                Action::Reset => {
                    c.reset();
                    Some(Ok(()))
                }
                Action::RunToEnd => Some(c.finish(&self.doc)),
                _ => None,
            };
            if let Some(done) = done {
                return done.map_err(|e| self.fail(e.to_string()));
            }
        }
        match action {
            Action::Start => return self.runner.start(&self.doc).map_err(|e| self.fail(e.to_string())),
            Action::Stop => self.runner.stop(),
            Action::Step => return self.runner.step_once(&self.doc).map_err(|e| self.fail(e.to_string())),
            Action::Reset => self.runner.reset(),
            Action::RunToEnd => {
                return self
                    .runner
                    .finish(&self.doc)
                    .map(drop)
                    .map_err(|e| self.fail(e.to_string()));
            }
            Action::SetAlgorithm(kind) => {
                if self.doc.algorithm != kind {
                    self.doc.algorithm = kind;
                    self.touch();
                }
            }
            Action::SetParams(params) => self.set_params(params),
            Action::SetSizes(params) => return self.set_sizes(params),
            Action::SetSpeed(speed) => self.settings.speed = speed,
            Action::PlaceStart(start) => return self.place_start(start),
            Action::PlaceGoal(goal) => return self.place_goal(goal),
            Action::GoalFromWalk => {
                let goal = self.doc.goal_from_walk().map_err(|e| self.fail(e.to_string()))?;
                return self.place_goal(goal);
            }
            Action::AskMark(at) => self.mark_dialog.ask(at),
            Action::AddMark(mark) => {
                // Marks do not change the run: it goes on.
                self.doc.marks.push(mark);
                self.doc_version += 1;
            }
            Action::RemoveMark(index) => {
                if index < self.doc.marks.len() {
                    self.doc.marks.remove(index);
                    self.doc_version += 1;
                }
            }
            Action::EditMap(edit) => self.draw(edit),
            Action::Undo => {
                if self.history.undo(&mut self.doc.map) {
                    self.touch();
                }
            }
            Action::Redo => {
                if self.history.redo(&mut self.doc.map) {
                    self.touch();
                }
            }
            Action::NewMap { width, height } => return self.new_map(width, height),
            Action::PickFile(kind) => self.files.open(kind),
            Action::OpenFiles(files) => self.receive_all(files),
            Action::LoadScenario { name, json } => return self.open_scenario_text(&name, &json),
            Action::Save(what) => self.save(what),
            Action::CopyShareLink => return self.copy_share_link(),
            Action::OpenShareLink(link) => return self.open_share_link(&link),
            Action::Print => self.print(),
            Action::ZoomIn => self.settings.view.zoom_by(1.25),
            Action::ZoomOut => self.settings.view.zoom_by(0.8),
            Action::FitView => self.settings.view.fit(),
            Action::RotateView(deg) => self.settings.view.rotate_by(deg),
            Action::SetView(view) => self.settings.view = view,
            Action::ShowLegend(show) => self.settings.show_legend = show,
            Action::SelectTool(tool) => self.settings.tool = tool,
            Action::SetBrushRadius(r) => self.settings.brush_radius = r,
            Action::SetWallWidth(w) => self.settings.wall_width = w,
            Action::CancelPolyline => self.view_cache.polyline.clear(),
            Action::OpenParams => self.params_dialog.open(&self.doc.params),
            Action::OpenNewMap => self.new_map.open(),
            Action::BeginSizing(kind) => self.sizing.begin(kind),
            Action::SizingClick(p) => self.sizing.click(p),
            Action::OpenHelp(page) => self.help.open_page(&page),
            Action::CloseHelp => self.help.close(),
            Action::OpenCompare => {
                let current = self.compare.as_ref().map(Comparison::entries);
                self.compare_dialog.open(self.doc.algorithm, current);
            }
            Action::StartCompare(entries) => return self.start_compare(entries),
            Action::CopyCompareCsv => {
                if let (Some(c), Some(ctx)) = (&self.compare, self.files.context()) {
                    ctx.copy_text(c.csv());
                    self.notices.info("The comparison's table is on the clipboard (CSV)");
                }
            }
            Action::CloseCompare => self.compare = None,
            Action::ReplayAt(step) => self.runner.replay_at(step),
        }
        Ok(())
    }

    /// Shows `message` in the error banner and returns it.
    pub(crate) fn fail(&mut self, message: String) -> String {
        self.notices.error(message.clone());
        message
    }

    /// Marks the document changed: the display's caches (keyed by the
    /// version) are rebuilt, the run is reset (it ran on the old document)
    /// and the change will be saved.
    fn touch(&mut self) {
        self.doc_version += 1;
        self.runner.reset();
        if let Some(c) = self.compare.as_mut() {
            c.reset();
        }
    }

    /// Opens a comparison of `entries` and starts it (the single run is
    /// reset); if it cannot start, nothing changes and the reason is shown.
    fn start_compare(&mut self, entries: Vec<CompareEntry>) -> Result<(), String> {
        let mut c = Comparison::new(entries).map_err(|e| self.fail(format!("Cannot compare: {e}")))?;
        c.start(&self.doc)
            .map_err(|e| self.fail(format!("Cannot compare: {e}")))?;
        self.runner.reset();
        self.compare = Some(c);
        self.compare_dialog.close();
        Ok(())
    }

    /// The one way the map changes: begins an undo step if `step` says so,
    /// runs `edit` on the map, and if it changed a cell (`edit` returns
    /// whether it did) marks the document changed.
    fn edit_map(&mut self, step: UndoStep, edit: impl FnOnce(&mut OccupancyGrid) -> bool) {
        if step == UndoStep::Begin {
            self.history.record(&self.doc.map);
        }
        if edit(&mut self.doc.map) {
            self.touch();
        }
    }

    /// A drawing tool's edit.
    fn draw(&mut self, edit: MapEdit) {
        match edit {
            MapEdit::Stroke {
                from,
                to,
                radius,
                occupied,
                continues,
            } => {
                let step = if continues { UndoStep::Join } else { UndoStep::Begin };
                self.edit_map(step, |map| tools::paint_stroke(map, from, to, radius, occupied));
            }
            MapEdit::Rect(a, b) => self.edit_map(UndoStep::Begin, |map| tools::paint_rect(map, a, b, true)),
            MapEdit::Wall { points, width } => {
                self.edit_map(UndoStep::Begin, |map| tools::paint_polyline(map, &points, width));
            }
            MapEdit::Clear => self.edit_map(UndoStep::Begin, tools::clear_map),
        }
    }

    /// Replaces the map (new or imported; undoable). Start and goal stay
    /// where they still fit; one that does not is moved to the nearest free
    /// place and a message says so, so a new map never leaves a scenario
    /// that cannot run.
    pub(super) fn replace_map(&mut self, map: OccupancyGrid) {
        self.edit_map(UndoStep::Begin, |m| {
            *m = map;
            true
        });
        for moved in self.doc.fit_to_map() {
            self.notices.info(moved);
        }
        self.settings.view.fit();
    }

    /// Replaces the whole document (an opened scenario; the map undoable).
    pub(super) fn replace_doc(&mut self, doc: Document) {
        let Document {
            map,
            start,
            goal,
            algorithm,
            params,
            marks,
        } = doc;
        self.edit_map(UndoStep::Begin, |m| {
            *m = map;
            true
        });
        self.doc.start = start;
        self.doc.goal = goal;
        self.doc.algorithm = algorithm;
        self.doc.params = params;
        self.doc.marks = marks;
        self.settings.view.fit();
        self.params_dialog.close();
    }

    fn new_map(&mut self, width: u32, height: u32) -> Result<(), String> {
        match blank_map(width, height).map_err(|e| e.to_string()) {
            Ok(map) => {
                self.replace_map(map);
                self.new_map.close();
                Ok(())
            }
            Err(e) => {
                self.new_map.reject(e.clone());
                Err(self.fail(e))
            }
        }
    }

    fn set_params(&mut self, params: Params) {
        if self.doc.params != params {
            self.doc.params = params;
            self.touch();
        }
    }

    /// Mouse sizing → parameters, if the sizes can run (else the core's message).
    fn set_sizes(&mut self, sizes: Params) -> Result<(), String> {
        sizes
            .validate()
            .map_err(|e| self.fail(format!("These sizes cannot run: {e}")))?;
        self.set_params(sizes);
        self.params_dialog.close();
        self.sizing.close();
        self.notices.info("Sizes written into the parameters");
        Ok(())
    }

    /// Places the start, if the car fits there (else the core's message).
    fn place_start(&mut self, start: StartPose) -> Result<(), String> {
        self.doc.check_start(start).map_err(|e| self.fail(e.to_string()))?;
        self.doc.start = start;
        self.touch();
        Ok(())
    }

    /// Places the goal, if it is a free cell (else the core's message).
    fn place_goal(&mut self, goal: Point) -> Result<(), String> {
        self.doc.check_goal(goal).map_err(|e| self.fail(e.to_string()))?;
        self.doc.goal = goal;
        self.touch();
        Ok(())
    }

    fn save(&mut self, what: Export) {
        match what {
            Export::Map => self.save_map(),
            Export::Scenario => self.save_scenario(),
            Export::Report => self.export_report(),
            Export::Trace => self.export_trace(),
            Export::Picture => self.export_picture(),
        }
    }
}
