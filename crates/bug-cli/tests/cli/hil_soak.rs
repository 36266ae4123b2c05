//! `bugsim hil` under load and abuse, on 127.0.0.1: 20 clients × 10 000
//! lines each at once — real episodes mixed with garbage, a line past the
//! 1 MiB cap and a scan past the beam cap — where every reply must belong to
//! the client that caused it; and a 50 MB line with no newline. The server's
//! memory is read from /proc/PID/status (Linux) and held to the bounds
//! below, which docs/cli.md states too.

use core::time::Duration;
use std::io::{BufRead, Write};
use std::time::Instant;

use serde_json::{Value, json};

use crate::hil::{Client, Server};

const CLIENTS: usize = 20;
const LINES_PER_CLIENT: usize = 10_000;
/// The server's line cap (bug-cli's `server::MAX_LINE`), restated.
const MAX_LINE: usize = 1 << 20;
/// The error for a scan past the server's beam cap (`protocol::MAX_RANGES`,
/// 16 384), restated.
const RANGES_ERROR: &str = "ranges: more than 16384 values";
/// A scan as wide as a line under the cap can be: 200 000 `null`s.
const WIDEST_SCAN: usize = 200_000;
/// Most the server's resident memory may grow over the soak, KiB.
const SOAK_RSS_GROWTH_KIB: u64 = 24 * 1024;
/// Most the server's peak resident memory may reach in the soak, KiB: 5 MiB
/// at start, and per client at most a 1 MiB line and 256 KiB of ranges.
const SOAK_PEAK_KIB: u64 = 40 * 1024;
/// Most the server's peak resident memory may reach while it reads a 50 MB
/// line, KiB: the line cap plus its buffers, not the line.
const LONG_LINE_PEAK_KIB: u64 = 16 * 1024;

/// `(VmRSS, VmHWM)` of process `pid` in KiB, from /proc/PID/status.
fn memory_kib(pid: u32) -> (u64, u64) {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).expect("/proc/PID/status");
    let field = |name: &str| {
        status
            .lines()
            .find_map(|l| l.strip_prefix(name))
            .and_then(|v| v.trim().trim_end_matches("kB").trim().parse::<u64>().ok())
            .unwrap_or_else(|| panic!("no {name} in {status}"))
    };
    (field("VmRSS:"), field("VmHWM:"))
}

/// A tiny deterministic generator (xorshift64), one per client.
struct Rand(u64);

impl Rand {
    fn below(&mut self, n: usize) -> usize {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 % n as u64) as usize
    }
}

/// A 19-beam 180° scan with no returns, from `pose` (or from the last pose
/// message when `None`).
fn empty_scan(pose: Option<[f64; 2]>, heading: f64, beams: usize) -> String {
    let mut m = json!({"type": "scan", "angle_min": -core::f64::consts::FRAC_PI_2,
        "angle_increment": core::f64::consts::PI / 18.0, "ranges": vec![Value::Null; beams]});
    if let Some([x, y]) = pose {
        m["pose"] = json!([x, y, heading]);
    }
    m.to_string()
}

