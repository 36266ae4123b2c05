//! # Reversing: the multi-point turn
//! A car cannot turn round in a pocket narrower than its U-turn,
//! 2·√((R_min + W/2)² + (L/2)²) = 147 with the defaults, nor turn away from
//! a wall nearer than `turn_room`; a real car then backs up. When no avoid
//! tentacle passes, there is no room ahead, and the freest forward motion
//! has less than `turn_room` free, the avoid-turn becomes a multi-point
//! turn (`ArcBug::manoeuvre`; with `turn_room` free it drives the freest
//! motion instead, or, nearer a wall than the rear of a turn swings out,
//! the one that moves it off, `ArcBug::roomy_escape`): forward on the tightest circle away from the
//! obstacle side while the body has δ = 2·step + 1 free along it, then
//! [`State::Reverse`]: backwards on the tightest circle (radius R_min, the
//! steering toward the obstacle side, so the nose swings away from it)
//! for at least 4 (`REVERSE_MIN`, or two steps) and at most the car's
//! length, ending early when an avoid tentacle passes or the way back has
//! less than δ free; then forward again, legs alternating. A reversing
//! leg starts only with `REVERSE_MIN` free behind, more than the δ it
//! needs to go on, so a car at the edge of its room does not rock one step
//! forward, one step back. When the
//! guard rejects every forward motion the car also backs up if it can.
//! With `arc_reverse` off (the patent-literal preset) none of this
//! happens: the car never backs up, and where only backing up would go on
//! it drives the freest forward motion, or the run ends `stuck`.
//! A reversing step is an arc step of radius R_min driven backwards, so
//! the trace keeps |κ| ≤ 1/R_min and never turns on the spot. The sensor
//! sees only ahead, so the way back is checked against the points sensed
//! or remembered near the car *and* must lie where the car has looked
//! (`ArcBug::seen`: on a ray of a kept scan, short of where that ray
//! stopped, or in its footprint at the start).

use crate::action::Mode;
use crate::drive::Motion;
use crate::geom::{Point, Pose, Side};
use crate::tentacle::Tentacle;

use super::{ArcBug, Choice, Flow, REVERSE_SAMPLE, State, View};
use crate::algorithms::Transition;

impl ArcBug {
    /// No avoid tentacle passes and there is no room ahead: the freest
    /// motion while it has room to turn (`turn_room`) — when the body is
    /// within `swing_room` of a point, the one of those that moves it off
    /// ([`ArcBug::roomy_escape`]) — else a multi-point
    /// turn — forward on the tightest circle away from the obstacle side `follow`
    /// while the body has `slack` free along it, then back on the tightest
    /// circle steered toward that side ([`State::Reverse`]), alternating.
    pub(super) fn manoeuvre(&mut self, v: &View<'_>, follow: Side) -> Flow {
        let s = &self.sizes;
        let (free, escape) = self.escape_free(v, Mode::AvoidTurn);
        if free >= s.turn_room {
            let escape = match self.hugging(v) {
                true => self.roomy_escape(v, Mode::AvoidTurn).unwrap_or(escape),
                false => escape,
            };
            return Transition::Act(escape, State::AvoidTurn);
        }
        let forward = self.arc(follow.opposite(), s.r_min, Mode::AvoidTurn, None);
        let ahead = self.motion_free(&v.local, forward.motion, s.horizon);
        // Without `arc_reverse` the car never backs up (the patent's arc Bug).
        let back = match s.reverse {
            true => self.reverse_free(v, follow, s.reverse_min),
            false => 0.0,
        };
        let reverse = Transition::Enter(State::Reverse {
            travelled: 0.0,
            side: follow,
        });
        match (self.reversed, ahead >= s.slack, back >= s.reverse_min) {
            (true, true, _) | (false, true, false) => Transition::Act(forward, State::AvoidTurn),
            (_, _, true) => {
                self.reversed = false;
                reverse
            }
            _ => Transition::Act(escape, State::AvoidTurn),
        }
    }

