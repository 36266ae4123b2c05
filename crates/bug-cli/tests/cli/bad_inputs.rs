//! The bad inputs of issue 16, tried as a hostile user would: each is
//! refused with exit 2 and one line that names the flag, key or file at
//! fault, and prints huge values short (`1e308`, not 309 digits).

use crate::common::*;

/// `bugsim run` on the default map from (60, 120) heading 0°, with `extra`.
fn run(dir: &std::path::Path, extra: &[&str]) -> std::process::Output {
    let m = map("default.png").display().to_string();
    let mut args = vec![
        "run",
        "--map",
        m.as_str(),
        "--algo",
        "polyline-bug",
        "--start",
        "60,120,0",
    ];
    args.extend_from_slice(extra);
    run_in(dir, &args)
}

/// Asserts the error line is short: no value printed in full.
fn assert_short(o: &std::process::Output) {
    let err = stderr(o);
    assert!(err.len() < 240, "{} characters: {err}", err.len());
}

#[test]
fn huge_parameter_values_are_refused_by_name_and_printed_short() {
    let dir = tempfile::tempdir().expect("tempdir");
    for key in ["sensor_range", "tentacle_length", "car_length"] {
        let o = run(dir.path(), &["--set", &format!("{key}=1e308")]);
        assert_error(&o, &format!("{key} = 1e308 is out of range: must be at most 1e6"));
        assert_short(&o);
    }
    // A spacing of 1e-308 is positive but asks for 10^310 samples per tentacle.
    let o = run(dir.path(), &["--set", "tentacle_spacing=1e-308"]);
    assert_error(&o, "tentacle_spacing = 1e-308");
    assert_error(&o, "at most 10000 samples");
}

#[test]
fn negative_numbers_reach_the_flag_and_are_refused_by_name() {
    let dir = tempfile::tempdir().expect("tempdir");
    let o = run(dir.path(), &["--walk", "-1"]);
    assert_error(&o, "--walk: walk_distance = -1 is out of range");
    let o = run(dir.path(), &["--walk", "100", "--scale", "-1"]);
    assert_error(&o, "invalid value '-1' for '--scale <SCALE>'");
    let o = run_in(dir.path(), &["batch", "--scen", "x.scen", "--limit", "-1"]);
    assert_error(&o, "invalid value '-1' for '--limit <LIMIT>'");
    let o = run_in(
        dir.path(),
        &["map", "from-scans", "x.log", "--resolution", "-0.1", "--out", "m.png"],
    );
    assert_error(&o, "--resolution -0.1");
}

#[test]
fn huge_scales_and_resolutions_are_refused() {
    let dir = tempfile::tempdir().expect("tempdir");
    let m = map("default.png").display().to_string();
    let o = run_in(dir.path(), &["map", "convert", &m, "out.png", "--scale", "1e308"]);
    assert_error(&o, "invalid value '1e308' for '--scale <SCALE>'");
    let log = write(dir.path(), "a.jsonl", "");
    let log = log.display().to_string();
    let o = run_in(
        dir.path(),
        &["map", "from-scans", &log, "--resolution", "1e308", "--out", "m.png"],
    );
    assert_error(
        &o,
        "--resolution 1e308: must be a number of world units per cell in (0, 1e6]",
    );
    assert!(!dir.path().join("m.png").exists() && !dir.path().join("out.png").exists());
}

#[test]
fn a_ros_yaml_with_a_huge_resolution_is_refused_naming_the_yaml() {
    let dir = tempfile::tempdir().expect("tempdir");
    // A 2 × 1 binary PGM: one free, one occupied pixel.
    std::fs::write(dir.path().join("m.pgm"), b"P5\n2 1\n255\n\xfe\x00").expect("pgm");
    let yaml = "image: m.pgm\nresolution: 1e308\norigin: [0.0, 0.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
    write(dir.path(), "big.yaml", yaml);
    let o = run_in(dir.path(), &["map", "info", "big.yaml"]);
    assert_error(
        &o,
        "big.yaml: cell size 1e308 with origin (0, 0) puts the map beyond 1e9 world units",
    );
    assert_short(&o);
}

