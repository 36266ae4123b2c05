//! `bugsim run`: one scenario, a one-line summary, optional JSON report, CSV
//! trace and pictures (SVG/PNG/GIF).

use std::path::PathBuf;

use anyhow::{Result, anyhow};
use bug_core::prelude::*;
use clap::Args;

use crate::common::{report_line, write_text};
use crate::picture::{PictureArgs, drive_sim};
use crate::scenario::ScenarioArgs;

/// Arguments of `bugsim run`.
#[derive(Debug, Args)]
pub struct RunArgs {
    /// The scenario: map and start/goal, or a `.scen` problem; algorithm; parameters.
    #[command(flatten)]
    pub scenario: ScenarioArgs,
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

/// Runs `bugsim run` (and `bugsim render`): the scenario with the pictures
/// asked for, then the summary, report and trace.
pub fn execute(args: &RunArgs) -> Result<()> {
    let (scenario, map_name) = args.scenario.build(args.trace_every)?;
    let mut sim = Simulation::new(scenario).map_err(|e| anyhow!("{e}"))?;
    if args.online {
        sim = sim.with_online().map_err(|e| anyhow!("{e}"))?;
    }
    let (report, trace) = drive_sim(sim, &args.pictures, args.trace.is_some())?;
    print_and_save(args, &map_name, &report, trace.as_ref())
}

/// Prints the summary line and writes the JSON report and CSV trace.
fn print_and_save(args: &RunArgs, map_name: &str, report: &Report, trace: Option<&Trace>) -> Result<()> {
    let mut line = report_line(map_name, report);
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
