//! Property tests of the blocks: the two ray casters agree, no block panics
//! on random poses and maps, and the drive block never moves farther than
//! one step.

use bug_core::antenna::{Antenna, AntennaShape, detect};
use bug_core::collision::{Body, body_clearance, body_collides};
use bug_core::drive::{DriveLimits, Motion, drive};
use bug_core::geom::{Point, Pose, Side, Vector, heading_vector};
use bug_core::map::OccupancyGrid;
use bug_core::maxrange::{SensorSpec, cast_fan_marching, cast_ray_dda, cast_ray_marching, scan};
use bug_core::tentacle::{TentacleSet, predict};
use proptest::prelude::*;

/// A random map: `w` × `h` cells with rectangles and scattered cells.
fn arb_map() -> impl Strategy<Value = OccupancyGrid> {
    (
        8u32..90,
        8u32..90,
        0.25f64..3.0,
        prop::collection::vec((0u32..90, 0u32..90, 1u32..20, 1u32..20), 0..12),
    )
        .prop_flat_map(|(w, h, s, rects)| {
            let n = (w * h) as usize;
            (
                Just((w, h, s, rects)),
                prop::collection::vec(prop::bool::weighted(0.03), n),
            )
        })
        .prop_map(|((w, h, s, rects), speckle)| {
            let mut m = OccupancyGrid::from_cells(w, h, s, Vector::new(-3.5, 2.0), speckle).expect("valid");
            m.edit(|e| {
                for (c, r, dw, dh) in rects {
                    e.fill_rect(i64::from(c), i64::from(r), i64::from(c + dw), i64::from(r + dh), true);
                }
            });
            m
        })
}

fn inside(map: &OccupancyGrid, fx: f64, fy: f64) -> Point {
    Point::new(
        map.origin().x + fx * map.world_width(),
        map.origin().y + fy * map.world_height(),
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn marching_and_dda_return_the_same_hits(
        map in arb_map(),
        fx in 0.0f64..1.0, fy in 0.0f64..1.0,
        angles in prop::collection::vec(-4.0f64..4.0, 1..40),
        range in 1.0f64..200.0,
    ) {
        let o = inside(&map, fx, fy);
        for a in angles {
            let d = heading_vector(a);
            let exact = cast_ray_dda(&map, o, d, range);
            let fast = cast_ray_marching(&map, o, d, range);
            prop_assert_eq!(exact, fast, "origin {:?} angle {}", o, a);
            prop_assert!(exact.distance >= 0.0 && exact.distance <= range);
        }
    }

    #[test]
    fn a_fan_of_rays_returns_what_each_ray_alone_returns(
        map in arb_map(),
        fx in 0.0f64..1.0, fy in 0.0f64..1.0,
        angles in prop::collection::vec(-4.0f64..4.0, 0..60),
        range in 1.0f64..200.0,
    ) {
        // Origins anywhere, obstacle cells included (every ray then hits at 0).
        let o = inside(&map, fx, fy);
        let dirs: Vec<_> = angles.iter().map(|&a| heading_vector(a)).collect();
        let mut fan = Vec::new();
        cast_fan_marching(&map, o, &dirs, range, &mut fan);
        prop_assert_eq!(fan.len(), dirs.len());
        for (h, d) in fan.iter().zip(&dirs) {
            prop_assert_eq!(*h, cast_ray_dda(&map, o, *d, range), "origin {:?} dir {:?}", o, d);
        }
    }

    #[test]
    fn blocks_do_not_panic_on_random_poses_and_maps(
        map in arb_map(),
        x in -50.0f64..300.0, y in -50.0f64..300.0, theta in -10.0f64..10.0,
        length in 0.5f64..40.0, width in 0.5f64..30.0,
    ) {
        let pose = Pose::new(x, y, theta);
        let body = Body::new(length, width);
        let _ = body_collides(&pose, &body, &map);
        let c = body_clearance(&pose, &body, &map, 50.0);
        prop_assert!((0.0..=50.0).contains(&c));
        let spec = SensorSpec { range: 150.0, fov: 3.0, resolution: 0.05, noise: 0.0 };
        let s = scan(&pose, &spec, &map, None);
        prop_assert_eq!(s.ranges.len(), spec.ray_count());
        let antennae = [
            Antenna { name: "disc", shape: AntennaShape::FrontHalfDisc { radius: 24.0 } },
            Antenna { name: "rect", shape: AntennaShape::front_rectangle(65.0, 32.0) },
        ];
        let r = detect(&pose, &s.points, &antennae, &body);
        prop_assert_eq!(r.len(), 2);
        let set = TentacleSet::new(60.0, 1.3, 3, 60.0, 3.0);
        let p = predict(&pose, &s.points, &set, &antennae[1].shape, &body);
        prop_assert_eq!(p.len(), 6);
        for t in p {
            prop_assert!(t.free_length >= 0.0 && t.free_length <= 60.0);
        }
    }

    #[test]
    fn drive_never_moves_farther_than_one_step(
        x in -1e3f64..1e3, y in -1e3f64..1e3, theta in -7.0f64..7.0,
        step in 0.001f64..10.0, max_turn in 0.0001f64..1.0,
        amount in -100.0f64..100.0, radius in 0.01f64..1e4, left in any::<bool>(), kind in 0u8..4,
    ) {
        let pose = Pose::new(x, y, theta);
        let limits = DriveLimits { step, max_turn };
        let side = if left { Side::Left } else { Side::Right };
        let motion = match kind {
            0 => Motion::Stop,
            1 => Motion::Turn { angle: amount },
            2 => Motion::Straight { distance: amount },
            _ => Motion::Arc { side, radius, distance: amount },
        };
        let out = drive(&pose, motion, limits);
        let moved = ((out.pose.x - x).powi(2) + (out.pose.y - y).powi(2)).sqrt();
        prop_assert!(moved <= step * (1.0 + 1e-9), "moved {} > step {}", moved, step);
        prop_assert!(out.travelled <= step);
        let turned = bug_core::geom::wrap_angle(out.pose.theta - pose.theta).abs();
        match motion {
            Motion::Turn { .. } => prop_assert!(turned <= max_turn * (1.0 + 1e-9) && moved == 0.0),
            Motion::Arc { radius, .. } => prop_assert!(turned <= step / radius * (1.0 + 1e-9) + 1e-12),
            _ => prop_assert!(turned <= 1e-12),
        }
    }
}
