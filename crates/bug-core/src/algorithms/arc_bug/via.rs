//! # Leaving through a gap: the via point
//! The patent's leave condition looks only along the pursuit arc to T. A
//! car following a wall past a doorway, with T behind the wall and off the
//! doorway's line, never has that arc free, and drives past the doorway.
//! The via-point leave is our addition: while following, the car looks
//! along its scan's rays for a point Q it can drive to on its own kind of
//! path, and leaves for Q when
//! - Q lies on a ray, short of where the ray stopped by the planning
//!   body's half diagonal (the body fits there whatever its heading), or
//!   short of that by the room a turn needs;
//! - d(Q, T) ≤ min(d(H, T), d(L′, T)) − `leave_margin`: reaching Q is
//!   progress, by the same margin as every leave (`algorithms::leave`;
//!   the leave is then counted at Q, so the next must beat Q);
//! - the shortest forward car path to Q (the tightest turn toward it, then
//!   straight: [`CsPath`]), and the one on from Q to T (arriving with the
//!   heading the first ends with), hold no sensed or remembered point for
//!   the planning body at samples `tentacle_spacing` apart: the whole way
//!   to T through the gap is in sight, as VisBug's leave asks of the
//!   direct way (Lumelsky & Skewis 1990).
//!
//! Among such points the car takes the one with the least car path to Q
//! plus car path from Q (arriving with the heading the first path ends
//! with) to T: TangentBug's heuristic distance (Kamon, Rivlin & Rimon
//! 1998) with the car's paths in place of straight lines, so that a Q from
//! which T lies inside the turning circle costs its detour. It drives both
//! paths in [`State::Via`]. The rest of the way is checked again every
//! [`VIA_EVERY`] of driving; if it is no longer free the car goes to T by
//! the go-to-goal rule from where it is (and hits again if it must). The search runs every
//! [`VIA_EVERY`] of boundary following, not every cycle: it costs about a
//! tentacle prediction per candidate.

use alloc::vec::Vec;
use core::f64::consts::PI;

use crate::action::{Event, Mode};
use crate::drive::Motion;
use crate::geom::{Point, Pose, Side, distance, heading_vector, vector_heading};
use crate::tentacle::Tentacle;

use super::{ArcBug, Choice, Flow, State, View};
use crate::algorithms::Transition;

/// Distance driven between two via searches, and between two checks of a
/// via path being driven (map units).
pub(super) const VIA_EVERY: f64 = 2.0;
/// Every this many rays of the scan gives a candidate.
const RAY_STRIDE: usize = 2;
/// At most this many candidates, cheapest first, have their path checked.
const TRIES: usize = 8;
/// Turns this close to a whole turn are no turn (the rounding of an
/// aligned heading).
const ALIGNED: f64 = 1e-9;

/// The shortest forward path of a car to a point: the tightest turn to
/// `side` by `turn` radians, then `straight` along the tangent.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct CsPath {
    pub(super) side: Side,
    pub(super) turn: f64,
    pub(super) straight: f64,
    pub(super) length: f64,
}

impl CsPath {
    /// The shorter of the two turn-then-straight paths from `pose` to
    /// `goal` with turns of `radius`; `None` when `goal` lies inside both
    /// turning circles.
    pub(super) fn to_point(pose: &Pose, goal: Point, radius: f64) -> Option<Self> {
        let mut best: Option<Self> = None;
        for side in [Side::Left, Side::Right] {
            let sign = side.sign();
            let centre = pose.position() + pose.left() * (sign * radius);
            let w = goal - centre;
            let dc = libm::sqrt(w.x * w.x + w.y * w.y);
            if dc.is_nan() || dc < radius {
                continue;
            }
            let tangent = libm::sqrt(dc * dc - radius * radius);
            // Angles on the circle, measured at its centre: where the car is,
            // and where the tangent to the goal leaves it (CCW for left turns).
            let start = vector_heading(pose.position() - centre);
            let leave = vector_heading(w) - sign * libm::atan2(tangent, radius);
            let turn = libm::fmod(sign * (leave - start), 2.0 * PI);
            let turn = if turn < 0.0 { turn + 2.0 * PI } else { turn };
            let length = radius * turn + tangent;
            if best.is_none_or(|b| length < b.length) {
                best = Some(Self {
                    side,
                    turn,
                    straight: tangent,
                    length,
                });
            }
        }
        best
    }

    /// The car-frame pose `s` along the path (turns of `radius`).
    fn pose_at(&self, radius: f64, s: f64) -> Pose {
        let arc = radius * self.turn;
        if s <= arc {
            return Tentacle::pose_at(self.side, radius, s);
        }
        let end = Tentacle::pose_at(self.side, radius, arc);
        let p = end.position() + heading_vector(end.theta) * (s - arc);
        Pose::new(p.x, p.y, end.theta)
    }
}

impl ArcBug {
    /// Whether a via search is due, and if so starts the wait for the next.
    fn via_due(&mut self) -> bool {
        let due = self.via_wait <= 0.0;
        if due {
            self.via_wait = VIA_EVERY;
        }
        due
    }

    /// Leaves for a via point if one is due and found (module documentation).
    pub(super) fn try_via(&mut self, v: &View<'_>, events: &mut Vec<Event>) -> Option<Flow> {
        if self.circuit.is_none() || !self.via_due() {
            return None;
        }
        let target = self.via_point(v)?;
        events.push(Event::Leave(v.pose.position()));
        self.last_leave_distance = distance(target, v.goal);
        self.left = self.circuit.take();
        self.backed = 0.0;
        Some(Transition::Enter(State::Via { target, last: false }))
    }

