//! The tentacle block's predictions against their definition — every
//! sample against every point — for both ways of naming candidates (the
//! swept region and the polar one), and by hand.

extern crate alloc;

use alloc::vec::Vec;

use proptest::prelude::*;

use super::swept::antenna_bounds;
use super::{Tentacle, TentaclePrediction, TentacleSet, free_length_local, predict, predict_local};
use crate::antenna::AntennaShape;
use crate::collision::Body;
use crate::geom::{Point, Pose, Side};

/// The prediction by its definition: every sample against every point.
fn reference(
    local: &[Point],
    t: &Tentacle,
    spacing: f64,
    length: f64,
    a: &AntennaShape,
    b: &Body,
) -> TentaclePrediction {
    let holds = |s: &Pose| local.iter().any(|&p| a.contains_local(s.to_local(p)));
    let mut clear = (!holds(&Pose::new(0.0, 0.0, 0.0))).then_some(0.0);
    let mut free = length;
    for (i, s) in t.samples.iter().enumerate() {
        if local.iter().any(|&p| b.contains_local(s.to_local(p))) {
            free = spacing * i as f64;
            break;
        }
        if clear.is_none() && !holds(s) {
            clear = Some(spacing * (i + 1) as f64);
        }
    }
    TentaclePrediction {
        free_length: free,
        clear_distance: clear,
    }
}

#[test]
fn prediction_matches_hand_computation() {
    // Car at the origin heading +X; one obstacle point straight ahead at
    // (40, 0). Straight-ish tentacles hit it with the body front
    // (half-length 15): a left arc of radius r reaches local y = r(1 −
    // cos φ) at x = r sin φ; the body hits when the point enters the
    // 30 × 24 rectangle at the sample pose.
    let body = Body::new(30.0, 24.0);
    let set = TentacleSet::new(60.0, 1.3, 1, 60.0, 1.0);
    let antenna = AntennaShape::front_rectangle(65.0, 32.0);
    let p = predict(
        &Pose::new(0.0, 0.0, 0.0),
        &[Point::new(40.0, 0.0)],
        &set,
        &antenna,
        &body,
    );
    // Hand computation for the left tentacle, radius 60: find the first
    // arc length s (step 1) at which the point (40, 0) is inside the
    // body at pose_at(s); the antenna holds it at s = 0.
    let mut free = 60.0;
    for i in 1..=60 {
        let s = f64::from(i);
        let phi = s / 60.0;
        let (cx, cy) = (60.0 * phi.sin(), 60.0 * (1.0 - phi.cos()));
        let (dx, dy) = (40.0 - cx, 0.0 - cy);
        let lx = phi.cos() * dx + phi.sin() * dy;
        let ly = -phi.sin() * dx + phi.cos() * dy;
        if lx.abs() < 15.0 && ly.abs() < 12.0 {
            free = s - 1.0;
            break;
        }
    }
    assert!((p[0].free_length - free).abs() < 1e-9, "{} vs {free}", p[0].free_length);
    assert!(free < 60.0, "the left tentacle does meet the point");
    // Antenna: the point leaves Drecs (y within ±16) when ly < −16.
    let mut clear = None;
    for i in 1..=(free as i32) {
        let s = f64::from(i);
        let phi = s / 60.0;
        let (cx, cy) = (60.0 * phi.sin(), 60.0 * (1.0 - phi.cos()));
        let (dx, dy) = (40.0 - cx, 0.0 - cy);
        let lx = phi.cos() * dx + phi.sin() * dy;
        let ly = -phi.sin() * dx + phi.cos() * dy;
        if !((0.0..=65.0).contains(&lx) && ly.abs() <= 16.0) {
            clear = Some(s);
            break;
        }
    }
    assert_eq!(p[0].clear_distance, clear);
    // The right tentacle is the mirror image.
    assert_eq!(p[0], p[1]);
}

/// Points on the edges of `shape`'s box at some samples of `t`, in the car
/// frame: where rounding decides whether the shape holds them.
fn edge_points(t: &Tentacle, shape: [f64; 4], picks: &[(usize, usize, f64)]) -> Vec<Point> {
    let n = t.samples.len();
    picks
        .iter()
        .filter(|_| n > 0)
        .map(|&(k, edge, u)| {
            let [x0, x1, y0, y1] = shape;
            let (x, y) = match edge {
                0 => (x0 + u * (x1 - x0), y0),
                1 => (x0 + u * (x1 - x0), y1),
                2 => (x0, y0 + u * (y1 - y0)),
                _ => (x1, y0 + u * (y1 - y0)),
            };
            t.samples[k % n].to_world(Point::new(x, y))
        })
        .collect()
}

