//! `bugsim`: the headless face of bugsim — single runs, batch benchmarks,
//! pictures and map tools. Every failure is one line on stderr and exit
//! code 2; nothing panics on bad input.

mod common;
mod run;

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
    /// Run one scenario and print a one-line summary.
    Run(run::RunArgs),
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            // Help and version go to stdout with success; usage errors are
            // one line plus clap's hint, exit 2.
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    let result = match &cli.command {
        Command::Run(args) => run::execute(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("bugsim: {}", common::one_line(&format!("{e:#}")));
            ExitCode::from(2)
        }
    }
}
