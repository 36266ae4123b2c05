//! `bugsim batch`: many scenarios × algorithms in parallel, one result row
//! per run, a summary table at the end.
//!
//! Scenarios come from Moving AI `.scen` files (`--scen`, maps found in
//! `--maps DIR`, beside the `.scen` or in `../maps/`) or from a TOML list
//! (`--scenarios`). Runs go through a local rayon pool of `--jobs` threads,
//! which take them from one queue, the longest problems first
//! ([`schedule`]); the rows come back in scenario order whatever the job
//! count. `--shard
//! I/N` keeps the I-th of N contiguous blocks of scenarios, so concatenating
//! the outputs of shards 0..N in order gives the unsharded output.
//!
//! Each scenario's reachability ([`bug_core::reach`]) is computed once, by
//! the first worker that runs one of its algorithms (a [`OnceLock`] per
//! scenario: up to ~0.2 s on a 1024² map, so it runs in the pool, not
//! serially before it), and fills every row's `reachable` and
//! `optimal_body`.
//!
//! What to run ([`PlanArgs`], loaded into a [`Plan`]) is shared with
//! `bugsim study`, which runs a plan through the same [`Plan::run_all`] and
//! writes its own files.

use core::panic::AssertUnwindSafe;
use core::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::io::IsTerminal;
use std::panic::catch_unwind;
use std::path::PathBuf;
use std::sync::OnceLock;
use std::time::Instant;

use anyhow::{Context, Result, anyhow, bail};
use bug_core::io::{find_scen_map, load_scen};
use bug_core::prelude::*;
use bug_core::reach::ReachReport;
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};

use crate::common::{Scale, load_params, parse_algorithm, write_text};
use crate::output::check_outputs;
use crate::results::{COLUMNS, Row, summary, to_jsonl};
use crate::scenario::{MapCache, Problem, problem_of};

mod resume;
mod toml_list;

use resume::{Interrupt, Previous};
use toml_list::toml_problems;

/// What a batch runs, shared by `bugsim batch` and `bugsim study`: the
/// scenarios, the algorithms, the parameters and the workers.
#[derive(Debug, Args)]
pub struct PlanArgs {
    /// Moving AI scenario file (repeatable); every problem in it is a scenario.
    #[arg(long)]
    pub scen: Vec<PathBuf>,
    /// Folder holding the maps the .scen files name (repeatable; searched first).
    #[arg(long)]
    pub maps: Vec<PathBuf>,
    /// Keep only problems of this bucket (repeatable).
    #[arg(long)]
    pub bucket: Vec<u32>,
    /// Keep at most N problems per .scen file, evenly spaced through it.
    #[arg(long)]
    pub limit: Option<usize>,
    /// TOML scenario list (maps, starts, goals); see docs/cli.md.
    #[arg(long)]
    pub scenarios: Vec<PathBuf>,
    /// Algorithm (repeatable or comma separated). `all` or none: batch runs
    /// every Bug algorithm, study every algorithm (go-to-goal too).
    #[arg(long)]
    pub algo: Vec<String>,
    /// World units per map cell: auto (the car fits in one cell; default for
    /// .map), native or a number.
    #[arg(long)]
    pub scale: Option<Scale>,
    /// Parameter preset applied before the file and the `--set`s: default
    /// or patent-literal (docs/cli.md).
    #[arg(long, value_name = "NAME")]
    pub preset: Option<String>,
    /// Parameter file (TOML).
    #[arg(long)]
    pub params: Option<PathBuf>,
    /// Override one parameter (repeatable). Batch starts from step=1.0.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub sets: Vec<String>,
    /// Step limit per run: this many times the optimal (or straight) length
    /// in steps (turns on the spot take steps too), at least 2000 and at most
    /// max_steps; 0 keeps max_steps.
    #[arg(long, default_value_t = 20.0)]
    pub limit_factor: f64,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub jobs: Option<usize>,
}

/// Arguments of `bugsim batch`.
#[derive(Debug, Args)]
pub struct BatchArgs {
    // The scenarios, algorithms, parameters and workers.
    #[command(flatten)]
    pub plan: PlanArgs,
    /// Run only shard I of N (0 ≤ I < N), e.g. --shard 0/4.
    #[arg(long)]
    pub shard: Option<String>,
    /// Write the rows as CSV.
    #[arg(long)]
    pub csv: Option<PathBuf>,
    /// Write the rows as JSON lines.
    #[arg(long)]
    pub jsonl: Option<PathBuf>,
    /// Exit with an error if any run ended in `error`.
    #[arg(long)]
    pub strict: bool,
    /// Keep the rows already in --csv (an interrupted batch's) and run only
    /// the missing ones.
    #[arg(long, requires = "csv", conflicts_with = "jsonl")]
    pub resume: bool,
}

