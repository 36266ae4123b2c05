//! Body collision block (车身碰撞探测): is the car's rectangle overlapping an
//! obstacle cell?
//!
//! Entry points: [`Body`], [`body_collides`], [`body_clearance`],
//! [`body_polygon`]. The body is a length × width rectangle centred on the
//! reference point, its long side along the heading. Touching a cell's edge
//! is not a collision; overlapping it by more than 10⁻⁹ is.
//! Cell squares and the body are parry2d cuboids, so the test is exact.

use parry2d_f64::query;
use parry2d_f64::shape::Cuboid;

use crate::geom::{Point, Pose, Vector};
use crate::map::OccupancyGrid;

/// Penetration depth below which a contact counts as touching, not overlap:
/// a tuning constant of this block, not API.
const TOUCH_TOLERANCE: f64 = 1e-9;

/// The car body: a rectangle centred on the reference point.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Body {
    /// Extent along the heading.
    pub length: f64,
    /// Extent across the heading.
    pub width: f64,
}

impl Body {
    /// A body of `length` × `width`.
    pub fn new(length: f64, width: f64) -> Self {
        Self { length, width }
    }

    /// Distance from the reference point to a corner.
    pub fn half_diagonal(&self) -> f64 {
        0.5 * libm::sqrt(self.length * self.length + self.width * self.width)
    }

    /// Distance from a point in the car frame to the body rectangle (0 inside).
    pub fn distance_local(&self, p: Point) -> f64 {
        let dx = (libm::fabs(p.x) - self.length / 2.0).max(0.0);
        let dy = (libm::fabs(p.y) - self.width / 2.0).max(0.0);
        libm::sqrt(dx * dx + dy * dy)
    }

    /// Whether a point in the car frame lies strictly inside the body.
    pub fn contains_local(&self, p: Point) -> bool {
        libm::fabs(p.x) < self.length / 2.0 && libm::fabs(p.y) < self.width / 2.0
    }
}

/// The body's corners in the world: front-left, rear-left, rear-right,
/// front-right (counter-clockwise).
pub fn body_polygon(pose: &Pose, body: &Body) -> [Point; 4] {
    let (hl, hw) = (body.length / 2.0, body.width / 2.0);
    [
        pose.to_world(Point::new(hl, hw)),
        pose.to_world(Point::new(-hl, hw)),
        pose.to_world(Point::new(-hl, -hw)),
        pose.to_world(Point::new(hl, -hw)),
    ]
}

/// Cells whose squares may meet the body grown by `margin`.
fn candidate_cells(pose: &Pose, body: &Body, map: &OccupancyGrid, margin: f64) -> (i64, i64, i64, i64) {
    let corners = body_polygon(pose, body);
    let (mut x0, mut y0, mut x1, mut y1) = (f64::INFINITY, f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY);
    for c in corners {
        x0 = x0.min(c.x);
        y0 = y0.min(c.y);
        x1 = x1.max(c.x);
        y1 = y1.max(c.y);
    }
    let (c0, r1) = map.cell_of(Point::new(x0 - margin, y0 - margin));
    let (c1, r0) = map.cell_of(Point::new(x1 + margin, y1 + margin));
    (c0, r0, c1, r1)
}

/// Whether the body at `pose` overlaps an obstacle cell or leaves the map
/// (the collision flag; 1 stops the run).
pub fn body_collides(pose: &Pose, body: &Body, map: &OccupancyGrid) -> bool {
    if !pose.is_finite() {
        return true;
    }
    // Quick accept: far from every obstacle centre by more than the body's
    // reach plus half a cell diagonal.
    let s = map.cell_size();
    if map.clearance_at(pose.position()) > body.half_diagonal() + s * core::f64::consts::SQRT_2 {
        return false;
    }
    let car = Cuboid::new(Vector::new(body.length / 2.0, body.width / 2.0));
    let cell = Cuboid::new(Vector::new(s / 2.0, s / 2.0));
    let iso = pose.isometry();
    let (c0, r0, c1, r1) = candidate_cells(pose, body, map, 0.0);
    let (width, height) = (i64::from(map.width()), i64::from(map.height()));
    if c0 < -1 || r0 < -1 || c1 > width || r1 > height {
        // A corner lies more than a whole cell beyond the map's edge: the
        // body has left the map (and the cells to check could be countless).
        return true;
    }
    for row in r0..=r1 {
        for col in c0..=c1 {
            if !map.is_occupied(col, row) {
                continue;
            }
            let centre = map.cell_center(col, row);
            let cell_iso = nalgebra::Isometry2::translation(centre.x, centre.y);
            if let Ok(Some(contact)) = query::contact(&iso, &car, &cell_iso, &cell, 0.0)
                && contact.dist < -TOUCH_TOLERANCE
            {
                return true;
            }
        }
    }
    false
}

