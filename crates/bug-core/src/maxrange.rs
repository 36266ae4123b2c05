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
#[derive(Clone, Copy)]
struct GridRay {
    u0: f64,
    v0: f64,
    /// u0 − ½ and v0 − ½: where [`round_down`] wants the origin.
    u0_half: f64,
    v0_half: f64,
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
            u0_half: (origin.x - map.origin().x) / s - 0.5,
            v0_half: (origin.y - map.origin().y) / s - 0.5,
            dx: dir.x,
            dy: dir.y,
            inv_dx: inv(dir.x),
            inv_dy: inv(dir.y),
            t_max: max_range / s,
        }
    }

    /// The ray from the same origin and range in direction `dir`: the same
    /// bits as [`GridRay::new`] with that direction.
    fn toward(base: &Self, dir: Vector) -> Self {
        let inv = |d: f64| if d == 0.0 { 0.0 } else { 1.0 / d };
        Self {
            dx: dir.x,
            dy: dir.y,
            inv_dx: inv(dir.x),
            inv_dy: inv(dir.y),
            ..*base
        }
    }
}

fn miss(max_range: f64) -> RayHit {
    RayHit {
        distance: max_range,
        cell: None,
    }
}

/// The map as the walkers read it, looked up once per fan.
struct GridView<'a> {
    w: i64,
    h: i64,
    /// Index of the first cell of the bottom row, (h − 1)·w.
    top: i64,
    cells: &'a [bool],
    leap: &'a [f32],
}

impl<'a> GridView<'a> {
    fn new(map: &'a OccupancyGrid) -> Self {
        Self {
            w: i64::from(map.width()),
            h: i64::from(map.height()),
            top: (i64::from(map.height()) - 1) * i64::from(map.width()),
            cells: map.cells(),
            leap: map.leaps(),
        }
    }
}

/// One ray's walk through the grid, advanced one leap or one cell at a time
/// so that several rays can be interleaved (see [`cast_fan_marching`]).
/// Cells are counted as (col, j) with j from the bottom, like v.
#[derive(Clone, Copy)]
struct Walker {
    ray: GridRay,
    col: i64,
    j: i64,
    idx: usize,
    t_here: f64,
    /// Parameters at which the ray leaves the current column / row; NaN
    /// after a leap (recomputed on the next cell step).
    tx: f64,
    ty: f64,
    step_col: i64,
    step_j: i64,
    off_x: i64,
    off_y: i64,
}

/// How one advance of a [`Walker`] ended.
enum Advance {
    /// Still walking.
    On,
    /// Reached the range without meeting an obstacle.
    Miss,
    /// Entered obstacle cell (col, row) at parameter t.
    Hit(i64, i64, f64),
}

impl Walker {
    /// Starts at the ray's origin cell; the cell itself as the error when
    /// it is an obstacle (or outside the grid).
    fn start(map: &OccupancyGrid, ray: GridRay) -> Result<Self, (i64, i64)> {
        let col = floor_i64(ray.u0);
        let j = floor_i64(ray.v0);
        let row = i64::from(map.height()) - 1 - j;
        if map.is_occupied(col, row) {
            return Err((col, row));
        }
        let (step_col, off_x) = if ray.dx > 0.0 { (1, 1) } else { (-1, 0) };
        let (step_j, off_y) = if ray.dy > 0.0 { (1, 1) } else { (-1, 0) };
        Ok(Self {
            idx: (row * i64::from(map.width()) + col) as usize,
            ray,
            col,
            j,
            t_here: 0.0,
            tx: f64::NAN,
            ty: f64::NAN,
            step_col,
            step_j,
            off_x,
            off_y,
        })
    }

    /// Walks to the end: the obstacle cell met, or a miss at the range.
    #[inline]
    fn finish(&mut self, map: &OccupancyGrid, g: &GridView<'_>, jumps: bool, max_range: f64) -> RayHit {
        loop {
            if let Some(h) = ended(map, &self.advance(g, jumps), max_range) {
                return h;
            }
        }
    }

