//! What one cycle's perception says, computed once, and the guard that
//! checks every planned pose against the remembered points.

use alloc::vec::Vec;
use core::cell::OnceCell;
use core::f64::consts::PI;

/// Spacing of the headings the open side is looked for at (10°).
const OPEN_SIDE_STEP: f64 = PI / 18.0;

/// The first heading off the current one the open side is looked for at
/// (20°): nearer headings are the way ahead, not the side.
pub(super) const OPEN_SIDE_FIRST: f64 = 2.0 * OPEN_SIDE_STEP;

use crate::action::{Mode, Perception};
use crate::algorithms::Circuit;
use crate::antenna::AntennaReading;
use crate::drive::Motion;
use crate::geom::{Point, Pose, distance, vector_heading, wrap_angle};
use crate::maxrange::Scan;

use super::reach::Frame;
use super::{FRONT_LEFT, FRONT_RIGHT, GUARD_MARGIN, GUARD_MEMORY_FACTOR, LEAVE_CONE, PolylineBug};

/// What one cycle's perception says. The few figures every state reads
/// are computed at once; the rest when a state first asks (a cell each),
/// from what the view holds as it was taken, so an answer never depends
/// on whether or when it was asked.
#[derive(Debug, Clone)]
pub(super) struct View<'a> {
    pub(super) pose: Pose,
    pub(super) goal: Point,
    pub(super) d_goal: f64,
    /// Heading error toward T, wrapped to (−π, π].
    pub(super) goal_error: f64,
    /// The point motion to goal heads for: T, or TangentBug's tangent
    /// point on the way round what blocks it.
    pub(super) aim: Point,
    /// d(X, aim).
    pub(super) d_aim: f64,
    /// Heading error toward the aim, wrapped to (−π, π].
    pub(super) aim_error: f64,
    /// TangentBug's d_reach of the tangent points (infinite for the
    /// other rules).
    pub(super) tangent_reach: f64,
    /// Free distance F along the heading (boundary following).
    pub(super) free: f64,
    /// Dscs touches (or will within the contact slack).
    pub(super) contact: bool,
    /// Nearest-point distance and count in the rectangle's left and right halves.
    pub(super) left: (f64, u32),
    pub(super) right: (f64, u32),
    /// This cycle's scan, if any, and its world points.
    scan: Option<&'a Scan>,
    points: &'a [Point],
    /// The boundary following as the view was taken: the side
    /// [`View::side_open`] looks toward.
    circuit: Option<Circuit>,
    go_ahead: OnceCell<f64>,
    side_open: OnceCell<bool>,
    ahead_open: OnceCell<bool>,
    pass: OnceCell<f64>,
    go: OnceCell<f64>,
    outer_hit: OnceCell<bool>,
    open: OnceCell<(f64, f64)>,
}

impl<'a> View<'a> {
    /// The view of perception `p`, for `bug` as it is now, with motion to
    /// goal heading for `aim` (T but for TangentBug) and TangentBug's
    /// `tangent_reach`.
    pub(super) fn new(
        bug: &PolylineBug,
        p: &Perception<'a>,
        readings: &[AntennaReading],
        aim: Point,
        tangent_reach: f64,
    ) -> Self {
        let points: &[Point] = p.scan.map_or(&[], |s| &s.points);
        let free = bug.reach.corridor_free_distance(&p.pose, points);
        let reading = |i: usize| readings.get(i).copied().unwrap_or(AntennaReading::CLEAR);
        let half = |r: AntennaReading| (r.nearest_distance, r.count);
        let error = |at: Point| wrap_angle(vector_heading(at - p.pose.position()) - p.pose.theta);
        Self {
            pose: p.pose,
            goal: p.goal,
            d_goal: distance(p.pose.position(), p.goal),
            goal_error: error(p.goal),
            aim,
            d_aim: distance(p.pose.position(), aim),
            aim_error: error(aim),
            tangent_reach,
            free,
            contact: free <= bug.contact_slack(),
            left: half(reading(FRONT_LEFT)),
            right: half(reading(FRONT_RIGHT)),
            scan: p.scan,
            points,
            circuit: bug.circuit,
            go_ahead: OnceCell::new(),
            side_open: OnceCell::new(),
            ahead_open: OnceCell::new(),
            pass: OnceCell::new(),
            go: OnceCell::new(),
            outer_hit: OnceCell::new(),
            open: OnceCell::new(),
        }
    }