    /// The via point of the module documentation, if there is one.
    fn via_point(&self, v: &View<'_>) -> Option<Point> {
        let (c, scan) = (self.circuit?, v.scan?);
        let s = &self.sizes;
        let bound = c.hit_distance.min(self.last_leave_distance) - s.leave_margin;
        let clear = s.plan.half_diagonal();
        let x = v.pose.position();
        // Two depths a ray: as deep as the body fits, and short of that by
        // the room a turn needs, so that Q is not only a wall's face.
        let room = s.turn_room + s.slack;
        let mut candidates: Vec<(f64, Point)> = scan
            .ranges
            .iter()
            .enumerate()
            .step_by(RAY_STRIDE)
            .flat_map(|(i, &r)| {
                let deep = r.min(scan.max_range) - clear;
                let a = scan.pose.theta + scan.angle_min + scan.angle_increment * i as f64;
                [deep, deep - room].map(|reach| (reach, x + heading_vector(a) * reach))
            })
            .filter(|&(reach, q)| reach >= s.real.length && distance(q, v.goal) <= bound)
            .filter_map(|(_, q)| {
                let there = CsPath::to_point(&v.pose, q, s.r_min)?;
                let at = there.pose_at(s.r_min, there.length);
                let p = v.pose.to_world(at.position());
                let end = Pose::new(p.x, p.y, v.pose.theta + at.theta);
                let on = CsPath::to_point(&end, v.goal, s.r_min)?.length;
                Some((there.length + on, q))
            })
            .collect();
        candidates.sort_by(|a, b| a.0.total_cmp(&b.0));
        candidates
            .into_iter()
            .take(TRIES)
            .map(|(_, q)| q)
            .find(|&q| self.via_free(v, q))
    }

    /// Whether the car path to `q` and on from there to T hold no sensed
    /// or remembered point for the planning body.
    fn via_free(&self, v: &View<'_>, q: Point) -> bool {
        let s = &self.sizes;
        let here = Pose::new(0.0, 0.0, 0.0);
        let Some(there) = CsPath::to_point(&v.pose, q, s.r_min) else {
            return false;
        };
        let at = there.pose_at(s.r_min, there.length);
        let on = CsPath::to_point(&at, v.pose.to_local(v.goal), s.r_min);
        self.path_free(v, &here, &there) && on.is_some_and(|p| self.path_free(v, &at, &p))
    }

    /// Whether `path`, driven from the car-frame pose `from`, holds no
    /// sensed or remembered point for the planning body, at samples
    /// `tentacle_spacing` apart.
    fn path_free(&self, v: &View<'_>, from: &Pose, path: &CsPath) -> bool {
        let s = &self.sizes;
        let reach = s.plan.half_diagonal();
        let n = libm::ceil(path.length / s.spacing) as usize;
        (0..=n).all(|i| {
            let on = path.pose_at(s.r_min, (s.spacing * i as f64).min(path.length));
            let c = from.to_world(on.position());
            let at = Pose::new(c.x, c.y, from.theta + on.theta);
            !v.local.iter().any(|&p| {
                let (dx, dy) = (p.x - c.x, p.y - c.y);
                dx * dx + dy * dy <= reach * reach && s.plan.contains_local(at.to_local(p))
            })
        })
    }

    /// [`State::Via`]: the next step of the car path to `target`, which is
    /// Q, or T when `last`. At Q the car goes on to T along the path that
    /// was checked free; when a path is no longer free, or at the end of
    /// the last, it goes to T by the go-to-goal rule.
    pub(super) fn via(&mut self, v: &View<'_>, target: Point, last: bool) -> Flow {
        self.want_tentacles = true;
        let blocked = self.via_due() && !self.via_leg_free(v, target, last);
        let s = &self.sizes;
        let path = CsPath::to_point(&v.pose, target, s.r_min).filter(|p| !blocked && p.length > s.step);
        let Some(path) = path else {
            return match last || blocked {
                true => Transition::Enter(State::GoToGoal),
                false => Transition::Enter(State::Via {
                    target: v.goal,
                    last: true,
                }),
            };
        };
        // A turn shorter than a step is driven straight: a shorter arc
        // would be a sliver of a step, and the heading error is below one
        // step's turn (the next cycles turn again if it grows).
        let arc = s.r_min * path.turn;
        let motion = if arc >= s.step && path.turn < 2.0 * PI - ALIGNED {
            Motion::Arc {
                side: path.side,
                radius: s.r_min,
                distance: s.step,
            }
        } else {
            Motion::Straight { distance: s.step }
        };
        let choice = Choice {
            motion,
            mode: Mode::GoToGoal,
            tentacle: None,
        };
        Transition::Act(choice, State::Via { target, last })
    }

    /// Whether the rest of the via way is still free: to Q and on to T, or
    /// on the last leg to T.
    fn via_leg_free(&self, v: &View<'_>, target: Point, last: bool) -> bool {
        if !last {
            return self.via_free(v, target);
        }
        CsPath::to_point(&v.pose, target, self.sizes.r_min)
            .is_some_and(|p| self.path_free(v, &Pose::new(0.0, 0.0, 0.0), &p))
    }
}
