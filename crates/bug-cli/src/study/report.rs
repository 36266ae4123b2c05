//! `study.md`: the study as Markdown a paper can quote — the command and
//! date, one table row per algorithm, success per map family, the figures.

use core::fmt::Write as _;

use super::figures::WHISKER_NOTE;
use super::tally::Tally;

/// File names of the study's outputs, relative to `--out`.
pub mod names {
    /// The Markdown report.
    pub const REPORT: &str = "study.md";
    /// Grouped bars of success per family.
    pub const SUCCESS_FIGURE: &str = "success_by_family.svg";
    /// Box plots of path / optimal_body.
    pub const RATIO_FIGURE: &str = "path_ratio.svg";
    /// The batch's rows.
    pub const ROWS: &str = "runs.csv";
}

/// The header of the per-algorithm table, in column order.
pub const ALGORITHM_COLUMNS: [&str; 10] = [
    "algorithm",
    "runs",
    "reachable",
    "success % (reachable)",
    "false_unreachable",
    "stuck",
    "path/optimal_body median",
    "path/optimal_body p90",
    "median steps (goal)",
    "wall s (sum)",
];

/// What the report says about how it was made.
#[derive(Debug, Clone)]
pub struct Provenance {
    /// The command line, as typed.
    pub command: String,
    /// When it started, `YYYY-MM-DD HH:MM UTC`.
    pub date: String,
    /// `N runs of M scenarios in T s on J thread(s)`.
    pub runs_line: String,
    /// The maps and their world units per cell.
    pub scales: String,
}

/// `v` with `digits` decimals, or "—" when there is none.
pub fn cell(v: Option<f64>, digits: usize) -> String {
    v.map_or_else(|| String::from("—"), |v| format!("{v:.digits$}"))
}

/// One Markdown table row.
fn table_row(out: &mut String, cells: &[String]) {
    let _ = writeln!(out, "| {} |", cells.join(" | "));
}

/// A Markdown table header: names, then the alignment row (first column
/// left, the others right).
fn table_header(out: &mut String, names: &[String]) {
    table_row(out, names);
    let align: Vec<String> = (0..names.len())
        .map(|i| String::from(if i == 0 { "---" } else { "---:" }))
        .collect();
    table_row(out, &align);
}

/// The report: `per_algorithm[a]` is algorithm a's tally over every run,
/// `per_family[f][a]` its tally on family f.
pub fn study_markdown(
    how: &Provenance,
    algorithms: &[&str],
    per_algorithm: &[Tally],
    families: &[&str],
    per_family: &[Vec<Tally>],
    reachable_per_family: &[usize],
) -> String {
    let mut out = String::from("# Bug-family comparison study\n\n");
    let _ = writeln!(out, "Command: `{}`\n", how.command);
    let _ = writeln!(
        out,
        "Date: {}; {}; world units per cell: {}.\n",
        how.date, how.runs_line, how.scales
    );
    out.push_str("## Per algorithm\n\n");
    let names: Vec<String> = ALGORITHM_COLUMNS.iter().map(|s| s.to_string()).collect();
    table_header(&mut out, &names);
    for (a, t) in algorithms.iter().zip(per_algorithm) {
        table_row(
            &mut out,
            &[
                a.to_string(),
                t.runs.to_string(),
                t.reachable.to_string(),
                cell(t.success_percent(), 1),
                t.false_unreachable.to_string(),
                t.stuck.to_string(),
                cell(t.ratio_quantile(0.5), 3),
                cell(t.ratio_quantile(0.9), 3),
                cell(t.median_goal_steps(), 0),
                format!("{:.2}", t.wall_s),
            ],
        );
    }
    out.push_str(
        "\n*reachable*: runs whose goal this car can reach by `bug_core::reach` (`reachable = yes`). \
*success %*: goal runs among the reachable ones. *false_unreachable*: runs that ended \
`unreachable` although `reachable = yes`. *path/optimal_body*: path length over the car's own \
shortest path (reach's), over the runs that reached the goal; median and 90th percentile \
interpolate linearly between order statistics (NumPy's default), so on few runs they can differ \
from `bugsim batch`'s nearest-rank summary. *median steps*: over the goal runs. *wall s*: the \
runs' wall times added up (the reachability check not included). —: no run to take it over.\n\n",
    );
    out.push_str("## Per map family: success % over reachable runs\n\n");
    let mut names = vec![String::from("family"), String::from("reachable scenarios")];
    names.extend(algorithms.iter().map(|a| a.to_string()));
    table_header(&mut out, &names);
    for ((family, tallies), reachable) in families.iter().zip(per_family).zip(reachable_per_family) {
        let mut cells = vec![family.to_string(), reachable.to_string()];
        cells.extend(tallies.iter().map(|t| cell(t.success_percent(), 1)));
        table_row(&mut out, &cells);
    }
    let _ = write!(
        out,
        "\nFamily: the map a scenario runs on (one per `.scen` file).\n\n## Figures\n\n\
![Success % over reachable runs per map family and algorithm]({success})\n\n\
*Figure 1* ([{success}]({success})). Success % over the reachable runs, per map family and \
algorithm; — marks a family with no reachable run.\n\n\
![Path length over optimal_body per algorithm]({ratio})\n\n\
*Figure 2* ([{ratio}]({ratio})). path / optimal_body over the runs that reached the goal, per \
algorithm: {WHISKER_NOTE}. The dashed line is 1, the car's own shortest path.\n\n\
Every run: [{rows}]({rows}) (the columns of `bugsim batch --csv`).\n",
        success = names::SUCCESS_FIGURE,
        ratio = names::RATIO_FIGURE,
        rows = names::ROWS,
    );
    out
}