    /// A fresh walker from the same origin cell in direction `dir`.
    fn toward(&self, dir: Vector) -> Self {
        let ray = GridRay::toward(&self.ray, dir);
        let (step_col, off_x) = if ray.dx > 0.0 { (1, 1) } else { (-1, 0) };
        let (step_j, off_y) = if ray.dy > 0.0 { (1, 1) } else { (-1, 0) };
        Self {
            ray,
            step_col,
            step_j,
            off_x,
            off_y,
            ..*self
        }
    }

    /// Moves to the cell holding the point at `t_here`, known to be inside
    /// the grid (the border ring counts as obstacle in the clearance).
    #[inline(always)]
    fn locate(&mut self, g: &GridView<'_>) {
        self.col = round_down(self.ray.u0_half + self.t_here * self.ray.dx);
        self.j = round_down(self.ray.v0_half + self.t_here * self.ray.dy);
        self.idx = (g.top - self.j * g.w + self.col) as usize;
        self.tx = f64::NAN;
    }

    /// Where the ray leaves column `col`: always from the origin, so both
    /// casters get the same bits.
    #[inline(always)]
    fn exit_x(&self, col: i64) -> f64 {
        if self.ray.dx == 0.0 {
            f64::INFINITY
        } else {
            ((col + self.off_x) as f64 - self.ray.u0) * self.ray.inv_dx
        }
    }

    /// Where the ray leaves the row `j` cells from the bottom.
    #[inline(always)]
    fn exit_y(&self, j: i64) -> f64 {
        if self.ray.dy == 0.0 {
            f64::INFINITY
        } else {
            ((j + self.off_y) as f64 - self.ray.v0) * self.ray.inv_dy
        }
    }

    /// One leap on the distance field (with `jumps`) or one cell of the
    /// exact walk.
    #[inline(always)]
    fn advance(&mut self, g: &GridView<'_>, jumps: bool) -> Advance {
        if jumps {
            // Every point of this cell is at least the square clearance from
            // every obstacle square: the map's leap (that, less a hundredth
            // of a cell) is free. Square clearances are 0, 1, √2, …: a leap
            // of 0.99 still beats a cell step.
            let leap = g.leap[self.idx];
            if leap > 0.0 {
                self.t_here += f64::from(leap);
                if self.t_here > self.ray.t_max {
                    return Advance::Miss;
                }
                self.locate(g);
                return Advance::On;
            }
        }
        if self.tx.is_nan() {
            self.tx = self.exit_x(self.col);
            self.ty = self.exit_y(self.j);
        }
        let t = self.tx.min(self.ty);
        if t > self.ray.t_max {
            return Advance::Miss;
        }
        if self.tx < self.ty {
            self.col += self.step_col;
            self.tx = self.exit_x(self.col);
        } else {
            self.j += self.step_j;
            self.ty = self.exit_y(self.j);
        }
        let (col, row) = (self.col, g.h - 1 - self.j);
        if col < 0 || row < 0 || col >= g.w || row >= g.h {
            return Advance::Hit(col, row, t);
        }
        self.idx = (row * g.w + col) as usize;
        if g.cells[self.idx] {
            return Advance::Hit(col, row, t);
        }
        // After a leap that landed on a cell side, the walk may have started
        // in the cell behind; its exit then lies before the landing point.
        self.t_here = self.t_here.max(t);
        Advance::On
    }
}

/// The hit an ended walk reports.
fn ended(map: &OccupancyGrid, a: &Advance, max_range: f64) -> Option<RayHit> {
    match *a {
        Advance::On => None,
        Advance::Miss => Some(miss(max_range)),
        Advance::Hit(col, row, t) => Some(hit(map, col, row, t)),
    }
}

