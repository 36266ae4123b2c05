//! The hardware-in-the-loop line protocol, version 1 (docs/hil.md): one
//! JSON object per line each way. [`Session`] turns each client line into
//! its reply lines with bug-core's [`Pilot`] — the same antenna, tentacle and
//! decision blocks as the simulation.
//!
//! Units: the client speaks its own length unit (metres, say); the server
//! multiplies every incoming length by [`Config::scale`] k — the patent's
//! p_W = k·R(θ)·p_A + t_A with the client's frame as A — to reach the
//! parameters' units, and divides every outgoing length by k. Angles are
//! radians both ways.

use alloc::sync::Arc;

use bug_core::drive::{DriveLimits, drive};
use bug_core::geom::distance;
use bug_core::number::{MAX_WORLD_EXTENT, Short};
use bug_core::prelude::*;
use incoming::{ClientMessage, Hello, ScanMessage};
use serde::Serialize;

/// The protocol version this server speaks.
pub const VERSION: u32 = 1;
/// Most ranges accepted in one scan message: four times the densest 2-D
/// lidar scan (3 600 beams), and small enough that a scan of any valid
/// length fits the server's 1 MiB line even with 25-character numbers. It
/// bounds each scan's work too: arc Bug decides on 16 384 beams in about
/// 10 ms and 8 MB (dev profile), on 100 000 in 100 ms and 40 MB.
pub const MAX_RANGES: usize = 16_384;
/// Most poses in a `trajectory` reply.
const MAX_TRAJECTORY: usize = 2_000;

/// A message to the client.
#[derive(Debug, Serialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum Reply {
    /// The episode started.
    Ready {
        /// Protocol version.
        version: u32,
        /// Algorithm name.
        algorithm: &'static str,
        /// The goal.
        goal: [f64; 2],
        /// Path length per cycle.
        step: f64,
        /// Largest rotation per cycle, radians.
        max_turn: f64,
        /// Ranges at or beyond this are no return.
        sensor_range: f64,
    },
    /// The decision for one scan.
    Command(Command),
    /// The simulated run from the hello's `start` in the server's map.
    Trajectory {
        /// How the simulated run ended.
        outcome: &'static str,
        /// Its path length.
        path_length: f64,
        /// Poses [x, y, theta_rad], thinned to at most 2000.
        poses: Vec<[f64; 3]>,
    },
    /// A bad message; the connection stays up.
    Error {
        /// What was wrong, naming the line.
        message: String,
    },
}

/// One cycle's command.
#[derive(Debug, Serialize)]
pub struct Command {
    /// Scan number in this episode, from 1.
    pub seq: u64,
    /// `turn`, `straight`, `arc` or `stop`.
    pub motion: &'static str,
    /// Turning radius of an arc, else null.
    pub radius: Option<f64>,
    /// `left` or `right` for turns and arcs, else null.
    pub direction: Option<&'static str>,
    /// Heading change this cycle, radians (positive = left).
    pub angle: f64,
    /// Path length to drive this cycle (world units per cycle).
    pub speed: f64,
    /// The step: most path length per cycle.
    pub step: f64,
    /// The algorithm's mode (`go_to_goal`, `avoid_turn`, ...).
    pub mode: &'static str,
    /// Hit, leave and goal points reached this cycle.
    pub events: Vec<EventMessage>,
    /// Set once the episode has ended (`goal`, `unreachable`, ...).
    pub outcome: Option<&'static str>,
    /// Where the simulated car would be after this command, [x, y, theta_rad].
    pub next_pose: [f64; 3],
}

/// An event of a command.
#[derive(Debug, Serialize, PartialEq)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum EventMessage {
    /// Hit point H: boundary following starts.
    Hit {
        /// [x, y]
        point: [f64; 2],
    },
    /// Leave point L: boundary following ends.
    Leave {
        /// [x, y]
        point: [f64; 2],
    },
    /// The goal is reached.
    Goal {
        /// [x, y]
        point: [f64; 2],
    },
}

/// What a server session needs: the algorithm, its parameters and an
/// optional map for simulated trajectories.
#[derive(Debug, Clone)]
pub struct Config {
    /// The algorithm.
    pub algorithm: AlgorithmKind,
    /// Validated parameters.
    pub params: Params,
    /// Map for the `trajectory` reply, if the server was given one.
    pub map: Option<Arc<OccupancyGrid>>,
    /// Parameter units per client unit (1: the client speaks the
    /// parameters' units).
    pub scale: f64,
}

#[derive(Debug)]
struct Episode {
    pilot: Pilot,
    goal: Point,
    seq: u64,
    outcome: Option<Outcome>,
    odometry: Option<Pose>,
}

