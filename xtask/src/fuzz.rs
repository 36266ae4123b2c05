//! `cargo xtask fuzz`: the long fuzz campaigns. Each target of `fuzz/`
//! runs under libFuzzer (cargo-fuzz, nightly: both are installed here if
//! missing, the project itself stays on its pinned stable) from its
//! committed seeds in `fuzz/corpus/<target>/`, growing a working corpus in
//! `target/fuzz/corpus/<target>/` so the committed one stays small. Crashes,
//! timeouts (10 s) and out-of-memory inputs (2 GiB) land in
//! `fuzz/artifacts/<target>/`; the log of each run in `target/fuzz/logs/`.
//! At the end a table gives each target's executions, time and findings,
//! and the task fails if any target found something.
//!
//! `--stable` runs the same targets with bug-fuzz's own seeded mutator on
//! the pinned toolchain instead (`cargo run --release -p bug-fuzz`); CI's
//! short step runs that mutator too, in the dev profile.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Instant;

use anyhow::{Context, Result, bail};
use clap::Parser;

use crate::web::run_checked;
use crate::workspace_root;

/// Options of `cargo xtask fuzz`.
#[derive(Debug, Parser)]
#[command(
    name = "cargo xtask fuzz",
    about = "Long fuzz runs of every parser (libFuzzer via cargo-fuzz)"
)]
pub struct FuzzArgs {
    /// Targets to run (default: every target in fuzz/libfuzzer/fuzz_targets).
    #[arg(long = "target")]
    targets: Vec<String>,
    /// Executions per target.
    #[arg(long, default_value_t = 1_000_000)]
    runs: u64,
    /// Use the stable seeded mutator instead of libFuzzer.
    #[arg(long)]
    stable: bool,
}

/// Longest input libFuzzer builds, in bytes (the formats' files are small;
/// longer inputs only make each execution slower).
const MAX_LEN: u32 = 16 * 1024;

/// What one libFuzzer run reported.
#[derive(Debug)]
struct Outcome {
    target: String,
    execs: Option<u64>,
    secs: f64,
    findings: Vec<PathBuf>,
}

/// Runs the task.
pub fn run(args: &[String]) -> Result<()> {
    let opts = FuzzArgs::parse_from(args);
    let root = workspace_root();
    if opts.stable {
        let mut cmd = Command::new("cargo");
        cmd.args(["run", "--release", "-p", "bug-fuzz", "--", "--runs"])
            .arg(opts.runs.to_string());
        for t in &opts.targets {
            cmd.args(["--target", t]);
        }
        return run_checked(cmd.current_dir(&root));
    }
    let targets = if opts.targets.is_empty() {
        all_targets(&root)?
    } else {
        opts.targets.clone()
    };
    ensure_tools()?;
    let target_dir = std::env::var_os("CARGO_TARGET_DIR").map_or_else(|| root.join("target"), PathBuf::from);
    let work = target_dir.join("fuzz");
    let mut outcomes = Vec::new();
    for t in &targets {
        outcomes.push(run_one(&root, &work, t, opts.runs)?);
    }
    println!("\n{:<16} {:>10} {:>8}  findings", "target", "execs", "time");
    for o in &outcomes {
        let execs = o.execs.map_or_else(|| "?".to_string(), |n| n.to_string());
        println!("{:<16} {execs:>10} {:>7.0}s  {}", o.target, o.secs, o.findings.len());
        for f in &o.findings {
            println!("    {}", f.display());
        }
    }
    let found: usize = outcomes.iter().map(|o| o.findings.len()).sum();
    if found > 0 {
        bail!(
            "{found} finding(s); replay one with `cargo run -p bug-fuzz` after adding it to fuzz/corpus, or `cargo +nightly fuzz run --fuzz-dir fuzz/libfuzzer TARGET FILE`"
        );
    }
    Ok(())
}

/// The targets cargo-fuzz knows: the files of `fuzz/libfuzzer/fuzz_targets`.
fn all_targets(root: &Path) -> Result<Vec<String>> {
    let dir = root.join("fuzz/libfuzzer/fuzz_targets");
    let mut names: Vec<String> = fs::read_dir(&dir)
        .with_context(|| dir.display().to_string())?
        .filter_map(|e| e.ok())
        .filter_map(|e| e.path().file_stem().map(|s| s.to_string_lossy().into_owned()))
        .collect();
    names.sort();
    Ok(names)
}

