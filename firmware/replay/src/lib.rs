//! A recorded scan sequence in a compact format, and the replay of bug-core's
//! [`Pilot`] on it — the same code on the host and on the Cortex-M4, so
//! `cargo xtask mcu` can compare their decisions bit for bit.
//!
//! Entry points: [`ScanLog`] (read a log: its [`Header`], then one
//! [`Cycle`] per recorded scan), [`LogWriter`] (write one), and
//! [`write_decision`] (one decision as a line of f64 bit patterns).
//!
//! The format ([`MAGIC`], then postcard): a header with the run's step,
//! goal and sensor geometry, then per scan the pose as three exact f64 and
//! each ray's range in fixed point (multiples of [`Header::range_unit`], a
//! power of two so decoding is exact), stored as the zigzag varint of its
//! change from the same ray in the scan before: a car moving one step
//! changes most ranges by less than a unit, one byte each.

#![no_std]
#![warn(missing_docs)]

extern crate alloc;

mod decision;

pub use decision::write_decision;

use alloc::vec::Vec;

use bug_core::prelude::*;
use serde::{Deserialize, Serialize};

/// The first bytes of a scan log; the digit is the format's version.
pub const MAGIC: &[u8; 8] = b"BUGSCAN1";
/// The range code of a ray that saw nothing within the sensor's range.
const NO_RETURN: i32 = -1;

/// What a log cannot be read as.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LogError {
    /// The bytes do not start with [`MAGIC`].
    #[error("not a scan log (no BUGSCAN1 magic)")]
    BadMagic,
    /// postcard could not decode the header or a scan.
    #[error("scan log {part}: {error}")]
    Decode {
        /// `header` or `scan N`.
        part: &'static str,
        /// postcard's reason.
        error: postcard::Error,
    },
    /// A scan has another number of rays than the header says.
    #[error("scan {scan} has {rays} rays, the header says {expected}")]
    RayCount {
        /// Scan number, from 0.
        scan: u64,
        /// Rays in that scan.
        rays: usize,
        /// Rays per scan in the header.
        expected: usize,
    },
    /// A range is outside what the fixed-point code can hold.
    #[error("range {range} of ray {ray} cannot be stored in units of {unit}")]
    Range {
        /// The range.
        range: f64,
        /// Its ray.
        ray: usize,
        /// [`Header::range_unit`].
        unit: f64,
    },
    /// The run's parameters do not validate.
    #[error("scan log parameters: {0}")]
    Params(#[from] ParamError),
}

/// The run a log was recorded from, and its sensor's geometry.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Header {
    /// The algorithm's step (every other parameter is the default).
    pub step: f64,
    /// The goal T.
    pub goal: [f64; 2],
    /// Angle of ray 0 relative to the heading, radians.
    pub angle_min: f64,
    /// Angle between rays, radians.
    pub angle_increment: f64,
    /// The sensor's range: a ray that saw nothing has this range.
    pub max_range: f64,
    /// The fixed-point unit of the stored ranges (a power of two).
    pub range_unit: f64,
    /// Rays per scan.
    pub rays: u32,
    /// Scans in the log.
    pub scans: u32,
}

impl Header {
    /// The parameters of the recorded run: the defaults with its step.
    pub fn params(&self) -> Result<Params, LogError> {
        let params = Params {
            step: self.step,
            ..Params::default()
        };
        params.validate()?;
        Ok(params)
    }

    /// A polyline Bug pilot toward the goal, as the recorded run had.
    pub fn pilot(&self) -> Result<Pilot, LogError> {
        let goal = Point::new(self.goal[0], self.goal[1]);
        Ok(Pilot::new(AlgorithmKind::PolylineBug, &self.params()?, goal))
    }
}

/// One scan of a log as postcard stores it.
#[derive(Debug, Serialize, Deserialize)]
struct Record {
    pose: [f64; 3],
    range_deltas: Vec<i32>,
}

/// One recorded cycle: where the car was and what its laser saw.
#[derive(Debug, Clone, PartialEq)]
pub struct Cycle {
    /// Cycle number, from 0 (the pilot's `step`).
    pub seq: u64,
    /// The car's pose.
    pub pose: Pose,
    /// The scan taken there, its points rebuilt from the ranges as a real
    /// laser's would be ([`Scan::from_ranges`]).
    pub scan: Scan,
}

/// A scan log being read, one [`Cycle`] at a time (a scan is decoded only
/// when asked for, so the log can stay in flash).
#[derive(Debug, Clone)]
pub struct ScanLog<'a> {
    header: Header,
    rest: &'a [u8],
    codes: Vec<i32>,
    seq: u64,
}

