//! Scans as beams in their sensor frame, placed in the world by the
//! patent's similarity transform.
//!
//! Entry points: [`BeamFan`] (one scan's beams), [`scan_transform`] (the
//! transform of a simulated [`Scan`]), [`scan_points`] (a scan's returns in
//! the world) and [`Bounds`] (the world rectangle the scans cover).

use alloc::vec::Vec;

use crate::geom::{Point, SimilarityTransform, Vector, heading_vector};
use crate::maxrange::Scan;

/// One scan in its sensor frame: beam angles and ranges in sensor units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BeamFan<'a> {
    /// Angle of beam 0 in the sensor frame, radians.
    pub angle_min: f64,
    /// Angle between neighbouring beams, radians.
    pub angle_increment: f64,
    /// Range of each beam, sensor units.
    pub ranges: &'a [f64],
    /// Ranges at or beyond this (sensor units) are no return.
    pub max_range: f64,
}

impl<'a> BeamFan<'a> {
    /// The beams of a [`Scan`] (its angles are relative to its pose).
    pub fn of_scan(scan: &'a Scan) -> Self {
        Self {
            angle_min: scan.angle_min,
            angle_increment: scan.angle_increment,
            ranges: &scan.ranges,
            max_range: scan.max_range,
        }
    }

    /// Angle of beam `i` in the sensor frame.
    pub fn angle(&self, i: usize) -> f64 {
        self.angle_min + self.angle_increment * i as f64
    }

    /// Whether range `r` is a return (finite, ≥ 0 and below the max range).
    pub fn is_return(&self, r: f64) -> bool {
        r.is_finite() && r >= 0.0 && r < self.max_range
    }
}

/// The transform of a [`Scan`] taken at `scan.pose`, with scale `k`.
pub fn scan_transform(scan: &Scan, k: f64) -> SimilarityTransform {
    SimilarityTransform::new(k, scan.pose.theta, Vector::new(scan.pose.x, scan.pose.y))
}

/// The returns of one scan as world points, p_W = k·R(θ)·p_A + t_A. Merging
/// the clouds of several scans gives the patent's multi-position point cloud.
pub fn scan_points(sensor: &SimilarityTransform, beams: &BeamFan<'_>) -> Vec<Point> {
    beams
        .ranges
        .iter()
        .enumerate()
        .filter(|&(_, &r)| beams.is_return(r))
        .map(|(i, &r)| sensor.apply(Point::from(heading_vector(beams.angle(i)) * r)))
        .collect()
}

/// A world-frame rectangle that grows to cover points.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bounds {
    /// Smallest x and y seen.
    pub min: Point,
    /// Largest x and y seen.
    pub max: Point,
}

impl Default for Bounds {
    fn default() -> Self {
        Self::empty()
    }
}

impl Bounds {
    /// Covers nothing yet.
    pub fn empty() -> Self {
        Self {
            min: Point::new(f64::INFINITY, f64::INFINITY),
            max: Point::new(f64::NEG_INFINITY, f64::NEG_INFINITY),
        }
    }

    /// Whether no point was included.
    pub fn is_empty(&self) -> bool {
        !(self.min.x <= self.max.x && self.min.y <= self.max.y)
    }

    /// Grows to cover `p` (non-finite points are ignored).
    pub fn include(&mut self, p: Point) {
        if p.x.is_finite() && p.y.is_finite() {
            self.min = Point::new(self.min.x.min(p.x), self.min.y.min(p.y));
            self.max = Point::new(self.max.x.max(p.x), self.max.y.max(p.y));
        }
    }

    /// Grows to cover a scan: the sensor origin and every return.
    pub fn include_scan(&mut self, sensor: &SimilarityTransform, beams: &BeamFan<'_>) {
        self.include(Point::from(sensor.translation));
        for p in scan_points(sensor, beams) {
            self.include(p);
        }
    }
}
