//! The log-odds grid scans are fused into.
//!
//! Entry points: [`LogOddsGrid`] — built by [`LogOddsGrid::new`],
//! [`LogOddsGrid::covering`] or [`LogOddsGrid::like`], fed by
//! [`LogOddsGrid::insert`], read by [`LogOddsGrid::state`],
//! [`LogOddsGrid::cast`] and [`LogOddsGrid::to_occupancy_grid`].

use alloc::vec;
use alloc::vec::Vec;

use super::walk::Geometry;
use super::{BeamFan, Bounds, CellCounts, CellState, LogOddsParams, MAX_CELLS, MAX_SIDE, MappingError, scan_transform};
use crate::geom::{Point, SimilarityTransform, Vector, heading_vector};
use crate::map::{MapError, OccupancyGrid};
use crate::maxrange::Scan;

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

fn check_size(width: u64, height: u64) -> Result<(), MappingError> {
    if width > u64::from(MAX_SIDE) || height > u64::from(MAX_SIDE) || width * height > MAX_CELLS {
        return Err(MappingError::TooLarge { width, height });
    }
    Ok(())
}
