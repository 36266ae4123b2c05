//! What one cycle's perception says, computed once, and the guard that
//! checks every planned pose against the remembered points.

use alloc::vec::Vec;
use core::f64::consts::PI;

/// Spacing of the headings the open side is looked for at (10°).
const OPEN_SIDE_STEP: f64 = PI / 18.0;

/// The first heading off the current one the open side is looked for at
/// (20°): nearer headings are the way ahead, not the side.
pub(super) const OPEN_SIDE_FIRST: f64 = 2.0 * OPEN_SIDE_STEP;

use crate::action::{Mode, Perception};
use crate::antenna::AntennaReading;
use crate::drive::Motion;
use crate::geom::{Point, Pose, distance, vector_heading, wrap_angle};

use super::{FRONT_LEFT, FRONT_RIGHT, GUARD_MARGIN, GUARD_MEMORY_FACTOR, LEAVE_CONE, PolylineBug};

/// What one cycle's perception says, computed once.
#[derive(Debug, Clone, Copy)]
pub(super) struct View {
    pub(super) pose: Pose,
    pub(super) goal: Point,
    pub(super) d_goal: f64,
    /// Heading error toward T, wrapped to (−π, π].
    pub(super) goal_error: f64,
    /// Free distance F along the heading (boundary following).
    pub(super) free: f64,
    /// How far ahead along the heading the last place to turn lies before
    /// Dscs meets the body's corridor ([`Reach::go_distance`]).
    pub(super) go_ahead: f64,
    /// The body's corridor along some heading 20°–90° toward the
    /// obstacle's side is free for the Dscb diameter (boundary following
    /// only): the boundary turns away there, e.g. the mouth of a doorway.
    pub(super) side_open: bool,
    /// The body's corridor ahead is free for the Dscb diameter.
    pub(super) ahead_open: bool,
    /// The way toward T, when T lies within `LEAVE_CONE` of the heading.
    pub(super) toward: Option<Toward>,
    /// Dscs touches (or will within the contact slack).
    pub(super) contact: bool,
    /// Dscb sees a point.
    pub(super) outer_hit: bool,
    /// Nearest-point distance and count in the rectangle's left and right halves.
    pub(super) left: (f64, u32),
    pub(super) right: (f64, u32),
    /// Sum of the scan's ranges left and right of the heading.
    pub(super) open: (f64, f64),
}

/// Distances measured along the direction to T.
#[derive(Debug, Clone, Copy)]
pub(super) struct Toward {
    /// Free length of the body's corridor ([`Reach::pass_distance`]).
    pub(super) pass: f64,
    /// Go-to-goal's distance to its next hit point ([`Reach::go_distance`]).
    pub(super) go: f64,
}

impl PolylineBug {
    /// every point a turn of the body could meet, and every point that can
    /// forbid a stop on the way to T in the sliver the sensor does not see
    /// when T lies `LEAVE_CONE` off the heading.
    pub(super) fn memory_radius(&self) -> f64 {
        self.reach.turn_radius / libm::cos(LEAVE_CONE) + 2.0 * self.step
    }

    /// Keeps the sensed points near the car, old and new.
    pub(super) fn remember(&mut self, pose: &Pose, points: &[Point]) {
        let reach = self.memory_radius();
        let here = pose.position();
        self.nearby.remember(here, reach, points);
        self.guarded.remember(here, GUARD_MEMORY_FACTOR * reach, points);
    }

    /// Whether the body at `pose`, grown by `GUARD_MARGIN`, keeps clear of
    /// every point the guard's memory holds.
    pub(super) fn clear_at(&self, pose: &Pose) -> bool {
        let (hl, hw) = (
            self.body.length / 2.0 + GUARD_MARGIN,
            self.body.width / 2.0 + GUARD_MARGIN,
        );
        let reach = libm::sqrt(hl * hl + hw * hw);
        self.guarded.near(pose.position(), reach).all(|q| {
            let l = pose.to_local(q);
            libm::fabs(l.x) >= hl || libm::fabs(l.y) >= hw
        })
    }

