//! `cargo xtask deny`: the dependency policy of `deny.toml` (licences,
//! duplicate versions, wildcards, sources), checked by cargo-deny offline.
//!
//! cargo-deny is installed with `cargo install --locked` only when
//! `cargo deny` is missing: about 335 CPU-seconds of compiling (7.5 minutes
//! on this project's two loaded cores), paid once per machine.
//!
//! Advisories are not checked: `cargo deny check advisories` needs the
//! RustSec advisory database cloned from GitHub (or a copy already on disk,
//! used with `--offline`), and this project's machines reach only package
//! registries, none of which carries that database.

use std::process::{Command, Stdio};

use anyhow::Result;

use crate::web::run_checked;
use crate::workspace_root;

/// The cargo-deny release the policy is written for (its `rust-version` is
/// the project's pinned 1.95).
const CARGO_DENY_VERSION: &str = "0.22.2";

/// Runs the task.
pub fn run() -> Result<()> {
    let installed = Command::new("cargo")
        .args(["deny", "--version"])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success());
    if !installed {
        println!("deny: installing cargo-deny {CARGO_DENY_VERSION}");
        run_checked(Command::new("cargo").args([
            "install",
            "--locked",
            "cargo-deny",
            "--version",
            CARGO_DENY_VERSION,
        ]))?;
    }
    // cargo-deny reads every crate's manifest, for every target; a fresh
    // clone has not downloaded them all (the wasm32 and firmware-only ones
    // come later in CI), so fetch them first, as Cargo.lock pins them.
    run_checked(
        Command::new("cargo")
            .args(["fetch", "--locked"])
            .current_dir(workspace_root()),
    )?;
    // `--offline`: no advisory-database or std-replacement fetches;
    // `--locked`: the check reads Cargo.lock as committed.
    run_checked(
        Command::new("cargo")
            .args(["deny", "--offline", "--locked", "check", "licenses", "bans", "sources"])
            .current_dir(workspace_root()),
    )
}