/// Indices `k·n/limit` for k < limit: an even sample of `0..n`.
fn even_sample(n: usize, limit: Option<usize>) -> Vec<usize> {
    match limit {
        Some(l) if l < n => (0..l).map(|k| k * n / l).collect(),
        _ => (0..n).collect(),
    }
}

fn scen_problems(args: &PlanArgs, params: &Params, cache: &mut MapCache) -> Result<Vec<Problem>> {
    let mut out = Vec::new();
    for scen in &args.scen {
        let file = load_scen(scen).map_err(|e| anyhow!("{e}"))?;
        let kept: Vec<usize> = (0..file.entries.len())
            .filter(|&i| args.bucket.is_empty() || args.bucket.contains(&file.entries[i].bucket))
            .collect();
        for k in even_sample(kept.len(), args.limit) {
            let i = kept[k];
            let e = &file.entries[i];
            let path = find_scen_map(scen, e, &args.maps).map_err(|e| anyhow!("{e}"))?;
            let map = cache.get(&path, args.scale, params)?;
            out.push(problem_of(scen, i, e, &path, map)?);
        }
    }
    Ok(out)
}

/// Parses `I/N`.
fn parse_shard(s: &str) -> Result<(usize, usize)> {
    let bad = || anyhow!("--shard {s}: expected I/N with 0 <= I < N, e.g. 0/4");
    let (i, n) = s.split_once('/').ok_or_else(bad)?;
    let (i, n): (usize, usize) = (
        i.trim().parse().map_err(|_| bad())?,
        n.trim().parse().map_err(|_| bad())?,
    );
    if n == 0 || i >= n {
        return Err(bad());
    }
    Ok((i, n))
}

/// The algorithms `names` ask for, in their order and each once (every
/// name may be a comma list); `all`, or no name at all, gives `all`.
pub fn named_algorithms(names: &[String], all: &[AlgorithmKind]) -> Result<Vec<AlgorithmKind>> {
    let names: Vec<&str> = names.iter().flat_map(|n| n.split(',')).map(str::trim).collect();
    if names.is_empty() || names.contains(&"all") {
        return Ok(all.to_vec());
    }
    let mut out = Vec::new();
    for name in names {
        let kind = parse_algorithm(name)?;
        if !out.contains(&kind) {
            out.push(kind);
        }
    }
    Ok(out)
}

/// The algorithms to run: those named, else (or for `all`) every one but
/// go-to-goal (when there are others).
pub fn chosen_algorithms(names: &[String]) -> Result<Vec<AlgorithmKind>> {
    let bugs: Vec<AlgorithmKind> = AlgorithmKind::ALL
        .iter()
        .copied()
        .filter(|k| *k != AlgorithmKind::GoToGoal)
        .collect();
    if bugs.is_empty() {
        named_algorithms(names, AlgorithmKind::ALL)
    } else {
        named_algorithms(names, &bugs)
    }
}

/// The length a problem's step limit scales with: its optimal length when
/// known, else the straight distance S–T.
fn reference_length(p: &Problem) -> f64 {
    p.optimal
        .filter(|o| *o > 0.0)
        .unwrap_or_else(|| (p.goal - p.start.position()).norm())
}

/// The order in which the workers take the runs: the longest problems
/// first (by [`reference_length`], which bounds a run's steps), so that the
/// last runs to start are short ones and no worker ends alone on a long
/// run while the others idle (longest processing time first). Ties keep
/// the input order. The rows are put back in the input order.
fn schedule(runs: &[(usize, AlgorithmKind)], problems: &[Problem]) -> Vec<usize> {
    let length = |r: usize| reference_length(&problems[runs[r].0]);
    let mut order: Vec<usize> = (0..runs.len()).collect();
    order.sort_by(|&a, &b| length(b).total_cmp(&length(a)));
    order
}

