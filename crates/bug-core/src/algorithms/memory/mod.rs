//! One point memory for every algorithm: the sensed obstacle points near the
//! car, kept while the sensor is blind to them (beside and behind it), on a
//! grid of square cells.
//!
//! Entry point: [`PointMemory`]. Each cell holds at most one point, the first
//! one offered, so the memory never holds two points closer than the cells
//! allow and never grows past the cells within [`PointMemory::forget_beyond`]'s
//! radius: that radius is the memory's only bound, there is no cap on the
//! number of points. A memory may also demand a minimum spacing between its
//! points (arc Bug: 0.5); an offered point is then dropped when a kept one is
//! closer, which the grid answers from the few cells around it, not by a
//! search over all points. Both rules depend only on the points kept so far
//! and the order in which points are offered, so a run is reproducible bit
//! for bit.
//!
//! Points come out ([`PointMemory::points`]) in cell order (by x cell, then
//! y cell). The questions the algorithms ask of them (does the body hold a
//! point, the nearest one, the first sample a point blocks) are minima or
//! "any" over the set, so this order does not change an answer.

mod chunks;

use crate::geom::{Point, distance};
use chunks::{Chunks, Cursor};

/// A cell index: x cell, then y cell (the order points come out in).
type Key = (i64, i64);

/// The square cells a memory's points are filed in.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Grid {
    /// Side of a cell (map units).
    cell: f64,
    /// `1 / cell` when that is exact (a cell of a power of two, as every
    /// algorithm's is): `x * inverse` is then `x / cell` bit for bit, and a
    /// microcontroller without a double-precision unit multiplies faster
    /// than it divides.
    inverse: Option<f64>,
}

impl Grid {
    /// Cells of side `cell`.
    fn new(cell: f64) -> Self {
        let inverse = 1.0 / cell;
        let exact = is_power_of_two(cell) && inverse.is_normal() && inverse * cell == 1.0;
        Self {
            cell,
            inverse: exact.then_some(inverse),
        }
    }

    /// The cell index of coordinate `v`.
    fn index(self, v: f64) -> i64 {
        let scaled = match self.inverse {
            Some(inverse) => v * inverse,
            None => v / self.cell,
        };
        libm::floor(scaled) as i64
    }

    /// The cell holding `p`.
    fn key(self, p: Point) -> Key {
        (self.index(p.x), self.index(p.y))
    }

    /// Whether `q`'s cell comes before `key`, its y index computed only
    /// when the x indices tie (the binary searches' comparison).
    fn before(self, q: Point, key: Key) -> bool {
        match self.index(q.x).cmp(&key.0) {
            core::cmp::Ordering::Equal => self.index(q.y) < key.1,
            order => order.is_lt(),
        }
    }
}

/// Sensed points near the car, at most one per grid cell (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct PointMemory {
    /// The cells.
    grid: Grid,
    /// Minimum distance between two kept points, when more than a cell's.
    spacing: Option<f64>,
    /// The kept points sorted by their cells' keys, each key computed from
    /// its point: about 20 bytes a point where a B-tree map took about 50,
    /// which is what lets polyline Bug's memories fit a microcontroller's
    /// RAM.
    points: Chunks<Key>,
}

impl PointMemory {
    /// A memory keeping the first point offered in each `cell` × `cell`
    /// square.
    pub fn new(cell: f64) -> Self {
        Self {
            grid: Grid::new(cell),
            spacing: None,
            points: Chunks::default(),
        }
    }

    /// A memory whose points keep at least `spacing` from each other: an
    /// offered point closer than `spacing` to a kept one is dropped. The
    /// cells are `spacing`/2 wide, so two points in one cell are always
    /// closer than `spacing` and one point per cell loses nothing.
    pub fn spaced(spacing: f64) -> Self {
        Self {
            spacing: Some(spacing),
            ..Self::new(spacing / 2.0)
        }
    }

    /// The cell holding `p`.
    fn key(&self, p: Point) -> Key {
        self.grid.key(p)
    }

    /// The first kept point whose key is not less than `key`.
    fn first_from(&self, key: Key) -> Cursor {
        self.points.partition_point(key, |q| self.grid.before(q, key))
    }

