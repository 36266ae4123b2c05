//! What the `window.bugsim` JavaScript API reports and accepts, kept
//! platform-neutral so native tests exercise the same code the browser runs.
//!
//! Entry points: [`ApiState`] (`bugsim.state()`), [`BugApp::api_state`],
//! [`BugApp::api_set_algorithm`]. `bugsim.scenario()` is
//! `Document::to_json`, `bugsim.loadScenario(json)` is
//! `Action::LoadScenario`, `bugsim.shareLink()` is `BugApp::share_link`, and `start()`, `stop()`, `reset()` are the Run
//! menu's actions, applied at once (`web.rs` wires them to JavaScript).

use bug_core::geom::distance;
use serde::Serialize;

use crate::action::Action;
use crate::app::BugApp;
use crate::compare::{CompareEntry, CompareRow, ParamSource};

/// Map size in cells.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct MapSize {
    /// Width in cells.
    pub width: u32,
    /// Height in cells.
    pub height: u32,
}

/// The state `bugsim.state()` returns.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ApiState {
    /// The selected algorithm's CLI name.
    pub algorithm: String,
    /// Every algorithm's CLI name, in the order of Run → Algorithm.
    pub algorithms: Vec<String>,
    /// Whether the simulation is stepping.
    pub running: bool,
    /// Cycles run (0 before Start).
    pub steps: u64,
    /// Path length so far.
    pub path_length: f64,
    /// Mode of the last cycle (`idle` before Start), as in traces.
    pub mode: String,
    /// `null` while running or before Start; else the CLI report's outcome
    /// (`goal`, `collision`, `step_limit`, `stuck`, `unreachable`).
    pub outcome: Option<String>,
    /// Map size.
    pub map: MapSize,
    /// Current car pose [x, y, theta_deg].
    pub pose: [f64; 3],
    /// Straight-line distance from the car to the goal.
    pub distance_to_goal: f64,
    /// Hit points so far.
    pub hits: usize,
    /// Leave points so far.
    pub leaves: usize,
    /// The latest error shown, if any.
    pub error: Option<String>,
    /// Milliseconds a frame takes besides stepping (painting and the rest),
    /// smoothed; `null` until a run has drawn two frames.
    pub frame_overhead_ms: Option<f64>,
    /// Milliseconds the next frame at max speed steps for.
    pub step_budget_ms: f64,
    /// The open comparison (Run → Compare…), `null` when none is open.
    pub compare: Option<CompareState>,
    /// The cycle the timeline shows, while scrubbing; `null` for the run as
    /// it is.
    pub replay_step: Option<u64>,
}

/// `bugsim.state().compare`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CompareState {
    /// `ready` (not started or reset), `running`, `paused` or `finished`.
    pub state: String,
    /// The results table, one row per run.
    pub rows: Vec<CompareRow>,
}

/// One run `bugsim.compare([...])` asks for: an algorithm's CLI name, or
/// `{algorithm, params?, name?}` where `params` holds parameter values
/// (scenario-file names) over the document's and `name` labels the set.
#[derive(Debug, Clone, serde::Deserialize)]
#[serde(untagged)]
enum CompareSpec {
    /// Just the algorithm, on the document's parameters.
    Name(String),
    /// An algorithm and parameter values.
    Run {
        algorithm: String,
        #[serde(default)]
        params: Option<serde_json::Map<String, serde_json::Value>>,
        #[serde(default)]
        name: Option<String>,
    },
}

