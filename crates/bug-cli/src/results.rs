//! Batch results: one [`Row`] per run, written as CSV or JSON lines with the
//! columns `id,map,algorithm,outcome,steps,path_length,optimal,path_ratio,
//! hits,leaves,min_clearance,wall_ms` (empty / null where unknown), and the
//! summary table per algorithm (and per map).

use core::fmt::Write as _;

use bug_core::prelude::*;
use serde::Serialize;

/// The column names, in order.
pub const COLUMNS: &str =
    "id,map,algorithm,outcome,steps,path_length,optimal,path_ratio,hits,leaves,min_clearance,wall_ms";

/// One run of a batch.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Row {
    /// Scenario id (`arena.map.scen#17`, or the TOML id).
    pub id: String,
    /// Map file name.
    pub map: String,
    /// Algorithm name.
    pub algorithm: String,
    /// `goal`, `collision`, `step_limit`, `stuck`, `unreachable` or `error`.
    pub outcome: String,
    /// Cycles run.
    pub steps: Option<u64>,
    /// Path length, world units.
    pub path_length: Option<f64>,
    /// Optimal length, world units (Moving AI optimum × cell size), when known.
    pub optimal: Option<f64>,
    /// path_length / optimal, for runs that reached the goal.
    pub path_ratio: Option<f64>,
    /// Hit points.
    pub hits: Option<usize>,
    /// Leave points.
    pub leaves: Option<usize>,
    /// Smallest body–obstacle distance over the run.
    pub min_clearance: Option<f64>,
    /// Wall-clock time of the run, milliseconds.
    pub wall_ms: f64,
    /// Why the run is an `error` (printed, not a column).
    #[serde(skip)]
    pub message: Option<String>,
}

impl Row {
    /// The row of a finished run.
    pub fn from_report(id: &str, map: &str, optimal: Option<f64>, r: &Report, wall_ms: f64) -> Self {
        let ratio = match (r.outcome, optimal) {
            (Outcome::Goal, Some(o)) if o > 0.0 => Some(r.path_length / o),
            _ => None,
        };
        Self {
            id: id.to_string(),
            map: map.to_string(),
            algorithm: r.algorithm.clone(),
            outcome: r.outcome.name().to_string(),
            steps: Some(r.steps),
            path_length: Some(r.path_length),
            optimal,
            path_ratio: ratio,
            hits: Some(r.hits.len()),
            leaves: Some(r.leaves.len()),
            min_clearance: Some(r.min_clearance),
            wall_ms: round3(wall_ms),
            message: None,
        }
    }

    /// The row of a run that could not run.
    pub fn error(id: &str, map: &str, algorithm: &str, optimal: Option<f64>, message: String, wall_ms: f64) -> Self {
        Self {
            id: id.to_string(),
            map: map.to_string(),
            algorithm: algorithm.to_string(),
            outcome: String::from("error"),
            steps: None,
            path_length: None,
            optimal,
            path_ratio: None,
            hits: None,
            leaves: None,
            min_clearance: None,
            wall_ms: round3(wall_ms),
            message: Some(message),
        }
    }

    /// The row as one CSV line (no newline).
    pub fn csv(&self) -> String {
        fn opt<T: ToString>(v: Option<T>) -> String {
            v.map(|v| v.to_string()).unwrap_or_default()
        }
        [
            csv_field(&self.id),
            csv_field(&self.map),
            csv_field(&self.algorithm),
            self.outcome.clone(),
            opt(self.steps),
            opt(self.path_length),
            opt(self.optimal),
            opt(self.path_ratio),
            opt(self.hits),
            opt(self.leaves),
            opt(self.min_clearance),
            self.wall_ms.to_string(),
        ]
        .join(",")
    }
}

fn round3(v: f64) -> f64 {
    (v * 1000.0).round() / 1000.0
}

fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// The rows as a CSV file with a header.
pub fn to_csv(rows: &[Row]) -> String {
    let mut s = String::from(COLUMNS);
    s.push('\n');
    for r in rows {
        s.push_str(&r.csv());
        s.push('\n');
    }
    s
}

