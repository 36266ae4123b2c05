//! The environment map: an occupancy grid and its distance field.
//!
//! Entry points: [`OccupancyGrid`] (the patent's 400 × 640 map matrix) and its
//! distance field, an exact Euclidean distance transform (Felzenszwalb and
//! Huttenlocher, "Distance Transforms of Sampled Functions", 2012) recomputed
//! after every edit so ray marching and clearance queries are never stale.
//!
//! World frame: X to the right, Y up; `origin` is the world position of the
//! map's bottom-left corner. Image row 0 is the top, so the centre of cell
//! (col, row) is (origin.x + (col + ½)·s, origin.y + (height − row − ½)·s).
//! Everything outside the grid counts as obstacle (the map border).

use alloc::vec;
use alloc::vec::Vec;

use crate::geom::{Point, Vector};

/// Errors building or editing a map.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MapError {
    /// Width or height is zero or the cell count overflows.
    #[error("map size {width} x {height} is invalid (both must be at least 1)")]
    BadSize {
        /// Requested width in cells.
        width: u32,
        /// Requested height in cells.
        height: u32,
    },
    /// The cell size is not a positive finite number.
    #[error("cell size {0} is invalid (must be positive and finite)")]
    BadCellSize(f64),
    /// The cell vector does not hold width × height cells.
    #[error("map data holds {got} cells, expected {expected}")]
    BadData {
        /// Cells given.
        got: usize,
        /// Cells expected.
        expected: usize,
    },
    /// A text fixture has rows of different lengths.
    #[error("text map row {row} has {got} characters, expected {expected}")]
    RaggedText {
        /// Row index (0 = top).
        row: usize,
        /// Its length.
        got: usize,
        /// Length of the first row.
        expected: usize,
    },
}

/// An occupancy grid with a distance field (the patent's global map array).
#[derive(Debug, Clone, PartialEq)]
pub struct OccupancyGrid {
    width: u32,
    height: u32,
    cell_size: f64,
    origin: Vector,
    occupied: Vec<bool>,
    /// Euclidean distance, in cells, from each cell centre to the nearest
    /// obstacle cell centre (the border ring included).
    distance: Vec<f32>,
    /// Distance, in cells, from each cell's square to the nearest obstacle
    /// square: the centre distance to the obstacles grown by one cell in
    /// all eight directions. The ray marcher's safe step.
    square_clearance: Vec<f32>,
    /// The ray marcher's leap from each cell: its square clearance less a
    /// hundredth of a cell, or 0 where that is under half a cell.
    leap: Vec<f32>,
}

impl OccupancyGrid {
    /// A free map of `width` × `height` cells of side `cell_size`, its
    /// bottom-left corner at `origin`.
    pub fn new(width: u32, height: u32, cell_size: f64, origin: Vector) -> Result<Self, MapError> {
        let n = cell_count(width, height)?;
        Self::from_cells(width, height, cell_size, origin, vec![false; n])
    }

    /// A map from row-major cells (row 0 at the top), `true` = obstacle.
    pub fn from_cells(
        width: u32,
        height: u32,
        cell_size: f64,
        origin: Vector,
        occupied: Vec<bool>,
    ) -> Result<Self, MapError> {
        let n = cell_count(width, height)?;
        if !(cell_size.is_finite() && cell_size > 0.0) {
            return Err(MapError::BadCellSize(cell_size));
        }
        if occupied.len() != n {
            return Err(MapError::BadData {
                got: occupied.len(),
                expected: n,
            });
        }
        let mut grid = Self {
            width,
            height,
            cell_size,
            origin,
            occupied,
            distance: Vec::new(),
            square_clearance: Vec::new(),
            leap: Vec::new(),
        };
        grid.recompute_distance();
        Ok(grid)
    }

