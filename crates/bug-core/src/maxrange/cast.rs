//! Single-ray casts: the exact cell walk and the same walk leaping on the
//! distance field.
//!
//! Entry points: [`cast_ray_dda`] and [`cast_ray_marching`]; both give the
//! same [`RayHit`], bit for bit.

use crate::geom::{Point, Vector};
use crate::map::OccupancyGrid;

use super::RayHit;
use super::walk::{GridRay, GridView, Walker, hit};

fn cast(map: &OccupancyGrid, origin: Point, dir: Vector, max_range: f64, jumps: bool) -> RayHit {
    let mut walker = match Walker::start(map, GridRay::new(map, origin, dir, max_range)) {
        Ok(w) => w,
        Err((col, row)) => return hit(map, col, row, 0.0),
    };
    walker.finish(map, &GridView::new(map), jumps, max_range)
}

/// Exact cell-by-cell ray cast: distance to the first obstacle cell (the map
/// border included) along unit direction `dir`, or `max_range`.
pub fn cast_ray_dda(map: &OccupancyGrid, origin: Point, dir: Vector, max_range: f64) -> RayHit {
    cast(map, origin, dir, max_range, false)
}

/// The same cast, leaping through open space on the distance field; returns
/// exactly what [`cast_ray_dda`] returns.
pub fn cast_ray_marching(map: &OccupancyGrid, origin: Point, dir: Vector, max_range: f64) -> RayHit {
    cast(map, origin, dir, max_range, true)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::heading_vector;
    use crate::maxrange::tests::room;
    use core::f64::consts::PI;

    #[test]
    fn ray_toward_a_wall_measures_the_known_distance() {
        // The wall's left face is at x = 70; from x = 20.25 that is 49.75.
        let m = room();
        let o = Point::new(20.25, 30.5);
        for f in [cast_ray_dda, cast_ray_marching] {
            let h = f(&m, o, Vector::new(1.0, 0.0), 150.0);
            assert_eq!(h.distance, 49.75);
            assert_eq!(h.cell, Some((70, 29)));
            // Toward the left border at x = 0.
            let h = f(&m, o, Vector::new(-1.0, 0.0), 150.0);
            assert_eq!(h.distance, 20.25);
            // Out of range.
            let h = f(&m, o, Vector::new(1.0, 0.0), 30.0);
            assert_eq!((h.distance, h.cell), (30.0, None));
        }
        // At 60° the ray meets x = 70 after 49.75 / cos 60° = 99.5, but the
        // top border y = 60 first: (60 − 30.5) / sin 60°.
        let d = heading_vector(PI / 3.0);
        let h = cast_ray_dda(&m, o, d, 150.0);
        assert!((h.distance - 29.5 / (PI / 3.0).sin()).abs() < 1e-9);
    }
}