/// `work(r)` for every run r on the threads of `pool`, which take the runs
/// from one queue in the order of [`schedule`] (so the longest start first
/// whatever the job count); the results in the order of `runs`.
pub fn run_scheduled<T: Send + Sync>(
    pool: &rayon::ThreadPool,
    runs: &[(usize, AlgorithmKind)],
    problems: &[Problem],
    work: impl Fn(usize) -> T + Sync,
) -> Result<Vec<T>> {
    run_scheduled_until(pool, runs, problems, &AtomicBool::new(false), work)
        .into_iter()
        .collect::<Option<_>>()
        .context("a worker ended without reporting its run")
}

/// As [`run_scheduled`], but the workers take no new run once `stop` is
/// set; the runs not done are `None`.
fn run_scheduled_until<T: Send + Sync>(
    pool: &rayon::ThreadPool,
    runs: &[(usize, AlgorithmKind)],
    problems: &[Problem],
    stop: &AtomicBool,
    work: impl Fn(usize) -> T + Sync,
) -> Vec<Option<T>> {
    let order = schedule(runs, problems);
    let slots: Vec<OnceLock<T>> = runs.iter().map(|_| OnceLock::new()).collect();
    let taken = AtomicUsize::new(0);
    pool.broadcast(|_| {
        while !stop.load(Ordering::SeqCst)
            && let Some(&r) = order.get(taken.fetch_add(1, Ordering::Relaxed))
        {
            // Each run index is taken once, so its slot is empty.
            let _ = slots[r].set(work(r));
        }
    });
    slots.into_iter().map(OnceLock::into_inner).collect()
}

/// The CSV of a batch: the header, then per run in order its earlier line
/// (`--resume`) or its new row; runs not done are left out, so the file
/// holds whole rows only.
fn merged_csv(
    runs: &[(usize, AlgorithmKind)],
    problems: &[Problem],
    done: &[Option<Option<Row>>],
    previous: &Previous,
) -> String {
    let mut text = String::from(COLUMNS);
    text.push('\n');
    for (&(i, k), d) in runs.iter().zip(done) {
        let line = match d {
            Some(Some(row)) => Some(row.csv()),
            Some(None) => previous.line(&problems[i].id, k.name()).map(str::to_string),
            None => None,
        };
        if let Some(line) = line {
            text.push_str(&line);
            text.push('\n');
        }
    }
    text
}

/// Runs one scenario; every failure, even a panic, becomes an `error` row.
pub fn run_one(p: &Problem, kind: AlgorithmKind, params: &Params, factor: f64) -> Row {
    let t0 = Instant::now();
    let mut params = params.clone();
    if factor > 0.0 {
        let limit = (factor * reference_length(p) / params.step).ceil().max(2000.0);
        params.max_steps = params.max_steps.min(limit as u64);
    }
    let result = catch_unwind(AssertUnwindSafe(|| {
        Simulation::new(p.scenario(params, kind))
            .map(|mut sim| sim.run())
            .map_err(|e| e.to_string())
    }));
    let ms = t0.elapsed().as_secs_f64() * 1000.0;
    match result {
        Ok(Ok(report)) => Row::from_report(&p.id, &p.map_name, p.optimal, &report, ms),
        Ok(Err(msg)) => Row::error(&p.id, &p.map_name, kind.name(), p.optimal, msg, ms),
        Err(panic) => {
            let msg = panic
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_else(|| String::from("unknown"));
            Row::error(&p.id, &p.map_name, kind.name(), p.optimal, format!("panic: {msg}"), ms)
        }
    }
}

/// A batch ready to run: its problems, its algorithms, the parameters and
/// the workers, checked and loaded before any run starts.
#[derive(Debug)]
pub struct Plan {
    /// The scenarios, in input order.
    pub problems: Vec<Problem>,
    /// The algorithms, in the order asked for.
    pub algorithms: Vec<AlgorithmKind>,
    /// Every run: (index into `problems`, algorithm), problem-major.
    pub runs: Vec<(usize, AlgorithmKind)>,
    /// The parameters of every run.
    pub params: Params,
    /// Worker threads.
    pub jobs: usize,
    /// `--limit-factor`.
    pub limit_factor: f64,
}

impl PlanArgs {
    /// The checks that need no file: some scenario source, a sound
    /// `--limit-factor` and `--jobs`. `command` names the subcommand in the
    /// message.
    pub fn check(&self, command: &str) -> Result<()> {
        if self.scen.is_empty() && self.scenarios.is_empty() {
            bail!("{command}: give --scen FILE or --scenarios FILE.toml");
        }
        if !(self.limit_factor.is_finite() && self.limit_factor >= 0.0) {
            bail!("--limit-factor {}: must be a non-negative number", self.limit_factor);
        }
        if self.jobs == Some(0) {
            bail!("--jobs 0: must be at least 1");
        }
        Ok(())
    }