    /// A view with T `d_goal` straight ahead and the way toward it
    /// given, not measured (the unit tests').
    #[cfg(test)]
    pub(super) fn fixed(d_goal: f64, pass: f64, go: f64) -> View<'static> {
        View {
            pose: Pose::new(0.0, 0.0, 0.0),
            goal: Point::new(d_goal, 0.0),
            d_goal,
            goal_error: 0.0,
            aim: Point::new(d_goal, 0.0),
            d_aim: d_goal,
            aim_error: 0.0,
            tangent_reach: f64::INFINITY,
            free: go,
            contact: false,
            left: (f64::INFINITY, 0),
            right: (f64::INFINITY, 0),
            scan: None,
            points: &[],
            circuit: None,
            go_ahead: go.into(),
            side_open: false.into(),
            ahead_open: false.into(),
            pass: pass.into(),
            go: go.into(),
            outer_hit: false.into(),
            open: (0.0, 0.0).into(),
        }
    }

    /// The sensed points and the remembered ones, in that order.
    fn known<'b>(&'b self, bug: &'b PolylineBug) -> impl Iterator<Item = Point> + Clone + 'b {
        self.points.iter().chain(&bug.near).copied()
    }

    /// Whether the body's corridor along `theta` is free for the Dscb
    /// diameter.
    fn open_along(&self, bug: &PolylineBug, theta: f64) -> bool {
        let f = Frame::new(&Pose::new(self.pose.x, self.pose.y, theta));
        bug.reach.pass_within(&f, self.known(bug)) >= bug.open_side
    }

    /// How far ahead along the heading the last place to turn lies before
    /// Dscs meets the body's corridor ([`Reach::go_distance`](super::Reach::go_distance)).
    pub(super) fn go_ahead(&self, bug: &PolylineBug) -> f64 {
        *self
            .go_ahead
            .get_or_init(|| bug.reach.go_within(&Frame::new(&self.pose), self.known(bug)))
    }

    /// The body's corridor along some heading 20°–90° toward the
    /// obstacle's side is free for the Dscb diameter (boundary following
    /// only): the boundary turns away there, e.g. the mouth of a doorway.
    pub(super) fn side_open(&self, bug: &PolylineBug) -> bool {
        *self.side_open.get_or_init(|| {
            self.circuit.is_some_and(|c| {
                let sign = c.approach_side().sign();
                (2..=9).any(|k| self.open_along(bug, self.pose.theta + sign * f64::from(k) * OPEN_SIDE_STEP))
            })
        })
    }

    /// The body's corridor ahead is free for the Dscb diameter.
    pub(super) fn ahead_open(&self, bug: &PolylineBug) -> bool {
        *self.ahead_open.get_or_init(|| self.open_along(bug, self.pose.theta))
    }

    /// Whether T lies within `LEAVE_CONE` of the heading, where the way
    /// toward it is measured ([`View::pass`], [`View::go`]).
    pub(super) fn toward_in_view(&self) -> bool {
        libm::fabs(self.goal_error) <= LEAVE_CONE
    }

    /// Whether the aim lies within `LEAVE_CONE` of the heading, where
    /// [`View::pass`] and [`View::go`] are measured (T but for TangentBug).
    pub(super) fn aim_in_view(&self) -> bool {
        libm::fabs(self.aim_error) <= LEAVE_CONE
    }

    /// The frame along the direction to the aim.
    fn aim_frame(&self) -> Frame {
        let heading = vector_heading(self.aim - self.pose.position());
        Frame::new(&Pose::new(self.pose.x, self.pose.y, heading))
    }

    /// Toward the aim (when [`View::aim_in_view`]): the free length of the
    /// body's corridor ([`Reach::pass_distance`](super::Reach::pass_distance)).
    pub(super) fn pass(&self, bug: &PolylineBug) -> f64 {
        *self
            .pass
            .get_or_init(|| bug.reach.pass_within(&self.aim_frame(), self.known(bug)))
    }

    /// Toward the aim (when [`View::aim_in_view`]): go-to-goal's distance to
    /// its next hit point ([`Reach::go_distance`](super::Reach::go_distance)).
    pub(super) fn go(&self, bug: &PolylineBug) -> f64 {
        *self
            .go
            .get_or_init(|| bug.reach.go_within(&self.aim_frame(), self.known(bug)))
    }

    /// Dscb sees a point.
    pub(super) fn outer_hit(&self, bug: &PolylineBug) -> bool {
        *self
            .outer_hit
            .get_or_init(|| bug.reach.outer_in_corridor(&self.pose, self.points))
    }

    /// Sum of the scan's ranges left and right of the heading.
    pub(super) fn open(&self) -> (f64, f64) {
        *self.open.get_or_init(|| {
            let mut open = (0.0, 0.0);
            if let Some(scan) = self.scan {
                for (i, r) in scan.ranges.iter().enumerate() {
                    let a = wrap_angle(scan.ray_angle(i) - self.pose.theta);
                    if a > 0.0 {
                        open.0 += r;
                    } else if a < 0.0 {
                        open.1 += r;
                    }
                }
            }
            open
        })
    }
}