    /// A map from text rows, top row first: `#` is an obstacle, anything else
    /// free. Cell size 1, origin (0, 0). Handy for fixtures a reader can see.
    pub fn from_text(rows: &[&str]) -> Result<Self, MapError> {
        let height = rows.len();
        let width = rows.first().map_or(0, |r| r.chars().count());
        let mut cells = Vec::with_capacity(width * height);
        for (row, text) in rows.iter().enumerate() {
            let got = text.chars().count();
            if got != width {
                return Err(MapError::RaggedText {
                    row,
                    got,
                    expected: width,
                });
            }
            cells.extend(text.chars().map(|c| c == '#'));
        }
        let (w, h) = (u32::try_from(width).unwrap_or(0), u32::try_from(height).unwrap_or(0));
        Self::from_cells(w, h, 1.0, Vector::zeros(), cells)
    }

    /// Width in cells.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height in cells.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// Side of one cell in world units.
    pub fn cell_size(&self) -> f64 {
        self.cell_size
    }

    /// World position of the bottom-left corner.
    pub fn origin(&self) -> Vector {
        self.origin
    }

    /// World width of the map.
    pub fn world_width(&self) -> f64 {
        f64::from(self.width) * self.cell_size
    }

    /// World height of the map.
    pub fn world_height(&self) -> f64 {
        f64::from(self.height) * self.cell_size
    }

    /// Row-major cells, row 0 at the top; `true` = obstacle.
    pub fn cells(&self) -> &[bool] {
        &self.occupied
    }

    /// Whether cell (col, row) is an obstacle; outside the grid is obstacle.
    pub fn is_occupied(&self, col: i64, row: i64) -> bool {
        match self.index(col, row) {
            Some(i) => self.occupied[i],
            None => true,
        }
    }

    /// Whether the cell containing a world point is an obstacle.
    pub fn is_occupied_at(&self, p: Point) -> bool {
        let (c, r) = self.cell_of(p);
        self.is_occupied(c, r)
    }

    /// Row-major index of (col, row), or `None` outside the grid.
    pub fn index(&self, col: i64, row: i64) -> Option<usize> {
        if col < 0 || row < 0 || col >= i64::from(self.width) || row >= i64::from(self.height) {
            return None;
        }
        usize::try_from(row * i64::from(self.width) + col).ok()
    }

    /// The (col, row) of the cell containing a world point (may lie outside).
    pub fn cell_of(&self, p: Point) -> (i64, i64) {
        let u = (p.x - self.origin.x) / self.cell_size;
        let v = (p.y - self.origin.y) / self.cell_size;
        let col = libm::floor(u) as i64;
        let row_from_bottom = libm::floor(v) as i64;
        (col, i64::from(self.height) - 1 - row_from_bottom)
    }

    /// World centre of cell (col, row).
    pub fn cell_center(&self, col: i64, row: i64) -> Point {
        Point::new(
            self.origin.x + (col as f64 + 0.5) * self.cell_size,
            self.origin.y + ((i64::from(self.height) - row) as f64 - 0.5) * self.cell_size,
        )
    }

    /// Whether a world point lies inside the map rectangle.
    pub fn contains(&self, p: Point) -> bool {
        let (c, r) = self.cell_of(p);
        self.index(c, r).is_some()
    }

    /// Distance in cells from the centre of cell `index` to the nearest
    /// obstacle cell centre (0 on an obstacle).
    pub fn distance_cells(&self, index: usize) -> f32 {
        self.distance[index]
    }

    /// The whole distance field, row-major like [`OccupancyGrid::cells`], in
    /// cells.
    pub fn distances(&self) -> &[f32] {
        &self.distance
    }

    /// Distance in cells from each cell's square to the nearest obstacle
    /// square (0 next to or on an obstacle), row-major: a step that any ray
    /// leaving this cell may take without meeting an obstacle.
    pub fn square_clearances(&self) -> &[f32] {
        &self.square_clearance
    }

