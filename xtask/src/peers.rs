//! `cargo xtask bench-peers`: bugsim and two Python peers timed side by side
//! in one run, with the `bugsim / peer` ratios and the goals of issue 14.
//!
//! The peers and what each is compared on:
//! - **IR-SIM 2.12** (`scripts/irsim_bench.py`): its full `env.step` (move,
//!   collide, cast a 180-beam 180° lidar of range 150) on the default scene,
//!   maps/default.png as polygons and as its grid map, against bugsim's full
//!   step of arc Bug and polyline Bug in avoid_turn (`bugsim bench --json`,
//!   `steps_per_s_by_algorithm`); goals ≥ 60 × and ≥ 300 × on the polygons,
//!   the scene the baseline was measured on;
//! - **the Robotics Toolbox 1.5.0** (`scripts/rtb_reference.py`, reused as
//!   it is): its Bug2 against `bugsim grid-bug2` on the house, br3 → kitchen.
//!
//! Each script makes its own venv under `target/peers/` and installs its peer
//! there; they run first as separate steps (`--install-only`) so a failed
//! install is reported as that step, on one line. Every figure is a median of
//! `--runs` (at least 5) runs; the machine (nproc, CPU model, load average)
//! is printed at the start and the end, since the two cores are shared and
//! load moves every figure.

use core::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{SystemTime, UNIX_EPOCH};

use anyhow::{Context, Result, bail};
use clap::Parser;
use serde_json::Value;

use crate::workspace_root;

/// IR-SIM's step against bugsim's: the goals of issue 14 goal 3.
const ARC_GOAL: f64 = 60.0;
const POLYLINE_GOAL: f64 = 300.0;

/// Options of `cargo xtask bench-peers`.
#[derive(Debug, Parser)]
#[command(
    name = "cargo xtask bench-peers",
    about = "bugsim against IR-SIM and the Robotics Toolbox"
)]
pub struct PeersArgs {
    /// Runs of every side; each figure is their median.
    #[arg(long, default_value_t = 5, value_parser = clap::value_parser!(u32).range(5..))]
    pub runs: u32,
    /// IR-SIM steps per timed repetition.
    #[arg(long, default_value_t = 400, value_parser = clap::value_parser!(u32).range(300..))]
    pub steps: u32,
    /// `bugsim bench --seconds` of each bugsim run: the whole bench (every
    /// figure of every algorithm) takes about 70 times this.
    #[arg(long, default_value_t = 0.5)]
    pub bench_seconds: f64,
}

/// One row of the result table: a figure of bugsim and of its peer, both
/// as rates (per second), so the ratio is how many times faster bugsim is.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// What is compared.
    pub figure: String,
    /// The unit of both rates.
    pub unit: &'static str,
    /// bugsim's rate.
    pub bugsim: f64,
    /// The peer's rate.
    pub peer: f64,
    /// The ratio the issue asks for, if it asks for one.
    pub goal: Option<f64>,
}

impl Row {
    /// bugsim's rate over the peer's.
    pub fn ratio(&self) -> f64 {
        self.bugsim / self.peer
    }

    /// Whether the goal is met: `None` where there is no goal.
    pub fn met(&self) -> Option<bool> {
        self.goal.map(|g| self.ratio() >= g)
    }
}

