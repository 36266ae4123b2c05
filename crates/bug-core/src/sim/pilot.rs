//! The decision half of the loop, for a robot that senses and moves itself.
//!
//! Entry point: [`Pilot`] — [`Pilot::decide`] runs the antenna, tentacle and
//! action blocks on one pose and scan and returns the [`Decision`]; what
//! it needs next is [`Pilot::needs`].

use alloc::boxed::Box;
use alloc::vec::Vec;

use crate::action::{Algorithm, Decision, Needs, Perception};
use crate::algorithms;
use crate::antenna::{Antenna, AntennaReading, detect};
use crate::collision::Body;
use crate::geom::{Point, Pose};
use crate::maxrange::Scan;
use crate::params::{AlgorithmKind, Params};
use crate::tentacle::{TentaclePrediction, TentacleSet, predict};

/// The decision half of the loop: antenna → tentacle → action, fed with a
/// pose and a scan from anywhere (simulation or a real sensor).
///
/// A robot's control loop: read the laser and odometry, decide, command the
/// wheels, until the goal. Here a wall across the way stands in for the
/// laser and [`drive`](crate::drive::drive) for the wheels.
///
/// ```
/// use bug_core::prelude::*;
/// use bug_core::drive::{DriveLimits, drive};
/// use bug_core::geom::distance;
///
/// let params = Params { step: 1.0, ..Params::default() };
/// let goal = Point::new(450.0, 200.0);
/// let mut pilot = Pilot::new(AlgorithmKind::PolylineBug, &params, goal);
/// // The laser: 181 beams over 180°; a wall x = 300 for 100 ≤ y ≤ 300.
/// let laser = |pose: Pose| -> Vec<f64> {
///     (0..181)
///         .map(|i| {
///             let a = pose.theta + (f64::from(i) - 90.0).to_radians();
///             let r = (300.0 - pose.x) / a.cos();
///             let y = pose.y + r * a.sin();
///             let seen = a.cos() > 1e-9 && (100.0..=300.0).contains(&y);
///             if seen { r } else { f64::INFINITY }
///         })
///         .collect()
/// };
/// let wheels = DriveLimits { step: params.step, max_turn: params.turn_per_step() };
/// let mut pose = Pose::new(150.0, 200.0, 0.0);
/// let mut hits = Vec::new();
/// for cycle in 0..2000 {
///     if distance(pose.position(), goal) <= params.goal_tolerance {
///         break;
///     }
///     let beams = laser(pose);
///     let angle_min = -core::f64::consts::FRAC_PI_2;
///     let scan = Scan::from_ranges(pose, angle_min, 1f64.to_radians(), params.sensor_range, beams);
///     let decision = pilot.decide(cycle, pose, Some(&scan));
///     hits.extend(decision.events.iter().filter(|e| matches!(e, Event::Hit(_))));
///     assert!(decision.finish.is_none());
///     pose = drive(&pose, decision.motion, wheels).pose;
/// }
/// // The pilot met the wall (hit point H in front of it) and went round it.
/// assert!(matches!(hits.first(), Some(Event::Hit(h)) if h.x < 300.0));
/// assert!(distance(pose.position(), goal) <= params.goal_tolerance);
/// ```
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
        let algorithm = algorithms::create(kind, params);
        // An algorithm without a tentacle antenna never reads the set: an
        // empty one spares polyline Bug 16 tentacles of samples (23 KiB, a
        // quarter of a microcontroller's RAM budget).
        let tentacles = if algorithm.tentacle_antenna().is_some() {
            TentacleSet::from_params(params)
        } else {
            TentacleSet::new(
                params.min_turn_radius,
                params.rho,
                0,
                params.tentacle_length,
                params.tentacle_spacing,
            )
        };
        Self {
            algorithm,
            params: params.clone(),
            body: params.body(),
            tentacles,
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

    /// The tentacle set (empty for an algorithm without a tentacle antenna).
    pub fn tentacle_set(&self) -> &TentacleSet {
        &self.tentacles
    }

    /// The goal.
    pub fn goal(&self) -> Point {
        self.goal
    }
}
