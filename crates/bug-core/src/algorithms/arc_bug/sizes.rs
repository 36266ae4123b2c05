//! Distances derived from the parameters once.

use core::f64::consts::PI;

use crate::collision::Body;
use crate::drive::DriveLimits;
use crate::params::Params;

use super::{GUARD_MARGIN, PLAN_MARGIN, REVERSE_MIN};

/// Distances derived from the parameters once.
#[derive(Debug, Clone)]
pub(super) struct Sizes {
    pub(super) step: f64,
    pub(super) r_min: f64,
    pub(super) limits: DriveLimits,
    pub(super) real: Body,
    pub(super) plan: Body,
    pub(super) guard: Body,
    pub(super) turn_room: f64,
    pub(super) swing_room: f64,
    pub(super) slack: f64,
    pub(super) reserve: f64,
    pub(super) horizon: f64,
    pub(super) lookahead: f64,
    pub(super) spacing: f64,
    pub(super) sight: f64,
    pub(super) reach: f64,
    pub(super) memory_radius: f64,
    pub(super) side_reach: f64,
    pub(super) straight_distance: f64,
    pub(super) approach_angle: f64,
    pub(super) leave_margin: f64,
    pub(super) reverse_min: f64,
    pub(super) reverse_max: f64,
    pub(super) sensor_range: f64,
    /// `arc_reverse`: whether a multi-point turn may back up.
    pub(super) reverse: bool,
    /// `arc_side_fixed`: whether the obstacle side stays as judged at H.
    pub(super) side_fixed: bool,
}

impl Sizes {
    pub(super) fn new(p: &Params) -> Self {
        let grow = |m: f64| Body::new(p.car_length + 2.0 * m, p.car_width + 2.0 * m);
        let (hl, hw) = (p.car_length / 2.0 + PLAN_MARGIN, p.car_width / 2.0 + PLAN_MARGIN);
        let outer = p.min_turn_radius + hw;
        let plan = grow(PLAN_MARGIN);
        Self {
            step: p.step,
            r_min: p.min_turn_radius,
            limits: DriveLimits {
                step: p.step,
                max_turn: p.turn_per_step(),
            },
            real: p.body(),
            plan,
            guard: grow(GUARD_MARGIN),
            turn_room: libm::sqrt(outer * outer + hl * hl) - hl,
            // How far the planning body's rear swings out on the tightest
            // turn, (L/2)²/(2·(R + W/2)) to first order, plus the margin.
            swing_room: hl * hl / (2.0 * outer) + PLAN_MARGIN + 2.0 * p.step + 1.0,
            slack: 2.0 * p.step + 1.0,
            reserve: 2.0 * p.step + p.tentacle_spacing,
            horizon: p.tentacle_length,
            lookahead: p.tentacle_length.max(p.sensor_range - p.car_length / 2.0),
            spacing: p.tentacle_spacing,
            sight: (p.sensor_range - p.car_length / 2.0).max(0.0),
            reach: p.sensor_range + plan.half_diagonal(),
            memory_radius: plan.half_diagonal() + 16.0 + p.step,
            side_reach: ((p.large_rect_width - p.car_width) / 2.0).max(1e-6),
            straight_distance: p.straight_distance,
            approach_angle: p.approach_angle_deg * PI / 180.0,
            leave_margin: p.leave_margin,
            reverse_min: REVERSE_MIN.max(2.0 * p.step),
            reverse_max: p.car_length,
            sensor_range: p.sensor_range,
            reverse: p.arc_reverse,
            side_fixed: p.arc_side_fixed,
        }
    }
}
