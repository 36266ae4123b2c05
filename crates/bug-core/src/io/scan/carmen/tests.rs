use super::*;
use crate::io::scan::{ScanFormat, parse_scan_log};
use alloc::collections::BTreeSet;
use rand_core::{Rng, SeedableRng};
use rand_pcg::Pcg64Mcg;

const FLASER_3: &str = "FLASER 3 1.5 2.0 81.83 0.5 -0.25 1.25 0.4 -0.2 1.5 12.5 host 12.6";
const ROBOTLASER: &str = "ROBOTLASER1 0 -1.5 3.0 0.75 50.0 0.01 0 5 1 2 3 4 5 0 \
                          1.0 2.0 0.1 0.9 1.9 0.1 0 0 0.5 0.5 0 100.25 host 100.3";

fn laser(line: &str) -> (Pose, f64, f64, Vec<f64>, Option<f64>, Option<f64>) {
    match parse_carmen_line(line) {
        Ok(CarmenRecord::Laser {
            pose,
            angle_min,
            angle_increment,
            ranges,
            max_range,
            timestamp,
        }) => (pose, angle_min, angle_increment, ranges, max_range, timestamp),
        other => panic!("not a laser line: {other:?}"),
    }
}

#[test]
fn flaser_takes_the_laser_pose_and_carmens_beam_geometry() {
    let (pose, a0, da, ranges, max, ts) = laser(FLASER_3);
    assert_eq!(pose, Pose::new(0.5, -0.25, 1.25));
    assert_eq!((a0, da), (-PI / 2.0, PI / 2.0));
    assert_eq!(ranges, [1.5, 2.0, 81.83]);
    assert_eq!((max, ts), (None, Some(12.5)));
    // 180 beams: 1° apart from −90° (CARMEN ignores the 181st degree);
    // 361 beams: 0.5° apart.
    for (n, step_deg) in [(180usize, 1.0f64), (361, 0.5)] {
        let line = alloc::format!("FLASER {n} {} 0 0 0 0 0 0", "1.0 ".repeat(n));
        let (_, a0, da, r, _, ts) = laser(&line);
        assert_eq!((r.len(), ts), (n, None));
        assert!(
            (a0 + PI / 2.0).abs() < 1e-12 && (da - step_deg.to_radians()).abs() < 1e-12,
            "{n}: {da}"
        );
    }
}

#[test]
fn robotlaser1_reads_its_geometry_and_max_range() {
    let (pose, a0, da, ranges, max, ts) = laser(ROBOTLASER);
    // The laser pose (1.0, 2.0, 0.1), not the robot pose (0.9, 1.9, 0.1).
    assert_eq!(pose, Pose::new(1.0, 2.0, 0.1));
    assert_eq!((a0, da, max, ts), (-1.5, 0.75, Some(50.0), Some(100.25)));
    assert_eq!(ranges, [1.0, 2.0, 3.0, 4.0, 5.0]);
}

#[test]
fn truepos_corrects_later_scans() {
    // Odometry says (1, 0, 0), the truth is (11, 5, 90°). A laser at
    // odometry pose (2, 0, 0) is 1 ahead of the odometry pose, so truly
    // 1 ahead of (11, 5) facing +y: (11, 6), heading 90°.
    let text = "FLASER 1 1.0 2 0 0 2 0 0\n\
                TRUEPOS 11 5 1.5707963267948966 1 0 0 1.0 h 1.0\n\
                FLASER 1 1.0 2 0 0 2 0 0\n";
    let log = parse_scan_log(text, "t.log", ScanFormat::Carmen, false).expect("log");
    assert_eq!(log.scans[0].pose, Pose::new(2.0, 0.0, 0.0));
    let p = log.scans[1].pose;
    assert!((p.x - 11.0).abs() < 1e-12 && (p.y - 6.0).abs() < 1e-12 && (p.theta - PI / 2.0).abs() < 1e-12);
}

#[test]
fn bad_lines_name_their_line_and_lenient_skips_them() {
    let text =
        alloc::format!("# comment\n{FLASER_3}\nFLASER 3 1 2\nODOM 1 2 x 0 0 0\nNEFF 12\n{ROBOTLASER}\nodom 1 2 3\n");
    let err = parse_scan_log(&text, "bad.log", ScanFormat::Carmen, false).expect_err("strict");
    assert_eq!(err.to_string(), "bad.log:3: FLASER: 4 fields, expected 11 to 14");
    let log = parse_scan_log(&text, "bad.log", ScanFormat::Carmen, true).expect("lenient");
    assert_eq!(log.scans.len(), 2);
    let lines: Vec<usize> = log.skipped.iter().map(|s| s.line).collect();
    assert_eq!(lines, [3, 4, 7]);
    assert_eq!(log.skipped[1].message, "theta 'x' is not a number");
    assert!(log.skipped[2].message.contains("'odom' is not a CARMEN message name"));
    assert_eq!((log.ignored, log.lines), (1, 7));
    let none = parse_scan_log("ODOM 0 0 0 0 0 0\n", "o.log", ScanFormat::Carmen, true).expect_err("no scans");
    assert!(none.to_string().contains("no laser scans in 1 lines"), "{none}");
}

