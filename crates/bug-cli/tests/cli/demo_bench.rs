//! `bugsim demo` (no arguments: the two patent algorithms on the embedded
//! default map, pictures in ./bugsim-demo/) and `bugsim bench --json`.

use crate::common::*;

fn bug_algorithms() -> Vec<&'static str> {
    vec!["polyline-bug", "arc-bug"]
}

fn every_bug_algorithm() -> Vec<&'static str> {
    bug_core::params::AlgorithmKind::ALL
        .iter()
        .map(|k| k.name())
        .filter(|n| *n != "go-to-goal")
        .collect()
}

#[test]
fn demo_without_arguments_writes_pictures_of_both_patent_algorithms() {
    let t = tempfile::tempdir().expect("tempdir");
    let out = assert_ok(&run_in(t.path(), &["demo"]));
    for name in bug_algorithms() {
        assert!(out.contains(&format!("{name} on default.png: ")), "{out}");
        let dir = t.path().join("bugsim-demo");
        let svg = std::fs::read_to_string(dir.join(format!("{name}.svg"))).expect("svg");
        assert!(svg.contains(">start S</text>") && svg.contains(">goal T</text>"));
        assert_eq!(
            image::image_dimensions(dir.join(format!("{name}.png"))).expect("png"),
            (640, 400)
        );
        assert!(dir.join(format!("{name}.gif")).is_file());
    }
    assert!(
        out.contains("algorithm ") && out.contains("success%"),
        "summary table: {out}"
    );
}

#[test]
fn bench_json_has_every_figure() {
    let t = tempfile::tempdir().expect("tempdir");
    let out = assert_ok(&run_in(t.path(), &["bench", "--json", "--seconds", "0.1"]));
    let v: serde_json::Value = serde_json::from_str(&out).expect("one JSON object");
    assert!(v["rays_per_s"].as_f64().is_some_and(|r| r > 0.0), "{v}");
    assert!(v["steps_per_s"].as_f64().is_some_and(|r| r > 0.0), "{v}");
    assert_eq!(v["steps_algorithm"], "arc-bug");
    assert!(v["batch_runs_per_s"].as_f64().is_some_and(|r| r > 0.0), "{v}");
    assert!(v["batch_jobs"].as_u64().is_some_and(|j| j >= 1), "{v}");
    let runs = v["runs_per_s"].as_object().expect("runs object");
    let steps = v["steps_per_s_by_algorithm"].as_object().expect("steps object");
    for name in every_bug_algorithm() {
        assert!(
            runs.get(name).and_then(|r| r.as_f64()).is_some_and(|r| r > 0.0),
            "{name}: {v}"
        );
        let s = &steps[name];
        assert!(s["steps_per_s"].as_f64().is_some_and(|r| r > 0.0), "{name}: {v}");
        assert!(s["mode"].as_str().is_some(), "{name}: {v}");
    }
    assert_eq!(steps["arc-bug"]["steps_per_s"], v["steps_per_s"]);
    let table = assert_ok(&run_in(t.path(), &["bench", "--seconds", "0.1"]));
    assert!(table.contains("rays (180-ray fans, range 150)"), "{table}");
    assert_error(
        &run_in(t.path(), &["bench", "--seconds", "0"]),
        "--seconds 0: must lie in (0, 600]",
    );
}
