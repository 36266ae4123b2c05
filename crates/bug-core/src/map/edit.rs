//! Editing an [`OccupancyGrid`]: cells change in batches, and the distance
//! field is recomputed once per batch.
//!
//! Entry points: [`OccupancyGrid::edit`] (a batch through a [`GridEdit`])
//! and [`OccupancyGrid::set`] (one cell).

use super::OccupancyGrid;

impl OccupancyGrid {
    /// Sets one cell and updates the distance field.
    pub fn set(&mut self, col: i64, row: i64, occupied: bool) {
        self.edit(|e| e.set(col, row, occupied));
    }

    /// Applies a batch of edits, then updates the distance field once.
    pub fn edit<R>(&mut self, f: impl FnOnce(&mut GridEdit<'_>) -> R) -> R {
        let mut edit = GridEdit {
            width: self.width,
            height: self.height,
            cells: alloc::sync::Arc::make_mut(&mut self.occupied),
            changed: false,
        };
        let out = f(&mut edit);
        if edit.changed {
            self.recompute_distance();
        }
        out
    }
}

/// A batch edit of an [`OccupancyGrid`]'s cells; the distance field is
/// refreshed when the edit ends.
#[derive(Debug)]
pub struct GridEdit<'a> {
    width: u32,
    height: u32,
    cells: &'a mut [bool],
    changed: bool,
}

impl GridEdit<'_> {
    /// Sets cell (col, row); cells outside the grid are ignored.
    pub fn set(&mut self, col: i64, row: i64, occupied: bool) {
        if col < 0 || row < 0 || col >= i64::from(self.width) || row >= i64::from(self.height) {
            return;
        }
        let i = (row * i64::from(self.width) + col) as usize;
        if self.cells[i] != occupied {
            self.cells[i] = occupied;
            self.changed = true;
        }
    }

    /// Sets every cell of the inclusive rectangle of cells.
    pub fn fill_rect(&mut self, col0: i64, row0: i64, col1: i64, row1: i64, occupied: bool) {
        let (c0, c1) = (col0.min(col1), col0.max(col1));
        let (r0, r1) = (row0.min(row1), row0.max(row1));
        for r in r0.max(0)..=r1.min(i64::from(self.height) - 1) {
            for c in c0.max(0)..=c1.min(i64::from(self.width) - 1) {
                self.set(c, r, occupied);
            }
        }
    }

    /// Sets every cell whose centre lies within `radius` cells of (col, row).
    pub fn fill_disc(&mut self, col: f64, row: f64, radius: f64, occupied: bool) {
        let r = libm::ceil(radius) as i64;
        let (cc, rr) = (libm::floor(col) as i64, libm::floor(row) as i64);
        for dr in -r..=r {
            for dc in -r..=r {
                let (c, w) = (cc + dc, rr + dr);
                let dx = c as f64 + 0.5 - col;
                let dy = w as f64 + 0.5 - row;
                if dx * dx + dy * dy <= radius * radius {
                    self.set(c, w, occupied);
                }
            }
        }
    }

    /// Clears (or fills) the whole grid.
    pub fn fill_all(&mut self, occupied: bool) {
        for c in self.cells.iter_mut() {
            if *c != occupied {
                *c = occupied;
                self.changed = true;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::geom::Vector;
    use crate::map::OccupancyGrid;

    #[test]
    fn edits_refresh_the_distance_field() {
        let mut g = OccupancyGrid::new(21, 21, 1.0, Vector::zeros()).expect("map");
        let centre = g.index(10, 10).expect("inside");
        assert_eq!(g.distance_cells(centre), 11.0);
        g.set(13, 10, true);
        assert_eq!(g.distance_cells(centre), 3.0);
        g.set(13, 10, false);
        assert_eq!(g.distance_cells(centre), 11.0);
    }
}
