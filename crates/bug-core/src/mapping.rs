//! Maps from laser scans (claims 2–3, \[0066\]–\[0071\]): scans taken at known
//! poses are fused into an occupancy grid.
//!
//! Entry points: [`LogOddsGrid`] (the fusion), [`LogOddsParams`] (its
//! increments and thresholds), [`BeamFan`] (one scan in its sensor frame),
//! [`Bounds`] (a grid that covers the data) and [`scan_points`] (the merged
//! point cloud of the patent's example).
//!
//! Frames. A scan is taken in a sensor frame A. Beam i leaves A's origin at
//! angle αᵢ = `angle_min` + i·`angle_increment` and returns at range rᵢ, so
//! its end point in A is p_A = rᵢ·(cos αᵢ, sin αᵢ). The patent's similarity
//! transform ([`SimilarityTransform`]) places it in the world W:
//! p_W = k·R(θ)·p_A + t_A, with θ the rotation of A in W, t_A the offset of
//! A's origin and k the scale from sensor units to world units. The beam
//! runs from t_A to p_W. The grid is in W, laid out like
//! [`OccupancyGrid`]: row 0 at the top, `origin` at the bottom-left corner.
//!
//! Fusion is the log-odds occupancy update (Moravec and Elfes, 1985; Thrun,
//! Burgard and Fox, *Probabilistic Robotics*, ch. 9). Each beam is walked
//! cell by cell (Amanatides and Woo, 1987, the same walk as
//! [`crate::maxrange`]): the cells it crosses are evidence of free space, the
//! cell its return lands in is evidence of an obstacle. A beam without a
//! return (range not finite, negative, or at least the max range) marks
//! free space only, up to the max range. Within one scan each cell changes
//! at most once — by [`LogOddsParams::hit`] if some beam ended in it, else by
//! [`LogOddsParams::miss`] if some beam crossed it — so a wall seen at a
//! grazing angle is not erased by the neighbouring beams of the same scan.
//! Log-odds stay within [`LogOddsParams::min`, `LogOddsParams::max`], so a
//! cell can change its mind when the world does.
//!
//! A return that lies on a cell boundary (as the simulated sensor's always
//! do) belongs to the cell the beam enters there, matching the convention of
//! [`crate::maxrange`]: fusing a simulated scan marks exactly the cells the
//! sensor hit.

use alloc::vec;
use alloc::vec::Vec;

use crate::geom::{Point, SimilarityTransform, Vector, heading_vector};
use crate::map::{MapError, OccupancyGrid};
use crate::maxrange::Scan;

/// Largest side of a fused grid, in cells.
pub const MAX_SIDE: u32 = 16_384;
/// Largest number of cells of a fused grid (64 Mi).
pub const MAX_CELLS: u64 = 1 << 26;

/// A cell boundary closer than this (in cells) to a beam's end point counts
/// as the end point itself, so rounding in the transform cannot move a
/// return into the cell in front of it.
const BOUNDARY_EPS_CELLS: f64 = 1e-6;

/// Errors building a fused map.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MappingError {
    /// The grid geometry is invalid.
    #[error(transparent)]
    Map(#[from] MapError),
    /// The grid would be larger than [`MAX_SIDE`] or [`MAX_CELLS`].
    #[error(
        "the map would be {width} x {height} cells, more than the limit ({MAX_SIDE} a side, {MAX_CELLS} cells); use a coarser resolution"
    )]
    TooLarge {
        /// Width that was asked for.
        width: u64,
        /// Height that was asked for.
        height: u64,
    },
    /// No scan gave a finite pose or return to size the grid by.
    #[error("no scan data to size the map by")]
    NoData,
    /// A log-odds parameter breaks its rule.
    #[error("log-odds parameter {field} = {value} is out of range: {rule}")]
    BadParam {
        /// Field name.
        field: &'static str,
        /// Its value.
        value: f32,
        /// The rule, in words.
        rule: &'static str,
    },
}