    /// Whether the car could turn on the spot at `at`: no remembered point
    /// within the reach's turn radius.
    pub(super) fn turnable_at(&self, at: Point) -> bool {
        let rr = self.reach.turn_radius;
        self.nearby.points().all(|q| distance(q, at) >= rr)
    }

    /// Whether the guard lets the car turn on the spot by `angle`, in
    /// steps of at most the turn per cycle.
    pub(super) fn can_rotate(&self, pose: &Pose, angle: f64) -> bool {
        let n = libm::ceil(libm::fabs(angle) / self.max_turn).max(0.0) as u32;
        (1..=n).all(|k| {
            let a = angle * f64::from(k) / f64::from(n);
            self.clear_at(&Pose::new(pose.x, pose.y, pose.theta + a))
        })
    }

    pub(super) fn turn(&self, pose: &Pose, angle: f64, mode: Mode) -> Option<(Motion, Mode)> {
        let next = Pose::new(pose.x, pose.y, pose.theta + angle);
        self.clear_at(&next).then_some((Motion::Turn { angle }, mode))
    }

    pub(super) fn straight(&self, pose: &Pose, d: f64, mode: Mode) -> Option<(Motion, Mode)> {
        let next = Pose::new(pose.x + d * pose.forward().x, pose.y + d * pose.forward().y, pose.theta);
        self.clear_at(&next).then_some((Motion::Straight { distance: d }, mode))
    }

    pub(super) fn view(&self, p: &Perception<'_>, readings: &[AntennaReading]) -> View {
        let points: &[Point] = p.scan.map_or(&[], |s| &s.points);
        let free = self.reach.corridor_free_distance(&p.pose, points);
        let reading = |i: usize| readings.get(i).copied().unwrap_or(AntennaReading::CLEAR);
        let half = |r: AntennaReading| (r.nearest_distance, r.count);
        let to_goal = p.goal - p.pose.position();
        let goal_error = wrap_angle(vector_heading(to_goal) - p.pose.theta);
        let mut known: Vec<Point> = points.to_vec();
        known.extend(self.nearby.points());
        let go_ahead = self.reach.go_distance(&p.pose, &known);
        let open =
            |theta: f64| self.reach.pass_distance(&Pose::new(p.pose.x, p.pose.y, theta), &known) >= self.open_side;
        let ahead_open = open(p.pose.theta);
        let side_open = self.circuit.is_some_and(|c| {
            let sign = c.approach_side().sign();
            (2..=9).any(|k| open(p.pose.theta + sign * f64::from(k) * OPEN_SIDE_STEP))
        });
        let toward = (libm::fabs(goal_error) <= LEAVE_CONE).then(|| {
            let aim = Pose::new(p.pose.x, p.pose.y, vector_heading(to_goal));
            Toward {
                pass: self.reach.pass_distance(&aim, &known),
                go: self.reach.go_distance(&aim, &known),
            }
        });
        let mut open = (0.0, 0.0);
        if let Some(scan) = p.scan {
            for (i, r) in scan.ranges.iter().enumerate() {
                let a = wrap_angle(scan.ray_angle(i) - p.pose.theta);
                if a > 0.0 {
                    open.0 += r;
                } else if a < 0.0 {
                    open.1 += r;
                }
            }
        }
        View {
            pose: p.pose,
            goal: p.goal,
            d_goal: distance(p.pose.position(), p.goal),
            goal_error,
            free,
            go_ahead,
            side_open,
            ahead_open,
            toward,
            contact: free <= self.contact_slack(),
            outer_hit: self.reach.outer_in_corridor(&p.pose, points),
            left: half(reading(FRONT_LEFT)),
            right: half(reading(FRONT_RIGHT)),
            open,
        }
    }
}