/// One client's conversation.
#[derive(Debug)]
pub struct Session {
    config: Config,
    episode: Option<Episode>,
    line: u64,
}

impl Session {
    /// A session with no episode yet.
    pub fn new(config: Config) -> Self {
        Self {
            config,
            episode: None,
            line: 0,
        }
    }

    /// The replies to one client line (none for blank lines and `pose`).
    pub fn handle(&mut self, text: &str) -> Vec<Reply> {
        self.line += 1;
        let t = text.trim();
        if t.is_empty() {
            return Vec::new();
        }
        let line = self.line;
        match ClientMessage::parse(t)
            .map_err(|e| json_problem(&e))
            .and_then(|m| self.dispatch(m))
        {
            Ok(replies) => replies,
            Err(problem) => vec![Reply::Error {
                message: format!("line {line}: {problem}"),
            }],
        }
    }

    fn dispatch(&mut self, message: ClientMessage) -> Result<Vec<Reply>, String> {
        match message {
            ClientMessage::Hello(h) => self.hello(h),
            ClientMessage::Scan(s) => self.scan(s).map(|c| vec![Reply::Command(c)]),
            ClientMessage::Pose(p) => {
                let pose = pose(p.pose, self.config.scale)?;
                let e = self.episode.as_mut().ok_or("no episode: send hello first")?;
                e.odometry = Some(pose);
                Ok(Vec::new())
            }
        }
    }

    fn hello(&mut self, h: Hello) -> Result<Vec<Reply>, String> {
        if h.version != VERSION {
            return Err(format!(
                "unsupported protocol version {} (this server speaks {VERSION})",
                h.version
            ));
        }
        let k = self.config.scale;
        let goal = Point::new(scaled("goal x", h.goal[0], k)?, scaled("goal y", h.goal[1], k)?);
        let start = h.start.map(|s| pose(s, k)).transpose()?;
        let p = &self.config.params;
        self.episode = Some(Episode {
            pilot: Pilot::new(self.config.algorithm, p, goal),
            goal,
            seq: 0,
            outcome: None,
            odometry: None,
        });
        let mut replies = vec![Reply::Ready {
            version: VERSION,
            algorithm: self.config.algorithm.name(),
            goal: [goal.x / k, goal.y / k],
            step: p.step / k,
            max_turn: p.turn_per_step(),
            sensor_range: p.sensor_range / k,
        }];
        if let (Some(start), Some(map)) = (start, &self.config.map) {
            replies.push(self.trajectory(map, start, goal));
        }
        Ok(replies)
    }

    fn trajectory(&self, map: &OccupancyGrid, start: Pose, goal: Point) -> Reply {
        let mut params = self.config.params.clone();
        params.trace_every = params.trace_every.max(10);
        let scenario = Scenario::new(map.clone(), start, goal, params, self.config.algorithm);
        let mut sim = match Simulation::new(scenario) {
            Ok(sim) => sim.with_trace(),
            Err(e) => {
                return Reply::Error {
                    message: format!("line {}: no trajectory: {e}", self.line),
                };
            }
        };
        let report = sim.run();
        let k = self.config.scale;
        let rows = sim.trace().map_or(&[][..], |t| &t.rows[..]);
        let every = rows.len().div_ceil(MAX_TRAJECTORY).max(1);
        let mut poses: Vec<[f64; 3]> = rows
            .iter()
            .step_by(every)
            .map(|r| [r.pose.x / k, r.pose.y / k, r.pose.theta])
            .collect();
        if let Some(last) = rows.last()
            && (rows.len() - 1) % every != 0
        {
            poses.push([last.pose.x / k, last.pose.y / k, last.pose.theta]);
        }
        Reply::Trajectory {
            outcome: report.outcome.name(),
            path_length: report.path_length / k,
            poses,
        }
    }

