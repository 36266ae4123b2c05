//! `bugsim hil-replay LOG --connect ADDR`: plays the scans of a CARMEN or
//! JSON/CSV scan log into a `bugsim hil` server at a chosen rate and prints
//! every reply line it gets back on stdout.

use core::time::Duration;
use std::io::{BufRead, BufReader, Write};
use std::net::TcpStream;
use std::path::PathBuf;

use anyhow::{Context, Result, anyhow, bail};
use bug_core::io::{ScanLog, load_scan_log};
use bug_core::prelude::*;
use clap::Args;
use serde_json::{Value, json};

use crate::common::parse_point;

/// How long to wait for a reply before giving up.
const REPLY_TIMEOUT: Duration = Duration::from_secs(30);

/// Arguments of `bugsim hil-replay`.
#[derive(Debug, Args)]
pub struct ReplayArgs {
    /// Scan log: CARMEN (.log/.clf), JSON Lines (.json/.jsonl) or CSV (.csv).
    pub log: PathBuf,
    /// The server, ADDR:PORT.
    #[arg(long, default_value = "127.0.0.1:7447")]
    pub connect: String,
    /// Scans per second; 0 sends each as soon as the last command arrived.
    #[arg(long, default_value_t = 10.0)]
    pub rate: f64,
    /// Goal X,Y for the hello (default: the log's hello, else its last pose).
    #[arg(long, allow_hyphen_values = true)]
    pub goal: Option<String>,
    /// Readings at or beyond this (log units) are sent as no return (null);
    /// default: the log's own max range.
    #[arg(long)]
    pub max_range: Option<f64>,
    /// Send every Nth scan.
    #[arg(long, default_value_t = 1)]
    pub every: usize,
    /// Skip malformed log lines instead of failing.
    #[arg(long)]
    pub lenient: bool,
}

/// Runs `bugsim hil-replay`.
pub fn execute(args: &ReplayArgs) -> Result<()> {
    if !(args.rate.is_finite() && args.rate >= 0.0) {
        bail!("--rate {}: must be 0 or more scans per second", args.rate);
    }
    if args.every == 0 {
        bail!("--every 0: must be at least 1");
    }
    if let Some(m) = args.max_range
        && !(m.is_finite() && m > 0.0)
    {
        bail!("--max-range {m}: must be positive");
    }
    let log = load_scan_log(&args.log, args.lenient).map_err(|e| anyhow!("{e}"))?;
    if !log.skipped.is_empty() {
        eprintln!("hil-replay: skipped {} malformed line(s)", log.skipped.len());
    }
    let goal = match &args.goal {
        Some(g) => parse_point("--goal", g)?,
        None => default_goal(&log).ok_or_else(|| anyhow!("{}: no scans", args.log.display()))?,
    };
    let stream = TcpStream::connect(&args.connect).with_context(|| format!("cannot connect to {}", args.connect))?;
    stream.set_read_timeout(Some(REPLY_TIMEOUT)).context("socket")?;
    stream.set_nodelay(true).context("socket")?;
    let mut reader = BufReader::new(stream.try_clone().context("socket")?);
    let mut writer = stream;
    let mut tally = Tally::default();
    send(
        &mut writer,
        &json!({"type": "hello", "version": 1, "goal": [goal.x, goal.y]}),
    )?;
    let ready = await_reply(&mut reader, "ready", &mut tally)?;
    if ready["type"] == "error" {
        bail!("server refused the hello: {}", ready["message"]);
    }
    let pause = (args.rate > 0.0).then(|| Duration::from_secs_f64(1.0 / args.rate));
    for s in log.scans.iter().step_by(args.every) {
        let max = log.max_range_for(s, args.max_range);
        send(&mut writer, &scan_message(s, max))?;
        tally.scans += 1;
        await_reply(&mut reader, "command", &mut tally)?;
        if let Some(p) = pause {
            std::thread::sleep(p);
        }
    }
    eprintln!(
        "hil-replay: sent {} scans of {}, got {} commands and {} errors; last mode {}, outcome {}",
        tally.scans,
        args.log.display(),
        tally.commands,
        tally.errors,
        tally.last_mode,
        tally.outcome.as_deref().unwrap_or("none")
    );
    Ok(())
}

#[derive(Debug, Default)]
struct Tally {
    scans: u64,
    commands: u64,
    errors: u64,
    last_mode: String,
    outcome: Option<String>,
}

/// The `scan` message of a logged scan; readings at or beyond `max_range`
/// (or not finite) go as `null`.
pub fn scan_message(s: &bug_core::io::LoggedScan, max_range: f64) -> Value {
    let ranges: Vec<Option<f64>> = s
        .ranges
        .iter()
        .map(|&r| (r.is_finite() && r >= 0.0 && r < max_range).then_some(r))
        .collect();
    json!({
        "type": "scan",
        "pose": [s.pose.x, s.pose.y, s.pose.theta],
        "angle_min": s.angle_min,
        "angle_increment": s.angle_increment,
        "ranges": ranges,
    })
}

fn send(w: &mut impl Write, v: &Value) -> Result<()> {
    writeln!(w, "{v}").context("sending to the server")?;
    w.flush().context("sending to the server")
}

/// Prints reply lines until one of type `want` (or an error) arrives, and
/// returns it.
fn await_reply(r: &mut impl BufRead, want: &str, tally: &mut Tally) -> Result<Value> {
    loop {
        let mut line = String::new();
        let n = r.read_line(&mut line).context("waiting for the server")?;
        if n == 0 {
            bail!("the server closed the connection");
        }
        println!("{}", line.trim_end());
        let v: Value = serde_json::from_str(&line).map_err(|e| anyhow!("the server sent a non-JSON line: {e}"))?;
        match v["type"].as_str() {
            Some("error") => {
                tally.errors += 1;
                return Ok(v);
            }
            Some(t) if t == want => {
                if t == "command" {
                    tally.commands += 1;
                    tally.last_mode = v["mode"].as_str().unwrap_or("?").to_string();
                    tally.outcome = v["outcome"].as_str().map(str::to_string);
                }
                return Ok(v);
            }
            _ => {}
        }
    }
}

/// The goal of a replay without `--goal`: the log's hello, else its last pose.
pub fn default_goal(log: &ScanLog) -> Option<Point> {
    log.goal.or_else(|| log.scans.last().map(|s| s.pose.position()))
}
