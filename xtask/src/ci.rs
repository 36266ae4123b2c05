//! `cargo xtask ci`: everything CI checks, in one command a developer can
//! run too. It installs the rustup targets it needs, runs each step in
//! order, prints how long each took, and fails on the first failing step.
//! The last step is the browser tests, `cargo xtask e2e --no-build`: it
//! tests the release site the step before it built, installing Chromium
//! (apt-get, only if `/usr/bin/chromium` is absent) and the pinned
//! playwright-core (`npm ci`) itself, so a fresh clone needs nothing more.

use std::process::Command;
use std::time::Instant;

use anyhow::{Context, Result, bail};

use crate::workspace_root;

/// Targets the checks build for.
const TARGETS: &[&str] = &["wasm32-unknown-unknown", "thumbv7em-none-eabihf"];

struct Step {
    name: &'static str,
    program: &'static str,
    args: &'static [&'static str],
    env: &'static [(&'static str, &'static str)],
}

const fn step(name: &'static str, program: &'static str, args: &'static [&'static str]) -> Step {
    Step {
        name,
        program,
        args,
        env: &[],
    }
}

fn steps() -> Vec<Step> {
    vec![
        step("format", "cargo", &["fmt", "--all", "--check"]),
        step(
            "dependency policy (cargo deny: licences, bans, sources)",
            "cargo",
            &["xtask", "deny"],
        ),
        step(
            "clippy (native)",
            "cargo",
            &["clippy", "--workspace", "--all-targets", "--", "-D", "warnings"],
        ),
        step(
            "clippy (wasm32 bug-web)",
            "cargo",
            &[
                "clippy",
                "-p",
                "bug-web",
                "--target",
                "wasm32-unknown-unknown",
                "--",
                "-D",
                "warnings",
            ],
        ),
        step(
            "no_std build of bug-core",
            "cargo",
            &[
                "build",
                "-p",
                "bug-core",
                "--no-default-features",
                "--target",
                "thumbv7em-none-eabihf",
            ],
        ),
        step("bug-core on a Cortex-M4 in QEMU (mcu)", "cargo", &["xtask", "mcu"]),
        step("tests", "cargo", &["test", "--workspace"]),
        // Every fuzz target, 10 000 seeded inputs each, reusing what the tests
        // just built: a test target, because `cargo run -p bug-fuzz` resolves
        // features for bug-fuzz alone and rebuilds most of the tree
        // (fuzz/src/runner.rs). `cargo xtask fuzz` runs the long campaigns.
        step(
            "short fuzz (every parser)",
            "cargo",
            &["test", "--workspace", "--test", "short_fuzz", "--", "--runs", "10000"],
        ),
        Step {
            name: "docs of bug-core",
            program: "cargo",
            args: &["doc", "--no-deps", "-p", "bug-core"],
            env: &[("RUSTDOCFLAGS", "-D warnings")],
        },
        step("wasm32 site build (release)", "cargo", &["xtask", "web", "--release"]),
        step(
            "browser tests (headless Chromium)",
            "cargo",
            &["xtask", "e2e", "--no-build"],
        ),
    ]
}

fn installed_targets() -> Result<String> {
    let out = Command::new("rustup")
        .args(["target", "list", "--installed"])
        .output()
        .context("running rustup (is Rust installed through rustup?)")?;
    Ok(String::from_utf8_lossy(&out.stdout).into_owned())
}

/// Installs the cross targets if they are missing.
pub fn ensure_targets() -> Result<()> {
    let have = installed_targets()?;
    let missing: Vec<&str> = TARGETS
        .iter()
        .copied()
        .filter(|t| !have.lines().any(|l| l.trim() == *t))
        .collect();
    if missing.is_empty() {
        return Ok(());
    }
    println!("ci: installing rust targets {}", missing.join(", "));
    let status = Command::new("rustup")
        .arg("target")
        .arg("add")
        .args(&missing)
        .status()?;
    if !status.success() {
        bail!("rustup target add {} failed", missing.join(" "));
    }
    Ok(())
}

/// Runs every CI step.
pub fn run() -> Result<()> {
    let root = workspace_root();
    ensure_targets()?;
    let all = Instant::now();
    let mut times = Vec::new();
    for s in steps() {
        println!("\n=== ci: {} ({} {}) ===", s.name, s.program, s.args.join(" "));
        let t = Instant::now();
        let status = Command::new(s.program)
            .args(s.args)
            .envs(s.env.iter().copied())
            .current_dir(&root)
            .status()
            .with_context(|| format!("starting {}", s.program))?;
        let secs = t.elapsed().as_secs_f64();
        times.push((s.name, secs));
        if !status.success() {
            bail!("step '{}' failed after {secs:.0} s", s.name);
        }
    }
    println!("\n=== ci: all steps passed in {:.0} s ===", all.elapsed().as_secs_f64());
    for (name, secs) in times {
        println!("  {secs:>7.0} s  {name}");
    }
    Ok(())
}
