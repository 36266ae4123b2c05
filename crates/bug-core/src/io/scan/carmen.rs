//! CARMEN laser logs: the text log format of the CARMEN robot navigation
//! toolkit, in which the Radish data sets (Intel Research Lab, ACES, CSAIL)
//! are published.
//!
//! Entry points: [`parse_carmen_line`] (one line, for streaming and tests)
//! and, through [`super::load_scan_log`], whole files. One message
//! per line, its first word the message name; `#` starts a comment.
//! - `FLASER n r₁ … rₙ x y θ odom_x odom_y odom_θ [ipc_time host logger_time]`:
//!   the front laser in the old format. Beam geometry is not stored; as in
//!   CARMEN's own reader, beam i lies at −90° + i·fov/(n − 1) with fov 180°
//!   (179° for n = 180, 179.5° for 360, 100° for 401, 99.75° for 400).
//! - `ROBOTLASER1 type start_angle fov resolution max_range accuracy
//!   remission_mode n r₁ … rₙ m e₁ … eₘ laser_x laser_y laser_θ robot_x
//!   robot_y robot_θ [tv rv forward_safety side_safety turn_axis ipc_time host
//!   logger_time]`: the front laser in the new format, with its geometry.
//! - `ODOM x y θ tv rv accel [ipc_time host logger_time]`: odometry.
//! - `TRUEPOS true_x true_y true_θ odom_x odom_y odom_θ [...]`: a corrected
//!   (ground-truth) pose beside the odometry pose of the same instant.
//! - `PARAM name value [...]`: `robot_front_laser_max` gives the max range
//!   ([`ScanLog::no_return`](super::ScanLog::no_return)); without
//!   it, the log's saturation value (its largest reading) stands in.
//!
//! Each scan takes the laser's own pose fields (x y θ of FLASER, laser_x
//! laser_y laser_θ of ROBOTLASER1). Pose-corrected logs (the `-corrected`
//! Radish files) already hold the corrected pose there. A log with `TRUEPOS`
//! lines is the other, corrected-pose variant: every later scan is moved by
//! the correction truth ∘ odom⁻¹ of the latest `TRUEPOS`. The messages in
//! [`UNUSED_MESSAGES`] (`NEFF`, `SYNC`, rear lasers, raw lasers, ...) are
//! counted in [`ScanLog::ignored`](super::ScanLog::ignored); any
//! other name is a bad line, so a line cut short inside its name is caught.

use alloc::string::{String, ToString};
use alloc::vec::Vec;
use core::f64::consts::PI;

use super::{Collector, LoggedScan, MAX_BEAMS, OdometryRecord, check_beams, finite, finite_pose};
use crate::geom::{Point, Pose};
use crate::io::IoError;

/// One parsed line of a CARMEN log.
#[derive(Debug, Clone, PartialEq)]
pub enum CarmenRecord {
    /// An empty or comment line.
    Blank,
    /// A front-laser scan (`FLASER` or `ROBOTLASER1`).
    Laser {
        /// The laser's pose.
        pose: Pose,
        /// Angle of beam 0 relative to the laser's heading, radians.
        angle_min: f64,
        /// Angle between beams, radians.
        angle_increment: f64,
        /// Ranges, metres.
        ranges: Vec<f64>,
        /// The laser's max range, when the line gives one.
        max_range: Option<f64>,
        /// IPC timestamp, when present.
        timestamp: Option<f64>,
    },
    /// An `ODOM` reading.
    Odometry {
        /// The odometry pose.
        pose: Pose,
        /// IPC timestamp, when present.
        timestamp: Option<f64>,
    },
    /// A `TRUEPOS` pair.
    TruePose {
        /// The true (corrected) pose.
        truth: Pose,
        /// The odometry pose of the same instant.
        odometry: Pose,
    },
    /// A `PARAM` line.
    Param {
        /// Parameter name.
        name: String,
        /// Its value, as written.
        value: String,
    },
    /// A well-formed line of a message type this reader does not use.
    Other,
}

