//! Geometry: poses, angle wrapping and the patent's 2-D similarity transform.
//!
//! Entry points: [`Pose`] on [`Point`]s and [`Vector`]s, [`Side`],
//! [`wrap_angle`], [`heading_vector`], [`distance`], [`SimilarityTransform`].
//! All trigonometry goes through `libm`, so one input gives the same bits
//! natively, on a microcontroller and in wasm.

use core::f64::consts::PI;
use nalgebra::{Isometry2, Point2, UnitComplex, Vector2};

/// A point in the world frame (X right, Y up), in map units.
pub type Point = Point2<f64>;
/// A vector in the world frame.
pub type Vector = Vector2<f64>;

/// Wraps an angle in radians into (−π, π].
pub fn wrap_angle(angle: f64) -> f64 {
    if !angle.is_finite() {
        return angle;
    }
    let mut a = libm::fmod(angle, 2.0 * PI);
    if a <= -PI {
        a += 2.0 * PI;
    } else if a > PI {
        a -= 2.0 * PI;
    }
    a
}

/// Unit vector at heading `theta` (radians from +X), computed with `libm`.
pub fn heading_vector(theta: f64) -> Vector {
    Vector::new(libm::cos(theta), libm::sin(theta))
}

/// Heading of a vector (radians from +X), computed with `libm`.
pub fn vector_heading(v: Vector) -> f64 {
    libm::atan2(v.y, v.x)
}

/// Euclidean distance between two points (`sqrt` is exact in IEEE 754).
pub fn distance(a: Point, b: Point) -> f64 {
    libm::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y))
}

/// The vehicle's pose: position of its reference point (the body centre) and
/// heading θ measured from +X, wrapped to (−π, π] (the patent's `posn` and θ).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Pose {
    /// X of the reference point.
    pub x: f64,
    /// Y of the reference point.
    pub y: f64,
    /// Heading in radians, in (−π, π].
    pub theta: f64,
}

impl Pose {
    /// A pose with the heading wrapped to (−π, π].
    pub fn new(x: f64, y: f64, theta: f64) -> Self {
        Self {
            x,
            y,
            theta: wrap_angle(theta),
        }
    }

    /// The reference point as a [`Point`].
    pub fn position(&self) -> Point {
        Point::new(self.x, self.y)
    }

    /// Unit vector along the heading.
    pub fn forward(&self) -> Vector {
        heading_vector(self.theta)
    }

    /// Unit vector 90° to the left of the heading.
    pub fn left(&self) -> Vector {
        let f = self.forward();
        Vector::new(-f.y, f.x)
    }

    /// Maps a point given in the car frame (x forward, y left) to the world.
    pub fn to_world(&self, local: Point) -> Point {
        let (s, c) = (libm::sin(self.theta), libm::cos(self.theta));
        Point::new(self.x + c * local.x - s * local.y, self.y + s * local.x + c * local.y)
    }

    /// Maps a world point into the car frame (x forward, y left).
    pub fn to_local(&self, world: Point) -> Point {
        let (s, c) = (libm::sin(self.theta), libm::cos(self.theta));
        let dx = world.x - self.x;
        let dy = world.y - self.y;
        Point::new(c * dx + s * dy, -s * dx + c * dy)
    }

    /// The pose as a nalgebra isometry, built from `libm` sine and cosine so
    /// it carries the same bits on every target.
    pub fn isometry(&self) -> Isometry2<f64> {
        let rot = UnitComplex::from_cos_sin_unchecked(libm::cos(self.theta), libm::sin(self.theta));
        Isometry2::from_parts(Vector::new(self.x, self.y).into(), rot)
    }

    /// True when every field is finite.
    pub fn is_finite(&self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.theta.is_finite()
    }
}

/// The origin, heading along +X (an empty [`Scan`](crate::maxrange::Scan)'s pose).
impl Default for Pose {
    fn default() -> Self {
        Pose::new(0.0, 0.0, 0.0)
    }
}