impl PolylineBug {
    /// every point a turn of the body could meet, and every point that can
    /// forbid a stop on the way to T in the sliver the sensor does not see
    /// when T lies `LEAVE_CONE` off the heading.
    pub(super) fn memory_radius(&self) -> f64 {
        self.reach.turn_radius / libm::cos(LEAVE_CONE) + 2.0 * self.step
    }

    /// Keeps the sensed points near the car, old and new, and lists them
    /// for this cycle's passes.
    pub(super) fn remember(&mut self, pose: &Pose, points: &[Point]) {
        let reach = self.memory_radius();
        let here = pose.position();
        self.nearby.remember(here, reach, points);
        self.guarded.remember(here, GUARD_MEMORY_FACTOR * reach, points);
        self.near.clear();
        self.near.extend(self.nearby.points());
    }

    /// Whether the body at `pose`, grown by `GUARD_MARGIN`, keeps clear of
    /// every point the guard's memory holds.
    pub(super) fn clear_at(&self, pose: &Pose) -> bool {
        let (hl, hw, reach) = self.guard_box();
        let f = Frame::new(pose);
        self.guarded
            .near(pose.position(), reach)
            .all(|q| outside_box(&f, q, hl, hw))
    }

    /// The guard's box: the body's half-length and half-width grown by
    /// `GUARD_MARGIN`, and its half-diagonal.
    fn guard_box(&self) -> (f64, f64, f64) {
        let (hl, hw) = (
            self.body.length / 2.0 + GUARD_MARGIN,
            self.body.width / 2.0 + GUARD_MARGIN,
        );
        (hl, hw, libm::sqrt(hl * hl + hw * hw))
    }

    /// Whether the car could turn on the spot at `at`: no remembered point
    /// within the reach's turn radius.
    pub(super) fn turnable_at(&self, at: Point) -> bool {
        let rr = self.reach.turn_radius;
        self.near.iter().all(|&q| distance(q, at) >= rr)
    }

    /// Whether the guard lets the car turn on the spot by `angle`, in
    /// steps of at most the turn per cycle.
    ///
    /// Every heading is [`PolylineBug::clear_at`]'s test, but the points
    /// near the spot are looked up once: the centre does not move, and at
    /// step 0.02 a quarter turn is 1 500 headings (the lookups were three
    /// fifths of TangentBug's time on the default map).
    pub(super) fn can_rotate(&self, pose: &Pose, angle: f64) -> bool {
        let n = libm::ceil(libm::fabs(angle) / self.max_turn).max(0.0) as u32;
        if n == 0 {
            return true;
        }
        let (hl, hw, reach) = self.guard_box();
        let near: Vec<Point> = self.guarded.near(pose.position(), reach).collect();
        (1..=n).all(|k| {
            let a = angle * f64::from(k) / f64::from(n);
            let f = Frame::new(&Pose::new(pose.x, pose.y, pose.theta + a));
            near.iter().all(|&q| outside_box(&f, q, hl, hw))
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
}

/// Whether `q` lies outside the box of half-length `hl` and half-width
/// `hw` round the origin of frame `f` (on its edge counts as outside).
fn outside_box(f: &Frame, q: Point, hl: f64, hw: f64) -> bool {
    let l = f.local(q);
    libm::fabs(l.x) >= hl || libm::fabs(l.y) >= hw
}