    fn scan(&mut self, s: ScanMessage) -> Result<Command, String> {
        let k = self.config.scale;
        let given = s.pose.map(|p| pose(p, k)).transpose()?;
        let angle_min = finite("angle_min", s.angle_min)?;
        let angle_increment = finite("angle_increment", s.angle_increment)?;
        if s.ranges.is_empty() || s.ranges.len() > MAX_RANGES {
            return Err(format!("ranges: {} values, expected 1 to {MAX_RANGES}", s.ranges.len()));
        }
        if let Some(m) = s.max_range
            && !(m.is_finite() && m > 0.0)
        {
            return Err(format!("max_range {m} must be positive"));
        }
        let p = &self.config.params;
        let e = self.episode.as_mut().ok_or("no episode: send hello first")?;
        let pose = given
            .or(e.odometry)
            .ok_or("scan without a pose, and no pose message before it")?;
        e.seq += 1;
        let limits = DriveLimits {
            step: p.step,
            max_turn: p.turn_per_step(),
        };
        let cutoff = s.max_range.map_or(p.sensor_range, |m| (m * k).min(p.sensor_range));
        let ranges = s.ranges.iter().map(|r| r.map_or(f64::NAN, |r| r * k)).collect();
        let scan = Scan::from_ranges(pose, angle_min, angle_increment, cutoff, ranges);
        let mut events = Vec::new();
        let decision = if e.outcome.is_some() {
            Decision::finish(e.outcome.unwrap_or(Outcome::Goal))
        } else if distance(pose.position(), e.goal) <= p.goal_tolerance {
            e.outcome = Some(Outcome::Goal);
            events.push(EventMessage::Goal {
                point: [e.goal.x / k, e.goal.y / k],
            });
            Decision::finish(Outcome::Goal)
        } else {
            let d = e.pilot.decide(e.seq - 1, pose, Some(&scan));
            e.outcome = d.finish;
            d
        };
        for ev in &decision.events {
            events.push(match *ev {
                Event::Hit(h) => EventMessage::Hit {
                    point: [h.x / k, h.y / k],
                },
                Event::Leave(l) => EventMessage::Leave {
                    point: [l.x / k, l.y / k],
                },
                // An event kind this protocol version does not carry.
                _ => continue,
            });
        }
        let motion = if decision.finish.is_some() {
            Motion::Stop
        } else {
            decision.motion
        };
        let next = drive(&pose, motion, limits);
        Ok(Command {
            seq: e.seq,
            motion: motion_name(motion),
            radius: match motion {
                Motion::Arc { radius, .. } => Some(radius / k),
                _ => None,
            },
            direction: match motion {
                Motion::Arc { side, .. } => Some(side.name()),
                Motion::Turn { angle } if angle > 0.0 => Some("left"),
                Motion::Turn { angle } if angle < 0.0 => Some("right"),
                _ => None,
            },
            angle: bug_core::geom::wrap_angle(next.pose.theta - pose.theta),
            speed: next.travelled / k,
            step: p.step / k,
            mode: if motion == Motion::Stop {
                Mode::Stopped.name()
            } else {
                decision.mode.name()
            },
            events,
            outcome: e.outcome.map(Outcome::name),
            next_pose: [next.pose.x / k, next.pose.y / k, next.pose.theta],
        })
    }
}

fn motion_name(m: Motion) -> &'static str {
    match m {
        Motion::Stop => "stop",
        Motion::Turn { .. } => "turn",
        Motion::Straight { .. } => "straight",
        Motion::Arc { .. } => "arc",
    }
}

fn finite(what: &str, v: f64) -> Result<f64, String> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!("{what} is not finite"))
    }
}

/// A client coordinate in parameter units (times `k`), checked after the
/// scaling: a finite coordinate can leave the world (or overflow) once
/// multiplied, and would then come back as `null` in the replies.
fn scaled(what: &str, v: f64, k: f64) -> Result<f64, String> {
    let world = finite(what, v)? * k;
    if world.abs() <= MAX_WORLD_EXTENT {
        Ok(world)
    } else {
        Err(format!(
            "{what} = {} is beyond {} world units at --scale {}",
            Short(v),
            Short(MAX_WORLD_EXTENT),
            Short(k)
        ))
    }
}

/// A client pose [x, y, θ] in parameter units (x and y times `k`).
fn pose(p: [f64; 3], k: f64) -> Result<Pose, String> {
    Ok(Pose::new(
        scaled("pose x", p[0], k)?,
        scaled("pose y", p[1], k)?,
        finite("pose theta", p[2])?,
    ))
}

/// serde_json's message, its "at line 1 column N" turned into a column.
fn json_problem(e: &serde_json::Error) -> String {
    let msg = e.to_string();
    match msg.rfind(" at line ") {
        Some(i) => format!("bad message: {} (column {})", &msg[..i], e.column()),
        None => format!("bad message: {msg}"),
    }
}

/// One reply as a JSON line (without the newline).
pub fn encode(reply: &Reply) -> String {
    serde_json::to_string(reply).unwrap_or_else(|e| {
        format!(
            r#"{{"type":"error","message":"cannot encode reply: {}"}}"#,
            e.to_string().replace('"', "'")
        )
    })
}

mod incoming;
#[cfg(test)]
mod tests;
