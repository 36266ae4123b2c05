//! The environment map: an occupancy grid and its distance field.
//!
//! Entry points: [`OccupancyGrid`] (the patent's 400 × 640 map matrix),
//! edited in batches through [`OccupancyGrid::edit`] and a [`GridEdit`];
//! its distance field ([`OccupancyGrid::distance_cells`],
//! [`OccupancyGrid::clearance_at`]), an exact Euclidean distance transform
//! recomputed after every edit so ray marching and clearance queries are
//! never stale; and [`MapError`].
//!
//! World frame: X to the right, Y up; `origin` is the world position of the
//! map's bottom-left corner. Image row 0 is the top, so the centre of cell
//! (col, row) is (origin.x + (col + ½)·s, origin.y + (height − row − ½)·s).
//! Everything outside the grid counts as obstacle (the map border).

mod cells;
mod distance;
mod edit;
mod frame;
mod sample;

pub use cells::MapCells;
pub use edit::GridEdit;
pub(crate) use frame::grid_frame_accessors;

use alloc::sync::Arc;
use alloc::vec;
use alloc::vec::Vec;

use crate::geom::{Point, Vector};
use crate::number::{MAX_WORLD_EXTENT, Short};

/// Errors building or editing a map.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MapError {
    /// Width or height is zero or the cell count overflows.
    #[error("map size {width} x {height} is invalid (both must be at least 1)")]
    BadSize {
        /// Requested width in cells.
        width: u32,
        /// Requested height in cells.
        height: u32,
    },
    /// The cell size is not a positive finite number.
    #[error("cell size {0} is invalid (must be positive and finite)")]
    BadCellSize(f64),
    /// The map's corners lie farther than
    /// [`MAX_WORLD_EXTENT`] from the world
    /// origin (a huge cell size or origin), where squared distances
    /// overflow.
    #[error(
        "cell size {} with origin ({}, {}) puts the map beyond {} world units",
        Short(*cell_size), Short(*origin_x), Short(*origin_y), Short(MAX_WORLD_EXTENT)
    )]
    BeyondWorld {
        /// The cell size.
        cell_size: f64,
        /// The origin's x.
        origin_x: f64,
        /// The origin's y.
        origin_y: f64,
    },
    /// The cell vector does not hold width × height cells.
    #[error("map data holds {got} cells, expected {expected}")]
    BadData {
        /// Cells given.
        got: usize,
        /// Cells expected.
        expected: usize,
    },
    /// A text fixture has rows of different lengths.
    #[error("text map row {row} has {got} characters, expected {expected}")]
    RaggedText {
        /// Row index (0 = top).
        row: usize,
        /// Its length.
        got: usize,
        /// Length of the first row.
        expected: usize,
    },
}

/// An occupancy grid with a distance field (the patent's global map array).
///
/// ```
/// use bug_core::map::OccupancyGrid;
/// use bug_core::geom::Point;
///
/// // A 6 × 3 room, one obstacle cell drawn as text (row 0 at the top).
/// let mut map = OccupancyGrid::from_text(&["......", "...#..", "......"]).unwrap();
/// assert!(map.is_occupied(3, 1));
/// assert!(map.is_occupied(-1, 0), "outside the grid is the border wall");
/// // Cell (0, 1) is 1 cell from the border, 3 from the obstacle.
/// assert_eq!(map.clearance_at(map.cell_center(0, 1)), 1.0);
/// // Edits come in batches; the distance field follows.
/// map.edit(|e| e.fill_rect(0, 0, 5, 0, true));
/// assert!(map.is_occupied_at(Point::new(0.5, 2.5)));
/// assert_eq!(map.free_share(), 11.0 / 18.0);
/// ```
///
/// The cells and the fields derived from them are shared between clones
/// (copied on the first edit of a clone), so a clone — a simulation's
/// checkpoint, a comparison's run — costs no copy of the map.
#[derive(Debug, Clone, PartialEq)]
pub struct OccupancyGrid {
    width: u32,
    height: u32,
    cell_size: f64,
    origin: Vector,
    occupied: Arc<[bool]>,
    /// Euclidean distance, in cells, from each cell centre to the nearest
    /// obstacle cell centre (the border ring included).
    distance: Arc<[f32]>,
    /// The ray marcher's leap from each cell: its square clearance less a
    /// hundredth of a cell, or 0 where that is under half a cell.
    leap: Arc<[f32]>,
}

impl OccupancyGrid {
    /// A free map of `width` × `height` cells of side `cell_size`, its
    /// bottom-left corner at `origin`.
    pub fn new(width: u32, height: u32, cell_size: f64, origin: Vector) -> Result<Self, MapError> {
        let n = cell_count(width, height)?;
        Self::from_cells(width, height, cell_size, origin, vec![false; n])
    }

