//! Runs one algorithm on one seeded map family of issue 12 and prints each
//! run's outcome beside the reachability verdict, then the tally — the tool
//! for studying where an algorithm fails.
//!
//! ```text
//! cargo run --release -p bug-tests --example family -- doorway polyline-bug
//! cargo run --release -p bug-tests --example family -- rooms arc-bug 17 target/fam
//! cargo run --release -p bug-tests --example family -- --preset patent-literal doorway arc-bug
//! ```
//!
//! With a seed and a folder it runs only that map and writes `<family>-<seed>.png`
//! there, with the `bugsim run` line that replays and draws it.

extern crate alloc;

use alloc::collections::BTreeMap;
use std::io::Write;
use std::path::Path;
use std::process::ExitCode;

use bug_core::io::save_image_map;
use bug_core::params::Preset;
use bug_core::prelude::*;
use bug_core::reach::{Reachable, reach_scenario};
use bug_tests::families::{FAMILY_MAPS, Family};

fn family(name: &str) -> Option<Family> {
    Family::ALL.into_iter().find(|f| f.name() == name)
}

fn main() -> ExitCode {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    let preset = match args.iter().position(|a| a == "--preset") {
        Some(i) if i + 1 < args.len() => {
            let name = args.remove(i + 1);
            args.remove(i);
            match name.parse::<Preset>() {
                Ok(p) => p,
                Err(e) => {
                    eprintln!("family: --preset {name}: {e}");
                    return ExitCode::from(2);
                }
            }
        }
        _ => Preset::Default,
    };
    let (Some(fam), Some(kind)) = (
        args.first().and_then(|a| family(a)),
        args.get(1).and_then(|a| a.parse::<AlgorithmKind>().ok()),
    ) else {
        eprintln!("usage: family [--preset NAME] <doorway|rectangles|rooms|slit> <algorithm> [seed [folder]]");
        return ExitCode::from(2);
    };
    let seeds: Vec<u64> = match args.get(2).map(|s| s.parse::<u64>()) {
        Some(Ok(seed)) => vec![seed],
        Some(Err(_)) => {
            eprintln!("family: the seed must be a whole number");
            return ExitCode::from(2);
        }
        None => (0..FAMILY_MAPS as u64).collect(),
    };
    let mut tally: BTreeMap<String, usize> = BTreeMap::new();
    for &seed in &seeds {
        let mut scenario = fam.scenario(seed, kind);
        preset.apply(&mut scenario.params);
        let reach = reach_scenario(&scenario).ok();
        let verdict = reach.as_ref().map_or(Reachable::Unsure, |r| r.verdict);
        let shortest = reach.and_then(|r| r.shortest).unwrap_or(f64::NAN);
        if let Some(dir) = args.get(3) {
            dump(&scenario, fam, seed, Path::new(dir));
        }
        let report = match Simulation::new(scenario) {
            Ok(mut sim) => sim.run(),
            Err(e) => {
                eprintln!("seed {seed}: invalid scenario: {e}");
                return ExitCode::from(2);
            }
        };
        let outcome = report.outcome.name();
        let line = format!(
            "seed {seed:3}  reach {:6}  {outcome:12} steps {:7}  path {:8.1}  ratio {:5.2}  H {}",
            verdict.name(),
            report.steps,
            report.path_length,
            report.path_length / shortest,
            report.hits.len()
        );
        // A closed pipe (`| head`) ends the listing quietly.
        if writeln!(std::io::stdout(), "{line}").is_err() {
            return ExitCode::SUCCESS;
        }
        *tally
            .entry(format!("{} / reach {}", outcome, verdict.name()))
            .or_default() += 1;
    }
    for (k, n) in tally {
        if writeln!(std::io::stdout(), "{n:4}  {k}").is_err() {
            break;
        }
    }
    ExitCode::SUCCESS
}

/// Writes the map and prints the replay command.
fn dump(scenario: &Scenario, fam: Family, seed: u64, dir: &Path) {
    let png = dir.join(format!("{}-{seed}.png", fam.name()));
    if let Err(e) = std::fs::create_dir_all(dir)
        .map_err(|e| e.to_string())
        .and_then(|()| save_image_map(&scenario.map, &png).map_err(|e| e.to_string()))
    {
        eprintln!("family: cannot write {}: {e}", png.display());
        return;
    }
    let s = scenario.start;
    println!(
        "bugsim run --map {} --algo {} --start {},{},{} --goal {},{} --set step={} --preset {}",
        png.display(),
        scenario.algorithm.name(),
        s.x,
        s.y,
        s.theta.to_degrees(),
        scenario.goal.x,
        scenario.goal.y,
        scenario.params.step,
        Preset::of(&scenario.params).map_or("default", Preset::name)
    );
}
