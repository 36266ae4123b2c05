//! The walk of one ray through the grid, shared by every caster.
//!
//! Entry points: [`Walker`] (started by [`Walker::start`], advanced by
//! [`Walker::advance`] one leap on the distance field or one cell of the
//! exact walk, run out by [`Walker::finish`]), the [`GridRay`] it follows
//! and the [`GridView`] of the map it reads. The casters in `cast.rs` and
//! `fan.rs` drive it.
//!
//! Speed: this is the sensor's inner loop. The small helpers the casters
//! call per ray or per step carry `#[inline]`: since the split the casters
//! live in other files, hence possibly other codegen units, and must still
//! be able to inline them as when all of this was one file.

use crate::geom::{Point, Vector};
use crate::map::OccupancyGrid;

use super::RayHit;

/// Ray state in grid units (cell side 1, v up, j counted from the bottom).
/// The parameter t at which the ray leaves a cell is always computed from
/// the origin, (boundary − u0)·(1/dx), never accumulated, so both casters
/// get the same bits for the same cell.
#[derive(Clone, Copy)]
pub(super) struct GridRay {
    u0: f64,
    v0: f64,
    /// u0 − ½ and v0 − ½: where [`round_down`] wants the origin.
    u0_half: f64,
    v0_half: f64,
    dx: f64,
    dy: f64,
    inv_dx: f64,
    inv_dy: f64,
    pub(super) t_max: f64,
}

impl GridRay {
    /// The ray from `origin` along unit `dir`, `max_range` long, in grid units.
    #[inline]
    pub(super) fn new(map: &OccupancyGrid, origin: Point, dir: Vector, max_range: f64) -> Self {
        let s = map.cell_size();
        let inv = |d: f64| if d == 0.0 { 0.0 } else { 1.0 / d };
        Self {
            u0: (origin.x - map.origin().x) / s,
            v0: (origin.y - map.origin().y) / s,
            u0_half: (origin.x - map.origin().x) / s - 0.5,
            v0_half: (origin.y - map.origin().y) / s - 0.5,
            dx: dir.x,
            dy: dir.y,
            inv_dx: inv(dir.x),
            inv_dy: inv(dir.y),
            t_max: max_range / s,
        }
    }

    /// The ray from the same origin and range in direction `dir`: the same
    /// bits as [`GridRay::new`] with that direction.
    #[inline]
    pub(super) fn toward(base: &Self, dir: Vector) -> Self {
        let inv = |d: f64| if d == 0.0 { 0.0 } else { 1.0 / d };
        Self {
            dx: dir.x,
            dy: dir.y,
            inv_dx: inv(dir.x),
            inv_dy: inv(dir.y),
            ..*base
        }
    }
}

/// The hit of a ray that met nothing within `max_range`.
#[inline]
pub(super) fn miss(max_range: f64) -> RayHit {
    RayHit {
        distance: max_range,
        cell: None,
    }
}

/// The map as the walkers read it, looked up once per fan.
pub(super) struct GridView<'a> {
    w: i64,
    h: i64,
    /// Index of the first cell of the bottom row, (h − 1)·w.
    top: i64,
    cells: &'a [bool],
    pub(super) leap: &'a [f32],
}

impl<'a> GridView<'a> {
    /// The view of `map`.
    #[inline]
    pub(super) fn new(map: &'a OccupancyGrid) -> Self {
        Self {
            w: i64::from(map.width()),
            h: i64::from(map.height()),
            top: (i64::from(map.height()) - 1) * i64::from(map.width()),
            cells: map.cells(),
            leap: map.leaps(),
        }
    }
}

/// One ray's walk through the grid, advanced one leap or one cell at a time
/// so that several rays can be interleaved (see [`cast_fan_marching`](super::cast_fan_marching)).
/// Cells are counted as (col, j) with j from the bottom, like v.
#[derive(Clone, Copy)]
pub(super) struct Walker {
    pub(super) ray: GridRay,
    col: i64,
    j: i64,
    pub(super) idx: usize,
    pub(super) t_here: f64,
    /// Parameters at which the ray leaves the current column / row; NaN
    /// after a leap (recomputed on the next cell step).
    tx: f64,
    ty: f64,
    step_col: i64,
    step_j: i64,
    off_x: i64,
    off_y: i64,
}

/// How one advance of a [`Walker`] ended.
pub(super) enum Advance {
    /// Still walking.
    On,
    /// Reached the range without meeting an obstacle.
    Miss,
    /// Entered obstacle cell (col, row) at parameter t.
    Hit(i64, i64, f64),
}

impl Walker {
    /// Starts at the ray's origin cell; the cell itself as the error when
    /// it is an obstacle (or outside the grid).
    #[inline]
    pub(super) fn start(map: &OccupancyGrid, ray: GridRay) -> Result<Self, (i64, i64)> {
        let col = floor_i64(ray.u0);
        let j = floor_i64(ray.v0);
        let row = i64::from(map.height()) - 1 - j;
        if map.is_occupied(col, row) {
            return Err((col, row));
        }
        let (step_col, off_x) = if ray.dx > 0.0 { (1, 1) } else { (-1, 0) };
        let (step_j, off_y) = if ray.dy > 0.0 { (1, 1) } else { (-1, 0) };
        Ok(Self {
            idx: (row * i64::from(map.width()) + col) as usize,
            ray,
            col,
            j,
            t_here: 0.0,
            tx: f64::NAN,
            ty: f64::NAN,
            step_col,
            step_j,
            off_x,
            off_y,
        })
    }

