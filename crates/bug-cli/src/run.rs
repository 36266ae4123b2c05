//! `bugsim run`: one scenario, a one-line summary, optional JSON report and
//! CSV trace.

use std::path::PathBuf;

use anyhow::{Result, anyhow, bail};
use bug_core::prelude::*;
use clap::Args;

use crate::common::{load_map, load_params, parse_algorithm, parse_point, parse_pose, summary_line, write_text};

/// Arguments of `bugsim run`.
#[derive(Debug, Args)]
pub struct RunArgs {
    /// Map file (PNG/JPEG/BMP image; dark = obstacle).
    #[arg(long)]
    pub map: PathBuf,
    /// Algorithm name (e.g. go-to-goal, polyline-bug, arc-bug).
    #[arg(long)]
    pub algo: String,
    /// Start pose X,Y,THETA_DEG in world units (X right, Y up).
    #[arg(long, allow_hyphen_values = true)]
    pub start: String,
    /// Goal X,Y.
    #[arg(long, conflicts_with = "walk", allow_hyphen_values = true)]
    pub goal: Option<String>,
    /// Place the goal this far ahead of the start (the patent's walk distance).
    #[arg(long)]
    pub walk: Option<f64>,
    /// Parameter file (TOML, keys as in `--set`).
    #[arg(long)]
    pub params: Option<PathBuf>,
    /// Override one parameter, e.g. --set step=1.0 (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub sets: Vec<String>,
    /// Write the report as JSON.
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// Write the trace as CSV (step,x,y,theta_deg,mode).
    #[arg(long)]
    pub trace: Option<PathBuf>,
    /// Keep every Nth step in the trace.
    #[arg(long, default_value_t = 1)]
    pub trace_every: u64,
}

/// Builds the scenario `run` describes.
pub fn scenario(args: &RunArgs) -> Result<Scenario> {
    let algorithm = parse_algorithm(&args.algo)?;
    let mut params = load_params(args.params.as_deref(), &args.sets)?;
    if args.trace_every == 0 {
        bail!("--trace-every 0: must be at least 1");
    }
    params.trace_every = args.trace_every;
    let map = load_map(&args.map)?;
    let start = parse_pose("--start", &args.start)?;
    let scenario = match (&args.goal, args.walk) {
        (Some(g), None) => Scenario::new(map, start, parse_point("--goal", g)?, params, algorithm),
        (None, Some(w)) => {
            params.walk_distance = w;
            params.validate().map_err(|e| anyhow!("invalid parameter: {e}"))?;
            Scenario::with_walk(map, start, params, algorithm).map_err(|e| anyhow!("{e}"))?
        }
        (None, None) => {
            let walk = params.walk_distance;
            Scenario::with_walk(map, start, params, algorithm).map_err(|e| anyhow!("{e} (walk {walk})"))?
        }
        (Some(_), Some(_)) => bail!("give either --goal or --walk, not both"),
    };
    scenario.validate().map_err(|e| anyhow!("{e}"))?;
    Ok(scenario)
}

/// Runs `bugsim run`.
pub fn execute(args: &RunArgs) -> Result<()> {
    let scenario = scenario(args)?;
    let mut sim = Simulation::new(scenario).map_err(|e| anyhow!("{e}"))?;
    if args.trace.is_some() {
        sim = sim.with_trace();
    }
    let report = sim.run();
    let name = args
        .map
        .file_name()
        .map_or_else(|| args.map.display().to_string(), |n| n.to_string_lossy().into_owned());
    println!("{}", summary_line(&name, &report));
    if let Some(path) = &args.json {
        write_text(path, &(serde_json::to_string_pretty(&report)? + "\n"))?;
    }
    if let (Some(path), Some(trace)) = (&args.trace, sim.trace()) {
        write_text(path, &trace.to_csv())?;
    }
    Ok(())
}