    /// Batch parameters: the patent defaults (or the preset) with step 1.0,
    /// then the file and `--set`s.
    fn params(&self) -> Result<Params> {
        let mut sets = vec![String::from("step=1.0")];
        sets.extend(self.sets.iter().cloned());
        load_params(self.preset.as_deref(), self.params.as_deref(), &sets)
    }

    /// Loads the parameters, the maps and the problems (only shard `I/N`'s
    /// when given) and lists the runs of `algorithms` on them.
    pub fn plan(&self, algorithms: Vec<AlgorithmKind>, shard: Option<(usize, usize)>) -> Result<Plan> {
        let params = self.params()?;
        let jobs = self
            .jobs
            .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, usize::from));
        let mut cache = MapCache::default();
        let mut problems = scen_problems(self, &params, &mut cache)?;
        for path in &self.scenarios {
            problems.extend(toml_problems(path, self, &params, &mut cache)?);
        }
        if let Some((i, n)) = shard {
            let len = problems.len();
            problems = problems.drain(i * len / n..(i + 1) * len / n).collect();
        }
        let runs: Vec<(usize, AlgorithmKind)> = (0..problems.len())
            .flat_map(|i| algorithms.iter().map(move |&k| (i, k)))
            .collect();
        Ok(Plan {
            problems,
            algorithms,
            runs,
            params,
            jobs,
            limit_factor: self.limit_factor,
        })
    }
}

/// What became of each run of a [`Plan`], in the order of its runs:
/// `None` not run (interrupted), `Some(None)` kept from an earlier CSV,
/// `Some(Some(row))` run now.
type Done = Vec<Option<Option<Row>>>;

impl Plan {
    /// Runs every run on `jobs` threads; the rows in the order of `runs`
    /// and the wall time in seconds.
    pub fn run_all(&self) -> Result<(Vec<Row>, f64)> {
        let (done, wall) = self.run_until(&Previous::default(), &AtomicBool::new(false))?;
        let rows = done
            .into_iter()
            .map(Option::flatten)
            .collect::<Option<Vec<Row>>>()
            .context("a worker ended without reporting its run")?;
        Ok((rows, wall))
    }

    /// Runs the runs `previous` does not hold until `stop` is set, with a
    /// progress bar on a terminal; what became of each run and the wall
    /// time in seconds.
    fn run_until(&self, previous: &Previous, stop: &AtomicBool) -> Result<(Done, f64)> {
        let reaches: Vec<OnceLock<Option<ReachReport>>> = self.problems.iter().map(|_| OnceLock::new()).collect();
        let bar = if std::io::stderr().is_terminal() {
            let bar = ProgressBar::new(self.runs.len() as u64);
            if let Ok(style) = ProgressStyle::with_template("{bar:40} {pos}/{len} runs, {elapsed} elapsed, eta {eta}") {
                bar.set_style(style);
            }
            Some(bar)
        } else {
            None
        };
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(self.jobs)
            .build()
            .context("starting the worker threads")?;
        let t0 = Instant::now();
        let done = run_scheduled_until(&pool, &self.runs, &self.problems, stop, |r| {
            let (i, k) = self.runs[r];
            let p = &self.problems[i];
            let row = previous.line(&p.id, k.name()).is_none().then(|| {
                let reach = *reaches[i].get_or_init(|| p.reach(&self.params));
                run_one(p, k, &self.params, self.limit_factor).with_reach(reach.as_ref())
            });
            if let Some(b) = &bar {
                b.inc(1);
            }
            row
        });
        let wall = t0.elapsed().as_secs_f64();
        if let Some(b) = bar {
            b.finish_and_clear();
        }
        Ok((done, wall))
    }

    /// The maps and their world units per cell, each once: `arena.map x39, …`.
    pub fn scales(&self) -> String {
        let mut scales: Vec<String> = Vec::new();
        for p in &self.problems {
            let s = format!("{} x{}", p.map_name, p.map.cell_size());
            if !scales.contains(&s) {
                scales.push(s);
            }
        }
        scales.join(", ")
    }
}

