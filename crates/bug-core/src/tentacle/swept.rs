//! The region a tentacle's body and antenna sweep, as a car-frame grid
//! built once: a sensed point's cell names the few samples at which the
//! body or antenna may hold it, so only those get the exact test.
//!
//! Entry points: [`Swept`] (a tentacle's two [`Grid`]s, built by
//! [`Swept::build`] and kept with the tentacle) and [`Grid::range`].
//!
//! Why it is exact: a cell lists sample i when the cell's centre, seen from
//! sample i, lies within the shape's bounding box grown by the cell's
//! half-diagonal and a margin for rounding. Every point of the cell is
//! within that half-diagonal of the centre, and a rotation keeps
//! distances, so a point the shape holds at sample i lies in a cell that
//! lists i. The grid's bounds are those boxes' union grown the same way,
//! and a point outside it is held at no sample. The exact test itself is
//! the one [`super::predict_local`] always made, on the same sines and
//! cosines, so the answers are bit for bit those of testing every sample.

use alloc::vec::Vec;
use core::f64::consts::SQRT_2;

use super::Tentacle;
use crate::antenna::AntennaShape;
use crate::collision::Body;
use crate::geom::Point;

/// The most cells one grid should have (8 bytes each); larger regions get
/// coarser cells.
const MAX_CELLS: f64 = 65_536.0;
/// Cells across a shape's narrower side: finer cells name fewer samples
/// that the exact test then rejects, coarser ones keep the grid small.
const CELLS_ACROSS: f64 = 8.0;
/// The most samples a grid indexes (the entries are `u32`).
const MAX_SAMPLES: usize = u32::MAX as usize - 1;

/// A sample pose with its heading's sine and cosine, so that
/// [`SampleFrame::to_local`] is [`crate::geom::Pose::to_local`] to the bit
/// without the trigonometry.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct SampleFrame {
    x: f64,
    y: f64,
    sin: f64,
    cos: f64,
}

impl SampleFrame {
    /// Maps a car-frame point into the sample's frame, with the arithmetic
    /// of [`crate::geom::Pose::to_local`].
    pub(super) fn to_local(self, p: Point) -> Point {
        let dx = p.x - self.x;
        let dy = p.y - self.y;
        Point::new(self.cos * dx + self.sin * dy, -self.sin * dx + self.cos * dy)
    }
}

/// A sample range (first, last; inclusive) that names no sample.
const EMPTY: (u32, u32) = (u32::MAX, 0);

/// A tentacle's swept body and antenna as car-frame grids of sample
/// ranges, for one body and one antenna.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Swept {
    /// The body the grids were built for.
    pub(super) body: Body,
    /// The antenna the grids were built for.
    pub(super) antenna: AntennaShape,
    /// The tentacle's samples with their sines and cosines.
    pub(super) frames: Vec<SampleFrame>,
    /// Where the body may hold a point.
    pub(super) body_grid: Grid,
    /// Where the antenna may hold a point.
    pub(super) antenna_grid: Grid,
}

/// The region one shape sweeps along the samples: for each cell, the first
/// and last sample at which the shape may hold a point of the cell.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Grid {
    x0: f64,
    y0: f64,
    /// Cells per unit length.
    inv_cell: f64,
    nx: usize,
    ny: usize,
    cells: Vec<(u32, u32)>,
}

/// A shape's car-frame bounding box: x from, x to, y from, y to.
type Bounds = [f64; 4];

fn body_bounds(b: &Body) -> Bounds {
    let (hl, hw) = (b.length / 2.0, b.width / 2.0);
    [-hl, hl, -hw, hw]
}

fn antenna_bounds(a: &AntennaShape) -> Bounds {
    match *a {
        AntennaShape::FrontHalfDisc { radius } => [0.0, radius, -radius, radius],
        AntennaShape::Rectangle {
            x_min,
            x_max,
            y_min,
            y_max,
        } => [x_min, x_max, y_min, y_max],
    }
}

/// Grows a box by `m` on every side.
fn grown(b: Bounds, m: f64) -> Bounds {
    [b[0] - m, b[1] + m, b[2] - m, b[3] + m]
}

/// The car-frame bounding box of box `b` seen from `f`.
fn world_box(f: SampleFrame, b: Bounds) -> Bounds {
    let mut out = [f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY];
    for (lx, ly) in [(b[0], b[2]), (b[0], b[3]), (b[1], b[2]), (b[1], b[3])] {
        let x = f.x + f.cos * lx - f.sin * ly;
        let y = f.y + f.sin * lx + f.cos * ly;
        out = [out[0].min(x), out[1].max(x), out[2].min(y), out[3].max(y)];
    }
    out
}

fn inside(b: Bounds, p: Point) -> bool {
    p.x >= b[0] && p.x <= b[1] && p.y >= b[2] && p.y <= b[3]
}

