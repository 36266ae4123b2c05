//! Helpers shared by the subcommands: loading maps and parameters, parsing
//! coordinates, writing files — each failure as one line naming the file.

use std::path::Path;

use anyhow::{Context, Result, anyhow, bail};
use bug_core::number::MAX_LENGTH;
use bug_core::params::{ParamError, Preset, param_spec};
use bug_core::prelude::*;
use serde::Deserialize as _;

/// Loads a map file by extension (see `bug_core::io::load_map_file`).
pub fn load_map(path: &Path) -> Result<OccupancyGrid> {
    bug_core::io::load_map_file(path).map_err(|e| anyhow!("{e}"))
}

/// `--scale`: world units per map cell.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Scale {
    /// One cell holds the car in any heading: ⌈√(length² + width²)⌉ (39 for
    /// the patent's 30 × 24), so every passable cell is a valid start.
    Auto,
    /// The file's own cell size: 1 for images and `.map`, the resolution for
    /// ROS maps.
    Native,
    /// This many world units per cell.
    Factor(f64),
}

impl core::str::FromStr for Scale {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "auto" => Ok(Scale::Auto),
            "native" => Ok(Scale::Native),
            _ => match s.parse::<f64>() {
                Ok(v) if v > 0.0 && v <= MAX_LENGTH => Ok(Scale::Factor(v)),
                _ => Err(format!("'{s}' is not auto, native or a number in (0, 1e6]")),
            },
        }
    }
}

impl Scale {
    /// The default for a file: `auto` for Moving AI `.map` grids (a few
    /// cells across their corridors), `native` for everything else.
    pub fn default_for(path: &Path) -> Scale {
        let ext = path.extension().map(|e| e.to_string_lossy().to_ascii_lowercase());
        if ext.as_deref() == Some("map") {
            Scale::Auto
        } else {
            Scale::Native
        }
    }

    /// The cell size this scale gives a map of native cell size `native`.
    pub fn cell_size(self, native: f64, params: &Params) -> f64 {
        match self {
            Scale::Auto => params.car_length.hypot(params.car_width).ceil(),
            Scale::Native => native,
            Scale::Factor(v) => v,
        }
    }
}

/// Rebuilds `map` with cells of side `cell_size`; the origin scales with it,
/// so cell (col, row) keeps its place relative to the origin.
pub fn rescale(map: OccupancyGrid, cell_size: f64) -> Result<OccupancyGrid> {
    if cell_size == map.cell_size() {
        return Ok(map);
    }
    let origin = map.origin() * (cell_size / map.cell_size());
    OccupancyGrid::from_cells(map.width(), map.height(), cell_size, origin, map.cells().to_vec())
        .map_err(|e| anyhow!("--scale: {e}"))
}

/// Loads a map and applies `--scale` (or the file's default); returns the
/// map and the cell size used.
pub fn load_map_scaled(path: &Path, scale: Option<Scale>, params: &Params) -> Result<OccupancyGrid> {
    let map = load_map(path)?;
    let size = scale
        .unwrap_or_else(|| Scale::default_for(path))
        .cell_size(map.cell_size(), params);
    rescale(map, size)
}

/// The file name of a path, for tables.
pub fn file_name(path: &Path) -> String {
    path.file_name()
        .map_or_else(|| path.display().to_string(), |n| n.to_string_lossy().into_owned())
}

/// Parameters: the patent defaults, then `--preset NAME`, then `--params
/// FILE.toml`, then each `--set KEY=VALUE` in order; validated at the end.
pub fn load_params(preset: Option<&str>, file: Option<&Path>, sets: &[String]) -> Result<Params> {
    let preset: Preset = match preset {
        Some(name) => name.parse().map_err(|e| anyhow!("--preset {name}: {e}"))?,
        None => Preset::Default,
    };
    let mut params = match file {
        Some(path) => {
            let text = std::fs::read_to_string(path).with_context(|| format!("{}", path.display()))?;
            let table: toml::Table =
                toml::from_str(&text).map_err(|e| anyhow!("{}: {}", path.display(), one_line(&e.to_string())))?;
            // serde's unknown-field message lists all 28 keys; name the
            // nearest one instead.
            if let Some(key) = table.keys().find(|k| param_spec(k).is_none()) {
                bail!("{}: {}", path.display(), ParamError::UnknownName(key.clone()));
            }
            // The file's keys on top of the preset's parameters.
            let mut merged = toml::Table::try_from(preset.params()).context("the preset's parameters")?;
            merged.extend(table);
            Params::deserialize(merged).map_err(|e| anyhow!("{}: {}", path.display(), one_line(&e.to_string())))?
        }
        None => preset.params(),
    };
    for s in sets {
        let (k, v) = s
            .split_once('=')
            .ok_or_else(|| anyhow!("--set {s}: expected KEY=VALUE"))?;
        params.set(k.trim(), v).map_err(|e| anyhow!("--set {s}: {e}"))?;
    }
    params.validate().map_err(|e| anyhow!("invalid parameter: {e}"))?;
    Ok(params)
}

/// Squeezes a multi-line library message into one line.
pub fn one_line(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// Parses `X,Y`.
pub fn parse_point(flag: &str, s: &str) -> Result<Point> {
    let v = parse_numbers(flag, s, 2)?;
    Ok(Point::new(v[0], v[1]))
}

/// Parses `X,Y,THETA_DEG`.
pub fn parse_pose(flag: &str, s: &str) -> Result<Pose> {
    let v = parse_numbers(flag, s, 3)?;
    Ok(Pose::new(v[0], v[1], v[2].to_radians()))
}

fn parse_numbers(flag: &str, s: &str, n: usize) -> Result<Vec<f64>> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    if parts.len() != n {
        bail!("{flag} {s}: expected {n} comma-separated numbers");
    }
    parts
        .iter()
        .map(|p| {
            let v: f64 = p.parse().map_err(|_| anyhow!("{flag} {s}: '{p}' is not a number"))?;
            if v.is_finite() {
                Ok(v)
            } else {
                Err(anyhow!("{flag} {s}: '{p}' is not a finite number"))
            }
        })
        .collect()
}

/// Parses an algorithm name (bug-core's `FromStr`, whose message lists the
/// known names) into the CLI's error type.
pub fn parse_algorithm(name: &str) -> Result<AlgorithmKind> {
    Ok(name.parse::<AlgorithmKind>()?)
}

/// Writes a text file whole or not at all, naming it on failure.
pub fn write_text(path: &Path, text: &str) -> Result<()> {
    crate::output::write_atomic(path, text.as_bytes())
}

/// The one-line summary of one run's report, as `run` and `demo` print it.
pub fn report_line(map_name: &str, r: &Report) -> String {
    format!(
        "{} on {}: {} after {} steps, path {:.2} (straight {:.2}), {} hit(s), {} leave(s), min clearance {:.2}",
        r.algorithm,
        map_name,
        r.outcome.name(),
        r.steps,
        r.path_length,
        r.straight_distance,
        r.hits.len(),
        r.leaves.len(),
        r.min_clearance
    )
}
