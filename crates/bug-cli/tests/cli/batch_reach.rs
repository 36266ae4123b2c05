//! `bugsim batch` and `bugsim run` say whether the car can reach the goal:
//! the `reachable` and `optimal_body` columns, `path_ratio` against
//! `optimal_body` when the scenario has no optimum, the summary's
//! `success%_reachable` and `false_unreachable`, and `run`'s warning. The
//! expected answers come from the maps' geometry, worked out in the
//! comments, not from the reachability code.

use std::path::Path;

use crate::common::*;

/// 32 × 20 cells at 20 world units a cell (640 × 400): a wall across the
/// middle (x 320..340) with one doorway of five cells, y 140..240 (rows
/// count from the top). The 30 × 24 car's circumradius is 19.2; with the
/// √2-cell margin of the check its centre needs a clearance above 47.5 to
/// cell centres of obstacles, and the doorway's middle row (y 190) has 60
/// to the wall's ends at y 130 and 250: reachable = yes.
const DOORWAY_MAP: &str = "type octile
height 20
width 32
map
@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@
@...............@..............@
@...............@..............@
@...............@..............@
@...............@..............@
@...............@..............@
@...............@..............@
@...............@..............@
@..............................@
@..............................@
@..............................@
@..............................@
@..............................@
@...............@..............@
@...............@..............@
@...............@..............@
@...............@..............@
@...............@..............@
@...............@..............@
@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@
";

/// The same room with a closed box (cells 22..28 × 4..10) around T at
/// (510, 250): no disk gets in, reachable = no.
const BOXED_MAP: &str = "type octile
height 20
width 32
map
@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@
@..............................@
@..............................@
@..............................@
@.....................@@@@@@@..@
@.....................@.....@..@
@.....................@.....@..@
@.....................@.....@..@
@.....................@.....@..@
@.....................@.....@..@
@.....................@@@@@@@..@
@..............................@
@..............................@
@..............................@
@..............................@
@..............................@
@..............................@
@..............................@
@..............................@
@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@@
";

/// The doorway map with the doorway narrowed to two cells (rows 9 and 10,
/// y 180..220, 40 wide): their cells are 20 from the wall cells beside
/// them, more than the inscribed disk's 12 (half the car's width) and less
/// than the circumscribed disk's 47.5: reachable = unsure.
fn narrow_map() -> String {
    DOORWAY_MAP
        .lines()
        .enumerate()
        .map(|(i, l)| {
            // Text line 4 is row 0; rows 8, 11 and 12 get their wall cell back.
            if [12, 15, 16].contains(&i) {
                format!("{}@{}\n", &l[..16], &l[17..])
            } else {
                format!("{l}\n")
            }
        })
        .collect()
}

/// Writes `maps` (name, text) and a scenario list of `(id, map, start,
/// goal)` at scale 20, runs the batch with `extra` flags, and returns the
/// summary it printed and the CSV rows (cells split).
fn batch_on(
    dir: &Path,
    maps: &[(&str, &str)],
    list: &[(&str, &str, [f64; 3], [f64; 2])],
    extra: &[&str],
) -> (String, Vec<Vec<String>>) {
    for (name, text) in maps {
        write(dir, name, text);
    }
    let mut toml = String::new();
    for (id, map, s, g) in list {
        toml.push_str(&format!(
            "[[scenario]]\nid = {id:?}\nmap = {map:?}\nscale = \"20\"\nstart = [{}, {}, {}]\ngoal = [{}, {}]\n\n",
            s[0], s[1], s[2], g[0], g[1]
        ));
    }
    write(dir, "list.toml", &toml);
    let mut args = vec![
        "batch",
        "--scenarios",
        "list.toml",
        "--csv",
        "r.csv",
        "--jsonl",
        "r.jsonl",
    ];
    args.extend_from_slice(extra);
    let out = assert_ok(&run_in(dir, &args));
    let csv = std::fs::read_to_string(dir.join("r.csv")).expect("csv");
    let rows = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect();
    (out, rows)
}

/// The summary's cell in column `column` of the line labelled `label`.
fn summary_cell(out: &str, label: &str, column: &str) -> String {
    let header = out
        .lines()
        .find(|l| l.starts_with("algorithm "))
        .expect("summary header");
    let at = header
        .split_whitespace()
        .position(|c| c == column)
        .unwrap_or_else(|| panic!("no column {column} in {header}"));
    let line = out
        .lines()
        .find(|l| l.split_whitespace().next() == Some(label))
        .unwrap_or_else(|| panic!("no line {label} in {out}"));
    line.split_whitespace().nth(at).expect("cell").to_string()
}

/// Column indices of the CSV.
const OUTCOME: usize = 3;
const PATH: usize = 5;
const OPTIMAL: usize = 6;
const RATIO: usize = 7;
const REACHABLE: usize = 12;
const OPTIMAL_BODY: usize = 13;

