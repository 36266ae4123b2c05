//! `bugsim hil` and `bugsim hil-replay` end to end: a TCP client that sends
//! scans, garbage, disconnects and reconnects; the `--stdio` mode; 10,000
//! random lines through it; and the replay client on a hand-made and on the
//! real Intel log.

use core::time::Duration;
use std::io::{BufRead, BufReader, Read, Write};
use std::net::TcpStream;
use std::process::{Child, Stdio};

use crate::common::*;
use serde_json::{Value, json};

/// A running `bugsim hil --listen 127.0.0.1:0`, killed on drop.
struct Server {
    child: Child,
    addr: String,
    banner: String,
}

impl Server {
    fn start(args: &[&str]) -> Self {
        let mut child = bugsim()
            .args(["hil", "--listen", "127.0.0.1:0"])
            .args(args)
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .expect("bugsim hil starts");
        let mut err = BufReader::new(child.stderr.take().expect("stderr"));
        let mut banner = String::new();
        err.read_line(&mut banner).expect("banner");
        // Keep draining stderr so the server never blocks on it.
        std::thread::spawn(move || {
            let mut sink = String::new();
            let _ = err.read_to_string(&mut sink);
        });
        let addr = banner
            .split_whitespace()
            .skip_while(|w| *w != "on")
            .nth(1)
            .expect("address in the banner")
            .to_string();
        Self { child, addr, banner }
    }

