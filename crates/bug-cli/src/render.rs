//! `bugsim render`: a run exactly as `bugsim run`, with at least one picture.

use anyhow::{Result, bail};
use clap::Args;

use crate::run::RunArgs;

/// Arguments of `bugsim render`: a run (as `bugsim run`) and its pictures.
#[derive(Debug, Args)]
pub struct RenderArgs {
    #[command(flatten)]
    run: RunArgs,
}

/// Runs `bugsim render`.
pub fn execute(args: &RenderArgs) -> Result<()> {
    if !args.run.pictures.any() {
        bail!("render: give at least one of --svg, --png, --gif");
    }
    crate::run::execute(&args.run)
}