/// CARMEN messages that are well formed but carry nothing this reader uses
/// (rear and raw lasers, GMapping's `NEFF`, sensors other than the laser).
pub const UNUSED_MESSAGES: &[&str] = &[
    "SYNC",
    "NEFF",
    "RLASER",
    "LASER3",
    "LASER4",
    "LASER5",
    "RAWLASER1",
    "RAWLASER2",
    "RAWLASER3",
    "RAWLASER4",
    "RAWLASER5",
    "ROBOTLASER0",
    "ROBOTLASER2",
    "REMISSIONFLASER",
    "REMISSIONRLASER",
    "SONAR",
    "BUMPER",
    "IMU",
    "GPSNMEAGGA",
    "GPSNMEARMC",
    "VECTORMOVE",
    "ROBOTVELOCITY",
    "BASEVELOCITY",
];

/// Whether `token` looks like a CARMEN message name (`FLASER`, `ROBOTLASER1`).
pub fn is_message_name(token: &str) -> bool {
    token.chars().next().is_some_and(|c| c.is_ascii_uppercase())
        && token
            .chars()
            .all(|c| c.is_ascii_uppercase() || c.is_ascii_digit() || c == '_')
}

/// Field of view of an old-format `FLASER` of `n` beams, as CARMEN's
/// `carmen_laser_get_fov`.
pub fn flaser_fov(n: usize) -> f64 {
    match n {
        180 => PI / 180.0 * 179.0,
        360 => PI / 180.0 * 179.5,
        401 => PI / 180.0 * 100.0,
        400 => PI / 100.0 * 99.75,
        _ => PI,
    }
}

/// Parses one line of a CARMEN log.
pub fn parse_carmen_line(line: &str) -> Result<CarmenRecord, String> {
    let t = line.trim();
    if t.is_empty() || t.starts_with('#') {
        return Ok(CarmenRecord::Blank);
    }
    let tokens: Vec<&str> = t.split_whitespace().collect();
    let name = tokens[0];
    match name {
        "FLASER" => flaser(&tokens),
        "ROBOTLASER1" => robotlaser(&tokens),
        "ODOM" => {
            fields(&tokens, 7, 10)?;
            Ok(CarmenRecord::Odometry {
                pose: pose_at(&tokens, 1)?,
                timestamp: timestamp(&tokens, 7)?,
            })
        }
        "TRUEPOS" => {
            fields(&tokens, 7, 10)?;
            Ok(CarmenRecord::TruePose {
                truth: pose_at(&tokens, 1)?,
                odometry: pose_at(&tokens, 4)?,
            })
        }
        "PARAM" => {
            fields(&tokens, 3, 6)?;
            Ok(CarmenRecord::Param {
                name: tokens[1].to_string(),
                value: tokens[2].to_string(),
            })
        }
        _ if UNUSED_MESSAGES.contains(&name) => Ok(CarmenRecord::Other),
        _ if is_message_name(name) => Err(alloc::format!("unknown CARMEN message '{}'", clip(name))),
        _ => Err(alloc::format!(
            "'{}' is not a CARMEN message name (FLASER, ROBOTLASER1, ODOM, ...)",
            clip(name)
        )),
    }
}

fn flaser(tokens: &[&str]) -> Result<CarmenRecord, String> {
    let n = count(tokens, 1, "FLASER reading count")?;
    fields(tokens, n + 8, n + 11)?;
    let ranges = numbers(&tokens[2..2 + n], "range")?;
    let fov = flaser_fov(n);
    Ok(CarmenRecord::Laser {
        pose: pose_at(tokens, 2 + n)?,
        angle_min: -PI / 2.0,
        angle_increment: if n > 1 { fov / (n - 1) as f64 } else { 0.0 },
        ranges,
        max_range: None,
        timestamp: timestamp(tokens, n + 8)?,
    })
}

fn robotlaser(tokens: &[&str]) -> Result<CarmenRecord, String> {
    let n = count(tokens, 8, "ROBOTLASER1 reading count")?;
    let m = count(tokens, 9 + n, "ROBOTLASER1 remission count")?;
    let base = 10 + n + m;
    fields(tokens, base + 6, base + 14)?;
    let num = |k: usize, what: &str| number(tokens[k], what);
    let max_range = num(5, "maximum_range")?;
    Ok(CarmenRecord::Laser {
        pose: pose_at(tokens, base)?,
        angle_min: finite("start_angle", num(2, "start_angle")?)?,
        angle_increment: finite("angular_resolution", num(4, "angular_resolution")?)?,
        ranges: numbers(&tokens[9..9 + n], "range")?,
        max_range: (max_range.is_finite() && max_range > 0.0).then_some(max_range),
        timestamp: timestamp(tokens, base + 11)?,
    })
}

