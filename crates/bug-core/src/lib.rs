//! # bug-core — the engine of bugsim
//!
//! A `no_std` + `alloc` rebuild of the simulation platform of patent
//! CN 104020674 A: Bug-family obstacle avoidance for vehicles whose range
//! sensor sees less than 360°. Entry points: [`sim::Simulation`] runs a
//! [`params::Scenario`] and reports on it; [`sim::Pilot`] is its decision
//! half, for a robot that brings its own scans and poses; [`prelude`]
//! holds the types most users need.
//!
//! ## The seven blocks
//! The patent's seven Simulink blocks are seven modules with typed inputs
//! and outputs, run in this order each cycle:
//!
//! | module | patent block | in → out |
//! |---|---|---|
//! | [`maxrange`] | 传感器探测 sensor detection | pose, sensor, map → scan (ranges, obstacle points) |
//! | [`antenna`] | 虚拟触角探测 virtual antennae | pose, scan points, antennae → hit flags, nearest distances |
//! | [`tentacle`] | 转弯路径预测 turn-path prediction | pose, scan points, tentacles → free length, distance until clear |
//! | [`action`] | 行动决策 decision | perception, goal, algorithm state → motion, mode, events |
//! | [`drive`] | 车辆行驶定位 vehicle positioning | pose, motion, step → next pose |
//! | [`collision`] | 车身碰撞探测 body collision | pose, body, map → collided?, clearance |
//! | [`drawbot`] | 绘图 drawing | state → [`drawbot::Frame`], data only |
//!
//! ## Around them
//! - [`geom`] — poses, angles wrapped to (−π, π], the patent's similarity transform.
//! - [`map`] — the occupancy grid, its edits and its distance field.
//! - [`params`] — every parameter with its default and range; scenarios.
//! - [`algorithms`] — the Bug algorithms behind the [`action::Algorithm`] trait.
//! - [`sim`] — the loop that runs the blocks, its pilot, trace and report.
//! - [`mapping`] — scans taken at known poses fused into an occupancy grid.
//! - [`online`] — online sensing: the car plans on the map its own scans build.
//! - [`reach`] — can this body reach T at all, and its shortest path (EDT + A*).
//! - [`grid_bug2`] — the Robotics Toolbox's grid Bug2, a point robot cell to cell.
//! - [`io`] (feature `std`) — map files: pictures, Moving AI, ROS, scan logs.
//! - [`number`] — bounds on outside numbers, and printing them short.
//! - [`prelude`] — the types most users need, in one `use`.
//!
//! Frames: world X right, Y up, heading θ from +X in (−π, π]; image row 0
//! is the top of the map. Float maths go through `libm` everywhere, so a
//! scenario gives the same trace bit for bit natively, on a microcontroller
//! and in wasm.
//!
//! ```
//! use bug_core::prelude::*;
//!
//! let map = OccupancyGrid::new(640, 400, 1.0, Vector::zeros()).unwrap();
//! let mut params = Params::default();
//! params.step = 1.0;
//! let start = Pose::new(100.0, 200.0, 0.0);
//! let scenario = Scenario::with_walk(map, start, params, AlgorithmKind::GoToGoal).unwrap();
//! let report = Simulation::new(scenario).unwrap().run();
//! assert_eq!(report.outcome, Outcome::Goal);
//! assert!((report.path_length - 280.0).abs() < 1.0);
//! ```
#![no_std]
#![deny(unsafe_code)]
#![warn(missing_docs, missing_debug_implementations)]

extern crate alloc;
#[cfg(feature = "std")]
extern crate std;

pub mod action;
pub mod algorithms;
pub mod antenna;
pub mod collision;
pub mod drawbot;
pub mod drive;
pub mod geom;
pub mod grid_bug2;
#[cfg(feature = "std")]
pub mod io;
pub mod map;
pub mod mapping;
pub mod maxrange;
pub mod number;
pub mod online;
pub mod params;
pub mod reach;
pub mod sim;
pub mod tentacle;

/// The types most users need.
pub mod prelude {
    pub use crate::action::{Algorithm, Decision, Event, Mode, Needs, Outcome, Perception};
    pub use crate::drawbot::Frame;
    pub use crate::drive::Motion;
    pub use crate::geom::{Point, Pose, Side, SimilarityTransform, Vector};
    pub use crate::map::OccupancyGrid;
    pub use crate::maxrange::{Scan, SensorSpec};
    pub use crate::params::{AlgorithmKind, ParamError, Params, Scenario};
    pub use crate::sim::{Pilot, Report, Simulation, Trace};
}
