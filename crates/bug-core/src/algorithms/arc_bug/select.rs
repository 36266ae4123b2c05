//! # Tentacles (触须) and the selection rule
//! The tentacle block predicts, for each tentacle (arcs r_k = R_min·ρ^k on
//! both sides, after von Hundelshausen et al., "Driving with tentacles",
//! J. Field Robotics 25(9), 2008), the body's free length and the arc
//! length until Drecb clears, with the body grown by `PLAN_MARGIN`. As
//! in that paper, a tentacle is judged by the body's path, not by the
//! antenna: the antenna flags an obstacle, the prediction decides whether
//! it blocks. The rule (`ArcBug::passable`):
//! - an avoid-turn tentacle is *passable* when the body can drive it until
//!   Drecb clears plus a reserve of two steps and one sample (or its whole
//!   length if Drecb never clears);
//! - an approach-turn tentacle is passable when the body can drive its
//!   whole length;
//! - both turns take the **tightest passable tentacle** on their side, as
//!   the patent says ("选择最小转弯半径的触须"), which is the one that hugs
//!   the obstacle most closely;
//! - a Drecs contact with sensed points on *both* sides of the heading is
//!   a gap, not a wall: it starts no avoid-turn while the body's own path
//!   is free (`ArcBug::contact`). So the car threads a gap narrower than
//!   the antenna (a 34-wide slit: Drecb 38 touches both edges) but wider
//!   than the body plus twice `PLAN_MARGIN` (25), instead of detouring.

use alloc::vec::Vec;

use crate::action::Mode;
use crate::drive::{Motion, drive};
use crate::geom::{Point, Pose, Side};
use crate::tentacle::{Tentacle, free_length_local};

use super::geometry::car_path_to_point;
use super::{ArcBug, Choice, View};

impl ArcBug {
    /// Whether a Drecs contact is a wall: sensed points on one side only,
    /// or the body's path blocked within the tentacle length.
    pub(super) fn contact(&self, v: &View<'_>, path_free: f64, path_length: f64) -> bool {
        let r = &v.inner;
        let gap = r.left_count > 0 && r.left_count < r.count;
        r.hit && (!gap || path_free < path_length.min(self.sizes.horizon))
    }

    /// Whether tentacle `index` passes for an avoid-turn (`avoid`) or an
    /// approach-turn: the selection rule of the module documentation.
    pub(super) fn passable(&self, v: &View<'_>, index: usize, avoid: bool) -> bool {
        let (Some(pred), Some(t)) = (v.predictions.get(index), v.set.tentacles.get(index)) else {
            return false;
        };
        let h = self.sizes.horizon;
        let need = match (avoid, pred.clear_distance) {
            (true, Some(c)) => (c + self.sizes.reserve).min(h),
            _ => h,
        };
        // The prediction saw the scan; the blind sides are in memory.
        pred.free_length >= need
            && free_length_local(&v.remembered, t, self.sizes.spacing, need, &self.sizes.plan) >= need
    }

    /// Whether from the end of tentacle `index` there is a way out: an
    /// approach-turn must not lead into a pocket the car cannot leave.
    pub(super) fn end_escapes(&self, v: &View<'_>, index: usize) -> bool {
        v.set
            .tentacles
            .get(index)
            .and_then(|t| t.samples.last())
            .is_some_and(|end| self.escape_exists(v, end))
    }

    /// The tightest passable tentacle on `side`.
    pub(super) fn tightest(&self, v: &View<'_>, side: Side, avoid: bool) -> Option<(usize, f64)> {
        let per_side = v.set.tentacles.len() / 2;
        (0..per_side)
            .map(|k| v.set.index(side, k))
            .find(|&i| self.passable(v, i, avoid))
            .and_then(|i| v.set.tentacles.get(i).map(|t| (i, t.radius)))
    }

    pub(super) fn arc(&self, side: Side, radius: f64, mode: Mode, tentacle: Option<usize>) -> Choice {
        Choice {
            motion: Motion::Arc {
                side,
                radius,
                distance: self.sizes.step,
            },
            mode,
            tentacle,
        }
    }

    pub(super) fn straight_choice(&self, mode: Mode) -> Choice {
        Choice {
            motion: Motion::Straight {
                distance: self.sizes.step,
            },
            mode,
            tentacle: None,
        }
    }