impl BugApp {
    /// The state `bugsim.state()` returns.
    pub fn api_state(&self) -> ApiState {
        let doc = self.doc();
        let map = MapSize {
            width: doc.map.width(),
            height: doc.map.height(),
        };
        let (steps, path_length, mode, outcome, pose, hits, leaves) = match self.runner().sim() {
            Some(sim) => {
                let r = sim.report();
                (
                    sim.steps(),
                    sim.path_length(),
                    sim.mode().name().to_string(),
                    sim.outcome().map(|o| o.name().to_string()),
                    [sim.pose().x, sim.pose().y, sim.pose().theta.to_degrees()],
                    r.hits.len(),
                    r.leaves.len(),
                )
            }
            None => {
                let s = doc.start;
                (0, 0.0, "idle".to_string(), None, [s.x, s.y, s.theta_deg], 0, 0)
            }
        };
        let here = bug_core::geom::Point::new(pose[0], pose[1]);
        ApiState {
            algorithm: doc.algorithm.name().to_string(),
            algorithms: bug_core::prelude::AlgorithmKind::ALL
                .iter()
                .map(|k| k.name().to_string())
                .collect(),
            running: self.runner().is_running(),
            steps,
            path_length,
            mode,
            outcome,
            map,
            pose,
            distance_to_goal: distance(here, doc.goal),
            hits,
            leaves,
            error: self.notices().last_error().map(str::to_string),
            frame_overhead_ms: self.runner().frame_overhead().map(|d| d.as_secs_f64() * 1e3),
            step_budget_ms: self.runner().budget().as_secs_f64() * 1e3,
            replay_step: self.runner().replay_step(),
            compare: self.comparison().map(|c| CompareState {
                state: match (c.sims().next().is_some(), c.is_running(), c.finished()) {
                    (false, _, _) => "ready",
                    (_, _, true) => "finished",
                    (_, true, _) => "running",
                    _ => "paused",
                }
                .to_string(),
                rows: c.rows(),
            }),
        }
    }

    /// `bugsim.compare(runs)`: opens and starts a comparison of `runs`, a
    /// JSON array of [`CompareSpec`]s; the message says what is wrong.
    pub fn api_compare(&mut self, runs: &str) -> Result<(), String> {
        let entries = self
            .compare_entries(runs)
            .map_err(|e| self.fail(format!("Cannot compare: {e}")))?;
        self.apply(Action::StartCompare(entries))
    }

    fn compare_entries(&self, runs: &str) -> Result<Vec<CompareEntry>, String> {
        let specs: Vec<CompareSpec> = serde_json::from_str(runs)
            .map_err(|e| format!("the runs are not a list of algorithm names or {{algorithm, params}} ({e})"))?;
        specs
            .into_iter()
            .enumerate()
            .map(|(i, spec)| {
                let (algorithm, params, name) = match spec {
                    CompareSpec::Name(a) => (a, None, None),
                    CompareSpec::Run {
                        algorithm,
                        params,
                        name,
                    } => (algorithm, params, name),
                };
                let algorithm = algorithm
                    .parse::<bug_core::params::AlgorithmKind>()
                    .map_err(|e| e.to_string())?;
                let params = match params {
                    None => ParamSource::Document,
                    Some(values) => {
                        let mut merged = serde_json::to_value(&self.doc().params).map_err(|e| e.to_string())?;
                        if let Some(obj) = merged.as_object_mut() {
                            obj.extend(values);
                        }
                        let params = serde_json::from_value(merged).map_err(|e| format!("run {}: {e}", i + 1))?;
                        ParamSource::Set {
                            name: name.unwrap_or_else(|| format!("set {}", i + 1)),
                            params,
                        }
                    }
                };
                Ok(CompareEntry { algorithm, params })
            })
            .collect()
    }

    /// `bugsim.state()` as JSON text.
    pub fn api_state_json(&self) -> String {
        serde_json::to_string(&self.api_state()).unwrap_or_else(|_| "{}".to_string())
    }

    /// `bugsim.setAlgorithm(name)` with a CLI name; the message names the
    /// known ones on failure.
    pub fn api_set_algorithm(&mut self, name: &str) -> Result<(), String> {
        let kind = name
            .parse::<bug_core::params::AlgorithmKind>()
            .map_err(|e| self.fail(e.to_string()))?;
        self.apply(Action::SetAlgorithm(kind))
    }
}