#[test]
fn the_real_logs_load_completely() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared/data/carmen");
    if !std::path::Path::new(dir).is_dir() {
        std::eprintln!("skipped: {dir} is absent");
        return;
    }
    for (name, scans, beams, odometry) in [
        ("intel", 910, 180, 14541),
        ("aces", 440, 180, 7814),
        ("csail", 406, 361, 2394),
    ] {
        let path = std::path::PathBuf::from(alloc::format!("{dir}/{name}-corrected.log"));
        let log = crate::io::load_scan_log(&path, false).expect("real log");
        assert_eq!(
            (log.scans.len(), log.odometry.len(), log.skipped.len()),
            (scans, odometry, 0),
            "{name}"
        );
        assert!(log.scans.iter().all(|s| s.ranges.len() == beams), "{name}");
        let max = log.no_return.expect("max range");
        std::eprintln!("{name}: no return at {max:.2} m and beyond");
        // Intel and CSAIL saturate at 81.83 m (CSAIL declares 50 m), ACES at 50 m.
        let want = match name {
            "intel" => 81.83 * 0.999,
            "aces" => 50.0 * 0.999,
            _ => 50.0,
        };
        assert!((max - want).abs() < 1e-6, "{name}: {max}");
    }
}

/// Tokens of `line` that survive cutting it to `cut` characters.
fn tokens_left(line: &str, cut: usize) -> usize {
    line[..cut].split_whitespace().count()
}

#[test]
fn ten_thousand_random_and_truncated_lines_are_all_accounted_for() {
    let mut rng = Pcg64Mcg::seed_from_u64(7);
    let odom = "ODOM 1.5 -2.25 0.3 0.1 0.0 0.0 3.5 host 3.6";
    let bases = [
        FLASER_3,
        ROBOTLASER,
        odom,
        "TRUEPOS 1 2 0.5 1 2 0.5 1.0 h 1.0",
        "PARAM a 1 h 0",
    ];
    let alphabet: Vec<char> = "0123456789 .-eE+FLASERODMabcxyz#\t\u{e9}\u{4e2d}".chars().collect();
    let mut lines = Vec::new();
    let mut must_fail = BTreeSet::new();
    for i in 0..10_000 {
        let base = bases[(rng.next_u32() % bases.len() as u32) as usize];
        let line = match rng.next_u32() % 3 {
            0 => {
                // Truncated: a FLASER cut before its pose ends cannot parse.
                let cut = (rng.next_u32() as usize) % base.len();
                let cut = (0..=cut).rev().find(|&c| base.is_char_boundary(c)).unwrap_or(0);
                if base == FLASER_3 && tokens_left(base, cut) < 3 + 8 && cut > 0 {
                    must_fail.insert(i + 1);
                }
                String::from(&base[..cut])
            }
            1 => {
                // Mutated: a few characters replaced.
                let mut chars: Vec<char> = base.chars().collect();
                for _ in 0..1 + rng.next_u32() % 4 {
                    let k = (rng.next_u32() as usize) % chars.len();
                    chars[k] = alphabet[(rng.next_u32() as usize) % alphabet.len()];
                }
                chars.into_iter().collect()
            }
            _ => {
                // Random: starts with a lower-case letter, so never a message.
                let n = 1 + rng.next_u32() % 40;
                let mut s = String::from("x");
                s.extend((0..n).map(|_| alphabet[(rng.next_u32() as usize) % alphabet.len()]));
                must_fail.insert(i + 1);
                s
            }
        };
        lines.push(line);
    }
    let text = lines.join("\n");
    let log = parse_scan_log(&text, "fuzz.log", ScanFormat::Carmen, true).expect("some lines are good");
    let skipped: BTreeSet<usize> = log.skipped.iter().map(|s| s.line).collect();
    assert_eq!(skipped.len(), log.skipped.len(), "each bad line reported once");
    for n in &must_fail {
        assert!(skipped.contains(n), "line {n} ({:?}) not reported", lines[n - 1]);
    }
    // Every line is a scan, odometry, a TRUEPOS or PARAM, ignored, blank or reported.
    let mut accounted = 0usize;
    for (i, l) in lines.iter().enumerate() {
        let reported = skipped.contains(&(i + 1));
        let ok = parse_carmen_line(l).is_ok()
            && !matches!(parse_carmen_line(l), Ok(CarmenRecord::Laser { ref ranges, .. }) if ranges.is_empty());
        assert_eq!(ok, !reported, "line {}: {l:?}", i + 1);
        accounted += 1;
    }
    assert_eq!(accounted, 10_000);
    assert_eq!(log.lines, 10_000);
    assert!(log.skipped.iter().all(|s| !s.message.is_empty()));
    std::eprintln!(
        "fuzz: {} scans, {} odometry, {} ignored, {} reported bad, {} known-bad",
        log.scans.len(),
        log.odometry.len(),
        log.ignored,
        log.skipped.len(),
        must_fail.len()
    );
    // Strict mode stops at the first bad line and names it.
    let first = skipped.iter().next().copied().expect("some bad line");
    let err = parse_scan_log(&text, "fuzz.log", ScanFormat::Carmen, false).expect_err("strict");
    assert!(
        err.to_string().starts_with(&alloc::format!("fuzz.log:{first}: ")),
        "{err}"
    );
}
