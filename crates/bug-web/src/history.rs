//! Undo and redo of map edits.
//!
//! Entry point: [`History`]. Before each edit the app pushes a
//! [`MapSnapshot`] of the map; undo swaps the current map with the last
//! snapshot, redo swaps back. Snapshots keep the cells only (one byte per
//! cell); the distance field is rebuilt by `OccupancyGrid::from_cells`.

use bug_core::prelude::*;

/// How many edits can be undone.
pub const UNDO_DEPTH: usize = 64;

/// A map's cells and geometry, enough to rebuild it.
#[derive(Debug, Clone, PartialEq)]
pub struct MapSnapshot {
    width: u32,
    height: u32,
    cell_size: f64,
    origin: Vector,
    cells: Vec<bool>,
}

impl MapSnapshot {
    /// Takes a snapshot of `map`.
    pub fn of(map: &OccupancyGrid) -> Self {
        Self {
            width: map.width(),
            height: map.height(),
            cell_size: map.cell_size(),
            origin: map.origin(),
            cells: map.cells().to_vec(),
        }
    }

    /// Rebuilds the map (distance field included); `None` if the snapshot
    /// is somehow inconsistent.
    pub fn restore(&self) -> Option<OccupancyGrid> {
        OccupancyGrid::from_cells(self.width, self.height, self.cell_size, self.origin, self.cells.clone()).ok()
    }
}

/// The undo and redo stacks.
#[derive(Debug, Clone, Default)]
pub struct History {
    undo: Vec<MapSnapshot>,
    redo: Vec<MapSnapshot>,
}

impl History {
    /// Records `map` as it is before an edit; clears the redo stack.
    pub fn record(&mut self, map: &OccupancyGrid) {
        let snap = MapSnapshot::of(map);
        if self.undo.last() == Some(&snap) {
            return;
        }
        self.undo.push(snap);
        if self.undo.len() > UNDO_DEPTH {
            self.undo.remove(0);
        }
        self.redo.clear();
    }

    /// Whether there is an edit to undo.
    pub fn can_undo(&self) -> bool {
        !self.undo.is_empty()
    }

    /// Whether there is an undone edit to redo.
    pub fn can_redo(&self) -> bool {
        !self.redo.is_empty()
    }

    /// Undoes the last edit of `map`; returns whether anything changed.
    pub fn undo(&mut self, map: &mut OccupancyGrid) -> bool {
        Self::swap(&mut self.undo, &mut self.redo, map)
    }

    /// Redoes the last undone edit of `map`; returns whether anything changed.
    pub fn redo(&mut self, map: &mut OccupancyGrid) -> bool {
        Self::swap(&mut self.redo, &mut self.undo, map)
    }

    /// Forgets every edit (a new document was opened).
    pub fn clear(&mut self) {
        self.undo.clear();
        self.redo.clear();
    }

    fn swap(from: &mut Vec<MapSnapshot>, to: &mut Vec<MapSnapshot>, map: &mut OccupancyGrid) -> bool {
        let Some(snap) = from.pop() else {
            return false;
        };
        let Some(restored) = snap.restore() else {
            return false;
        };
        to.push(MapSnapshot::of(map));
        *map = restored;
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn undo_and_redo_restore_the_cells() {
        let mut map = OccupancyGrid::new(8, 4, 1.0, Vector::zeros()).expect("map");
        let mut h = History::default();
        h.record(&map);
        map.set(2, 1, true);
        assert!(h.undo(&mut map));
        assert!(!map.is_occupied(2, 1));
        assert!(h.redo(&mut map));
        assert!(map.is_occupied(2, 1));
        assert!(!h.redo(&mut map), "nothing left to redo");
    }
}