/// The patent's transform of scan points from a sensor frame A into the world
/// frame W (claim 3): p_W = k·R(θ)·p_A + t_A.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimilarityTransform {
    /// Scale factor k (1 when both frames share units).
    pub scale: f64,
    /// Rotation θ of frame A relative to W, radians.
    pub rotation: f64,
    /// Offset t_A of frame A's origin in W.
    pub translation: Vector,
}

impl SimilarityTransform {
    /// A transform with scale `k`, rotation `theta` (radians) and offset `t`.
    pub fn new(scale: f64, rotation: f64, translation: Vector) -> Self {
        Self {
            scale,
            rotation,
            translation,
        }
    }

    /// The transform that places a sensor at `pose` with scale 1.
    pub fn from_pose(pose: Pose) -> Self {
        Self::new(1.0, pose.theta, Vector::new(pose.x, pose.y))
    }

    /// Applies p_W = k·R(θ)·p_A + t_A.
    pub fn apply(&self, p: Point) -> Point {
        let (s, c) = (libm::sin(self.rotation), libm::cos(self.rotation));
        Point::new(
            self.scale * (c * p.x - s * p.y) + self.translation.x,
            self.scale * (s * p.x + c * p.y) + self.translation.y,
        )
    }
}

/// Left or right, seen from the car looking along its heading.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Side {
    /// Counter-clockwise (positive angles).
    Left,
    /// Clockwise (negative angles).
    Right,
}

impl Side {
    /// +1 for left, −1 for right.
    pub fn sign(self) -> f64 {
        match self {
            Side::Left => 1.0,
            Side::Right => -1.0,
        }
    }

    /// The other side.
    pub fn opposite(self) -> Side {
        match self {
            Side::Left => Side::Right,
            Side::Right => Side::Left,
        }
    }

    /// Lower-case name, `left` or `right`.
    pub fn name(self) -> &'static str {
        match self {
            Side::Left => "left",
            Side::Right => "right",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_angle_lands_in_half_open_interval() {
        assert_eq!(wrap_angle(PI), PI);
        assert_eq!(wrap_angle(-PI), PI);
        assert!((wrap_angle(3.0 * PI) - PI).abs() < 1e-12);
        assert!((wrap_angle(-0.5 * PI - 4.0 * PI) + 0.5 * PI).abs() < 1e-12);
        assert_eq!(wrap_angle(0.25), 0.25);
        for k in -20..20 {
            let a = wrap_angle(0.1 * f64::from(k) * PI + 0.01);
            assert!(a > -PI && a <= PI, "{a}");
        }
    }

    #[test]
    fn transform_matches_hand_computation() {
        // The patent's example frame at −90°: a point 1 ahead along A's x axis
        // lies 1 below t_A in W.
        let t = SimilarityTransform::new(1.0, -PI / 2.0, Vector::new(10.0, 5.0));
        let p = t.apply(Point::new(1.0, 0.0));
        assert!((p.x - 10.0).abs() < 1e-12 && (p.y - 4.0).abs() < 1e-12);
        // k = 2, θ = 90°: (1, 2) → k·(−2, 1) + (0, 0) = (−4, 2).
        let t = SimilarityTransform::new(2.0, PI / 2.0, Vector::zeros());
        let p = t.apply(Point::new(1.0, 2.0));
        assert!((p.x + 4.0).abs() < 1e-12 && (p.y - 2.0).abs() < 1e-12);
    }

    #[test]
    fn pose_frames_round_trip() {
        let pose = Pose::new(3.0, -2.0, 0.7);
        let w = pose.to_world(Point::new(5.0, 1.5));
        let back = pose.to_local(w);
        assert!((back.x - 5.0).abs() < 1e-12 && (back.y - 1.5).abs() < 1e-12);
        let iso = pose.isometry() * Point::new(5.0, 1.5);
        assert!((iso - w).norm() < 1e-12);
    }
}
