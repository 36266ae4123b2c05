//! A fan of rays from one origin, as the sensor casts a scan.
//!
//! Entry point: [`cast_fan_marching`]: every ray gives exactly what
//! [`cast_ray_marching`](super::cast_ray_marching) gives, the rays only
//! interleaved so the processor overlaps their dependent loads.

use alloc::vec::Vec;

use crate::geom::{Point, Vector};
use crate::map::OccupancyGrid;

use super::RayHit;
use super::walk::{GridRay, GridView, Walker, ended, hit, miss};

/// Rays walked side by side by [`cast_fan_marching`]: enough independent
/// work to hide the latency of one ray's leap-load-leap chain.
const LANES: usize = 4;

/// [`cast_ray_marching`](super::cast_ray_marching) for many rays from one origin, into `out` (cleared
/// first) in the order of `dirs`. Each ray gives exactly what the single
/// cast gives; the rays are only interleaved, four at a time, so that
/// the processor overlaps their dependent loads.
pub fn cast_fan_marching(map: &OccupancyGrid, origin: Point, dirs: &[Vector], max_range: f64, out: &mut Vec<RayHit>) {
    out.clear();
    let first = GridRay::new(map, origin, Vector::new(1.0, 0.0), max_range);
    let base = match Walker::start(map, first) {
        Ok(w) => w,
        Err((col, row)) => {
            // Every ray starts in the obstacle.
            out.resize(dirs.len(), hit(map, col, row, 0.0));
            return;
        }
    };
    out.resize(dirs.len(), miss(max_range));
    let g = GridView::new(map);
    // The first leap is the same for every ray: taken once here (0 + r is
    // r, so the bits match a single cast's).
    let r0 = f64::from(g.leap[base.idx]);
    let launch = |k: usize| {
        let mut w = base.toward(dirs[k]);
        if r0 > 0.0 && r0 <= w.ray.t_max {
            w.t_here = r0;
            w.locate(&g);
        }
        w
    };
    if dirs.len() < LANES {
        for (k, h) in out.iter_mut().enumerate() {
            *h = launch(k).finish(map, &g, true, max_range);
        }
        return;
    }
    let mut ids: [usize; LANES] = core::array::from_fn(|k| k);
    let mut lanes: [Walker; LANES] = core::array::from_fn(launch);
    let mut next = LANES;
    // Steady state: every lane busy, a finished ray replaced at once.
    while next < dirs.len() {
        for (id, lane) in ids.iter_mut().zip(&mut lanes) {
            if let Some(h) = ended(map, &lane.advance(&g, true), max_range) {
                out[*id] = h;
                if next < dirs.len() {
                    (*id, *lane) = (next, launch(next));
                    next += 1;
                } else {
                    *id = usize::MAX;
                }
            }
        }
    }
    // Drain the last rays.
    for (id, lane) in ids.iter().zip(&mut lanes) {
        if *id != usize::MAX {
            out[*id] = lane.finish(map, &g, true, max_range);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::maxrange::tests::room;
    use crate::maxrange::{cast_ray_dda, cast_ray_marching};
    use core::f64::consts::PI;

    #[test]
    fn rays_from_a_cell_corner_end_and_agree_with_the_cell_walk() {
        // Leaps from an integer origin along (almost) an axis land exactly on
        // cell sides, where the cheap floor may pick the cell behind: the
        // walk must still end, at the exact cell walk's hit.
        let m = room();
        let o = Point::new(20.0, 30.0);
        let (s_inc, c_inc) = (libm::sin(PI / 180.0), libm::cos(PI / 180.0));
        let mut dirs = alloc::vec![Vector::new(1.0, 0.0)];
        for _ in 1..360 {
            let d = dirs[dirs.len() - 1];
            dirs.push(Vector::new(c_inc * d.x - s_inc * d.y, s_inc * d.x + c_inc * d.y));
        }
        dirs.push(Vector::new(6.123_233_995_736_766e-17, -1.0));
        let mut fan = Vec::new();
        cast_fan_marching(&m, o, &dirs, 150.0, &mut fan);
        for (h, &d) in fan.iter().zip(&dirs) {
            let exact = cast_ray_dda(&m, o, d, 150.0);
            assert_eq!(*h, exact, "{d:?}");
            assert_eq!(cast_ray_marching(&m, o, d, 150.0), exact, "{d:?}");
        }
        // Straight down from y = 30 meets the bottom border after 30.
        assert_eq!(fan[360].distance, 30.0);
    }
}
