//! `bugsim grid-bug2`: the toolbox's grid Bug2 from the command line, on a
//! hand-made Moving AI map (the wall of bug-core's unit tests) and on the
//! house floorplan in ../shared/data; frames, CSV, JSON and bad input.

use std::path::Path;

use crate::common::*;

/// A 7 × 5 room with a wall three cells high across y = 2 (toolbox y = 4
/// is the top row).
const WALL_MAP: &str = "type octile
height 5
width 7
map
.......
...@...
...@...
...@...
.......
";

/// The toolbox's path round the wall from (0, 2) to (6, 2), worked out by
/// hand in bug-core's unit tests.
const WALL_PATH: [(i64, i64); 10] = [
    (0, 2),
    (1, 2),
    (2, 2),
    (2, 1),
    (3, 0),
    (4, 1),
    (4, 2),
    (4, 3),
    (5, 2),
    (6, 2),
];

fn json(dir: &Path, args: &[&str]) -> serde_json::Value {
    let out = assert_ok(&run_in(dir, args));
    serde_json::from_str(&out).unwrap_or_else(|e| panic!("{e}: {out}"))
}

fn cells(v: &serde_json::Value) -> Vec<(i64, i64)> {
    v.as_array()
        .expect("an array of cells")
        .iter()
        .map(|c| (c[0].as_i64().expect("x"), c[1].as_i64().expect("y")))
        .collect()
}

#[test]
fn the_wall_path_in_text_json_and_csv() {
    let t = tempfile::tempdir().expect("tempdir");
    write(t.path(), "wall.map", WALL_MAP);
    let base = ["grid-bug2", "--map", "wall.map", "--start", "0,2", "--goal", "6,2"];
    let text = assert_ok(&run_in(t.path(), &base));
    assert!(
        text.contains("10 cells") && text.contains("1 hit point(s) (2, 2)"),
        "{text}"
    );

    let v = json(
        t.path(),
        &[&base[..], &["--json", "--repeat", "3", "--csv", "path.csv"]].concat(),
    );
    assert_eq!(cells(&v["cells"]), WALL_PATH);
    assert_eq!(cells(&v["hit_points"]), [(2, 2)]);
    assert_eq!(v["runs"], 3);
    assert!(v["wall_time_s"].as_f64().expect("wall time") >= 0.0);
    let csv = std::fs::read_to_string(t.path().join("path.csv")).expect("csv written");
    let rows: Vec<&str> = csv.lines().filter(|l| !l.starts_with('#')).collect();
    assert_eq!(rows[0], "x,y");
    assert_eq!(rows[1..], WALL_PATH.map(|(x, y)| format!("{x},{y}")));
}

#[test]
fn the_image_frame_counts_rows_down_from_the_top() {
    let t = tempfile::tempdir().expect("tempdir");
    write(t.path(), "wall.map", WALL_MAP);
    // Toolbox (0, 1) → (6, 1) is image (0, 3) → (6, 3) on a 5-row map.
    let args = [
        "grid-bug2",
        "--map",
        "wall.map",
        "--start",
        "0,3",
        "--goal",
        "6,3",
        "--frame",
        "image",
        "--json",
    ];
    let image = json(t.path(), &args);
    let toolbox = json(
        t.path(),
        &[
            "grid-bug2",
            "--map",
            "wall.map",
            "--start",
            "0,1",
            "--goal",
            "6,1",
            "--json",
        ],
    );
    let flipped: Vec<(i64, i64)> = cells(&toolbox["cells"]).iter().map(|&(x, y)| (x, 4 - y)).collect();
    assert_eq!(cells(&image["cells"]), flipped);
    assert_eq!(image["frame"], "image");
}

#[test]
fn house_br3_to_kitchen_in_both_frames() {
    let Some(data) = shared_data("house_br3_to_kitchen_in_both_frames") else {
        return;
    };
    let house = data.join("rtb/house.png");
    let house = house.to_str().expect("utf-8 path");
    let toolbox = json(
        &repo(),
        &[
            "grid-bug2",
            "--map",
            house,
            "--start",
            "50,50",
            "--goal",
            "320,190",
            "--json",
        ],
    );
    assert_eq!(cells(&toolbox["cells"]).len(), 1302);
    assert_eq!(cells(&toolbox["hit_points"]).len(), 2);
    // SOURCES.md §5: toolbox (x, y) is image column x, row 396 − y.
    let image = json(
        &repo(),
        &[
            "grid-bug2",
            "--map",
            house,
            "--start",
            "50,346",
            "--goal",
            "320,206",
            "--frame",
            "image",
            "--json",
        ],
    );
    let flipped: Vec<(i64, i64)> = cells(&toolbox["cells"]).iter().map(|&(x, y)| (x, 396 - y)).collect();
    assert_eq!(cells(&image["cells"]), flipped);
}

#[test]
fn bad_input_is_one_line_and_exit_2() {
    let t = tempfile::tempdir().expect("tempdir");
    write(t.path(), "wall.map", WALL_MAP);
    let run = |start: &str, goal: &str| {
        run_in(
            t.path(),
            &["grid-bug2", "--map", "wall.map", "--start", start, "--goal", goal],
        )
    };
    assert_error(&run("0.5,2", "6,2"), "a cell is two integers");
    assert_error(&run("0,2", "7,2"), "goal cell (7, 2) is outside the map");
    assert_error(&run("3,2", "6,2"), "start cell (3, 2) is on an obstacle");
    assert_error(&run("0,2", "6"), "expected 2 comma-separated numbers");
    assert_error(
        &run_in(
            t.path(),
            &["grid-bug2", "--map", "none.map", "--start", "0,0", "--goal", "1,1"],
        ),
        "none.map",
    );
    // A goal walled in all round: the toolbox's "robot is trapped".
    let boxed = "type octile\nheight 5\nwidth 7\nmap\n.......\n.@@@...\n.@.@...\n.@@@...\n.......\n";
    write(t.path(), "box.map", boxed);
    assert_error(
        &run_in(
            t.path(),
            &["grid-bug2", "--map", "box.map", "--start", "6,2", "--goal", "2,2"],
        ),
        "trapped",
    );
}