#[test]
fn a_missing_file_named_inside_another_names_the_referring_file() {
    let dir = tempfile::tempdir().expect("tempdir");
    write(
        dir.path(),
        "m.yaml",
        "image: gone.pgm\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\n",
    );
    let o = run_in(dir.path(), &["map", "info", "m.yaml"]);
    assert_error(&o, "m.yaml: image: gone.pgm: ");
    write(
        dir.path(),
        "list.toml",
        "[[scenario]]\nid = \"one\"\nmap = \"gone.png\"\nstart = [60, 120, 0]\nwalk = 100\n",
    );
    let o = run_in(dir.path(), &["batch", "--scenarios", "list.toml"]);
    assert_error(&o, "list.toml: scenario one: map: ");
    assert_error(&o, "gone.png");
}

#[test]
fn batch_is_as_strict_as_run_about_walk_and_optimal() {
    let dir = tempfile::tempdir().expect("tempdir");
    let m = map("default.png").display().to_string();
    let list = |extra: &str| format!("[[scenario]]\nid = \"s\"\nmap = \"{m}\"\nstart = [60, 120, 0]\n{extra}\n");
    for (extra, needle) in [
        (
            "walk = -200",
            "scenario s: walk = -200 is out of range: must be greater than 0",
        ),
        (
            "walk = 100\noptimal = nan",
            "scenario s: optimal = NaN must be a non-negative number",
        ),
        (
            "walk = 100\noptimal = -5",
            "scenario s: optimal = -5 must be a non-negative number",
        ),
    ] {
        write(dir.path(), "list.toml", &list(extra));
        let o = run_in(dir.path(), &["batch", "--scenarios", "list.toml", "--csv", "rows.csv"]);
        assert_error(&o, needle);
        assert!(!dir.path().join("rows.csv").exists(), "{extra}: no CSV written");
    }
}

#[test]
fn index_without_scen_is_refused() {
    let dir = tempfile::tempdir().expect("tempdir");
    let o = run(dir.path(), &["--walk", "100", "--index", "3"]);
    assert_error(&o, "--index needs --scen");
}

#[test]
fn a_command_without_its_subcommand_says_so() {
    let dir = tempfile::tempdir().expect("tempdir");
    let o = run_in(dir.path(), &[]);
    assert_error(&o, "`bugsim` needs a subcommand: one of run, batch,");
    let o = run_in(dir.path(), &["map"]);
    assert_error(&o, "`bugsim map` needs a subcommand: one of convert, info, from-scans");
}

#[test]
fn an_unknown_parameter_file_key_names_the_nearest_key_in_one_short_line() {
    let dir = tempfile::tempdir().expect("tempdir");
    write(dir.path(), "p.toml", "step = 1.0\nsensor_rnge = 100\n");
    let o = run(dir.path(), &["--walk", "100", "--params", "p.toml"]);
    assert_error(
        &o,
        "p.toml: unknown parameter 'sensor_rnge' (did you mean 'sensor_range'?)",
    );
    assert_short(&o);
}

#[test]
fn a_tiny_scale_that_moves_the_start_off_the_map_says_so() {
    let dir = tempfile::tempdir().expect("tempdir");
    let o = run(dir.path(), &["--goal", "100,120", "--scale", "1e-300"]);
    assert_error(&o, "start (60.00, 120.00) is inside an obstacle or outside the map");
    assert_error(&o, "(at --scale 1e-300 the map spans 6.4e-298 x 4e-298 world units)");
}

#[test]
fn a_zoom_that_asks_for_gigabytes_is_refused_before_the_run() {
    let dir = tempfile::tempdir().expect("tempdir");
    let o = run(dir.path(), &["--walk", "100", "--png", "p.png", "--zoom", "64"]);
    // 640 × 400 cells at zoom 64: 40960 × 25600 pixels, over 8192².
    assert_error(
        &o,
        "--zoom 64: a 40960 x 25600 picture is more than the limit of 67108864 pixels",
    );
    assert!(!dir.path().join("p.png").exists());
}
