//! Grid Bug2: the Robotics Toolbox's Bug2, a point robot moving cell to
//! cell on the occupancy grid, reproduced step for step.
//!
//! Entry points: [`GridBug2`] (a planner over an [`OccupancyGrid`]), its
//! [`GridBug2::run`] returning a [`GridBug2Path`], and [`GridBug2Error`].
//!
//! This follows `Bug2` of Peter Corke's Robotics Toolbox for Python
//! (roboticstoolbox-python 1.5.0, `roboticstoolbox/mobile/Bug2.py`), which
//! implements V. Lumelsky and A. Stepanov, "Path-planning strategies for a
//! point mobile automaton moving amidst unknown obstacles of arbitrary
//! shape", Algorithmica 2 (1987) 403–430. The toolbox is the reference:
//! on the same grid, start and goal this gives its path cell for cell.
//!
//! The automaton, as the toolbox runs it:
//! 1. *On the m-line*: step toward the goal along the line through the
//!    start and goal cells ([`MLine::step`]). If the next cell is an
//!    obstacle (or off the map), the robot's cell is a hit point: meeting
//!    one a second time means the goal is cut off, and the run ends
//!    [`Trapped`](GridBug2Error::Trapped); else the robot starts following
//!    the boundary.
//! 2. *On the boundary*: walk the toolbox's edge list of the free region
//!    around the hit point ([`BoundaryTrace`]: 8-connected, its neighbour
//!    order W, SW, S, SE, E, NE, N, NW, clockwise from the last obstacle
//!    cell seen). Where the robot's cell is on the m-line
//!    ([`MLine::passes_near`]), strictly nearer the goal than the last hit
//!    point, and the next m-line step from it is free, it leaves: it still
//!    takes that step's edge cell, then goes back to 1. An edge list walked
//!    to its end is [`Trapped`](GridBug2Error::Trapped) too.
//!
//! The goal is reached when the robot's cell is the goal cell.
//!
//! How this differs from the continuous Bug2 of the paper and of
//! [`crate::algorithms`]: the robot is a point in a cell, not a body with a
//! range sensor; it moves between cell centres, 8-connected (and, from a
//! cell off the line, an m-line step may skip a cell sideways, as the
//! toolbox's does); the m-line is the toolbox's rounded digital line, and
//! "on the m-line" means within √2/2 of a cell of it; the obstacle's
//! boundary is the chain of free cells next to it, walked in one fixed
//! direction. The patent's vocabulary does not apply here.
//!
//! Why not an [`Algorithm`](crate::action::Algorithm): that trait decides a
//! car's motion from a range scan each cycle of the seven-block loop; this
//! is a planner run once over the whole grid — no body, no sensor, no
//! drive — so it stands beside the loop rather than inside it.
//!
//! Frame: the toolbox's. Cell (x, y) is column x and y counted up from the
//! map's bottom row: image row `height − 1 − y`, the cell whose centre is
//! world point (x + ½, y + ½)·cell size + origin in bugsim's frame.
//!
//! ```
//! use bug_core::grid_bug2::{Cell, GridBug2};
//! use bug_core::map::OccupancyGrid;
//!
//! // A wall across the way; the goal (6, 2) is right of the start (0, 2).
//! let map = OccupancyGrid::from_text(&[
//!     ".......",
//!     "...#...",
//!     "...#...",
//!     "...#...",
//!     ".......",
//! ])
//! .unwrap();
//! let path = GridBug2::new(&map).run(Cell::new(0, 2), Cell::new(6, 2)).unwrap();
//! assert_eq!(path.hit_points, [Cell::new(2, 2)]);
//! assert_eq!(path.cells.last(), Some(&Cell::new(6, 2)));
//! ```

mod edge;
mod mline;
#[cfg(test)]
mod tests;

pub use edge::BoundaryTrace;
pub use mline::{M_LINE_TOLERANCE, MLine};

use alloc::vec;
use alloc::vec::Vec;

use crate::map::OccupancyGrid;

/// A grid cell in the toolbox's frame: column `x`, `y` up from the bottom row.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Cell {
    /// Column, 0 at the left.
    pub x: i64,
    /// Row counted up from the bottom, 0 at the bottom.
    pub y: i64,
}

impl Cell {
    /// The cell (x, y).
    pub const fn new(x: i64, y: i64) -> Self {
        Self { x, y }
    }

    /// The cell `(dx, dy)` away.
    pub const fn offset(self, (dx, dy): (i64, i64)) -> Self {
        Self::new(self.x + dx, self.y + dy)
    }

