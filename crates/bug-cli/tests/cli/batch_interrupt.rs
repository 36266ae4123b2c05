//! A batch stopped by a signal keeps the rows it finished, whole, in a
//! valid CSV and says how to resume; `--resume` runs only the missing rows.

use crate::common::*;

/// The CSV's lines: the header first, then whole rows of 14 fields each.
fn assert_whole_rows(csv: &str) -> usize {
    let mut lines = csv.lines();
    assert_eq!(lines.next().map(|h| h.split(',').count()), Some(14), "header: {csv}");
    assert!(csv.ends_with('\n'), "ends with a whole line");
    lines
        .map(|l| assert_eq!(l.split(',').count(), 14, "whole row: {l}"))
        .count()
}

/// Every line but its wall_ms (the 12th field), which differs run to run.
fn without_time(csv: &str) -> Vec<String> {
    csv.lines()
        .map(|l| {
            let mut cells: Vec<&str> = l.split(',').collect();
            cells.remove(11);
            cells.join(",")
        })
        .collect()
}

#[cfg(unix)]
#[test]
fn a_batch_killed_by_a_signal_keeps_its_finished_rows_whole() {
    let dir = tempfile::tempdir().expect("tempdir");
    let m = map("default.png").display().to_string();
    // 400 runs of the default scenario, one at a time: far longer than
    // the second before the signal.
    let scenario = format!("[[scenario]]\nmap = \"{m}\"\nstart = [120, 200, 0]\ngoal = [400, 200]\n");
    write(dir.path(), "list.toml", &scenario.repeat(400));
    let child = bugsim()
        .current_dir(dir.path())
        .args([
            "batch",
            "--scenarios",
            "list.toml",
            "--algo",
            "polyline-bug",
            "--jobs",
            "1",
        ])
        .args(["--csv", "rows.csv"])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("bugsim batch starts");
    std::thread::sleep(core::time::Duration::from_millis(1500));
    let killed = std::process::Command::new("kill")
        .args(["-TERM", &child.id().to_string()])
        .status()
        .expect("kill runs");
    assert!(killed.success());
    let out = child.wait_with_output().expect("batch ends");
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("bugsim: interrupted after "), "{err}");
    assert!(
        err.contains("rows.csv holds the finished rows; run the same command with --resume"),
        "{err}"
    );
    let csv = std::fs::read_to_string(dir.path().join("rows.csv")).expect("the CSV is there");
    let rows = assert_whole_rows(&csv);
    assert!(rows < 400, "interrupted before the end: {rows} rows");
    let no_temp = std::fs::read_dir(dir.path())
        .expect("dir")
        .filter_map(Result::ok)
        .all(|e| !e.file_name().to_string_lossy().contains(".tmp"));
    assert!(no_temp, "no temporary file left behind");
}

#[test]
fn resume_runs_only_the_missing_rows_and_gives_the_whole_csv() {
    let dir = tempfile::tempdir().expect("tempdir");
    std::fs::create_dir_all(dir.path().join("maps")).expect("maps");
    write(&dir.path().join("maps"), "room.map", ROOM_MAP);
    let scen = "version 1\n0\troom.map\t12\t8\t1\t1\t10\t1\t9\n0\troom.map\t12\t8\t2\t3\t9\t3\t9.24264069\n\
                1\troom.map\t12\t8\t1\t5\t10\t5\t9\n";
    write(dir.path(), "room.map.scen", scen);
    let batch = |csv: &str, resume: bool| {
        let mut args = vec!["batch", "--scen", "room.map.scen", "--maps", "maps", "--csv", csv];
        if resume {
            args.push("--resume");
        }
        run_in(dir.path(), &args)
    };
    assert_ok(&batch("full.csv", false));
    let full = std::fs::read_to_string(dir.path().join("full.csv")).expect("csv");
    // As an interruption leaves it: the header and the first two rows.
    let partial: String = full.lines().take(3).map(|l| format!("{l}\n")).collect();
    write(dir.path(), "part.csv", &partial);
    let out = assert_ok(&batch("part.csv", true));
    assert!(out.contains("--resume: 2 rows kept from the earlier CSV"), "{out}");
    let total = assert_whole_rows(&full);
    assert!(out.contains(&format!("{} runs of 3 scenarios", total - 2)), "{out}");
    let resumed = std::fs::read_to_string(dir.path().join("part.csv")).expect("csv");
    assert_eq!(without_time(&resumed), without_time(&full));
    // The kept rows are the earlier lines as they were, time and all.
    assert!(resumed.starts_with(&partial));
}
