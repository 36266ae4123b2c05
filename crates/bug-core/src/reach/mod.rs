//! Reachability for this car: can the body get from S to T at all, and how
//! long is its shortest way — what makes a benchmark's success rate honest
//! and an `unreachable` outcome checkable.
//!
//! Entry points: [`reach`], [`reach_within`] (with the goal tolerance) and
//! [`reach_scenario`], returning a [`ReachReport`] with a [`Reachable`]
//! verdict; the thresholds are [`DiskRadii`], the errors [`ReachError`].
//!
//! # What is computed
//! The map's distance field ([`OccupancyGrid::distances`]) is an exact
//! Euclidean distance transform (Felzenszwalb and Huttenlocher 2012, linear
//! time, checked against brute force in the map's tests): for every cell
//! centre, the distance to the nearest obstacle cell centre, the ring of
//! cells around the map counting as obstacle. It is reused, not recomputed.
//! A cell *lets a disk through* when its clearance (that distance times the
//! cell size) is strictly greater than the disk's threshold
//! (`clearance > r`). Two disks are tried, each with one A* search over the
//! 8-connected cell centres that let it through, from S's cell to the cells
//! whose squares meet the goal disk (T's cell when the tolerance is 0):
//!
//! - **Yes** — the [`Disk::Circumscribed`] search succeeds. Its threshold is
//!   half the body diagonal plus √2 × the cell size, the margin of the
//!   collision block's quick accept ([`crate::collision::body_collides`]):
//!   a point lies at most ½√2 cells from its cell centre and an obstacle
//!   square reaches ½√2 cells beyond its own centre, so every point of such
//!   a cell is farther than the circumradius from every obstacle square, and
//!   the body collides there at no heading. A side move between two such
//!   cells stays in their two squares, and so does a diagonal one (it
//!   crosses their shared corner), so the whole polyline S → cell centres →
//!   T is free for the body at every heading, with a positive margin (the
//!   inequality is strict over finitely many cells). The car may rotate
//!   anywhere along it. A car-like robot that may reverse is small-time
//!   locally controllable, so it can follow any collision-free path of its
//!   configuration space within any tube around it (Laumond, "Feasible
//!   trajectories for mobile robots with kinematic and environment
//!   constraints", 1986; Laumond et al., "A motion planner for nonholonomic
//!   mobile robots", IEEE T-RA 1994): Yes is sound for it, manoeuvres
//!   included.
//! - **No** — not even the [`Disk::Inscribed`] search succeeds. Its
//!   threshold is half the body's smaller side (the disk inside the
//!   rectangle) less a slack of [`INSCRIBED_SLACK_CELLS`] cells for
//!   rounding. Wherever the collision-free body is, the point its reference
//!   sits on is at least that radius from every obstacle square; and no
//!   point of a cell is farther from an obstacle square than the cell centre
//!   is from that square's centre (the farthest corner of the cell is
//!   exactly that far), so a cell the car's reference point can enter has
//!   clearance above the threshold. A continuous path passes through a chain
//!   of 8-adjacent cells, so if no such chain joins S's cell to a target,
//!   the car cannot reach T — nor can any algorithm, reversing or not.
//! - **Unsure** — in between: the inscribed disk gets through, the
//!   circumscribed one does not.
//!
//! # The shortest length
//! [`ReachReport::shortest`] is the length of the path found by the search
//! that decided (the circumscribed disk's when Yes, the inscribed disk's
//! when Unsure, named by [`ReachReport::shortest_disk`]; none when No):
//! S to its cell centre, the 8-connected path between cell centres (side 1,
//! diagonal √2 cells), and the end cell's centre to the nearest point of its
//! square to T. Each straight stretch of an 8-connected path is at most
//! 1/cos(22.5°) ≈ 1.0824 times the straight line between its ends, so the
//! length is at most ≈ 1.0824 × the shortest any-angle path through the same
//! cells, and never below the straight line S → T less the tolerance.
//!
//! # Errors the grid introduces
//! Both tests are conservative in opposite directions, so grid errors only
//! widen Unsure, never flip Yes and No: the circumscribed test asks for up
//! to √2 cells more clearance than the body needs (a doorway in a straight
//! wall needs 2·(R + √2) − 1 cells, R the circumradius, where the body
//! alone needs 2R), and the inscribed test lets through up to about one
//! cell less than the body width (a straight gap of width − 1 cells reads
//! Unsure, not No). Paths run through cell centres (up to ½√2 cells off the
//! best line at each end, counted in the length), the goal tolerance is met
//! by a whole cell that meets the goal disk, and the minimum turning radius
//! and the algorithms' own rules are not modelled: Yes says a path exists,
//! not that a given algorithm will find it. Cost: the two searches settle at
//! most every cell once each, O(n log n) for n cells, with no allocation
//! beyond two arrays of n.