    /// How far a ray may leap from anywhere in each cell, row-major: the
    /// square clearance less a hundredth of a cell (far more than a landing
    /// point's rounding error), or 0 where that is under half a cell and a
    /// cell step is the better move.
    pub fn leaps(&self) -> &[f32] {
        &self.leap
    }

    /// Distance in world units from the centre of the cell holding `p` to the
    /// nearest obstacle cell centre; 0 outside the map or on an obstacle.
    pub fn clearance_at(&self, p: Point) -> f64 {
        let (c, r) = self.cell_of(p);
        self.index(c, r)
            .map_or(0.0, |i| f64::from(self.distance[i]) * self.cell_size)
    }

    /// Share of cells that are free, in [0, 1].
    pub fn free_share(&self) -> f64 {
        let free = self.occupied.iter().filter(|&&o| !o).count();
        free as f64 / self.occupied.len() as f64
    }

    /// Sets one cell and updates the distance field.
    pub fn set(&mut self, col: i64, row: i64, occupied: bool) {
        self.edit(|e| e.set(col, row, occupied));
    }

    /// Applies a batch of edits, then updates the distance field once.
    pub fn edit<R>(&mut self, f: impl FnOnce(&mut GridEdit<'_>) -> R) -> R {
        let mut edit = GridEdit {
            width: self.width,
            height: self.height,
            cells: &mut self.occupied,
            changed: false,
        };
        let out = f(&mut edit);
        if edit.changed {
            self.recompute_distance();
        }
        out
    }

    fn recompute_distance(&mut self) {
        self.distance = euclidean_distance_transform(self.width, self.height, &self.occupied);
        let grown = grow_by_one_cell(self.width, self.height, &self.occupied);
        self.square_clearance = euclidean_distance_transform(self.width, self.height, &grown);
        self.leap = self
            .square_clearance
            .iter()
            .map(|&c| if c - 0.01 >= 0.5 { c - 0.01 } else { 0.0 })
            .collect();
    }
}

/// A batch edit of an [`OccupancyGrid`]'s cells; the distance field is
/// refreshed when the edit ends.
#[derive(Debug)]
pub struct GridEdit<'a> {
    width: u32,
    height: u32,
    cells: &'a mut Vec<bool>,
    changed: bool,
}

impl GridEdit<'_> {
    /// Sets cell (col, row); cells outside the grid are ignored.
    pub fn set(&mut self, col: i64, row: i64, occupied: bool) {
        if col < 0 || row < 0 || col >= i64::from(self.width) || row >= i64::from(self.height) {
            return;
        }
        let i = (row * i64::from(self.width) + col) as usize;
        if self.cells[i] != occupied {
            self.cells[i] = occupied;
            self.changed = true;
        }
    }

    /// Sets every cell of the inclusive rectangle of cells.
    pub fn fill_rect(&mut self, col0: i64, row0: i64, col1: i64, row1: i64, occupied: bool) {
        let (c0, c1) = (col0.min(col1), col0.max(col1));
        let (r0, r1) = (row0.min(row1), row0.max(row1));
        for r in r0.max(0)..=r1.min(i64::from(self.height) - 1) {
            for c in c0.max(0)..=c1.min(i64::from(self.width) - 1) {
                self.set(c, r, occupied);
            }
        }
    }

    /// Sets every cell whose centre lies within `radius` cells of (col, row).
    pub fn fill_disc(&mut self, col: f64, row: f64, radius: f64, occupied: bool) {
        let r = libm::ceil(radius) as i64;
        let (cc, rr) = (libm::floor(col) as i64, libm::floor(row) as i64);
        for dr in -r..=r {
            for dc in -r..=r {
                let (c, w) = (cc + dc, rr + dr);
                let dx = c as f64 + 0.5 - col;
                let dy = w as f64 + 0.5 - row;
                if dx * dx + dy * dy <= radius * radius {
                    self.set(c, w, occupied);
                }
            }
        }
    }

    /// Clears (or fills) the whole grid.
    pub fn fill_all(&mut self, occupied: bool) {
        for c in self.cells.iter_mut() {
            if *c != occupied {
                *c = occupied;
                self.changed = true;
            }
        }
    }
}

