//! `bugsim run` and `bugsim render`: pictures (SVG with a legend, PNG of the
//! map's size × zoom, animated GIF), runs from a `.scen` problem, and the
//! errors of a single run.

use std::path::Path;

use crate::common::*;
use image::AnimationDecoder;
use image::codecs::gif::GifDecoder;

const LEGEND: [&str; 9] = [
    "trail",
    "start S",
    "goal T",
    "hit point H",
    "leave point L",
    "collision",
    "car at the end",
    "antenna (clear)",
    "antenna (hit)",
];

fn gif_frames(path: &Path) -> usize {
    let file = std::io::BufReader::new(std::fs::File::open(path).expect("gif"));
    GifDecoder::new(file).expect("gif decodes").into_frames().count()
}

#[test]
fn run_draws_svg_png_and_gif_of_a_boundary_following_run() {
    let t = tempfile::tempdir().expect("tempdir");
    let map = map("default.png");
    let o = bugsim()
        .current_dir(t.path())
        .args(["run", "--map"])
        .arg(&map)
        .args([
            "--algo",
            "polyline-bug",
            "--start",
            "120,200,0",
            "--goal",
            "400,200",
            "--set",
            "step=1.0",
        ])
        .args([
            "--svg",
            "r.svg",
            "--png",
            "r.png",
            "--gif",
            "r.gif",
            "--gif-every",
            "40",
        ])
        .output()
        .expect("runs");
    let line = assert_ok(&o);
    assert!(line.starts_with("polyline-bug on default.png: "), "{line}");
    let svg = std::fs::read_to_string(t.path().join("r.svg")).expect("svg");
    // A real SVG parser accepts it (XML well-formed, valid SVG structure).
    let tree = resvg::usvg::Tree::from_str(&svg, &resvg::usvg::Options::default()).expect("SVG parses");
    assert_eq!((tree.size().width(), tree.size().height()), (640.0, 400.0));
    for entry in LEGEND {
        assert!(svg.contains(&format!(">{entry}</text>")), "legend entry {entry}");
    }
    assert!(
        svg.contains("car every ") && svg.contains("class=\"ghost\""),
        "outlines every Nth pose"
    );
    assert!(svg.contains("class=\"antenna\""), "antenna outlines");
    let png = image::open(t.path().join("r.png")).expect("png").to_rgb8();
    assert_eq!(png.dimensions(), (640, 400), "map size x zoom 1");
    // Inside the block at world (190..240, 165..235): dark. A free spot
    // below the legend, away from the route: white.
    let dark = png.get_pixel(215, 400 - 200);
    assert!(dark.0.iter().all(|&c| c < 60), "obstacle pixel {dark:?}");
    assert_eq!(png.get_pixel(620, 400 - 150).0, [255, 255, 255]);
    // The start marker (green) is drawn at (120, 200).
    let s = png.get_pixel(120, 200).0;
    assert!(s[1] > 120 && s[0] < 100 && s[2] < 100, "start marker {s:?}");
    assert!(gif_frames(&t.path().join("r.gif")) > 1);
}

#[test]
fn render_draws_a_scen_problem_at_the_requested_zoom() {
    let t = tempfile::tempdir().expect("tempdir");
    write(t.path(), "room.map", ROOM_MAP);
    write(
        t.path(),
        "room.map.scen",
        "version 1\n0\troom.map\t12\t8\t1\t1\t10\t5\t10.65685425\n",
    );
    let o = run_in(
        t.path(),
        &[
            "render",
            "--scen",
            "room.map.scen",
            "--index",
            "0",
            "--algo",
            "arc-bug",
            "--png",
            "a.png",
            "--svg",
            "a.svg",
        ],
    );
    assert_ok(&o);
    // Default zoom: the longer side at least 640 pixels: 12 x 54 = 648.
    assert_eq!(
        image::image_dimensions(t.path().join("a.png")).expect("png"),
        (648, 432)
    );
    let o = run_in(
        t.path(),
        &[
            "render",
            "--scen",
            "room.map.scen",
            "--index",
            "0",
            "--algo",
            "arc-bug",
            "--png",
            "b.png",
            "--zoom",
            "10",
        ],
    );
    assert_ok(&o);
    assert_eq!(image::image_dimensions(t.path().join("b.png")).expect("png"), (120, 80));
    assert_error(
        &run_in(
            t.path(),
            &["render", "--scen", "room.map.scen", "--index", "0", "--algo", "arc-bug"],
        ),
        "render: give at least one of --svg, --png, --gif",
    );
    assert_error(
        &run_in(
            t.path(),
            &[
                "render",
                "--scen",
                "room.map.scen",
                "--index",
                "5",
                "--algo",
                "arc-bug",
                "--svg",
                "x",
            ],
        ),
        "room.map.scen: no problem 5 (it has 1)",
    );
}

