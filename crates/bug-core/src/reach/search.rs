//! One A* search on the 8-connected grid of cell centres whose clearance
//! exceeds a disk's threshold.
//!
//! Moves go to the eight neighbours, cost 1 (side) or √2 (diagonal) cells;
//! a diagonal move needs only its two end cells, not the two cells beside
//! it (see the module documentation of [`super`] for why that is sound for
//! both disks). The heuristic is the octile distance to the goal cell less
//! the octile reach of the target set, which is consistent, so the first
//! target taken from the queue ends a shortest 8-connected path. Ties go to
//! the larger cost so far, then the lower cell index: deterministic, and far
//! fewer cells expanded on open maps.

use alloc::collections::BinaryHeap;
use alloc::vec;
use alloc::vec::Vec;
use core::cmp::Reverse;
use core::f64::consts::SQRT_2;

/// The eight moves: (column step, row step, cost in cells).
const MOVES: [(i64, i64, f64); 8] = [
    (1, 0, 1.0),
    (-1, 0, 1.0),
    (0, 1, 1.0),
    (0, -1, 1.0),
    (1, 1, SQRT_2),
    (1, -1, SQRT_2),
    (-1, 1, SQRT_2),
    (-1, -1, SQRT_2),
];

/// The grid the search runs on: the map's distance field in cells.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Field<'a> {
    /// Width in cells.
    pub width: usize,
    /// Height in cells.
    pub height: usize,
    /// Cell side, world units.
    pub cell_size: f64,
    /// Centre distance to the nearest obstacle centre, cells, row-major.
    pub distance: &'a [f32],
}

impl Field<'_> {
    /// Whether cell `i` lets a disk of `threshold` through: written exactly
    /// as [`crate::map::OccupancyGrid::clearance_at`] compared in the
    /// collision block's quick accept, so both agree bit for bit.
    fn passes(&self, i: usize, threshold: f64) -> bool {
        f64::from(self.distance[i]) * self.cell_size > threshold
    }
}

/// What the search is to reach: a set of target cells around a goal cell.
#[derive(Debug, Clone)]
pub(crate) struct Targets {
    /// Row-major indices of the target cells, sorted.
    pub cells: Vec<usize>,
    /// (col, row) of the goal's own cell, the heuristic's aim.
    pub aim: (i64, i64),
    /// Largest octile distance, cells, from `aim` to a target cell.
    pub reach: f64,
}

/// A path found: its length in cells and the target cell it ends in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Found {
    /// Length of the 8-connected path between cell centres, cells.
    pub length_cells: f64,
    /// Row-major index of the target cell reached.
    pub end: usize,
}

/// The outcome of one search.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Searched {
    /// The shortest path, if any target is reachable.
    pub found: Option<Found>,
    /// Cells settled (taken from the queue for good).
    pub settled: usize,
}

/// Octile distance between two cells, in cells.
pub(crate) fn octile(a: (i64, i64), b: (i64, i64)) -> f64 {
    let dx = (a.0 - b.0).unsigned_abs() as f64;
    let dy = (a.1 - b.1).unsigned_abs() as f64;
    dx.max(dy) + (SQRT_2 - 1.0) * dx.min(dy)
}

/// The shortest 8-connected path from cell `start` to any target through
/// cells that pass `threshold`; `None` if the start cell itself fails it.
pub(crate) fn shortest_path(field: &Field<'_>, threshold: f64, start: usize, targets: &Targets) -> Searched {
    let none = Searched {
        found: None,
        settled: 0,
    };
    if !field.passes(start, threshold) {
        return none;
    }
    let (w, h) = (field.width as i64, field.height as i64);
    let coords = |i: usize| ((i % field.width) as i64, (i / field.width) as i64);
    let heuristic = |i: usize| (octile(coords(i), targets.aim) - targets.reach).max(0.0);
    let mut cost = vec![f64::INFINITY; field.distance.len()];
    let mut settled = vec![false; field.distance.len()];
    let mut queue = BinaryHeap::new();
    cost[start] = 0.0;
    // Non-negative floats order like their bit patterns.
    queue.push(Reverse((heuristic(start).to_bits(), Reverse(0f64.to_bits()), start)));
    let mut count = 0;
    while let Some(Reverse((_, Reverse(g_bits), i))) = queue.pop() {
        let g = f64::from_bits(g_bits);
        if settled[i] || g > cost[i] {
            continue;
        }
        settled[i] = true;
        count += 1;
        if targets.cells.binary_search(&i).is_ok() {
            return Searched {
                found: Some(Found {
                    length_cells: g,
                    end: i,
                }),
                settled: count,
            };
        }
        let (c, r) = coords(i);
        for &(dc, dr, step) in &MOVES {
            let (nc, nr) = (c + dc, r + dr);
            if nc < 0 || nr < 0 || nc >= w || nr >= h {
                continue;
            }
            let j = (nr * w + nc) as usize;
            let ng = g + step;
            if settled[j] || ng >= cost[j] || !field.passes(j, threshold) {
                continue;
            }
            cost[j] = ng;
            let f = ng + heuristic(j);
            queue.push(Reverse((f.to_bits(), Reverse(ng.to_bits()), j)));
        }
    }
    Searched {
        found: None,
        settled: count,
    }
}