    /// Squared distance to another cell, in cells².
    fn distance_squared(self, other: Cell) -> i64 {
        let (dx, dy) = (self.x - other.x, self.y - other.y);
        dx * dx + dy * dy
    }
}

/// Why a run ended without reaching the goal: the toolbox's
/// `NoPathError("robot is trapped")` has two causes, and the rest are
/// errors it raises, or would need, before or during a run.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum GridBug2Error {
    /// The start cell is off the map.
    #[error("start cell ({}, {}) is outside the map", .0.x, .0.y)]
    StartOutside(Cell),
    /// The goal cell is off the map.
    #[error("goal cell ({}, {}) is outside the map", .0.x, .0.y)]
    GoalOutside(Cell),
    /// The start cell is an obstacle.
    #[error("start cell ({}, {}) is on an obstacle", .0.x, .0.y)]
    StartOnObstacle(Cell),
    /// The goal cell is an obstacle.
    #[error("goal cell ({}, {}) is on an obstacle", .0.x, .0.y)]
    GoalOnObstacle(Cell),
    /// The goal cannot be reached from here: an obstacle was hit twice at
    /// the same cell, or its edge list was walked to the end without a
    /// place to leave it.
    #[error("the robot is trapped at ({}, {}): {reason}", at.x, at.y)]
    Trapped {
        /// Where the robot stood.
        at: Cell,
        /// Which of the toolbox's two trap tests fired.
        reason: TrapReason,
    },
    /// The run took more moves than its limit ([`GridBug2::with_max_steps`]).
    #[error("no goal after {steps} moves (the step limit)")]
    StepLimit {
        /// The limit that was reached.
        steps: usize,
    },
    /// The m-line gives no step from this cell (a step across a line
    /// parallel to it, where the toolbox divides by zero and stops).
    #[error("the m-line gives no step from ({}, {})", at.x, at.y)]
    NoMLineStep {
        /// Where the robot stood.
        at: Cell,
    },
    /// A hit point with no obstacle around it (after a sideways m-line
    /// step); the toolbox's `edgelist` refuses it too.
    #[error("hit point ({}, {}) has no obstacle next to it", at.x, at.y)]
    NoEdge {
        /// The hit point.
        at: Cell,
    },
}

/// Which trap test ended a run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum TrapReason {
    /// The same cell became a hit point twice: each hit point should be
    /// nearer the goal than the one before, so the goal is enclosed.
    #[error("the same hit point twice")]
    RepeatedHitPoint,
    /// The boundary was followed all the way round.
    #[error("the obstacle's edge was followed all the way round")]
    EdgeClosed,
}

/// The result of a run: every cell the robot stood on, start and goal
/// included, and where it hit and left obstacles.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct GridBug2Path {
    /// The cells in order, one per move plus the start.
    pub cells: Vec<Cell>,
    /// The hit points, in order: where the next m-line step was blocked.
    pub hit_points: Vec<Cell>,
    /// Where the robot left a boundary for the m-line, in order.
    pub leave_points: Vec<Cell>,
}

impl GridBug2Path {
    /// Length of the path in cells: the sum of the straight moves between
    /// consecutive cell centres (1 along an axis, √2 diagonally).
    pub fn length(&self) -> f64 {
        self.cells
            .windows(2)
            .map(|w| libm::sqrt(w[0].distance_squared(w[1]) as f64))
            .sum()
    }
}

/// An [`OccupancyGrid`] read in the toolbox's frame (y up from the bottom
/// row), without copying it.
#[derive(Debug, Clone, Copy)]
pub struct ToolboxGrid<'a> {
    map: &'a OccupancyGrid,
}

impl<'a> ToolboxGrid<'a> {
    /// The map seen in the toolbox's frame.
    pub fn new(map: &'a OccupancyGrid) -> Self {
        Self { map }
    }

    /// Whether the cell lies on the map.
    pub fn contains(&self, cell: Cell) -> bool {
        self.map.index(cell.x, self.image_row(cell)).is_some()
    }

    /// Whether the cell is on the map and free.
    pub fn is_free(&self, cell: Cell) -> bool {
        !self.map.is_occupied(cell.x, self.image_row(cell))
    }

    /// The toolbox cell of image cell (col, row).
    pub fn from_image(&self, col: i64, row: i64) -> Cell {
        Cell::new(col, i64::from(self.map.height()) - 1 - row)
    }