    /// Walks to the end: the obstacle cell met, or a miss at the range.
    #[inline]
    pub(super) fn finish(&mut self, map: &OccupancyGrid, g: &GridView<'_>, jumps: bool, max_range: f64) -> RayHit {
        loop {
            if let Some(h) = ended(map, &self.advance(g, jumps), max_range) {
                return h;
            }
        }
    }

    /// A fresh walker from the same origin cell in direction `dir`.
    #[inline]
    pub(super) fn toward(&self, dir: Vector) -> Self {
        let ray = GridRay::toward(&self.ray, dir);
        let (step_col, off_x) = if ray.dx > 0.0 { (1, 1) } else { (-1, 0) };
        let (step_j, off_y) = if ray.dy > 0.0 { (1, 1) } else { (-1, 0) };
        Self {
            ray,
            step_col,
            step_j,
            off_x,
            off_y,
            ..*self
        }
    }

    /// Moves to the cell holding the point at `t_here`, known to be inside
    /// the grid (the border ring counts as obstacle in the clearance).
    #[inline(always)]
    pub(super) fn locate(&mut self, g: &GridView<'_>) {
        self.col = round_down(self.ray.u0_half + self.t_here * self.ray.dx);
        self.j = round_down(self.ray.v0_half + self.t_here * self.ray.dy);
        self.idx = (g.top - self.j * g.w + self.col) as usize;
        self.tx = f64::NAN;
    }

    /// Where the ray leaves column `col`: always from the origin, so both
    /// casters get the same bits.
    #[inline(always)]
    fn exit_x(&self, col: i64) -> f64 {
        if self.ray.dx == 0.0 {
            f64::INFINITY
        } else {
            ((col + self.off_x) as f64 - self.ray.u0) * self.ray.inv_dx
        }
    }

    /// Where the ray leaves the row `j` cells from the bottom.
    #[inline(always)]
    fn exit_y(&self, j: i64) -> f64 {
        if self.ray.dy == 0.0 {
            f64::INFINITY
        } else {
            ((j + self.off_y) as f64 - self.ray.v0) * self.ray.inv_dy
        }
    }

    /// One leap on the distance field (with `jumps`) or one cell of the
    /// exact walk.
    #[inline(always)]
    pub(super) fn advance(&mut self, g: &GridView<'_>, jumps: bool) -> Advance {
        if jumps {
            // Every point of this cell is at least the square clearance from
            // every obstacle square: the map's leap (that, less a hundredth
            // of a cell) is free. Square clearances are 0, 1, √2, …: a leap
            // of 0.99 still beats a cell step.
            let leap = g.leap[self.idx];
            if leap > 0.0 {
                self.t_here += f64::from(leap);
                if self.t_here > self.ray.t_max {
                    return Advance::Miss;
                }
                self.locate(g);
                return Advance::On;
            }
        }
        if self.tx.is_nan() {
            self.tx = self.exit_x(self.col);
            self.ty = self.exit_y(self.j);
        }
        let t = self.tx.min(self.ty);
        if t > self.ray.t_max {
            return Advance::Miss;
        }
        if self.tx < self.ty {
            self.col += self.step_col;
            self.tx = self.exit_x(self.col);
        } else {
            self.j += self.step_j;
            self.ty = self.exit_y(self.j);
        }
        let (col, row) = (self.col, g.h - 1 - self.j);
        if col < 0 || row < 0 || col >= g.w || row >= g.h {
            return Advance::Hit(col, row, t);
        }
        self.idx = (row * g.w + col) as usize;
        if g.cells[self.idx] {
            return Advance::Hit(col, row, t);
        }
        // After a leap that landed on a cell side, the walk may have started
        // in the cell behind; its exit then lies before the landing point.
        self.t_here = self.t_here.max(t);
        Advance::On
    }
}

/// The hit an ended walk reports.
#[inline]
pub(super) fn ended(map: &OccupancyGrid, a: &Advance, max_range: f64) -> Option<RayHit> {
    match *a {
        Advance::On => None,
        Advance::Miss => Some(miss(max_range)),
        Advance::Hit(col, row, t) => Some(hit(map, col, row, t)),
    }
}

/// x rounded to the nearest integer (ties to even) for |x| < 2⁵¹, by adding
/// 1.5·2⁵², which puts the integer in the mantissa's low bits: two
/// instructions instead of a saturating conversion. Given x − ½ it is
/// ⌊x⌋, except on an exact integer (and within rounding of one), where it
/// may give the cell on the other side. The landing point then lies within
/// 10⁻¹² of both cells, far inside the leap's 0.01 margin, so either cell's
/// clearance bounds it; the walk resumes from that cell (never moving its
/// parameter back) and visits the same cells as the exact walk from there.
#[inline(always)]
fn round_down(x: f64) -> i64 {
    const MAGIC: f64 = 6_755_399_441_055_744.0;
    (x + MAGIC).to_bits() as i64 - MAGIC.to_bits() as i64
}

/// ⌊x⌋ as an integer, exact for every finite x in i64 range (and much
/// cheaper than libm's software floor in the inner loop).
#[inline]
fn floor_i64(x: f64) -> i64 {
    let t = x as i64;
    if (t as f64) > x { t - 1 } else { t }
}

/// The hit of a ray that entered obstacle cell (col, row) at parameter `t`.
#[inline]
pub(super) fn hit(map: &OccupancyGrid, col: i64, row: i64, t: f64) -> RayHit {
    RayHit {
        distance: t.max(0.0) * map.cell_size(),
        cell: Some((col, row)),
    }
}