/// Checks the line has between `min` and `max` tokens, message name included.
fn fields(tokens: &[&str], min: usize, max: usize) -> Result<(), String> {
    let got = tokens.len();
    if got < min || got > max {
        let want = if min == max {
            alloc::format!("{min}")
        } else {
            alloc::format!("{min} to {max}")
        };
        return Err(alloc::format!("{}: {got} fields, expected {want}", tokens[0]));
    }
    Ok(())
}

fn count(tokens: &[&str], k: usize, what: &str) -> Result<usize, String> {
    let t = tokens
        .get(k)
        .ok_or_else(|| alloc::format!("{}: line ends before the {what}", tokens[0]))?;
    let n: usize = t
        .parse()
        .map_err(|_| alloc::format!("{what} '{}' is not a whole number", clip(t)))?;
    if n > MAX_BEAMS {
        return Err(alloc::format!("{what} {n} is more than the limit {MAX_BEAMS}"));
    }
    Ok(n)
}

fn number(t: &str, what: &str) -> Result<f64, String> {
    t.parse::<f64>()
        .map_err(|_| alloc::format!("{what} '{}' is not a number", clip(t)))
}

fn numbers(tokens: &[&str], what: &str) -> Result<Vec<f64>, String> {
    tokens.iter().map(|t| number(t, what)).collect()
}

fn pose_at(tokens: &[&str], k: usize) -> Result<Pose, String> {
    let p = |i: usize, what: &str| number(tokens[k + i], what);
    finite_pose(p(0, "x")?, p(1, "y")?, p(2, "theta")?)
}

fn timestamp(tokens: &[&str], k: usize) -> Result<Option<f64>, String> {
    tokens.get(k).map(|t| number(t, "timestamp")).transpose()
}

/// A token shortened for an error message.
fn clip(t: &str) -> String {
    if t.chars().count() > 24 {
        let head: String = t.chars().take(24).collect();
        alloc::format!("{head}…")
    } else {
        t.to_string()
    }
}

/// The pose `p`, given in the frame whose pose is `from`, expressed in the
/// frame whose pose is `to`: to ∘ from⁻¹ ∘ p.
fn correct(p: Pose, from: Pose, to: Pose) -> Pose {
    let local = from.to_local(p.position());
    let moved: Point = to.to_world(local);
    Pose::new(moved.x, moved.y, to.theta + (p.theta - from.theta))
}

/// Reads every line of `text` into `out`.
pub(super) fn parse_into(text: &str, out: &mut Collector<'_>) -> Result<(), IoError> {
    let mut correction: Option<(Pose, Pose)> = None;
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        out.log.lines = line;
        match parse_carmen_line(raw) {
            Ok(CarmenRecord::Blank) => {}
            Ok(CarmenRecord::Laser {
                pose,
                angle_min,
                angle_increment,
                ranges,
                max_range,
                timestamp,
            }) => {
                if let Err(message) = check_beams(ranges.len()) {
                    out.bad(line, message)?;
                    continue;
                }
                let pose = correction.map_or(pose, |(truth, odom)| correct(pose, odom, truth));
                out.log.scans.push(LoggedScan {
                    line,
                    pose,
                    angle_min,
                    angle_increment,
                    ranges,
                    max_range,
                    timestamp,
                });
            }
            Ok(CarmenRecord::Odometry { pose, timestamp }) => {
                out.log.odometry.push(OdometryRecord { line, pose, timestamp });
            }
            Ok(CarmenRecord::TruePose { truth, odometry }) => correction = Some((truth, odometry)),
            Ok(CarmenRecord::Param { name, value }) => {
                if name == "robot_front_laser_max"
                    && let Ok(v) = value.parse::<f64>()
                    && v.is_finite()
                    && v > 0.0
                {
                    out.log.no_return = Some(v);
                } else {
                    out.log.ignored += 1;
                }
            }
            Ok(CarmenRecord::Other) => out.log.ignored += 1,
            Err(message) => out.bad(line, message)?,
        }
    }
    if out.log.no_return.is_none() {
        out.log.no_return = out.log.saturation_range();
    }
    Ok(())
}

#[cfg(test)]
mod tests;
