//! `bugsim study`: the report's numbers recomputed from its own runs.csv,
//! the figures counted bar by bar and box by box, and bad input refused
//! before any run.

use alloc::collections::BTreeSet;
use std::path::Path;

use crate::common::*;

/// Two Moving AI maps: den312d has reachable problems among its first ten
/// samples (and arc Bug fails some), arena none at scale auto (reach reads
/// `unsure` there), so its family cells are "—".
const SCEN: [&str; 2] = ["arena.map.scen", "den312d.map.scen"];
const ALGORITHMS: [&str; 2] = ["polyline-bug", "arc-bug"];

/// runs.csv's columns this test reads.
const MAP: usize = 1;
const ALGORITHM: usize = 2;
const OUTCOME: usize = 3;
const PATH: usize = 5;
const REACHABLE: usize = 12;
const OPTIMAL_BODY: usize = 13;

/// The rows of a CSV without quoted fields (Moving AI ids have no commas).
fn csv_rows(text: &str) -> Vec<Vec<String>> {
    assert!(!text.contains('"'), "no quoted field expected");
    text.lines()
        .skip(1)
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect()
}

/// The body rows of the Markdown table under `heading`, cells trimmed.
fn table_under(md: &str, heading: &str) -> Vec<Vec<String>> {
    md.lines()
        .skip_while(|l| *l != heading)
        .skip(1)
        .skip_while(|l| !l.starts_with('|'))
        .take_while(|l| l.starts_with('|'))
        .skip(2)
        .map(|l| l.trim_matches('|').split('|').map(|c| c.trim().to_string()).collect())
        .collect()
}

/// Success % over the reachable rows, as the report prints it.
fn success_cell(rows: &[&Vec<String>]) -> String {
    let yes: Vec<_> = rows.iter().filter(|r| r[REACHABLE] == "yes").collect();
    let goal = yes.iter().filter(|r| r[OUTCOME] == "goal").count();
    if yes.is_empty() {
        String::from("—")
    } else {
        format!("{:.1}", 100.0 * goal as f64 / yes.len() as f64)
    }
}

#[test]
fn study_report_agrees_with_its_own_rows_and_draws_a_bar_per_group() {
    let Some(data) = shared_data("study_report_agrees_with_its_own_rows_and_draws_a_bar_per_group") else {
        return;
    };
    let t = tempfile::tempdir().expect("tempdir");
    let dir = data.join("movingai/scen");
    let mut cmd = bugsim();
    cmd.current_dir(t.path()).arg("study");
    for s in SCEN {
        cmd.arg("--scen").arg(dir.join(s));
    }
    cmd.args([
        "--algo",
        &ALGORITHMS.join(","),
        "--limit",
        "10",
        "--jobs",
        "2",
        "--out",
        "out",
    ]);
    let printed = assert_ok(&cmd.output().expect("bugsim starts"));
    assert!(printed.contains("40 runs"), "{printed}");
    let out = t.path().join("out");
    let read = |name: &str| std::fs::read_to_string(out.join(name)).unwrap_or_else(|e| panic!("{name}: {e}"));
    let (md, csv) = (read("study.md"), read("runs.csv"));
    let (bars, boxes) = (read("success_by_family.svg"), read("path_ratio.svg"));

    assert!(csv.starts_with(
        "id,map,algorithm,outcome,steps,path_length,optimal,path_ratio,hits,leaves,min_clearance,wall_ms,reachable,optimal_body\n"
    ));
    let rows = csv_rows(&csv);
    assert_eq!(rows.len(), 2 * 10 * ALGORITHMS.len());
    assert!(
        rows.iter().any(|r| r[REACHABLE] == "yes"),
        "some reachable run to count"
    );

    let table = table_under(&md, "## Per algorithm");
    assert_eq!(table.len(), ALGORITHMS.len(), "one row per algorithm: {table:?}");
    for (line, a) in table.iter().zip(ALGORITHMS) {
        let mine: Vec<&Vec<String>> = rows.iter().filter(|r| r[ALGORITHM] == a).collect();
        let false_unreachable = mine
            .iter()
            .filter(|r| r[OUTCOME] == "unreachable" && r[REACHABLE] == "yes")
            .count();
        let reachable = mine.iter().filter(|r| r[REACHABLE] == "yes").count();
        assert_eq!(line[0], a);
        assert_eq!(line[1], mine.len().to_string(), "runs of {a}");
        assert_eq!(line[2], reachable.to_string(), "reachable of {a}");
        assert_eq!(line[3], success_cell(&mine), "success % of {a}");
        assert_eq!(line[4], false_unreachable.to_string(), "false_unreachable of {a}");
    }

    let families: Vec<String> = rows
        .iter()
        .map(|r| r[MAP].clone())
        .collect::<BTreeSet<_>>()
        .into_iter()
        .collect();
    let by_family = table_under(&md, "## Per map family: success % over reachable runs");
    assert_eq!(by_family.len(), families.len(), "{by_family:?}");
    let mut expected_bars = 0;
    for line in &by_family {
        for (a, cell) in ALGORITHMS.iter().zip(&line[2..]) {
            let mine: Vec<&Vec<String>> = rows
                .iter()
                .filter(|r| r[MAP] == line[0] && r[ALGORITHM] == *a)
                .collect();
            assert_eq!(*cell, success_cell(&mine), "{} / {a}", line[0]);
            expected_bars += usize::from(cell != "—");
        }
    }
    assert!(by_family.iter().any(|l| l[2] == "—"), "arena has no reachable run");
    assert!(!md.contains("NaN") && !bars.contains("NaN") && !boxes.contains("NaN"));
    assert!(md.contains("(success_by_family.svg)") && md.contains("(path_ratio.svg)"));

    assert!(bars.starts_with("<svg") && bars.trim_end().ends_with("</svg>"));
    assert_eq!(bars.matches("<rect class=\"bar\"").count(), expected_bars);
    let with_goal = ALGORITHMS
        .iter()
        .filter(|a| {
            rows.iter().any(|r| {
                r[ALGORITHM] == **a
                    && r[OUTCOME] == "goal"
                    && !r[PATH].is_empty()
                    && r[OPTIMAL_BODY].parse::<f64>().is_ok_and(|b| b > 0.0)
            })
        })
        .count();
    assert!(boxes.starts_with("<svg") && boxes.trim_end().ends_with("</svg>"));
    assert_eq!(boxes.matches("<g class=\"box\">").count(), with_goal);
    assert_eq!(boxes.matches("<svg").count(), 1);
}

/// Asserts `bugsim study ARGS` in `dir` fails with one line naming `needle`
/// and leaves no `study/` folder (no run started).
fn refused(dir: &Path, args: &[&str], needle: &str) {
    assert_error(&run_in(dir, args), needle);
    assert!(!dir.join("study").exists(), "{args:?} made the default --out");
}

#[test]
fn study_refuses_bad_input_before_any_run() {
    let t = tempfile::tempdir().expect("tempdir");
    let scen = write(t.path(), "room.map.scen", "version 1\n");
    let scen = scen.to_str().expect("utf-8 path");
    refused(t.path(), &["study", "--algo", "bug2"], "study: give --scen FILE");
    refused(
        t.path(),
        &["study", "--scen", scen, "--algo", "bug2,nope"],
        "unknown algorithm 'nope'",
    );
    refused(t.path(), &["study", "--scen", scen, "--jobs", "0"], "--jobs 0");
    write(t.path(), "taken", "a file\n");
    refused(
        t.path(),
        &["study", "--scen", scen, "--out", "taken"],
        "--out taken: is a file",
    );
}