/// Log-odds increments and thresholds. Log-odds l = ln(p / (1 − p)); a cell
/// never observed has l = 0 (p = ½).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct LogOddsParams {
    /// Added when a beam ends in the cell: ln(0.7/0.3) ≈ 0.847 (a return is
    /// right 70 % of the time).
    pub hit: f32,
    /// Added when a beam crosses the cell: ln(0.4/0.6) ≈ −0.405.
    pub miss: f32,
    /// Lower clamp: −2.0 (p ≈ 0.12).
    pub min: f32,
    /// Upper clamp: 3.5 (p ≈ 0.97).
    pub max: f32,
    /// Occupied at or above ln(0.65/0.35) ≈ 0.619 (p ≥ 0.65): one hit is enough.
    pub occupied_threshold: f32,
    /// Free at or below ln(0.35/0.65) ≈ −0.619 (p ≤ 0.35): two misses are enough.
    pub free_threshold: f32,
}

impl Default for LogOddsParams {
    fn default() -> Self {
        Self {
            hit: 0.847_298,
            miss: -0.405_465,
            min: -2.0,
            max: 3.5,
            occupied_threshold: 0.619_039,
            free_threshold: -0.619_039,
        }
    }
}

impl LogOddsParams {
    /// Checks hit > 0 > miss, min < 0 < max, and
    /// min ≤ free_threshold < occupied_threshold ≤ max.
    pub fn validate(&self) -> Result<(), MappingError> {
        let bad = |field, value, rule| Err(MappingError::BadParam { field, value, rule });
        let all = [
            self.hit,
            self.miss,
            self.min,
            self.max,
            self.occupied_threshold,
            self.free_threshold,
        ];
        if all.iter().any(|v| !v.is_finite()) {
            return bad("hit/miss/min/max/thresholds", f32::NAN, "must be finite");
        }
        if self.hit <= 0.0 {
            return bad("hit", self.hit, "must be positive");
        }
        if self.miss >= 0.0 {
            return bad("miss", self.miss, "must be negative");
        }
        if self.min >= 0.0 || self.max <= 0.0 {
            return bad("min/max", self.min, "min must be negative and max positive");
        }
        if !(self.min <= self.free_threshold && self.free_threshold < self.occupied_threshold) {
            return bad(
                "free_threshold",
                self.free_threshold,
                "must be in [min, occupied_threshold)",
            );
        }
        if self.occupied_threshold > self.max {
            return bad("occupied_threshold", self.occupied_threshold, "must be at most max");
        }
        Ok(())
    }
}

/// What the fused map says about a cell.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum CellState {
    /// Not enough evidence either way (or never observed).
    Unknown,
    /// Log-odds at or below the free threshold.
    Free,
    /// Log-odds at or above the occupied threshold.
    Occupied,
}

/// Counts of cells by state.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct CellCounts {
    /// Occupied cells.
    pub occupied: usize,
    /// Free cells.
    pub free: usize,
    /// Unknown cells.
    pub unknown: usize,
}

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

/// An occupancy grid of log-odds that scans are fused into.
#[derive(Debug, Clone, PartialEq)]
pub struct LogOddsGrid {
    width: u32,
    height: u32,
    cell_size: f64,
    origin: Vector,
    params: LogOddsParams,
    log_odds: Vec<f32>,
    /// Number of the last scan that hit the cell (0 = never).
    hit_stamp: Vec<u32>,
    /// Number of the last scan that crossed the cell (0 = never).
    miss_stamp: Vec<u32>,
    scans: u32,
    crossed: Vec<usize>,
}

impl LogOddsGrid {
    /// An unobserved grid of `width` × `height` cells of side `cell_size`,
    /// its bottom-left corner at `origin`.
    pub fn new(
        width: u32,
        height: u32,
        cell_size: f64,
        origin: Vector,
        params: LogOddsParams,
    ) -> Result<Self, MappingError> {
        params.validate()?;
        if width == 0 || height == 0 {
            return Err(MapError::BadSize { width, height }.into());
        }
        if !(cell_size.is_finite() && cell_size > 0.0) {
            return Err(MapError::BadCellSize(cell_size).into());
        }
        check_size(u64::from(width), u64::from(height))?;
        let n = width as usize * height as usize;
        Ok(Self {
            width,
            height,
            cell_size,
            origin,
            params,
            log_odds: vec![0.0; n],
            hit_stamp: vec![0; n],
            miss_stamp: vec![0; n],
            scans: 0,
            crossed: Vec::new(),
        })
    }

