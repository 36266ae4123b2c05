//! `bugsim map from-scans`: hand-written JSON and CSV logs, error lines,
//! `--lenient`, both outputs, and the whole path on the real Intel Research
//! Lab log — build the map, save it, load it back, run both Bug algorithms.

use alloc::collections::VecDeque;

use bug_core::io::load_map_file;
use bug_core::prelude::*;
use crate::common::*;

/// A scan of the square room [0, 10] × [0, 10] (world units) from (x, y),
/// heading 0, by a 360° laser of 720 beams: each beam ends on the nearest
/// wall along its direction.
fn room_scan_line(x: f64, y: f64) -> String {
    let n = 720;
    let ranges: Vec<String> = (0..n)
        .map(|i| {
            let a = -core::f64::consts::PI + i as f64 * 2.0 * core::f64::consts::PI / n as f64;
            let (c, s) = (a.cos(), a.sin());
            // Distance from (x, y) to the walls x = 0, 10 and y = 0, 10.
            let tx = if c > 1e-12 {
                (10.0 - x) / c
            } else if c < -1e-12 {
                -x / c
            } else {
                f64::INFINITY
            };
            let ty = if s > 1e-12 {
                (10.0 - y) / s
            } else if s < -1e-12 {
                -y / s
            } else {
                f64::INFINITY
            };
            format!("{}", tx.min(ty))
        })
        .collect();
    format!(
        r#"{{"pose":[{x},{y},0.0],"angle_min":{},"angle_increment":{},"ranges":[{}]}}"#,
        -core::f64::consts::PI,
        2.0 * core::f64::consts::PI / n as f64,
        ranges.join(",")
    )
}

#[test]
fn a_hand_written_json_log_becomes_a_room() {
    let t = tempfile::tempdir().expect("tempdir");
    let log = format!(
        "{}\n{}\n{}\n",
        room_scan_line(5.0, 5.0),
        room_scan_line(3.0, 6.0),
        room_scan_line(7.0, 3.0)
    );
    write(t.path(), "room.jsonl", &log);
    let out = assert_ok(&run_in(
        t.path(),
        &[
            "map",
            "from-scans",
            "room.jsonl",
            "--resolution",
            "0.25",
            "--unknown",
            "free",
            "--out",
            "room.png",
        ],
    ));
    assert!(out.contains("fused 3 of 3 scans"), "{out}");
    let map = load_map_file(&t.path().join("room.png")).expect("room.png");
    // Across the middle row: wall x = 0, then 10 / 0.25 = 40 free cells,
    // then wall x = 10.
    let row = map.height() as i64 / 2;
    let walls: Vec<i64> = (0..map.width() as i64).filter(|&c| map.is_occupied(c, row)).collect();
    let inner: Vec<i64> = walls
        .windows(2)
        .filter(|w| w[1] - w[0] > 1)
        .map(|w| w[1] - w[0] - 1)
        .collect();
    assert_eq!(inner, [40], "{walls:?}");
    // The ROS pair keeps the scale: 0.25 per cell, origin at the margin.
    assert_ok(&run_in(
        t.path(),
        &[
            "map",
            "from-scans",
            "room.jsonl",
            "--resolution",
            "0.25",
            "--unknown",
            "free",
            "--out",
            "room.yaml",
        ],
    ));
    let ros = load_map_file(&t.path().join("room.yaml")).expect("room.yaml");
    assert_eq!(
        (ros.cell_size(), ros.width(), ros.height()),
        (0.25, map.width(), map.height())
    );
    for (x, y, wall) in [
        (10.1, 5.0, true),
        (-0.1, 5.0, true),
        (5.0, 10.1, true),
        (5.0, 5.0, false),
        (9.8, 0.2, false),
    ] {
        assert_eq!(ros.is_occupied_at(Point::new(x, y)), wall, "({x}, {y})");
    }
}

