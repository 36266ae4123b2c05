//! The TOML scenario list of `bugsim batch --scenarios`: `[[scenario]]`
//! tables with a map, a start and a goal or walk, checked as strictly as
//! `bugsim run` checks its flags.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, anyhow, bail};
use bug_core::number::Short;
use bug_core::params::Range;
use bug_core::prelude::*;

use super::PlanArgs;
use crate::common::{Scale, file_name};
use crate::scenario::{MapCache, Problem};

/// A scenario of a TOML list.
#[derive(Debug, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct TomlScenario {
    id: Option<String>,
    map: PathBuf,
    start: [f64; 3],
    goal: Option<[f64; 2]>,
    walk: Option<f64>,
    optimal: Option<f64>,
    scale: Option<String>,
}

/// A TOML scenario list: `[[scenario]]` tables.
#[derive(Debug, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct TomlFile {
    #[serde(default)]
    scenario: Vec<TomlScenario>,
}

pub(super) fn toml_problems(
    path: &Path,
    args: &PlanArgs,
    params: &Params,
    cache: &mut MapCache,
) -> Result<Vec<Problem>> {
    let text = std::fs::read_to_string(path).with_context(|| path.display().to_string())?;
    let file: TomlFile = toml::from_str(&text)
        .map_err(|e| anyhow!("{}: {}", path.display(), crate::common::one_line(&e.to_string())))?;
    let dir = path.parent().unwrap_or_else(|| Path::new(""));
    let mut out = Vec::new();
    for (i, s) in file.scenario.iter().enumerate() {
        let id = s.id.clone().unwrap_or_else(|| format!("{}#{i}", file_name(path)));
        let scale = match &s.scale {
            Some(t) => Some(
                t.parse::<Scale>()
                    .map_err(|e| anyhow!("{}: scenario {id}: scale {e}", path.display()))?,
            ),
            None => args.scale,
        };
        let map_path = dir.join(&s.map);
        let map = cache
            .get(&map_path, scale, params)
            .with_context(|| format!("{}: scenario {id}: map", path.display()))?;
        let start = Pose::new(s.start[0], s.start[1], s.start[2].to_radians());
        let goal = match (s.goal, s.walk) {
            (Some([x, y]), None) => Point::new(x, y),
            (None, Some(w)) => {
                // As strict as `run --walk`: the walk is a walk_distance.
                Range::Positive
                    .check("walk", w)
                    .map_err(|e| anyhow!("{}: scenario {id}: {e}", path.display()))?;
                start.position() + start.forward() * w
            }
            _ => bail!("{}: scenario {id}: give exactly one of goal and walk", path.display()),
        };
        if let Some(o) = s.optimal
            && !(o.is_finite() && o >= 0.0)
        {
            bail!(
                "{}: scenario {id}: optimal = {} must be a non-negative number",
                path.display(),
                Short(o)
            );
        }
        out.push(Problem {
            id,
            map,
            map_name: file_name(&map_path),
            start,
            goal,
            optimal: s.optimal,
        });
    }
    Ok(out)
}
