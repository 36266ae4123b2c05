//! Helpers shared by the subcommands: loading maps and parameters, parsing
//! coordinates, writing files — each failure as one line naming the file.

use std::path::Path;

use anyhow::{Context, Result, anyhow, bail};
use bug_core::prelude::*;

/// Loads a map file by extension (see `bug_core::io::load_map_file`).
pub fn load_map(path: &Path) -> Result<OccupancyGrid> {
    bug_core::io::load_map_file(path).map_err(|e| anyhow!("{e}"))
}

/// Parameters: the patent defaults, then `--params FILE.toml`, then each
/// `--set KEY=VALUE` in order; validated at the end.
pub fn load_params(file: Option<&Path>, sets: &[String]) -> Result<Params> {
    let mut params = match file {
        Some(path) => {
            let text = std::fs::read_to_string(path).with_context(|| format!("{}", path.display()))?;
            toml::from_str::<Params>(&text).map_err(|e| anyhow!("{}: {}", path.display(), one_line(&e.to_string())))?
        }
        None => Params::default(),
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

/// Parses an algorithm name.
pub fn parse_algorithm(name: &str) -> Result<AlgorithmKind> {
    AlgorithmKind::from_name(name).ok_or_else(|| {
        let known: Vec<&str> = AlgorithmKind::ALL.iter().map(|k| k.name()).collect();
        anyhow!("unknown algorithm '{name}' (known: {})", known.join(", "))
    })
}

/// Writes a text file, naming it on failure.
pub fn write_text(path: &Path, text: &str) -> Result<()> {
    std::fs::write(path, text).with_context(|| format!("writing {}", path.display()))
}

/// One-line summary of a report.
pub fn summary_line(map_name: &str, r: &Report) -> String {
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
