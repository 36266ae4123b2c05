//! `bugsim run`: one scenario, a one-line summary, optional JSON report, CSV
//! trace and pictures (SVG/PNG/GIF).

use std::path::PathBuf;

use anyhow::{Result, anyhow, bail};
use bug_core::prelude::*;
use clap::Args;

use crate::common::{
    Scale, file_name, load_map_scaled, load_params, parse_algorithm, parse_point, parse_pose, summary_line, write_text,
};
use crate::render::{PictureArgs, run_and_report};

/// Arguments of `bugsim run`.
#[derive(Debug, Args)]
pub struct RunArgs {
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
    /// Online sensing: the car starts knowing nothing and plans only on the
    /// map built from its own scans; the summary adds the revealed share.
    #[arg(long)]
    pub online: bool,
    /// Pictures of the run.
    #[command(flatten)]
    pub pictures: PictureArgs,
}

/// Builds the scenario `run` describes, and the map's name for the summary.
pub fn scenario(args: &RunArgs) -> Result<(Scenario, String)> {
    let algorithm = parse_algorithm(&args.algo)?;
    let mut params = load_params(args.params.as_deref(), &args.sets)?;
    if args.trace_every == 0 {
        bail!("--trace-every 0: must be at least 1");
    }
    params.trace_every = args.trace_every;
    if let (Some(scen), Some(index)) = (&args.scen, args.index) {
        let dirs: Vec<PathBuf> = args.maps.iter().cloned().collect();
        let problem = crate::batch::scen_problem(scen, index, &dirs, args.scale, &params)?;
        let scenario = crate::batch::scen_scenario(&problem, params, algorithm);
        scenario.validate().map_err(|e| anyhow!("{e}"))?;
        return Ok((scenario, problem.map_name));
    }
    let (Some(map_path), Some(start)) = (&args.map, &args.start) else {
        bail!("give --map and --start, or --scen and --index");
    };
    let map = load_map_scaled(map_path, args.scale, &params)?;
    let start = parse_pose("--start", start)?;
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
    Ok((scenario, file_name(map_path)))
}

/// Runs `bugsim run`.
pub fn execute(args: &RunArgs) -> Result<()> {
    let (scenario, name) = scenario(args)?;
    run_and_report(scenario, args, &name)
}

/// Prints the summary line and writes the JSON report and CSV trace.
pub fn print_and_save(args: &RunArgs, map_name: &str, report: &Report, trace: Option<&Trace>) -> Result<()> {
    let mut line = summary_line(map_name, report);
    if let Some(r) = report.revealed {
        line.push_str(&format!(", revealed {:.1} % of the map", 100.0 * r));
    }
    println!("{line}");
    if let Some(path) = &args.json {
        write_text(path, &(serde_json::to_string_pretty(report)? + "\n"))?;
    }
    if let (Some(path), Some(trace)) = (&args.trace, trace) {
        write_text(path, &trace.to_csv())?;
    }
    Ok(())
}