    /// The kept points whose cells lie in the rectangle `lo`..=`hi` (both
    /// corners included), in cell order: one binary search per occupied x
    /// column, none for the empty ones.
    fn in_cells(&self, lo: Key, hi: Key) -> impl Iterator<Item = Point> + '_ {
        let mut i = self.first_from(lo);
        core::iter::from_fn(move || {
            loop {
                let q = self.points.get(i)?;
                let (x, y) = self.key(q);
                if x > hi.0 {
                    return None;
                }
                if y < lo.1 {
                    i = self.first_from((x, lo.1));
                } else if y > hi.1 {
                    // The next column's first cell in the rectangle; past
                    // the last column when x is already i64::MAX.
                    i = match x.checked_add(1) {
                        Some(next) => self.first_from((next, lo.1)),
                        None => self.points.end(),
                    };
                } else {
                    i = self.points.next(i);
                    return Some(q);
                }
            }
        })
    }

    /// Whether a kept point lies closer than `spacing` to `p`: only the
    /// cells within `spacing` of `p`'s cell can hold one.
    fn crowded(&self, p: Point, spacing: f64) -> bool {
        let (cx, cy) = self.key(p);
        let k = libm::ceil(spacing / self.grid.cell) as i64;
        // Saturating: a point far out (a HIL pose of 1.8e19) has its key cast
        // to i64::MAX, and the cells beyond it do not exist anyway.
        let lo = (cx.saturating_sub(k), cy.saturating_sub(k));
        let hi = (cx.saturating_add(k), cy.saturating_add(k));
        self.in_cells(lo, hi).any(|m| distance(m, p) < spacing)
    }

    /// Offers `p`: kept unless its cell is taken or (for a spaced memory)
    /// a kept point is too close.
    pub fn offer(&mut self, p: Point) {
        let key = self.key(p);
        let at = self.first_from(key);
        let taken = self.points.get(at).is_some_and(|q| self.key(q) == key);
        if taken || self.spacing.is_some_and(|s| self.crowded(p, s)) {
            return;
        }
        let grid = self.grid;
        self.points.insert(at, p, key, |q| grid.key(q));
    }

    /// Drops the points farther than `radius` from `centre` (the memory's
    /// bound: the car forgets what it has driven away from).
    pub fn forget_beyond(&mut self, centre: Point, radius: f64) {
        let grid = self.grid;
        self.points.retain(|q| distance(q, centre) <= radius, |q| grid.key(q));
    }

    /// One cycle's bookkeeping: forgets the points farther than `radius`
    /// from `centre`, then offers, in order, the sensed `points` within it.
    pub fn remember(&mut self, centre: Point, radius: f64, points: &[Point]) {
        self.forget_beyond(centre, radius);
        for &p in points {
            if distance(p, centre) <= radius {
                self.offer(p);
            }
        }
    }

    /// The kept points, in cell order.
    pub fn points(&self) -> impl Iterator<Item = Point> + '_ {
        self.points.iter()
    }

    /// The kept points within `radius` of `centre`, found from the cells of
    /// the square round it (not a pass over every point).
    pub fn near(&self, centre: Point, radius: f64) -> impl Iterator<Item = Point> + '_ {
        let lo = self.key(Point::new(centre.x - radius, centre.y - radius));
        let hi = self.key(Point::new(centre.x + radius, centre.y + radius));
        self.in_cells(lo, hi).filter(move |&q| distance(q, centre) <= radius)
    }

    /// The number of kept points.
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// Whether no point is kept.
    pub fn is_empty(&self) -> bool {
        self.points.len() == 0
    }
}

/// Whether `v` is a positive power of two (its mantissa bits all zero).
fn is_power_of_two(v: f64) -> bool {
    v.is_normal() && v > 0.0 && v.to_bits() & ((1 << 52) - 1) == 0
}

#[cfg(test)]
mod tests {
    use super::*;
    use alloc::vec::Vec;

    /// Found by the `hil_protocol` fuzz target: a scan at pose
    /// [18446744073709551615, 0, 0] overflowed the cell range in debug builds
    /// (and wrapped in release).
    #[test]
    fn a_point_at_x_18446744073709551615_is_kept_without_overflow() {
        let mut m = PointMemory::spaced(1.0);
        m.offer(Point::new(18_446_744_073_709_551_615.0, 0.0));
        m.offer(Point::new(18_446_744_073_709_551_615.0, 0.25)); // same far cell row, too close
        m.offer(Point::new(-18_446_744_073_709_551_615.0, 0.0));
        assert_eq!(m.len(), 2);
    }