fn xy(v: &Value) -> [f64; 2] {
    let a = v.as_array().expect("a point");
    [a[0].as_f64().expect("x"), a[1].as_f64().expect("y")]
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// One soak client: what it has sent and what it expects back.
struct Soaker {
    id: usize,
    client: Client,
    rng: Rand,
    /// Lines sent so far; the server's errors must name this client's count.
    lines: usize,
    episodes: usize,
    commands: usize,
    errors: usize,
    /// Whether the over-long line and the over-wide scan were sent.
    abused: bool,
}

/// One line to send and what it must get back.
enum Extra {
    /// Exactly one `error` whose message contains this.
    Error(Vec<u8>, &'static str),
    /// No reply (a blank line, a pose message).
    Silent(Vec<u8>),
}

impl Soaker {
    /// A line that is not a valid message for this episode.
    fn garbage(&mut self, pose: [f64; 2]) -> Extra {
        let valid = empty_scan(Some(pose), 0.0, 19);
        match self.rng.below(5) {
            0 => {
                let cut = 1 + self.rng.below(valid.len() - 1);
                Extra::Error(valid.as_bytes()[..cut].to_vec(), "bad message")
            }
            1 => {
                // Random bytes, some not UTF-8, never a newline.
                let n = 1 + self.rng.below(40);
                let mut bytes = vec![b'x'];
                bytes.extend((0..n).map(|_| [b'{', b'"', b':', b'1', 0xff, 0xc3, b'a'][self.rng.below(7)]));
                Extra::Error(bytes, "line")
            }
            2 => Extra::Error(
                br#"{"type":"hello","version":2,"goal":[0,0]}"#.to_vec(),
                "unsupported protocol version 2",
            ),
            3 => Extra::Error(
                br#"{"type":"scan","pose":[0,0,0],"angle_min":0,"angle_increment":0,"ranges":[]}"#.to_vec(),
                "ranges: 0 values",
            ),
            _ => Extra::Silent(b" \t".to_vec()),
        }
    }

    /// Sends `extras` and then `last` in one write, checks the extras'
    /// replies and returns `last`'s.
    fn exchange(&mut self, extras: &[Extra], last: &str) -> Value {
        let mut batch = Vec::new();
        for e in extras {
            let (Extra::Error(l, _) | Extra::Silent(l)) = e;
            batch.extend_from_slice(l);
            batch.push(b'\n');
        }
        batch.extend_from_slice(last.as_bytes());
        batch.push(b'\n');
        self.client.writer.write_all(&batch).expect("send");
        for e in extras {
            self.lines += 1;
            if let Extra::Error(_, want) = e {
                let r = self.client.recv();
                let msg = r["message"].as_str().unwrap_or("");
                let line = format!("line {}: ", self.lines);
                assert!(
                    r["type"] == "error" && msg.starts_with(&line) && msg.contains(want),
                    "client {} expected an error for its {line}{want}, got {r}",
                    self.id
                );
                self.errors += 1;
            }
        }
        self.lines += 1;
        self.client.recv()
    }

    /// One episode: hello with this client's own goal, then scans from the
    /// poses its commands give until the goal, with extras between them.
    fn episode(&mut self) {
        let e = self.episodes as f64;
        let heading = core::f64::consts::TAU * self.id as f64 / CLIENTS as f64 + 0.05 * e;
        let start = [50.0 * self.id as f64, 10.0 * e];
        let length = 20.0 + self.id as f64 + (self.episodes % 3) as f64;
        let goal = [start[0] + length * heading.cos(), start[1] + length * heading.sin()];
        let hello = json!({"type": "hello", "version": 1, "goal": goal}).to_string();
        let ready = self.exchange(&[], &hello);
        assert_eq!(ready["type"], "ready", "client {}: {ready}", self.id);
        assert!(
            dist(xy(&ready["goal"]), goal) < 1e-9,
            "client {}: {ready} for {goal:?}",
            self.id
        );
        let (mut pose, mut heading_now, mut seq) = (start, heading, 0u64);
        while self.lines < LINES_PER_CLIENT {
            let room = LINES_PER_CLIENT - self.lines - 1;
            let mut extras: Vec<Extra> = (0..self.rng.below(10).min(room)).map(|_| self.garbage(pose)).collect();
            // Once per client, late in the run: a line past the cap and a
            // scan past the beam cap.
            if !self.abused && self.lines > 5_000 && extras.len() + 2 <= room {
                self.abused = true;
                extras.push(Extra::Error(vec![b'z'; MAX_LINE + 999], "longer than 1048576 bytes"));
                let wide = empty_scan(Some(pose), 0.0, WIDEST_SCAN).into_bytes();
                assert!(wide.len() < MAX_LINE);
                extras.push(Extra::Error(wide, RANGES_ERROR));
            }
            // Sometimes the pose comes as odometry before a scan without one.
            let odometry = extras.len() < room && self.rng.below(4) == 0;
            if odometry {
                let m = json!({"type": "pose", "pose": [pose[0], pose[1], heading_now]});
                extras.push(Extra::Silent(m.to_string().into_bytes()));
            }
            let scan = empty_scan((!odometry).then_some(pose), heading_now, 19);
            let c = self.exchange(&extras, &scan);
            seq += 1;
            self.commands += 1;
            let id = self.id;
            assert!(
                c["type"] == "command" && c["seq"] == seq,
                "client {id}: scan {seq} got {c}"
            );
            let next = xy(&c["next_pose"]);
            assert!(dist(next, pose) <= 1.0 + 1e-9, "client {id}: a jump {pose:?} → {c}");
            assert!(
                dist(next, goal) <= dist(pose, goal) + 1e-9,
                "client {id}: away from its goal {goal:?}: {c}"
            );
            if c["outcome"] == "goal" {
                let points: Vec<[f64; 2]> = c["events"]
                    .as_array()
                    .expect("events")
                    .iter()
                    .filter(|e| e["type"] == "goal")
                    .map(|e| xy(&e["point"]))
                    .collect();
                assert!(
                    points.len() == 1 && dist(points[0], goal) < 1e-9,
                    "client {id}: goal event not at its goal {goal:?}: {c}"
                );
                self.episodes += 1;
                return;
            }
            assert!(seq < 200, "client {id}: no goal after {seq} scans: {c}");
            pose = next;
            heading_now = c["next_pose"][2].as_f64().expect("theta");
        }
    }
}

/// Runs one client to its 10 000 lines; returns (episodes, commands, errors).
fn soak_client(server: &Server, id: usize) -> (usize, usize, usize) {
    let mut s = Soaker {
        id,
        client: server.connect(),
        rng: Rand(0x9e37_79b9_7f4a_7c15 ^ (id as u64 + 1)),
        lines: 0,
        episodes: 0,
        commands: 0,
        errors: 0,
        abused: false,
    };
    while s.lines < LINES_PER_CLIENT {
        s.episode();
    }
    assert!(
        s.lines == LINES_PER_CLIENT && s.abused,
        "client {id}: {} lines",
        s.lines
    );
    (s.episodes, s.commands, s.errors)
}

#[test]
fn twenty_clients_of_ten_thousand_lines_each_get_only_their_own_replies() {
    let server = Server::start(&["--algo", "polyline-bug", "--set", "step=1"]);
    let before = memory_kib(server.pid());
    let t0 = Instant::now();
    let results: Vec<(usize, usize, usize)> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..CLIENTS)
            .map(|id| {
                let server = &server;
                scope.spawn(move || soak_client(server, id))
            })
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("a client failed"))
            .collect()
    });
    let elapsed = t0.elapsed();
    // The server frees a client's session when it sees the close; give the
    // last ones a moment.
    std::thread::sleep(Duration::from_millis(200));
    let after = memory_kib(server.pid());
    let (episodes, commands, errors) = results.iter().fold((0, 0, 0), |a, r| (a.0 + r.0, a.1 + r.1, a.2 + r.2));
    eprintln!(
        "hil soak: {CLIENTS} clients × {LINES_PER_CLIENT} lines in {:.1} s: {episodes} episodes to the goal, \
         {commands} commands, {errors} errors; server VmRSS {} → {} KiB, VmHWM {} KiB",
        elapsed.as_secs_f64(),
        before.0,
        after.0,
        after.1
    );
    for (id, r) in results.iter().enumerate() {
        assert!(r.0 >= 10 && r.2 > 2_000, "client {id}: {r:?}");
    }
    assert!(
        after.0 <= before.0 + SOAK_RSS_GROWTH_KIB,
        "VmRSS grew from {} to {} KiB",
        before.0,
        after.0
    );
    assert!(after.1 <= SOAK_PEAK_KIB, "VmHWM {} KiB", after.1);
    // Still serving after all that.
    let mut c = server.connect();
    let ready = c.ask(r#"{"type":"hello","version":1,"goal":[1,2]}"#);
    assert_eq!(ready["type"], "ready", "{ready}");
}

