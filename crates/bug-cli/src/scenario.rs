//! Building a [`Scenario`]: from the flags of `run` and `render` (a map with
//! a start and a goal or walk, or one problem of a Moving AI `.scen` file),
//! from the problems of a batch, and the default scenario of `demo` and
//! `bench`.
//!
//! Entry points: [`ScenarioArgs::build`] for the flags; [`Problem`] (a start
//! and a goal on a loaded map) with [`Problem::scenario`], made from a `.scen`
//! line by [`problem_of`] / [`scen_problem`], maps shared through
//! [`MapCache`]; [`default_map`] and [`default_scenario`].

use alloc::sync::Arc;
use std::collections::HashMap;
use std::path::{Path, PathBuf};

use anyhow::{Result, anyhow, bail};
use bug_core::io::{ScenEntry, find_scen_map, load_scen};
use bug_core::number::Short;
use bug_core::prelude::*;
use bug_core::reach::{ReachReport, reach_within};
use clap::Args;

use crate::common::{
    Scale, file_name, load_map, load_map_scaled, load_params, parse_algorithm, parse_point, parse_pose, rescale,
};

/// The flags that describe one scenario, shared by `run` and `render`.
#[derive(Debug, Args)]
pub struct ScenarioArgs {
    /// Map file: image (PNG/JPEG/BMP, dark = obstacle), Moving AI .map or ROS .yaml.
    #[arg(long, required_unless_present = "scen")]
    pub map: Option<PathBuf>,
    /// Take map, start and goal from problem --index of this Moving AI .scen file.
    #[arg(long, conflicts_with_all = ["map", "start", "goal", "walk"], requires = "index")]
    pub scen: Option<PathBuf>,
    /// Problem number in --scen, counted from 0 in file order (as in batch ids).
    #[arg(long, requires = "scen")]
    pub index: Option<usize>,
    /// Extra folder to look for the .scen's map in.
    #[arg(long, requires = "scen")]
    pub maps: Option<PathBuf>,
    /// World units per map cell: auto (the car fits in one cell; default for
    /// .map), native (the file's own; default otherwise) or a number.
    #[arg(long)]
    pub scale: Option<Scale>,
    /// Algorithm name (e.g. go-to-goal, polyline-bug, arc-bug).
    #[arg(long)]
    pub algo: String,
    /// Start pose X,Y,THETA_DEG in world units (X right, Y up).
    #[arg(long, allow_hyphen_values = true, required_unless_present = "scen")]
    pub start: Option<String>,
    /// Goal X,Y.
    #[arg(long, conflicts_with = "walk", allow_hyphen_values = true)]
    pub goal: Option<String>,
    /// Place the goal this far ahead of the start (the patent's walk distance).
    #[arg(long)]
    pub walk: Option<f64>,
    /// Parameter preset applied before the file and the `--set`s: default
    /// or patent-literal (docs/cli.md).
    #[arg(long, value_name = "NAME")]
    pub preset: Option<String>,
    /// Parameter file (TOML, keys as in `--set`).
    #[arg(long)]
    pub params: Option<PathBuf>,
    /// Override one parameter, e.g. --set step=1.0 (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub sets: Vec<String>,
}

impl ScenarioArgs {
    /// The scenario the flags describe, keeping every `trace_every`-th step
    /// in its trace, and the map's name for the summary.
    pub fn build(&self, trace_every: u64) -> Result<(Scenario, String)> {
        let algorithm = parse_algorithm(&self.algo)?;
        let mut params = load_params(self.preset.as_deref(), self.params.as_deref(), &self.sets)?;
        if trace_every == 0 {
            bail!("--trace-every 0: must be at least 1");
        }
        params.trace_every = trace_every;
        if self.scen.is_none() {
            // clap's `requires` does not fire when --map and --start satisfy
            // the other branch, so a stray --index would be ignored.
            for (flag, given) in [("--index", self.index.is_some()), ("--maps", self.maps.is_some())] {
                if given {
                    bail!("{flag} needs --scen (it picks a problem of a .scen file)");
                }
            }
        }
        if let (Some(scen), Some(index)) = (&self.scen, self.index) {
            let dirs: Vec<PathBuf> = self.maps.iter().cloned().collect();
            let problem = scen_problem(scen, index, &dirs, self.scale, &params)?;
            let scenario = problem.scenario(params, algorithm);
            scenario.validate().map_err(|e| anyhow!("{e}"))?;
            return Ok((scenario, problem.map_name));
        }
        let (Some(map_path), Some(start)) = (&self.map, &self.start) else {
            bail!("give --map and --start, or --scen and --index");
        };
        let map = load_map_scaled(map_path, self.scale, &params)?;
        let hint = scale_hint(self.scale, &map);
        let start = parse_pose("--start", start)?;
        let scenario = match (&self.goal, self.walk) {
            (Some(g), None) => Scenario::new(map, start, parse_point("--goal", g)?, params, algorithm),
            (None, Some(w)) => {
                params.walk_distance = w;
                params.validate().map_err(|e| anyhow!("--walk: {e}"))?;
                Scenario::with_walk(map, start, params, algorithm).map_err(|e| anyhow!("{e}{hint}"))?
            }
            (None, None) => {
                let walk = params.walk_distance;
                Scenario::with_walk(map, start, params, algorithm)
                    .map_err(|e| anyhow!("{e} (walk {}){hint}", Short(walk)))?
            }
            (Some(_), Some(_)) => bail!("give either --goal or --walk, not both"),
        };
        scenario.validate().map_err(|e| anyhow!("{e}{hint}"))?;
        Ok((scenario, file_name(map_path)))
    }
}