#[test]
fn k_scales_the_ranges_into_world_units() {
    // The same room measured in half-units: k = 0.5 gives the same map.
    let t = tempfile::tempdir().expect("tempdir");
    let line = room_scan_line(5.0, 5.0);
    let (head, tail) = line.split_once("\"ranges\":[").expect("ranges");
    let doubled: Vec<String> = tail
        .trim_end_matches("]}")
        .split(',')
        .map(|r| format!("{}", 2.0 * r.parse::<f64>().expect("range")))
        .collect();
    write(
        t.path(),
        "half.jsonl",
        &format!("{head}\"ranges\":[{}]}}\n", doubled.join(",")),
    );
    write(t.path(), "unit.jsonl", &format!("{line}\n"));
    for (log, k, out) in [("unit.jsonl", "1", "unit.png"), ("half.jsonl", "0.5", "half.png")] {
        assert_ok(&run_in(
            t.path(),
            &["map", "from-scans", log, "--resolution", "0.5", "--k", k, "--out", out],
        ));
    }
    let a = load_map_file(&t.path().join("unit.png")).expect("unit");
    let b = load_map_file(&t.path().join("half.png")).expect("half");
    assert_eq!(a.cells(), b.cells());
    // Without k the doubled ranges put the walls twice as far out.
    assert_ok(&run_in(
        t.path(),
        &[
            "map",
            "from-scans",
            "half.jsonl",
            "--resolution",
            "0.5",
            "--out",
            "wrong.png",
        ],
    ));
    let c = load_map_file(&t.path().join("wrong.png")).expect("wrong");
    assert!(c.width() > a.width() + 15, "{} vs {}", c.width(), a.width());
}

#[test]
fn bad_lines_fail_with_their_line_unless_lenient() {
    let t = tempfile::tempdir().expect("tempdir");
    let csv = "x,y,theta,angle_min,angle_increment,r0,r1,r2\n\
               0,0,0,-0.5,0.5,2,2,2\n\
               0,0,zero,-0.5,0.5,2,2,2\n\
               0,0,1.0,-0.5,0.5,2,,2\n";
    write(t.path(), "scans.csv", csv);
    let strict = run_in(
        t.path(),
        &[
            "map",
            "from-scans",
            "scans.csv",
            "--resolution",
            "0.1",
            "--out",
            "m.png",
        ],
    );
    assert_error(&strict, "scans.csv:3: theta (field 3) 'zero' is not a number");
    let lenient = run_in(
        t.path(),
        &[
            "map",
            "from-scans",
            "scans.csv",
            "--resolution",
            "0.1",
            "--lenient",
            "--out",
            "m.png",
        ],
    );
    let out = assert_ok(&lenient);
    assert!(out.contains("fused 2 of 2 scans (1 lines skipped)"), "{out}");
    assert!(
        stderr(&lenient).contains("skipped 1 malformed line(s); first at line 3"),
        "{}",
        stderr(&lenient)
    );
    write(t.path(), "good.csv", "0,0,0,-0.5,0.5,2,2,2\n");
    for (args, needle) in [
        (vec!["--resolution", "0"], "--resolution 0"),
        (vec!["--resolution", "0.1", "--every", "0"], "--every 0"),
        (vec!["--resolution", "0.1", "--k=-1"], "--k -1"),
        (vec!["--resolution", "0.000001"], "more than the limit"),
    ] {
        let mut a = vec!["map", "from-scans", "good.csv", "--out", "m.png"];
        a.extend(args);
        assert_error(&run_in(t.path(), &a), needle);
    }
    assert_error(
        &run_in(
            t.path(),
            &["map", "from-scans", "nope.log", "--resolution", "1", "--out", "m.png"],
        ),
        "nope.log",
    );
}

