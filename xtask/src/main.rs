//! Build tasks for bugsim, run as `cargo xtask <task>`.

mod ci;
mod deny;
mod e2e;
mod fuzz;
mod maps;
mod mcu;
mod peers;
mod serve;
mod web;

use std::path::PathBuf;

use anyhow::{Result, bail};

fn workspace_root() -> PathBuf {
    let here = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    here.parent().map(PathBuf::from).unwrap_or(here)
}

fn main() -> std::process::ExitCode {
    match run() {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: {e:#}");
            std::process::ExitCode::from(2)
        }
    }
}

fn run() -> Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.first().map(String::as_str) {
        Some("gen-maps") => maps::generate(&workspace_root().join("maps")),
        Some("ci") => ci::run(),
        Some("web") => web::run(&args),
        Some("serve") => serve::run(&args),
        Some("e2e") => e2e::run(&args),
        Some("fuzz") => fuzz::run(&args),
        Some("deny") => deny::run(),
        Some("mcu") => mcu::run(),
        Some("bench-peers") => peers::run(&args),
        Some(other) => {
            bail!("unknown task '{other}' (tasks: gen-maps, ci, web, serve, e2e, fuzz, deny, mcu, bench-peers)")
        }
        None => bail!("usage: cargo xtask <task> (tasks: gen-maps, ci, web, serve, e2e, fuzz, deny, mcu, bench-peers)"),
    }
}
