//! Sensor detection block (传感器探测): a range sensor with a limited field of
//! view, cast against the map.
//!
//! Entry points: [`SensorSpec`], [`scan`], [`Scan`], and the two ray casters
//! [`cast_ray_dda`] (exact cell walk, Amanatides and Woo, "A Fast Voxel
//! Traversal Algorithm", 1987) and [`cast_ray_marching`] (sphere tracing on
//! the map's distance field, finishing with the same cell walk). Both return
//! the same first obstacle cell and the same distance, bit for bit: the
//! distance is always computed from the ray origin to the boundary through
//! which the ray enters that cell, never accumulated.

use alloc::vec::Vec;
use core::f64::consts::PI;

use rand_core::{Rng, SeedableRng};
use rand_pcg::Pcg64Mcg;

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

impl Default for Pose {
    fn default() -> Self {
        Pose::new(0.0, 0.0, 0.0)
    }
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

/// Seeded Gaussian range noise (Box–Muller on a PCG generator).
#[derive(Debug, Clone)]
pub struct RangeNoise {
    rng: Pcg64Mcg,
    sigma: f64,
}

impl RangeNoise {
    /// Noise of standard deviation `sigma` from `seed`.
    pub fn new(sigma: f64, seed: u64) -> Self {
        Self {
            rng: Pcg64Mcg::seed_from_u64(seed),
            sigma,
        }
    }

    fn uniform(&mut self) -> f64 {
        // 53 random bits in (0, 1].
        ((self.rng.next_u64() >> 11) as f64 + 1.0) / (1u64 << 53) as f64
    }

