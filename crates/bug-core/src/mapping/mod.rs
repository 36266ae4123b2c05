//! Maps from laser scans (claims 2–3, \[0066\]–\[0071\]): scans taken at known
//! poses are fused into an occupancy grid.
//!
//! Entry points: [`LogOddsGrid`] (the fusion: [`LogOddsGrid::insert`],
//! [`LogOddsGrid::to_occupancy_grid`]), [`LogOddsParams`] (its increments
//! and thresholds), [`BeamFan`] (one scan in its sensor frame), [`Bounds`]
//! (a grid that covers the data), [`scan_points`] (the merged point cloud
//! of the patent's example) and [`MappingError`].
//!
//! Frames. A scan is taken in a sensor frame A. Beam i leaves A's origin at
//! angle αᵢ = `angle_min` + i·`angle_increment` and returns at range rᵢ, so
//! its end point in A is p_A = rᵢ·(cos αᵢ, sin αᵢ). The patent's similarity
//! transform ([`SimilarityTransform`](crate::geom::SimilarityTransform))
//! places it in the world W: p_W = k·R(θ)·p_A + t_A, with θ the rotation of
//! A in W, t_A the offset of A's origin and k the scale from sensor units to
//! world units. The beam runs from t_A to p_W. The grid is in W, laid out
//! like [`OccupancyGrid`](crate::map::OccupancyGrid): row 0 at the top,
//! `origin` at the bottom-left corner.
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

mod beams;
mod grid;
mod walk;

pub use beams::{BeamFan, Bounds, scan_points, scan_transform};
pub use grid::LogOddsGrid;

use crate::map::MapError;

/// Largest side of a fused grid, in cells.
pub const MAX_SIDE: u32 = 16_384;
/// Largest number of cells of a fused grid (64 Mi).
pub const MAX_CELLS: u64 = 1 << 26;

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

#[cfg(test)]
mod tests;
