//! `bugsim bench`: built-in throughput figures on the default map with the
//! patent's defaults, so users can compare machines and algorithms.
//!
//! - `rays_per_s`: 180-ray fans of range 150 (the sensor's rays) cast with
//!   the distance-field marcher, a fan per pose as the sensor casts a scan,
//!   from deterministic random free poses;
//! - `steps_per_s`: full `Simulation::step()` (all seven blocks) of arc Bug
//!   once it is boundary following on the default scenario; the same for
//!   every algorithm in `steps_per_s_by_algorithm` (with the mode measured);
//! - `runs_per_s`: whole default scenarios at step 1.0, per algorithm;
//! - `batch_runs_per_s`: a batch of `BATCH_PROBLEMS` problems between
//!   deterministic random free poses of the default map, every algorithm,
//!   step 1.0 and the batch's step limit, on all cores through the batch's
//!   own scheduler (`batch_jobs` threads): runs per wall second.
//!
//! Each figure is the median of five samples of `--seconds / 5` each.

use core::time::Duration;
use std::time::Instant;

use anyhow::{Result, bail};
use bug_core::geom::{Point, Vector, heading_vector};
use bug_core::maxrange::cast_fan_marching;
use bug_core::prelude::*;
use clap::Args;

use alloc::sync::Arc;

use crate::batch::{chosen_algorithms, run_one, run_scheduled};
use crate::scenario::{Problem, default_map, default_scenario};

/// Problems of the `batch_runs_per_s` batch.
const BATCH_PROBLEMS: usize = 8;

/// The batch's default step limit factor (`bugsim batch --limit-factor`).
const BATCH_LIMIT_FACTOR: f64 = 20.0;

/// Arguments of `bugsim bench`.
#[derive(Debug, Args)]
pub struct BenchArgs {
    /// Print one JSON object instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Time spent on each figure, seconds.
    #[arg(long, default_value_t = 2.0)]
    pub seconds: f64,
}

/// Median rate (units per second) of five samples of `budget / 5`; `work`
/// does some units and returns how many.
fn measure(budget: Duration, mut work: impl FnMut() -> u64) -> f64 {
    let slice = budget / 5;
    let mut rates: Vec<f64> = (0..5)
        .map(|_| {
            let t0 = Instant::now();
            let mut units = 0u64;
            while t0.elapsed() < slice || units == 0 {
                units += work();
            }
            units as f64 / t0.elapsed().as_secs_f64()
        })
        .collect();
    rates.sort_by(f64::total_cmp);
    rates[2]
}

/// The poses both throughput figures cast from: `bugsim bench` and the
/// raycast bench use the same seed, so their numbers compare.
fn free_poses(map: &bug_core::map::OccupancyGrid, n: usize) -> Vec<Pose> {
    map.sample_free_poses(n, 0x9E37_79B9_7F4A_7C15)
}

fn rays_per_s(map: &OccupancyGrid, budget: Duration) -> f64 {
    // One fan of 180 rays per pose, cast the way the sensor block casts a scan.
    let fans: Vec<(Point, Vec<Vector>)> = free_poses(map, 256)
        .iter()
        .map(|p| {
            let dirs = (0..180)
                .map(|k| heading_vector(p.theta + (f64::from(k) - 89.5).to_radians()))
                .collect();
            (p.position(), dirs)
        })
        .collect();
    let mut sink = 0.0;
    let mut hits = Vec::with_capacity(180);
    let rate = measure(budget, || {
        for (o, dirs) in &fans {
            cast_fan_marching(map, *o, dirs, 150.0, &mut hits);
            sink += hits.iter().map(|h| h.distance).sum::<f64>();
        }
        (fans.len() * 180) as u64
    });
    core::hint::black_box(sink);
    rate
}

/// Steps per second of `kind` from its first boundary-following cycle
/// (its start, if it never follows a boundary); also the mode measured.
fn steps_per_s(map: &OccupancyGrid, kind: AlgorithmKind, budget: Duration) -> Result<(f64, Mode)> {
    let mut sim = match Simulation::new(default_scenario(map.clone(), kind, Params::default())) {
        Ok(s) => s,
        Err(e) => bail!("default scenario: {e}"),
    };
    for _ in 0..200_000 {
        if matches!(sim.mode(), Mode::AvoidTurn | Mode::Straight | Mode::ApproachTurn) || sim.step().is_some() {
            break;
        }
    }
    let mode = sim.mode();
    let start = sim.clone();
    let mut current = start.clone();
    let rate = measure(budget, || {
        let mut n = 0;
        for _ in 0..200 {
            if current.step().is_some() {
                current = start.clone();
            }
            n += 1;
        }
        n
    });
    Ok((rate, mode))
}