    /// The side the obstacle lies on: where most of Drecb's points are,
    /// else Drecs's, else those of the strip the body sweeps straight ahead;
    /// `None` when it is dead ahead.
    pub(super) fn obstacle_side(&self, v: &View<'_>) -> Option<Side> {
        let hw = self.sizes.plan.width / 2.0;
        let strip = v.local.iter().filter(|p| p.x > 0.0 && p.y.abs() < hw);
        let (left, right) = strip.fold((0u32, 0u32), |(l, r), p| {
            (l + u32::from(p.y > 0.0), r + u32::from(p.y < 0.0))
        });
        [
            (v.outer.left_count, v.outer.count - v.outer.left_count),
            (v.inner.left_count, v.inner.count - v.inner.left_count),
            (left, right),
        ]
        .into_iter()
        .find(|(l, r)| l != r)
        .map(|(l, r)| if l > r { Side::Left } else { Side::Right })
    }

    /// The side to keep the obstacle on for the next avoid-turn: the sensed
    /// side, unless no avoid tentacle passes that way but one does the other
    /// way; dead ahead, the current side, else the side whose avoid-turn is
    /// tighter (then the obstacle on the right: turn left).
    pub(super) fn follow_side(&self, v: &View<'_>, current: Option<Side>) -> Side {
        let away = |s: Side| self.tightest(v, s.opposite(), true).map(|(i, _)| i);
        match self.obstacle_side(v).or(current) {
            Some(s) if away(s).is_some() || away(s.opposite()).is_none() => s,
            Some(s) => s.opposite(),
            None => {
                let per_side = (v.set.tentacles.len() / 2).max(1);
                let rank = |s: Side| away(s).map_or(usize::MAX, |i| i % per_side);
                if rank(Side::Left) < rank(Side::Right) {
                    Side::Left
                } else {
                    Side::Right
                }
            }
        }
    }

    /// The way toward T: [`ArcBug::pursuit`] when it is a direct arc, or
    /// when its manoeuvre (tightest turn toward T, or straight while T is
    /// inside the turning circle) is free for the tentacle length.
    /// Otherwise the car takes, among the tentacles and the straight line
    /// free for their whole length, the one whose end E leaves the shortest
    /// car path to T ([`car_path_to_point`]).
    pub(super) fn toward_goal(&self, v: &View<'_>) -> (Motion, f64, Option<usize>) {
        let (motion, path) = self.pursuit(&v.pose, v.goal);
        let s = &self.sizes;
        if path.is_finite() || self.motion_free(&v.local, motion, s.horizon) >= s.horizon {
            return (motion, path, None);
        }
        let cost = |end: &Pose| {
            let at = v.pose.to_world(end.position());
            car_path_to_point(&Pose::new(at.x, at.y, v.pose.theta + end.theta), v.goal, s.r_min)
        };
        let straight = Motion::Straight { distance: s.step };
        let mut best = (self.straight_free(&v.local, s.horizon) >= s.horizon)
            .then(|| (cost(&Pose::new(s.horizon, 0.0, 0.0)), straight, None));
        for (i, (pred, t)) in v.predictions.iter().zip(&v.set.tentacles).enumerate() {
            let Some(end) = t.samples.last() else { continue };
            let free = pred.free_length >= s.horizon
                && free_length_local(&v.remembered, t, s.spacing, s.horizon, &s.plan) >= s.horizon;
            let c = cost(end);
            if free && best.as_ref().is_none_or(|b| c < b.0) {
                let arc = Motion::Arc {
                    side: t.side,
                    radius: t.radius,
                    distance: s.step,
                };
                best = Some((c, arc, Some(i)));
            }
        }
        best.map_or((motion, path, None), |(_, m, i)| (m, path, i))
    }

    /// The freest motion: the tentacle or straight line with the longest
    /// predicted free length. Used when the patent's rule has no passable
    /// choice left.
    pub(super) fn escape(&self, v: &View<'_>, mode: Mode) -> Choice {
        self.escape_free(v, mode).1
    }