    /// A map from row-major cells (row 0 at the top), `true` = obstacle.
    pub fn from_cells(
        width: u32,
        height: u32,
        cell_size: f64,
        origin: Vector,
        occupied: Vec<bool>,
    ) -> Result<Self, MapError> {
        let n = cell_count(width, height)?;
        if !(cell_size.is_finite() && cell_size > 0.0) {
            return Err(MapError::BadCellSize(cell_size));
        }
        let far = |v: f64| v.is_nan() || v.abs() > MAX_WORLD_EXTENT;
        let (right, top) = (f64::from(width) * cell_size, f64::from(height) * cell_size);
        if far(origin.x) || far(origin.y) || far(origin.x + right) || far(origin.y + top) {
            return Err(MapError::BeyondWorld {
                cell_size,
                origin_x: origin.x,
                origin_y: origin.y,
            });
        }
        if occupied.len() != n {
            return Err(MapError::BadData {
                got: occupied.len(),
                expected: n,
            });
        }
        let mut grid = Self {
            width,
            height,
            cell_size,
            origin,
            occupied: occupied.into(),
            distance: Arc::from([]),
            leap: Arc::from([]),
        };
        grid.recompute_distance();
        Ok(grid)
    }

    /// A map from text rows, top row first: `#` is an obstacle, anything else
    /// free. Cell size 1, origin (0, 0). Handy for fixtures a reader can see.
    pub fn from_text(rows: &[&str]) -> Result<Self, MapError> {
        let height = rows.len();
        let width = rows.first().map_or(0, |r| r.chars().count());
        let mut cells = Vec::with_capacity(width * height);
        for (row, text) in rows.iter().enumerate() {
            let got = text.chars().count();
            if got != width {
                return Err(MapError::RaggedText {
                    row,
                    got,
                    expected: width,
                });
            }
            cells.extend(text.chars().map(|c| c == '#'));
        }
        let (w, h) = (u32::try_from(width).unwrap_or(0), u32::try_from(height).unwrap_or(0));
        Self::from_cells(w, h, 1.0, Vector::zeros(), cells)
    }

    grid_frame_accessors!();

    /// World width of the map.
    pub fn world_width(&self) -> f64 {
        f64::from(self.width) * self.cell_size
    }

    /// World height of the map.
    pub fn world_height(&self) -> f64 {
        f64::from(self.height) * self.cell_size
    }

    /// Row-major cells, row 0 at the top; `true` = obstacle.
    pub fn cells(&self) -> &[bool] {
        &self.occupied
    }

    /// Whether cell (col, row) is an obstacle; outside the grid is obstacle.
    pub fn is_occupied(&self, col: i64, row: i64) -> bool {
        match self.index(col, row) {
            Some(i) => self.occupied[i],
            None => true,
        }
    }

    /// Whether the cell containing a world point is an obstacle.
    pub fn is_occupied_at(&self, p: Point) -> bool {
        let (c, r) = self.cell_of(p);
        self.is_occupied(c, r)
    }

    /// Whether a world point lies inside the map rectangle.
    pub fn contains(&self, p: Point) -> bool {
        let (c, r) = self.cell_of(p);
        self.index(c, r).is_some()
    }

    /// Share of cells that are free, in [0, 1].
    pub fn free_share(&self) -> f64 {
        let free = self.occupied.iter().filter(|&&o| !o).count();
        free as f64 / self.occupied.len() as f64
    }
}

fn cell_count(width: u32, height: u32) -> Result<usize, MapError> {
    let bad = MapError::BadSize { width, height };
    if width == 0 || height == 0 {
        return Err(bad);
    }
    (width as usize).checked_mul(height as usize).ok_or(bad)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frame_puts_row_zero_at_the_top() {
        let g = OccupancyGrid::new(4, 3, 1.0, Vector::zeros()).expect("map");
        let top_left = g.cell_center(0, 0);
        assert_eq!((top_left.x, top_left.y), (0.5, 2.5));
        assert_eq!(g.cell_of(Point::new(0.5, 2.5)), (0, 0));
        assert_eq!(g.cell_of(Point::new(3.9, 0.1)), (3, 2));
        assert!(g.is_occupied(-1, 0) && g.is_occupied(0, 3), "border is obstacle");
    }

    #[test]
    fn bad_sizes_are_rejected() {
        assert!(matches!(
            OccupancyGrid::new(0, 3, 1.0, Vector::zeros()),
            Err(MapError::BadSize { .. })
        ));
        assert!(matches!(
            OccupancyGrid::new(3, 3, f64::NAN, Vector::zeros()),
            Err(MapError::BadCellSize(_))
        ));
        assert!(matches!(
            OccupancyGrid::new(640, 400, 1e308, Vector::zeros()),
            Err(MapError::BeyondWorld { .. })
        ));
        let e = OccupancyGrid::new(4, 4, 1.0, Vector::new(f64::NAN, 0.0)).expect_err("NaN origin");
        assert_eq!(
            alloc::string::ToString::to_string(&e),
            "cell size 1 with origin (NaN, 0) puts the map beyond 1e9 world units"
        );
        assert!(matches!(
            OccupancyGrid::from_text(&["..", "."]),
            Err(MapError::RaggedText { row: 1, .. })
        ));
    }
}
