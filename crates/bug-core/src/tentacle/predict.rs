//! What driving along a tentacle would bring: the free length before the
//! body meets a sensed point, and the arc length until the antenna clears.
//!
//! Entry points: [`predict`], [`predict_local`], [`free_length_local`] and
//! the [`TentaclePrediction`] they give.
//!
//! Speed: a point can only enter the body (or antenna) along an arc of
//! radius r at those sample angles where its distance to the circle's
//! centre and its bearing fit the rectangle, so each point is tested only
//! at the few samples its polar coordinates allow (a superset, widened by
//! one sample); the tests themselves are the exact rectangle tests on the
//! stored sample poses, so the predictions are bit for bit those of testing
//! every sample against every point.

use alloc::vec::Vec;
use core::f64::consts::{PI, TAU};

use super::{Tentacle, TentacleSet};
use crate::antenna::AntennaShape;
use crate::collision::Body;
use crate::geom::{Point, Pose};

/// What driving along one tentacle would bring.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TentaclePrediction {
    /// Arc length the body can drive before it would overlap a sensed
    /// obstacle point (the whole tentacle length when it never does).
    pub free_length: f64,
    /// Arc length after which the antenna no longer holds any sensed point,
    /// if that happens within the free length (the patent's time to clear).
    pub clear_distance: Option<f64>,
}

/// Predicts every tentacle of `set` from the car's `pose`, the sensed points
/// (world frame), the antenna whose clearing ends a turn, and the body.
pub fn predict(
    pose: &Pose,
    points: &[Point],
    set: &TentacleSet,
    antenna: &AntennaShape,
    body: &Body,
) -> Vec<TentaclePrediction> {
    // Only points the body or antenna could reach along a tentacle matter.
    let reach = set.length + body.half_diagonal() + antenna_reach(antenna);
    let local: Vec<Point> = points
        .iter()
        .map(|&p| pose.to_local(p))
        .filter(|p| p.x * p.x + p.y * p.y <= reach * reach)
        .collect();
    set.tentacles
        .iter()
        .map(|t| predict_local(&local, t, set.spacing, set.length, antenna, body))
        .collect()
}

/// Predicts one tentacle (`spacing` between its samples, `length` long)
/// from points already in the car frame: the free length of `body` and the
/// arc length after which `antenna` holds none of the points.
pub fn predict_local(
    local: &[Point],
    tentacle: &Tentacle,
    spacing: f64,
    length: f64,
    antenna: &AntennaShape,
    body: &Body,
) -> TentaclePrediction {
    let samples = &tentacle.samples;
    let circle = Circle::new(tentacle, spacing, samples.len());
    let hit = first_body_hit(local, tentacle, &circle, body);
    let free_length = free_of(hit, samples.len(), spacing, length);
    let mut ranges = [(0usize, 0usize); 4];
    let origin = Pose::new(0.0, 0.0, 0.0);
    if !local.iter().any(|&p| antenna.contains_local(origin.to_local(p))) {
        return TentaclePrediction {
            free_length,
            clear_distance: Some(0.0),
        };
    }
    // Which samples before the body's hit still hold a point in the antenna.
    let (ay0, ay1) = antenna_y_range(antenna);
    let mut held = alloc::vec![false; hit];
    let mut frames = Frames::new(samples);
    for &p in local {
        let count = circle.candidates(p, ay0, ay1, &mut ranges);
        for &(i0, i1) in &ranges[..count] {
            for (i, h) in held.iter_mut().enumerate().take((i1 + 1).min(hit)).skip(i0) {
                if !*h && antenna.contains_local(frames.sample_local(i, p)) {
                    *h = true;
                }
            }
        }
    }
    TentaclePrediction {
        free_length,
        clear_distance: held.iter().position(|h| !h).map(|i| spacing * (i + 1) as f64),
    }
}

/// The arc length `body` can drive along `tentacle` (samples `spacing`
/// apart, `length` long) before it holds one of the car-frame points: the
/// [`TentaclePrediction::free_length`] alone, without the antenna.
pub fn free_length_local(local: &[Point], tentacle: &Tentacle, spacing: f64, length: f64, body: &Body) -> f64 {
    let n = tentacle.samples.len();
    let hit = first_body_hit(local, tentacle, &Circle::new(tentacle, spacing, n), body);
    free_of(hit, n, spacing, length)
}

fn free_of(hit: usize, n: usize, spacing: f64, length: f64) -> f64 {
    if hit < n { spacing * hit as f64 } else { length }
}

/// Index of the first sample at which `body` holds a point (the sample
/// count when none does).
fn first_body_hit(local: &[Point], tentacle: &Tentacle, circle: &Circle, body: &Body) -> usize {
    let mut frames = Frames::new(&tentacle.samples);
    let hw = body.width / 2.0;
    let mut hit = tentacle.samples.len();
    let mut ranges = [(0usize, 0usize); 4];
    for &p in local {
        let count = circle.candidates(p, -hw, hw, &mut ranges);
        for &(i0, i1) in &ranges[..count] {
            // Only samples before the first hit so far can lower it.
            for i in i0..(i1 + 1).min(hit) {
                if body.contains_local(frames.sample_local(i, p)) {
                    hit = i;
                    break;
                }
            }
        }
    }
    hit
}

/// The sample poses with their sines and cosines computed once, on first
/// use: [`Frames::to_local`] is [`Pose::to_local`] to the bit.
struct Frames<'a> {
    samples: &'a [Pose],
    trig: Vec<Option<(f64, f64)>>,
}

impl<'a> Frames<'a> {
    fn new(samples: &'a [Pose]) -> Self {
        Self {
            samples,
            trig: alloc::vec![None; samples.len()],
        }
    }

