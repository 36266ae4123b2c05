//! Embedded use of bug-core without `std`: a robot's control loop feeds its
//! own laser scan and pose to a [`Pilot`] and takes a [`Decision`] back — the
//! antenna, tentacle and decision blocks of the simulation, nothing else.
//!
//! `controller` below uses only `core` and `alloc`; it is the code a
//! `#![no_std]` firmware would hold (bug-core built with
//! `default-features = false`, as CI does for `thumbv7em-none-eabihf`). The
//! `main` around it stands in for the robot: a fake laser in front of a wall.
//!
//! Run with `cargo run -p bug-core --example embedded`.

mod controller {
    extern crate alloc;

    use alloc::vec::Vec;

    use bug_core::prelude::*;

    /// What the robot's motor controller is told for one cycle.
    #[derive(Debug, Clone, Copy, PartialEq)]
    pub enum Wheels {
        /// Rotate on the spot by this many radians (positive = left).
        Rotate(f64),
        /// Drive straight this far.
        Forward(f64),
        /// Drive along a circle: signed curvature (1/radius, positive =
        /// left) and path length.
        Curve(f64, f64),
        /// Stand still.
        Halt,
    }

    /// The robot's controller: a pilot toward a goal, fed once per scan.
    pub struct Controller {
        pilot: Pilot,
        params: Params,
        cycle: u64,
    }

    impl Controller {
        /// A controller running polyline Bug toward `goal` with `params`
        /// (the robot's own sizes, in the units of its odometry).
        pub fn new(params: Params, goal: Point) -> Result<Self, ParamError> {
            params.validate()?;
            Ok(Self {
                pilot: Pilot::new(AlgorithmKind::PolylineBug, &params, goal),
                params,
                cycle: 0,
            })
        }

        /// One control cycle: the laser's ranges (beam i at `angle_min +
        /// i·angle_increment` from the heading; anything at or beyond the
        /// sensor range, or not finite, is no return) and the pose from
        /// odometry in, a wheel command and the decision's events out.
        pub fn cycle(
            &mut self,
            pose: Pose,
            angle_min: f64,
            angle_increment: f64,
            ranges: Vec<f64>,
        ) -> (Wheels, Decision) {
            let scan = Scan::from_ranges(pose, angle_min, angle_increment, self.params.sensor_range, ranges);
            let decision = self.pilot.decide(self.cycle, pose, Some(&scan));
            self.cycle += 1;
            let step = self.params.step;
            let wheels = match decision.motion {
                _ if decision.finish.is_some() => Wheels::Halt,
                Motion::Stop => Wheels::Halt,
                Motion::Turn { angle } => {
                    let max = self.params.turn_per_step();
                    Wheels::Rotate(angle.clamp(-max, max))
                }
                Motion::Straight { distance } => Wheels::Forward(distance.min(step)),
                Motion::Arc { side, radius, distance } => Wheels::Curve(side.sign() / radius, distance.min(step)),
            };
            (wheels, decision)
        }
    }
}

use bug_core::prelude::*;
use controller::{Controller, Wheels};

/// A wall x = 300 across the way, 100 ≤ y ≤ 300, seen by a 180° laser of
/// 181 beams from `pose` (no return beyond 150).
fn fake_laser(pose: Pose) -> Vec<f64> {
    (0..181)
        .map(|i| {
            let a = pose.theta + (f64::from(i) - 90.0).to_radians();
            let r = (300.0 - pose.x) / a.cos();
            let y = pose.y + r * a.sin();
            if a.cos() > 1e-9 && (100.0..=300.0).contains(&y) && r < 150.0 {
                r
            } else {
                f64::INFINITY
            }
        })
        .collect()
}

fn main() -> Result<(), ParamError> {
    let params = Params {
        step: 1.0,
        ..Params::default()
    };
    let mut robot = Controller::new(params.clone(), Point::new(450.0, 200.0))?;
    let mut pose = Pose::new(150.0, 200.0, 0.0);
    for _ in 0..400 {
        let (wheels, decision) = robot.cycle(pose, -core::f64::consts::FRAC_PI_2, 1f64.to_radians(), fake_laser(pose));
        for e in &decision.events {
            println!("{e:?} in mode {}", decision.mode.name());
        }
        // The robot obeys: here, perfect odometry.
        pose = match wheels {
            Wheels::Rotate(a) => Pose::new(pose.x, pose.y, pose.theta + a),
            Wheels::Forward(d) => Pose::new(pose.x + d * pose.theta.cos(), pose.y + d * pose.theta.sin(), pose.theta),
            Wheels::Curve(..) | Wheels::Halt => break,
        };
    }
    println!(
        "after 400 cycles at ({:.1}, {:.1}), heading {:.1}°",
        pose.x,
        pose.y,
        pose.theta.to_degrees()
    );
    Ok(())
}
