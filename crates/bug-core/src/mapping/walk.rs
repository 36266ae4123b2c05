//! The cell walk of one beam through a log-odds grid.
//!
//! Entry point: [`Geometry::walk`], the cells a segment crosses in order
//! (Amanatides and Woo, 1987), clipped to the grid (Liang–Barsky).

use crate::geom::{Point, Vector};

/// A cell boundary closer than this (in cells) to a beam's end point counts
/// as the end point itself, so rounding in the transform cannot move a
/// return into the cell in front of it.
const BOUNDARY_EPS_CELLS: f64 = 1e-6;

/// The geometry of a grid, detached from its cells so a walk can run while
/// the cells are being edited.
#[derive(Debug, Clone, Copy)]
pub(super) struct Geometry {
    pub(super) width: u32,
    pub(super) height: u32,
    pub(super) cell_size: f64,
    pub(super) origin: Vector,
}

impl Geometry {
    /// Walks the cells the segment `a` → `b` crosses inside the grid, in
    /// order, calling `visit(index, t_enter, holds_end)` with `t_enter` the
    /// segment parameter (0 at `a`, 1 at `b`) where the walk enters the cell
    /// and `holds_end` true for the cell holding `b`. Stops when `visit`
    /// returns false, at `b`, or where the segment leaves the grid.
    pub(super) fn walk(&self, a: Point, b: Point, mut visit: impl FnMut(usize, f64, bool) -> bool) {
        let s = self.cell_size;
        let (u0, v0) = ((a.x - self.origin.x) / s, (a.y - self.origin.y) / s);
        let (du, dv) = ((b.x - a.x) / s, (b.y - a.y) / s);
        let (w, h) = (i64::from(self.width), i64::from(self.height));
        let Some((t0, _)) = clip(u0, v0, du, dv, w as f64, h as f64) else {
            return;
        };
        let len = libm::sqrt(du * du + dv * dv);
        let eps = if len > 0.0 { BOUNDARY_EPS_CELLS / len } else { 0.0 };
        let mut i = (libm::floor(u0 + t0 * du) as i64).clamp(0, w - 1);
        let mut j = (libm::floor(v0 + t0 * dv) as i64).clamp(0, h - 1);
        let (step_i, mut next_x, delta_x) = axis(u0, du, i);
        let (step_j, mut next_y, delta_y) = axis(v0, dv, j);
        let mut t_enter = t0;
        while (0..w).contains(&i) && (0..h).contains(&j) {
            let holds_end = next_x.min(next_y) > 1.0 + eps;
            let cell = ((h - 1 - j) * w + i) as usize;
            if !visit(cell, t_enter, holds_end) || holds_end {
                return;
            }
            if next_x < next_y {
                i += step_i;
                t_enter = next_x;
                next_x += delta_x;
            } else {
                j += step_j;
                t_enter = next_y;
                next_y += delta_y;
            }
        }
    }
}

/// Step direction, parameter of the first boundary crossing and parameter
/// spacing of boundaries along one axis, starting in `cell`.
fn axis(p0: f64, d: f64, cell: i64) -> (i64, f64, f64) {
    if d > 0.0 {
        (1, ((cell + 1) as f64 - p0) / d, 1.0 / d)
    } else if d < 0.0 {
        (-1, (cell as f64 - p0) / d, -1.0 / d)
    } else {
        (0, f64::INFINITY, f64::INFINITY)
    }
}

/// Clips the segment p(t) = (u0 + t·du, v0 + t·dv), t ∈ [0, 1], to the box
/// [0, w] × [0, h] (Liang–Barsky); `None` when it misses the box.
fn clip(u0: f64, v0: f64, du: f64, dv: f64, w: f64, h: f64) -> Option<(f64, f64)> {
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, q) in [(-du, u0), (du, w - u0), (-dv, v0), (dv, h - v0)] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
    }
    (t0 <= t1 && t0.is_finite() && t1.is_finite()).then_some((t0, t1))
}
