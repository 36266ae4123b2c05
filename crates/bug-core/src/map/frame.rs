//! The frame of a grid — size, cell side, origin — and the cell ↔ world
//! conversions every grid of the crate shares.
//!
//! Entry point: [`grid_frame_accessors`], which gives a grid struct with
//! the fields `width`, `height` (`u32`), `cell_size` (`f64`) and `origin`
//! (`Vector`) the methods `width`, `height`, `cell_size`, `origin`, `index`,
//! `cell_of` and `cell_center`. [`OccupancyGrid`](super::OccupancyGrid) and
//! [`LogOddsGrid`](crate::mapping::LogOddsGrid) both use it, so the two
//! grids agree on the frame by construction: row 0 at the top, `origin` the
//! bottom-left corner. A macro rather than a shared field keeps both
//! structs' layouts and public methods as they were.

/// Defines the frame accessors inside an `impl` block of a grid struct with
/// the fields `width`, `height`, `cell_size` and `origin`.
macro_rules! grid_frame_accessors {
    () => {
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
        pub fn origin(&self) -> $crate::geom::Vector {
            self.origin
        }

        /// Row-major index of (col, row), or `None` outside the grid.
        pub fn index(&self, col: i64, row: i64) -> Option<usize> {
            if col < 0 || row < 0 || col >= i64::from(self.width) || row >= i64::from(self.height) {
                return None;
            }
            usize::try_from(row * i64::from(self.width) + col).ok()
        }

        /// The (col, row) of the cell containing a world point (may lie outside).
        pub fn cell_of(&self, p: $crate::geom::Point) -> (i64, i64) {
            let u = (p.x - self.origin.x) / self.cell_size;
            let v = (p.y - self.origin.y) / self.cell_size;
            let col = libm::floor(u) as i64;
            let row_from_bottom = libm::floor(v) as i64;
            // Saturating: a point far off the map (or a tiny cell size) must not
            // wrap round to a cell on the other side.
            (col, (i64::from(self.height) - 1).saturating_sub(row_from_bottom))
        }

        /// World centre of cell (col, row).
        pub fn cell_center(&self, col: i64, row: i64) -> $crate::geom::Point {
            $crate::geom::Point::new(
                self.origin.x + (col as f64 + 0.5) * self.cell_size,
                self.origin.y + (i64::from(self.height).saturating_sub(row) as f64 - 0.5) * self.cell_size,
            )
        }
    };
}

pub(crate) use grid_frame_accessors;