mod disk;
mod search;
#[cfg(test)]
mod tests;

pub use disk::{Disk, DiskRadii, INSCRIBED_SLACK_CELLS};

use crate::collision::Body;
use crate::geom::Point;
use crate::map::OccupancyGrid;
use crate::params::Scenario;
use search::{Field, Targets, octile, shortest_path};

/// Can the body reach the goal (the verdict of [`reach`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reachable {
    /// The circumscribed disk gets through: the car can reach T.
    Yes,
    /// Not even the inscribed disk gets through: no car of this body can.
    No,
    /// The inscribed disk gets through, the circumscribed one does not.
    Unsure,
}

impl Reachable {
    /// The lower-case name used in reports (`yes`, `no`, `unsure`).
    pub fn name(self) -> &'static str {
        match self {
            Reachable::Yes => "yes",
            Reachable::No => "no",
            Reachable::Unsure => "unsure",
        }
    }
}

/// What [`reach`] found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReachReport {
    /// The verdict.
    pub verdict: Reachable,
    /// Length, world units, of the shortest 8-connected path of the disk
    /// named by `shortest_disk` (see the module documentation); `None` when
    /// the verdict is No.
    pub shortest: Option<f64>,
    /// Whose path `shortest` measures: the circumscribed disk when Yes, the
    /// inscribed one when Unsure.
    pub shortest_disk: Option<Disk>,
    /// The two clearance thresholds used.
    pub radii: DiskRadii,
    /// Cells the searches settled, both searches together.
    pub settled: usize,
}

/// Why reachability could not be decided.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ReachError {
    /// The start is not a finite point inside the map.
    #[error("start ({x}, {y}) is outside the map")]
    StartOutsideMap {
        /// Start x.
        x: f64,
        /// Start y.
        y: f64,
    },
    /// The goal is not a finite point inside the map.
    #[error("goal ({x}, {y}) is outside the map")]
    GoalOutsideMap {
        /// Goal x.
        x: f64,
        /// Goal y.
        y: f64,
    },
    /// The body's length or width is not positive and finite.
    #[error("body {length} x {width} is invalid (both must be positive and finite)")]
    BadBody {
        /// Body length.
        length: f64,
        /// Body width.
        width: f64,
    },
    /// The goal tolerance is negative or not finite.
    #[error("goal tolerance {0} is invalid (must be finite and at least 0)")]
    BadTolerance(f64),
}

/// Whether `body` can get from `start` to the cell holding `goal` on `map`,
/// and its shortest path length (goal tolerance 0).
pub fn reach(map: &OccupancyGrid, body: &Body, start: Point, goal: Point) -> Result<ReachReport, ReachError> {
    reach_within(map, body, start, goal, 0.0)
}

/// Whether the scenario's car can reach its goal within the scenario's goal
/// tolerance (the run's own stopping rule).
pub fn reach_scenario(scenario: &Scenario) -> Result<ReachReport, ReachError> {
    reach_within(
        &scenario.map,
        &scenario.params.body(),
        scenario.start.position(),
        scenario.goal,
        scenario.params.goal_tolerance,
    )
}