    /// A grid covering `bounds` plus `margin` cells on every side, its
    /// corners on multiples of `cell_size` (so world (0, 0) is a cell corner).
    pub fn covering(bounds: &Bounds, cell_size: f64, margin: u32, params: LogOddsParams) -> Result<Self, MappingError> {
        if bounds.is_empty() {
            return Err(MappingError::NoData);
        }
        if !(cell_size.is_finite() && cell_size > 0.0) {
            return Err(MapError::BadCellSize(cell_size).into());
        }
        let m = f64::from(margin);
        let c0 = libm::floor(bounds.min.x / cell_size) - m;
        let r0 = libm::floor(bounds.min.y / cell_size) - m;
        let c1 = libm::floor(bounds.max.x / cell_size) + 1.0 + m;
        let r1 = libm::floor(bounds.max.y / cell_size) + 1.0 + m;
        let (w, h) = (c1 - c0, r1 - r0);
        if !(w <= f64::from(MAX_SIDE) && h <= f64::from(MAX_SIDE)) {
            return Err(MappingError::TooLarge {
                width: w.min(u64::MAX as f64) as u64,
                height: h.min(u64::MAX as f64) as u64,
            });
        }
        let origin = Vector::new(c0 * cell_size, r0 * cell_size);
        Self::new(w as u32, h as u32, cell_size, origin, params)
    }

    /// A grid with the geometry of `map` grown by `ring` cells on every side.
    pub fn like(map: &OccupancyGrid, ring: u32, params: LogOddsParams) -> Result<Self, MappingError> {
        let s = map.cell_size();
        let grow = |n: u32| n.saturating_add(ring.saturating_mul(2));
        let origin = map.origin() - Vector::new(f64::from(ring) * s, f64::from(ring) * s);
        Self::new(grow(map.width()), grow(map.height()), s, origin, params)
    }

    /// Width in cells.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height in cells.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// Side of one cell in world units.
    pub fn cell_size(&self) -> f64 {
        self.cell_size
    }

    /// World position of the bottom-left corner.
    pub fn origin(&self) -> Vector {
        self.origin
    }

    /// The increments and thresholds.
    pub fn params(&self) -> &LogOddsParams {
        &self.params
    }

    /// Number of scans fused so far.
    pub fn scans(&self) -> u32 {
        self.scans
    }

    fn geometry(&self) -> Geometry {
        Geometry {
            width: self.width,
            height: self.height,
            cell_size: self.cell_size,
            origin: self.origin,
        }
    }

    /// Row-major index of (col, row), or `None` outside the grid.
    pub fn index(&self, col: i64, row: i64) -> Option<usize> {
        if col < 0 || row < 0 || col >= i64::from(self.width) || row >= i64::from(self.height) {
            return None;
        }
        usize::try_from(row * i64::from(self.width) + col).ok()
    }

    /// The (col, row) of the cell containing a world point (may lie outside).
    pub fn cell_of(&self, p: Point) -> (i64, i64) {
        let col = libm::floor((p.x - self.origin.x) / self.cell_size) as i64;
        let from_bottom = libm::floor((p.y - self.origin.y) / self.cell_size) as i64;
        (col, i64::from(self.height) - 1 - from_bottom)
    }

    /// World centre of cell (col, row).
    pub fn cell_center(&self, col: i64, row: i64) -> Point {
        Point::new(
            self.origin.x + (col as f64 + 0.5) * self.cell_size,
            self.origin.y + ((i64::from(self.height) - row) as f64 - 0.5) * self.cell_size,
        )
    }

    /// Log-odds of cell `index`.
    pub fn log_odds(&self, index: usize) -> f32 {
        self.log_odds[index]
    }

