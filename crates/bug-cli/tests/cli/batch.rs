//! `bugsim batch` on a hand-made Moving AI map and `.scen` file: columns,
//! determinism across job counts, shards, bucket/limit sampling, error rows,
//! `--strict`, TOML scenario lists and every input error.

use std::path::Path;

use crate::common::*;

/// Problems on [`ROOM_MAP`]; problem 3 starts inside the wall (column 6).
const ROOM_SCEN: &str = "version 1
0\tmaps/x/room.map\t12\t8\t1\t1\t10\t1\t9
0\troom.map\t12\t8\t2\t3\t9\t3\t9.24264069
1\troom.map\t12\t8\t1\t5\t10\t5\t9
1\troom.map\t12\t8\t6\t2\t9\t2\t3
2\troom.map\t12\t8\t3\t6\t8\t6\t5.82842712
2\troom.map\t12\t8\t10\t1\t1\t5\t10.65685425
";

fn fixture() -> tempfile::TempDir {
    let t = tempfile::tempdir().expect("tempdir");
    std::fs::create_dir_all(t.path().join("maps")).expect("maps");
    std::fs::create_dir_all(t.path().join("scen")).expect("scen");
    write(&t.path().join("maps"), "room.map", ROOM_MAP);
    write(&t.path().join("scen"), "room.map.scen", ROOM_SCEN);
    t
}

/// CSV rows without the wall_ms column (the only one that may differ).
fn rows_without_time(csv: &str) -> Vec<String> {
    csv.lines()
        .map(|l| {
            let mut cells: Vec<&str> = l.split(',').collect();
            cells.remove(11);
            cells.join(",")
        })
        .collect()
}

fn batch(dir: &Path, extra: &[&str]) -> std::process::Output {
    let mut args = vec!["batch", "--scen", "scen/room.map.scen"];
    args.extend_from_slice(extra);
    run_in(dir, &args)
}

#[test]
fn rows_have_the_columns_and_do_not_depend_on_the_job_count() {
    let t = fixture();
    let out = assert_ok(&batch(
        t.path(),
        &["--jobs", "1", "--csv", "one.csv", "--jsonl", "one.jsonl"],
    ));
    assert!(out.contains("room.map x39"), "the scale is reported: {out}");
    assert_ok(&batch(t.path(), &["--jobs", "2", "--csv", "two.csv"]));
    let one = std::fs::read_to_string(t.path().join("one.csv")).expect("csv");
    let two = std::fs::read_to_string(t.path().join("two.csv")).expect("csv");
    assert_eq!(
        one.lines().next(),
        Some(
            "id,map,algorithm,outcome,steps,path_length,optimal,path_ratio,hits,leaves,min_clearance,wall_ms,\
             reachable,optimal_body"
        )
    );
    assert_eq!(rows_without_time(&one), rows_without_time(&two));
    let algos = bug_core::params::AlgorithmKind::ALL.len().max(2) - 1;
    assert_eq!(one.lines().count(), 1 + 6 * algos, "6 problems x every Bug algorithm");
    // Rows in scenario order, each scenario once per algorithm.
    let ids: Vec<&str> = one.lines().skip(1).map(|l| l.split(',').next().unwrap_or("")).collect();
    let mut expected = Vec::new();
    for i in 0..6 {
        for _ in 0..algos {
            expected.push(format!("room.map.scen#{i}"));
        }
    }
    assert_eq!(ids, expected);
    // JSON lines carry the same values, null where CSV is empty.
    let jsonl = std::fs::read_to_string(t.path().join("one.jsonl")).expect("jsonl");
    for (line, csv) in jsonl.lines().zip(one.lines().skip(1)) {
        let v: serde_json::Value = serde_json::from_str(line).expect("json line");
        let cells: Vec<&str> = csv.split(',').collect();
        assert_eq!(v["id"], cells[0]);
        assert_eq!(v["outcome"], cells[3]);
        assert_eq!(v["steps"].as_u64().map(|s| s.to_string()).unwrap_or_default(), cells[4]);
        // optimal = cells x scale 39.
        let optimal: f64 = cells[6].parse().expect("optimal known");
        assert!(v["optimal"].as_f64().is_some_and(|o| (o - optimal).abs() < 1e-9));
    }
    for l in one.lines().skip(1) {
        let c: Vec<&str> = l.split(',').collect();
        assert_eq!(c.len(), 14, "{l}");
        if c[3] == "goal" {
            let (len, opt, ratio): (f64, f64, f64) = (
                c[5].parse().expect("len"),
                c[6].parse().expect("opt"),
                c[7].parse().expect("ratio"),
            );
            assert!((ratio - len / opt).abs() < 1e-9, "{l}");
        } else {
            assert_eq!(c[7], "", "ratio only for runs that reached the goal: {l}");
        }
    }
}

