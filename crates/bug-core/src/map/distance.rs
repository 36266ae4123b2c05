//! The distance field of an [`OccupancyGrid`]: how far each cell is from
//! the nearest obstacle.
//!
//! Entry points: [`OccupancyGrid::distance_cells`],
//! [`OccupancyGrid::distances`] and [`OccupancyGrid::clearance_at`] (cell
//! centre to obstacle cell centre), and, inside the crate, the ray
//! marcher's leaps. Both are exact Euclidean distance transforms
//! (Felzenszwalb and Huttenlocher, "Distance Transforms of Sampled
//! Functions", 2012) over the grid with a one-cell obstacle ring round it,
//! recomputed after every edit.

use alloc::vec;
use alloc::vec::Vec;

use super::OccupancyGrid;
use crate::geom::Point;

impl OccupancyGrid {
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

    /// How far a ray may leap from anywhere in each cell, row-major: the
    /// square clearance less a hundredth of a cell (far more than a landing
    /// point's rounding error), or 0 where that is under half a cell and a
    /// cell step is the better move.
    ///
    /// The square clearance of a cell is the distance, in cells, from its
    /// square to the nearest obstacle square (0 next to or on an obstacle):
    /// a step that any ray leaving this cell may take without meeting an
    /// obstacle. Both are the marcher's internals, not part of the API.
    pub(crate) fn leaps(&self) -> &[f32] {
        &self.leap
    }

    /// Distance in world units from the centre of the cell holding `p` to the
    /// nearest obstacle cell centre; 0 outside the map or on an obstacle.
    pub fn clearance_at(&self, p: Point) -> f64 {
        let (c, r) = self.cell_of(p);
        self.index(c, r)
            .map_or(0.0, |i| f64::from(self.distance[i]) * self.cell_size)
    }

    /// Refreshes the distance field and the leaps after the cells changed.
    pub(super) fn recompute_distance(&mut self) {
        self.distance = euclidean_distance_transform(self.width, self.height, &self.occupied).into();
        let square_clearance = square_clearances(self.width, self.height, &self.occupied);
        self.leap = square_clearance
            .iter()
            .map(|&c| if c - 0.01 >= 0.5 { c - 0.01 } else { 0.0 })
            .collect();
    }
}

/// Distance, in cells, from each cell's square to the nearest obstacle
/// square: the centre distance to the obstacles grown by one cell in all
/// eight directions.
fn square_clearances(width: u32, height: u32, occupied: &[bool]) -> Vec<f32> {
    let grown = grow_by_one_cell(width, height, occupied);
    euclidean_distance_transform(width, height, &grown)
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
        let clearances = square_clearances(g.width(), g.height(), g.cells());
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
                assert!((f64::from(clearances[i]) - best).abs() < 1e-5, "({col},{row})");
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
}
