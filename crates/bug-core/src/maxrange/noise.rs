//! Seeded range noise for the simulated sensor.
//!
//! Entry point: [`RangeNoise`], drawn from a seed the caller gives (the core
//! holds no global random state), so a noisy run is reproducible bit for bit.
//!
//! Why not `rand_distr::Normal` (0.6, February 2026, rust-random; kept and
//! no_std): its ziggurat calls `exp` and `ln` through num-traits' `Float`,
//! which is std's `f64::exp` (the platform's maths library) as soon as any
//! crate in the build enables `num-traits/std` — bugsim's std build does,
//! through `image` — and the `libm` crate only otherwise. The same seed
//! could then draw different noise natively than on wasm32 or thumbv7em,
//! and which maths runs would depend on unrelated dependencies' features.
//! Box–Muller here calls `libm` by name, so every target computes the same
//! bits, and a seed keeps drawing the noise it drew in earlier releases
//! (scenario files carry `noise_seed`).

use core::f64::consts::PI;

use rand_core::{Rng, SeedableRng};
use rand_pcg::Pcg64Mcg;

/// Seeded Gaussian range noise (Box–Muller on a PCG generator).
#[derive(Debug, Clone)]
pub struct RangeNoise {
    rng: Pcg64Mcg,
    sigma: f64,
}

impl RangeNoise {
    /// Noise of standard deviation `sigma` from `seed`.
    pub fn new(sigma: f64, seed: u64) -> Self {
        Self {
            rng: Pcg64Mcg::seed_from_u64(seed),
            sigma,
        }
    }

    fn uniform(&mut self) -> f64 {
        // 53 random bits in (0, 1].
        ((self.rng.next_u64() >> 11) as f64 + 1.0) / (1u64 << 53) as f64
    }

    /// One sample of N(0, σ²).
    pub fn sample(&mut self) -> f64 {
        let (u1, u2) = (self.uniform(), self.uniform());
        self.sigma * libm::sqrt(-2.0 * libm::log(u1)) * libm::cos(2.0 * PI * u2)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use alloc::vec::Vec;

    #[test]
    fn noise_is_seeded_and_reproducible() {
        let mut a = RangeNoise::new(1.0, 7);
        let mut b = RangeNoise::new(1.0, 7);
        let xs: Vec<f64> = (0..1000).map(|_| a.sample()).collect();
        let ys: Vec<f64> = (0..1000).map(|_| b.sample()).collect();
        assert_eq!(xs, ys);
        let mean = xs.iter().sum::<f64>() / 1000.0;
        let var = xs.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / 1000.0;
        assert!(mean.abs() < 0.1 && (var - 1.0).abs() < 0.15, "{mean} {var}");
    }
}
