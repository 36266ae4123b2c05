//! Laser scan files: scans taken at known poses, for
//! [`crate::mapping`] and the hardware-in-the-loop replay.
//!
//! Entry points: [`load_scan_log`] (format by extension, else by content),
//! [`parse_scan_log`], [`ScanLog`] and [`LoggedScan`]. Three formats:
//! - CARMEN logs (`.log`, `.clf`): see [`carmen`].
//! - JSON Lines (`.json`, `.jsonl`, `.ndjson`): one object per line, the same
//!   fields as the HIL protocol's `scan` message:
//!   `{"pose":[x,y,theta],"angle_min":a,"angle_increment":da,"ranges":[r0,r1,...]}`
//!   with optional `"max_range"` and `"time"`; `null` ranges are no return.
//!   A `"type"` field, when present, is `"scan"`, `"pose"` (odometry:
//!   `{"type":"pose","pose":[x,y,theta]}`) or `"hello"` (its `"goal":[x,y]`
//!   becomes the log's goal), so a HIL client's transcript replays as is.
//! - CSV (`.csv`): one scan per line, `x,y,theta,angle_min,angle_increment,r0,r1,...`;
//!   an empty, `nan` or `inf` range is no return; a first line whose first
//!   field is not a number is a header.
//!
//! Angles are radians, poses and ranges in world units (metres for the
//! real logs); `#` starts a comment line in every format. A malformed line
//! is an error naming the file and line; with `lenient`, it is skipped and
//! listed in [`ScanLog::skipped`] instead.

use alloc::string::{String, ToString};
use alloc::vec::Vec;
use std::path::Path;

use super::IoError;
use crate::geom::{Point, Pose};
use crate::maxrange::Scan;

pub mod carmen;
mod csv;
mod jsonl;

/// Most beams accepted in one scan.
pub const MAX_BEAMS: usize = 100_000;

/// One scan read from a file: the laser's pose and its beams.
#[derive(Debug, Clone, PartialEq)]
pub struct LoggedScan {
    /// 1-based line of the file.
    pub line: usize,
    /// Pose of the laser in the world (the frame A of the patent's
    /// transform: offset t_A and rotation θ).
    pub pose: Pose,
    /// Angle of beam 0 relative to the laser's heading, radians.
    pub angle_min: f64,
    /// Angle between beams, radians.
    pub angle_increment: f64,
    /// Range of each beam (non-finite = no return).
    pub ranges: Vec<f64>,
    /// The scan's own max range, when the format records one.
    pub max_range: Option<f64>,
    /// Timestamp in seconds, when recorded.
    pub timestamp: Option<f64>,
}

impl LoggedScan {
    /// As a [`Scan`]: ranges at or beyond `max_range` (or not finite) are no
    /// return.
    pub fn to_scan(&self, max_range: f64) -> Scan {
        Scan::from_ranges(
            self.pose,
            self.angle_min,
            self.angle_increment,
            max_range,
            self.ranges.clone(),
        )
    }
}

/// An odometry reading from a log.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OdometryRecord {
    /// 1-based line of the file.
    pub line: usize,
    /// The pose.
    pub pose: Pose,
    /// Timestamp in seconds, when recorded.
    pub timestamp: Option<f64>,
}

/// A line that could not be read.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SkippedLine {
    /// 1-based line number.
    pub line: usize,
    /// What is wrong with it.
    pub message: String,
}

/// The file formats [`load_scan_log`] reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ScanFormat {
    /// CARMEN text log.
    Carmen,
    /// One JSON object per line.
    JsonLines,
    /// One comma-separated scan per line.
    Csv,
}

/// Everything read from a scan file.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ScanLog {
    /// The scans, in file order.
    pub scans: Vec<LoggedScan>,
    /// Odometry readings, in file order.
    pub odometry: Vec<OdometryRecord>,
    /// Lines skipped as malformed (only with `lenient`).
    pub skipped: Vec<SkippedLine>,
    /// Well-formed lines of message types this reader does not use.
    pub ignored: usize,
    /// Lines in the file.
    pub lines: usize,
    /// The range at and beyond which a reading without its own max range
    /// means no return, when the format says: a CARMEN log's
    /// `PARAM robot_front_laser_max`, else its saturation value — 99.9 % of
    /// its largest finite reading, which old lasers report for "nothing in
    /// reach" (81.83 m in the Intel log). JSON and CSV scans give theirs
    /// per scan, or have none.
    pub no_return: Option<f64>,
    /// A goal named by the file (a JSON `hello` line).
    pub goal: Option<Point>,
}

impl ScanLog {
    /// 99.9 % of the largest finite reading: the saturation value of a
    /// laser that reports "nothing in reach" as its maximum.
    pub fn saturation_range(&self) -> Option<f64> {
        let largest = self
            .scans
            .iter()
            .flat_map(|s| s.ranges.iter().copied())
            .filter(|r| r.is_finite())
            .fold(f64::NEG_INFINITY, f64::max);
        (largest > 0.0).then_some(largest * 0.999)
    }

