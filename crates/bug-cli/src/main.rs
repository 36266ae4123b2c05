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
mod study;
mod svg;

use std::process::ExitCode;

use clap::error::ErrorKind;
use clap::{CommandFactory, FromArgMatches, Parser, Subcommand};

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
    /// The comparison study: every algorithm on every scenario; a Markdown
    /// report, figures and the rows in --out.
    Study(study::StudyArgs),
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

/// The command tree with negative numbers taken as values everywhere, so
/// `--walk -1` reaches the flag's own check (which names it) instead of
/// clap's "unexpected argument '-1'".
fn command_taking_negative_numbers(cmd: clap::Command) -> clap::Command {
    let names: Vec<String> = cmd.get_subcommands().map(|c| c.get_name().to_string()).collect();
    names.iter().fold(cmd.allow_negative_numbers(true), |cmd, name| {
        cmd.mut_subcommand(name, command_taking_negative_numbers)
    })
}

/// The one line for a command given without its subcommand (`bugsim`,
/// `bugsim map`): which command lacks one, and the names it takes.
fn missing_subcommand_line(cmd: &clap::Command) -> String {
    let words: Vec<String> = std::env::args().skip(1).filter(|a| !a.starts_with('-')).collect();
    let mut at = cmd;
    let mut path = vec![cmd.get_name().to_string()];
    for w in &words {
        match at.find_subcommand(w) {
            Some(sub) => {
                at = sub;
                path.push(w.clone());
            }
            None => break,
        }
    }
    let names: Vec<&str> = at
        .get_subcommands()
        .map(clap::Command::get_name)
        .filter(|n| *n != "help")
        .collect();
    format!(
        "bugsim: `{}` needs a subcommand: one of {} (try --help)",
        path.join(" "),
        names.join(", ")
    )
}

fn main() -> ExitCode {
    let cmd = command_taking_negative_numbers(Cli::command());
    let parsed = cmd.clone().try_get_matches().and_then(|m| Cli::from_arg_matches(&m));
    let cli = match parsed {
        Ok(cli) => cli,
        Err(e)
            if matches!(
                e.kind(),
                ErrorKind::MissingSubcommand | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
            ) =>
        {
            eprintln!("{}", missing_subcommand_line(&cmd));
            return ExitCode::from(2);
        }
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
        Command::Study(args) => study::execute(args),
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
