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

use alloc::collections::BTreeMap;

use crate::geom::{Point, distance};

/// Sensed points near the car, at most one per grid cell (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct PointMemory {
    /// Side of a cell (map units).
    cell: f64,
    /// Minimum distance between two kept points, when more than a cell's.
    spacing: Option<f64>,
    /// The kept point of each occupied cell, keyed by cell index.
    cells: BTreeMap<(i64, i64), Point>,
}

impl PointMemory {
    /// A memory keeping the first point offered in each `cell` × `cell`
    /// square.
    pub fn new(cell: f64) -> Self {
        Self {
            cell,
            spacing: None,
            cells: BTreeMap::new(),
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
    fn key(&self, p: Point) -> (i64, i64) {
        (libm::floor(p.x / self.cell) as i64, libm::floor(p.y / self.cell) as i64)
    }

    /// Whether a kept point lies closer than `spacing` to `p`: only the
    /// cells within `spacing` of `p`'s cell can hold one.
    fn crowded(&self, p: Point, spacing: f64) -> bool {
        let (cx, cy) = self.key(p);
        let k = libm::ceil(spacing / self.cell) as i64;
        // Saturating: a point far out (a HIL pose of 1.8e19) has its key cast
        // to i64::MAX, and the cells beyond it do not exist anyway.
        (cx.saturating_sub(k)..=cx.saturating_add(k)).any(|x| {
            self.cells
                .range((x, cy.saturating_sub(k))..=(x, cy.saturating_add(k)))
                .any(|(_, &m)| distance(m, p) < spacing)
        })
    }

    /// Offers `p`: kept unless its cell is taken or (for a spaced memory)
    /// a kept point is too close.
    pub fn offer(&mut self, p: Point) {
        let key = self.key(p);
        if self.cells.contains_key(&key) || self.spacing.is_some_and(|s| self.crowded(p, s)) {
            return;
        }
        self.cells.insert(key, p);
    }

    /// Drops the points farther than `radius` from `centre` (the memory's
    /// bound: the car forgets what it has driven away from).
    pub fn forget_beyond(&mut self, centre: Point, radius: f64) {
        self.cells.retain(|_, q| distance(*q, centre) <= radius);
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
        self.cells.values().copied()
    }

    /// The kept points within `radius` of `centre`, found from the cells of
    /// the square round it (not a pass over every point).
    pub fn near(&self, centre: Point, radius: f64) -> impl Iterator<Item = Point> + '_ {
        let (lo, hi) = (
            self.key(Point::new(centre.x - radius, centre.y - radius)),
            self.key(Point::new(centre.x + radius, centre.y + radius)),
        );
        (lo.0..=hi.0)
            .flat_map(move |x| self.cells.range((x, lo.1)..=(x, hi.1)).map(|(_, &q)| q))
            .filter(move |&q| distance(q, centre) <= radius)
    }

    /// The number of kept points.
    pub fn len(&self) -> usize {
        self.cells.len()
    }

    /// Whether no point is kept.
    pub fn is_empty(&self) -> bool {
        self.cells.is_empty()
    }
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