    /// The max range to use for scan `s`: `forced` if given, else the scan's
    /// own, else [`ScanLog::no_return`], else infinity (every finite
    /// reading is a return).
    pub fn max_range_for(&self, s: &LoggedScan, forced: Option<f64>) -> f64 {
        forced.or(s.max_range).or(self.no_return).unwrap_or(f64::INFINITY)
    }
}

/// Collects records and errors while a file is read.
#[derive(Debug)]
struct Collector<'a> {
    log: ScanLog,
    name: &'a str,
    lenient: bool,
}

impl<'a> Collector<'a> {
    fn new(name: &'a str, lenient: bool) -> Self {
        Self {
            log: ScanLog::default(),
            name,
            lenient,
        }
    }

    /// Records a bad line: an error, or a skipped line when lenient.
    fn bad(&mut self, line: usize, message: String) -> Result<(), IoError> {
        if self.lenient {
            self.log.skipped.push(SkippedLine { line, message });
            Ok(())
        } else {
            Err(IoError::Parse {
                path: self.name.to_string(),
                line,
                message,
            })
        }
    }

    fn finish(self) -> Result<ScanLog, IoError> {
        if self.log.scans.is_empty() {
            let skipped = self.log.skipped.len();
            return Err(IoError::File {
                path: self.name.to_string(),
                message: alloc::format!("no laser scans in {} lines ({skipped} malformed)", self.log.lines),
            });
        }
        Ok(self.log)
    }
}

/// Reads a scan file; the format follows the extension (`.log`/`.clf`
/// CARMEN, `.json`/`.jsonl`/`.ndjson` JSON Lines, `.csv` CSV), else the
/// content.
pub fn load_scan_log(path: &Path, lenient: bool) -> Result<ScanLog, IoError> {
    let text = super::read_text(path)?;
    let ext = super::extension(path);
    let format = match ext.as_str() {
        "log" | "clf" | "carmen" => ScanFormat::Carmen,
        "json" | "jsonl" | "ndjson" => ScanFormat::JsonLines,
        "csv" => ScanFormat::Csv,
        _ => sniff(&text),
    };
    parse_scan_log(&text, &path.display().to_string(), format, lenient)
}

/// Guesses the format from the first line that is not blank or a comment.
pub fn sniff(text: &str) -> ScanFormat {
    let first = text
        .lines()
        .map(str::trim)
        .find(|l| !l.is_empty() && !l.starts_with('#'))
        .unwrap_or("");
    if first.starts_with('{') {
        ScanFormat::JsonLines
    } else if first.split_whitespace().next().is_some_and(carmen::is_message_name) {
        ScanFormat::Carmen
    } else {
        ScanFormat::Csv
    }
}

/// Parses scan file text; `name` labels errors.
pub fn parse_scan_log(text: &str, name: &str, format: ScanFormat, lenient: bool) -> Result<ScanLog, IoError> {
    let mut out = Collector::new(name, lenient);
    match format {
        ScanFormat::Carmen => carmen::parse_into(text, &mut out)?,
        ScanFormat::JsonLines => jsonl::parse_into(text, &mut out)?,
        ScanFormat::Csv => csv::parse_into(text, &mut out)?,
    }
    out.finish()
}

/// One record of a JSON or CSV line.
enum Record {
    Scan(LoggedScan),
    Odometry(OdometryRecord),
    Goal(Point),
}

fn parse_lines(
    text: &str,
    out: &mut Collector<'_>,
    mut parse: impl FnMut(&str, usize) -> Result<Option<Record>, String>,
) -> Result<(), IoError> {
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        out.log.lines = line;
        let t = raw.trim();
        if t.is_empty() || t.starts_with('#') {
            continue;
        }
        match parse(t, line) {
            Ok(Some(Record::Scan(s))) => out.log.scans.push(s),
            Ok(Some(Record::Odometry(o))) => out.log.odometry.push(o),
            Ok(Some(Record::Goal(g))) => out.log.goal = Some(g),
            Ok(None) => out.log.ignored += 1,
            Err(message) => out.bad(line, message)?,
        }
    }
    Ok(())
}

fn finite(what: &str, v: f64) -> Result<f64, String> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(alloc::format!("{what} {v} is not finite"))
    }
}

fn finite_pose(x: f64, y: f64, theta: f64) -> Result<Pose, String> {
    if x.is_finite() && y.is_finite() && theta.is_finite() {
        Ok(Pose::new(x, y, theta))
    } else {
        Err(alloc::format!("pose ({x}, {y}, {theta}) is not finite"))
    }
}

fn check_beams(n: usize) -> Result<(), String> {
    if n == 0 {
        Err("a scan needs at least one range".to_string())
    } else if n > MAX_BEAMS {
        Err(alloc::format!("{n} ranges, more than the limit {MAX_BEAMS}"))
    } else {
        Ok(())
    }
}

#[cfg(test)]
mod tests;
