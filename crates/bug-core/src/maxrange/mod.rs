//! Sensor detection block (传感器探测): a range sensor with a limited field of
//! view, cast against the map.
//!
//! Entry points: [`SensorSpec`], [`scan`], [`Scan`], seeded [`RangeNoise`],
//! and the ray casters [`cast_ray_dda`] (exact cell walk, Amanatides and
//! Woo, "A Fast Voxel Traversal Algorithm", 1987), [`cast_ray_marching`]
//! (sphere tracing on the map's distance field, finishing with the same cell
//! walk) and [`cast_fan_marching`] (many rays from one origin, as [`scan`]
//! casts them). All return the same first obstacle cell and the same
//! distance, bit for bit: the distance is always computed from the ray
//! origin to the boundary through which the ray enters that cell, never
//! accumulated.

mod cast;
mod fan;
mod noise;
mod walk;

pub use cast::{cast_ray_dda, cast_ray_marching};
pub use fan::cast_fan_marching;
pub use noise::RangeNoise;

use alloc::vec::Vec;
use core::f64::consts::PI;

use crate::geom::{Point, Pose, Vector, heading_vector};
use crate::map::OccupancyGrid;
use crate::params::Params;

/// What the range sensor can see.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct SensorSpec {
    /// Maximum range in world units.
    pub range: f64,
    /// Field of view in radians, in (0, 2π], centred on the heading.
    pub fov: f64,
    /// Angle between neighbouring rays, radians.
    pub resolution: f64,
    /// Standard deviation of Gaussian range noise (0 = exact).
    pub noise: f64,
}

impl SensorSpec {
    /// The sensor described by a run's parameters.
    pub fn from_params(p: &Params) -> Self {
        Self {
            range: p.sensor_range,
            fov: p.fov(),
            resolution: p.sensor_resolution_deg * PI / 180.0,
            noise: p.range_noise,
        }
    }

    /// Number of rays: both edges of a partial field of view are included;
    /// a full circle does not repeat its seam.
    pub fn ray_count(&self) -> usize {
        if self.fov >= 2.0 * PI - 1e-9 {
            libm::round(2.0 * PI / self.resolution).max(1.0) as usize
        } else {
            libm::floor(self.fov / self.resolution + 1e-9) as usize + 1
        }
    }

    /// Angle of the first ray relative to the heading.
    pub fn angle_min(&self) -> f64 {
        if self.fov >= 2.0 * PI - 1e-9 {
            -PI
        } else {
            -self.fov / 2.0
        }
    }
}

/// One sensor reading: ranges per ray and the obstacle points in the world.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Scan {
    /// Pose of the sensor (the car's reference point and heading).
    pub pose: Pose,
    /// Angle of ray 0 relative to the heading, radians.
    pub angle_min: f64,
    /// Angle between rays, radians.
    pub angle_increment: f64,
    /// Maximum range: a ray with this range saw nothing.
    pub max_range: f64,
    /// Range of each ray.
    pub ranges: Vec<f64>,
    /// World points of the rays that returned (range < max range).
    pub points: Vec<Point>,
}

impl Scan {
    /// A scan from raw ranges, as a real laser gives them: a range that is
    /// not finite, negative, or at least `max_range` means no return.
    pub fn from_ranges(pose: Pose, angle_min: f64, angle_increment: f64, max_range: f64, ranges: Vec<f64>) -> Self {
        let mut points = Vec::with_capacity(ranges.len());
        let mut clean = Vec::with_capacity(ranges.len());
        for (i, &r) in ranges.iter().enumerate() {
            if r.is_finite() && r >= 0.0 && r < max_range {
                let a = pose.theta + angle_min + angle_increment * i as f64;
                points.push(pose.position() + heading_vector(a) * r);
                clean.push(r);
            } else {
                clean.push(max_range);
            }
        }
        Self {
            pose,
            angle_min,
            angle_increment,
            max_range,
            ranges: clean,
            points,
        }
    }

    /// World angle of ray `i`.
    pub fn ray_angle(&self, i: usize) -> f64 {
        self.pose.theta + self.angle_min + self.angle_increment * i as f64
    }
}

