//! The m-line as the Robotics Toolbox draws it: a normalised homogeneous
//! line through the start and goal cells, the toolbox's "on the line" test
//! and its one-cell step along the line toward the goal.

use super::{Cell, GridBug2Error};

/// How near the m-line a cell centre must be to count as on it, in cells:
/// √2/2 plus a little (the toolbox's `_M_LINE_TOLERANCE`). Half a cell is
/// not enough: a line at 45° passes between two diagonal neighbours at √2/2
/// from each, so a robot could step over it without ever being seen on it;
/// the 1e-9 absorbs the rounding of that exact case.
pub const M_LINE_TOLERANCE: f64 = core::f64::consts::FRAC_1_SQRT_2 + 1e-9;

/// Farther than this from the origin, a step's target is simply off any
/// map; clamping there keeps the cell arithmetic from overflowing.
const FAR_OFF_MAP: f64 = 1e12;

/// The line a·x + b·y + c = 0 through the start and goal cell centres,
/// scaled so that (a, b) is a unit vector and a·x + b·y + c is the signed
/// distance of (x, y) from it (the toolbox's `hom_line`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MLine {
    a: f64,
    b: f64,
    c: f64,
}

impl MLine {
    /// The line through two distinct cells: the cross product of (x₁, y₁, 1)
    /// and (x₂, y₂, 1), divided by the length of its first two terms, in the
    /// toolbox's order of operations so the floats agree bit for bit.
    pub fn through(start: Cell, goal: Cell) -> Self {
        let (x1, y1) = (start.x as f64, start.y as f64);
        let (x2, y2) = (goal.x as f64, goal.y as f64);
        let (a, b, c) = (y1 - y2, x2 - x1, x1 * y2 - y1 * x2);
        let norm = libm::sqrt(a * a + b * b);
        Self {
            a: a / norm,
            b: b / norm,
            c: c / norm,
        }
    }

    /// Distance of a cell centre from the line, in cells.
    pub fn distance(&self, cell: Cell) -> f64 {
        (cell.x as f64 * self.a + cell.y as f64 * self.b + self.c).abs()
    }

    /// Whether the robot at `cell` is on the line: within
    /// [`M_LINE_TOLERANCE`] of it.
    pub fn passes_near(&self, cell: Cell) -> bool {
        self.distance(cell) <= M_LINE_TOLERANCE
    }

    /// The toolbox's step along the line toward `goal` from `at`: one cell
    /// along the axis in which the goal is farther (x when strictly
    /// farther in x, else y; toward the goal, + when level), and along the
    /// other axis the line's offset at the new position, rounded half to
    /// even as NumPy rounds. From a cell off the line the cross step can be
    /// more than one cell. Fails where the line gives no such offset (the
    /// axis stepped is the line's own direction's normal, e.g. a step in x
    /// on a vertical line), where the toolbox stops with an overflow error.
    pub fn step(&self, at: Cell, goal: Cell) -> Result<(i64, i64), GridBug2Error> {
        let (px, py) = (at.x as f64, at.y as f64);
        let (gx, gy) = (goal.x - at.x, goal.y - at.y);
        if gx.abs() > gy.abs() {
            let dx: i64 = if gx >= 0 { 1 } else { -1 };
            let y = -((px + dx as f64) * self.a + self.c) / self.b;
            Ok((dx, rounded_offset(y - py, at)?))
        } else {
            let dy: i64 = if gy >= 0 { 1 } else { -1 };
            let x = -((py + dy as f64) * self.b + self.c) / self.a;
            Ok((rounded_offset(x - px, at)?, dy))
        }
    }
}

/// An offset in cells rounded half to even (`libm::rint` in the default
/// rounding mode), clamped far off the map; not a number or infinite is the
/// typed error the toolbox meets as an exception.
fn rounded_offset(offset: f64, at: Cell) -> Result<i64, GridBug2Error> {
    if !offset.is_finite() {
        return Err(GridBug2Error::NoMLineStep { at });
    }
    Ok(libm::rint(offset).clamp(-FAR_OFF_MAP, FAR_OFF_MAP) as i64)
}
