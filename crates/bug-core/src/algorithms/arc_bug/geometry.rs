//! Free lengths along a motion, the pursuit arc to T, and the shortest car
//! path to a point: the geometry the arc Bug's rules are written in.

use alloc::vec::Vec;
use core::f64::consts::PI;

use crate::drive::Motion;
use crate::geom::{Point, Pose, Side, distance, vector_heading, wrap_angle};
use crate::tentacle::{Tentacle, free_length_local};

use super::via::CsPath;
use super::{ArcBug, STRAIGHT_RADIUS, View};

impl ArcBug {
    /// Free length along the straight line ahead for the planning body.
    pub(super) fn straight_free(&self, local: &[Point], cap: f64) -> f64 {
        let (hl, hw) = (self.sizes.plan.length / 2.0, self.sizes.plan.width / 2.0);
        let mut free = cap;
        for p in local {
            if p.y.abs() < hw && p.x > -hl {
                free = free.min((p.x - hl).max(0.0));
            }
        }
        free
    }

    /// Free length of the planning body along `motion` (straight or arc),
    /// looked at up to `cap`.
    pub(super) fn motion_free(&self, local: &[Point], motion: Motion, cap: f64) -> f64 {
        match motion {
            Motion::Arc { side, radius, .. } => {
                let t = Tentacle::new(side, radius, cap, self.sizes.spacing);
                free_length_local(local, &t, self.sizes.spacing, cap, &self.sizes.plan)
            }
            _ => self.straight_free(local, cap),
        }
    }

    /// The motion toward T and the length of its path. With T in the front
    /// half: pure pursuit, the arc through X tangent to the heading that
    /// ends at T, when its radius is at least R_min; else (T inside the
    /// turning circle) straight on, which takes T out of it. With T behind:
    /// the tightest turn toward it, or straight while T is inside that
    /// turn's circle. The path length is infinite when not a direct path.
    pub(super) fn pursuit(&self, pose: &Pose, goal: Point) -> (Motion, f64) {
        let s = &self.sizes;
        let d = distance(pose.position(), goal);
        let alpha = wrap_angle(vector_heading(goal - pose.position()) - pose.theta);
        let side = if alpha > 0.0 { Side::Left } else { Side::Right };
        let straight = |distance: f64| Motion::Straight { distance };
        if libm::fabs(alpha) <= PI / 2.0 {
            let sin = libm::fabs(libm::sin(alpha));
            let radius = if sin > 0.0 { d / (2.0 * sin) } else { f64::INFINITY };
            if radius > STRAIGHT_RADIUS {
                return (straight(s.step.min(d)), d);
            }
            if radius >= s.r_min {
                let path = 2.0 * libm::fabs(alpha) * radius;
                let distance = s.step.min(path);
                return (Motion::Arc { side, radius, distance }, path);
            }
            return (straight(s.step), f64::INFINITY);
        }
        let centre = pose.position() + pose.left() * (side.sign() * s.r_min);
        if distance(centre, goal) < s.r_min {
            return (straight(s.step), f64::INFINITY);
        }
        let turn = Motion::Arc {
            side,
            radius: s.r_min,
            distance: s.step,
        };
        (turn, f64::INFINITY)
    }

    /// Whether driving on along `motion` until the turn deadline (the free
    /// length `free` less `turn_room`) leaves no way out: from the pose
    /// there, no tentacle is free for its whole length. A car must then turn
    /// now, before the way narrows.
    pub(super) fn doomed(&self, v: &View<'_>, motion: Motion, free: f64) -> bool {
        let s = &self.sizes;
        if free >= s.lookahead {
            return false;
        }
        let ahead = (free - s.turn_room - s.slack).max(0.0);
        let at = match motion {
            Motion::Arc { side, radius, .. } => Tentacle::pose_at(side, radius, ahead),
            _ => Pose::new(ahead, 0.0, 0.0),
        };
        !self.escape_exists(v, &at)
    }

    /// Whether from the car-frame pose `at` some tentacle is free for its
    /// whole length (as far as the car has sensed).
    pub(super) fn escape_exists(&self, v: &View<'_>, at: &Pose) -> bool {
        let s = &self.sizes;
        let there: Vec<Point> = v.local.iter().map(|&p| at.to_local(p)).collect();
        v.set
            .tentacles
            .iter()
            .any(|t| free_length_local(&there, t, s.spacing, s.horizon, &s.plan) >= s.horizon)
    }
}

/// Length of the shortest forward path of curvature at most 1/`radius` from
/// `pose` to `goal` with any final heading, among the paths that turn on
/// the tightest circle and then go straight (Dubins' CS paths): for each
/// side whose circle leaves `goal` outside, the arc to the tangent through
/// `goal` plus that tangent. Infinite when `goal` lies inside both circles.
pub fn car_path_to_point(pose: &Pose, goal: Point, radius: f64) -> f64 {
    CsPath::to_point(pose, goal, radius).map_or(f64::INFINITY, |p| p.length)
}