fn cell_count(width: u32, height: u32) -> Result<usize, MapError> {
    let bad = MapError::BadSize { width, height };
    if width == 0 || height == 0 {
        return Err(bad);
    }
    (width as usize).checked_mul(height as usize).ok_or(bad)
}

/// The obstacles grown by one cell in all eight directions; the cells next
/// to the border count as grown from the border ring.
fn grow_by_one_cell(width: u32, height: u32, occupied: &[bool]) -> Vec<bool> {
    let (w, h) = (width as i64, height as i64);
    let occ = |c: i64, r: i64| c < 0 || r < 0 || c >= w || r >= h || occupied[(r * w + c) as usize];
    let mut out = Vec::with_capacity(occupied.len());
    for r in 0..h {
        for c in 0..w {
            let near = (-1..=1).any(|dr| (-1..=1).any(|dc| occ(c + dc, r + dr)));
            out.push(near);
        }
    }
    out
}

const FAR: f64 = 1e20;

/// Exact Euclidean distance transform with a one-cell obstacle ring around
/// the grid, so distances account for the border (Felzenszwalb–Huttenlocher).
fn euclidean_distance_transform(width: u32, height: u32, occupied: &[bool]) -> Vec<f32> {
    let (w, h) = (width as usize + 2, height as usize + 2);
    let mut f = vec![FAR; w * h];
    for r in 0..h {
        for c in 0..w {
            let border = r == 0 || c == 0 || r == h - 1 || c == w - 1;
            if border || occupied[(r - 1) * (w - 2) + (c - 1)] {
                f[r * w + c] = 0.0;
            }
        }
    }
    let n = w.max(h);
    let mut scratch = Scratch {
        d: vec![0.0; n],
        v: vec![0; n],
        z: vec![0.0; n + 1],
        col: vec![0.0; n],
    };
    for c in 0..w {
        for r in 0..h {
            scratch.col[r] = f[r * w + c];
        }
        scratch.transform(h);
        for r in 0..h {
            f[r * w + c] = scratch.d[r];
        }
    }
    for r in 0..h {
        scratch.col[..w].copy_from_slice(&f[r * w..(r + 1) * w]);
        scratch.transform(w);
        f[r * w..(r + 1) * w].copy_from_slice(&scratch.d[..w]);
    }
    let mut out = Vec::with_capacity(occupied.len());
    for r in 1..h - 1 {
        for c in 1..w - 1 {
            out.push(libm::sqrt(f[r * w + c]) as f32);
        }
    }
    out
}

struct Scratch {
    d: Vec<f64>,
    v: Vec<usize>,
    z: Vec<f64>,
    col: Vec<f64>,
}