    fn sample_local(&mut self, i: usize, world: Point) -> Point {
        let pose = &self.samples[i];
        let (s, c) = *self.trig[i].get_or_insert_with(|| (libm::sin(pose.theta), libm::cos(pose.theta)));
        let dx = world.x - pose.x;
        let dy = world.y - pose.y;
        Point::new(c * dx + s * dy, -s * dx + c * dy)
    }
}

/// A tentacle seen from its circle's centre, to find the samples at which a
/// point can lie in a car-frame band y ∈ [y0, y1].
///
/// Mirrored to a left turn (centre (0, r)), a point at distance ρ and
/// bearing ψ from the centre sits, in the car frame at turn angle φ, at
/// (ρ·cos δ, r − ρ·sin δ) with δ = φ − ψ; inside the band only when
/// sin δ ∈ [(r − y1)/ρ, (r − y0)/ρ].
struct Circle {
    /// +1 left, −1 right: right turns are mirrored onto left ones.
    sign: f64,
    radius: f64,
    /// Turn angle between samples; sample i is at (i + 1)·`dphi`.
    dphi: f64,
    n: usize,
    /// Test every sample (degenerate radius or more than a full circle).
    all: bool,
}

impl Circle {
    fn new(t: &Tentacle, spacing: f64, n: usize) -> Self {
        let dphi = spacing / t.radius;
        let all = !(t.radius.is_finite() && t.radius > 0.0 && dphi > 1e-12 && dphi * n as f64 <= PI);
        Self {
            sign: t.side.sign(),
            radius: t.radius,
            dphi,
            n,
            all,
        }
    }

    /// Writes into `out` the inclusive sample ranges at which `p` may lie in
    /// the band y ∈ [y0, y1] (unmirrored car frame) and returns how many.
    fn candidates(&self, p: Point, y0: f64, y1: f64, out: &mut [(usize, usize); 4]) -> usize {
        if self.n == 0 {
            return 0;
        }
        if self.all {
            out[0] = (0, self.n - 1);
            return 1;
        }
        // Mirror a right turn: y → −y swaps and negates the band.
        let (py, b0, b1) = if self.sign > 0.0 {
            (p.y, y0, y1)
        } else {
            (-p.y, -y1, -y0)
        };
        let (qx, qy) = (p.x, py - self.radius);
        let rho = libm::sqrt(qx * qx + qy * qy);
        if rho < 1e-9 {
            out[0] = (0, self.n - 1);
            return 1;
        }
        let lo = (self.radius - b1) / rho - 1e-9;
        let hi = (self.radius - b0) / rho + 1e-9;
        if lo > 1.0 || hi < -1.0 {
            return 0;
        }
        let (a, b) = (libm::asin(lo.max(-1.0)), libm::asin(hi.min(1.0)));
        let psi = libm::atan2(qy, qx);
        let span = self.dphi * self.n as f64;
        let mut count = 0;
        for (u, v) in [(psi + a, psi + b), (psi + PI - b, psi + PI - a)] {
            // The shifts by whole turns that meet the tentacle's angles [0, span].
            let k0 = libm::ceil(-v / TAU) as i64;
            let k1 = libm::floor((span - u) / TAU) as i64;
            for k in k0..=k1 {
                let shift = TAU * k as f64;
                let i0 = libm::floor((u + shift) / self.dphi) as i64 - 2;
                let i1 = libm::ceil((v + shift) / self.dphi) as i64;
                let (i0, i1) = (i0.max(0), i1.min(self.n as i64 - 1));
                if i0 <= i1 && count < out.len() {
                    out[count] = (i0 as usize, i1 as usize);
                    count += 1;
                }
            }
        }
        count
    }
}

/// The y-extent of an antenna in the car frame.
fn antenna_y_range(shape: &AntennaShape) -> (f64, f64) {
    match *shape {
        AntennaShape::FrontHalfDisc { radius } => (-radius, radius),
        AntennaShape::Rectangle { y_min, y_max, .. } => (y_min, y_max),
    }
}

fn antenna_reach(shape: &AntennaShape) -> f64 {
    match *shape {
        AntennaShape::FrontHalfDisc { radius } => radius,
        AntennaShape::Rectangle {
            x_min,
            x_max,
            y_min,
            y_max,
        } => {
            let (x, y) = (x_min.abs().max(x_max.abs()), y_min.abs().max(y_max.abs()));
            libm::sqrt(x * x + y * y)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::Side;
    use proptest::prelude::*;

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

    proptest! {
        #[test]
        fn pruned_prediction_equals_testing_every_sample(
            pts in proptest::collection::vec((-40.0f64..160.0, -150.0f64..150.0), 0..40),
            on_grid in any::<bool>(),
            radius in 20.0f64..400.0,
            spacing in 0.5f64..4.0,
            length in 30.0f64..260.0,
            width in 26.0f64..60.0,
        ) {
            // Points on a coarse grid land on rectangle edges, the hardest case.
            let local: Vec<Point> = pts
                .iter()
                .map(|&(x, y)| if on_grid { Point::new(x.round(), y.round()) } else { Point::new(x, y) })
                .collect();
            let body = Body::new(30.0, 24.0);
            for antenna in [AntennaShape::front_rectangle(65.0, width), AntennaShape::FrontHalfDisc { radius: 26.0 }] {
                for side in [Side::Left, Side::Right] {
                    let t = Tentacle::new(side, radius, length, spacing);
                    prop_assert_eq!(
                        predict_local(&local, &t, spacing, length, &antenna, &body),
                        reference(&local, &t, spacing, length, &antenna, &body)
                    );
                }
            }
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
}
