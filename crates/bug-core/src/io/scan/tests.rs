use super::*;

#[test]
fn json_lines_read_scans_poses_and_the_goal() {
    let text = r#"# a hand-written log
{"type":"hello","version":1,"goal":[5.0,6.0]}
{"pose":[1.0,2.0,0.5],"angle_min":-1.0,"angle_increment":0.5,"ranges":[1.0,null,3.5],"max_range":3.0,"time":0.1}
{"type":"pose","pose":[1.1,2.0,0.5],"extra":"ignored"}

{"type":"scan","pose":[1.2,2.0,0.5],"angle_min":-1.0,"angle_increment":0.5,"ranges":[2.0]}
"#;
    let log = parse_scan_log(text, "s.jsonl", ScanFormat::JsonLines, false).expect("log");
    assert_eq!(log.goal, Some(Point::new(5.0, 6.0)));
    assert_eq!((log.scans.len(), log.odometry.len(), log.lines), (2, 1, 6));
    let s = &log.scans[0];
    assert_eq!(
        (s.line, s.pose, s.max_range, s.timestamp),
        (3, Pose::new(1.0, 2.0, 0.5), Some(3.0), Some(0.1))
    );
    assert!(s.ranges[1].is_nan());
    // null and ≥ max range are no return: one point is left.
    let scan = s.to_scan(log.max_range_for(s, None));
    assert_eq!(scan.points.len(), 1);
    assert_eq!(log.odometry[0].line, 4);
    assert_eq!(log.scans[1].line, 6);
}

#[test]
fn json_errors_name_line_and_problem() {
    let cases = [
        (
            r#"{"pose":[1,2],"angle_min":0,"angle_increment":0,"ranges":[1]}"#,
            "bad JSON: invalid length 2",
        ),
        (
            r#"{"pose":[1,2,3],"angle_increment":0,"ranges":[1]}"#,
            "missing field `angle_min`",
        ),
        (
            r#"{"pose":[1,2,3],"angle_min":0,"angle_increment":0,"ranges":[]}"#,
            "at least one range",
        ),
        (r#"{"type":"laser"}"#, "unknown type 'laser'"),
        (r#"[{"pose":[1,2,3]}]"#, "found an array"),
        (
            r#"{"pose":[1,2,3],"angle_min":0,"angle_increment":0,"ranges":[1],"max_range":-1}"#,
            "max_range -1",
        ),
        (r#"{"pose":[1,2,3],"angle_min":0,"#, "bad JSON: EOF while parsing"),
    ];
    for (line, want) in cases {
        let text =
            alloc::format!("{{\"pose\":[0,0,0],\"angle_min\":0,\"angle_increment\":0,\"ranges\":[1]}}\n{line}\n");
        let err = parse_scan_log(&text, "e.jsonl", ScanFormat::JsonLines, false).expect_err(line);
        let msg = err.to_string();
        assert!(msg.starts_with("e.jsonl:2: ") && msg.contains(want), "{line}: {msg}");
        let log = parse_scan_log(&text, "e.jsonl", ScanFormat::JsonLines, true).expect("lenient");
        assert_eq!((log.scans.len(), log.skipped.len()), (1, 1));
    }
}

#[test]
fn csv_reads_a_header_and_empty_ranges() {
    let text = "x,y,theta,angle_min,angle_increment,r0,r1,r2\n\
                0,0,0,-1.5707963,1.5707963,1.0,,inf\n\
                # comment\n\
                1,0,3.14159,0,0.1,2.5\n";
    let log = parse_scan_log(text, "s.csv", ScanFormat::Csv, false).expect("csv");
    assert_eq!((log.scans.len(), log.ignored), (2, 1));
    let s = &log.scans[0];
    assert_eq!(s.ranges.len(), 3);
    assert!(s.ranges[1].is_nan() && s.ranges[2].is_infinite());
    assert_eq!(log.scans[1].line, 4);
    let bad = "0,0,0,0,0.1,1\n0,0,zero,0,0.1,1\n0,0,0,0,0.1\n";
    let err = parse_scan_log(bad, "b.csv", ScanFormat::Csv, false).expect_err("bad");
    assert_eq!(err.to_string(), "b.csv:2: theta (field 3) 'zero' is not a number");
    let log = parse_scan_log(bad, "b.csv", ScanFormat::Csv, true).expect("lenient");
    assert_eq!(log.skipped.iter().map(|s| s.line).collect::<Vec<_>>(), [2, 3]);
    assert!(log.skipped[1].message.contains("5 fields"));
}

#[test]
fn format_is_sniffed_from_the_first_line() {
    assert_eq!(sniff("# c\n{\"pose\":[0,0,0]}"), ScanFormat::JsonLines);
    assert_eq!(sniff("\nFLASER 1 1 0 0 0 0 0 0"), ScanFormat::Carmen);
    assert_eq!(sniff("0,0,0,0,0,1"), ScanFormat::Csv);
}

#[test]
fn max_range_prefers_the_flag_then_the_scan_then_the_log() {
    let mk = |r: f64| LoggedScan {
        line: 1,
        pose: Pose::new(0.0, 0.0, 0.0),
        angle_min: 0.0,
        angle_increment: 0.1,
        ranges: alloc::vec![1.0, r, f64::INFINITY],
        max_range: None,
        timestamp: None,
    };
    let mut log = ScanLog {
        scans: alloc::vec![mk(20.0), mk(81.83)],
        ..ScanLog::default()
    };
    assert!((log.saturation_range().expect("saturation") - 81.83 * 0.999).abs() < 1e-12);
    assert_eq!(log.max_range_for(&log.scans[0], None), f64::INFINITY);
    assert_eq!(log.max_range_for(&log.scans[0], Some(10.0)), 10.0);
    log.no_return = Some(50.0);
    assert_eq!(log.max_range_for(&log.scans[0], None), 50.0);
    let mut own = mk(1.0);
    own.max_range = Some(4.0);
    assert_eq!(log.max_range_for(&own, None), 4.0);
}
