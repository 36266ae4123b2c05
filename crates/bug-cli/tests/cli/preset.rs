//! `--preset NAME` (issue 15 item 6): the patent-literal arc Bug cannot
//! back out of cluttered's start (35 in front of a box) where the default
//! reverses; the file and the `--set`s apply on top of the preset; a bad
//! name is one line and exit 2, on every command that takes parameters.

use crate::common::*;

/// `bugsim run` of arc Bug on cluttered at step 1 with `extra`.
fn cluttered(dir: &std::path::Path, extra: &[&str]) -> std::process::Output {
    let m = map("cluttered.png").display().to_string();
    let mut args = vec![
        "run", "--map", &m, "--algo", "arc-bug", "--start", "60,120,0", "--goal", "340,120", "--set", "step=1",
    ];
    args.extend_from_slice(extra);
    run_in(dir, &args)
}

#[test]
fn the_literal_preset_ends_stuck_where_the_default_backs_up_to_the_goal() {
    let t = tempfile::tempdir().expect("tempdir");
    let default = assert_ok(&cluttered(t.path(), &[]));
    assert!(default.contains(": goal after"), "{default}");
    let named = assert_ok(&cluttered(t.path(), &["--preset", "default"]));
    assert_eq!(named, default, "--preset default is the defaults");
    let literal = assert_ok(&cluttered(t.path(), &["--preset", "patent-literal"]));
    assert!(literal.contains(": stuck after"), "{literal}");
    // --set after the preset wins: reversing back on, the goal again.
    let reversing = assert_ok(&cluttered(
        t.path(),
        &["--preset", "patent-literal", "--set", "arc_reverse=1"],
    ));
    assert!(reversing.contains(": goal after"), "{reversing}");
    // So does a parameter file (TOML booleans).
    let file = write(t.path(), "p.toml", "arc_reverse = true\n");
    let file = file.display().to_string();
    let from_file = assert_ok(&cluttered(t.path(), &["--preset", "patent-literal", "--params", &file]));
    assert_eq!(from_file, reversing);
}

#[test]
fn a_bad_preset_name_is_one_line_naming_the_presets() {
    let t = tempfile::tempdir().expect("tempdir");
    let want = "--preset literal: unknown preset 'literal' (the presets are default, patent-literal)";
    assert_error(&cluttered(t.path(), &["--preset", "literal"]), want);
    let o = run_in(t.path(), &["batch", "--scen", "x.scen", "--preset", "literal"]);
    assert_error(&o, want);
    let o = run_in(
        t.path(),
        &["hil", "--stdio", "--algo", "arc-bug", "--preset", "literal"],
    );
    assert_error(&o, want);
}
