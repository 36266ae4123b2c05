//! The regions a tentacle set's bodies and antennae sweep, as car-frame
//! grids built once: a sensed point's cell names, for every tentacle, the
//! few samples at which the body or antenna may hold it, so only those get
//! the exact test.
//!
//! Entry points: [`Swept`] (the set's sample frames and two [`Grid`]s, built
//! by [`Swept::build`] and kept with the tentacles), [`Grid::cell`] (every
//! tentacle's sample range at a point) and [`Grid::range`] (one tentacle's).
//!
//! Why it is exact: a cell lists sample i of a tentacle when the cell's
//! centre, seen from sample i, lies within the shape's bounding box grown
//! by the cell's half-diagonal and a margin for rounding. Every point of
//! the cell is within that half-diagonal of the centre, and a rotation
//! keeps distances, so a point the shape holds at sample i lies in a cell
//! that lists i. The grid's bounds are those boxes' union grown the same
//! way, and a point outside it is held at no sample. The exact test itself
//! is the one the tentacle block always made, on the same sines and
//! cosines, so the answers are bit for bit those of testing every sample.

use alloc::vec::Vec;
use core::f64::consts::SQRT_2;

use super::Tentacle;
use crate::antenna::AntennaShape;
use crate::collision::Body;
use crate::geom::Point;

/// The most cells one grid should have; larger regions get coarser cells.
const MAX_CELLS: f64 = 65_536.0;
/// The most samples a tentacle may have for its samples to be indexed (the
/// entries are `u16`, one value kept for "none").
const MAX_SAMPLES: usize = u16::MAX as usize - 1;
/// A sample range (first, last; inclusive) that names no sample.
const EMPTY: (u16, u16) = (u16::MAX, 0);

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

/// A tentacle set's swept bodies and antennae, for one body and antenna.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Swept {
    /// The body the grids were built for.
    pub(super) body: Body,
    /// The antenna the grids were built for.
    pub(super) antenna: AntennaShape,
    /// Every tentacle's samples with their sines and cosines, one after
    /// the other.
    frames: Vec<SampleFrame>,
    /// Where tentacle k's frames start; the last entry is the end.
    starts: Vec<usize>,
    /// Where the bodies may hold a point.
    pub(super) body_grid: Grid,
    /// Where the antennae may hold a point.
    pub(super) antenna_grid: Grid,
}

/// The regions one shape sweeps along each tentacle's samples: for each
/// cell and tentacle, the first and last sample at which the shape may
/// hold a point of the cell.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Grid {
    x0: f64,
    y0: f64,
    /// Cells per unit length.
    inv_cell: f64,
    nx: usize,
    ny: usize,
    /// Tentacles per cell.
    slots: usize,
    /// Row-major cells, each `slots` ranges.
    cells: Vec<(u16, u16)>,
}

/// A shape's car-frame bounding box: x from, x to, y from, y to.
pub(super) type Bounds = [f64; 4];

fn body_bounds(b: &Body) -> Bounds {
    let (hl, hw) = (b.length / 2.0, b.width / 2.0);
    [-hl, hl, -hw, hw]
}

/// The car-frame bounding box of an antenna: x from, x to, y from, y to.
pub(super) fn antenna_bounds(a: &AntennaShape) -> Bounds {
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
    /// The grids of `tentacles` for `body` and `antenna`; `None` when a
    /// sample or shape is not finite or a tentacle has too many samples,
    /// and predictions then test samples the older way.
    pub(super) fn build(tentacles: &[Tentacle], body: &Body, antenna: &AntennaShape) -> Option<Self> {
        if tentacles.iter().any(|t| t.samples.len() > MAX_SAMPLES) {
            return None;
        }
        let mut starts = Vec::with_capacity(tentacles.len() + 1);
        let mut frames = Vec::new();
        for t in tentacles {
            starts.push(frames.len());
            frames.extend(t.samples.iter().map(|s| SampleFrame {
                x: s.x,
                y: s.y,
                sin: libm::sin(s.theta),
                cos: libm::cos(s.theta),
            }));
        }
        starts.push(frames.len());
        let mut swept = Self {
            body: *body,
            antenna: *antenna,
            frames,
            starts,
            body_grid: Grid::empty(),
            antenna_grid: Grid::empty(),
        };
        swept.body_grid = Grid::build(&swept, body_bounds(body), 8.0)?;
        // The antenna's ranges only bound a search that stops at the first
        // sample it clears: coarser cells do.
        swept.antenna_grid = Grid::build(&swept, antenna_bounds(antenna), 4.0)?;
        Some(swept)
    }

    /// Number of tentacles.
    pub(super) fn tentacles(&self) -> usize {
        self.starts.len().saturating_sub(1)
    }

    /// Tentacle `k`'s samples with their sines and cosines.
    pub(super) fn frames(&self, k: usize) -> &[SampleFrame] {
        match (self.starts.get(k), self.starts.get(k + 1)) {
            (Some(&a), Some(&b)) => &self.frames[a..b],
            _ => &[],
        }
    }

    /// Whether these grids were built for `body` and `antenna`.
    pub(super) fn fits(&self, body: &Body, antenna: &AntennaShape) -> bool {
        self.body == *body && self.antenna == *antenna
    }
}