/// The first obstacle along a ray.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RayHit {
    /// Distance from the origin to the obstacle boundary, or the max range.
    pub distance: f64,
    /// The obstacle cell (col, row), if one lies within range.
    pub cell: Option<(i64, i64)>,
}

/// Scans the map from `pose` (the sensor detection block). With `noise`,
/// each return is perturbed and clamped to [0, range].
///
/// ```
/// use bug_core::prelude::*;
/// use bug_core::maxrange::scan;
///
/// // A 100 × 60 room with a wall whose face is at x = 70.
/// let mut map = OccupancyGrid::new(100, 60, 1.0, Vector::zeros()).unwrap();
/// map.edit(|e| e.fill_rect(70, 0, 72, 59, true));
/// // Three rays, 90° apart, from (20.25, 30.5) heading +X.
/// let spec = SensorSpec { range: 150.0, fov: core::f64::consts::PI, resolution: core::f64::consts::FRAC_PI_2, noise: 0.0 };
/// let s = scan(&Pose::new(20.25, 30.5, 0.0), &spec, &map, None);
/// assert_eq!(s.ranges.len(), 3);
/// // Right: the bottom border 30.5 away; ahead: the wall; left: the top border.
/// assert!((s.ranges[0] - 30.5).abs() < 1e-9);
/// assert!((s.ranges[1] - 49.75).abs() < 1e-9);
/// assert!((s.ranges[2] - 29.5).abs() < 1e-9);
/// assert_eq!(s.points.len(), 3, "every ray returned");
/// ```
pub fn scan(pose: &Pose, spec: &SensorSpec, map: &OccupancyGrid, mut noise: Option<&mut RangeNoise>) -> Scan {
    let n = spec.ray_count();
    let mut ranges = Vec::with_capacity(n);
    let mut points = Vec::with_capacity(n);
    let angle_min = spec.angle_min();
    // Ray directions by rotating the first one step by step: two libm calls
    // per scan instead of two per ray; the drift over 7200 rays stays below
    // 1e-12 rad and is the same on every target (plain IEEE arithmetic).
    let (s_inc, c_inc) = (libm::sin(spec.resolution), libm::cos(spec.resolution));
    let mut dirs = Vec::with_capacity(n);
    let mut dir = heading_vector(pose.theta + angle_min);
    for k in 0..n {
        if k > 0 {
            dir = Vector::new(c_inc * dir.x - s_inc * dir.y, s_inc * dir.x + c_inc * dir.y);
        }
        dirs.push(dir);
    }
    let mut hits = Vec::new();
    cast_fan_marching(map, pose.position(), &dirs, spec.range, &mut hits);
    for (h, dir) in hits.iter().zip(&dirs) {
        let mut r = h.distance;
        if h.cell.is_some() {
            if let Some(nz) = noise.as_deref_mut() {
                r = (r + nz.sample()).clamp(0.0, spec.range);
            }
            if r < spec.range {
                points.push(pose.position() + *dir * r);
            }
        }
        ranges.push(r);
    }
    Scan {
        pose: *pose,
        angle_min,
        angle_increment: spec.resolution,
        max_range: spec.range,
        ranges,
        points,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 100 × 60 room with a wall at x = 70 … 73.
    pub(in crate::maxrange) fn room() -> OccupancyGrid {
        let mut m = OccupancyGrid::new(100, 60, 1.0, Vector::zeros()).expect("map");
        m.edit(|e| e.fill_rect(70, 0, 72, 59, true));
        m
    }

    #[test]
    fn scan_covers_the_field_of_view() {
        let m = room();
        let mut spec = SensorSpec::from_params(&Params::default());
        assert_eq!(spec.ray_count(), 181);
        let s = scan(&Pose::new(20.25, 30.5, 0.0), &spec, &m, None);
        assert_eq!(s.ranges.len(), 181);
        // Ray 90 points straight ahead (to within the rotation drift).
        assert!((s.ranges[90] - 49.75).abs() < 1e-9, "{}", s.ranges[90]);
        spec.fov = 2.0 * PI;
        assert_eq!(spec.ray_count(), 360);
    }
}
