//! What the user (or a script) can do to the app, as values.
//!
//! Entry points: [`Action`], [`MapEdit`], [`Export`], [`Actions`]. The menu
//! bar, the tool bar, the keyboard shortcuts, the display's mouse handling,
//! the legend and the dialogs never change the app: they push an [`Action`]
//! into the frame's [`Actions`], and `BugApp::apply` carries each one out,
//! once per frame and in one place (the model is rerun's
//! `command_handling.rs`). The `window.bugsim` API calls `BugApp::apply`
//! directly, between frames, because JavaScript wants each call's result
//! (and the state after it) at once.

use bug_core::prelude::*;

use crate::compare::CompareEntry;
use crate::document::{Mark, StartPose};
use crate::files::{FileKind, Incoming};
use crate::run::Speed;
use crate::sizing::SizingKind;
use crate::tools::Tool;
use crate::view::ViewSettings;

/// One change to the map, as the drawing tools make it.
#[derive(Debug, Clone, PartialEq)]
pub enum MapEdit {
    /// A brush (`occupied`) or eraser segment from `from` to `to`, radius in
    /// world units. `continues` is false for the first segment of a stroke,
    /// which begins an undo step; later segments join it.
    Stroke {
        /// Where the segment starts (world).
        from: Point,
        /// Where it ends (world).
        to: Point,
        /// Brush radius, world units.
        radius: f64,
        /// Paint (`true`) or erase.
        occupied: bool,
        /// Whether this segment continues the stroke of the last one.
        continues: bool,
    },
    /// A filled obstacle rectangle spanned by two world corners.
    Rect(Point, Point),
    /// A wall of `width` world units through `points`.
    Wall {
        /// The wall's corners (the first again at the end closes it).
        points: Vec<Point>,
        /// Wall thickness, world units.
        width: f64,
    },
    /// Frees every cell.
    Clear,
}

/// What File → Save / Export writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Export {
    /// The map as a PNG.
    Map,
    /// The scenario file (JSON).
    Scenario,
    /// The run's report, as `bugsim run --json` writes it.
    Report,
    /// The run's trace, as `bugsim run --trace` writes it.
    Trace,
    /// A picture of the display (PNG), once the screenshot arrives.
    Picture,
}

/// Everything the app does on request; see the module docs.
#[derive(Debug, Clone, PartialEq)]
pub enum Action {
    /// Start or resume the run.
    Start,
    /// Pause the run.
    Stop,
    /// Run one cycle.
    Step,
    /// Back to the start.
    Reset,
    /// Run to the end at once, without a time budget (tests, pictures).
    RunToEnd,
    /// Select the algorithm Start runs.
    SetAlgorithm(AlgorithmKind),
    /// Replace the parameters (already validated by whoever sends this).
    SetParams(Params),
    /// Write sizes from the mouse sizing into the parameters, if they can run.
    SetSizes(Params),
    /// Set the simulation speed.
    SetSpeed(Speed),
    /// Place the start, if the car fits there.
    PlaceStart(StartPose),
    /// Place the goal, if it is free.
    PlaceGoal(Point),
    /// Place the goal the walk distance ahead of the start.
    GoalFromWalk,
    /// Ask for the label of a new mark at this point.
    AskMark(Point),
    /// Add a labelled mark.
    AddMark(Mark),
    /// Remove the mark with this index.
    RemoveMark(usize),
    /// Change the map (undoable).
    EditMap(MapEdit),
    /// Undo the last map edit.
    Undo,
    /// Redo the last undone map edit.
    Redo,
    /// Replace the map by a free one of this size (undoable).
    NewMap {
        /// Width in cells.
        width: u32,
        /// Height in cells.
        height: u32,
    },
    /// Ask the user for a file to open as this kind.
    PickFile(FileKind),
    /// Open files that arrived (picked or dropped) together.
    OpenFiles(Vec<Incoming>),
    /// Open a scenario file's text; `name` names it in messages.
    LoadScenario {
        /// Where the text came from.
        name: String,
        /// The scenario file's JSON.
        json: String,
    },
    /// Save or export something.
    Save(Export),
    /// File → Copy link: the scenario as a link, on the clipboard and shown.
    CopyShareLink,
    /// Open the scenario a share link carries (an address, a fragment or
    /// `s=<data>`); a link that does not decode changes nothing.
    OpenShareLink(String),
    /// Print the view (natively: export the picture to print).
    Print,
    /// Zoom in one notch.
    ZoomIn,
    /// Zoom out one notch.
    ZoomOut,
    /// Fit the map to the display, unrotated.
    FitView,
    /// Rotate the view by this many degrees counter-clockwise.
    RotateView(f64),
    /// Replace zoom, pan, rotation and the show/hide switches at once.
    SetView(ViewSettings),
    /// Show or hide the legend.
    ShowLegend(bool),
    /// Select the tool of the left mouse button.
    SelectTool(Tool),
    /// Set the brush and eraser radius, world units.
    SetBrushRadius(f64),
    /// Set the wall thickness of the polygon/line tool, world units.
    SetWallWidth(f64),
    /// Drop the polygon/line being drawn.
    CancelPolyline,
    /// Open Run → Parameters… on the values in force.
    OpenParams,
    /// Open File → New map….
    OpenNewMap,
    /// Open the mouse sizing for this algorithm, with no clicks yet.
    BeginSizing(SizingKind),
    /// A sizing click at this point of the car frame.
    SizingClick(Point),
    /// Open the help on this page.
    OpenHelp(String),
    /// Close the help.
    CloseHelp,
    /// Open Run → Compare… (on the open comparison's runs, if any).
    OpenCompare,
    /// Compare these runs: the single run is reset and the comparison
    /// starts; Start, Stop, Step and Reset then drive it until it closes.
    StartCompare(Vec<CompareEntry>),
    /// Put the comparison's results table on the clipboard as CSV.
    CopyCompareCsv,
    /// Close the comparison; the single run is back.
    CloseCompare,
    /// Show this cycle of the run on the display (the timeline slider;
    /// pauses the run), or the run as it is (`None`).
    ReplayAt(Option<u64>),
}

/// The actions asked for during one frame, in the order they were asked.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Actions(Vec<Action>);

impl Actions {
    /// Asks for `action`.
    pub fn push(&mut self, action: Action) {
        self.0.push(action);
    }

    /// Asks for `action` if `clicked` (most widgets emit on a click).
    pub fn push_if(&mut self, clicked: bool, action: Action) {
        if clicked {
            self.push(action);
        }
    }

    /// Whether nothing was asked for.
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }

    /// The actions, oldest first, leaving the queue empty.
    pub fn take(&mut self) -> Vec<Action> {
        core::mem::take(&mut self.0)
    }
}