impl Scratch {
    /// 1-D squared distance transform of `col[..n]` into `d[..n]`: the lower
    /// envelope of parabolas rooted at each sample.
    fn transform(&mut self, n: usize) {
        let (f, d, v, z) = (&self.col, &mut self.d, &mut self.v, &mut self.z);
        let mut k = 0usize;
        v[0] = 0;
        z[0] = -FAR;
        z[1] = FAR;
        for q in 1..n {
            let qf = q as f64;
            // z[0] = −FAR lies below every intersection, so k never underflows.
            let mut s;
            loop {
                let p = v[k];
                let pf = p as f64;
                s = ((f[q] + qf * qf) - (f[p] + pf * pf)) / (2.0 * qf - 2.0 * pf);
                if s <= z[k] && k > 0 {
                    k -= 1;
                } else {
                    break;
                }
            }
            k += 1;
            v[k] = q;
            z[k] = s;
            z[k + 1] = FAR;
        }
        k = 0;
        for (q, out) in d.iter_mut().enumerate().take(n) {
            while z[k + 1] < q as f64 {
                k += 1;
            }
            let p = v[k];
            let dq = q as f64 - p as f64;
            *out = dq * dq + f[p];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frame_puts_row_zero_at_the_top() {
        let g = OccupancyGrid::new(4, 3, 1.0, Vector::zeros()).expect("map");
        let top_left = g.cell_center(0, 0);
        assert_eq!((top_left.x, top_left.y), (0.5, 2.5));
        assert_eq!(g.cell_of(Point::new(0.5, 2.5)), (0, 0));
        assert_eq!(g.cell_of(Point::new(3.9, 0.1)), (3, 2));
        assert!(g.is_occupied(-1, 0) && g.is_occupied(0, 3), "border is obstacle");
    }

    #[test]
    fn distance_field_is_exact_against_brute_force() {
        let g = OccupancyGrid::from_text(&[
            "..........",
            "...#......",
            "..........",
            "......##..",
            "..........",
            "#.........",
        ])
        .expect("map");
        for row in 0..6i64 {
            for col in 0..10i64 {
                let mut best = f64::INFINITY;
                for r in -1..=6i64 {
                    for c in -1..=10i64 {
                        if g.is_occupied(c, r) {
                            let d = (((c - col).pow(2) + (r - row).pow(2)) as f64).sqrt();
                            best = best.min(d);
                        }
                    }
                }
                let i = g.index(col, row).expect("inside");
                assert!((f64::from(g.distance_cells(i)) - best).abs() < 1e-5, "({col},{row})");
            }
        }
    }

    #[test]
    fn square_clearance_is_the_distance_between_cell_squares() {
        let g = OccupancyGrid::from_text(&[
            "............",
            "....#.......",
            "............",
            "............",
            ".........#..",
            "............",
            "............",
        ])
        .expect("map");
        for row in 0..7i64 {
            for col in 0..12i64 {
                // Brute force over obstacle cells and the border ring: the
                // gap between two unit squares whose centres are (a, b) apart.
                let mut best = f64::INFINITY;
                for r in -1..=7i64 {
                    for c in -1..=12i64 {
                        if g.is_occupied(c, r) {
                            let a = ((c - col).abs() - 1).max(0) as f64;
                            let b = ((r - row).abs() - 1).max(0) as f64;
                            best = best.min((a * a + b * b).sqrt());
                        }
                    }
                }
                let i = g.index(col, row).expect("inside");
                assert!(
                    (f64::from(g.square_clearances()[i]) - best).abs() < 1e-5,
                    "({col},{row})"
                );
                // The leap: a hundredth short of the clearance, none under ½.
                let leap = f64::from(g.leaps()[i]);
                if best - 0.01 >= 0.5 {
                    assert!((leap - (best - 0.01)).abs() < 1e-5, "({col},{row}) leap {leap}");
                } else {
                    assert_eq!(leap, 0.0, "({col},{row})");
                }
            }
        }
    }

    #[test]
    fn edits_refresh_the_distance_field() {
        let mut g = OccupancyGrid::new(21, 21, 1.0, Vector::zeros()).expect("map");
        let centre = g.index(10, 10).expect("inside");
        assert_eq!(g.distance_cells(centre), 11.0);
        g.set(13, 10, true);
        assert_eq!(g.distance_cells(centre), 3.0);
        g.set(13, 10, false);
        assert_eq!(g.distance_cells(centre), 11.0);
    }

    #[test]
    fn bad_sizes_are_rejected() {
        assert!(matches!(
            OccupancyGrid::new(0, 3, 1.0, Vector::zeros()),
            Err(MapError::BadSize { .. })
        ));
        assert!(matches!(
            OccupancyGrid::new(3, 3, f64::NAN, Vector::zeros()),
            Err(MapError::BadCellSize(_))
        ));
        assert!(matches!(
            OccupancyGrid::from_text(&["..", "."]),
            Err(MapError::RaggedText { row: 1, .. })
        ));
    }
}