#[test]
fn a_fifty_megabyte_line_without_a_newline_gets_an_error_in_bounded_memory() {
    let server = Server::start(&["--algo", "polyline-bug"]);
    let before = memory_kib(server.pid());
    let mut c = server.connect();
    let mut writer = c.writer.try_clone().expect("clone");
    let feeder = std::thread::spawn(move || {
        let chunk = vec![b'x'; 1 << 16];
        for _ in 0..(50_000_000 / chunk.len() + 1) {
            writer.write_all(&chunk).expect("the server keeps reading");
        }
    });
    // The error comes as soon as the line passes the cap, while the rest
    // is still being sent.
    let err = c.recv();
    assert_eq!(err["type"], "error", "{err}");
    assert_eq!(
        err["message"],
        "line 1: longer than 1048576 bytes; skipped up to its newline"
    );
    feeder.join().expect("50 MB sent");
    // The line ends; the connection is still usable, counting it as line 1.
    c.send("");
    let ready = c.ask(r#"{"type":"hello","version":1,"goal":[10,20]}"#);
    assert_eq!(ready["type"], "ready", "{ready}");
    let bad = c.ask("nope");
    assert!(
        bad["message"].as_str().is_some_and(|m| m.starts_with("line 3: ")),
        "{bad}"
    );
    let after = memory_kib(server.pid());
    eprintln!(
        "hil 50 MB line: server VmRSS {} → {} KiB, VmHWM {} KiB",
        before.0, after.0, after.1
    );
    assert!(after.1 <= LONG_LINE_PEAK_KIB, "VmHWM {} KiB", after.1);
    let mut rest = String::new();
    c.writer.shutdown(std::net::Shutdown::Write).expect("shutdown");
    assert_eq!(c.reader.read_line(&mut rest).expect("eof"), 0, "{rest}");
}
