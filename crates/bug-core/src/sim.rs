//! The simulation loop: the seven blocks run in the patent's order, once per
//! sensor reading, until the run ends.
//!
//! Entry points: [`Simulation`] (owns the state; [`Simulation::step`],
//! [`Simulation::run`], [`Simulation::frame`]), [`Report`], [`Trace`], and
//! [`Pilot`] — the sensing-to-decision half of the loop (antenna, tentacle,
//! action) that a real robot drives with its own scans and poses.
//!
//! One cycle: maxrange (scan at the current pose, only if the algorithm
//! needs it) → antenna → tentacle → action → drive → collision (on the new
//! pose) → goal / step-limit / stuck checks → drawbot on demand. No clock, no
//! global random state: the same scenario gives the same trace, bit for bit.

use alloc::boxed::Box;
use alloc::string::String;
use alloc::vec::Vec;

use crate::action::{Algorithm, Decision, Event, Mode, Needs, Outcome, Perception};
use crate::algorithms;
use crate::antenna::{Antenna, AntennaReading, detect};
use crate::collision::{Body, body_clearance, body_collides};
use crate::drawbot::{DrawInput, Frame, draw};
use crate::drive::{DriveLimits, Motion, drive};
use crate::geom::{Point, Pose, distance};
use crate::map::OccupancyGrid;
use crate::mapping::MappingError;
use crate::maxrange::{RangeNoise, Scan, SensorSpec, scan};
use crate::online::OnlineMap;
use crate::params::{AlgorithmKind, ParamError, Params, Scenario};
use crate::tentacle::{TentaclePrediction, TentacleSet, predict};

/// The decision half of the loop: antenna → tentacle → action, fed with a
/// pose and a scan from anywhere (simulation or a real sensor).
#[derive(Debug, Clone)]
pub struct Pilot {
    algorithm: Box<dyn Algorithm>,
    params: Params,
    body: Body,
    tentacles: TentacleSet,
    goal: Point,
    readings: Vec<AntennaReading>,
    predictions: Vec<TentaclePrediction>,
}

impl Pilot {
    /// A pilot running `kind` toward `goal`. Parameters are not validated
    /// here; [`Params::validate`] first.
    pub fn new(kind: AlgorithmKind, params: &Params, goal: Point) -> Self {
        Self {
            algorithm: algorithms::create(kind, params),
            params: params.clone(),
            body: params.body(),
            tentacles: TentacleSet::from_params(params),
            goal,
            readings: Vec::new(),
            predictions: Vec::new(),
        }
    }

    /// What the next [`Pilot::decide`] needs.
    pub fn needs(&self) -> Needs {
        self.algorithm.needs()
    }

    /// Runs antenna, tentacle and action blocks on one scan.
    pub fn decide(&mut self, step: u64, pose: Pose, scan: Option<&Scan>) -> Decision {
        let needs = self.algorithm.needs();
        let points: &[Point] = scan.map_or(&[], |s| &s.points);
        self.readings.clear();
        if needs.antennae || needs.tentacles {
            self.readings = detect(&pose, points, self.algorithm.antennae(), &self.body);
        }
        self.predictions.clear();
        if needs.tentacles
            && let Some(i) = self.algorithm.tentacle_antenna()
            && let Some(a) = self.algorithm.antennae().get(i)
        {
            let m = self.algorithm.tentacle_margin().max(0.0);
            let grown = Body::new(self.body.length + 2.0 * m, self.body.width + 2.0 * m);
            self.predictions = predict(&pose, points, &self.tentacles, &a.shape, &grown);
        }
        let perception = Perception {
            pose,
            goal: self.goal,
            step,
            scan,
            antennae: &self.readings,
            tentacles: &self.predictions,
            tentacle_set: &self.tentacles,
            params: &self.params,
        };
        self.algorithm.decide(&perception)
    }

    /// The algorithm's CLI name.
    pub fn algorithm_name(&self) -> &'static str {
        self.algorithm.name()
    }

    /// The algorithm's antennae.
    pub fn antennae(&self) -> &[Antenna] {
        self.algorithm.antennae()
    }

    /// The latest antenna readings.
    pub fn readings(&self) -> &[AntennaReading] {
        &self.readings
    }

    /// The latest tentacle predictions.
    pub fn predictions(&self) -> &[TentaclePrediction] {
        &self.predictions
    }

    /// The tentacle set.
    pub fn tentacle_set(&self) -> &TentacleSet {
        &self.tentacles
    }

    /// The goal.
    pub fn goal(&self) -> Point {
        self.goal
    }
}

/// One traced cycle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TraceRow {
    /// Cycle number after which this pose holds (0 = start).
    pub step: u64,
    /// Pose.
    pub pose: Pose,
    /// Mode of the cycle that led here.
    pub mode: Mode,
}

/// The recorded poses of a run, every `every`th cycle plus the last.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Trace {
    /// The rows, in order.
    pub rows: Vec<TraceRow>,
}

