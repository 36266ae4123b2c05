//! Bounds on the size of numbers from outside, and a short way to print
//! them: [`MAX_LENGTH`] (any length parameter), [`MAX_WORLD_EXTENT`] (a
//! map's corners), [`Short`] (`1e308` rather than its 309 digits).
//!
//! Every bound here lies far beyond any real scene (the patent's map is
//! 640 × 400 cells, a large Moving AI map at 39 units per cell spans
//! 40 000), yet keeps products and squares of lengths finite, so a huge
//! finite input is refused by name instead of turning into ∞ or NaN later.

use alloc::format;
use core::fmt;

/// The largest length a parameter may take, in world units (walk
/// distance, body, sensor range, antennae, tentacles, step).
pub const MAX_LENGTH: f64 = 1e6;

/// The largest distance of a map corner from the world origin, in world
/// units: cell size × cells, and the origin, must stay within it.
pub const MAX_WORLD_EXTENT: f64 = 1e9;

/// A number as a message prints it: as `Display` does when that is short,
/// in scientific notation (`1e308`, `1.5e-300`) when it would run to many
/// digits.
///
/// ```
/// use bug_core::number::Short;
///
/// assert_eq!(Short(280.0).to_string(), "280");
/// assert_eq!(Short(-0.25).to_string(), "-0.25");
/// assert_eq!(Short(1e308).to_string(), "1e308");
/// assert_eq!(Short(1.5e-300).to_string(), "1.5e-300");
/// assert_eq!(Short(4.0000000000000005e-298).to_string(), "4e-298");
/// assert_eq!(Short(f64::NAN).to_string(), "NaN");
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Short(pub f64);

impl fmt::Display for Short {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let v = self.0;
        let magnitude = v.abs();
        if v.is_finite() && v != 0.0 && !(1e-4..1e7).contains(&magnitude) {
            // Six significant digits at most, trailing zeros dropped:
            // 4.0000000000000005e-298 reads 4e-298.
            let text = format!("{v:.5e}");
            let (mantissa, exponent) = text.split_once('e').unwrap_or((&text, "0"));
            let mantissa = if mantissa.contains('.') {
                mantissa.trim_end_matches('0').trim_end_matches('.')
            } else {
                mantissa
            };
            write!(f, "{mantissa}e{exponent}")
        } else {
            write!(f, "{v}")
        }
    }
}