/// Runs the task.
pub fn run(args: &[String]) -> Result<()> {
    let opts = PeersArgs::parse_from(args);
    if !(opts.bench_seconds.is_finite() && opts.bench_seconds > 0.0 && opts.bench_seconds <= 600.0) {
        bail!("--bench-seconds {}: must lie in (0, 600]", opts.bench_seconds);
    }
    let root = workspace_root();
    println!("bench-peers: start, {}", machine_facts());

    step_status(
        "build bugsim (cargo build --release -p bug-cli)",
        Command::new("cargo")
            .args(["build", "--release", "-p", "bug-cli"])
            .current_dir(&root),
    )?;
    let bugsim = target_dir(&root).join("release").join("bugsim");
    step_status(
        "install IR-SIM 2.12.0 (scripts/irsim_bench.py --install-only)",
        python(&root, "scripts/irsim_bench.py").arg("--install-only"),
    )?;
    step_status(
        "install roboticstoolbox-python 1.5.0 (scripts/rtb_reference.py --install-only)",
        python(&root, "scripts/rtb_reference.py").arg("--install-only"),
    )?;

    println!(
        "bench-peers: timing IR-SIM, {} runs of {} steps per scene",
        opts.runs, opts.steps
    );
    let irsim: Value = serde_json::from_str(&step_output(
        "time IR-SIM (scripts/irsim_bench.py --json)",
        python(&root, "scripts/irsim_bench.py").args([
            "--json",
            "--runs",
            &opts.runs.to_string(),
            "--steps",
            &opts.steps.to_string(),
        ]),
    )?)
    .context("reading scripts/irsim_bench.py's JSON")?;
    let irsim_rate = |scene: &str| -> Result<f64> {
        irsim["scenes"][scene]["steps_per_s"]
            .as_f64()
            .with_context(|| format!("scripts/irsim_bench.py reported no steps_per_s for scene '{scene}'"))
    };
    let (irsim_polygons, irsim_grid) = (irsim_rate("polygons")?, irsim_rate("grid")?);
    println!(
        "  IR-SIM: polygons {irsim_polygons:.1} steps/s, grid {irsim_grid:.1} steps/s; {}",
        load()
    );

    println!(
        "bench-peers: timing bugsim, {} runs of `bugsim bench --json --seconds {}`",
        opts.runs, opts.bench_seconds
    );
    let (mut arc, mut polyline) = (Vec::new(), Vec::new());
    for i in 0..opts.runs {
        let text = step_output(
            "time bugsim (bugsim bench --json)",
            Command::new(&bugsim)
                .args(["bench", "--json", "--seconds", &opts.bench_seconds.to_string()])
                .current_dir(&root),
        )?;
        let report: Value = serde_json::from_str(&text).context("reading bugsim bench's JSON")?;
        arc.push(avoid_turn_rate(&report, "arc-bug")?);
        polyline.push(avoid_turn_rate(&report, "polyline-bug")?);
        println!(
            "  run {}: arc-bug {:.0}, polyline-bug {:.0} steps/s; {}",
            i + 1,
            arc[arc.len() - 1],
            polyline[polyline.len() - 1],
            load()
        );
    }
    let (arc, polyline) = (median(&mut arc), median(&mut polyline));

    println!("bench-peers: timing the toolbox's Bug2 and bugsim grid-bug2 (scripts/rtb_reference.py)");
    let rtb = step_output(
        "time the toolbox's Bug2 (scripts/rtb_reference.py --no-csv)",
        python(&root, "scripts/rtb_reference.py")
            .args(["--no-csv", "--runs", &opts.runs.to_string(), "--bugsim"])
            .arg(&bugsim),
    )?;
    for line in rtb.lines() {
        println!("  {line}");
    }
    let toolbox_ms = rtb_median_ms(&rtb, "toolbox Bug2.run")?;
    // bugsim's side from the script's ratio, not its time: the time is
    // printed to 0.001 ms, two significant digits of a 0.02 ms run.
    let rtb_ratio = rtb_ratio(&rtb)?;

    let rows = [
        Row {
            figure: String::from("arc Bug step / IR-SIM step, polygons"),
            unit: "steps/s",
            bugsim: arc,
            peer: irsim_polygons,
            goal: Some(ARC_GOAL),
        },
        Row {
            figure: String::from("polyline Bug step / IR-SIM step, polygons"),
            unit: "steps/s",
            bugsim: polyline,
            peer: irsim_polygons,
            goal: Some(POLYLINE_GOAL),
        },
        Row {
            figure: String::from("arc Bug step / IR-SIM step, grid map"),
            unit: "steps/s",
            bugsim: arc,
            peer: irsim_grid,
            goal: None,
        },
        Row {
            figure: String::from("polyline Bug step / IR-SIM step, grid map"),
            unit: "steps/s",
            bugsim: polyline,
            peer: irsim_grid,
            goal: None,
        },
        Row {
            figure: String::from("grid Bug2 / RTB Bug2, house br3→kitchen"),
            unit: "runs/s",
            bugsim: 1e3 / toolbox_ms * rtb_ratio,
            peer: 1e3 / toolbox_ms,
            goal: None,
        },
    ];
    println!(
        "\nbench-peers: medians of {} runs ({} {}, {} steps a run)",
        opts.runs,
        irsim["package"].as_str().unwrap_or("ir-sim"),
        irsim["version"].as_str().unwrap_or("?"),
        opts.steps
    );
    print!("{}", table(&rows));
    println!("bench-peers: end, {}", machine_facts());
    Ok(())
}

/// The cargo target directory, where `cargo build` put the binary.
fn target_dir(root: &Path) -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR").map_or_else(|| root.join("target"), |d| root.join(PathBuf::from(d)))
}

