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
    let mut best = cap;
    for row in r0..=r1 {
        for col in c0..=c1 {
            if !map.is_occupied(col, row) {
                continue;
            }
            let centre = map.cell_center(col, row);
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