    /// The reversing leg: back on the tightest circle steered to `side`
    /// until a forward avoid tentacle passes (after at least `reverse_min`),
    /// `reverse_max` has been backed, or the way back has less than `slack`.
    pub(super) fn reverse(&mut self, v: &View<'_>, travelled: f64, side: Side) -> Flow {
        self.want_tentacles = true;
        let s = &self.sizes;
        let away = self.circuit.map_or(side.opposite(), |c| c.avoid_side());
        let done = travelled >= s.reverse_max
            || (travelled >= s.reverse_min && self.tightest(v, away, true).is_some())
            || self.reverse_free(v, side, s.slack) < s.slack;
        if done {
            self.reversed = true;
            return Transition::Enter(State::AvoidTurn);
        }
        let next = State::Reverse {
            travelled: travelled + s.step,
            side,
        };
        Transition::Act(self.reverse_choice(side), next)
    }

    pub(super) fn reverse_choice(&self, side: Side) -> Choice {
        Choice {
            motion: Motion::Arc {
                side,
                radius: self.sizes.r_min,
                distance: -self.sizes.step,
            },
            mode: Mode::AvoidTurn,
            tentacle: None,
        }
    }

    /// How far the car can back up on the tightest circle steered to
    /// `side`, looked at up to `cap`: the planning body, at samples
    /// [`REVERSE_SAMPLE`] apart, must hold no sensed or remembered point
    /// and lie where the car has looked ([`ArcBug::seen`]).
    pub(super) fn reverse_free(&self, v: &View<'_>, side: Side, cap: f64) -> f64 {
        let n = libm::ceil(cap / REVERSE_SAMPLE) as usize;
        let mut free = 0.0;
        for i in 1..=n {
            let back = (REVERSE_SAMPLE * i as f64).min(cap);
            let at = Tentacle::pose_at(side, self.sizes.r_min, -back);
            let hit = v.local.iter().any(|&p| self.sizes.plan.contains_local(at.to_local(p)));
            if hit || !self.seen(v, &at) {
                return free;
            }
            free = back;
        }
        free
    }

    /// Whether the planning body at the car-frame pose `at` lies where the
    /// car has seen free space: every sample of its outline on a ray of a
    /// kept scan short of where that ray stopped (`Viewpoint::sees`), or
    /// the matching sample of the real body's outline inside the footprint
    /// of a pose of the trail (the car has been there). The sensor is blind
    /// behind the car, and an obstacle there that it has never seen must
    /// not be backed into.
    pub(super) fn seen(&self, v: &View<'_>, at: &Pose) -> bool {
        let s = &self.sizes;
        let visible = |q: Point| self.viewpoints.iter().any(|vp| vp.sees(q));
        let (hl, hw) = (s.plan.length / 2.0, s.plan.width / 2.0);
        let (rl, rw) = (s.real.length / 2.0, s.real.width / 2.0);
        let been = |q: Point| {
            self.trail.iter().any(|t| {
                let p = t.to_local(q);
                libm::fabs(p.x) <= rl && libm::fabs(p.y) <= rw
            })
        };
        let world = Pose::new(v.pose.x, v.pose.y, v.pose.theta).to_world(at.position());
        let pose = Pose::new(world.x, world.y, v.pose.theta + at.theta);
        let nx = libm::ceil(2.0 * hl / REVERSE_SAMPLE) as usize;
        let ny = libm::ceil(2.0 * hw / REVERSE_SAMPLE) as usize;
        let along = (0..=nx).flat_map(|i| {
            let x = -hl + 2.0 * hl * i as f64 / nx as f64;
            [Point::new(x, hw), Point::new(x, -hw)]
        });
        let across = (0..=ny).flat_map(|j| {
            let y = -hw + 2.0 * hw * j as f64 / ny as f64;
            [Point::new(hl, y), Point::new(-hl, y)]
        });
        along.chain(across).all(|q| {
            let real = Point::new(q.x * rl / hl, q.y * rw / hw);
            visible(pose.to_world(q)) || been(pose.to_world(real))
        })
    }

    /// When no forward motion passes the guard: a reversing leg, if backing
    /// up passes for `reverse_min`, steered toward the obstacle side; never
    /// without `arc_reverse`.
    pub(super) fn back_out(&mut self, v: &View<'_>) -> Option<Flow> {
        if !self.sizes.reverse {
            return None;
        }
        let side = match self.circuit {
            Some(c) => c.obstacle,
            None => self.follow_side(v, None),
        };
        let c = self.reverse_choice(side);
        let room = self.sizes.reverse_min;
        let ok = self.reverse_free(v, side, room) >= room && self.guard_passes(&v.local, c.motion);
        ok.then(|| {
            self.reversed = false;
            let next = State::Reverse {
                travelled: self.sizes.step,
                side,
            };
            Transition::Act(c, next)
        })
    }
}