fn runs_per_s(map: &OccupancyGrid, kind: AlgorithmKind, budget: Duration) -> Result<f64> {
    let params = Params {
        step: 1.0,
        ..Params::default()
    };
    let scenario = default_scenario(map.clone(), kind, params);
    if let Err(e) = scenario.validate() {
        bail!("default scenario: {e}");
    }
    Ok(measure(budget, || {
        if let Ok(mut sim) = Simulation::new(scenario.clone()) {
            core::hint::black_box(sim.run());
        }
        1
    }))
}

/// Runs per second of a small batch on `jobs` threads (module docs).
fn batch_runs_per_s(map: &OccupancyGrid, algorithms: &[AlgorithmKind], jobs: usize, budget: Duration) -> Result<f64> {
    let shared = Arc::new(map.clone());
    // Starts and goals from other poses than the ray figure's (another seed).
    let poses = map.sample_free_poses(2 * BATCH_PROBLEMS, 0xD1B5_4A32_D192_ED03);
    let problems: Vec<Problem> = poses
        .chunks_exact(2)
        .enumerate()
        .map(|(i, pair)| Problem {
            id: format!("bench#{i}"),
            map: shared.clone(),
            map_name: String::from("default.png"),
            start: pair[0],
            goal: pair[1].position(),
            optimal: None,
        })
        .collect();
    let runs: Vec<(usize, AlgorithmKind)> = (0..problems.len())
        .flat_map(|i| algorithms.iter().map(move |&k| (i, k)))
        .collect();
    let params = Params {
        step: 1.0,
        ..Params::default()
    };
    let pool = rayon::ThreadPoolBuilder::new().num_threads(jobs).build()?;
    let mut failed = None;
    let rate = measure(budget, || {
        let done = run_scheduled(&pool, &runs, &problems, |r| {
            run_one(&problems[runs[r].0], runs[r].1, &params, BATCH_LIMIT_FACTOR)
        });
        match done {
            Ok(rows) => rows.len() as u64,
            Err(e) => {
                failed = Some(e);
                1
            }
        }
    });
    match failed {
        Some(e) => Err(e),
        None => Ok(rate),
    }
}

/// Runs `bugsim bench`.
pub fn execute(args: &BenchArgs) -> Result<()> {
    if !(args.seconds.is_finite() && args.seconds > 0.0 && args.seconds <= 600.0) {
        bail!("--seconds {}: must lie in (0, 600]", args.seconds);
    }
    let budget = Duration::from_secs_f64(args.seconds);
    let map = default_map()?;
    let algorithms = chosen_algorithms(&[])?;
    let step_kind = AlgorithmKind::from_name("arc-bug")
        .or_else(|| algorithms.last().copied())
        .unwrap_or(AlgorithmKind::GoToGoal);
    let rays = rays_per_s(&map, budget);
    let (steps, mode) = steps_per_s(&map, step_kind, budget)?;
    let mut runs = serde_json::Map::new();
    let mut steps_by = serde_json::Map::new();
    for &k in &algorithms {
        runs.insert(k.name().to_string(), serde_json::json!(runs_per_s(&map, k, budget)?));
        let (rate, mode) = if k == step_kind {
            (steps, mode)
        } else {
            steps_per_s(&map, k, budget)?
        };
        steps_by.insert(
            k.name().to_string(),
            serde_json::json!({ "steps_per_s": rate, "mode": mode.name() }),
        );
    }
    let cpus = std::thread::available_parallelism().map_or(1, usize::from);
    let batch = batch_runs_per_s(&map, &algorithms, cpus, budget)?;
    if args.json {
        let v = serde_json::json!({
            "map": "default.png",
            "arch": std::env::consts::ARCH,
            "cpus": cpus,
            "rays_per_s": rays,
            "steps_per_s": steps,
            "steps_algorithm": step_kind.name(),
            "steps_mode": mode.name(),
            "steps_per_s_by_algorithm": steps_by,
            "runs_per_s": runs,
            "batch_runs_per_s": batch,
            "batch_jobs": cpus,
        });
        println!("{v}");
        return Ok(());
    }
    println!(
        "bugsim bench on default.png, patent defaults ({}, {cpus} cpus, one thread)",
        std::env::consts::ARCH
    );
    println!("{:<50} {:>14}", "figure", "per second");
    println!("{:<50} {:>14.0}", "rays (180-ray fans, range 150)", rays);
    for (name, v) in &steps_by {
        println!(
            "{:<50} {:>14.0}",
            format!("steps ({name}, {})", v["mode"].as_str().unwrap_or("?")),
            v["steps_per_s"].as_f64().unwrap_or(0.0)
        );
    }
    for (name, v) in &runs {
        println!(
            "{:<50} {:>14.2}",
            format!("runs ({name}, default scenario, step 1.0)"),
            v.as_f64().unwrap_or(0.0)
        );
    }
    println!(
        "{:<50} {:>14.2}",
        format!("batch runs ({BATCH_PROBLEMS} problems x every algorithm, {cpus} jobs)"),
        batch
    );
    Ok(())
}
