//! What a run leaves behind: its trace and its report.
//!
//! Entry points: [`Report`] (the summary: outcome, path length, hit and
//! leave points, minimum clearance) and [`Trace`] of [`TraceRow`]s (the
//! pose and mode of every traced cycle, [`Trace::to_csv`]).

use alloc::string::String;
use alloc::vec::Vec;

use crate::action::{Mode, Outcome};
use crate::geom::Pose;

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