#[test]
fn a_doorway_the_car_fits_through_is_reachable_and_its_detour_counts() {
    let t = tempfile::tempdir().expect("tempdir");
    let narrow = narrow_map();
    // S and T at cell centres, y 330, well above the doorway (y 140..240),
    // 60 from the top row's cell centres.
    let list = [
        ("door", "door.map", [110.0, 330.0, 0.0], [530.0, 330.0]),
        ("narrow", "narrow.map", [110.0, 330.0, 0.0], [530.0, 330.0]),
    ];
    let (out, rows) = batch_on(
        t.path(),
        &[("door.map", DOORWAY_MAP), ("narrow.map", &narrow)],
        &list,
        &[],
    );
    assert!(rows.len() >= 4, "two scenarios, every Bug algorithm: {rows:?}");
    for r in &rows {
        assert_eq!(r.len(), 14, "{r:?}");
        assert_eq!(r[OPTIMAL], "", "the TOML list gives no optimum: {r:?}");
        let body: f64 = r[OPTIMAL_BODY].parse().expect("a shortest path");
        // Every way crosses the wall's line x = 330 inside the doorway, at
        // most y 240, so it is at least 2 × |(110, 330) − (330, 240)|.
        let lower = 2.0 * 220.0f64.hypot(90.0);
        assert!(body >= lower, "{body} < {lower}: {r:?}");
        match r[0].as_str() {
            "door" => {
                assert_eq!(r[REACHABLE], "yes", "{r:?}");
                // S → (310, 190) → (350, 190) → T keeps 60 or more from
                // every obstacle cell centre (above 47.5); the 8-connected
                // path is at most 1/cos 22.5° ≈ 1.0824 as long, plus two
                // half-diagonals of a cell at its ends.
                let upper = 1.0824 * (2.0 * 200.0f64.hypot(140.0) + 40.0) + 2.0f64.sqrt() * 20.0;
                assert!(body <= upper, "{body} > {upper}: {r:?}");
            }
            _ => assert_eq!(r[REACHABLE], "unsure", "{r:?}"),
        }
        if r[OUTCOME] == "goal" {
            let ratio: f64 = r[RATIO].parse().expect("ratio");
            let path: f64 = r[PATH].parse().expect("path");
            assert!((ratio - path / body).abs() < 1e-9, "ratio against optimal_body: {r:?}");
        } else {
            assert_eq!(r[RATIO], "", "{r:?}");
        }
    }
    // The summary counts what the rows say.
    for algo in ["polyline-bug", "arc-bug"] {
        let mine: Vec<&Vec<String>> = rows.iter().filter(|r| r[2] == algo).collect();
        let yes: Vec<&&Vec<String>> = mine.iter().filter(|r| r[REACHABLE] == "yes").collect();
        let false_unreachable = yes.iter().filter(|r| r[OUTCOME] == "unreachable").count();
        let goal_yes = yes.iter().filter(|r| r[OUTCOME] == "goal").count();
        let goal = mine.iter().filter(|r| r[OUTCOME] == "goal").count();
        assert_eq!(summary_cell(&out, algo, "reachable"), "1", "{out}");
        assert_eq!(summary_cell(&out, algo, "goal"), goal.to_string(), "{out}");
        assert_eq!(
            summary_cell(&out, algo, "success%_reachable"),
            format!("{:.1}", 100.0 * goal_yes as f64),
            "{out}"
        );
        assert_eq!(
            summary_cell(&out, algo, "false_unreachable"),
            false_unreachable.to_string(),
            "{out}"
        );
    }
    assert!(
        out.contains("success%_reachable = goal / reachable"),
        "the legend: {out}"
    );
    // JSON lines carry the same two values.
    let jsonl = std::fs::read_to_string(t.path().join("r.jsonl")).expect("jsonl");
    for (line, r) in jsonl.lines().zip(&rows) {
        let v: serde_json::Value = serde_json::from_str(line).expect("json line");
        assert_eq!(v["reachable"], r[REACHABLE].as_str());
        let body: f64 = r[OPTIMAL_BODY].parse().expect("body");
        assert!(v["optimal_body"].as_f64().is_some_and(|b| (b - body).abs() < 1e-9));
    }
}

#[test]
fn an_enclosed_goal_is_unreachable_and_saying_so_is_not_a_false_unreachable() {
    let t = tempfile::tempdir().expect("tempdir");
    let list = [("boxed", "boxed.map", [110.0, 190.0, 0.0], [510.0, 250.0])];
    // No step limit from the straight line: proving the box closed takes
    // a lap of the room and one of the box.
    let (out, rows) = batch_on(t.path(), &[("boxed.map", BOXED_MAP)], &list, &["--limit-factor", "0"]);
    for r in &rows {
        assert_eq!((r[REACHABLE].as_str(), r[OPTIMAL_BODY].as_str()), ("no", ""), "{r:?}");
    }
    for algo in ["polyline-bug", "arc-bug"] {
        let row = rows.iter().find(|r| r[2] == algo).expect("a row per algorithm");
        assert_eq!(row[OUTCOME], "unreachable", "the box is closed: {row:?}");
        assert_eq!(summary_cell(&out, algo, "unreachable"), "1", "{out}");
        assert_eq!(summary_cell(&out, algo, "false_unreachable"), "0", "{out}");
        assert_eq!(summary_cell(&out, algo, "reachable"), "0", "{out}");
        assert_eq!(
            summary_cell(&out, algo, "success%_reachable"),
            "-",
            "no reachable run: {out}"
        );
    }
}

