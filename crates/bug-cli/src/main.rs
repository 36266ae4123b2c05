//! `bugsim`: the headless face of bugsim — single runs, batch benchmarks,
//! pictures and map tools. Every failure is one line on stderr and exit
//! code 2; nothing panics on bad input.

extern crate alloc;

mod batch;
mod bench;
mod common;
mod demo;
mod grid_bug2;
mod hil;
mod mapcmd;
mod output;
mod picture;
mod render;
mod results;
mod run;
mod scans;
mod scenario;
mod svg;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// Bug-family obstacle avoidance for vehicles with a limited field of view
/// (after patent CN 104020674 A).
#[derive(Debug, Parser)]
#[command(name = "bugsim", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Run one scenario and print a one-line summary (optionally pictures).
    Run(run::RunArgs),
    /// Run many scenarios x algorithms in parallel; CSV/JSONL rows and a summary.
    Batch(batch::BatchArgs),
    /// Run one scenario and draw it: SVG with a legend, PNG, animated GIF.
    Render(render::RenderArgs),
    /// Every algorithm on the default map; pictures into ./bugsim-demo/.
    Demo(demo::DemoArgs),
    /// Throughput figures: rays, steps and runs per second.
    Bench(bench::BenchArgs),
    /// Hardware in the loop: answer a robot's scans with commands (docs/hil.md).
    Hil(hil::HilArgs),
    /// Play a CARMEN or JSON/CSV scan log into a `bugsim hil` server.
    HilReplay(hil::replay::ReplayArgs),
    /// The Robotics Toolbox's grid Bug2: a point robot cell to cell on a map.
    GridBug2(grid_bug2::GridBug2Args),
    /// Map tools: convert between formats, print information.
    #[command(subcommand)]
    Map(mapcmd::MapCommand),
}

/// Clap's multi-line usage error as one line: its message, what it lists
/// (missing arguments, tips), and where to read more.
fn usage_error_line(rendered: &str) -> String {
    let parts: Vec<&str> = rendered
        .lines()
        .map(str::trim)
        .take_while(|l| !l.starts_with("Usage:"))
        .filter(|l| !l.is_empty() && !l.starts_with("For more information"))
        .collect();
    let mut line = String::from("bugsim: ");
    for (i, part) in parts.iter().enumerate() {
        let part = part.strip_prefix("error: ").unwrap_or(part);
        if i > 0 {
            line.push_str(if parts[i - 1].ends_with(':') {
                " "
            } else if part.starts_with('-') || part.starts_with('<') {
                ", "
            } else {
                "; "
            });
        }
        line.push_str(part);
    }
    line.push_str(" (try --help)");
    line
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            // Help and version go to stdout with success; a usage error is
            // one line on stderr, exit 2.
            if !e.use_stderr() {
                let _ = e.print();
                return ExitCode::SUCCESS;
            }
            eprintln!("{}", usage_error_line(&e.render().to_string()));
            return ExitCode::from(2);
        }
    };
    let result = match &cli.command {
        Command::Run(args) => run::execute(args),
        Command::Batch(args) => batch::execute(args),
        Command::Render(args) => render::execute(args),
        Command::Demo(args) => demo::execute(args),
        Command::Bench(args) => bench::execute(args),
        Command::Hil(args) => hil::execute(args),
        Command::HilReplay(args) => hil::replay::execute(args),
        Command::GridBug2(args) => grid_bug2::execute(args),
        Command::Map(cmd) => mapcmd::execute(cmd),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("bugsim: {}", common::one_line(&format!("{e:#}")));
            ExitCode::from(2)
        }
    }
}
