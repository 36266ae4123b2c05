//! `bugsim map …`: map tools. `convert` between image, Moving AI `.map` and
//! ROS map_server `.yaml`; `info` prints size, free share and the connected
//! free regions.

use std::path::PathBuf;

use anyhow::{Result, anyhow};
use bug_core::io::{MapCells, load_map_cells};
use bug_core::prelude::*;
use clap::{Args, Subcommand};

use crate::common::{Scale, load_map, rescale};

/// The `map` subcommands.
#[derive(Debug, Subcommand)]
pub enum MapCommand {
    /// Convert a map between formats, chosen by extension (.png/.bmp/.jpg/.pgm, .map, .yaml).
    Convert(ConvertArgs),
    /// Print a map's size, free share and connected free regions.
    Info(InfoArgs),
    /// Build a map from laser scans at known poses (CARMEN, JSON or CSV log).
    FromScans(crate::scans::FromScansArgs),
}

/// Arguments of `map convert`.
#[derive(Debug, Args)]
pub struct ConvertArgs {
    /// Input map.
    pub input: PathBuf,
    /// Output map (a .yaml also writes a .pgm beside it).
    pub output: PathBuf,
    /// Cell size of the output in world units (ROS: the resolution); default: the input's.
    #[arg(long)]
    pub scale: Option<Scale>,
}

/// Arguments of `map info`.
#[derive(Debug, Args)]
pub struct InfoArgs {
    /// The map.
    pub file: PathBuf,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}

/// Runs a `map` subcommand.
pub fn execute(cmd: &MapCommand) -> Result<()> {
    match cmd {
        MapCommand::Convert(a) => convert(a),
        MapCommand::Info(a) => info(a),
        MapCommand::FromScans(a) => crate::scans::execute(a),
    }
}

fn convert(a: &ConvertArgs) -> Result<()> {
    let map = load_map(&a.input)?;
    let size = a
        .scale
        .unwrap_or(Scale::Native)
        .cell_size(map.cell_size(), &Params::default());
    let map = rescale(map, size)?;
    bug_core::io::save_map_file(&map, &a.output).map_err(|e| anyhow!("{e}"))?;
    println!(
        "{} -> {}: {} x {} cells, cell size {}",
        a.input.display(),
        a.output.display(),
        map.width(),
        map.height(),
        map.cell_size()
    );
    Ok(())
}

/// Sizes of the 4-connected free regions, largest first. (Moving AI's
/// 8-connected moves without corner cutting connect exactly these.)
pub fn free_regions(map: &MapCells) -> Vec<usize> {
    let (w, h) = (map.width as usize, map.height as usize);
    let cells = &map.cells;
    let mut seen = vec![false; cells.len()];
    let mut sizes = Vec::new();
    let mut stack = Vec::new();
    for start in 0..cells.len() {
        if cells[start] || seen[start] {
            continue;
        }
        seen[start] = true;
        stack.push(start);
        let mut size = 0;
        while let Some(i) = stack.pop() {
            size += 1;
            let (c, r) = (i % w, i / w);
            let neighbours = [
                (c > 0).then(|| i - 1),
                (c + 1 < w).then(|| i + 1),
                (r > 0).then(|| i - w),
                (r + 1 < h).then(|| i + w),
            ];
            for n in neighbours.into_iter().flatten() {
                if !cells[n] && !seen[n] {
                    seen[n] = true;
                    stack.push(n);
                }
            }
        }
        sizes.push(size);
    }
    sizes.sort_unstable_by(|a, b| b.cmp(a));
    sizes
}

fn info(a: &InfoArgs) -> Result<()> {
    // The cells alone: a summary needs no distance field.
    let map = load_map_cells(&a.file).map_err(|e| anyhow!("{e}"))?;
    let regions = free_regions(&map);
    let free: usize = regions.iter().sum();
    let largest = regions.first().copied().unwrap_or(0);
    let largest_share = if free == 0 { 0.0 } else { largest as f64 / free as f64 };
    if a.json {
        let o = map.origin;
        let v = serde_json::json!({
            "file": a.file.display().to_string(),
            "width": map.width,
            "height": map.height,
            "cell_size": map.cell_size,
            "origin": [o.x, o.y],
            "free_share": map.free_share(),
            "free_cells": free,
            "regions": regions.len(),
            "largest_region_cells": largest,
        });
        println!("{v}");
        return Ok(());
    }
    println!("{}", a.file.display());
    println!("  size         {} x {} cells", map.width, map.height);
    println!(
        "  cell size    {} (world {} x {}, origin ({}, {}))",
        map.cell_size,
        map.world_width(),
        map.world_height(),
        map.origin.x,
        map.origin.y
    );
    println!("  free share   {:.2} % ({free} cells)", 100.0 * map.free_share());
    println!(
        "  free regions {} (4-connected; largest {largest} cells, {:.2} % of the free space)",
        regions.len(),
        100.0 * largest_share
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn regions_are_four_connected() {
        let map = OccupancyGrid::from_text(&[
            "..#...", //
            "..#.#.", //
            "###.#.", //
            "...#..", //
        ])
        .expect("map");
        // Right: (3..6, 0), (3, 1), (5, 1), (3, 2), (5, 2), (4..6, 3) = 9,
        // (3, 2) joining through (3, 1); top left 4; bottom left 3. The
        // diagonal touch of (2, 3) and (3, 2) is no connection.
        assert_eq!(free_regions(&MapCells::from(&map)), vec![9, 4, 3]);
    }
}
