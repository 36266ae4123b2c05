use super::*;
use bug_core::maxrange::{SensorSpec, scan};
use serde_json::Value;

fn session(kind: AlgorithmKind, params: Params) -> Session {
    Session::new(Config {
        algorithm: kind,
        params,
        map: None,
        scale: 1.0,
    })
}

fn reply_json(r: &Reply) -> Value {
    serde_json::from_str(&encode(r)).expect("replies are JSON")
}

fn one(s: &mut Session, line: &str) -> Value {
    let replies = s.handle(line);
    assert_eq!(replies.len(), 1, "{line}: {replies:?}");
    reply_json(&replies[0])
}

fn scan_line(pose: [f64; 3], ranges: &[Option<f64>]) -> String {
    serde_json::json!({"type": "scan", "pose": pose, "angle_min": -1.0, "angle_increment": 0.5, "ranges": ranges})
        .to_string()
}

#[test]
fn hello_starts_an_episode_and_scans_get_commands() {
    let params = Params {
        step: 1.0,
        ..Params::default()
    };
    let mut s = session(AlgorithmKind::GoToGoal, params.clone());
    let early = one(&mut s, &scan_line([0.0, 0.0, 0.0], &[Some(1.0)]));
    assert_eq!(early["type"], "error");
    assert_eq!(early["message"], "line 1: no episode: send hello first");
    let ready = one(&mut s, r#"{"type":"hello","version":1,"goal":[3.0,0.0]}"#);
    assert_eq!(
        (ready["type"].as_str(), ready["algorithm"].as_str()),
        (Some("ready"), Some("go-to-goal"))
    );
    let c = one(&mut s, &scan_line([0.0, 0.0, 0.0], &[None, Some(500.0), Some(2.0)]));
    assert_eq!(c["type"], "command");
    assert_eq!(
        (c["motion"].as_str(), c["speed"].as_f64(), c["seq"].as_u64()),
        (Some("straight"), Some(1.0), Some(1))
    );
    assert!(c["radius"].is_null() && c["direction"].is_null());
    assert_eq!(c["next_pose"], serde_json::json!([1.0, 0.0, 0.0]));
    assert_eq!(c["mode"], "go_to_goal");
    // Goal straight left: a pure turn left by at most max_turn.
    let c = one(&mut s, &scan_line([3.0, -3.0, 0.0], &[Some(1.0)]));
    assert_eq!(
        (c["motion"].as_str(), c["direction"].as_str()),
        (Some("turn"), Some("left"))
    );
    assert!((c["angle"].as_f64().expect("angle") - params.turn_per_step()).abs() < 1e-12);
    assert_eq!(c["speed"], 0.0);
    // At the goal: stop with a goal event; later scans keep the outcome.
    let c = one(&mut s, &scan_line([3.0, 0.2, 0.0], &[Some(1.0)]));
    assert_eq!(
        (c["motion"].as_str(), c["outcome"].as_str()),
        (Some("stop"), Some("goal"))
    );
    assert_eq!(c["events"], serde_json::json!([{"type": "goal", "point": [3.0, 0.0]}]));
    let c = one(&mut s, &scan_line([9.0, 9.0, 0.0], &[Some(1.0)]));
    assert_eq!(
        (c["motion"].as_str(), c["outcome"].as_str()),
        (Some("stop"), Some("goal"))
    );
    assert_eq!(c["events"], serde_json::json!([]));
    // A new hello restarts the episode.
    one(&mut s, r#"{"type":"hello","version":1,"goal":[20.0,0.0]}"#);
    let c = one(&mut s, &scan_line([9.0, 0.0, 0.0], &[Some(1.0)]));
    assert_eq!((c["motion"].as_str(), c["seq"].as_u64()), (Some("straight"), Some(1)));
    assert!(c["outcome"].is_null());
}

#[test]
fn bad_messages_get_one_error_naming_the_problem() {
    let mut s = session(AlgorithmKind::GoToGoal, Params::default());
    assert!(s.handle("   ").is_empty());
    let cases = [
        (
            "{\"type\":\"hello\",\"version\":2,\"goal\":[1,2]}",
            "unsupported protocol version 2",
        ),
        ("{\"type\":\"hello\",\"goal\":[1,2]}", "missing field `version`"),
        ("{\"type\":\"warp\"}", "unknown variant `warp`"),
        ("{\"version\":1}", "missing field `type`"),
        ("not json", "bad message: expected"),
        (
            "{\"type\":\"scan\",\"pose\":[0,0,0],\"angle_min\":0,\"angle_increment\":0,\"ranges\":[]}",
            "ranges: 0 values",
        ),
        (
            "{\"type\":\"scan\",\"pose\":[0,0],\"angle_min\":0,\"angle_increment\":0,\"ranges\":[1]}",
            "invalid length 2",
        ),
        ("{\"type\":\"pose\",\"pose\":[0,0,0]}", "no episode"),
    ];
    for (k, (line, want)) in cases.iter().enumerate() {
        let e = one(&mut s, line);
        let msg = e["message"].as_str().expect("message");
        assert_eq!(e["type"], "error");
        assert!(
            msg.starts_with(&format!("line {}: ", k + 2)) && msg.contains(want),
            "{line}: {msg}"
        );
    }
    // A scan without a pose needs odometry first; a pose message has no
    // reply and stands in for the pose of the scans after it.
    one(&mut s, r#"{"type":"hello","version":1,"goal":[10,2]}"#);
    let bare = r#"{"type":"scan","angle_min":0,"angle_increment":0.1,"ranges":[null]}"#;
    let e = one(&mut s, bare);
    assert!(
        e["message"]
            .as_str()
            .is_some_and(|m| m.contains("no pose message before it")),
        "{e}"
    );
    assert!(s.handle(r#"{"type":"pose","pose":[1,2,0.0]}"#).is_empty());
    let c = one(&mut s, bare);
    assert_eq!(
        c["next_pose"],
        serde_json::json!([1.0 + Params::default().step, 2.0, 0.0])
    );
}

#[test]
fn commands_match_the_simulation_step_for_step() {
    // The same map, pose and scan give the same next pose as Simulation.
    let mut grid = OccupancyGrid::new(240, 120, 1.0, Vector::zeros()).expect("map");
    grid.edit(|e| e.fill_rect(100, 40, 130, 80, true));
    let params = Params {
        step: 1.0,
        ..Params::default()
    };
    for kind in AlgorithmKind::ALL.iter().copied() {
        // Off the box's axis: on it, left and right tie exactly and the
        // last bits of the ray directions (maxrange rotates them, a Scan
        // from ranges computes them) would pick the side.
        let start = Pose::new(30.0, 58.3, 0.0);
        let goal = Point::new(220.0, 58.3);
        let scenario = Scenario::new(grid.clone(), start, goal, params.clone(), kind);
        let Ok(sim) = Simulation::new(scenario) else {
            continue;
        };
        let mut sim = sim.with_trace();
        sim.run();
        let rows = sim.trace().expect("trace").rows.clone();
        let spec = SensorSpec::from_params(&params);
        let mut s = session(kind, params.clone());
        let hello = format!(r#"{{"type":"hello","version":1,"goal":[{},{}]}}"#, goal.x, goal.y);
        one(&mut s, &hello);
        let mut compared = 0;
        for w in rows.windows(2).take(400) {
            let sc = scan(&w[0].pose, &spec, &grid, None);
            let ranges: Vec<Option<f64>> = sc.ranges.iter().map(|&r| Some(r)).collect();
            let pose = [w[0].pose.x, w[0].pose.y, w[0].pose.theta];
            let line = serde_json::json!({"type": "scan", "pose": pose, "angle_min": sc.angle_min,
                "angle_increment": sc.angle_increment, "ranges": ranges})
            .to_string();
            let c = one(&mut s, &line);
            let next = [w[1].pose.x, w[1].pose.y, w[1].pose.theta];
            let got: Vec<f64> = c["next_pose"]
                .as_array()
                .expect("next_pose")
                .iter()
                .filter_map(Value::as_f64)
                .collect();
            let off = got.iter().zip(next).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
            assert!(off < 1e-9, "{} step {}: {got:?} vs {next:?}", kind.name(), w[0].step);
            compared += 1;
        }
        assert!(compared > 50, "{}: only {compared} steps", kind.name());
    }
}

/// A tiny deterministic generator (xorshift64*), so the test needs no crate.
struct Rand(u64);

impl Rand {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

#[test]
fn ten_thousand_random_and_truncated_lines_never_panic_and_bad_ones_are_reported() {
    let mut rng = Rand(0x9e37_79b9_7f4a_7c15);
    let mut s = session(AlgorithmKind::ALL[AlgorithmKind::ALL.len() - 1], Params::default());
    one(&mut s, r#"{"type":"hello","version":1,"goal":[300,200]}"#);
    let valid = [
        scan_line([100.0, 200.0, 0.3], &[Some(20.0), None, Some(1e3), Some(0.5)]),
        r#"{"type":"pose","pose":[1,2,3]}"#.to_string(),
        r#"{"type":"hello","version":1,"goal":[300,200],"start":[10,10,0]}"#.to_string(),
    ];
    let alphabet: Vec<char> = "{}[]\":,.-+eE0123456789 typescanposehelloranges\\\u{0}\u{e9}\u{1f600}"
        .chars()
        .collect();
    let (mut errors, mut must_fail, mut commands) = (0usize, 0usize, 0usize);
    for _ in 0..10_000 {
        let base = &valid[rng.below(valid.len())];
        let line: String = match rng.below(3) {
            0 => {
                let cut = (1..base.len())
                    .filter(|&c| base.is_char_boundary(c))
                    .nth(rng.below(base.len() - 1));
                base[..cut.unwrap_or(1)].to_string()
            }
            1 => {
                let mut chars: Vec<char> = base.chars().collect();
                for _ in 0..=rng.below(3) {
                    let k = rng.below(chars.len());
                    chars[k] = alphabet[rng.below(alphabet.len())];
                }
                chars.into_iter().collect()
            }
            _ => (0..1 + rng.below(60))
                .map(|_| alphabet[rng.below(alphabet.len())])
                .collect(),
        };
        let not_json = serde_json::from_str::<Value>(&line).is_err() && !line.trim().is_empty();
        let replies = s.handle(&line);
        let errs = replies.iter().filter(|r| matches!(r, Reply::Error { .. })).count();
        commands += replies.iter().filter(|r| matches!(r, Reply::Command(_))).count();
        assert!(errs <= 1, "{line:?}: {replies:?}");
        if not_json {
            must_fail += 1;
            assert_eq!(errs, 1, "{line:?} was not reported");
        }
        errors += errs;
        for r in &replies {
            let v = reply_json(r);
            assert!(v["type"].is_string());
        }
    }
    eprintln!("hil fuzz: {errors} errors ({must_fail} lines that were not JSON), {commands} commands");
    assert!(errors >= must_fail && must_fail > 5_000);
}

#[test]
fn scale_converts_client_units_both_ways() {
    // A client in metres, 40 parameter units per metre: the same decision
    // as a client in parameter units, its lengths divided by 40.
    let params = Params {
        step: 1.0,
        ..Params::default()
    };
    let mut units = session(AlgorithmKind::GoToGoal, params.clone());
    let mut metres = Session::new(Config {
        algorithm: AlgorithmKind::GoToGoal,
        params,
        map: None,
        scale: 40.0,
    });
    one(&mut units, r#"{"type":"hello","version":1,"goal":[400,200]}"#);
    let ready = one(&mut metres, r#"{"type":"hello","version":1,"goal":[10,5]}"#);
    assert_eq!(
        (ready["goal"].clone(), ready["step"].as_f64()),
        (serde_json::json!([10.0, 5.0]), Some(1.0 / 40.0))
    );
    let a = one(&mut units, &scan_line([100.0, 200.0, 0.0], &[Some(40.0)]));
    let b = one(&mut metres, &scan_line([2.5, 5.0, 0.0], &[Some(1.0)]));
    assert_eq!(a["motion"], b["motion"]);
    assert_eq!(b["speed"].as_f64(), a["speed"].as_f64().map(|s| s / 40.0));
    assert_eq!(b["next_pose"], serde_json::json!([101.0 / 40.0, 5.0, 0.0]));
}

#[test]
fn a_scan_may_have_max_ranges_ranges_and_one_more_is_refused_while_reading() {
    let mut s = session(AlgorithmKind::ArcBug, Params::default());
    one(&mut s, r#"{"type":"hello","version":1,"goal":[300,200]}"#);
    let full = scan_line([100.0, 200.0, 0.0], &vec![Some(20.0); MAX_RANGES]);
    let c = one(&mut s, &full);
    assert_eq!(
        (c["type"].as_str(), c["seq"].as_u64()),
        (Some("command"), Some(1)),
        "{c}"
    );
    // 200 000 values in under 1 MiB: refused where the 16 385th ends (5
    // characters a `null,`), not at the end of the line.
    let wide = scan_line([100.0, 200.0, 0.0], &vec![None; 200_000]);
    let e = one(&mut s, &wide);
    let msg = e["message"].as_str().expect("message");
    let head = "line 3: bad message: ranges: more than 16384 values (column ";
    let column: usize = msg
        .strip_prefix(head)
        .and_then(|c| c.strip_suffix(')'))
        .and_then(|c| c.parse().ok())
        .unwrap_or_else(|| panic!("{msg}"));
    let stop = wide.find("null").expect("ranges") + 16_385 * 5;
    assert!(column.abs_diff(stop) <= 5, "stopped at column {column}, not {stop}");
}
