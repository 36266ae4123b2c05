//! Deterministic free poses on a map, for benchmarks and studies that must
//! cast from the same poses on every run and every machine.

use alloc::vec::Vec;

use super::OccupancyGrid;
use crate::geom::{Point, Pose};

impl OccupancyGrid {
    /// `n` poses whose reference point lies on a free cell, with headings
    /// in [−π, π), drawn from a 64-bit LCG seeded with `seed` (no RNG crate:
    /// the same list on every target). Returns fewer than `n` only when the
    /// map has no free cell.
    pub fn sample_free_poses(&self, n: usize, seed: u64) -> Vec<Pose> {
        let mut state = seed;
        let mut next = move || {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut poses = Vec::with_capacity(n);
        if self.cells().iter().all(|&c| c) {
            return poses;
        }
        while poses.len() < n {
            let p = Point::new(next() * self.world_width(), next() * self.world_height());
            if !self.is_occupied_at(p) {
                poses.push(Pose::new(p.x, p.y, (next() - 0.5) * core::f64::consts::TAU));
            }
        }
        poses
    }
}

#[cfg(test)]
mod tests {
    use crate::geom::Vector;
    use crate::map::OccupancyGrid;

    #[test]
    fn poses_lie_on_free_cells_and_repeat_with_the_seed() {
        let mut map = OccupancyGrid::new(20, 10, 1.0, Vector::zeros()).expect("map");
        // Only the right half is free: columns 10..20.
        map.edit(|e| e.fill_rect(0, 0, 9, 9, true));
        let poses = map.sample_free_poses(50, 7);
        assert_eq!(poses.len(), 50);
        assert!(
            poses
                .iter()
                .all(|p| p.x >= 10.0 && p.x < 20.0 && !map.is_occupied_at(p.position()))
        );
        assert_eq!(poses, map.sample_free_poses(50, 7));
        assert_ne!(poses, map.sample_free_poses(50, 8));
    }

    #[test]
    fn a_map_without_free_cells_gives_no_pose() {
        let mut map = OccupancyGrid::new(4, 4, 1.0, Vector::zeros()).expect("map");
        map.edit(|e| e.fill_rect(0, 0, 3, 3, true));
        assert!(map.sample_free_poses(3, 1).is_empty());
    }
}
