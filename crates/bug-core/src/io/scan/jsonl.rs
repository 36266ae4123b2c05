//! The JSON Lines reader: one object per line, the fields of the HIL
//! protocol's `scan`, `pose` and `hello` messages (see [`super`]).

use alloc::string::{String, ToString};
use alloc::vec::Vec;

use super::{Collector, LoggedScan, OdometryRecord, Record, check_beams, finite, finite_pose, parse_lines};
use crate::geom::{Point, Pose};
use crate::io::IoError;

/// Reads every line of `text` into `out`.
pub(super) fn parse_into(text: &str, out: &mut Collector<'_>) -> Result<(), IoError> {
    parse_lines(text, out, |t, line| parse_line(t, line).map(Some))
}

/// Every field any message type may carry; which are required depends on
/// `type`, checked in [`parse_line`] so the error names the missing field.
#[derive(serde::Deserialize)]
struct JsonLine {
    #[serde(rename = "type", default)]
    kind: Option<String>,
    #[serde(default)]
    pose: Option<[f64; 3]>,
    #[serde(default)]
    goal: Option<[f64; 2]>,
    #[serde(default)]
    angle_min: Option<f64>,
    #[serde(default)]
    angle_increment: Option<f64>,
    #[serde(default)]
    ranges: Option<Vec<Option<f64>>>,
    #[serde(default)]
    max_range: Option<f64>,
    #[serde(default)]
    time: Option<f64>,
}

/// One trimmed, non-comment line as a scan, an odometry pose or a goal.
fn parse_line(t: &str, line: usize) -> Result<Record, String> {
    if t.starts_with('[') {
        return Err("expected one JSON object per line (JSON Lines), found an array".to_string());
    }
    let v: JsonLine = serde_json::from_str(t).map_err(|e| format_json_error(&e))?;
    let need = |field: &str, v: Option<f64>| v.ok_or_else(|| alloc::format!("missing field `{field}`"));
    let pose = |p: Option<[f64; 3]>| -> Result<Pose, String> {
        let [x, y, th] = p.ok_or_else(|| "missing field `pose`".to_string())?;
        finite_pose(x, y, th)
    };
    match v.kind.as_deref() {
        None | Some("scan") => {
            let ranges = v.ranges.ok_or_else(|| "missing field `ranges`".to_string())?;
            let scan = LoggedScan {
                line,
                pose: pose(v.pose)?,
                angle_min: finite("angle_min", need("angle_min", v.angle_min)?)?,
                angle_increment: finite("angle_increment", need("angle_increment", v.angle_increment)?)?,
                ranges: ranges.into_iter().map(|r| r.unwrap_or(f64::NAN)).collect(),
                max_range: v.max_range.map(|m| positive("max_range", m)).transpose()?,
                timestamp: v.time,
            };
            check_beams(scan.ranges.len())?;
            Ok(Record::Scan(scan))
        }
        Some("pose") => Ok(Record::Odometry(OdometryRecord {
            line,
            pose: pose(v.pose)?,
            timestamp: v.time,
        })),
        Some("hello") => {
            let [x, y] = v.goal.ok_or_else(|| "hello without `goal`".to_string())?;
            Ok(Record::Goal(Point::new(finite("goal x", x)?, finite("goal y", y)?)))
        }
        Some(other) => Err(alloc::format!("unknown type '{other}' (expected scan, pose or hello)")),
    }
}

/// serde_json's message with its "at line 1 column N" tail turned into a
/// column (the line is the file's, not the object's).
fn format_json_error(e: &serde_json::Error) -> String {
    let msg = e.to_string();
    match msg.rfind(" at line ") {
        Some(i) => alloc::format!("bad JSON: {} (column {})", &msg[..i], e.column()),
        None => alloc::format!("bad JSON: {msg}"),
    }
}

fn positive(what: &str, v: f64) -> Result<f64, String> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(alloc::format!("{what} {v} must be positive and finite"))
    }
}