impl Swept {
    /// The grids of `tentacle` for `body` and `antenna`; `None` when the
    /// samples or shapes are not finite or the tentacle has too many
    /// samples, and predictions then test samples the older way.
    pub(super) fn build(tentacle: &Tentacle, body: &Body, antenna: &AntennaShape) -> Option<Self> {
        if tentacle.samples.len() > MAX_SAMPLES {
            return None;
        }
        let frames: Vec<SampleFrame> = tentacle
            .samples
            .iter()
            .map(|s| SampleFrame {
                x: s.x,
                y: s.y,
                sin: libm::sin(s.theta),
                cos: libm::cos(s.theta),
            })
            .collect();
        Some(Self {
            body_grid: Grid::build(&frames, body_bounds(body))?,
            antenna_grid: Grid::build(&frames, antenna_bounds(antenna))?,
            body: *body,
            antenna: *antenna,
            frames,
        })
    }

    /// Whether these grids were built for `body` and `antenna`.
    pub(super) fn fits(&self, body: &Body, antenna: &AntennaShape) -> bool {
        self.body == *body && self.antenna == *antenna
    }

    /// Whether these grids were built for `body` (the antenna aside).
    pub(super) fn fits_body(&self, body: &Body) -> bool {
        self.body == *body
    }
}

impl Grid {
    /// The grid of the shape with bounding box `shape` along `frames`;
    /// `None` when something is not finite.
    fn build(frames: &[SampleFrame], shape: Bounds) -> Option<Self> {
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        if !finite(&shape) || !frames.iter().all(|f| finite(&[f.x, f.y, f.sin, f.cos])) {
            return None;
        }
        let mut all = [0.0; 4];
        for (k, &f) in frames.iter().enumerate() {
            let w = world_box(f, shape);
            all = if k == 0 {
                w
            } else {
                [all[0].min(w[0]), all[1].max(w[1]), all[2].min(w[2]), all[3].max(w[3])]
            };
        }
        let extent = all.iter().fold(1.0f64, |m, v| m.max(v.abs()));
        // Rounding in the point's and the centre's transforms is a few ulps
        // of the coordinates; this margin dwarfs it.
        let rounding = 1e-9 * extent;
        let smallest = (shape[1] - shape[0]).min(shape[3] - shape[2]);
        let area = (all[1] - all[0] + 2.0) * (all[3] - all[2] + 2.0);
        let cell = (smallest / CELLS_ACROSS)
            .max(libm::sqrt(area / MAX_CELLS))
            .max(1e-6 * extent);
        let margin = cell * SQRT_2 / 2.0 + rounding;
        let all = grown(all, cell + margin);
        let nx = libm::ceil((all[1] - all[0]) / cell) as usize;
        let ny = libm::ceil((all[3] - all[2]) / cell) as usize;
        if !cell.is_finite() || nx == 0 || ny == 0 || nx.saturating_mul(ny) as f64 > 4.0 * MAX_CELLS {
            return None;
        }
        let mut grid = Self {
            x0: all[0],
            y0: all[2],
            inv_cell: 1.0 / cell,
            nx,
            ny,
            cells: alloc::vec![EMPTY; nx * ny],
        };
        grid.mark(frames, grown(shape, margin), cell);
        Some(grid)
    }

    /// Lists every sample in the cells whose centre, seen from it, lies in
    /// `b` (the shape's box already grown by the cell's half-diagonal).
    fn mark(&mut self, frames: &[SampleFrame], b: Bounds, cell: f64) {
        for (i, &f) in frames.iter().enumerate() {
            let w = world_box(f, b);
            let span = |lo: f64, hi: f64, origin: f64, n: usize| {
                let a = libm::floor((lo - origin) / cell - 1.0).max(0.0) as usize;
                let z = (libm::ceil((hi - origin) / cell + 1.0).max(0.0) as usize).min(n);
                a..z
            };
            for cy in span(w[2], w[3], self.y0, self.ny) {
                for cx in span(w[0], w[1], self.x0, self.nx) {
                    let centre = Point::new(self.x0 + (cx as f64 + 0.5) * cell, self.y0 + (cy as f64 + 0.5) * cell);
                    if inside(b, f.to_local(centre)) {
                        let r = &mut self.cells[cy * self.nx + cx];
                        *r = (r.0.min(i as u32), r.1.max(i as u32));
                    }
                }
            }
        }
    }

    /// The first and last sample at which the shape may hold car-frame
    /// point `p` (the first exceeds the last when it never does).
    pub(super) fn range(&self, p: Point) -> (u32, u32) {
        let fx = (p.x - self.x0) * self.inv_cell;
        let fy = (p.y - self.y0) * self.inv_cell;
        // Written so that NaN lands outside too.
        if !(fx >= 0.0 && fy >= 0.0 && fx < self.nx as f64 && fy < self.ny as f64) {
            return EMPTY;
        }
        self.cells
            .get(fy as usize * self.nx + fx as usize)
            .copied()
            .unwrap_or(EMPTY)
    }
}