/// Distance from the body to the nearest obstacle cell, capped at `cap`
/// (0 when overlapping). Used for the report's minimum clearance.
///
/// Speed, with the same result to the bit: only cells that could lower the
/// minimum get parry's exact distance. Runs of free cells are leapt over
/// with the distance field (a free cell whose centre is D cells from the
/// nearest obstacle centre has free cells for fewer than D cells on either
/// side), and an obstacle cell is skipped when a lower bound of its
/// distance — the body's distance to the cell's bounding box in the body
/// frame, which holds the cell — exceeds the minimum so far by more than
/// rounding.
pub fn body_clearance(pose: &Pose, body: &Body, map: &OccupancyGrid, cap: f64) -> f64 {
    let s = map.cell_size();
    let centre_clear = map.clearance_at(pose.position());
    if centre_clear - body.half_diagonal() - s * core::f64::consts::SQRT_2 > cap {
        return cap;
    }
    let car = Cuboid::new(Vector::new(body.length / 2.0, body.width / 2.0));
    let cell = Cuboid::new(Vector::new(s / 2.0, s / 2.0));
    let iso = pose.isometry();
    let (c0, r0, c1, r1) = candidate_cells(pose, body, map, cap + s);
    let (width, height) = (i64::from(map.width()), i64::from(map.height()));
    // Everything outside the grid is obstacle. For a body inside the map,
    // the ring of cells just outside it lies nearer than any cell beyond;
    // a body reaching outside overlaps an outside cell within its own box.
    // So the grid, that ring and the body's box hold the nearest obstacle,
    // and a huge cap (sensor range) costs no more than the map's size.
    let (b0, rb0, b1, rb1) = candidate_cells(pose, body, map, s);
    let (c0, r0) = (c0.max(b0.min(-1)), r0.max(rb0.min(-1)));
    let (c1, r1) = (c1.min(b1.max(width)), r1.min(rb1.max(height)));
    let (sin, cos) = (libm::sin(pose.theta), libm::cos(pose.theta));
    let (hl, hw) = (body.length / 2.0, body.width / 2.0);
    // The cell square's half-extent along either body axis.
    let cell_reach = s / 2.0 * (libm::fabs(cos) + libm::fabs(sin));
    // parry's cuboid distance is exact to a few ulps of these magnitudes.
    let rounding = 1e-9 * (1.0 + cap.abs() + s + body.half_diagonal() + pose.x.abs() + pose.y.abs());
    let (occupied, centre_distance) = (map.cells(), map.distances());
    let mut best = cap;
    for row in r0..=r1 {
        let mut col = c0;
        while col <= c1 {
            let i = (row * width + col) as usize;
            if (0..height).contains(&row) && (0..width).contains(&col) && occupied.get(i) == Some(&false) {
                // Cells beyond the map's right edge count as obstacles, so
                // a leap stops there. (A positive float's cast is its
                // floor; an infinite one saturates.)
                let run = centre_distance
                    .get(i)
                    .map_or(1, |&d| ((f64::from(d) - 1e-3) as i64).max(1));
                col = col.saturating_add(run).min(width);
                continue;
            }
            let centre = map.cell_center(col, row);
            col += 1;
            let (dx, dy) = (centre.x - pose.x, centre.y - pose.y);
            let (lx, ly) = (cos * dx + sin * dy, -sin * dx + cos * dy);
            let gx = (libm::fabs(lx) - hl - cell_reach).max(0.0);
            let gy = (libm::fabs(ly) - hw - cell_reach).max(0.0);
            if libm::sqrt(gx * gx + gy * gy) > best + rounding {
                continue;
            }
            let cell_iso = nalgebra::Isometry2::translation(centre.x, centre.y);
            if let Ok(d) = query::distance(&iso, &car, &cell_iso, &cell) {
                best = best.min(d);
            }
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::Vector as V;
    use proptest::prelude::*;

    /// The clearance by its definition: parry's distance to every obstacle
    /// cell of the candidate box (cells outside the map count).
    fn clearance_of_every_cell(pose: &Pose, body: &Body, map: &OccupancyGrid, cap: f64) -> f64 {
        let s = map.cell_size();
        let car = Cuboid::new(Vector::new(body.length / 2.0, body.width / 2.0));
        let cell = Cuboid::new(Vector::new(s / 2.0, s / 2.0));
        let (c0, r0, c1, r1) = candidate_cells(pose, body, map, cap + s);
        let mut best = cap;
        for row in r0..=r1 {
            for col in c0..=c1 {
                if map.is_occupied(col, row) {
                    let c = map.cell_center(col, row);
                    let iso = nalgebra::Isometry2::translation(c.x, c.y);
                    if let Ok(d) = query::distance(&pose.isometry(), &car, &iso, &cell) {
                        best = best.min(d);
                    }
                }
            }
        }
        best
    }

    proptest! {
        #[test]
        fn clearance_skipping_cells_equals_every_cell(
            cells in proptest::collection::vec(0u8..16, 48 * 32),
            density in 0u8..8,
            (x, y, theta) in (-10.0f64..110.0, -10.0f64..75.0, -4.0f64..4.0),
            (length, width) in (1.0f64..40.0, 1.0f64..40.0),
            cap in 0.0f64..120.0,
            cell_size in 0.5f64..3.0,
        ) {
            // Empty (density 0) to about half-full maps.
            let kept = cells.iter().map(|&c| c < density).collect();
            let map = OccupancyGrid::from_cells(48, 32, cell_size, V::zeros(), kept).expect("map");
            let pose = Pose::new(x * cell_size / 2.0, y * cell_size / 2.0, theta);
            let body = Body::new(length, width);
            prop_assert_eq!(
                body_clearance(&pose, &body, &map, cap).to_bits(),
                clearance_of_every_cell(&pose, &body, &map, cap).to_bits()
            );
        }
    }

    fn map_with_cell(col: i64, row: i64) -> OccupancyGrid {
        let mut m = OccupancyGrid::new(100, 100, 1.0, V::zeros()).expect("map");
        m.set(col, row, true);
        m
    }

    #[test]
    fn rectangle_just_touching_a_cell_does_not_collide() {
        // Cell (60, 49) spans x ∈ [60, 61], y ∈ [50, 51]. A 30 × 24 body at
        // (45, 50) heading +X has its front edge at x = 60: touching only.
        let map = map_with_cell(60, 49);
        let body = Body::new(30.0, 24.0);
        assert!(!body_collides(&Pose::new(45.0, 50.0, 0.0), &body, &map));
        assert!(body_collides(&Pose::new(45.01, 50.0, 0.0), &body, &map));
        assert!((body_clearance(&Pose::new(43.0, 50.0, 0.0), &body, &map, 10.0) - 2.0).abs() < 1e-9);
    }

    #[test]
    fn rotated_body_reaches_the_cell_with_its_corner() {
        // Heading 45°: the front corner at half-diagonal 19.21 along the
        // rotated diagonal direction.
        let map = map_with_cell(60, 49);
        let body = Body::new(30.0, 24.0);
        assert!(!body_collides(
            &Pose::new(30.0, 50.0, core::f64::consts::FRAC_PI_4),
            &body,
            &map
        ));
        assert!(body_collides(&Pose::new(48.5, 50.5, 0.0), &body, &map));
    }

    #[test]
    fn leaving_the_map_is_a_collision() {
        let map = OccupancyGrid::new(100, 100, 1.0, V::zeros()).expect("map");
        let body = Body::new(30.0, 24.0);
        assert!(!body_collides(&Pose::new(15.0, 12.0, 0.0), &body, &map));
        assert!(body_collides(&Pose::new(14.5, 50.0, 0.0), &body, &map));
        assert!(body_collides(&Pose::new(f64::NAN, 50.0, 0.0), &body, &map));
    }
}
