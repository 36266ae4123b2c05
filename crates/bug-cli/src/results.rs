//! Batch results: one [`Row`] per run, written as CSV or JSON lines with the
//! columns `id,map,algorithm,outcome,steps,path_length,optimal,path_ratio,
//! hits,leaves,min_clearance,wall_ms,reachable,optimal_body` (empty / null
//! where unknown; the last two were appended so readers of the first twelve
//! keep working), and the summary table per algorithm (and per map).

use core::fmt::Write as _;

use bug_core::prelude::*;
use bug_core::reach::{ReachReport, Reachable};
use serde::Serialize;

/// The column names, in order.
pub const COLUMNS: &str = "id,map,algorithm,outcome,steps,path_length,optimal,path_ratio,hits,leaves,min_clearance,wall_ms,reachable,optimal_body";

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
    /// path_length / optimal (or / optimal_body when the scenario gives no
    /// optimum), for runs that reached the goal.
    pub path_ratio: Option<f64>,
    /// Hit points.
    pub hits: Option<usize>,
    /// Leave points.
    pub leaves: Option<usize>,
    /// Smallest body–obstacle distance over the run.
    pub min_clearance: Option<f64>,
    /// Wall-clock time of the run, milliseconds (the reachability check
    /// not included).
    pub wall_ms: f64,
    /// Whether this car can reach the goal (`yes`, `no`, `unsure`; see
    /// [`bug_core::reach`]); unknown when the check itself failed.
    pub reachable: Option<&'static str>,
    /// The car's own shortest path from the reachability check, world units
    /// (the circumscribed disk's when `yes`, the inscribed one's when
    /// `unsure`); unknown when `no`.
    pub optimal_body: Option<f64>,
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
            reachable: None,
            optimal_body: None,
            message: None,
        }
    }

    /// This row with the scenario's reachability filled in; a run that
    /// reached the goal on a scenario without an optimum gets its path ratio
    /// against `optimal_body`.
    pub fn with_reach(mut self, reach: Option<&ReachReport>) -> Self {
        self.reachable = reach.map(|r| r.verdict.name());
        self.optimal_body = reach.and_then(|r| r.shortest);
        if self.optimal.is_none()
            && self.outcome == Outcome::Goal.name()
            && let (Some(len), Some(body)) = (self.path_length, self.optimal_body.filter(|b| *b > 0.0))
        {
            self.path_ratio = Some(len / body);
        }
        self
    }

    /// Whether the run ended `unreachable` although the car can reach the goal.
    pub fn false_unreachable(&self) -> bool {
        self.outcome == Outcome::Unreachable.name() && self.reachable == Some(Reachable::Yes.name())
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
            reachable: None,
            optimal_body: None,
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
            opt(self.reachable),
            opt(self.optimal_body),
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

/// The rows as CSV: the [`COLUMNS`] header, then one line per row.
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

/// The summary table's columns: name and width, in order.
const SUMMARY_COLUMNS: [(&str, usize); 14] = [
    ("runs", 6),
    ("success%", 8),
    ("reachable", 9),
    ("goal", 5),
    ("success%_reachable", 18),
    ("collision", 9),
    ("stuck", 6),
    ("unreachable", 11),
    ("false_unreachable", 17),
    ("step_limit", 10),
    ("error", 6),
    ("ratio_md", 8),
    ("ratio_90", 8),
    ("wall_ms_md", 10),
];

/// Width of the summary table's label column.
const LABEL_WIDTH: usize = 34;

/// Appends one line of the table: `label`, then `cells` right-aligned in
/// the widths of [`SUMMARY_COLUMNS`].
fn table_line(out: &mut String, label: &str, cells: &[String]) {
    let _ = write!(out, "{label:<LABEL_WIDTH$}");
    for (cell, (_, width)) in cells.iter().zip(SUMMARY_COLUMNS) {
        let _ = write!(out, " {cell:>width$}");
    }
    out.push('\n');
}

/// `100 × part / whole` with one decimal, `-` when `whole` is 0.
fn percent(part: usize, whole: usize) -> String {
    if whole == 0 {
        String::from("-")
    } else {
        format!("{:.1}", 100.0 * part as f64 / whole as f64)
    }
}

/// One row of the summary table: the runs `rows` aggregated under `label`.
fn summary_row(out: &mut String, label: &str, rows: &[&Row]) {
    let count = |o: &str| rows.iter().filter(|r| r.outcome == o).count();
    let runs = rows.len();
    let goal = count("goal");
    let reachable: Vec<&&Row> = rows
        .iter()
        .filter(|r| r.reachable == Some(Reachable::Yes.name()))
        .collect();
    let reachable_goal = reachable.iter().filter(|r| r.outcome == "goal").count();
    let mut ratios: Vec<f64> = rows.iter().filter_map(|r| r.path_ratio).collect();
    let mut walls: Vec<f64> = rows.iter().map(|r| r.wall_ms).collect();
    let cells = [
        runs.to_string(),
        percent(goal, runs),
        reachable.len().to_string(),
        goal.to_string(),
        percent(reachable_goal, reachable.len()),
        count("collision").to_string(),
        count("stuck").to_string(),
        count("unreachable").to_string(),
        rows.iter().filter(|r| r.false_unreachable()).count().to_string(),
        count("step_limit").to_string(),
        count("error").to_string(),
        fmt_opt(percentile(&mut ratios, 0.5), 3),
        fmt_opt(percentile(&mut ratios, 0.9), 3),
        fmt_opt(percentile(&mut walls, 0.5), 2),
    ];
    table_line(out, label, &cells);
}

/// What the summary's less obvious columns count, printed under the table.
pub const SUMMARY_LEGEND: &str = "success% = goal / runs; reachable = runs whose goal this car can \
reach (reachable = yes); success%_reachable = goal / reachable, over those runs only; \
false_unreachable = runs that ended unreachable although reachable = yes\n";

/// The summary table: one line per algorithm (in `algorithms` order), then
/// one per map and algorithm when there are several maps, then
/// [`SUMMARY_LEGEND`]. Path ratios are over the runs that reached the goal.
pub fn summary(rows: &[Row], algorithms: &[&str]) -> String {
    let mut out = String::new();
    let names: Vec<String> = SUMMARY_COLUMNS.iter().map(|(name, _)| name.to_string()).collect();
    table_line(&mut out, "algorithm", &names);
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
    out.push_str(SUMMARY_LEGEND);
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
        assert_eq!(r.csv(), "\"a,b\",m.map,arc-bug,error,,,,,,,,1.235,,");
        assert_eq!(r.csv().split(',').count(), COLUMNS.split(',').count() + 1);
    }
}