#[test]
fn run_errors_are_one_line_each() {
    let t = tempfile::tempdir().expect("tempdir");
    let m = map("empty.png");
    let m = m.to_string_lossy();
    let run = |extra: &[&str]| {
        let mut args = vec!["run", "--map", &m, "--start", "60,120,0"];
        args.extend_from_slice(extra);
        run_in(t.path(), &args)
    };
    assert_error(
        &run(&["--algo", "warp-bug"]),
        "unknown algorithm 'warp-bug' (known: go-to-goal, polyline-bug",
    );
    assert_error(
        &run(&["--algo", "arc-bug", "--set", "car_width=-1"]),
        "invalid parameter: car_width = -1 is out of range: must be greater than 0",
    );
    assert_error(
        &run(&["--algo", "arc-bug", "--set", "warp=1"]),
        "--set warp=1: unknown parameter 'warp'",
    );
    // Flag values and arguments clap rejects: its message as one line too.
    assert_error(
        &run(&["--algo", "arc-bug", "--scale", "0"]),
        "'0' is not auto, native or a number in (0, 1e6]",
    );
    assert_error(
        &run_in(t.path(), &["run", "--map", &m]),
        "the following required arguments were not provided: --algo <ALGO>, --start <START>",
    );
    assert_error(&run_in(t.path(), &["runn"]), "unrecognized subcommand 'runn'");
    assert_error(
        &run_in(
            t.path(),
            &["run", "--map", "missing.png", "--start", "1,1,0", "--algo", "arc-bug"],
        ),
        "missing.png: No such file",
    );
    assert_error(
        &run(&["--algo", "arc-bug", "--png", "x.png", "--zoom", "0"]),
        "--zoom 0: must lie in (0, 64]",
    );
}

#[test]
fn run_refuses_an_unwritable_output_before_running_and_writes_files_whole() {
    let t = tempfile::tempdir().expect("tempdir");
    let m = map("empty.png");
    let m = m.to_string_lossy();
    let run = |extra: &[&str]| {
        let mut args = vec![
            "run", "--map", &m, "--start", "60,120,0", "--walk", "100", "--algo", "arc-bug",
        ];
        args.extend_from_slice(extra);
        run_in(t.path(), &args)
    };
    for flag in ["--json", "--trace", "--svg", "--png", "--gif"] {
        let o = run(&[flag, "gone/out.file"]);
        assert_error(&o, &format!("{flag} gone/out.file: the folder gone does not exist"));
        assert_eq!(stdout(&o), "", "{flag}: refused before the run, so no report line");
    }
    let line = assert_ok(&run(&[
        "--json", "r.json", "--trace", "r.csv", "--svg", "r.svg", "--gif", "r.gif",
    ]));
    assert!(line.starts_with("arc-bug on empty.png: goal"), "{line}");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(t.path().join("r.json")).expect("json")).expect("whole JSON");
    assert_eq!(json["outcome"], "goal");
    assert!(
        gif_frames(&t.path().join("r.gif")) > 1,
        "the GIF decodes, trailer and all"
    );
    let mut names: Vec<String> = std::fs::read_dir(t.path())
        .expect("dir")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(names, ["r.csv", "r.gif", "r.json", "r.svg"], "no temporary file left");
}
