//! The toolbox's edge list, traced lazily: the chain of free cells around
//! the obstacle the robot has hit, one cell per call, in the order of the
//! toolbox's `edgelist` (Corke's port of the MATLAB `edgelist.m`).
//!
//! The toolbox computes the whole list at the hit point and then walks it;
//! this walks the same chain without building it, so a run pays only for
//! the cells it visits. The list ends, as the toolbox's does, when the
//! chain comes back to its second cell.

use super::{Cell, GridBug2Error, ToolboxGrid};

/// The 8 neighbour directions as (dx, dy) in the toolbox's order: W, SW, S,
/// SE, E, NE, N, NW, named (as in the toolbox) with y growing down the
/// image, i.e. clockwise with y growing along the grid's rows.
const DIRECTIONS: [(i64, i64); 8] = [(-1, 0), (-1, 1), (0, 1), (1, 1), (1, 0), (1, -1), (0, -1), (-1, -1)];

/// A boundary trace of the free region around one hit point. The region
/// is every free cell (a cell off the map is not in it); the trace keeps
/// it on one side and the obstacle, or the map's border, on the other.
#[derive(Debug, Clone)]
pub struct BoundaryTrace {
    /// The cell the trace stands on.
    at: Cell,
    /// The last neighbour of `at` found outside the region: where the
    /// search for the next cell starts turning from.
    outside: Cell,
    /// The first cell the trace moved to; reaching it again ends the list.
    first_step: Option<Cell>,
    /// The list has come round.
    closed: bool,
}

impl BoundaryTrace {
    /// A trace starting at the free cell `start` (the list's first element,
    /// which the caller already stands on). Its first outside neighbour is
    /// the first, in the order W, SW, S, SE, E, NE, N, NW, that is an
    /// obstacle or off the map; a cell with none has no edge, which the
    /// toolbox reports as an error too.
    pub fn new(grid: &ToolboxGrid<'_>, start: Cell) -> Result<Self, GridBug2Error> {
        let outside = DIRECTIONS
            .iter()
            .map(|&d| start.offset(d))
            .find(|&n| !grid.is_free(n))
            .ok_or(GridBug2Error::NoEdge { at: start })?;
        Ok(Self {
            at: start,
            outside,
            first_step: None,
            closed: false,
        })
    }

    /// The next cell of the edge list, or `None` once it has come round
    /// (the next cell would be the first one moved to).
    pub fn next_cell(&mut self, grid: &ToolboxGrid<'_>) -> Option<Cell> {
        if self.closed {
            return None;
        }
        let toward_outside = (self.outside.x - self.at.x, self.outside.y - self.at.y);
        // Where the outside neighbour lies among the directions; the
        // toolbox's search falls through to the last one if it lies in none.
        let start = DIRECTIONS
            .iter()
            .position(|&d| d == toward_outside)
            .unwrap_or(DIRECTIONS.len() - 1);
        // Turn from the outside neighbour, clockwise, to the first cell in
        // the region; each neighbour passed is outside it.
        for turn in 0..DIRECTIONS.len() {
            let candidate = self.at.offset(DIRECTIONS[(start + turn) % DIRECTIONS.len()]);
            if grid.is_free(candidate) {
                self.at = candidate;
                break;
            }
            self.outside = candidate;
        }
        match self.first_step {
            None => self.first_step = Some(self.at),
            Some(first) if first == self.at => {
                self.closed = true;
                return None;
            }
            Some(_) => {}
        }
        Some(self.at)
    }
}
