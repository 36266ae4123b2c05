//! The stable, deterministic fuzz runner CI uses. For each
//! target it runs every corpus file as it is, then `--runs` inputs the
//! seeded mutator builds from them, each under `catch_unwind` and a clock.
//! A panic or an input slower than `--slow` seconds is saved under
//! `fuzz/artifacts/<target>/` and fails the run (exit 1).
//!
//! Arguments: `[--target T]... [--runs N] [--seed S] [--slow SECS]`. Two
//! doors lead here: the `bug-fuzz` binary (`cargo run -p bug-fuzz --`) and
//! the test target `short_fuzz`, which CI runs as
//! `cargo test --workspace --test short_fuzz -- --runs 10000` so that it
//! reuses every dependency the tests step built (a `cargo run -p` resolves
//! features for bug-fuzz alone and would rebuild most of the tree).

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Mutex;
use std::time::Instant;

use core::time::Duration;

use crate::mutate::Mutator;
use crate::{TARGETS, Target, target, tokens};

/// The last panic's message, kept by the hook instead of printed per input.
static LAST_PANIC: Mutex<String> = Mutex::new(String::new());

#[derive(Debug)]
struct Options {
    targets: Vec<&'static Target>,
    runs: u64,
    seed: u64,
    slow: Duration,
}

fn parse_args(args: impl IntoIterator<Item = String>) -> Result<Options, String> {
    let mut o = Options {
        targets: Vec::new(),
        runs: 20_000,
        seed: 1,
        slow: Duration::from_secs(5),
    };
    let mut args = args.into_iter();
    while let Some(flag) = args.next() {
        let mut value = || args.next().ok_or_else(|| format!("{flag} needs a value"));
        match flag.as_str() {
            "--target" => {
                let name = value()?;
                let names: Vec<&str> = TARGETS.iter().map(|t| t.name).collect();
                o.targets.push(
                    target(&name).ok_or_else(|| format!("unknown target {name} (targets: {})", names.join(", ")))?,
                );
            }
            "--runs" => o.runs = value()?.parse().map_err(|e| format!("--runs: {e}"))?,
            "--seed" => o.seed = value()?.parse().map_err(|e| format!("--seed: {e}"))?,
            "--slow" => {
                let secs: f64 = value()?.parse().map_err(|e| format!("--slow: {e}"))?;
                o.slow = Duration::try_from_secs_f64(secs).map_err(|e| format!("--slow: {e}"))?;
            }
            other => {
                return Err(format!(
                    "unknown argument {other} (flags: --target, --runs, --seed, --slow)"
                ));
            }
        }
    }
    if o.targets.is_empty() {
        o.targets = TARGETS.iter().collect();
    }
    Ok(o)
}

fn fuzz_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The corpus files of a target, in name order (so a seed means one run).
fn corpus(name: &str) -> Vec<Vec<u8>> {
    let dir = fuzz_dir().join("corpus").join(name);
    let mut paths: Vec<PathBuf> = std::fs::read_dir(&dir)
        .map(|d| d.filter_map(|e| e.ok().map(|e| e.path())).collect())
        .unwrap_or_default();
    paths.sort();
    paths.iter().filter_map(|p| std::fs::read(p).ok()).collect()
}

/// FNV-1a, to name an artifact after its bytes.
fn fnv1a(data: &[u8]) -> u64 {
    data.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

fn save_artifact(target: &str, kind: &str, data: &[u8]) -> PathBuf {
    let dir = fuzz_dir().join("artifacts").join(target);
    let path = dir.join(format!("{kind}-{:016x}", fnv1a(data)));
    if let Err(e) = std::fs::create_dir_all(&dir).and_then(|()| std::fs::write(&path, data)) {
        eprintln!("fuzz: cannot save {}: {e}", path.display());
    }
    path
}

/// What one target's run found.
#[derive(Debug)]
struct Tally {
    execs: u64,
    time: Duration,
    failure: Option<(String, PathBuf)>,
}

fn run_target(t: &Target, o: &Options) -> Tally {
    let seeds = corpus(t.name);
    let mut mutator = Mutator::new(&seeds, tokens(t).collect(), t.max_len, o.seed);
    let started = Instant::now();
    let mut execs = 0;
    let inputs = seeds.iter().cloned().chain((0..o.runs).map(|_| mutator.next_input()));
    for input in inputs {
        let clock = Instant::now();
        let result = std::panic::catch_unwind(|| (t.run)(&input));
        execs += 1;
        let failure = match result {
            Err(_) => Some(("crash", lock_panic())),
            Ok(()) if clock.elapsed() > o.slow => Some(("slow", format!("took {:.1?}", clock.elapsed()))),
            Ok(()) => None,
        };
        if let Some((kind, message)) = failure {
            let path = save_artifact(t.name, kind, &input);
            return Tally {
                execs,
                time: started.elapsed(),
                failure: Some((format!("{kind}: {message}"), path)),
            };
        }
    }
    Tally {
        execs,
        time: started.elapsed(),
        failure: None,
    }
}

fn lock_panic() -> String {
    LAST_PANIC.lock().map(|m| m.clone()).unwrap_or_default()
}

/// Runs the targets the arguments name (program name excluded) and returns
/// the process's exit code: 0 when every target passed, 1 on a finding, 2 on
/// bad arguments.
pub fn main_with_args(args: impl IntoIterator<Item = String>) -> ExitCode {
    let o = match parse_args(args) {
        Ok(o) => o,
        Err(e) => {
            eprintln!("bug-fuzz: {e}");
            return ExitCode::from(2);
        }
    };
    std::panic::set_hook(Box::new(|info| {
        if let Ok(mut m) = LAST_PANIC.lock() {
            *m = info.to_string().replace('\n', " ");
        }
    }));
    println!("{:<16} {:>9} {:>9}  result", "target", "execs", "time");
    let mut failed = 0;
    let mut total = 0;
    for t in &o.targets {
        let tally = run_target(t, &o);
        total += tally.execs;
        let result = match &tally.failure {
            None => "ok".to_string(),
            Some((what, path)) => {
                failed += 1;
                format!("FAILED {what} (input saved as {})", shown(path))
            }
        };
        println!(
            "{:<16} {:>9} {:>8.1}s  {result}",
            t.name,
            tally.execs,
            tally.time.as_secs_f64()
        );
    }
    println!(
        "fuzz: {} targets, {total} executions (seed {}): {} passed, {failed} failed",
        o.targets.len(),
        o.seed,
        o.targets.len() - failed
    );
    if failed == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}

/// A path relative to the working folder when it is inside it.
fn shown(path: &Path) -> String {
    std::env::current_dir()
        .ok()
        .and_then(|cwd| path.strip_prefix(cwd).ok().map(|p| p.display().to_string()))
        .unwrap_or_else(|| path.display().to_string())
}