/// Days since 1970-01-01 as (year, month, day) of the proleptic Gregorian
/// calendar (Howard Hinnant's `civil_from_days`).
fn civil_from_days(days: i64) -> (i64, u32, u32) {
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = (doy - (153 * mp + 2) / 5 + 1) as u32;
    let month = if mp < 10 { mp + 3 } else { mp - 9 } as u32;
    let year = yoe + era * 400 + i64::from(month <= 2);
    (year, month, day)
}

/// `seconds` since the Unix epoch as `YYYY-MM-DD HH:MM UTC`.
pub fn utc_minute(seconds: u64) -> String {
    let secs = seconds as i64;
    let (y, m, d) = civil_from_days(secs.div_euclid(86_400));
    let in_day = secs.rem_euclid(86_400);
    format!(
        "{y:04}-{m:02}-{d:02} {:02}:{:02} UTC",
        in_day / 3600,
        in_day % 3600 / 60
    )
}

/// The command line as typed, each argument with spaces or quotes in
/// single quotes, the program as `bugsim`.
pub fn command_line(args: impl IntoIterator<Item = String>) -> String {
    let mut words = vec![String::from("bugsim")];
    for a in args {
        if a.is_empty() || a.contains(|c: char| c.is_whitespace() || "'\"`$|&;<>()*?".contains(c)) {
            words.push(format!("'{}'", a.replace('\'', "'\\''")));
        } else {
            words.push(a);
        }
    }
    words.join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dates_count_from_the_epoch_through_leap_years() {
        assert_eq!(utc_minute(0), "1970-01-01 00:00 UTC");
        // 2000-01-01 is day 10957; + 31 (January) + 29 (leap February) =
        // day 11017, 2000-03-01; + 3 h 25 min.
        assert_eq!(utc_minute(11_017 * 86_400 + 3 * 3600 + 25 * 60), "2000-03-01 03:25 UTC");
    }

    #[test]
    fn empty_groups_print_a_dash_never_nan() {
        assert_eq!(cell(None, 1), "—");
        assert_eq!(cell(Some(2.0 / 3.0 * 100.0), 1), "66.7");
        let how = Provenance {
            command: command_line(["study".to_string(), "a b.scen".to_string()]),
            date: utc_minute(0),
            runs_line: String::from("0 runs"),
            scales: String::new(),
        };
        assert_eq!(how.command, "bugsim study 'a b.scen'");
        let md = study_markdown(
            &how,
            &["bug2"],
            &[Tally::default()],
            &["m.map"],
            &[vec![Tally::default()]],
            &[0],
        );
        assert!(md.contains("| bug2 | 0 | 0 | — | 0 | 0 | — | — | — | 0.00 |"), "{md}");
        assert!(!md.contains("NaN"));
    }
}