impl Trace {
    /// CSV with the header `step,x,y,theta_deg,mode`.
    pub fn to_csv(&self) -> String {
        use core::fmt::Write;
        let mut s = String::from("step,x,y,theta_deg,mode\n");
        for r in &self.rows {
            let _ = writeln!(
                s,
                "{},{},{},{},{}",
                r.step,
                r.pose.x,
                r.pose.y,
                r.pose.theta.to_degrees(),
                r.mode.name()
            );
        }
        s
    }
}

/// The summary of a run.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Report {
    /// How it ended.
    pub outcome: Outcome,
    /// Algorithm name.
    pub algorithm: String,
    /// Cycles run.
    pub steps: u64,
    /// Path length of the reference point.
    pub path_length: f64,
    /// Straight-line distance start → goal.
    pub straight_distance: f64,
    /// Hit points H, as [x, y].
    pub hits: Vec<[f64; 2]>,
    /// Leave points L, as [x, y].
    pub leaves: Vec<[f64; 2]>,
    /// Smallest distance between body and obstacle over the run (capped at
    /// the sensor range).
    pub min_clearance: f64,
    /// Final pose as [x, y, theta_deg].
    pub final_pose: [f64; 3],
    /// Online sensing only: share of the map's cells the car's scans
    /// revealed, in [0, 1] (see [`crate::online`]).
    #[cfg_attr(feature = "serde", serde(default, skip_serializing_if = "Option::is_none"))]
    pub revealed: Option<f64>,
}

/// A running simulation of one scenario. Cloning snapshots it exactly.
#[derive(Debug, Clone)]
pub struct Simulation {
    scenario: Scenario,
    pilot: Pilot,
    sensor: SensorSpec,
    noise: Option<RangeNoise>,
    limits: DriveLimits,
    body: Body,
    pose: Pose,
    steps: u64,
    path_length: f64,
    hits: Vec<Point>,
    leaves: Vec<Point>,
    collision: Option<Point>,
    min_clearance: f64,
    mode: Mode,
    tentacle: Option<usize>,
    last_scan: Option<Scan>,
    trail: Vec<Point>,
    trace: Option<Trace>,
    outcome: Option<Outcome>,
    still_steps: u64,
    online: Option<OnlineMap>,
}

/// Trail points closer than this to the previous one are not kept.
const TRAIL_SPACING: f64 = 0.5;

impl Simulation {
    /// Validates the scenario and sets the car at its start.
    pub fn new(scenario: Scenario) -> Result<Self, ParamError> {
        scenario.validate()?;
        let p = &scenario.params;
        let pilot = Pilot::new(scenario.algorithm, p, scenario.goal);
        let noise = (p.range_noise > 0.0).then(|| RangeNoise::new(p.range_noise, p.noise_seed));
        let body = p.body();
        let start = scenario.start;
        let min_clearance = body_clearance(&start, &body, &scenario.map, p.sensor_range);
        Ok(Self {
            sensor: SensorSpec::from_params(p),
            limits: DriveLimits {
                step: p.step,
                max_turn: p.turn_per_step(),
            },
            noise,
            body,
            pose: start,
            steps: 0,
            path_length: 0.0,
            hits: Vec::new(),
            leaves: Vec::new(),
            collision: None,
            min_clearance,
            mode: Mode::Align,
            tentacle: None,
            last_scan: None,
            trail: alloc::vec![start.position()],
            trace: None,
            outcome: None,
            still_steps: 0,
            online: None,
            pilot,
            scenario,
        })
    }

    /// Records a trace from now on (every `params.trace_every` cycles).
    pub fn with_trace(mut self) -> Self {
        self.trace = Some(Trace {
            rows: alloc::vec![TraceRow {
                step: self.steps,
                pose: self.pose,
                mode: self.mode,
            }],
        });
        self
    }

    /// Online sensing from now on: the car starts knowing nothing and its
    /// decisions see only the map built from its own scans (see
    /// [`crate::online`]); the report then carries the revealed share.
    pub fn with_online(mut self) -> Result<Self, MappingError> {
        self.online = Some(OnlineMap::new(&self.scenario.map, &self.sensor)?);
        Ok(self)
    }