/// Whether `body` can get from `start` to within `tolerance` of `goal` on
/// `map`, and its shortest path length.
pub fn reach_within(
    map: &OccupancyGrid,
    body: &Body,
    start: Point,
    goal: Point,
    tolerance: f64,
) -> Result<ReachReport, ReachError> {
    let valid = |v: f64| v.is_finite() && v > 0.0;
    if !(valid(body.length) && valid(body.width)) {
        return Err(ReachError::BadBody {
            length: body.length,
            width: body.width,
        });
    }
    if !(tolerance.is_finite() && tolerance >= 0.0) {
        return Err(ReachError::BadTolerance(tolerance));
    }
    let start_cell = cell_index(map, start).ok_or(ReachError::StartOutsideMap { x: start.x, y: start.y })?;
    cell_index(map, goal).ok_or(ReachError::GoalOutsideMap { x: goal.x, y: goal.y })?;
    let targets = target_cells(map, goal, tolerance);
    let field = Field {
        width: map.width() as usize,
        height: map.height() as usize,
        cell_size: map.cell_size(),
        distance: map.distances(),
    };
    let radii = DiskRadii::new(body, map.cell_size());
    let mut settled = 0;
    for (disk, verdict) in [
        (Disk::Circumscribed, Reachable::Yes),
        (Disk::Inscribed, Reachable::Unsure),
    ] {
        let searched = shortest_path(&field, radii.of(disk), start_cell, &targets);
        settled += searched.settled;
        if let Some(found) = searched.found {
            let (sc, sr) = cell_coords(map, start_cell);
            let (ec, er) = cell_coords(map, found.end);
            let length = distance(start, map.cell_center(sc, sr))
                + found.length_cells * map.cell_size()
                + distance(map.cell_center(ec, er), nearest_in_cell(map, ec, er, goal));
            return Ok(ReachReport {
                verdict,
                shortest: Some(length),
                shortest_disk: Some(disk),
                radii,
                settled,
            });
        }
    }
    Ok(ReachReport {
        verdict: Reachable::No,
        shortest: None,
        shortest_disk: None,
        radii,
        settled,
    })
}

/// Row-major index of the cell holding `p`, if `p` is finite and inside.
fn cell_index(map: &OccupancyGrid, p: Point) -> Option<usize> {
    if !(p.x.is_finite() && p.y.is_finite()) {
        return None;
    }
    let (c, r) = map.cell_of(p);
    map.index(c, r)
}

/// (col, row) of row-major index `i`.
fn cell_coords(map: &OccupancyGrid, i: usize) -> (i64, i64) {
    let w = map.width() as usize;
    ((i % w) as i64, (i / w) as i64)
}

/// The point of cell (col, row)'s square nearest to `p`.
fn nearest_in_cell(map: &OccupancyGrid, col: i64, row: i64, p: Point) -> Point {
    let (centre, half) = (map.cell_center(col, row), 0.5 * map.cell_size());
    Point::new(
        p.x.clamp(centre.x - half, centre.x + half),
        p.y.clamp(centre.y - half, centre.y + half),
    )
}

fn distance(a: Point, b: Point) -> f64 {
    libm::hypot(a.x - b.x, a.y - b.y)
}

/// The cells whose squares meet the closed disk of `tolerance` around
/// `goal` (always including the goal's own cell), sorted.
fn target_cells(map: &OccupancyGrid, goal: Point, tolerance: f64) -> Targets {
    let aim = map.cell_of(goal);
    let span = libm::ceil(tolerance / map.cell_size()) as i64 + 1;
    let mut cells = alloc::vec::Vec::new();
    let mut reach = 0.0f64;
    for row in aim.1 - span..=aim.1 + span {
        for col in aim.0 - span..=aim.0 + span {
            let Some(i) = map.index(col, row) else { continue };
            let own = (col, row) == aim;
            if own || distance(nearest_in_cell(map, col, row, goal), goal) <= tolerance {
                cells.push(i);
                reach = reach.max(octile((col, row), aim));
            }
        }
    }
    cells.sort_unstable();
    Targets { cells, aim, reach }
}
