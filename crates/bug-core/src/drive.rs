//! Vehicle positioning block (车辆行驶定位): moves the pose by one step.
//!
//! Entry points: [`Motion`], [`DriveLimits`], [`drive`]. Three motions, as
//! the patent's two algorithms need: a pure rotation on the spot (polyline
//! Bug), a straight line, and a constant-radius arc (arc Bug). Each call
//! moves by at most one step: a straight or arc step covers at most `step`
//! of path, a rotation turns at most `max_turn`. A negative distance drives
//! the straight or arc step backwards (reversing, as a car can).

use crate::geom::{Pose, Side};

/// One cycle's motion command (the decision block's radius and speed).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(tag = "motion", rename_all = "snake_case"))]
pub enum Motion {
    /// Stand still.
    Stop,
    /// Rotate on the spot by `angle` radians (positive = left), clamped to
    /// the per-step limit.
    Turn {
        /// Signed angle.
        angle: f64,
    },
    /// Drive straight ahead by `distance` (backwards when negative),
    /// clamped to one step.
    Straight {
        /// Path length wanted.
        distance: f64,
    },
    /// Drive along a circle of `radius` turning to `side`, by `distance` of
    /// path (backwards when negative), clamped to one step.
    Arc {
        /// Turning side.
        side: Side,
        /// Radius of the circle (≥ the minimum turning radius).
        radius: f64,
        /// Path length wanted.
        distance: f64,
    },
}

/// How far one step may go.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DriveLimits {
    /// Largest path length per step (`step`).
    pub step: f64,
    /// Largest rotation on the spot per step, radians.
    pub max_turn: f64,
}

/// The result of one drive step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DriveOutcome {
    /// Pose after the step.
    pub pose: Pose,
    /// Path length travelled by the reference point.
    pub travelled: f64,
}

/// Applies one motion for one step. Non-finite amounts are treated as
/// zero, so a bad command cannot teleport the car; `travelled` is the path
/// length, forwards or backwards.
pub fn drive(pose: &Pose, motion: Motion, limits: DriveLimits) -> DriveOutcome {
    let clamp = |v: f64, max: f64| if v.is_finite() { v.clamp(-max, max) } else { 0.0 };
    match motion {
        Motion::Stop => DriveOutcome {
            pose: *pose,
            travelled: 0.0,
        },
        Motion::Turn { angle } => {
            let a = if angle.is_finite() {
                angle.clamp(-limits.max_turn, limits.max_turn)
            } else {
                0.0
            };
            DriveOutcome {
                pose: Pose::new(pose.x, pose.y, pose.theta + a),
                travelled: 0.0,
            }
        }
        Motion::Straight { distance } => {
            let d = clamp(distance, limits.step);
            let f = pose.forward();
            DriveOutcome {
                pose: Pose::new(pose.x + d * f.x, pose.y + d * f.y, pose.theta),
                travelled: libm::fabs(d),
            }
        }
        Motion::Arc { side, radius, distance } => {
            let d = clamp(distance, limits.step);
            if !(radius.is_finite() && radius > 0.0) {
                return DriveOutcome {
                    pose: *pose,
                    travelled: 0.0,
                };
            }
            // Signed curvature κ = ±1/r; heading turns by φ = κ·d and the
            // position follows the circle: Δx = (sin(θ+φ) − sin θ)/κ,
            // Δy = −(cos(θ+φ) − cos θ)/κ.
            let r = side.sign() * radius;
            let phi = d / r;
            let (s0, c0) = (libm::sin(pose.theta), libm::cos(pose.theta));
            let (s1, c1) = (libm::sin(pose.theta + phi), libm::cos(pose.theta + phi));
            DriveOutcome {
                pose: Pose::new(pose.x + r * (s1 - s0), pose.y - r * (c1 - c0), pose.theta + phi),
                travelled: libm::fabs(d),
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use core::f64::consts::PI;

    const LIMITS: DriveLimits = DriveLimits {
        step: 1.0,
        max_turn: 0.1,
    };

    #[test]
    fn straight_step_moves_along_heading_by_at_most_one_step() {
        let p = drive(
            &Pose::new(0.0, 0.0, PI / 2.0),
            Motion::Straight { distance: 5.0 },
            LIMITS,
        );
        assert!((p.pose.x).abs() < 1e-12 && (p.pose.y - 1.0).abs() < 1e-12);
        assert_eq!(p.travelled, 1.0);
    }

    #[test]
    fn arc_step_lands_where_trigonometry_says() {
        // Left circle of radius 10 centred at (0, 10): after a path of 1 the
        // car is at angle 0.1 rad around the centre.
        let p = drive(
            &Pose::new(0.0, 0.0, 0.0),
            Motion::Arc {
                side: Side::Left,
                radius: 10.0,
                distance: 1.0,
            },
            LIMITS,
        );
        assert!((p.pose.x - 10.0 * 0.1f64.sin()).abs() < 1e-12);
        assert!((p.pose.y - (10.0 - 10.0 * 0.1f64.cos())).abs() < 1e-12);
        assert!((p.pose.theta - 0.1).abs() < 1e-12);
        let q = drive(
            &Pose::new(0.0, 0.0, 0.0),
            Motion::Arc {
                side: Side::Right,
                radius: 10.0,
                distance: 1.0,
            },
            LIMITS,
        );
        assert!((q.pose.y + (10.0 - 10.0 * 0.1f64.cos())).abs() < 1e-12);
        assert!((q.pose.theta + 0.1).abs() < 1e-12);
    }

    #[test]
    fn turn_is_clamped_and_stays_in_place() {
        let p = drive(&Pose::new(3.0, 4.0, 0.0), Motion::Turn { angle: -2.0 }, LIMITS);
        assert_eq!((p.pose.x, p.pose.y, p.travelled), (3.0, 4.0, 0.0));
        assert!((p.pose.theta + 0.1).abs() < 1e-12);
        let n = drive(
            &Pose::new(3.0, 4.0, 0.0),
            Motion::Straight { distance: f64::NAN },
            LIMITS,
        );
        assert_eq!(n.pose, Pose::new(3.0, 4.0, 0.0));
    }

    #[test]
    fn negative_distance_reverses_along_the_same_circle() {
        // Backwards 1 on a left circle of 10 about (0, 10): the heading turns
        // right by 0.1 and the car moves to (−10·sin 0.1, 10·(1 − cos 0.1)).
        let arc = Motion::Arc {
            side: Side::Left,
            radius: 10.0,
            distance: -3.0,
        };
        let q = drive(&Pose::new(0.0, 0.0, 0.0), arc, LIMITS);
        assert_eq!(q.travelled, 1.0);
        assert!((q.pose.x + 10.0 * 0.1f64.sin()).abs() < 1e-12);
        assert!((q.pose.y - 10.0 * (1.0 - 0.1f64.cos())).abs() < 1e-12);
        assert!((q.pose.theta + 0.1).abs() < 1e-12);
        let back = drive(&Pose::new(3.0, 4.0, 0.0), Motion::Straight { distance: -0.5 }, LIMITS);
        assert_eq!((back.pose, back.travelled), (Pose::new(2.5, 4.0, 0.0), 0.5));
    }
}
