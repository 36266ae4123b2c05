//! A map's cells without its distance field: what an undo snapshot keeps
//! and what a summary of a map file (`bugsim map info`) reads, at one flag
//! a cell. [`MapCells::into_grid`] builds the [`OccupancyGrid`] (and its
//! distance field) back.

use alloc::vec::Vec;

use super::{MapError, OccupancyGrid};
use crate::geom::Vector;

/// A map's size, frame and occupancy flags, row-major from the top row as
/// in [`OccupancyGrid::cells`].
#[derive(Debug, Clone, PartialEq)]
pub struct MapCells {
    /// Columns.
    pub width: u32,
    /// Rows.
    pub height: u32,
    /// World units per cell.
    pub cell_size: f64,
    /// World position of the map's lower-left corner.
    pub origin: Vector,
    /// `true` where a cell is an obstacle.
    pub cells: Vec<bool>,
}

impl MapCells {
    /// Share of free cells, as [`OccupancyGrid::free_share`].
    pub fn free_share(&self) -> f64 {
        let free = self.cells.iter().filter(|&&o| !o).count();
        free as f64 / self.cells.len() as f64
    }

    /// World width (columns × cell size).
    pub fn world_width(&self) -> f64 {
        f64::from(self.width) * self.cell_size
    }

    /// World height (rows × cell size).
    pub fn world_height(&self) -> f64 {
        f64::from(self.height) * self.cell_size
    }

    /// The map these cells describe, its distance field computed; an
    /// error when they do not make one (as [`OccupancyGrid::from_cells`]).
    pub fn into_grid(self) -> Result<OccupancyGrid, MapError> {
        OccupancyGrid::from_cells(self.width, self.height, self.cell_size, self.origin, self.cells)
    }
}

impl From<&OccupancyGrid> for MapCells {
    fn from(map: &OccupancyGrid) -> Self {
        Self {
            width: map.width(),
            height: map.height(),
            cell_size: map.cell_size(),
            origin: map.origin(),
            cells: map.cells().to_vec(),
        }
    }
}