/// Installs the nightly toolchain and cargo-fuzz when they are missing.
fn ensure_tools() -> Result<()> {
    let nightly = Command::new("rustup")
        .args(["run", "nightly", "rustc", "--version"])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success());
    if !nightly {
        println!("fuzz: installing the nightly toolchain (for libFuzzer's instrumentation only)");
        let mut cmd = Command::new("rustup");
        cmd.args(["toolchain", "install", "nightly", "--profile", "minimal"]);
        run_checked(&mut cmd)?;
    }
    let fuzz = Command::new("cargo")
        .args(["+nightly", "fuzz", "--version"])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success());
    if !fuzz {
        println!("fuzz: installing cargo-fuzz");
        let mut cmd = Command::new("cargo");
        cmd.args(["install", "cargo-fuzz", "--locked"]);
        run_checked(&mut cmd)?;
    }
    Ok(())
}

/// Files in `dir` (none when it does not exist).
fn files(dir: &Path) -> Vec<PathBuf> {
    fs::read_dir(dir)
        .map(|d| d.filter_map(|e| e.ok().map(|e| e.path())).collect())
        .unwrap_or_default()
}

fn run_one(root: &Path, work: &Path, target: &str, runs: u64) -> Result<Outcome> {
    let corpus = work.join("corpus").join(target);
    let logs = work.join("logs");
    let artifacts = root.join("fuzz/artifacts").join(target);
    for d in [&corpus, &logs, &artifacts] {
        fs::create_dir_all(d).with_context(|| d.display().to_string())?;
    }
    let before = files(&artifacts);
    let log_path = logs.join(format!("{target}.log"));
    let log = fs::File::create(&log_path).with_context(|| log_path.display().to_string())?;
    println!("fuzz: {target}: {runs} runs (log: {})", log_path.display());
    let started = Instant::now();
    // `-s none`: the targets are safe Rust, so AddressSanitizer would only
    // halve the speed; panics, timeouts and memory use are what we look for.
    let status = Command::new("cargo")
        .args([
            "+nightly",
            "fuzz",
            "run",
            "--fuzz-dir",
            "fuzz/libfuzzer",
            "-s",
            "none",
            "--target-dir",
        ])
        .arg(work.join("build"))
        .arg(target)
        .arg(&corpus)
        .arg(root.join("fuzz/corpus").join(target))
        .arg("--")
        .arg(format!("-runs={runs}"))
        .arg(format!("-max_len={MAX_LEN}"))
        .args(["-timeout=10", "-rss_limit_mb=2048", "-print_final_stats=1"])
        .arg(format!("-artifact_prefix={}/", artifacts.display()))
        .current_dir(root)
        .stdout(log.try_clone()?)
        .stderr(log)
        .status()
        .context("starting cargo fuzz")?;
    let secs = started.elapsed().as_secs_f64();
    let text = fs::read_to_string(&log_path).unwrap_or_default();
    let findings: Vec<PathBuf> = files(&artifacts).into_iter().filter(|f| !before.contains(f)).collect();
    if !status.success() && findings.is_empty() {
        bail!(
            "cargo fuzz run {target} failed without an artifact; see {}",
            log_path.display()
        );
    }
    Ok(Outcome {
        target: target.to_string(),
        execs: executions(&text),
        secs,
        findings,
    })
}

/// The execution count of libFuzzer's final stats (`stat::number_of_executed_units: N`).
fn executions(log: &str) -> Option<u64> {
    log.lines()
        .rev()
        .find_map(|l| l.strip_prefix("stat::number_of_executed_units:"))
        .and_then(|n| n.trim().parse().ok())
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_execution_count_comes_from_the_final_stats() {
        let log = "#1000000 DONE cov: 10 ft: 20\nstat::number_of_executed_units: 1000002\nstat::peak_rss_mb: 40\n";
        assert_eq!(super::executions(log), Some(1_000_002));
        assert_eq!(super::executions("crashed before the stats"), None);
    }
}
