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

mod pilot;
mod report;

pub use pilot::Pilot;
pub use report::{Report, Trace, TraceRow};

use alloc::string::String;
use alloc::vec::Vec;

use crate::action::{Event, Mode, Outcome};
use crate::collision::{Body, body_clearance, body_collides};
use crate::drawbot::{DrawInput, Frame, draw};
use crate::drive::{DriveLimits, Motion, drive};
use crate::geom::{Point, Pose, distance};
use crate::map::OccupancyGrid;
use crate::mapping::MappingError;
use crate::maxrange::{RangeNoise, Scan, SensorSpec, scan};
use crate::online::OnlineMap;
use crate::params::{ParamError, Params, Scenario};

/// A running simulation of one scenario. Cloning snapshots it exactly.
///
/// ```
/// use bug_core::prelude::*;
///
/// // A 300 × 200 map with a 41 × 41 box between S and T.
/// let mut map = OccupancyGrid::new(300, 200, 1.0, Vector::zeros()).unwrap();
/// map.edit(|e| e.fill_rect(130, 80, 170, 120, true));
/// let params = Params { step: 1.0, ..Params::default() };
/// let (start, goal) = (Pose::new(50.0, 100.0, 0.0), Point::new(250.0, 100.0));
/// let scenario = Scenario::new(map, start, goal, params, AlgorithmKind::PolylineBug);
/// let mut sim = Simulation::new(scenario).unwrap().with_trace();
/// // One cycle at a time, as a GUI does (drawing `sim.frame()` in between).
/// while sim.step().is_none() {}
/// let report = sim.report();
/// assert_eq!(report.outcome, Outcome::Goal);
/// assert!(!report.hits.is_empty(), "the box was in the way");
/// assert!(report.min_clearance > 0.0, "never touched it");
/// assert_eq!(sim.trace().unwrap().rows.last().unwrap().step, report.steps);
/// ```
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
    /// This cycle's motion (the drawbot draws it when it is an arc).
    motion: Option<Motion>,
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
            motion: None,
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
        self.motion = decision.finish.is_none().then_some(decision.motion);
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
            motion: self.motion.map(|m| (m, self.pilot.tentacle_set().length)),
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

    /// A copy to resume from later (a replay's checkpoint): stepping it
    /// runs exactly the cycles this simulation runs from here, but its
    /// trail holds only the last point and it records no trace, so what a
    /// copy costs does not grow with the run (the map is shared, not
    /// copied). Takes `&mut self` only to lend the trail and the trace out
    /// while copying the rest; both are back when it returns.
    pub fn resumable_copy(&mut self) -> Self {
        let last = self.trail.last().copied();
        let trail = core::mem::take(&mut self.trail);
        let trace = self.trace.take();
        let mut copy = self.clone();
        self.trail = trail;
        self.trace = trace;
        copy.trail.extend(last);
        copy
    }

    /// The reference point's trail so far, from S (what [`Self::frame`]
    /// copies, without the copy).
    pub fn trail(&self) -> &[Point] {
        &self.trail
    }

    /// Hit points H so far.
    pub fn hits(&self) -> &[Point] {
        &self.hits
    }

    /// Leave points L so far.
    pub fn leaves(&self) -> &[Point] {
        &self.leaves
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::Vector;
    use crate::params::AlgorithmKind;

    /// A box between S and T, so the run hits, follows and leaves.
    fn boxed(algorithm: AlgorithmKind) -> Simulation {
        let mut map = OccupancyGrid::new(300, 200, 1.0, Vector::zeros()).expect("map");
        map.edit(|e| e.fill_rect(130, 80, 170, 120, true));
        let params = Params {
            step: 1.0,
            ..Params::default()
        };
        let (start, goal) = (Pose::new(50.0, 100.0, 0.0), Point::new(250.0, 100.0));
        let scenario = Scenario::new(map, start, goal, params, algorithm);
        Simulation::new(scenario).expect("valid").with_trace()
    }

    #[test]
    fn a_resumable_copy_runs_the_same_cycles_with_only_its_own_trail() {
        for kind in [
            AlgorithmKind::PolylineBug,
            AlgorithmKind::ArcBug,
            AlgorithmKind::TangentBug,
        ] {
            let mut sim = boxed(kind);
            for _ in 0..60 {
                sim.step();
            }
            let before = sim.trail().len();
            let mut copy = sim.resumable_copy();
            assert_eq!(sim.trail().len(), before, "{kind:?}: the original keeps its trail");
            assert!(sim.trace().is_some(), "and its trace");
            assert!(copy.trace().is_none());
            assert_eq!(
                copy.trail(),
                &sim.trail()[before - 1..],
                "{kind:?}: the copy keeps the last point"
            );
            let (a, b) = (sim.run(), copy.run());
            assert_eq!(a.outcome, Outcome::Goal, "{kind:?}");
            assert_eq!(
                (a.steps, a.path_length, a.final_pose),
                (b.steps, b.path_length, b.final_pose)
            );
            assert_eq!((a.hits, a.leaves, a.min_clearance), (b.hits, b.leaves, b.min_clearance));
            assert_eq!(
                copy.trail(),
                &sim.trail()[before - 1..],
                "{kind:?}: the same trail from there"
            );
        }
    }
}
