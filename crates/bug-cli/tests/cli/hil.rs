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
pub struct Server {
    child: Child,
    /// The address it listens on.
    pub addr: String,
    /// Its first stderr line, and the warning line after it when it
    /// listens beyond loopback.
    pub banner: String,
}

impl Server {
    /// Starts `bugsim hil --listen 127.0.0.1:0 ARGS` and reads its banner.
    pub fn start(args: &[&str]) -> Self {
        Self::start_on("127.0.0.1:0", args)
    }

    /// Starts `bugsim hil --listen LISTEN ARGS` and reads its banner.
    pub fn start_on(listen: &str, args: &[&str]) -> Self {
        let mut child = bugsim()
            .args(["hil", "--listen", listen])
            .args(args)
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .expect("bugsim hil starts");
        let mut err = BufReader::new(child.stderr.take().expect("stderr"));
        let mut banner = String::new();
        err.read_line(&mut banner).expect("banner");
        if banner.contains("reachable from other hosts") {
            err.read_line(&mut banner).expect("warning");
        }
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

    /// The server's process id (for /proc/PID/status).
    pub fn pid(&self) -> u32 {
        self.child.id()
    }

    /// A client connected to it, with a 30 s read timeout.
    pub fn connect(&self) -> Client {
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

/// One TCP client of a [`Server`].
pub struct Client {
    /// The buffered read half.
    pub reader: BufReader<TcpStream>,
    /// The write half.
    pub writer: TcpStream,
}

impl Client {
    /// Sends one line.
    pub fn send(&mut self, line: &str) {
        writeln!(self.writer, "{line}").expect("send");
    }

    /// Reads one reply line as JSON.
    pub fn recv(&mut self) -> Value {
        let mut line = String::new();
        self.reader.read_line(&mut line).expect("reply");
        serde_json::from_str(&line).unwrap_or_else(|e| panic!("{e}: {line:?}"))
    }

    /// Reads the server's last line, an `error`, and checks the connection
    /// is closed after it; returns its message.
    pub fn goodbye(&mut self) -> String {
        let last = self.recv();
        assert_eq!(last["type"], "error", "{last}");
        let mut rest = String::new();
        assert_eq!(self.reader.read_line(&mut rest).expect("closed"), 0, "{rest}");
        last["message"].as_str().unwrap_or_default().to_string()
    }

    /// Sends one line and reads one reply.
    pub fn ask(&mut self, line: &str) -> Value {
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

#[test]
fn a_client_past_max_clients_is_refused_with_one_line_and_its_place_is_freed() {
    let server = Server::start(&["--algo", "polyline-bug", "--max-clients", "2"]);
    assert!(server.banner.contains("at most 2 clients"), "{}", server.banner);
    let hello = r#"{"type":"hello","version":1,"goal":[40,20]}"#;
    let mut first = server.connect();
    let mut second = server.connect();
    assert_eq!(first.ask(hello)["type"], "ready");
    assert_eq!(second.ask(hello)["type"], "ready");
    assert_eq!(
        server.connect().goodbye(),
        "server full: 2 clients connected (--max-clients 2); try again later"
    );
    // The admitted clients are untouched; once one leaves, a newcomer gets
    // its place (as soon as the server has seen the close).
    assert_eq!(second.ask(hello)["type"], "ready");
    drop(first);
    let mut admitted = false;
    for _ in 0..100 {
        let mut c = server.connect();
        if c.ask(hello)["type"] == "ready" {
            admitted = true;
            break;
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    assert!(admitted, "no place freed after a client left");
}

#[test]
fn an_idle_client_is_told_and_closed() {
    let server = Server::start(&["--algo", "polyline-bug", "--idle-timeout", "1"]);
    assert!(server.banner.contains("idle timeout 1 s"), "{}", server.banner);
    let mut c = server.connect();
    assert_eq!(c.ask(r#"{"type":"hello","version":1,"goal":[40,20]}"#)["type"], "ready");
    assert_eq!(
        c.goodbye(),
        "nothing received for 1 s (--idle-timeout); closing the connection"
    );
}

#[test]
fn listening_beyond_loopback_needs_allow_remote_and_warns() {
    let t = tempfile::tempdir().expect("tempdir");
    assert_error(
        &run_in(t.path(), &["hil", "--algo", "polyline-bug", "--listen", "0.0.0.0:0"]),
        "--listen 0.0.0.0:0: 0.0.0.0 is not a loopback address; add --allow-remote",
    );
    let server = Server::start_on("0.0.0.0:0", &["--algo", "polyline-bug", "--allow-remote"]);
    let (banner, warning) = server.banner.split_once('\n').expect("two lines");
    assert!(banner.contains("reachable from other hosts"), "{banner}");
    assert!(
        warning.starts_with("bugsim hil: warning: 0.0.0.0:")
            && warning.contains("accepts clients from other hosts, and the protocol has no authentication"),
        "{warning}"
    );
}

#[test]
fn bad_server_flags_give_one_line_and_exit_2() {
    let t = tempfile::tempdir().expect("tempdir");
    let cases: [(&[&str], &str); 6] = [
        (&["--max-clients", "0"], "--max-clients 0: must be at least 1"),
        (&["--max-clients", "-3"], "invalid value '-3' for '--max-clients <N>'"),
        (
            &["--idle-timeout", "0"],
            "--idle-timeout 0: must be between 1 and 86400 seconds",
        ),
        (
            &["--idle-timeout", "86401"],
            "--idle-timeout 86401: must be between 1 and 86400 seconds",
        ),
        (&["--listen", "nonsense"], "--listen nonsense: not an ADDR:PORT"),
        (&["--stdio", "--max-clients", "3"], "cannot be used with"),
    ];
    for (args, want) in cases {
        let mut all = vec!["hil", "--algo", "polyline-bug"];
        all.extend_from_slice(args);
        assert_error(&run_in(t.path(), &all), want);
    }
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