    /// Occupancy probability of cell `index`, 1 / (1 + e^−l).
    pub fn probability(&self, index: usize) -> f64 {
        1.0 / (1.0 + libm::exp(-f64::from(self.log_odds[index])))
    }

    /// State of cell `index` under the thresholds.
    pub fn state(&self, index: usize) -> CellState {
        let l = self.log_odds[index];
        if l >= self.params.occupied_threshold {
            CellState::Occupied
        } else if l <= self.params.free_threshold {
            CellState::Free
        } else {
            CellState::Unknown
        }
    }

    /// Whether cell `index` is occupied under the thresholds.
    pub fn is_occupied(&self, index: usize) -> bool {
        self.log_odds[index] >= self.params.occupied_threshold
    }

    /// Whether any beam has crossed or ended in cell `index`.
    pub fn is_observed(&self, index: usize) -> bool {
        self.hit_stamp[index] != 0 || self.miss_stamp[index] != 0
    }

    /// Cells by state.
    pub fn counts(&self) -> CellCounts {
        let mut c = CellCounts::default();
        for i in 0..self.log_odds.len() {
            match self.state(i) {
                CellState::Occupied => c.occupied += 1,
                CellState::Free => c.free += 1,
                CellState::Unknown => c.unknown += 1,
            }
        }
        c
    }

    /// Share of cells some beam has crossed or ended in, in [0, 1].
    pub fn observed_share(&self) -> f64 {
        let seen = (0..self.log_odds.len()).filter(|&i| self.is_observed(i)).count();
        seen as f64 / self.log_odds.len() as f64
    }

    /// Fuses one scan of `beams` taken by a sensor placed by `sensor`.
    pub fn insert(&mut self, sensor: &SimilarityTransform, beams: &BeamFan<'_>) {
        self.scans = self.scans.checked_add(1).unwrap_or(1);
        let stamp = self.scans;
        let origin = Point::from(sensor.translation);
        let geometry = self.geometry();
        let mut crossed = core::mem::take(&mut self.crossed);
        crossed.clear();
        for (i, &r) in beams.ranges.iter().enumerate() {
            let hit = beams.is_return(r);
            let reach = if hit { r } else { beams.max_range };
            if !(reach.is_finite() && reach >= 0.0) {
                continue;
            }
            let end = sensor.apply(Point::from(heading_vector(beams.angle(i)) * reach));
            let (hit_stamp, log_odds, params) = (&mut self.hit_stamp, &mut self.log_odds, &self.params);
            geometry.walk(origin, end, |cell, _, holds_end| {
                if holds_end && hit {
                    if hit_stamp[cell] != stamp {
                        hit_stamp[cell] = stamp;
                        log_odds[cell] = (log_odds[cell] + params.hit).min(params.max);
                    }
                } else {
                    crossed.push(cell);
                }
                true
            });
        }
        for &cell in &crossed {
            if self.hit_stamp[cell] != stamp && self.miss_stamp[cell] != stamp {
                self.miss_stamp[cell] = stamp;
                let l = self.log_odds[cell] + self.params.miss;
                self.log_odds[cell] = l.max(self.params.min);
            }
        }
        self.crossed = crossed;
    }

    /// Fuses a [`Scan`] taken at `scan.pose`, its ranges scaled by `k`.
    pub fn insert_scan(&mut self, scan: &Scan, k: f64) {
        self.insert(&scan_transform(scan, k), &BeamFan::of_scan(scan));
    }

    /// Distance from `origin` along unit `dir` to the first occupied cell's
    /// boundary, or `None` within `max_range` (world units). Cells outside
    /// the grid count as free.
    pub fn cast(&self, origin: Point, dir: Vector, max_range: f64) -> Option<f64> {
        let end = origin + dir * max_range;
        let mut found = None;
        self.geometry().walk(origin, end, |cell, t, _| {
            if self.is_occupied(cell) {
                found = Some(t * max_range);
                false
            } else {
                true
            }
        });
        found
    }