/// Prints one line per `error` row on stderr.
pub fn report_errors(rows: &[Row]) {
    for r in rows.iter().filter(|r| r.outcome == "error") {
        eprintln!(
            "bugsim: {} ({}): error: {}",
            r.id,
            r.algorithm,
            r.message.as_deref().unwrap_or("")
        );
    }
}

/// Runs `bugsim batch`.
pub fn execute(args: &BatchArgs) -> Result<()> {
    args.plan.check("batch")?;
    check_outputs(&[("--csv", args.csv.as_deref()), ("--jsonl", args.jsonl.as_deref())])?;
    let algorithms = chosen_algorithms(&args.plan.algo)?;
    let shard = args.shard.as_deref().map(parse_shard).transpose()?;
    let plan = args.plan.plan(algorithms, shard)?;
    let previous = if args.resume {
        args.csv.as_deref().map(Previous::read).transpose()?.unwrap_or_default()
    } else {
        Previous::default()
    };
    let interrupt = Interrupt::install()?;
    let (done, wall) = plan.run_until(&previous, interrupt.flag())?;
    let rows: Vec<Row> = done.iter().flatten().flatten().cloned().collect();
    report_errors(&rows);
    if let Some(path) = &args.csv {
        write_text(path, &merged_csv(&plan.runs, &plan.problems, &done, &previous))?;
    }
    if let Some(path) = &args.jsonl {
        write_text(path, &to_jsonl(&rows)?)?;
    }
    let finished = done.iter().filter(|d| d.is_some()).count();
    if interrupt.requested() && finished < plan.runs.len() {
        let resume = match &args.csv {
            Some(csv) => format!(
                "{} holds the finished rows; run the same command with --resume to do the rest",
                csv.display()
            ),
            None => String::from("give --csv FILE to keep the finished rows and --resume to go on"),
        };
        bail!("interrupted after {finished} of {} runs; {resume}", plan.runs.len());
    }
    if args.resume {
        println!("--resume: {} rows kept from the earlier CSV", previous.len());
    }
    println!(
        "{} runs of {} scenarios in {wall:.2} s on {} thread(s); world units per cell: {}",
        rows.len(),
        plan.problems.len(),
        plan.jobs,
        plan.scales()
    );
    let names: Vec<&str> = plan.algorithms.iter().map(|k| k.name()).collect();
    print!("{}", summary(&rows, &names));
    let errors = rows.iter().filter(|r| r.outcome == "error").count();
    if args.strict && errors > 0 {
        bail!("{errors} of {} runs ended in error (--strict)", rows.len());
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn even_sample_spreads_through_the_file() {
        assert_eq!(even_sample(10, Some(4)), vec![0, 2, 5, 7]);
        assert_eq!(even_sample(3, Some(5)), vec![0, 1, 2]);
        assert_eq!(even_sample(3, None), vec![0, 1, 2]);
    }

    #[test]
    fn the_longest_problems_are_scheduled_first_ties_in_input_order() {
        let map = alloc::sync::Arc::new(OccupancyGrid::new(10, 10, 1.0, Vector::zeros()).expect("map"));
        let problem = |id: &str, optimal: Option<f64>, goal_x: f64| Problem {
            id: id.to_string(),
            map: map.clone(),
            map_name: String::from("m"),
            start: Pose::new(0.0, 0.0, 0.0),
            goal: Point::new(goal_x, 0.0),
            optimal,
        };
        // Optimal lengths 5 and 9; the third has none: its straight S–T, 7.
        let problems = [
            problem("a", Some(5.0), 1.0),
            problem("b", Some(9.0), 1.0),
            problem("c", None, 7.0),
        ];
        let (poly, arc) = (AlgorithmKind::PolylineBug, AlgorithmKind::ArcBug);
        let runs: Vec<(usize, AlgorithmKind)> = (0..3).flat_map(|i| [(i, poly), (i, arc)]).collect();
        // b (9) before c (7) before a (5); each problem's two runs in input order.
        assert_eq!(schedule(&runs, &problems), vec![2, 3, 4, 5, 0, 1]);
    }

    #[test]
    fn shards_tile_the_list() {
        assert_eq!(parse_shard("1/4").expect("ok"), (1, 4));
        assert!(parse_shard("4/4").is_err() && parse_shard("0/0").is_err() && parse_shard("x").is_err());
        let len = 10;
        let blocks: Vec<core::ops::Range<usize>> = (0..3).map(|i| i * len / 3..(i + 1) * len / 3).collect();
        assert_eq!(blocks, vec![0..3, 3..6, 6..10]);
    }
}