    /// [`ArcBug::escape`] with its free length.
    /// The straight line wins ties, then the earlier tentacle.
    pub(super) fn escape_free(&self, v: &View<'_>, mode: Mode) -> (f64, Choice) {
        let mut escapes = self.escapes(v, mode);
        let straight = escapes.next().unwrap_or((0.0, self.straight_choice(mode)));
        escapes.fold(
            straight,
            |best, (free, c)| if free <= best.0 { best } else { (free, c) },
        )
    }

    /// The straight line and every tentacle, each with its free length
    /// (straight first, then the tentacles in set order).
    fn escapes<'v>(&'v self, v: &'v View<'_>, mode: Mode) -> impl Iterator<Item = (f64, Choice)> + 'v {
        let s = &self.sizes;
        let straight = (self.straight_free(&v.local, s.horizon), self.straight_choice(mode));
        let arcs = v
            .predictions
            .iter()
            .zip(&v.set.tentacles)
            .enumerate()
            .map(move |(i, (pred, t))| {
                let free = pred
                    .free_length
                    .min(free_length_local(&v.remembered, t, s.spacing, s.horizon, &s.plan));
                (free, self.arc(t.side, t.radius, mode, Some(i)))
            });
        core::iter::once(straight).chain(arcs)
    }

    /// Whether the real body is nearer than `swing_room` to a sensed or
    /// remembered point: too near for the rear of a turn away to pass.
    pub(super) fn hugging(&self, v: &View<'_>) -> bool {
        let s = &self.sizes;
        v.local.iter().any(|&p| s.real.distance_local(p) < s.swing_room)
    }

    /// The escape of a manoeuvre with room to turn while
    /// [`hugging`](ArcBug::hugging): among the motions free for
    /// `turn_room`, the one after which (`turn_room` along it) the real
    /// body is farthest from every point, that distance counted only up to
    /// `swing_room`; among equals, the freest ([`ArcBug::escape_free`]).
    /// The freest motion alone runs nearly parallel to a wall at the
    /// planning margin and closes in on it (u_trap at step 0.02: along the
    /// top border, 0.25 off it, where the rear of the turn toward T swings
    /// 1.56 out and no turn passes); this one moves the car off the wall
    /// while the way allows.
    pub(super) fn roomy_escape(&self, v: &View<'_>, mode: Mode) -> Option<Choice> {
        let s = &self.sizes;
        let room = |m: Motion| {
            let end = match m {
                Motion::Arc { side, radius, .. } => Tentacle::pose_at(side, radius, s.turn_room),
                _ => Pose::new(s.turn_room, 0.0, 0.0),
            };
            v.local
                .iter()
                .map(|&p| s.real.distance_local(end.to_local(p)))
                .fold(s.swing_room, f64::min)
        };
        self.escapes(v, mode)
            .filter(|&(free, _)| free >= s.turn_room)
            .map(|(free, c)| (room(c.motion), free, c))
            .fold(None, |best: Option<(f64, f64, Choice)>, (r, free, c)| match best {
                Some(b) if r < b.0 || (r == b.0 && free <= b.1) => Some(b),
                _ => Some((r, free, c)),
            })
            .map(|(_, _, c)| c)
    }

    /// Whether the guard body, one step along `motion`, holds no point.
    pub(super) fn guard_passes(&self, local: &[Point], motion: Motion) -> bool {
        let next = drive(&Pose::new(0.0, 0.0, 0.0), motion, self.sizes.limits).pose;
        !local.iter().any(|&p| self.sizes.guard.contains_local(next.to_local(p)))
    }

    /// `choice` if it passes the guard, else the freest motion that does.
    pub(super) fn guarded(&self, v: &View<'_>, choice: Choice) -> Option<Choice> {
        if self.guard_passes(&v.local, choice.motion) {
            return Some(choice);
        }
        let mut options: Vec<(f64, Choice)> = v
            .predictions
            .iter()
            .zip(&v.set.tentacles)
            .enumerate()
            .map(|(i, (p, t))| (p.free_length, self.arc(t.side, t.radius, choice.mode, Some(i))))
            .collect();
        options.push((
            self.straight_free(&v.local, self.sizes.horizon),
            self.straight_choice(choice.mode),
        ));
        options.sort_by(|a, b| b.0.total_cmp(&a.0));
        options
            .into_iter()
            .find(|(free, c)| *free >= self.sizes.step && self.guard_passes(&v.local, c.motion))
            .map(|(_, c)| c)
    }
}