    /// One sample of N(0, σ²).
    pub fn sample(&mut self) -> f64 {
        let (u1, u2) = (self.uniform(), self.uniform());
        self.sigma * libm::sqrt(-2.0 * libm::log(u1)) * libm::cos(2.0 * PI * u2)
    }
}

/// Ray state in grid units (cell side 1, v up, j counted from the bottom).
/// The parameter t at which the ray leaves a cell is always computed from
/// the origin, (boundary − u0)·(1/dx), never accumulated, so both casters
/// get the same bits for the same cell.
struct GridRay {
    u0: f64,
    v0: f64,
    dx: f64,
    dy: f64,
    inv_dx: f64,
    inv_dy: f64,
    t_max: f64,
}

impl GridRay {
    fn new(map: &OccupancyGrid, origin: Point, dir: Vector, max_range: f64) -> Self {
        let s = map.cell_size();
        let inv = |d: f64| if d == 0.0 { 0.0 } else { 1.0 / d };
        Self {
            u0: (origin.x - map.origin().x) / s,
            v0: (origin.y - map.origin().y) / s,
            dx: dir.x,
            dy: dir.y,
            inv_dx: inv(dir.x),
            inv_dy: inv(dir.y),
            t_max: max_range / s,
        }
    }
}

fn miss(max_range: f64) -> RayHit {
    RayHit {
        distance: max_range,
        cell: None,
    }
}

/// Walks cells from (col, row) until an obstacle or the range; with `jumps`
/// the walk leaps ahead on the distance field when far from everything.
fn walk(map: &OccupancyGrid, ray: &GridRay, mut col: i64, mut row: i64, max_range: f64, jumps: bool) -> RayHit {
    let (w, h) = (i64::from(map.width()), i64::from(map.height()));
    let (cells, clear) = (map.cells(), map.square_clearances());
    let step_col = if ray.dx > 0.0 { 1 } else { -1 };
    // Rows grow downward while v grows upward.
    let step_row = if ray.dy > 0.0 { -1 } else { 1 };
    let off_x = if ray.dx > 0.0 { 1 } else { 0 };
    let off_y = if ray.dy > 0.0 { 1 } else { 0 };
    let exit = |col: i64, row: i64| {
        let tx = if ray.dx == 0.0 {
            f64::INFINITY
        } else {
            ((col + off_x) as f64 - ray.u0) * ray.inv_dx
        };
        let ty = if ray.dy == 0.0 {
            f64::INFINITY
        } else {
            // j = h − 1 − row counts cells from the bottom.
            ((h - 1 - row + off_y) as f64 - ray.v0) * ray.inv_dy
        };
        (tx, ty)
    };
    // The start cell is free (checked by `cast`) and inside the grid.
    let mut idx = (row * w + col) as usize;
    let mut t_here = 0.0;
    loop {
        if jumps {
            // Every point of this cell is at least the square clearance from
            // every obstacle square; leap a hundredth of a cell short of
            // that (far more than the landing point's rounding error) and
            // keep leaping while the field allows.
            let safe = f64::from(clear[idx]) - 0.01;
            if safe >= 1.0 {
                t_here += safe;
                if t_here > ray.t_max {
                    return miss(max_range);
                }
                col = floor_i64(ray.u0 + t_here * ray.dx);
                row = h - 1 - floor_i64(ray.v0 + t_here * ray.dy);
                idx = (row * w + col) as usize;
                continue;
            }
        }
        let (tx, ty) = exit(col, row);
        let t = tx.min(ty);
        if t > ray.t_max {
            return miss(max_range);
        }
        if tx < ty {
            col += step_col;
        } else {
            row += step_row;
        }
        if col < 0 || row < 0 || col >= w || row >= h {
            return hit(map, col, row, t);
        }
        idx = (row * w + col) as usize;
        if cells[idx] {
            return hit(map, col, row, t);
        }
        t_here = t;
    }
}

/// ⌊x⌋ as an integer, exact for every finite x in i64 range (and much
/// cheaper than libm's software floor in the inner loop).
#[inline]
fn floor_i64(x: f64) -> i64 {
    let t = x as i64;
    if (t as f64) > x { t - 1 } else { t }
}

fn hit(map: &OccupancyGrid, col: i64, row: i64, t: f64) -> RayHit {
    RayHit {
        distance: t.max(0.0) * map.cell_size(),
        cell: Some((col, row)),
    }
}

fn cast(map: &OccupancyGrid, origin: Point, dir: Vector, max_range: f64, jumps: bool) -> RayHit {
    let ray = GridRay::new(map, origin, dir, max_range);
    let col = floor_i64(ray.u0);
    let row = i64::from(map.height()) - 1 - floor_i64(ray.v0);
    if map.is_occupied(col, row) {
        return hit(map, col, row, 0.0);
    }
    walk(map, &ray, col, row, max_range, jumps)
}

/// Exact cell-by-cell ray cast: distance to the first obstacle cell (the map
/// border included) along unit direction `dir`, or `max_range`.
pub fn cast_ray_dda(map: &OccupancyGrid, origin: Point, dir: Vector, max_range: f64) -> RayHit {
    cast(map, origin, dir, max_range, false)
}

/// The same cast, leaping through open space on the distance field; returns
/// exactly what [`cast_ray_dda`] returns.
pub fn cast_ray_marching(map: &OccupancyGrid, origin: Point, dir: Vector, max_range: f64) -> RayHit {
    cast(map, origin, dir, max_range, true)
}

/// Scans the map from `pose` (the sensor detection block). With `noise`,
/// each return is perturbed and clamped to [0, range].
pub fn scan(pose: &Pose, spec: &SensorSpec, map: &OccupancyGrid, mut noise: Option<&mut RangeNoise>) -> Scan {
    let n = spec.ray_count();
    let mut ranges = Vec::with_capacity(n);
    let mut points = Vec::with_capacity(n);
    let angle_min = spec.angle_min();
    // Ray directions by rotating the first one step by step: two libm calls
    // per scan instead of two per ray; the drift over 7200 rays stays below
    // 1e-12 rad and is the same on every target (plain IEEE arithmetic).
    let (s_inc, c_inc) = (libm::sin(spec.resolution), libm::cos(spec.resolution));
    let mut dir = heading_vector(pose.theta + angle_min);
    for k in 0..n {
        if k > 0 {
            dir = Vector::new(c_inc * dir.x - s_inc * dir.y, s_inc * dir.x + c_inc * dir.y);
        }
        let h = cast_ray_marching(map, pose.position(), dir, spec.range);
        let mut r = h.distance;
        if h.cell.is_some() {
            if let Some(nz) = noise.as_deref_mut() {
                r = (r + nz.sample()).clamp(0.0, spec.range);
            }
            if r < spec.range {
                points.push(pose.position() + dir * r);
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

    fn room() -> OccupancyGrid {
        let mut m = OccupancyGrid::new(100, 60, 1.0, Vector::zeros()).expect("map");
        m.edit(|e| e.fill_rect(70, 0, 72, 59, true));
        m
    }

    #[test]
    fn ray_toward_a_wall_measures_the_known_distance() {
        // The wall's left face is at x = 70; from x = 20.25 that is 49.75.
        let m = room();
        let o = Point::new(20.25, 30.5);
        for f in [cast_ray_dda, cast_ray_marching] {
            let h = f(&m, o, Vector::new(1.0, 0.0), 150.0);
            assert_eq!(h.distance, 49.75);
            assert_eq!(h.cell, Some((70, 29)));
            // Toward the left border at x = 0.
            let h = f(&m, o, Vector::new(-1.0, 0.0), 150.0);
            assert_eq!(h.distance, 20.25);
            // Out of range.
            let h = f(&m, o, Vector::new(1.0, 0.0), 30.0);
            assert_eq!((h.distance, h.cell), (30.0, None));
        }
        // At 60° the ray meets x = 70 after 49.75 / cos 60° = 99.5, but the
        // top border y = 60 first: (60 − 30.5) / sin 60°.
        let d = heading_vector(PI / 3.0);
        let h = cast_ray_dda(&m, o, d, 150.0);
        assert!((h.distance - 29.5 / (PI / 3.0).sin()).abs() < 1e-9);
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

    #[test]
    fn noise_is_seeded_and_reproducible() {
        let mut a = RangeNoise::new(1.0, 7);
        let mut b = RangeNoise::new(1.0, 7);
        let xs: Vec<f64> = (0..1000).map(|_| a.sample()).collect();
        let ys: Vec<f64> = (0..1000).map(|_| b.sample()).collect();
        assert_eq!(xs, ys);
        let mean = xs.iter().sum::<f64>() / 1000.0;
        let var = xs.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / 1000.0;
        assert!(mean.abs() < 0.1 && (var - 1.0).abs() < 0.15, "{mean} {var}");
    }
}