/// `python3 SCRIPT` from the repository root; each script re-executes
/// itself inside its venv.
fn python(root: &Path, script: &str) -> Command {
    let mut cmd = Command::new("python3");
    cmd.arg(root.join(script)).current_dir(root);
    cmd
}

/// Runs one step with its output on the terminal; names the step if it fails.
fn step_status(name: &str, cmd: &mut Command) -> Result<()> {
    println!("bench-peers: {name}");
    let status = cmd.status().with_context(|| format!("step '{name}' could not start"))?;
    if !status.success() {
        bail!("step '{name}' failed ({status})");
    }
    Ok(())
}

/// Runs one step and returns its standard output (its errors still reach
/// the terminal); names the step if it fails.
fn step_output(name: &str, cmd: &mut Command) -> Result<String> {
    let out = cmd
        .stderr(Stdio::inherit())
        .output()
        .with_context(|| format!("step '{name}' could not start"))?;
    if !out.status.success() {
        bail!("step '{name}' failed ({})", out.status);
    }
    String::from_utf8(out.stdout).with_context(|| format!("step '{name}' printed no UTF-8"))
}

/// An algorithm's full-step rate from `bugsim bench --json`, which must be
/// measured in avoid_turn (boundary following, the mode the goals are for).
fn avoid_turn_rate(report: &Value, algorithm: &str) -> Result<f64> {
    let entry = &report["steps_per_s_by_algorithm"][algorithm];
    let mode = entry["mode"].as_str().unwrap_or("?");
    if mode != "avoid_turn" {
        bail!("bugsim bench measured {algorithm} in mode '{mode}', not avoid_turn");
    }
    entry["steps_per_s"]
        .as_f64()
        .with_context(|| format!("bugsim bench reported no steps_per_s for {algorithm}"))
}

/// The milliseconds on rtb_reference.py's line `LABEL  median of N:  X ms`.
fn rtb_median_ms(text: &str, label: &str) -> Result<f64> {
    let line = text
        .lines()
        .find(|l| l.starts_with(label) && l.contains("median of"))
        .with_context(|| format!("scripts/rtb_reference.py printed no '{label} median' line"))?;
    let value = line
        .rsplit(':')
        .next()
        .and_then(|v| v.trim().strip_suffix("ms"))
        .and_then(|v| v.trim().parse::<f64>().ok())
        .with_context(|| format!("unreadable line of scripts/rtb_reference.py: {line}"))?;
    if !(value.is_finite() && value > 0.0) {
        bail!("scripts/rtb_reference.py timed {label} at {value} ms");
    }
    Ok(value)
}

/// The toolbox-over-bugsim ratio on rtb_reference.py's line
/// `ratio toolbox / bugsim: Nx`, computed there from the unrounded times.
fn rtb_ratio(text: &str) -> Result<f64> {
    let value = text
        .lines()
        .find_map(|l| l.strip_prefix("ratio toolbox / bugsim:"))
        .and_then(|v| v.trim().strip_suffix('x'))
        .and_then(|v| v.trim().parse::<f64>().ok())
        .context("scripts/rtb_reference.py printed no readable 'ratio toolbox / bugsim' line")?;
    if !(value.is_finite() && value > 0.0) {
        bail!("scripts/rtb_reference.py gave a ratio of {value}");
    }
    Ok(value)
}

/// The median of a non-empty sample (the mean of the middle two when even).
fn median(values: &mut [f64]) -> f64 {
    values.sort_by(f64::total_cmp);
    let n = values.len();
    if n % 2 == 1 {
        values[n / 2]
    } else {
        (values[n / 2 - 1] + values[n / 2]) / 2.0
    }
}

/// The table of results, one line a row.
pub fn table(rows: &[Row]) -> String {
    let mut out = format!(
        "{:<44} {:>8} {:>12} {:>12} {:>9} {:>7} {:>4}\n",
        "figure", "unit", "bugsim", "peer", "ratio", "goal", "met"
    );
    for r in rows {
        let goal = r.goal.map_or_else(|| String::from("—"), |g| format!("≥ {g:.0}×"));
        let met = match r.met() {
            Some(true) => "yes",
            Some(false) => "no",
            None => "—",
        };
        // `{:<44}` pads by chars, so the arrow in a figure name keeps columns.
        let _ = writeln!(
            out,
            "{:<44} {:>8} {:>12.1} {:>12.1} {:>8.1}× {:>7} {:>4}",
            r.figure,
            r.unit,
            r.bugsim,
            r.peer,
            r.ratio(),
            goal,
            met
        );
    }
    out
}