/// With a `--scale` number, what it made of the map (` (at --scale 1e-300
/// the map spans 6.4e-298 x 4e-298 world units)`), so a start or goal that
/// falls off a shrunken map says why; empty otherwise.
fn scale_hint(scale: Option<Scale>, map: &OccupancyGrid) -> String {
    match scale {
        Some(Scale::Factor(v)) => format!(
            " (at --scale {} the map spans {} x {} world units)",
            Short(v),
            Short(map.world_width()),
            Short(map.world_height())
        ),
        _ => String::new(),
    }
}

/// One start and goal on a loaded map: a `.scen` problem or an entry of a
/// batch's TOML list.
#[derive(Debug, Clone)]
pub struct Problem {
    /// Stable id (`FILE#INDEX` or the TOML id).
    pub id: String,
    /// The map.
    pub map: Arc<OccupancyGrid>,
    /// Map file name.
    pub map_name: String,
    /// Start pose.
    pub start: Pose,
    /// Goal.
    pub goal: Point,
    /// Optimal length in world units, when known.
    pub optimal: Option<f64>,
}

impl Problem {
    /// The scenario of this problem for `algorithm` with `params`.
    pub fn scenario(&self, params: Params, algorithm: AlgorithmKind) -> Scenario {
        Scenario::new((*self.map).clone(), self.start, self.goal, params, algorithm)
    }

    /// Whether the car `params` describe can reach this problem's goal
    /// within the goal tolerance; `None` when that cannot be decided (a
    /// start or goal off the map: the run itself then fails with the
    /// reason).
    pub fn reach(&self, params: &Params) -> Option<ReachReport> {
        let body = params.body();
        reach_within(
            &self.map,
            &body,
            self.start.position(),
            self.goal,
            params.goal_tolerance,
        )
        .ok()
    }
}

/// Loaded maps, by path and scale, so the problems of a batch on one map
/// share it (the parameters are the same for a batch).
#[derive(Debug, Default)]
pub struct MapCache(HashMap<(PathBuf, String), Arc<OccupancyGrid>>);

impl MapCache {
    /// The map at `path` with `--scale` applied (or the file's default),
    /// loaded on first use.
    pub fn get(&mut self, path: &Path, scale: Option<Scale>, params: &Params) -> Result<Arc<OccupancyGrid>> {
        let scale = scale.unwrap_or_else(|| Scale::default_for(path));
        let key = (path.to_path_buf(), format!("{scale:?}"));
        if let Some(m) = self.0.get(&key) {
            return Ok(m.clone());
        }
        let map = load_map(path)?;
        let size = scale.cell_size(map.cell_size(), params);
        let m = Arc::new(rescale(map, size)?);
        self.0.insert(key, m.clone());
        Ok(m)
    }
}

/// Problem `index` of the `.scen` file `scen`, entry `e`, on the map loaded
/// from `map_path`: start at the start cell's centre heading for the goal
/// cell's centre.
pub fn problem_of(
    scen: &Path,
    index: usize,
    e: &ScenEntry,
    map_path: &Path,
    map: Arc<OccupancyGrid>,
) -> Result<Problem> {
    if (e.map_width, e.map_height) != (map.width(), map.height()) {
        bail!(
            "{}:{}: problem is for a {} x {} map but {} is {} x {}",
            scen.display(),
            e.line,
            e.map_width,
            e.map_height,
            map_path.display(),
            map.width(),
            map.height()
        );
    }
    let (s, g) = (e.start_point(&map), e.goal_point(&map));
    let heading = if s == g { 0.0 } else { (g.y - s.y).atan2(g.x - s.x) };
    Ok(Problem {
        id: format!("{}#{index}", file_name(scen)),
        optimal: Some(e.optimal_world(&map)),
        map_name: file_name(map_path),
        start: Pose::new(s.x, s.y, heading),
        goal: g,
        map,
    })
}

/// Problem `index` of one `.scen` file (for `run --scen`), its map looked
/// for in `dirs`, beside the file and in `../maps/`.
pub fn scen_problem(
    scen: &Path,
    index: usize,
    dirs: &[PathBuf],
    scale: Option<Scale>,
    params: &Params,
) -> Result<Problem> {
    let file = load_scen(scen).map_err(|e| anyhow!("{e}"))?;
    let e = file
        .entries
        .get(index)
        .ok_or_else(|| anyhow!("{}: no problem {index} (it has {})", scen.display(), file.entries.len()))?;
    let path = find_scen_map(scen, e, dirs).map_err(|e| anyhow!("{e}"))?;
    let map = MapCache::default().get(&path, scale, params)?;
    problem_of(scen, index, e, &path, map)
}

/// The default scenario's start (120, 200) heading 0° and goal (400, 200):
/// the patent's walk distance 280 through the block and the pocket.
pub const DEFAULT_START: (f64, f64, f64) = (120.0, 200.0, 0.0);
/// Goal of the default scenario.
pub const DEFAULT_GOAL: (f64, f64) = (400.0, 200.0);

/// The embedded default map ([`bug_core::io::DEFAULT_MAP_PNG`]).
pub fn default_map() -> Result<OccupancyGrid> {
    bug_core::io::default_map().map_err(|e| anyhow!("{e}"))
}

/// The default scenario for `kind` with `params`.
pub fn default_scenario(map: OccupancyGrid, kind: AlgorithmKind, params: Params) -> Scenario {
    let (x, y, t) = DEFAULT_START;
    let goal = Point::new(DEFAULT_GOAL.0, DEFAULT_GOAL.1);
    Scenario::new(map, Pose::new(x, y, f64::to_radians(t)), goal, params, kind)
}
