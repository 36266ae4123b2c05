//! Turn-path prediction block (转弯路径预测): tentacles, the candidate arcs a
//! car-like vehicle may drive, and what happens along each.
//!
//! Entry points: [`TentacleSet`], [`predict`], [`TentaclePrediction`].
//! After von Hundelshausen et al., "Driving with tentacles" (J. Field
//! Robotics 25(9), 2008): each tentacle is a circular arc from the reference
//! point, stored as sample poses. Radii are r_k = R_min·ρ^k, k = 0 … n−1, on
//! each side (left and right symmetric), so a larger ρ spreads the radii out
//! and pulls the outer tentacles toward straight ahead.

use alloc::vec::Vec;

use crate::antenna::AntennaShape;
use crate::collision::Body;
use crate::geom::{Point, Pose, Side};
use crate::params::Params;

/// One candidate turning path, in the car frame.
#[derive(Debug, Clone, PartialEq)]
pub struct Tentacle {
    /// Turning side.
    pub side: Side,
    /// Circle radius.
    pub radius: f64,
    /// Poses along the arc in the car frame at arc lengths `spacing`,
    /// 2·`spacing`, … up to the tentacle length.
    pub samples: Vec<Pose>,
}

impl Tentacle {
    /// Car-frame pose after an arc length `s` along this tentacle.
    pub fn pose_at(side: Side, radius: f64, s: f64) -> Pose {
        let r = side.sign() * radius;
        let phi = s / r;
        Pose::new(r * libm::sin(phi), r * (1.0 - libm::cos(phi)), phi)
    }

    /// The sample poses mapped into the world from the car's `pose`.
    pub fn world_points(&self, pose: &Pose) -> Vec<Point> {
        let mut pts = Vec::with_capacity(self.samples.len() + 1);
        pts.push(pose.position());
        pts.extend(self.samples.iter().map(|s| pose.to_world(s.position())));
        pts
    }
}

/// A symmetric tentacle set: `per_side` left tentacles, then as many right.
#[derive(Debug, Clone, PartialEq)]
pub struct TentacleSet {
    /// Left tentacles (tightest first), then right tentacles (tightest first).
    pub tentacles: Vec<Tentacle>,
    /// Arc length between samples.
    pub spacing: f64,
    /// Arc length of every tentacle.
    pub length: f64,
}

impl TentacleSet {
    /// Radius of tentacle `k` on either side: R_min·ρ^k.
    pub fn radius(min_radius: f64, rho: f64, k: u32) -> f64 {
        min_radius * libm::pow(rho, f64::from(k))
    }

    /// Builds the set. `spacing` must be positive and ≤ `length`.
    pub fn new(min_radius: f64, rho: f64, per_side: u32, length: f64, spacing: f64) -> Self {
        let count = if spacing > 0.0 && length.is_finite() {
            (libm::floor(length / spacing) as usize).min(100_000)
        } else {
            0
        };
        let mut tentacles = Vec::with_capacity(2 * per_side as usize);
        for side in [Side::Left, Side::Right] {
            for k in 0..per_side {
                let radius = Self::radius(min_radius, rho, k);
                let samples = (1..=count)
                    .map(|i| Tentacle::pose_at(side, radius, spacing * i as f64))
                    .collect();
                tentacles.push(Tentacle { side, radius, samples });
            }
        }
        Self {
            tentacles,
            spacing,
            length,
        }
    }

    /// The set described by a run's parameters.
    pub fn from_params(p: &Params) -> Self {
        Self::new(
            p.min_turn_radius,
            p.rho,
            p.tentacles_per_side,
            p.tentacle_length,
            p.tentacle_spacing,
        )
    }

    /// Index of tentacle `k` (0 = tightest) on `side`.
    pub fn index(&self, side: Side, k: usize) -> usize {
        let per_side = self.tentacles.len() / 2;
        match side {
            Side::Left => k,
            Side::Right => per_side + k,
        }
    }
}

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
    let antenna_holds_at = |s: &Pose| local.iter().any(|&p| antenna.contains_local(s.to_local(p)));
    let body_hits_at = |s: &Pose| local.iter().any(|&p| body.contains_local(s.to_local(p)));
    set.tentacles
        .iter()
        .map(|t| {
            let mut clear = if antenna_holds_at(&Pose::new(0.0, 0.0, 0.0)) {
                None
            } else {
                Some(0.0)
            };
            let mut free = set.length;
            for (i, s) in t.samples.iter().enumerate() {
                let arc = set.spacing * (i + 1) as f64;
                if body_hits_at(s) {
                    free = set.spacing * i as f64;
                    break;
                }
                if clear.is_none() && !antenna_holds_at(s) {
                    clear = Some(arc);
                }
            }
            TentaclePrediction {
                free_length: free,
                clear_distance: clear,
            }
        })
        .collect()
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

    #[test]
    fn radii_follow_rho_powers() {
        let set = TentacleSet::new(60.0, 1.3, 4, 120.0, 2.0);
        let expected = [60.0, 78.0, 101.4, 131.82];
        for (k, e) in expected.iter().enumerate() {
            assert!((set.tentacles[k].radius - e).abs() < 1e-9);
            assert!((set.tentacles[4 + k].radius - e).abs() < 1e-9);
            assert_eq!(set.tentacles[k].side, Side::Left);
            assert_eq!(set.tentacles[4 + k].side, Side::Right);
        }
        assert_eq!(set.tentacles[0].samples.len(), 60);
    }

    #[test]
    fn samples_lie_on_their_circle() {
        let set = TentacleSet::new(60.0, 1.3, 2, 120.0, 2.0);
        for t in &set.tentacles {
            let centre = Point::new(0.0, t.side.sign() * t.radius);
            for s in &t.samples {
                let d = ((s.x - centre.x).powi(2) + (s.y - centre.y).powi(2)).sqrt();
                assert!((d - t.radius).abs() < 1e-9);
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