/// Two cell centres far apart in the largest 4-connected region of cells
/// with at least `clearance` (world units) to every obstacle: a double
/// breadth-first sweep (the second from the first sweep's farthest cell).
fn far_apart_free_points(map: &OccupancyGrid, clearance: f64) -> Option<(Point, Point, usize)> {
    let (w, h) = (map.width() as i64, map.height() as i64);
    let ok = |c: i64, r: i64| {
        map.index(c, r)
            .is_some_and(|i| f64::from(map.distance_cells(i)) * map.cell_size() >= clearance)
    };
    let sweep = |from: (i64, i64)| -> (Vec<u32>, (i64, i64), usize) {
        let mut dist = vec![u32::MAX; (w * h) as usize];
        let mut queue = VecDeque::from([from]);
        dist[(from.1 * w + from.0) as usize] = 0;
        let (mut far, mut count) = (from, 0usize);
        while let Some((c, r)) = queue.pop_front() {
            count += 1;
            let d = dist[(r * w + c) as usize];
            if d > dist[(far.1 * w + far.0) as usize] {
                far = (c, r);
            }
            for (nc, nr) in [(c + 1, r), (c - 1, r), (c, r + 1), (c, r - 1)] {
                if ok(nc, nr) && dist[(nr * w + nc) as usize] == u32::MAX {
                    dist[(nr * w + nc) as usize] = d + 1;
                    queue.push_back((nc, nr));
                }
            }
        }
        (dist, far, count)
    };
    let mut seen = vec![false; (w * h) as usize];
    let mut best: Option<((i64, i64), usize)> = None;
    for r in 0..h {
        for c in 0..w {
            if ok(c, r) && !seen[(r * w + c) as usize] {
                let (dist, _, count) = sweep((c, r));
                for (i, d) in dist.iter().enumerate() {
                    if *d != u32::MAX {
                        seen[i] = true;
                    }
                }
                if best.is_none_or(|(_, n)| count > n) {
                    best = Some(((c, r), count));
                }
            }
        }
    }
    let (seed, _) = best?;
    let (_, a, _) = sweep(seed);
    let (dist, b, _) = sweep(a);
    let hops = dist[(b.1 * w + b.0) as usize] as usize;
    Some((map.cell_center(a.0, a.1), map.cell_center(b.0, b.1), hops))
}

#[test]
fn the_intel_lab_log_builds_a_map_both_bugs_run_in() {
    let Some(data) = shared_data("the_intel_lab_log_builds_a_map_both_bugs_run_in") else {
        return;
    };
    let t = tempfile::tempdir().expect("tempdir");
    let log = data.join("carmen/intel-corrected.log");
    let log = log.to_str().expect("utf-8 path");
    // 2.5 cm cells: the patent's car (30 × 24 cells) is 0.75 m × 0.6 m.
    let out = assert_ok(&run_in(
        t.path(),
        &["map", "from-scans", log, "--resolution", "0.025", "--out", "intel.png"],
    ));
    println!("{out}");
    assert!(out.contains("fused 910 of 910 scans (0 lines skipped)"), "{out}");
    let map = load_map_file(&t.path().join("intel.png")).expect("intel.png loads back");
    assert!(
        map.width() > 1000 && map.height() > 1000,
        "{} x {}",
        map.width(),
        map.height()
    );
    let (a, b, hops) = far_apart_free_points(&map, 30.0).expect("free points");
    println!("start {a:?} goal {b:?}, {hops} cells apart along the free space");
    assert!(hops > 500, "the points are far apart: {hops}");
    for algo in ["polyline-bug", "arc-bug"] {
        let json = format!("{algo}.json");
        let o = run_in(
            t.path(),
            &[
                "run",
                "--map",
                "intel.png",
                "--algo",
                algo,
                "--start",
                &format!("{},{},0", a.x, a.y),
                "--goal",
                &format!("{},{}", b.x, b.y),
                "--set",
                "step=1",
                "--set",
                "max_steps=300000",
                "--json",
                &json,
            ],
        );
        println!("{}", assert_ok(&o));
        let report: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(t.path().join(&json)).expect("report")).expect("json");
        assert!(report["steps"].as_u64().is_some_and(|s| s > 0), "{report}");
        assert_ne!(report["outcome"], "collision", "{algo}: {report}");
    }
}
