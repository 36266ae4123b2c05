//! Undo and redo of map edits.
//!
//! Entry point: [`History`]. Before each edit the app pushes a
//! [`MapCells`] snapshot of the map; undo swaps the current map with the last
//! snapshot, redo swaps back. Snapshots keep the cells only (one byte per
//! cell); the distance field is rebuilt by `OccupancyGrid::from_cells`.

use bug_core::map::MapCells;
use bug_core::prelude::*;

/// How many edits can be undone.
pub const UNDO_DEPTH: usize = 64;

/// The undo and redo stacks.
#[derive(Debug, Clone, Default)]
pub struct History {
    undo: Vec<MapCells>,
    redo: Vec<MapCells>,
}

impl History {
    /// Records `map` as it is before an edit; clears the redo stack.
    pub fn record(&mut self, map: &OccupancyGrid) {
        let snap = MapCells::from(map);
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

    fn swap(from: &mut Vec<MapCells>, to: &mut Vec<MapCells>, map: &mut OccupancyGrid) -> bool {
        let Some(snap) = from.pop() else {
            return false;
        };
        let Ok(restored) = snap.into_grid() else {
            return false;
        };
        to.push(MapCells::from(&*map));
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