    fn connect(&self) -> Client {
        let stream = TcpStream::connect(&self.addr).expect("connect");
        stream.set_read_timeout(Some(Duration::from_secs(30))).expect("timeout");
        stream.set_nodelay(true).expect("nodelay");
        Client {
            reader: BufReader::new(stream.try_clone().expect("clone")),
            writer: stream,
        }
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

struct Client {
    reader: BufReader<TcpStream>,
    writer: TcpStream,
}

impl Client {
    fn send(&mut self, line: &str) {
        writeln!(self.writer, "{line}").expect("send");
    }

    fn recv(&mut self) -> Value {
        let mut line = String::new();
        self.reader.read_line(&mut line).expect("reply");
        serde_json::from_str(&line).unwrap_or_else(|e| panic!("{e}: {line:?}"))
    }

    fn ask(&mut self, line: &str) -> Value {
        self.send(line);
        self.recv()
    }
}

/// A 180° scan of 181 beams, 1° apart, with a wall `ahead` units in front
/// (beams within ±20°), nothing elsewhere.
fn scan(pose: [f64; 3], ahead: f64) -> String {
    let ranges: Vec<Value> = (0..181)
        .map(|i| {
            let a = (i as f64 - 90.0).to_radians();
            if a.abs() <= 20f64.to_radians() {
                json!(ahead / a.cos())
            } else {
                Value::Null
            }
        })
        .collect();
    json!({"type": "scan", "pose": pose, "angle_min": -core::f64::consts::FRAC_PI_2,
        "angle_increment": 1f64.to_radians(), "ranges": ranges})
    .to_string()
}

/// A 180° scan of 181 beams from `pose` facing a wall x = `wall_x`,
/// 150 ≤ y ≤ 250, in the world.
fn scan_wall(pose: [f64; 3], wall_x: f64) -> String {
    let ranges: Vec<Value> = (0..181)
        .map(|i| {
            let a = pose[2] + (i as f64 - 90.0).to_radians();
            let r = (wall_x - pose[0]) / a.cos();
            let y = pose[1] + r * a.sin();
            if a.cos() > 1e-9 && (150.0..=250.0).contains(&y) {
                json!(r)
            } else {
                Value::Null
            }
        })
        .collect();
    json!({"type": "scan", "pose": pose, "angle_min": -core::f64::consts::FRAC_PI_2,
        "angle_increment": 1f64.to_radians(), "ranges": ranges})
    .to_string()
}

#[test]
fn a_tcp_client_gets_commands_errors_and_can_reconnect() {
    let server = Server::start(&["--algo", "polyline-bug", "--set", "step=1"]);
    assert!(server.banner.contains("loopback only"), "{}", server.banner);
    assert!(server.banner.contains("protocol v1"), "{}", server.banner);
    let mut c = server.connect();
    let ready = c.ask(r#"{"type":"hello","version":1,"goal":[400,200]}"#);
    assert_eq!(
        (ready["type"].as_str(), ready["algorithm"].as_str()),
        (Some("ready"), Some("polyline-bug"))
    );
    // Free way ahead: drive toward the goal.
    let cmd = c.ask(&scan([100.0, 200.0, 0.0], 1000.0));
    assert_eq!(
        (cmd["type"].as_str(), cmd["motion"].as_str()),
        (Some("command"), Some("straight"))
    );
    assert_eq!(cmd["speed"], 1.0);
    // Garbage gets an error naming the line; the session stays up.
    let err = c.ask("{\"type\":\"scan\",\"pose\":[1,2");
    assert_eq!(err["type"], "error");
    assert!(
        err["message"]
            .as_str()
            .is_some_and(|m| m.starts_with("line 3: bad message")),
        "{err}"
    );
    let err = c.ask("hello?");
    assert!(
        err["message"].as_str().is_some_and(|m| m.starts_with("line 4: ")),
        "{err}"
    );
    // A wall 40 ahead across the way: driven by its own next poses, the car
    // meets it at a hit point and never reaches it.
    let mut seen_hit = false;
    let mut pose = [300.0, 200.0, 0.0];
    for _ in 0..200 {
        let cmd = c.ask(&scan_wall(pose, 340.0));
        assert_eq!(cmd["type"], "command", "{cmd}");
        seen_hit |= cmd["events"]
            .as_array()
            .is_some_and(|e| e.iter().any(|e| e["type"] == "hit"));
        let next = cmd["next_pose"].as_array().expect("next_pose");
        pose = [
            next[0].as_f64().unwrap_or(0.0),
            next[1].as_f64().unwrap_or(0.0),
            next[2].as_f64().unwrap_or(0.0),
        ];
        assert!(pose[0] + 15.0 < 340.0, "the body reached the wall: {cmd}");
        if seen_hit {
            break;
        }
    }
    assert!(seen_hit, "no hit point at the wall");
    drop(c);
    // The server outlives the client; a new client starts afresh.
    let mut c = server.connect();
    let err = c.ask(&scan([100.0, 200.0, 0.0], 1000.0));
    assert!(
        err["message"].as_str().is_some_and(|m| m.contains("send hello first")),
        "{err}"
    );
    c.ask(r#"{"type":"hello","version":1,"goal":[400,200]}"#);
    let cmd = c.ask(&scan([100.0, 200.0, 0.0], 1000.0));
    assert_eq!(
        (cmd["motion"].as_str(), cmd["seq"].as_u64()),
        (Some("straight"), Some(1))
    );
}

#[test]
fn hello_with_a_start_gets_the_simulated_trajectory() {
    let default = map("default.png");
    let server = Server::start(&[
        "--algo",
        "polyline-bug",
        "--set",
        "step=1",
        "--map",
        default.to_str().expect("utf-8 path"),
    ]);
    let mut c = server.connect();
    let ready = c.ask(r#"{"type":"hello","version":1,"goal":[400,200],"start":[120,200,0]}"#);
    assert_eq!(ready["type"], "ready");
    let traj = c.recv();
    assert_eq!(
        (traj["type"].as_str(), traj["outcome"].as_str()),
        (Some("trajectory"), Some("goal")),
        "{traj}"
    );
    let poses = traj["poses"].as_array().expect("poses");
    assert!(poses.len() > 10 && poses.len() <= 2001, "{}", poses.len());
    assert_eq!(poses[0], json!([120.0, 200.0, 0.0]));
    let last = poses.last().and_then(Value::as_array).expect("last pose");
    let (x, y) = (last[0].as_f64().unwrap_or(0.0), last[1].as_f64().unwrap_or(0.0));
    assert!(
        ((x - 400.0).powi(2) + (y - 200.0).powi(2)).sqrt() <= 0.5,
        "ends at the goal: {last:?}"
    );
}

fn stdio(args: &[&str], input: &str) -> (String, String, Option<i32>) {
    let mut child = bugsim()
        .args(["hil", "--stdio"])
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("bugsim hil --stdio starts");
    let mut stdin = child.stdin.take().expect("stdin");
    let text = input.to_string();
    let feeder = std::thread::spawn(move || {
        let _ = stdin.write_all(text.as_bytes());
    });
    let out = child.wait_with_output().expect("runs");
    let _ = feeder.join();
    (stdout(&out), stderr(&out), out.status.code())
}

#[test]
fn stdio_speaks_the_same_protocol_and_ends_at_eof() {
    let input = format!(
        "{}\n{}\n\n{}\n{}\n",
        r#"{"type":"hello","version":1,"goal":[10,0]}"#,
        scan([0.0, 0.0, 0.0], 1000.0),
        r#"{"type":"pose","pose":[9.8,0,0]}"#,
        r#"{"type":"scan","angle_min":0,"angle_increment":0.1,"ranges":[null]}"#,
    );
    let (out, err, code) = stdio(&["--algo", "go-to-goal", "--set", "step=0.5"], &input);
    assert_eq!(code, Some(0), "{err}");
    let replies: Vec<Value> = out
        .lines()
        .map(|l| serde_json::from_str(l).expect("json line"))
        .collect();
    assert_eq!(replies.len(), 3, "{out}");
    assert_eq!(replies[0]["type"], "ready");
    assert_eq!(
        (replies[1]["motion"].as_str(), replies[1]["speed"].as_f64()),
        (Some("straight"), Some(0.5))
    );
    // The pose message stood in for the last scan's pose: 0.2 from the goal.
    assert_eq!(replies[2]["outcome"], "goal");
    assert_eq!(replies[2]["events"], json!([{"type": "goal", "point": [10.0, 0.0]}]));
}

#[test]
fn a_goal_that_leaves_the_world_once_scaled_is_an_error_not_null() {
    // 1e307 is finite, but times --scale 40 it is 4e308: infinite.
    let input = r#"{"type":"hello","version":1,"goal":[1e307,200]}"#.to_string() + "\n";
    let (out, err, code) = stdio(&["--algo", "polyline-bug", "--scale", "40"], &input);
    assert_eq!(code, Some(0), "{err}");
    let reply: Value = serde_json::from_str(out.trim()).expect("one json line");
    assert_eq!(reply["type"], "error", "{out}");
    assert_eq!(
        reply["message"],
        "line 1: goal x = 1e307 is beyond 1e9 world units at --scale 40"
    );
}

#[test]
fn ten_thousand_random_lines_over_stdio_each_get_an_error() {
    let mut state = 0x2545_f491_4f6c_dd1du64;
    let mut next = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state
    };
    let alphabet: Vec<char> = "{}[]\":,.-0123456789 abcehlnoprstyx".chars().collect();
    let valid = scan([1.0, 2.0, 0.0], 30.0);
    let mut input = String::from("{\"type\":\"hello\",\"version\":1,\"goal\":[50,50]}\n");
    let mut expected_errors = 0;
    for i in 0..10_000u64 {
        let line: String = if i % 2 == 0 {
            // Truncated scan messages: never a complete JSON object.
            let cut = 1 + (next() as usize) % (valid.len() - 1);
            valid[..cut].to_string()
        } else {
            // Random text that starts with a letter: never JSON.
            let n = 1 + (next() as usize) % 50;
            core::iter::once('x')
                .chain((0..n).map(|_| alphabet[(next() as usize) % alphabet.len()]))
                .collect()
        };
        input.push_str(&line);
        input.push('\n');
        expected_errors += 1;
    }
    // The session is still up after all that.
    input.push_str(&valid);
    input.push('\n');
    let (out, err, code) = stdio(&["--algo", "polyline-bug"], &input);
    assert_eq!(code, Some(0), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    let replies: Vec<Value> = out
        .lines()
        .map(|l| serde_json::from_str(l).expect("json line"))
        .collect();
    let errors: Vec<&Value> = replies.iter().filter(|r| r["type"] == "error").collect();
    assert_eq!(errors.len(), expected_errors);
    for (k, e) in errors.iter().enumerate() {
        let want = format!("line {}: ", k + 2);
        assert!(e["message"].as_str().is_some_and(|m| m.starts_with(&want)), "{e}");
    }
    assert_eq!(replies.last().map(|r| r["type"].clone()), Some(json!("command")));
}

#[test]
fn hil_replay_plays_a_log_and_prints_the_commands() {
    let server = Server::start(&["--algo", "polyline-bug", "--set", "step=1"]);
    let t = tempfile::tempdir().expect("tempdir");
    let mut log = String::from("{\"type\":\"hello\",\"goal\":[300.0,200.0]}\n");
    for k in 0..5 {
        log.push_str(&format!(
            "{{\"pose\":[{},200,0],\"angle_min\":-0.5,\"angle_increment\":0.5,\"ranges\":[90,null,90]}}\n",
            100 + k
        ));
    }
    write(t.path(), "log.jsonl", &log);
    let o = run_in(
        t.path(),
        &["hil-replay", "log.jsonl", "--connect", &server.addr, "--rate", "0"],
    );
    let out = assert_ok(&o);
    let lines: Vec<Value> = out.lines().map(|l| serde_json::from_str(l).expect("json")).collect();
    assert_eq!(lines.len(), 6, "{out}");
    assert_eq!(lines[0]["goal"], json!([300.0, 200.0]), "the log's hello sets the goal");
    assert!(lines[1..].iter().all(|l| l["type"] == "command"), "{out}");
    assert!(stderr(&o).contains("sent 5 scans"), "{}", stderr(&o));
    assert_error(
        &run_in(
            t.path(),
            &["hil-replay", "log.jsonl", "--connect", "127.0.0.1:1", "--rate", "0"],
        ),
        "cannot connect to 127.0.0.1:1",
    );
}

#[test]
fn hil_replay_plays_the_real_intel_log() {
    let Some(data) = shared_data("hil_replay_plays_the_real_intel_log") else {
        return;
    };
    // The log is in metres; --scale 40 runs the patent's parameters at
    // 2.5 cm per unit (a 0.75 m × 0.6 m car, a 3.75 m sensor).
    let server = Server::start(&["--algo", "polyline-bug", "--scale", "40", "--set", "step=2"]);
    let log = data.join("carmen/intel-corrected.log");
    let o = run_in(
        &data,
        &[
            "hil-replay",
            log.to_str().expect("utf-8 path"),
            "--connect",
            &server.addr,
            "--rate",
            "0",
            "--every",
            "10",
        ],
    );
    let out = assert_ok(&o);
    let commands = out.lines().filter(|l| l.contains("\"type\":\"command\"")).count();
    assert_eq!(commands, 91, "910 scans, every 10th");
    assert!(!out.contains("\"type\":\"error\""), "{out}");
    // Commands come back in metres: a turn of at most max_turn, or 5 cm.
    let first: Value = serde_json::from_str(out.lines().nth(1).expect("a command")).expect("json");
    assert_eq!(first["step"], 0.05, "{first}");
    assert_ne!(first["motion"], "stop", "{first}");
    println!("{}", stderr(&o));
}