/// The rows as JSON lines.
pub fn to_jsonl(rows: &[Row]) -> serde_json::Result<String> {
    let mut s = String::new();
    for r in rows {
        s.push_str(&serde_json::to_string(r)?);
        s.push('\n');
    }
    Ok(s)
}

/// Nearest-rank percentile `q` in [0, 1] of `v` (sorted in place).
fn percentile(v: &mut [f64], q: f64) -> Option<f64> {
    if v.is_empty() {
        return None;
    }
    v.sort_by(f64::total_cmp);
    let rank = ((q * v.len() as f64).ceil() as usize).clamp(1, v.len());
    Some(v[rank - 1])
}

fn fmt_opt(v: Option<f64>, digits: usize) -> String {
    v.map_or_else(|| String::from("-"), |v| format!("{v:.digits$}"))
}

/// One row of the summary table: the runs `rows` aggregated under `label`.
fn summary_row(out: &mut String, label: &str, rows: &[&Row]) {
    let count = |o: &str| rows.iter().filter(|r| r.outcome == o).count();
    let runs = rows.len();
    let goal = count("goal");
    let mut ratios: Vec<f64> = rows.iter().filter_map(|r| r.path_ratio).collect();
    let mut walls: Vec<f64> = rows.iter().map(|r| r.wall_ms).collect();
    let success = if runs == 0 {
        0.0
    } else {
        100.0 * goal as f64 / runs as f64
    };
    let _ = writeln!(
        out,
        "{label:<34} {runs:>6} {success:>8.1} {:>9} {:>6} {:>11} {:>10} {:>6} {:>8} {:>8} {:>9}",
        count("collision"),
        count("stuck"),
        count("unreachable"),
        count("step_limit"),
        count("error"),
        fmt_opt(percentile(&mut ratios, 0.5), 3),
        fmt_opt(percentile(&mut ratios, 0.9), 3),
        fmt_opt(percentile(&mut walls, 0.5), 2),
    );
}

/// The summary table: one line per algorithm (in `algorithms` order), then
/// one per map and algorithm when there are several maps. Path ratios are
/// over the runs that reached the goal.
pub fn summary(rows: &[Row], algorithms: &[&str]) -> String {
    let mut out = format!(
        "{:<34} {:>6} {:>8} {:>9} {:>6} {:>11} {:>10} {:>6} {:>8} {:>8} {:>9}\n",
        "algorithm",
        "runs",
        "success%",
        "collision",
        "stuck",
        "unreachable",
        "step_limit",
        "error",
        "ratio_md",
        "ratio_90",
        "wall_ms_md"
    );
    for a in algorithms {
        let mine: Vec<&Row> = rows.iter().filter(|r| r.algorithm == *a).collect();
        summary_row(&mut out, a, &mine);
    }
    let mut maps: Vec<&str> = Vec::new();
    for r in rows {
        if !maps.contains(&r.map.as_str()) {
            maps.push(&r.map);
        }
    }
    if maps.len() > 1 {
        for m in &maps {
            for a in algorithms {
                let mine: Vec<&Row> = rows.iter().filter(|r| r.algorithm == *a && r.map == *m).collect();
                if !mine.is_empty() {
                    summary_row(&mut out, &format!("{m} / {a}"), &mine);
                }
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn percentile_is_nearest_rank() {
        let mut v = vec![5.0, 1.0, 4.0, 2.0, 3.0];
        assert_eq!(percentile(&mut v, 0.5), Some(3.0));
        assert_eq!(percentile(&mut v, 0.9), Some(5.0));
        assert_eq!(percentile(&mut [], 0.5), None);
    }

    #[test]
    fn csv_quotes_and_leaves_unknowns_empty() {
        let r = Row::error("a,b", "m.map", "arc-bug", None, String::from("x"), 1.23456);
        assert_eq!(r.csv(), "\"a,b\",m.map,arc-bug,error,,,,,,,,1.235");
        assert_eq!(r.csv().split(',').count(), COLUMNS.split(',').count() + 1);
    }
}