    /// Runs one cycle; returns the outcome once the run has ended.
    pub fn step(&mut self) -> Option<Outcome> {
        if self.outcome.is_some() {
            return self.outcome;
        }
        let p = &self.scenario.params;
        if distance(self.pose.position(), self.scenario.goal) <= p.goal_tolerance {
            return self.finish(Outcome::Goal);
        }
        if self.steps >= p.max_steps {
            return self.finish(Outcome::StepLimit);
        }
        let needs = self.pilot.needs();
        if needs.scan || needs.antennae || needs.tentacles || self.online.is_some() {
            self.last_scan = Some(scan(&self.pose, &self.sensor, &self.scenario.map, self.noise.as_mut()));
        }
        let perceived = match (self.online.as_mut(), self.last_scan.as_ref()) {
            (Some(online), Some(s)) => Some(online.sense(s, &self.sensor)),
            (_, s) => s,
        };
        let decision = self.pilot.decide(self.steps, self.pose, perceived);
        self.mode = decision.mode;
        self.tentacle = decision.tentacle;
        for e in &decision.events {
            match *e {
                Event::Hit(h) => self.hits.push(h),
                Event::Leave(l) => self.leaves.push(l),
            }
        }
        if let Some(o) = decision.finish {
            return self.finish(o);
        }
        let moved = drive(&self.pose, decision.motion, self.limits);
        let before = self.pose;
        self.pose = moved.pose;
        self.path_length += moved.travelled;
        self.steps += 1;
        let p = &self.scenario.params;
        if self.pose == before {
            self.still_steps += 1;
        } else {
            self.still_steps = 0;
        }
        if let Some(last) = self.trail.last()
            && distance(*last, self.pose.position()) >= TRAIL_SPACING
        {
            self.trail.push(self.pose.position());
        }
        if let Some(t) = self.trace.as_mut()
            && self.steps.is_multiple_of(p.trace_every)
        {
            t.rows.push(TraceRow {
                step: self.steps,
                pose: self.pose,
                mode: self.mode,
            });
        }
        if body_collides(&self.pose, &self.body, &self.scenario.map) {
            self.collision = Some(self.pose.position());
            self.min_clearance = 0.0;
            return self.finish(Outcome::Collision);
        }
        let cap = self.min_clearance;
        self.min_clearance = body_clearance(&self.pose, &self.body, &self.scenario.map, cap);
        if distance(self.pose.position(), self.scenario.goal) <= p.goal_tolerance {
            return self.finish(Outcome::Goal);
        }
        if decision.motion == Motion::Stop || self.still_steps >= p.stuck_steps {
            return self.finish(Outcome::Stuck);
        }
        None
    }

    fn finish(&mut self, outcome: Outcome) -> Option<Outcome> {
        self.outcome = Some(outcome);
        self.mode = Mode::Stopped;
        if let Some(t) = self.trace.as_mut()
            && t.rows.last().is_none_or(|r| r.step != self.steps)
        {
            t.rows.push(TraceRow {
                step: self.steps,
                pose: self.pose,
                mode: self.mode,
            });
        }
        self.trail.push(self.pose.position());
        Some(outcome)
    }

    /// Runs until the run ends and returns its report.
    pub fn run(&mut self) -> Report {
        while self.step().is_none() {}
        self.report()
    }

    /// The report so far (outcome `step_limit` while still running).
    pub fn report(&self) -> Report {
        let pair = |p: &Point| [p.x, p.y];
        Report {
            outcome: self.outcome.unwrap_or(Outcome::StepLimit),
            algorithm: String::from(self.pilot.algorithm_name()),
            steps: self.steps,
            path_length: self.path_length,
            straight_distance: self.scenario.straight_distance(),
            hits: self.hits.iter().map(pair).collect(),
            leaves: self.leaves.iter().map(pair).collect(),
            min_clearance: self.min_clearance,
            final_pose: [self.pose.x, self.pose.y, self.pose.theta.to_degrees()],
            revealed: self.online.as_ref().map(OnlineMap::revealed_share),
        }
    }

    /// The drawing block's output for the current state.
    pub fn frame(&self) -> Frame {
        let readings = self.pilot.readings();
        draw(&DrawInput {
            step: self.steps,
            pose: self.pose,
            mode: self.mode,
            body: &self.body,
            antennae: self.pilot.antennae(),
            readings,
            tentacle: self.tentacle.map(|i| (self.pilot.tentacle_set(), i)),
            scan_points: self.last_scan.as_ref().map_or(&[], |s| &s.points),
            trail: &self.trail,
            start: self.scenario.start,
            goal: self.scenario.goal,
            hits: &self.hits,
            leaves: &self.leaves,
            collision: self.collision,
            outcome: self.outcome,
        })
    }

    /// The recorded trace, if tracing.
    pub fn trace(&self) -> Option<&Trace> {
        self.trace.as_ref()
    }

    /// Current pose.
    pub fn pose(&self) -> Pose {
        self.pose
    }

    /// Cycles run so far.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// Path length so far.
    pub fn path_length(&self) -> f64 {
        self.path_length
    }

    /// Mode of the last cycle.
    pub fn mode(&self) -> Mode {
        self.mode
    }

    /// The outcome, once the run has ended.
    pub fn outcome(&self) -> Option<Outcome> {
        self.outcome
    }

    /// The scenario being run.
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    /// The map.
    pub fn map(&self) -> &OccupancyGrid {
        &self.scenario.map
    }

    /// The parameters.
    pub fn params(&self) -> &Params {
        &self.scenario.params
    }

    /// The last scan, if one was taken.
    pub fn last_scan(&self) -> Option<&Scan> {
        self.last_scan.as_ref()
    }

    /// The built map, when sensing online.
    pub fn online(&self) -> Option<&OnlineMap> {
        self.online.as_ref()
    }

    /// The pilot (latest readings and predictions).
    pub fn pilot(&self) -> &Pilot {
        &self.pilot
    }
}