/// x rounded to the nearest integer (ties to even) for |x| < 2⁵¹, by adding
/// 1.5·2⁵², which puts the integer in the mantissa's low bits: two
/// instructions instead of a saturating conversion. Given x − ½ it is
/// ⌊x⌋, except on an exact integer (and within rounding of one), where it
/// may give the cell on the other side. The landing point then lies within
/// 10⁻¹² of both cells, far inside the leap's 0.01 margin, so either cell's
/// clearance bounds it; the walk resumes from that cell (never moving its
/// parameter back) and visits the same cells as the exact walk from there.
#[inline(always)]
fn round_down(x: f64) -> i64 {
    const MAGIC: f64 = 6_755_399_441_055_744.0;
    (x + MAGIC).to_bits() as i64 - MAGIC.to_bits() as i64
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
    let mut walker = match Walker::start(map, GridRay::new(map, origin, dir, max_range)) {
        Ok(w) => w,
        Err((col, row)) => return hit(map, col, row, 0.0),
    };
    walker.finish(map, &GridView::new(map), jumps, max_range)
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

/// Rays walked side by side by [`cast_fan_marching`]: enough independent
/// work to hide the latency of one ray's leap-load-leap chain.
const LANES: usize = 4;

/// [`cast_ray_marching`] for many rays from one origin, into `out` (cleared
/// first) in the order of `dirs`. Each ray gives exactly what the single
/// cast gives; the rays are only interleaved, four at a time, so that
/// the processor overlaps their dependent loads.
pub fn cast_fan_marching(map: &OccupancyGrid, origin: Point, dirs: &[Vector], max_range: f64, out: &mut Vec<RayHit>) {
    out.clear();
    let first = GridRay::new(map, origin, Vector::new(1.0, 0.0), max_range);
    let base = match Walker::start(map, first) {
        Ok(w) => w,
        Err((col, row)) => {
            // Every ray starts in the obstacle.
            out.resize(dirs.len(), hit(map, col, row, 0.0));
            return;
        }
    };
    out.resize(dirs.len(), miss(max_range));
    let g = GridView::new(map);
    // The first leap is the same for every ray: taken once here (0 + r is
    // r, so the bits match a single cast's).
    let r0 = f64::from(g.leap[base.idx]);
    let launch = |k: usize| {
        let mut w = base.toward(dirs[k]);
        if r0 > 0.0 && r0 <= w.ray.t_max {
            w.t_here = r0;
            w.locate(&g);
        }
        w
    };
    if dirs.len() < LANES {
        for (k, h) in out.iter_mut().enumerate() {
            *h = launch(k).finish(map, &g, true, max_range);
        }
        return;
    }
    let mut ids: [usize; LANES] = core::array::from_fn(|k| k);
    let mut lanes: [Walker; LANES] = core::array::from_fn(launch);
    let mut next = LANES;
    // Steady state: every lane busy, a finished ray replaced at once.
    while next < dirs.len() {
        for (id, lane) in ids.iter_mut().zip(&mut lanes) {
            if let Some(h) = ended(map, &lane.advance(&g, true), max_range) {
                out[*id] = h;
                if next < dirs.len() {
                    (*id, *lane) = (next, launch(next));
                    next += 1;
                } else {
                    *id = usize::MAX;
                }
            }
        }
    }
    // Drain the last rays.
    for (id, lane) in ids.iter().zip(&mut lanes) {
        if *id != usize::MAX {
            out[*id] = lane.finish(map, &g, true, max_range);
        }
    }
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
    fn rays_from_a_cell_corner_end_and_agree_with_the_cell_walk() {
        // Leaps from an integer origin along (almost) an axis land exactly on
        // cell sides, where the cheap floor may pick the cell behind: the
        // walk must still end, at the exact cell walk's hit.
        let m = room();
        let o = Point::new(20.0, 30.0);
        let (s_inc, c_inc) = (libm::sin(PI / 180.0), libm::cos(PI / 180.0));
        let mut dirs = alloc::vec![Vector::new(1.0, 0.0)];
        for _ in 1..360 {
            let d = dirs[dirs.len() - 1];
            dirs.push(Vector::new(c_inc * d.x - s_inc * d.y, s_inc * d.x + c_inc * d.y));
        }
        dirs.push(Vector::new(6.123_233_995_736_766e-17, -1.0));
        let mut fan = Vec::new();
        cast_fan_marching(&m, o, &dirs, 150.0, &mut fan);
        for (h, &d) in fan.iter().zip(&dirs) {
            let exact = cast_ray_dda(&m, o, d, 150.0);
            assert_eq!(*h, exact, "{d:?}");
            assert_eq!(cast_ray_marching(&m, o, d, 150.0), exact, "{d:?}");
        }
        // Straight down from y = 30 meets the bottom border after 30.
        assert_eq!(fan[360].distance, 30.0);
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