    /// The image (col, row) of a toolbox cell.
    pub fn to_image(&self, cell: Cell) -> (i64, i64) {
        (cell.x, self.image_row(cell))
    }

    fn image_row(&self, cell: Cell) -> i64 {
        i64::from(self.map.height()) - 1 - cell.y
    }
}

/// Where the automaton is: on the m-line, or walking an obstacle's edge.
#[derive(Debug)]
enum Phase {
    OnMLine,
    /// Following the edge traced from the last hit point `hit`.
    OnBoundary {
        trace: BoundaryTrace,
        hit: Cell,
    },
}

/// The Robotics Toolbox's grid Bug2 over one map.
#[derive(Debug, Clone, Copy)]
pub struct GridBug2<'a> {
    grid: ToolboxGrid<'a>,
    max_steps: usize,
}

impl<'a> GridBug2<'a> {
    /// A planner on `map` with the default step limit: 8 moves per cell of
    /// the map, far more than any run that is not going round in circles.
    pub fn new(map: &'a OccupancyGrid) -> Self {
        let cells = map.cells().len();
        Self {
            grid: ToolboxGrid::new(map),
            max_steps: cells.saturating_mul(8),
        }
    }

    /// The same planner with at most `max_steps` moves per run.
    #[must_use]
    pub fn with_max_steps(self, max_steps: usize) -> Self {
        Self { max_steps, ..self }
    }

    /// The map in the toolbox's frame.
    pub fn grid(&self) -> ToolboxGrid<'a> {
        self.grid
    }

    /// Runs the automaton from `start` to `goal` (toolbox cells).
    pub fn run(&self, start: Cell, goal: Cell) -> Result<GridBug2Path, GridBug2Error> {
        self.check_endpoints(start, goal)?;
        let mut path = GridBug2Path {
            cells: vec![start],
            hit_points: Vec::new(),
            leave_points: Vec::new(),
        };
        if start == goal {
            return Ok(path);
        }
        let line = MLine::through(start, goal);
        let mut phase = Phase::OnMLine;
        let mut at = start;
        while at != goal {
            if path.cells.len() > self.max_steps {
                return Err(GridBug2Error::StepLimit { steps: self.max_steps });
            }
            at = self.next_cell(at, goal, &line, &mut phase, &mut path)?;
            path.cells.push(at);
        }
        Ok(path)
    }

    /// One step of the automaton from `at` (the toolbox's `Bug2.next`).
    fn next_cell(
        &self,
        at: Cell,
        goal: Cell,
        line: &MLine,
        phase: &mut Phase,
        path: &mut GridBug2Path,
    ) -> Result<Cell, GridBug2Error> {
        if let Phase::OnMLine = phase {
            let ahead = at.offset(line.step(at, goal)?);
            if self.grid.is_free(ahead) {
                return Ok(ahead);
            }
            if path.hit_points.contains(&at) {
                return Err(GridBug2Error::Trapped {
                    at,
                    reason: TrapReason::RepeatedHitPoint,
                });
            }
            path.hit_points.push(at);
            // The edge list's first cell is the hit point, where the robot
            // already stands; the walk starts with its second.
            *phase = Phase::OnBoundary {
                trace: BoundaryTrace::new(&self.grid, at)?,
                hit: at,
            };
        }
        let Phase::OnBoundary { trace, hit } = phase else {
            return Ok(at);
        };
        let next = trace.next_cell(&self.grid).ok_or(GridBug2Error::Trapped {
            at,
            reason: TrapReason::EdgeClosed,
        })?;
        if line.passes_near(at) {
            let step = line.step(at, goal)?;
            if at.distance_squared(goal) < hit.distance_squared(goal) && self.grid.is_free(at.offset(step)) {
                // The toolbox still moves to the next edge cell as it leaves.
                path.leave_points.push(at);
                *phase = Phase::OnMLine;
            }
        }
        Ok(next)
    }

    fn check_endpoints(&self, start: Cell, goal: Cell) -> Result<(), GridBug2Error> {
        if !self.grid.contains(start) {
            return Err(GridBug2Error::StartOutside(start));
        }
        if !self.grid.contains(goal) {
            return Err(GridBug2Error::GoalOutside(goal));
        }
        if !self.grid.is_free(start) {
            return Err(GridBug2Error::StartOnObstacle(start));
        }
        if !self.grid.is_free(goal) {
            return Err(GridBug2Error::GoalOnObstacle(goal));
        }
        Ok(())
    }
}
