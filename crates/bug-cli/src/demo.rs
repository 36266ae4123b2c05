//! `bugsim demo`: the patent's two algorithms (or those named with
//! `--algo`, `all` for every Bug algorithm) on the embedded default map with
//! the patent's defaults; prints the summary and writes SVG, PNG and GIF
//! pictures of each run into `./bugsim-demo/`. The classic family is not in
//! the default set: at the patent's step 0.02 Bug0, Bug1 and DistBug run
//! into the 2 000 000-step limit on this map (BENCHMARKS.md), which would
//! make the demo take minutes.

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, Result};
use bug_core::prelude::*;
use clap::Args;
use rayon::prelude::*;

use crate::batch::chosen_algorithms;
use crate::common::report_line;
use crate::picture::{PictureArgs, drive};
use crate::results::{Row, summary};
use crate::scenario::{default_map, default_scenario};

/// Arguments of `bugsim demo`.
#[derive(Debug, Args)]
pub struct DemoArgs {
    /// Folder for the pictures.
    #[arg(long, default_value = "bugsim-demo")]
    pub out: PathBuf,
    /// Algorithm (repeatable; `all`: every Bug algorithm; default:
    /// polyline-bug and arc-bug).
    #[arg(long)]
    pub algo: Vec<String>,
}

/// The algorithms `bugsim demo` runs when none is named.
pub const DEMO_DEFAULT: [&str; 2] = ["polyline-bug", "arc-bug"];

/// Runs `bugsim demo`.
pub fn execute(args: &DemoArgs) -> Result<()> {
    std::fs::create_dir_all(&args.out).with_context(|| format!("creating {}", args.out.display()))?;
    let map = default_map()?;
    let named: Vec<String> = if args.algo.is_empty() {
        DEMO_DEFAULT.iter().map(|n| (*n).to_string()).collect()
    } else {
        args.algo.clone()
    };
    let algorithms = chosen_algorithms(&named)?;
    let results: Vec<Result<(Report, f64)>> = algorithms
        .par_iter()
        .map(|&kind| {
            let name = kind.name();
            let pics = PictureArgs {
                svg: Some(args.out.join(format!("{name}.svg"))),
                png: Some(args.out.join(format!("{name}.png"))),
                gif: Some(args.out.join(format!("{name}.gif"))),
                ..PictureArgs::default()
            };
            let t0 = Instant::now();
            let (report, _) = drive(default_scenario(map.clone(), kind, Params::default()), &pics, false)?;
            Ok((report, t0.elapsed().as_secs_f64() * 1000.0))
        })
        .collect();
    let mut rows = Vec::new();
    for (kind, result) in algorithms.iter().zip(results) {
        let (report, ms) = result?;
        println!("{}", report_line("default.png", &report));
        let straight = Some(report.straight_distance);
        rows.push(Row::from_report("default", "default.png", straight, &report, ms));
        println!(
            "  pictures: {0}/{1}.svg {0}/{1}.png {0}/{1}.gif",
            args.out.display(),
            kind.name()
        );
    }
    println!("path ratio = path length / straight distance S-T (280); wall time includes the pictures");
    let names: Vec<&str> = algorithms.iter().map(|k| k.name()).collect();
    print!("{}", summary(&rows, &names));
    Ok(())
}
