//! `bugsim run`: one scenario, a one-line summary, optional JSON report, CSV
//! trace and pictures (SVG/PNG/GIF).
//!
//! The summary and the JSON report say whether this car can reach the goal
//! at all ([`bug_core::reach`]: `reachable`, `optimal_body`), and a run that
//! ends `unreachable` on a goal the car can reach prints one warning line on
//! stderr: the algorithm's claim is false there.

use std::path::PathBuf;

use anyhow::{Result, anyhow};
use bug_core::prelude::*;
use bug_core::reach::{ReachReport, Reachable, reach_scenario};
use clap::Args;
use serde::Serialize;

use crate::common::{report_line, write_text};
use crate::output::check_outputs;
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
    check_outputs(&[("--json", args.json.as_deref()), ("--trace", args.trace.as_deref())])?;
    let (scenario, map_name) = args.scenario.build(args.trace_every)?;
    // The scenario is validated, so only a bad body or tolerance could fail
    // here, and those fail the simulation below with the reason.
    let reach = reach_scenario(&scenario).ok();
    let mut sim = Simulation::new(scenario).map_err(|e| anyhow!("{e}"))?;
    if args.online {
        sim = sim.with_online().map_err(|e| anyhow!("{e}"))?;
    }
    let (report, trace) = drive_sim(sim, &args.pictures, args.trace.is_some())?;
    print_and_save(args, &map_name, &report, reach.as_ref(), trace.as_ref())
}

/// The JSON report: the simulation's [`Report`] with the reachability of
/// its scenario.
#[derive(Debug, Serialize)]
struct RunReport<'a> {
    #[serde(flatten)]
    report: &'a Report,
    /// `yes`, `no` or `unsure`; null when it could not be decided.
    reachable: Option<&'static str>,
    /// The car's own shortest path (null when none).
    optimal_body: Option<f64>,
}

/// `, reachable yes (shortest 412.3)` for the summary line.
fn reach_text(reach: Option<&ReachReport>) -> String {
    match reach {
        None => String::from(", reachable unknown"),
        Some(r) => match (r.shortest, r.shortest_disk) {
            (Some(len), Some(disk)) if r.verdict == Reachable::Unsure => {
                format!(", reachable unsure (shortest {len:.1} for the {} disk)", disk.name())
            }
            (Some(len), _) => format!(", reachable {} (shortest {len:.1})", r.verdict.name()),
            _ => format!(", reachable {}", r.verdict.name()),
        },
    }
}

/// The warning for a run that ended `unreachable` although the car can
/// reach the goal, if this one did.
fn false_unreachable_warning(report: &Report, reach: Option<&ReachReport>) -> Option<String> {
    let r = reach.filter(|r| r.verdict == Reachable::Yes)?;
    if report.outcome != Outcome::Unreachable {
        return None;
    }
    let shortest = r
        .shortest
        .map_or_else(String::new, |len| format!(" (shortest {len:.1})"));
    Some(format!(
        "warning: ended unreachable, but the goal is reachable for this car{shortest}"
    ))
}

/// Prints the summary line (and the false-unreachable warning) and writes
/// the JSON report and CSV trace.
fn print_and_save(
    args: &RunArgs,
    map_name: &str,
    report: &Report,
    reach: Option<&ReachReport>,
    trace: Option<&Trace>,
) -> Result<()> {
    let mut line = report_line(map_name, report);
    if let Some(r) = report.revealed {
        line.push_str(&format!(", revealed {:.1} % of the map", 100.0 * r));
    }
    line.push_str(&reach_text(reach));
    println!("{line}");
    if let Some(warning) = false_unreachable_warning(report, reach) {
        eprintln!("{warning}");
    }
    if let Some(path) = &args.json {
        let json = RunReport {
            report,
            reachable: reach.map(|r| r.verdict.name()),
            optimal_body: reach.and_then(|r| r.shortest),
        };
        write_text(path, &(serde_json::to_string_pretty(&json)? + "\n"))?;
    }
    if let (Some(path), Some(trace)) = (&args.trace, trace) {
        write_text(path, &trace.to_csv())?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use bug_core::reach::DiskRadii;

    fn report(outcome: Outcome) -> Report {
        Report {
            outcome,
            algorithm: String::from("polyline-bug"),
            steps: 10,
            path_length: 10.0,
            straight_distance: 280.0,
            hits: Vec::new(),
            leaves: Vec::new(),
            min_clearance: 1.0,
            final_pose: [0.0; 3],
            revealed: None,
        }
    }

    fn reach(verdict: Reachable, shortest: Option<f64>) -> ReachReport {
        ReachReport {
            verdict,
            shortest,
            shortest_disk: None,
            radii: DiskRadii::new(&Params::default().body(), 1.0),
            settled: 0,
        }
    }

    #[test]
    fn the_warning_is_for_an_unreachable_run_on_a_reachable_goal_only() {
        let yes = reach(Reachable::Yes, Some(412.34));
        assert_eq!(
            false_unreachable_warning(&report(Outcome::Unreachable), Some(&yes)).as_deref(),
            Some("warning: ended unreachable, but the goal is reachable for this car (shortest 412.3)")
        );
        assert_eq!(false_unreachable_warning(&report(Outcome::Goal), Some(&yes)), None);
        assert_eq!(false_unreachable_warning(&report(Outcome::StepLimit), Some(&yes)), None);
        for other in [reach(Reachable::No, None), reach(Reachable::Unsure, Some(300.0))] {
            assert_eq!(
                false_unreachable_warning(&report(Outcome::Unreachable), Some(&other)),
                None
            );
        }
        assert_eq!(false_unreachable_warning(&report(Outcome::Unreachable), None), None);
    }
}