    #[test]
    fn one_point_per_cell_the_first_offered() {
        let mut m = PointMemory::new(0.25);
        m.offer(Point::new(0.1, 0.1));
        m.offer(Point::new(0.2, 0.2)); // same cell [0, 0.25)²: dropped
        m.offer(Point::new(0.3, 0.1)); // next cell in x
        m.offer(Point::new(-0.1, 0.1)); // cell (−1, 0)
        let kept: Vec<Point> = m.points().collect();
        assert_eq!(
            kept,
            [Point::new(-0.1, 0.1), Point::new(0.1, 0.1), Point::new(0.3, 0.1)],
            "cell order: x cell −1, 0, 1"
        );
    }

    #[test]
    fn a_spaced_memory_drops_points_closer_than_the_spacing_across_cells() {
        let mut m = PointMemory::spaced(0.5);
        m.offer(Point::new(0.0, 0.0));
        // 0.49 away, two cells over (cells are 0.25): dropped.
        m.offer(Point::new(0.49, 0.0));
        // 0.3, 0.4 away: distance 0.5 exactly is not closer, kept.
        m.offer(Point::new(0.3, 0.4));
        // Diagonal 0.35·√2 ≈ 0.495 from the origin: dropped.
        m.offer(Point::new(-0.35, -0.35));
        assert_eq!(m.len(), 2);
        // The same answers as a search over all points, on a dense cloud.
        let mut all: Vec<Point> = Vec::new();
        let mut grid = PointMemory::spaced(0.5);
        for i in 0..400 {
            let t = f64::from(i) * 0.37;
            let p = Point::new(libm::sin(t) * 3.0, libm::cos(1.3 * t) * 2.0);
            if !all.iter().any(|q| distance(*q, p) < 0.5) {
                all.push(p);
            }
            grid.offer(p);
        }
        let mut kept: Vec<Point> = grid.points().collect();
        let key = |p: &Point| (p.x.to_bits(), p.y.to_bits());
        kept.sort_by_key(key);
        all.sort_by_key(key);
        assert_eq!(kept, all);
    }

    #[test]
    fn near_finds_what_a_pass_over_every_point_finds_in_the_same_order() {
        let mut m = PointMemory::new(0.25);
        for i in 0..900 {
            let t = f64::from(i) * 0.61;
            m.offer(Point::new(
                libm::sin(t) * 6.0 + 0.3 * libm::cos(7.0 * t),
                libm::cos(1.7 * t) * 4.0,
            ));
        }
        // Cell order, checked from the points alone: x cell, then y cell.
        let cell = |p: &Point| (libm::floor(p.x / 0.25) as i64, libm::floor(p.y / 0.25) as i64);
        let all: Vec<Point> = m.points().collect();
        assert!(
            all.windows(2).all(|w| cell(&w[0]) < cell(&w[1])),
            "one point a cell, ascending"
        );
        for (c, r) in [
            ((0.0, 0.0), 1.0),
            ((5.9, -3.0), 2.5),
            ((-20.0, 0.0), 3.0),
            ((1.1, 3.9), 0.1),
            ((0.0, 0.0), 50.0),
        ] {
            let centre = Point::new(c.0, c.1);
            let by_pass: Vec<Point> = all.iter().copied().filter(|&q| distance(q, centre) <= r).collect();
            assert_eq!(m.near(centre, r).collect::<Vec<_>>(), by_pass, "near {c:?} within {r}");
        }
    }

    #[test]
    fn a_power_of_two_cell_indexes_as_the_division_does_and_others_divide() {
        assert!(PointMemory::new(0.25).grid.inverse.is_some());
        assert!(PointMemory::spaced(0.5).grid.inverse.is_some());
        assert!(PointMemory::new(0.3).grid.inverse.is_none());
        let m = PointMemory::new(0.25);
        let mut x = 1.0e-310_f64; // subnormal, then up past overflow of x / 0.25
        while x.is_finite() {
            for v in [x, -x, x * 1.37, -x * 2.9] {
                assert_eq!(m.grid.index(v), libm::floor(v / 0.25) as i64, "{v:e}");
            }
            x *= 3.1;
        }
    }

    #[test]
    fn forgets_what_lies_beyond_the_radius() {
        let mut m = PointMemory::new(1.0);
        m.offer(Point::new(3.0, 4.0)); // 5 from the origin
        m.offer(Point::new(6.0, 8.0)); // 10
        m.forget_beyond(Point::new(0.0, 0.0), 5.0);
        assert_eq!(m.points().collect::<Vec<_>>(), [Point::new(3.0, 4.0)]);
        m.forget_beyond(Point::new(0.0, 0.0), 4.9);
        assert!(m.is_empty());
    }
}
