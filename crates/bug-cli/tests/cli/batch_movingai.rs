//! The CI benchmark batch: four Moving AI maps of different character from
//! ../shared/data (open arena, dungeon rooms, a maze, a grid of rooms), 50
//! evenly sampled problems each, the two patent algorithms, two jobs. The
//! numbers it prints go into BENCHMARKS.md; here it checks that the runs are
//! sound. The classic family runs on the same batch in `bugsim study`'s
//! figures (BENCHMARKS.md), not here: eight algorithms would take CI ~4×
//! as long.

use std::collections::HashMap;

use crate::common::*;
use bug_core::io::load_scen;

const SCEN: [&str; 4] = [
    "arena.map.scen",
    "den312d.map.scen",
    "maze-32-32-4-random-1.scen",
    "room-64-64-8-random-1.scen",
];

#[test]
fn four_movingai_maps_fifty_problems_each_both_patent_algorithms() {
    let Some(data) = shared_data("four_movingai_maps_fifty_problems_each_both_patent_algorithms") else {
        return;
    };
    let t = tempfile::tempdir().expect("tempdir");
    let dir = data.join("movingai/scen");
    let mut cmd = bugsim();
    cmd.current_dir(t.path()).arg("batch");
    for s in SCEN {
        cmd.arg("--scen").arg(dir.join(s));
    }
    let algos = ["polyline-bug", "arc-bug"];
    for a in algos {
        cmd.args(["--algo", a]);
    }
    cmd.args(["--limit", "50", "--jobs", "2", "--csv", "ci.csv"]);
    let out = assert_ok(&cmd.output().expect("bugsim starts"));
    println!("{out}");
    let csv = std::fs::read_to_string(t.path().join("ci.csv")).expect("csv");
    let rows: Vec<Vec<String>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect();
    assert_eq!(rows.len(), 4 * 50 * algos.len());
    // Independent expectations from the .scen files: start, goal, optimum.
    let mut problems = HashMap::new();
    for s in SCEN {
        let file = load_scen(&dir.join(s)).expect("scen parses");
        for (i, e) in file.entries.iter().enumerate() {
            problems.insert(format!("{s}#{i}"), e.clone());
        }
    }
    let mut per_map: HashMap<String, usize> = HashMap::new();
    for r in &rows {
        assert_eq!(r.len(), 14, "{r:?}");
        let e = problems.get(&r[0]).unwrap_or_else(|| panic!("unknown id {}", r[0]));
        *per_map.entry(r[1].clone()).or_default() += 1;
        assert!(algos.contains(&r[2].as_str()), "{r:?}");
        let optimal: f64 = r[6].parse().expect("optimal");
        assert!((optimal - e.optimal * 39.0).abs() < 1e-6, "optimal = cells x 39: {r:?}");
        assert!(
            ["goal", "collision", "step_limit", "stuck", "unreachable"].contains(&r[3].as_str()),
            "no run fails to start at scale auto: {r:?}"
        );
        // The car cannot beat the straight line between the cell centres.
        let (dx, dy) = (
            f64::from(e.goal.0) - f64::from(e.start.0),
            f64::from(e.goal.1) - f64::from(e.start.1),
        );
        let straight = dx.hypot(dy) * 39.0;
        if r[3] == "goal" {
            let path: f64 = r[5].parse().expect("path");
            assert!(
                path >= straight - 0.5 - 1e-6,
                "path {path} < straight {straight}: {r:?}"
            );
            assert_ne!(r[12], "no", "a goal the car reached is reachable: {r:?}");
        }
        assert!(["yes", "no", "unsure"].contains(&r[12].as_str()), "{r:?}");
        if r[12] == "no" {
            assert_eq!(r[13], "", "no shortest path when unreachable: {r:?}");
        } else {
            let body: f64 = r[13].parse().expect("optimal_body");
            assert!(
                body >= straight - 0.5 - 1e-6,
                "body path {body} < straight {straight}: {r:?}"
            );
        }
        if r[3] == "collision" {
            assert_eq!(r[10], "0", "a collision has zero clearance: {r:?}");
        }
    }
    assert_eq!(per_map.len(), 4, "{per_map:?}");
    assert!(per_map.values().all(|&n| n == 50 * algos.len()), "{per_map:?}");
}

#[test]
fn every_real_scen_file_parses_and_its_problems_sit_on_free_cells() {
    let Some(data) = shared_data("every_real_scen_file_parses_and_its_problems_sit_on_free_cells") else {
        return;
    };
    // Problem counts from SOURCES.md.
    let counts = [
        ("arena.map.scen", 160),
        ("den312d.map.scen", 320),
        ("lak303d.map.scen", 1060),
        ("den520d.map.scen", 888),
        ("ht_chantry.map.scen", 470),
        ("Berlin_0_256.map.scen", 930),
        ("Paris_0_256.map.scen", 980),
        ("32room_000.map.scen", 1900),
        ("maze512-32-0.map.scen", 5760),
        ("random512-10-0.map.scen", 1670),
        ("AR0011SR.map.scen", 1280),
        ("room-64-64-8-random-1.scen", 1000),
        ("maze-32-32-4-random-1.scen", 395),
    ];
    let dir = data.join("movingai/scen");
    for (name, count) in counts {
        let path = dir.join(name);
        let scen = load_scen(&path).expect("real .scen parses");
        assert_eq!(scen.entries.len(), count, "{name}");
        let map_path = bug_core::io::find_scen_map(&path, &scen.entries[0], &[]).expect("map beside, in ../maps");
        let map = bug_core::io::load_movingai_map(&map_path).expect("map parses");
        for e in &scen.entries {
            assert_eq!(
                (e.map_width, e.map_height),
                (map.width(), map.height()),
                "{name}:{}",
                e.line
            );
            for (x, y) in [e.start, e.goal] {
                assert!(
                    !map.is_occupied(i64::from(x), i64::from(y)),
                    "{name}:{}: ({x}, {y}) blocked",
                    e.line
                );
            }
        }
    }
}