    /// The fused map as an [`OccupancyGrid`]: occupied cells are obstacles,
    /// free cells free, unknown cells obstacles when `unknown_is_obstacle`.
    pub fn to_occupancy_grid(&self, unknown_is_obstacle: bool) -> Result<OccupancyGrid, MappingError> {
        let cells = (0..self.log_odds.len())
            .map(|i| match self.state(i) {
                CellState::Occupied => true,
                CellState::Free => false,
                CellState::Unknown => unknown_is_obstacle,
            })
            .collect();
        Ok(OccupancyGrid::from_cells(
            self.width,
            self.height,
            self.cell_size,
            self.origin,
            cells,
        )?)
    }
}

/// The geometry of a grid, detached from its cells so a walk can run while
/// the cells are being edited.
#[derive(Debug, Clone, Copy)]
struct Geometry {
    width: u32,
    height: u32,
    cell_size: f64,
    origin: Vector,
}

impl Geometry {
    /// Walks the cells the segment `a` → `b` crosses inside the grid, in
    /// order, calling `visit(index, t_enter, holds_end)` with `t_enter` the
    /// segment parameter (0 at `a`, 1 at `b`) where the walk enters the cell
    /// and `holds_end` true for the cell holding `b`. Stops when `visit`
    /// returns false, at `b`, or where the segment leaves the grid.
    fn walk(&self, a: Point, b: Point, mut visit: impl FnMut(usize, f64, bool) -> bool) {
        let s = self.cell_size;
        let (u0, v0) = ((a.x - self.origin.x) / s, (a.y - self.origin.y) / s);
        let (du, dv) = ((b.x - a.x) / s, (b.y - a.y) / s);
        let (w, h) = (i64::from(self.width), i64::from(self.height));
        let Some((t0, _)) = clip(u0, v0, du, dv, w as f64, h as f64) else {
            return;
        };
        let len = libm::sqrt(du * du + dv * dv);
        let eps = if len > 0.0 { BOUNDARY_EPS_CELLS / len } else { 0.0 };
        let mut i = (libm::floor(u0 + t0 * du) as i64).clamp(0, w - 1);
        let mut j = (libm::floor(v0 + t0 * dv) as i64).clamp(0, h - 1);
        let (step_i, mut next_x, delta_x) = axis(u0, du, i);
        let (step_j, mut next_y, delta_y) = axis(v0, dv, j);
        let mut t_enter = t0;
        while (0..w).contains(&i) && (0..h).contains(&j) {
            let holds_end = next_x.min(next_y) > 1.0 + eps;
            let cell = ((h - 1 - j) * w + i) as usize;
            if !visit(cell, t_enter, holds_end) || holds_end {
                return;
            }
            if next_x < next_y {
                i += step_i;
                t_enter = next_x;
                next_x += delta_x;
            } else {
                j += step_j;
                t_enter = next_y;
                next_y += delta_y;
            }
        }
    }
}

/// Step direction, parameter of the first boundary crossing and parameter
/// spacing of boundaries along one axis, starting in `cell`.
fn axis(p0: f64, d: f64, cell: i64) -> (i64, f64, f64) {
    if d > 0.0 {
        (1, ((cell + 1) as f64 - p0) / d, 1.0 / d)
    } else if d < 0.0 {
        (-1, (cell as f64 - p0) / d, -1.0 / d)
    } else {
        (0, f64::INFINITY, f64::INFINITY)
    }
}

/// Clips the segment p(t) = (u0 + t·du, v0 + t·dv), t ∈ [0, 1], to the box
/// [0, w] × [0, h] (Liang–Barsky); `None` when it misses the box.
fn clip(u0: f64, v0: f64, du: f64, dv: f64, w: f64, h: f64) -> Option<(f64, f64)> {
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, q) in [(-du, u0), (du, w - u0), (-dv, v0), (dv, h - v0)] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
    }
    (t0 <= t1 && t0.is_finite() && t1.is_finite()).then_some((t0, t1))
}

fn check_size(width: u64, height: u64) -> Result<(), MappingError> {
    if width > u64::from(MAX_SIDE) || height > u64::from(MAX_SIDE) || width * height > MAX_CELLS {
        return Err(MappingError::TooLarge { width, height });
    }
    Ok(())
}

#[cfg(test)]
mod tests;
