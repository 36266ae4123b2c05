//! The tentacle tests without a swept region: each point's polar
//! coordinates about the turning centre give the samples at which it may
//! lie in the body's or antenna's band, and only those are tested.
//!
//! Entry points: [`Circle`] and its [`Circle::candidates`], [`Frames`],
//! and [`first_body_hit`]. Used for tentacles that have no swept region
//! (a one-off arc, or shapes other than the one the region was built for).
//!
//! Mirrored to a left turn, a point at distance ρ and bearing ψ from the
//! centre sits, in the car frame at turn angle φ, at (ρ·cos δ, r − ρ·sin δ)
//! with δ = φ − ψ, so the band y ∈ [y0, y1] holds it only where sin δ lies
//! in [(r − y1)/ρ, (r − y0)/ρ]: a superset, widened by one sample; the
//! tests on the candidates are the exact rectangle tests on the stored
//! sample poses, so the results are bit for bit those of testing every
//! sample against every point.

use alloc::vec::Vec;
use core::f64::consts::{PI, TAU};

use super::Tentacle;
use crate::collision::Body;
use crate::geom::{Point, Pose};

/// Index of the first sample at which `body` holds a point (the sample
/// count when none does).
pub(super) fn first_body_hit(local: &[Point], tentacle: &Tentacle, circle: &Circle, body: &Body) -> usize {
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
/// use: [`Frames::sample_local`] is [`Pose::to_local`] to the bit.
pub(super) struct Frames<'a> {
    samples: &'a [Pose],
    trig: Vec<Option<(f64, f64)>>,
}

impl<'a> Frames<'a> {
    pub(super) fn new(samples: &'a [Pose]) -> Self {
        Self {
            samples,
            trig: alloc::vec![None; samples.len()],
        }
    }

    pub(super) fn sample_local(&mut self, i: usize, world: Point) -> Point {
        let pose = &self.samples[i];
        let (s, c) = *self.trig[i].get_or_insert_with(|| (libm::sin(pose.theta), libm::cos(pose.theta)));
        let dx = world.x - pose.x;
        let dy = world.y - pose.y;
        Point::new(c * dx + s * dy, -s * dx + c * dy)
    }
}

/// A tentacle seen from its circle's centre (mirrored to a left turn,
/// centre (0, r)), to find the samples at which a point can lie in a
/// car-frame band y ∈ [y0, y1].
pub(super) struct Circle {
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
    pub(super) fn new(t: &Tentacle, spacing: f64, n: usize) -> Self {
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
    pub(super) fn candidates(&self, p: Point, y0: f64, y1: f64, out: &mut [(usize, usize); 4]) -> usize {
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