#[test]
fn shards_concatenate_to_the_unsharded_run() {
    let t = fixture();
    assert_ok(&batch(t.path(), &["--csv", "all.csv"]));
    let mut joined = Vec::new();
    for i in 0..4 {
        let name = format!("s{i}.csv");
        assert_ok(&batch(t.path(), &["--shard", &format!("{i}/4"), "--csv", &name]));
        let text = std::fs::read_to_string(t.path().join(&name)).expect("shard csv");
        joined.extend(rows_without_time(&text).into_iter().skip(1));
    }
    let all = std::fs::read_to_string(t.path().join("all.csv")).expect("csv");
    assert_eq!(joined, rows_without_time(&all)[1..].to_vec());
    assert_error(
        &batch(t.path(), &["--shard", "4/4"]),
        "--shard 4/4: expected I/N with 0 <= I < N",
    );
}

#[test]
fn a_failing_scenario_is_an_error_row_and_strict_makes_it_fail() {
    let t = fixture();
    let o = batch(t.path(), &["--algo", "polyline-bug", "--csv", "e.csv"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let err = stderr(&o);
    assert!(
        err.contains("room.map.scen#3 (polyline-bug): error: start (253.50, 214.50) is inside an obstacle"),
        "{err}"
    );
    let csv = std::fs::read_to_string(t.path().join("e.csv")).expect("csv");
    let row = csv.lines().find(|l| l.starts_with("room.map.scen#3,")).expect("row 3");
    // The start cell is a wall cell: no disk path starts there.
    assert!(
        row.starts_with("room.map.scen#3,room.map,polyline-bug,error,,,117,,,,,") && row.ends_with(",no,"),
        "{row}"
    );
    assert_eq!(csv.lines().count(), 7, "the batch went on past the error");
    let strict = batch(t.path(), &["--algo", "polyline-bug", "--strict"]);
    assert_eq!(strict.status.code(), Some(2));
    assert!(stderr(&strict).contains("bugsim: 1 of 6 runs ended in error (--strict)"));
}

#[test]
fn bucket_and_limit_choose_problems_evenly() {
    let t = fixture();
    let ids = |extra: &[&str]| -> Vec<String> {
        let mut args = vec!["--algo", "polyline-bug", "--csv", "b.csv"];
        args.extend_from_slice(extra);
        assert_ok(&batch(t.path(), &args));
        let csv = std::fs::read_to_string(t.path().join("b.csv")).expect("csv");
        csv.lines()
            .skip(1)
            .map(|l| l.split(',').next().unwrap_or("").to_string())
            .collect()
    };
    assert_eq!(ids(&["--bucket", "1"]), ["room.map.scen#2", "room.map.scen#3"]);
    assert_eq!(
        ids(&["--limit", "3"]),
        ["room.map.scen#0", "room.map.scen#2", "room.map.scen#4"]
    );
    assert_eq!(
        ids(&["--bucket", "0", "--bucket", "2", "--limit", "2"]),
        ["room.map.scen#0", "room.map.scen#4"]
    );
}

#[test]
fn toml_scenarios_name_maps_starts_and_goals() {
    let t = tempfile::tempdir().expect("tempdir");
    let maps = map("empty.png");
    let text = format!(
        "[[scenario]]\nid = \"straight\"\nmap = {maps:?}\nstart = [60, 120, 0]\ngoal = [340, 120]\noptimal = 280\n\n\
         [[scenario]]\nmap = {maps:?}\nstart = [60, 120, 0]\nwalk = 200\n"
    );
    write(t.path(), "list.toml", &text);
    let out = assert_ok(&run_in(
        t.path(),
        &[
            "batch",
            "--scenarios",
            "list.toml",
            "--algo",
            "go-to-goal",
            "--csv",
            "t.csv",
        ],
    ));
    assert!(out.contains("empty.png x1"), "{out}");
    let csv = std::fs::read_to_string(t.path().join("t.csv")).expect("csv");
    let rows: Vec<&str> = csv.lines().skip(1).collect();
    assert!(
        rows[0].starts_with("straight,empty.png,go-to-goal,goal,280,280,280,1,0,0,"),
        "{}",
        rows[0]
    );
    // No optimum given: the ratio is against the car's own shortest path,
    // 200 straight ahead plus at most a cell's diagonal to and from the cell
    // centres (less the 0.5 goal tolerance).
    assert!(
        rows[1].starts_with("list.toml#1,empty.png,go-to-goal,goal,200,200,,"),
        "{}",
        rows[1]
    );
    let cells: Vec<&str> = rows[1].split(',').collect();
    let (ratio, body): (f64, f64) = (cells[7].parse().expect("ratio"), cells[13].parse().expect("body"));
    assert!((199.5..=200.0 + 2.0f64.sqrt()).contains(&body), "{}", rows[1]);
    assert!((ratio - 200.0 / body).abs() < 1e-9, "{}", rows[1]);
    write(t.path(), "bad.toml", "[[scenario]]\nmap = \"x.png\"\nstart = [1, 2]\n");
    assert_error(
        &run_in(t.path(), &["batch", "--scenarios", "bad.toml"]),
        "bad.toml: TOML parse error at line 3",
    );
}

#[test]
fn input_errors_are_one_line_each() {
    let t = fixture();
    write(
        &t.path().join("scen"),
        "lost.map.scen",
        "version 1\n0\tnothere.map\t12\t8\t1\t1\t2\t2\t1.4\n",
    );
    assert_error(
        &run_in(t.path(), &["batch", "--scen", "scen/lost.map.scen"]),
        "scen/lost.map.scen:2: map 'nothere.map' not found (looked in scen, scen/../maps)",
    );
    write(
        &t.path().join("scen"),
        "bad.map.scen",
        "version 1\n0\troom.map\t12\t8\t1\t1\t2\n",
    );
    assert_error(
        &run_in(t.path(), &["batch", "--scen", "scen/bad.map.scen"]),
        "scen/bad.map.scen:2: expected 9 fields",
    );
    write(
        &t.path().join("scen"),
        "size.map.scen",
        "version 1\n0\troom.map\t10\t8\t1\t1\t2\t2\t1.4\n",
    );
    assert_error(
        &run_in(t.path(), &["batch", "--scen", "scen/size.map.scen"]),
        "problem is for a 10 x 8 map but scen/../maps/room.map is 12 x 8",
    );
    assert_error(
        &run_in(t.path(), &["batch", "--scen", "scen/none.scen"]),
        "scen/none.scen: No such file",
    );
    assert_error(
        &batch(t.path(), &["--algo", "warp-bug"]),
        "unknown algorithm 'warp-bug' (known: go-to-goal",
    );
    assert_error(
        &batch(t.path(), &["--set", "step=100"]),
        "invalid parameter: step = 100 is out of range",
    );
    assert_error(&batch(t.path(), &["--jobs", "0"]), "--jobs 0: must be at least 1");
    assert_error(
        &run_in(t.path(), &["batch"]),
        "batch: give --scen FILE or --scenarios FILE.toml",
    );
    // --maps is searched first.
    let other = t.path().join("other");
    std::fs::create_dir_all(&other).expect("dir");
    write(&other, "nothere.map", ROOM_MAP);
    assert_ok(&run_in(
        t.path(),
        &[
            "batch",
            "--scen",
            "scen/lost.map.scen",
            "--maps",
            "other",
            "--algo",
            "go-to-goal",
        ],
    ));
}

#[test]
fn an_unwritable_output_is_refused_before_the_first_run() {
    let t = fixture();
    for (flag, path) in [("--csv", "lost/rows.csv"), ("--jsonl", "lost/rows.jsonl")] {
        let o = batch(t.path(), &[flag, path]);
        assert_error(&o, &format!("{flag} {path}: the folder lost does not exist"));
        // Refused up front: no run happened, so no summary was printed.
        assert_eq!(stdout(&o), "", "{flag}: nothing ran");
    }
    let o = batch(t.path(), &["--csv", "scen"]);
    assert_error(&o, "--csv scen: is a folder, not a file");
    // A written CSV replaces an older one whole and leaves no temporary file.
    std::fs::write(
        t.path().join("rows.csv"),
        "an older, longer file than the batch writes\n".repeat(100),
    )
    .expect("old csv");
    assert_ok(&batch(t.path(), &["--csv", "rows.csv"]));
    let csv = std::fs::read_to_string(t.path().join("rows.csv")).expect("csv");
    assert!(csv.starts_with("id,") && !csv.contains("older"), "{csv}");
    let mut names: Vec<String> = std::fs::read_dir(t.path())
        .expect("dir")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(names, ["maps", "rows.csv", "scen"]);
}