impl Grid {
    fn empty() -> Self {
        Self {
            x0: 0.0,
            y0: 0.0,
            inv_cell: 1.0,
            nx: 0,
            ny: 0,
            slots: 0,
            cells: Vec::new(),
        }
    }

    /// The grid of the shape with bounding box `shape` along every
    /// tentacle of `sw`, with cells about `across` to the shape's narrower
    /// side; `None` when something is not finite.
    fn build(sw: &Swept, shape: Bounds, across: f64) -> Option<Self> {
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        if !finite(&shape) || !sw.frames.iter().all(|f| finite(&[f.x, f.y, f.sin, f.cos])) {
            return None;
        }
        let mut all = [0.0; 4];
        for (i, &f) in sw.frames.iter().enumerate() {
            let w = world_box(f, shape);
            all = if i == 0 {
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
        let slots = sw.tentacles();
        let area = (all[1] - all[0] + 2.0) * (all[3] - all[2] + 2.0) * slots as f64;
        let cell = (smallest / across).max(libm::sqrt(area / MAX_CELLS)).max(1e-6 * extent);
        let margin = cell * SQRT_2 / 2.0 + rounding;
        let all = grown(all, cell + margin);
        let nx = libm::ceil((all[1] - all[0]) / cell) as usize;
        let ny = libm::ceil((all[3] - all[2]) / cell) as usize;
        let count = nx.saturating_mul(ny).saturating_mul(slots);
        if !cell.is_finite() || count as f64 > 4.0 * MAX_CELLS {
            return None;
        }
        let mut grid = Self {
            x0: all[0],
            y0: all[2],
            inv_cell: 1.0 / cell,
            nx,
            ny,
            slots,
            cells: alloc::vec![EMPTY; count],
        };
        for k in 0..slots {
            grid.mark(k, sw.frames(k), grown(shape, margin), cell);
        }
        Some(grid)
    }

    /// Lists every sample of tentacle `k` in the cells whose centre, seen
    /// from it, lies in `b` (the shape's box already grown by the cell's
    /// half-diagonal).
    fn mark(&mut self, k: usize, frames: &[SampleFrame], b: Bounds, cell: f64) {
        for (i, &f) in frames.iter().enumerate() {
            let w = world_box(f, b);
            let span = |lo: f64, hi: f64, origin: f64, n: usize| {
                let a = libm::floor((lo - origin) / cell - 1.0).max(0.0) as usize;
                let z = (libm::ceil((hi - origin) / cell + 1.0).max(0.0) as usize).min(n);
                a..z
            };
            for cy in span(w[2], w[3], self.y0, self.ny) {
                let cyf = self.y0 + (cy as f64 + 0.5) * cell;
                for cx in span(w[0], w[1], self.x0, self.nx) {
                    let centre = Point::new(self.x0 + (cx as f64 + 0.5) * cell, cyf);
                    if inside(b, f.to_local(centre)) {
                        let r = &mut self.cells[(cy * self.nx + cx) * self.slots + k];
                        *r = (r.0.min(i as u16), r.1.max(i as u16));
                    }
                }
            }
        }
    }

    /// Every tentacle's first and last sample at which the shape may hold
    /// car-frame point `p` (the first exceeds the last when it never
    /// does); `None` outside the grid, where no tentacle's shape holds it.
    pub(super) fn cell(&self, p: Point) -> Option<&[(u16, u16)]> {
        let fx = (p.x - self.x0) * self.inv_cell;
        let fy = (p.y - self.y0) * self.inv_cell;
        // Written so that NaN lands outside too.
        if !(fx >= 0.0 && fy >= 0.0 && fx < self.nx as f64 && fy < self.ny as f64) {
            return None;
        }
        let at = (fy as usize * self.nx + fx as usize) * self.slots;
        self.cells.get(at..at + self.slots)
    }

    /// Tentacle `k`'s range of [`Grid::cell`].
    pub(super) fn range(&self, p: Point, k: usize) -> (u16, u16) {
        self.cell(p).and_then(|c| c.get(k)).copied().unwrap_or(EMPTY)
    }
}