proptest! {
    #[test]
    fn the_swept_region_gives_what_testing_every_sample_gives(
        pts in proptest::collection::vec((-80.0f64..260.0, -260.0f64..260.0), 0..60),
        picks in proptest::collection::vec((0usize..1000, 0usize..4, 0.0f64..=1.0), 0..16),
        on_grid in any::<bool>(),
        radius in 1.0f64..600.0,
        spacing in 0.3f64..6.0,
        length in 5.0f64..300.0,
        (body_length, body_width) in (1.0f64..70.0, 1.0f64..70.0),
        (antenna_length, antenna_width, disc) in (1.0f64..120.0, 1.0f64..90.0, any::<bool>()),
        left in any::<bool>(),
    ) {
        let side = if left { Side::Left } else { Side::Right };
        let body = Body::new(body_length, body_width);
        let antenna = if disc {
            AntennaShape::FrontHalfDisc { radius: antenna_width }
        } else {
            AntennaShape::front_rectangle(antenna_length, antenna_width)
        };
        let fresh = Tentacle::new(side, radius, length, spacing);
        let hl = body_length / 2.0;
        let hw = body_width / 2.0;
        let mut local: Vec<Point> = pts
            .iter()
            .map(|&(x, y)| if on_grid { Point::new(x.round(), y.round()) } else { Point::new(x, y) })
            .collect();
        local.extend(edge_points(&fresh, [-hl, hl, -hw, hw], &picks));
        local.extend(edge_points(&fresh, antenna_bounds(&antenna), &picks));
        let want = reference(&local, &fresh, spacing, length, &antenna, &body);
        // Without a swept region: the polar candidates.
        prop_assert_eq!(predict_local(&local, &fresh, spacing, length, &antenna, &body), want);
        let set = alone(&fresh, spacing, length);
        prop_assert!(set.swept(&body, &antenna).is_some(), "finite tentacles get a region");
        let swept = &set.tentacles[0];
        prop_assert_eq!(predict_local(&local, swept, spacing, length, &antenna, &body), want);
        prop_assert_eq!(free_length_local(&local, swept, spacing, length, &body), want.free_length);
        // Another body or antenna than the region's: the polar candidates again.
        let other = Body::new(body_length + 1.0, body_width);
        prop_assert_eq!(
            free_length_local(&local, swept, spacing, length, &other),
            reference(&local, &fresh, spacing, length, &antenna, &other).free_length
        );
        let wider = AntennaShape::front_rectangle(antenna_length, antenna_width + 1.0);
        prop_assert_eq!(
            predict_local(&local, swept, spacing, length, &wider, &body),
            reference(&local, &fresh, spacing, length, &wider, &body)
        );
    }

    #[test]
    fn predict_gives_each_tentacle_what_testing_every_sample_gives(
        pts in proptest::collection::vec((-200.0f64..200.0, -200.0f64..200.0), 0..80),
        (x, y, theta) in (-50.0f64..50.0, -50.0f64..50.0, -4.0f64..4.0),
        (min_radius, rho, per_side) in (20.0f64..200.0, 1.0f64..2.0, 1u32..5),
        (length, spacing) in (10.0f64..200.0, 0.5f64..5.0),
    ) {
        let pose = Pose::new(x, y, theta);
        let world: Vec<Point> = pts.iter().map(|&(a, b)| Point::new(a, b)).collect();
        let local: Vec<Point> = world.iter().map(|&p| pose.to_local(p)).collect();
        let set = TentacleSet::new(min_radius, rho, per_side, length, spacing);
        let body = Body::new(31.0, 25.0);
        let antenna = AntennaShape::front_rectangle(65.0, 38.0);
        // Twice: the first call builds the regions, the second uses them.
        for _ in 0..2 {
            let got = predict(&pose, &world, &set, &antenna, &body);
            for (g, t) in got.iter().zip(&set.tentacles) {
                prop_assert_eq!(*g, reference(&local, t, spacing, length, &antenna, &body));
            }
        }
    }
}

/// A set of one tentacle (a copy of `t`).
fn alone(t: &Tentacle, spacing: f64, length: f64) -> TentacleSet {
    TentacleSet {
        tentacles: alloc::vec![t.clone()],
        spacing,
        length,
    }
}

#[test]
fn a_tentacle_with_a_region_equals_its_copy_without() {
    let set = TentacleSet::new(60.0, 1.3, 2, 120.0, 2.0);
    let copy = set.clone();
    let (body, antenna) = (Body::new(31.0, 25.0), AntennaShape::front_rectangle(65.0, 38.0));
    assert!(set.swept(&body, &antenna).is_some());
    assert_eq!(set, copy);
    // The regions are kept for the shapes they were built for only.
    assert!(set.swept(&Body::new(30.0, 24.0), &antenna).is_none());
    // A set mixing tentacles of two sets predicts each on its own.
    let mut mixed = copy.clone();
    assert!(copy.swept(&body, &antenna).is_some());
    mixed.tentacles[1] = set.tentacles[1].clone();
    assert!(mixed.swept(&body, &antenna).is_none());
    let pose = Pose::new(3.0, -2.0, 0.4);
    let world = [Point::new(40.0, 10.0), Point::new(60.0, -30.0), Point::new(20.0, 14.0)];
    assert_eq!(
        predict(&pose, &world, &mixed, &antenna, &body),
        predict(&pose, &world, &set, &antenna, &body)
    );
}

#[test]
fn a_degenerate_tentacle_gets_no_region_and_still_predicts() {
    // Radius 0: every sample pose is NaN, and no point is ever held.
    let t = Tentacle::new(Side::Right, 0.0, 10.0, 1.0);
    let body = Body::new(30.0, 24.0);
    let antenna = AntennaShape::front_rectangle(65.0, 38.0);
    let set = alone(&t, 1.0, 10.0);
    assert!(set.swept(&body, &antenna).is_none());
    let local = [Point::new(5.0, 0.0)];
    assert_eq!(
        predict_local(&local, &set.tentacles[0], 1.0, 10.0, &antenna, &body),
        reference(&local, &t, 1.0, 10.0, &antenna, &body)
    );
}
