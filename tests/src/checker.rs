//! An independent check that no traced pose overlaps an obstacle.
//!
//! It does not reuse bug-core's collision block or parry: the car rectangle
//! is rasterised over the cells of its bounding box and each occupied cell
//! is tested against it with the separating-axis theorem, written here from
//! scratch. Overlap deeper than [`TOLERANCE`] is a failure; touching is not.

use bug_core::prelude::*;

/// Penetration depth that still counts as touching.
pub const TOLERANCE: f64 = 1e-6;

fn project(points: &[(f64, f64)], axis: (f64, f64)) -> (f64, f64) {
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for &(x, y) in points {
        let d = x * axis.0 + y * axis.1;
        lo = lo.min(d);
        hi = hi.max(d);
    }
    (lo, hi)
}

/// Whether two convex quadrilaterals overlap by more than [`TOLERANCE`].
fn overlaps(a: &[(f64, f64); 4], b: &[(f64, f64); 4]) -> bool {
    for poly in [a, b] {
        for i in 0..4 {
            let (p, q) = (poly[i], poly[(i + 1) % 4]);
            let (ex, ey) = (q.0 - p.0, q.1 - p.1);
            let len = (ex * ex + ey * ey).sqrt();
            let axis = (-ey / len, ex / len);
            let (a0, a1) = project(a, axis);
            let (b0, b1) = project(b, axis);
            if a1.min(b1) - a0.max(b0) <= TOLERANCE {
                return false;
            }
        }
    }
    true
}

/// The car's corners at `pose`.
pub fn car_corners(pose: &Pose, length: f64, width: f64) -> [(f64, f64); 4] {
    let (c, s) = (pose.theta.cos(), pose.theta.sin());
    let (hl, hw) = (length / 2.0, width / 2.0);
    [(hl, hw), (-hl, hw), (-hl, -hw), (hl, -hw)].map(|(x, y)| (pose.x + c * x - s * y, pose.y + s * x + c * y))
}

/// The first pose (index, cell) whose car rectangle overlaps an obstacle
/// cell or leaves the map, if any.
pub fn first_overlap(map: &OccupancyGrid, poses: &[Pose], length: f64, width: f64) -> Option<(usize, (i64, i64))> {
    let s = map.cell_size();
    let (ox, oy) = (map.origin().x, map.origin().y);
    let (w, h) = (i64::from(map.width()), i64::from(map.height()));
    for (k, pose) in poses.iter().enumerate() {
        let car = car_corners(pose, length, width);
        let (mut x0, mut x1, mut y0, mut y1) = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
        for &(x, y) in &car {
            x0 = x0.min(x);
            x1 = x1.max(x);
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
        let c0 = ((x0 - ox) / s).floor() as i64 - 1;
        let c1 = ((x1 - ox) / s).floor() as i64 + 1;
        let j0 = ((y0 - oy) / s).floor() as i64 - 1;
        let j1 = ((y1 - oy) / s).floor() as i64 + 1;
        for j in j0..=j1 {
            for c in c0..=c1 {
                let row = h - 1 - j;
                let blocked = c < 0 || row < 0 || c >= w || row >= h || map.cells()[(row * w + c) as usize];
                if !blocked {
                    continue;
                }
                let (cx, cy) = (ox + c as f64 * s, oy + j as f64 * s);
                let cell = [(cx, cy), (cx + s, cy), (cx + s, cy + s), (cx, cy + s)];
                if overlaps(&car, &cell) {
                    return Some((k, (c, row)));
                }
            }
        }
    }
    None
}

/// Panics with the first overlapping pose, if any.
pub fn assert_no_overlap(map: &OccupancyGrid, trace: &Trace, params: &Params) {
    let poses: Vec<Pose> = trace.rows.iter().map(|r| r.pose).collect();
    if let Some((k, cell)) = first_overlap(map, &poses, params.car_length, params.car_width) {
        let r = &trace.rows[k];
        panic!(
            "pose at step {} ({:.3}, {:.3}, {:.2}°) overlaps obstacle cell {:?}",
            r.step,
            r.pose.x,
            r.pose.y,
            r.pose.theta.to_degrees(),
            cell
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn checker_sees_overlap_and_touching() {
        let map = OccupancyGrid::from_text(&[
            "..........................................",
            "..........................................",
            "..........................................",
            "......................#...................",
            "..........................................",
        ])
        .expect("map");
        // Cell (22, 3): x ∈ [22, 23], y ∈ [1, 2]. A 4 × 2 car at (20, 1.5)
        // heading 0 spans x ∈ [18, 22]: touching only.
        assert_eq!(first_overlap(&map, &[Pose::new(20.0, 1.5, 0.0)], 4.0, 2.0), None);
        assert_eq!(
            first_overlap(&map, &[Pose::new(20.1, 1.5, 0.0)], 4.0, 2.0),
            Some((0, (22, 3)))
        );
        // Leaving the map counts.
        assert!(first_overlap(&map, &[Pose::new(1.0, 2.5, 0.0)], 4.0, 2.0).is_some());
    }
}
