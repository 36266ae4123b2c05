//! `bug-record MAP OUT_DIR [STEP]`: runs the polyline Bug on MAP from
//! S (120, 200, 0°) to T (400, 200) with the default parameters and STEP
//! (default 1), stores every scan it takes in `OUT_DIR/scans.bin` (the
//! format of `bug_replay`), then replays that log through bug-core's
//! `Pilot` on this host and writes one decision per line to
//! `OUT_DIR/native.txt` — the reference the firmware must match bit for bit.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, Result, bail};
use bug_core::geom::distance;
use bug_core::io::load_image_map;
use bug_core::prelude::*;
use bug_replay::{Header, LogWriter, ScanLog, write_decision};

/// The default scenario's start S and goal T.
const START: (f64, f64, f64) = (120.0, 200.0, 0.0);
const GOAL: (f64, f64) = (400.0, 200.0);
/// Ranges are stored in 1/256 of a world unit (a map cell is one unit).
const RANGE_UNIT: f64 = 1.0 / 256.0;

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("bug-record: {e:#}");
            ExitCode::from(2)
        }
    }
}

fn run() -> Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (map, out, step) = match args.as_slice() {
        [map, out] => (map, out, 1.0),
        [map, out, step] => (map, out, step.parse().with_context(|| format!("step '{step}'"))?),
        _ => bail!("usage: bug-record MAP OUT_DIR [STEP]"),
    };
    let out = PathBuf::from(out);
    std::fs::create_dir_all(&out).with_context(|| format!("creating {}", out.display()))?;
    let (log, sim_modes) = record(Path::new(map), step)?;
    let log_path = out.join("scans.bin");
    std::fs::write(&log_path, &log).with_context(|| format!("writing {}", log_path.display()))?;
    let (lines, same_modes) = replay(&log, &sim_modes)?;
    let native = out.join("native.txt");
    std::fs::write(&native, lines).with_context(|| format!("writing {}", native.display()))?;
    println!(
        "bug-record: {} scans, {} bytes ({:.0} per scan) in {}; the replay's mode equals the simulation's in {same_modes} of {} cycles",
        sim_modes.len(),
        log.len(),
        log.len() as f64 / sim_modes.len().max(1) as f64,
        log_path.display(),
        sim_modes.len()
    );
    Ok(())
}

/// Runs the scenario; returns the scan log and the mode of every cycle.
fn record(map: &Path, step: f64) -> Result<(Vec<u8>, Vec<Mode>)> {
    let grid = load_image_map(map).with_context(|| format!("reading {}", map.display()))?;
    let params = Params {
        step,
        ..Params::default()
    };
    let start = Pose::new(START.0, START.1, START.2);
    let goal = Point::new(GOAL.0, GOAL.1);
    let scenario = Scenario::new(grid, start, goal, params.clone(), AlgorithmKind::PolylineBug);
    let mut sim = Simulation::new(scenario).context("the default scenario")?;
    let sensor = SensorSpec::from_params(&params);
    let mut writer = LogWriter::new(Header {
        step,
        goal: [goal.x, goal.y],
        angle_min: sensor.angle_min(),
        angle_increment: sensor.resolution,
        max_range: sensor.range,
        range_unit: RANGE_UNIT,
        rays: u32::try_from(sensor.ray_count())?,
        scans: 0,
    });
    let mut modes = Vec::new();
    loop {
        let pose = sim.pose();
        // The two checks that end a cycle before it scans and decides.
        let decides = distance(pose.position(), goal) > params.goal_tolerance && sim.steps() < params.max_steps;
        let ended = sim.step();
        if let Some(scan) = sim.last_scan().filter(|s| decides && s.pose == pose) {
            writer.push(pose, &scan.ranges)?;
            modes.push(sim.mode());
        }
        if let Some(outcome) = ended {
            println!(
                "bug-record: the simulation ended with {} after {} steps",
                outcome.name(),
                sim.steps()
            );
            break;
        }
    }
    Ok((writer.finish()?, modes))
}

/// The host's decisions on the log, one line each, and how many of their
/// modes equal the simulation's (the log's ranges are rounded, so a few
/// may differ; the firmware is compared with these lines, not with that).
fn replay(log: &[u8], sim_modes: &[Mode]) -> Result<(String, usize)> {
    let mut scans = ScanLog::parse(log)?;
    let mut pilot = scans.header().pilot()?;
    let mut lines = String::new();
    let mut same = 0;
    while let Some(cycle) = scans.next_cycle() {
        let cycle = cycle?;
        let decision = pilot.decide(cycle.seq, cycle.pose, Some(&cycle.scan));
        write_decision(&mut lines, cycle.seq, &decision)?;
        lines.push('\n');
        same += usize::from(sim_modes.get(cycle.seq as usize) == Some(&decision.mode));
    }
    Ok((lines, same))
}