impl<'a> ScanLog<'a> {
    /// Reads the header of the log in `bytes`.
    pub fn parse(bytes: &'a [u8]) -> Result<Self, LogError> {
        let body = bytes.strip_prefix(MAGIC.as_slice()).ok_or(LogError::BadMagic)?;
        let (header, rest): (Header, _) =
            postcard::take_from_bytes(body).map_err(|error| LogError::Decode { part: "header", error })?;
        Ok(Self {
            header,
            rest,
            codes: alloc::vec![0; header.rays as usize],
            seq: 0,
        })
    }

    /// The log's header.
    pub fn header(&self) -> &Header {
        &self.header
    }

    /// The next recorded cycle, or `None` after the last.
    pub fn next_cycle(&mut self) -> Option<Result<Cycle, LogError>> {
        (self.seq < u64::from(self.header.scans)).then(|| self.decode())
    }

    fn decode(&mut self) -> Result<Cycle, LogError> {
        let part = "scan";
        let (record, rest): (Record, _) =
            postcard::take_from_bytes(self.rest).map_err(|error| LogError::Decode { part, error })?;
        if record.range_deltas.len() != self.codes.len() {
            return Err(LogError::RayCount {
                scan: self.seq,
                rays: record.range_deltas.len(),
                expected: self.codes.len(),
            });
        }
        self.rest = rest;
        let h = self.header;
        let mut ranges = Vec::with_capacity(self.codes.len());
        for (code, delta) in self.codes.iter_mut().zip(&record.range_deltas) {
            *code = code.wrapping_add(*delta);
            ranges.push(range_of(*code, h.range_unit));
        }
        let [x, y, theta] = record.pose;
        let pose = Pose::new(x, y, theta);
        let cycle = Cycle {
            seq: self.seq,
            pose,
            scan: Scan::from_ranges(pose, h.angle_min, h.angle_increment, h.max_range, ranges),
        };
        self.seq += 1;
        Ok(cycle)
    }
}

/// The range a stored code stands for: a multiple of the unit (exact, the
/// unit being a power of two), or no return.
fn range_of(code: i32, unit: f64) -> f64 {
    if code == NO_RETURN {
        f64::INFINITY
    } else {
        f64::from(code) * unit
    }
}

/// Writes a scan log: the header, then [`LogWriter::push`] per scan.
#[derive(Debug, Clone)]
pub struct LogWriter {
    header: Header,
    bytes: Vec<u8>,
    codes: Vec<i32>,
}

impl LogWriter {
    /// A log of scans with `header`'s geometry (its `scans` is counted by
    /// [`LogWriter::push`]).
    pub fn new(header: Header) -> Self {
        Self {
            header: Header { scans: 0, ..header },
            bytes: Vec::new(),
            codes: alloc::vec![0; header.rays as usize],
        }
    }

    /// Adds one scan taken at `pose`, rounding each range to the nearest
    /// multiple of the range unit; a range at or beyond the sensor's range
    /// is stored as no return.
    pub fn push(&mut self, pose: Pose, ranges: &[f64]) -> Result<(), LogError> {
        let h = self.header;
        if ranges.len() != self.codes.len() {
            return Err(LogError::RayCount {
                scan: u64::from(h.scans),
                rays: ranges.len(),
                expected: self.codes.len(),
            });
        }
        let mut deltas = Vec::with_capacity(ranges.len());
        for (ray, (&range, code)) in ranges.iter().zip(self.codes.iter_mut()).enumerate() {
            let next = if range.is_finite() && range >= 0.0 && range < h.max_range {
                let units = libm::round(range / h.range_unit);
                if units >= f64::from(i32::MAX) {
                    return Err(LogError::Range {
                        range,
                        ray,
                        unit: h.range_unit,
                    });
                }
                // In 0..i32::MAX and whole: the cast is exact.
                units as i32
            } else {
                NO_RETURN
            };
            deltas.push(next.wrapping_sub(*code));
            *code = next;
        }
        let record = Record {
            pose: [pose.x, pose.y, pose.theta],
            range_deltas: deltas,
        };
        let encoded = postcard::to_allocvec(&record).map_err(|error| LogError::Decode { part: "scan", error })?;
        self.bytes.extend_from_slice(&encoded);
        self.header.scans += 1;
        Ok(())
    }

    /// The whole log: magic, header, scans.
    pub fn finish(self) -> Result<Vec<u8>, LogError> {
        let mut out = Vec::from(MAGIC.as_slice());
        let header = postcard::to_allocvec(&self.header).map_err(|error| LogError::Decode { part: "header", error })?;
        out.extend_from_slice(&header);
        out.extend_from_slice(&self.bytes);
        Ok(out)
    }
}

#[cfg(test)]
mod tests;
