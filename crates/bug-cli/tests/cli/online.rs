//! `bugsim run --online`: the car plans on the map its own scans build; the
//! summary and the JSON report carry the revealed share, and a run without
//! it keeps its JSON unchanged.

use crate::common::*;

fn run(t: &std::path::Path, extra: &[&str]) -> (String, serde_json::Value) {
    let default = map("default.png");
    let mut args = vec![
        "run",
        "--map",
        default.to_str().expect("utf-8 path"),
        "--algo",
        "arc-bug",
        "--start",
        "120,200,0",
        "--goal",
        "400,200",
        "--set",
        "step=1",
        "--json",
        "r.json",
    ];
    args.extend_from_slice(extra);
    let out = assert_ok(&run_in(t, &args));
    let json = std::fs::read_to_string(t.join("r.json")).expect("report");
    (out, serde_json::from_str(&json).expect("json"))
}

#[test]
fn online_runs_report_the_revealed_share() {
    let t = tempfile::tempdir().expect("tempdir");
    let (out, report) = run(t.path(), &["--online"]);
    assert!(out.contains(": goal after") && out.contains("revealed"), "{out}");
    let revealed = report["revealed"].as_f64().expect("revealed in the report");
    assert!(revealed > 0.05 && revealed < 1.0, "{revealed}");
    let (out, report) = run(t.path(), &[]);
    assert!(!out.contains("revealed"), "{out}");
    assert!(report.get("revealed").is_none(), "offline JSON unchanged: {report}");
}