#[test]
fn on_an_open_map_the_body_path_is_the_straight_line_within_the_octile_bound() {
    let t = tempfile::tempdir().expect("tempdir");
    let empty = map("empty.png");
    let text = format!("[[scenario]]\nid = \"open\"\nmap = {empty:?}\nstart = [60, 60, 0]\ngoal = [340, 180]\n");
    write(t.path(), "open.toml", &text);
    let out = assert_ok(&run_in(
        t.path(),
        &[
            "batch",
            "--scenarios",
            "open.toml",
            "--algo",
            "go-to-goal",
            "--csv",
            "o.csv",
        ],
    ));
    let csv = std::fs::read_to_string(t.path().join("o.csv")).expect("csv");
    let row: Vec<&str> = csv.lines().nth(1).expect("one row").split(',').collect();
    assert_eq!(row[REACHABLE], "yes", "{row:?}");
    // 400 × 240 free cells of 1 unit; S and T are 60 from every edge, more
    // than the 20.6 the circumscribed disk needs. The 8-connected path is
    // between the straight line (less the 0.5 goal tolerance) and 1.0824 ×
    // it, plus a cell's diagonal at each end.
    let straight = 280.0f64.hypot(120.0);
    let body: f64 = row[OPTIMAL_BODY].parse().expect("body");
    assert!(body >= straight - 0.5, "{body} < {straight}");
    assert!(body <= 1.0824 * (straight + 2.0) + 2.0, "{body} vs {straight}");
    // Go-to-goal drives the straight line; its ratio is against optimal_body.
    assert_eq!(row[OUTCOME], "goal", "{row:?}");
    let (path, ratio): (f64, f64) = (row[PATH].parse().expect("path"), row[RATIO].parse().expect("ratio"));
    assert!((ratio - path / body).abs() < 1e-9, "{row:?}");
    assert!(ratio < 1.0, "the straight drive beats the octile path: {row:?}");
    assert_eq!(summary_cell(&out, "go-to-goal", "success%_reachable"), "100.0", "{out}");
}

/// `bugsim run` on the doorway map with `algo`: stdout, stderr, the JSON report.
fn run_door(dir: &Path, algo: &str) -> (String, String, serde_json::Value) {
    write(dir, "door.map", DOORWAY_MAP);
    let o = run_in(
        dir,
        &[
            "run",
            "--map",
            "door.map",
            "--scale",
            "20",
            "--algo",
            algo,
            "--start",
            "110,330,0",
            "--goal",
            "530,330",
            "--set",
            "step=1.0",
            "--json",
            "r.json",
        ],
    );
    let out = assert_ok(&o);
    let json = std::fs::read_to_string(dir.join("r.json")).expect("json");
    (out, stderr(&o), serde_json::from_str(&json).expect("json report"))
}

#[test]
fn run_reports_reachability_and_warns_only_on_a_false_unreachable() {
    let t = tempfile::tempdir().expect("tempdir");
    let mut warned = 0;
    for algo in ["polyline-bug", "arc-bug"] {
        let (out, err, json) = run_door(t.path(), algo);
        assert_eq!(json["reachable"], "yes", "{json}");
        let body = json["optimal_body"].as_f64().expect("optimal_body");
        assert!(out.contains(&format!(", reachable yes (shortest {body:.1})")), "{out}");
        if out.contains(": unreachable after") {
            warned += 1;
            assert_eq!(
                err.trim_end(),
                format!("warning: ended unreachable, but the goal is reachable for this car (shortest {body:.1})"),
                "one warning line"
            );
        } else {
            assert_eq!(err, "", "no warning when the run did not claim unreachable: {out}");
        }
    }
    println!("{warned} of 2 doorway runs ended with a false unreachable");
    // An enclosed goal: unreachable is true there, no warning.
    write(t.path(), "boxed.map", BOXED_MAP);
    let o = run_in(
        t.path(),
        &[
            "run",
            "--map",
            "boxed.map",
            "--scale",
            "20",
            "--algo",
            "polyline-bug",
            "--start",
            "110,190,0",
            "--goal",
            "510,250",
            "--set",
            "step=1.0",
        ],
    );
    let out = assert_ok(&o);
    assert!(
        out.contains(": unreachable after") && out.ends_with(", reachable no\n"),
        "{out}"
    );
    assert_eq!(stderr(&o), "", "no warning for a true unreachable");
}
