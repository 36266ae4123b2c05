//! The tentacle set: arcs of radius R_min·ρ^k on each side, sampled along
//! their length.
//!
//! Entry points: [`TentacleSet`] (built from a run's [`Params`] by
//! [`TentacleSet::from_params`]) and its [`Tentacle`]s.

use alloc::sync::Arc;
use alloc::vec::Vec;
use core::cell::OnceCell;
use core::fmt;

use super::swept::Swept;
use crate::antenna::AntennaShape;
use crate::collision::Body;
use crate::geom::{Point, Pose, Side};
use crate::params::Params;

/// One candidate turning path, in the car frame.
///
/// The first [`super::predict`] with a set builds its tentacles' swept
/// regions for that body and antenna, and each tentacle keeps a share
/// (also in its clones); later predictions and [`super::free_length_local`]
/// with the same body use it. The region is built from `samples`: to
/// change a tentacle, build a new one.
#[derive(Clone)]
pub struct Tentacle {
    /// Turning side.
    pub side: Side,
    /// Circle radius.
    pub radius: f64,
    /// Poses along the arc in the car frame at arc lengths `spacing`,
    /// 2·`spacing`, … up to the tentacle length.
    pub samples: Vec<Pose>,
    /// The set's swept regions and this tentacle's index among them, once
    /// a prediction has needed them.
    swept: OnceCell<(Arc<Swept>, usize)>,
}

/// Tentacles are equal when their paths are: the kept swept region is a
/// cache of the samples.
impl PartialEq for Tentacle {
    fn eq(&self, other: &Self) -> bool {
        self.side == other.side && self.radius == other.radius && self.samples == other.samples
    }
}

impl fmt::Debug for Tentacle {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Tentacle")
            .field("side", &self.side)
            .field("radius", &self.radius)
            .field("samples", &self.samples)
            .finish_non_exhaustive()
    }
}

impl Tentacle {
    /// Car-frame pose after an arc length `s` along this tentacle.
    pub fn pose_at(side: Side, radius: f64, s: f64) -> Pose {
        let r = side.sign() * radius;
        let phi = s / r;
        Pose::new(r * libm::sin(phi), r * (1.0 - libm::cos(phi)), phi)
    }

    /// A tentacle of `radius` turning to `side`, sampled every `spacing` of
    /// arc length up to `length` (no samples when `spacing` is not positive).
    pub fn new(side: Side, radius: f64, length: f64, spacing: f64) -> Self {
        let samples = (1..=sample_count(length, spacing))
            .map(|i| Self::pose_at(side, radius, spacing * i as f64))
            .collect();
        Self {
            side,
            radius,
            samples,
            swept: OnceCell::new(),
        }
    }

    /// The kept swept region and this tentacle's index in it, if it was
    /// built for `body` (and `antenna`, when given).
    pub(super) fn swept_for(&self, body: &Body, antenna: Option<&AntennaShape>) -> Option<(&Swept, usize)> {
        let (sw, k) = self.swept.get()?;
        (sw.body == *body && antenna.is_none_or(|a| sw.antenna == *a)).then_some((&**sw, *k))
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
        let mut tentacles = Vec::with_capacity(2 * per_side as usize);
        for side in [Side::Left, Side::Right] {
            for k in 0..per_side {
                tentacles.push(Tentacle::new(side, Self::radius(min_radius, rho, k), length, spacing));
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

    /// The swept regions of all tentacles for `body` and `antenna`, built
    /// on first call and kept with the tentacles; `None` when they hold
    /// regions for other shapes or from other sets (each then predicts on
    /// its own), or none can be built (non-finite samples).
    pub(super) fn swept(&self, body: &Body, antenna: &AntennaShape) -> Option<&Swept> {
        let first = self.tentacles.first()?;
        if self.tentacles.iter().all(|t| t.swept.get().is_none()) {
            let sw = Arc::new(Swept::build(&self.tentacles, body, antenna)?);
            for (k, t) in self.tentacles.iter().enumerate() {
                // Empty just now, so the value is taken.
                let _ = t.swept.set((Arc::clone(&sw), k));
            }
        }
        let (sw, _) = first.swept.get()?;
        let whole = sw.tentacles() == self.tentacles.len()
            && self
                .tentacles
                .iter()
                .enumerate()
                .all(|(k, t)| t.swept.get().is_some_and(|(s, i)| Arc::ptr_eq(s, sw) && *i == k));
        (whole && sw.fits(body, antenna)).then_some(&**sw)
    }
}

/// Number of samples of a tentacle `length` long sampled every `spacing`.
fn sample_count(length: f64, spacing: f64) -> usize {
    if spacing > 0.0 && length.is_finite() {
        (libm::floor(length / spacing) as usize).min(100_000)
    } else {
        0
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
}