/// nproc, the CPU model, the load average and the UTC time: what a reader
/// needs to judge the figures of a shared machine.
fn machine_facts() -> String {
    let nproc = std::thread::available_parallelism().map_or(0, usize::from);
    let model = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|c| cpu_model(&c))
        .unwrap_or_else(|| String::from("unknown CPU"));
    let now = SystemTime::now().duration_since(UNIX_EPOCH).map_or(0, |d| d.as_secs());
    format!("{}; nproc {nproc}, {model}, {}", utc(now), load())
}

/// The load average of the last 1, 5 and 15 minutes.
fn load() -> String {
    std::fs::read_to_string("/proc/loadavg").map_or_else(
        |_| String::from("load average unknown"),
        |l| {
            format!(
                "load average {}",
                l.split_whitespace().take(3).collect::<Vec<_>>().join(" ")
            )
        },
    )
}

/// The first `model name` of /proc/cpuinfo.
fn cpu_model(cpuinfo: &str) -> Option<String> {
    cpuinfo
        .lines()
        .find(|l| l.starts_with("model name"))
        .and_then(|l| l.split_once(':'))
        .map(|(_, m)| m.trim().to_string())
}

/// Seconds since 1970 as `YYYY-MM-DD HH:MM:SS UTC`, by Howard Hinnant's
/// `civil_from_days`: a date crate is not worth one timestamp a run.
fn utc(secs: u64) -> String {
    let days = i64::try_from(secs / 86_400).unwrap_or(0);
    let rem = secs % 86_400;
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1_460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!(
        "{year:04}-{month:02}-{day:02} {:02}:{:02}:{:02} UTC",
        rem / 3_600,
        rem % 3_600 / 60,
        rem % 60
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_both_medians_of_rtb_reference_output() {
        let text = "toolbox roboticstoolbox-python 1.5.0: 1302 cells\n\
                    toolbox Bug2.run   median of 5:    388.200 ms\n\
                    bugsim grid-bug2   median of 5:      0.033 ms\n\
                    ratio toolbox / bugsim: 11810x\n";
        assert_eq!(rtb_median_ms(text, "toolbox Bug2.run").ok(), Some(388.2));
        assert_eq!(rtb_median_ms(text, "bugsim grid-bug2").ok(), Some(0.033));
        assert!(rtb_median_ms("nothing here\n", "toolbox Bug2.run").is_err());
        assert_eq!(rtb_ratio(text).ok(), Some(11810.0));
        assert!(rtb_ratio("ratio toolbox / bugsim: fastx\n").is_err());
    }

    #[test]
    fn refuses_a_step_rate_measured_outside_avoid_turn() {
        let report = serde_json::json!({"steps_per_s_by_algorithm": {
            "arc-bug": {"mode": "avoid_turn", "steps_per_s": 23534.5},
            "polyline-bug": {"mode": "go_to_goal", "steps_per_s": 1.0},
        }});
        assert_eq!(avoid_turn_rate(&report, "arc-bug").ok(), Some(23534.5));
        assert!(avoid_turn_rate(&report, "polyline-bug").is_err());
        assert!(avoid_turn_rate(&report, "bug2").is_err());
    }

    #[test]
    fn median_of_odd_and_even_samples() {
        assert_eq!(median(&mut [3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(&mut [4.0, 1.0, 3.0, 2.0]), 2.5);
    }

    #[test]
    fn a_row_meets_its_goal_only_at_or_above_it() {
        let row = |bugsim| Row {
            figure: String::from("f"),
            unit: "steps/s",
            bugsim,
            peer: 100.0,
            goal: Some(60.0),
        };
        assert_eq!(row(6_000.0).met(), Some(true));
        assert_eq!(row(5_999.0).met(), Some(false));
        assert_eq!(Row { goal: None, ..row(1.0) }.met(), None);
        assert!(table(&[row(6_000.0)]).contains("60.0×"));
    }

    #[test]
    fn utc_dates_of_known_instants() {
        assert_eq!(utc(0), "1970-01-01 00:00:00 UTC");
        assert_eq!(utc(951_782_400), "2000-02-29 00:00:00 UTC");
        assert_eq!(utc(1_797_589_043), "2026-12-18 10:17:23 UTC");
    }

    #[test]
    fn cpu_model_is_the_first_model_name() {
        let info = "processor\t: 0\nmodel name\t: AMD EPYC\nprocessor\t: 1\nmodel name\t: AMD EPYC\n";
        assert_eq!(cpu_model(info).as_deref(), Some("AMD EPYC"));
        assert_eq!(cpu_model("flags: x\n"), None);
    }
}
