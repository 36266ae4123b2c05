//! `bugsim study`: the comparison study as one command — every algorithm
//! on every scenario through `bugsim batch`'s runner ([`Plan`]), then a
//! Markdown report, two figures and the rows in `--out`.
//!
//! Entry point: [`execute`]. The counting is in [`tally`], the order
//! statistics in [`stats`], the files in [`report`] and [`figures`].

mod figures;
mod report;
mod stats;
mod tally;

use std::path::{Path, PathBuf};
use std::time::{SystemTime, UNIX_EPOCH};

use anyhow::{Result, anyhow, bail};
use bug_core::prelude::AlgorithmKind;
use bug_core::reach::Reachable;
use clap::Args;

use crate::batch::{PlanArgs, named_algorithms, report_errors};
use crate::common::write_text;
use crate::output::check_writable;
use crate::results::{Row, to_csv};
use figures::{path_ratio_svg, success_by_family_svg};
use report::{Provenance, command_line, names, study_markdown, utc_minute};
use tally::Tally;

/// Arguments of `bugsim study`: those of `bugsim batch` that choose the
/// runs, and the folder the study goes into.
#[derive(Debug, Args)]
pub struct StudyArgs {
    // The scenarios, algorithms (`all` here is every algorithm, go-to-goal
    // too: the baseline without avoidance), parameters and workers.
    #[command(flatten)]
    pub plan: PlanArgs,
    /// Folder for study.md, success_by_family.svg, path_ratio.svg and
    /// runs.csv (made if missing; files in it are replaced).
    #[arg(long, default_value = "study")]
    pub out: PathBuf,
}

/// Makes `--out` if missing and checks that each output file can be
/// written in it.
fn prepare_out(out: &Path) -> Result<()> {
    if out.exists() && !out.is_dir() {
        bail!("--out {}: is a file, not a folder", out.display());
    }
    std::fs::create_dir_all(out).map_err(|e| anyhow!("--out {}: cannot make the folder: {e}", out.display()))?;
    for name in [names::REPORT, names::SUCCESS_FIGURE, names::RATIO_FIGURE, names::ROWS] {
        check_writable("--out", &out.join(name))?;
    }
    Ok(())
}

/// The map families of `rows` (their map names) in order of first
/// appearance.
fn families(rows: &[Row]) -> Vec<&str> {
    let mut out: Vec<&str> = Vec::new();
    for r in rows {
        if !out.contains(&r.map.as_str()) {
            out.push(&r.map);
        }
    }
    out
}

/// The scenarios of family `map` whose goal the car can reach.
fn reachable_scenarios(rows: &[Row], map: &str) -> usize {
    let mut ids: Vec<&str> = rows
        .iter()
        .filter(|r| r.map == map && r.reachable == Some(Reachable::Yes.name()))
        .map(|r| r.id.as_str())
        .collect();
    ids.sort_unstable();
    ids.dedup();
    ids.len()
}

/// Runs `bugsim study`.
pub fn execute(args: &StudyArgs) -> Result<()> {
    args.plan.check("study")?;
    let algorithms = named_algorithms(&args.plan.algo, AlgorithmKind::ALL)?;
    prepare_out(&args.out)?;
    let plan = args.plan.plan(algorithms, None)?;
    let started = SystemTime::now().duration_since(UNIX_EPOCH).map_or(0, |d| d.as_secs());
    let (rows, wall) = plan.run_all()?;
    report_errors(&rows);
    let runs_line = format!(
        "{} algorithm(s) × {} scenario(s) = {} runs in {wall:.2} s on {} thread(s)",
        plan.algorithms.len(),
        plan.problems.len(),
        rows.len(),
        plan.jobs
    );
    let algorithms: Vec<&str> = plan.algorithms.iter().map(|k| k.name()).collect();
    let per_algorithm: Vec<Tally> = algorithms
        .iter()
        .map(|a| Tally::of(rows.iter().filter(|r| r.algorithm == *a)))
        .collect();
    let families = families(&rows);
    let per_family: Vec<Vec<Tally>> = families
        .iter()
        .map(|f| {
            algorithms
                .iter()
                .map(|a| Tally::of(rows.iter().filter(|r| r.map == *f && r.algorithm == *a)))
                .collect()
        })
        .collect();
    let reachable: Vec<usize> = families.iter().map(|f| reachable_scenarios(&rows, f)).collect();
    let how = Provenance {
        command: command_line(std::env::args().skip(1)),
        date: utc_minute(started),
        runs_line: runs_line.clone(),
        scales: plan.scales(),
    };
    let markdown = study_markdown(&how, &algorithms, &per_algorithm, &families, &per_family, &reachable);
    let out = &args.out;
    write_text(&out.join(names::ROWS), &to_csv(&rows))?;
    write_text(
        &out.join(names::SUCCESS_FIGURE),
        &success_by_family_svg(&families, &algorithms, &per_family),
    )?;
    write_text(
        &out.join(names::RATIO_FIGURE),
        &path_ratio_svg(&algorithms, &per_algorithm),
    )?;
    write_text(&out.join(names::REPORT), &markdown)?;
    println!("{runs_line}");
    println!(
        "wrote {} ({}, {}, {}) in {}",
        names::REPORT,
        names::SUCCESS_FIGURE,
        names::RATIO_FIGURE,
        names::ROWS,
        out.display()
    );
    Ok(())
}
