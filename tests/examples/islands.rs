//! Runs one algorithm on the guarantees suite's island maps
//! (`bug_tests::islands`, the 2 × 2 car at 360°) and prints each run's
//! outcome beside the reachability verdict — the tool for studying where
//! a guarantee fails.
//!
//! ```text
//! cargo run --release -p bug-tests --example islands -- bug2
//! cargo run --release -p bug-tests --example islands -- bug2 7 target/isl
//! ```
//!
//! With a seed and a folder it runs only that map and writes
//! `islands-<seed>.png` there, with the `bugsim run` line that replays it.

use std::io::Write;
use std::path::Path;
use std::process::ExitCode;

use bug_core::io::save_image_map;
use bug_core::prelude::*;
use bug_core::reach::{Reachable, reach_scenario};
use bug_tests::islands::{island_map, point_car_params};

/// Maps the suite runs.
const MAPS: u64 = 300;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(kind) = args.first().and_then(|a| a.parse::<AlgorithmKind>().ok()) else {
        eprintln!("usage: islands <algorithm> [seed [folder]]");
        return ExitCode::from(2);
    };
    let seeds: Vec<u64> = match args.get(1).map(|s| s.parse::<u64>()) {
        Some(Ok(seed)) => vec![seed],
        Some(Err(_)) => {
            eprintln!("islands: the seed must be a whole number");
            return ExitCode::from(2);
        }
        None => (0..MAPS).collect(),
    };
    let params = point_car_params();
    let (mut failed, mut out) = (0, std::io::stdout());
    for &seed in &seeds {
        let scenario = island_map(seed, kind, &params).scenario;
        let verdict = reach_scenario(&scenario).map_or(Reachable::Unsure, |r| r.verdict);
        if let Some(dir) = args.get(2) {
            dump(&scenario, seed, Path::new(dir));
        }
        let report = match Simulation::new(scenario) {
            Ok(mut sim) => sim.run(),
            Err(e) => {
                eprintln!("seed {seed}: invalid scenario: {e}");
                return ExitCode::from(2);
            }
        };
        let expected = match verdict {
            Reachable::Yes => Some(Outcome::Goal),
            Reachable::No => Some(Outcome::Unreachable),
            Reachable::Unsure => None,
        };
        let wrong = expected.is_some_and(|e| e != report.outcome);
        failed += usize::from(wrong);
        // Every run with a seed, else only the failures.
        if (wrong || seeds.len() == 1)
            && writeln!(
                out,
                "seed {seed:3}  reach {:6}  {:12} steps {:6}  path {:7.1}  H {}",
                verdict.name(),
                report.outcome.name(),
                report.steps,
                report.path_length,
                report.hits.len()
            )
            .is_err()
        {
            return ExitCode::SUCCESS;
        }
    }
    // A closed pipe ends the listing quietly.
    let _ = writeln!(out, "{failed} of {} maps end otherwise than their verdict", seeds.len());
    ExitCode::SUCCESS
}

/// Writes the map and prints the replay command.
fn dump(scenario: &Scenario, seed: u64, dir: &Path) {
    let png = dir.join(format!("islands-{seed}.png"));
    if let Err(e) = std::fs::create_dir_all(dir)
        .map_err(|e| e.to_string())
        .and_then(|()| save_image_map(&scenario.map, &png).map_err(|e| e.to_string()))
    {
        eprintln!("islands: cannot write {}: {e}", png.display());
        return;
    }
    let (s, p) = (scenario.start, &scenario.params);
    println!(
        "bugsim run --map {} --algo {} --start {},{},{} --goal {},{} --set car_length={} --set car_width={} \
         --set small_arc_radius={} --set large_arc_radius={} --set rect_length={} --set rect_width={} \
         --set straight_distance={} --set small_rect_width={} --set large_rect_width={} \
         --set rect_antenna_length={} --set fov_deg={} --set sensor_range={} --set step={} --set max_steps={}",
        png.display(),
        scenario.algorithm.name(),
        s.x,
        s.y,
        s.theta.to_degrees(),
        scenario.goal.x,
        scenario.goal.y,
        p.car_length,
        p.car_width,
        p.small_arc_radius,
        p.large_arc_radius,
        p.rect_length,
        p.rect_width,
        p.straight_distance,
        p.small_rect_width,
        p.large_rect_width,
        p.rect_antenna_length,
        p.fov_deg,
        p.sensor_range,
        p.step,
        p.max_steps
    );
}
