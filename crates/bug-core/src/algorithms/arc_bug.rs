//! Arc Bug (圆弧 BUG), patent CN 104020674 A, paragraphs \[0123\]–\[0129\]:
//! the polyline Bug's two modes for a four-wheeled car that cannot turn on
//! the spot. Every step is a straight step or an arc of radius at least
//! `min_turn_radius`, forwards or (in a multi-point turn) backwards, never
//! a turn on the spot; boundary following picks its arcs from the
//! tentacles.
//!
//! Entry point: [`ArcBug`], a state machine over [`State`] with a pure
//! `decide` (same perceptions in, same decisions out).
//!
//! # Antennae (触角)
//! Two rectangles from the body centre forward, `rect_antenna_length` (65)
//! long, centred on the heading. The patent prints the widths as "32, 38"
//! without saying which is which; the inner antenna must be the narrower,
//! so [`INNER`] = **Drecs**, `small_rect_width` 32, and [`OUTER`] =
//! **Drecb**, `large_rect_width` 38. Drecs touching starts boundary
//! following and ends approach-turns; Drecb clearing ends avoid-turns, and
//! it is the antenna whose clearing the tentacle prediction measures.
//!
//! # Tentacles (触须) and the selection rule
//! The tentacle block predicts, for each tentacle (arcs r_k = R_min·ρ^k on
//! both sides, after von Hundelshausen et al., "Driving with tentacles",
//! J. Field Robotics 25(9), 2008), the body's free length and the arc
//! length until Drecb clears, with the body grown by [`PLAN_MARGIN`]. As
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
//!   than the body plus twice [`PLAN_MARGIN`] (25), instead of detouring.
//!
//! # Go to goal, and why the hit comes before the antenna touches
//! A car cannot align on the spot: it follows the circle through X tangent
//! to its heading that passes through T (pure pursuit, radius
//! d(X,T)/(2·|sin α|) with α the bearing of T from the heading); when that
//! radius is below R_min (T inside the turning circle) it drives straight
//! until it is not. A car with R_min 60 needs √((R_min + W/2 + m)² +
//! (L/2 + m)²) − (L/2 + m) ≈ 58.6 free ahead of its (grown) front to turn
//! away from a wall it meets head-on (`turn_room`): more than the 50 by
//! which Drecs (65 from the centre) reaches past the front. So the hit
//! point H is where Drecs touches *or* where the free length along the
//! path drops to `turn_room`, whichever comes first; the same deadline
//! ends straight legs and, with Drecb clear, avoid-turns.
//!
//! # g(m) — the straight leg
//! With m the distance from the body to the nearest remembered obstacle
//! point and m₀ = (`large_rect_width` − `car_width`)/2 (how far Drecb
//! reaches past the body's side), the straight leg is
//! g(m) = `straight_distance` · clamp(2 − m/m₀, ½, 2): twice the base
//! distance when the car is touching, the base distance at m₀, half of it
//! from 1.5·m₀ on. A car close to the obstacle moves away longer before it
//! turns back toward it.
//!
//! # Leave condition (脱离条件)
//! Checked on straight legs and approach-turns with T in the front half and
//! outside the turning circle (a direct pursuit arc exists; else no leave):
//! with the pursuit path P to T (length |P|) and F the sensed free length
//! along it (only as far as the sensor vouches for, `sensor_range` − L/2):
//! - **VisBug** (Lumelsky & Skewis, IEEE Trans. SMC 20(5), 1990): F ≥ |P|,
//!   the whole way to T is in sight and free; or
//! - **DistBug** (Kamon & Rivlin, IEEE Trans. Robotics and Automation
//!   13(6), 1997): with f = F − `turn_room` − δ (δ = 2·step + 1) the length
//!   driven before a new hit can trigger, f > 0, |P| − f ≤ d(H, T) −
//!   `leave_margin` and d(X, T) < d(L′, T) − `leave_margin`: the next hit
//!   point is closer to T than H, and leave points get closer to T.
//!
//! # Reversing: the multi-point turn
//! A car cannot turn round in a pocket narrower than its U-turn,
//! 2·√((R_min + W/2)² + (L/2)²) = 147 with the defaults, nor turn away from
//! a wall nearer than `turn_room`; a real car then backs up. When no avoid
//! tentacle passes, there is no room ahead, and the freest forward motion
//! has less than `turn_room` free, the avoid-turn becomes a multi-point
//! turn (`ArcBug::manoeuvre`): forward on the tightest circle away from the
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
//! A reversing step is an arc step of radius R_min driven backwards, so
//! the trace keeps |κ| ≤ 1/R_min and never turns on the spot. The sensor
//! sees only ahead, so the way back is checked against the points sensed
//! or remembered near the car *and* must lie where the car has looked
//! (`ArcBug::seen`: on a ray of a kept scan, short of where that ray
//! stopped, or in its footprint at the start).
//!
//! # Termination
//! Goal within tolerance (the simulation); `unreachable` when, with no
//! leave point since H, the car comes back within [`ArcBug::return_radius`]
//! of H after having been twice as far and with its heading turned by at
//! least a half turn since H, or when its heading has turned by two full
//! turns since H (it is circling, e.g. round H's obstacle with T inside).
//! Both come within a bounded number of steps of a lap. A hit no closer to
//! T than the H of the circuit last left resumes that circuit (same H and
//! turning), so leaving and hitting again without progress counts toward
//! the same lap. `stuck` only when neither a forward motion nor a reversing
//! step passes the guard, or when the car has backed up 20 car lengths
//! (`REVERSE_BUDGET`) since the last new H or L: a dead end that backing
//! up cannot solve (multi-point turns that get it nowhere, e.g. a car
//! rocking between a forward and a reversing step), in bounded steps.
//!
//! # Safety
//! Planning uses the body grown by [`PLAN_MARGIN`]; every motion is then
//! checked one step ahead against the sensed points and the points
//! remembered near the car (the sensor is blind behind, where a turning
//! car's rear swings out) with the body grown by [`GUARD_MARGIN`]; a motion
//! that fails is replaced by the freest one that passes, or the run ends
//! `stuck`.
//!
//! # The patent's loop (\[0127\]–\[0129\]) and the code
//! | patent | code |
//! |---|---|
//! | from S, align with T, then go straight to it | [`State::GoToGoal`]: pursuit arc, then straight |
//! | when Drecs touches an obstacle: stop walking straight, hit point H | `go_to_goal`: `contact` or `turn_room` → [`Event::Hit`] |
//! | avoid-turn on the minimum-radius tentacle, away from the obstacle side (left → turn right) | [`State::AvoidTurn`]: tightest passable tentacle on `follow.opposite()` |
//! | until Drecb just stops seeing the obstacle, or that direction can no longer pass | `avoid_turn`: `!outer.hit` (and room ahead) → [`State::Straight`]; none passable → straight |
//! | walk straight until g(m), or until the leave condition holds (then go straight for T) | [`State::Straight`]: `travelled ≥ target`; `leave_holds` → [`Event::Leave`] |
//! | approach-turn on the minimum-radius tentacle, opposite to the avoid-turn | [`State::ApproachTurn`]: tightest passable tentacle on `follow` |
//! | until Drecs meets an obstacle (avoid-turn again) … | `approach_turn`: `contact` → [`State::AvoidTurn`] |
//! | … or the car is aligned with T and the leave condition holds (go to T) | `approach_turn`: `leave_holds` → [`State::GoToGoal`] |
//! | ends at T | the simulation's goal check |
//!
//! | (silent) no forward way on | `avoid_turn` → `manoeuvre`: multi-point turn with [`State::Reverse`] |
//!
//! Our additions where the patent is silent: the approach-turn also ends
//! after `approach_angle_deg` of turning (as in polyline Bug) or when no
//! approach tentacle passes (then straight), and it takes no tentacle from
//! whose end no tentacle is free (it would lead into a pocket); the
//! obstacle side is fixed from H to L, so the car keeps the obstacle on
//! one side; reversing as above.

use alloc::vec::Vec;
use core::f64::consts::PI;

use crate::action::{Algorithm, Decision, Event, Mode, Needs, Outcome, Perception};
use crate::antenna::{Antenna, AntennaReading, AntennaShape};
use crate::collision::Body;
use crate::drive::{DriveLimits, Motion, drive};
use crate::geom::{Point, Pose, Side, distance, vector_heading, wrap_angle};
use crate::maxrange::Scan;
use crate::params::Params;
use crate::tentacle::{Tentacle, TentaclePrediction, TentacleSet, free_length_local};

/// Index of Drecs, the inner (narrower) rectangular antenna.
pub const INNER: usize = 0;
/// Index of Drecb, the outer (wider) rectangular antenna.
pub const OUTER: usize = 1;
/// Clearance every planned path keeps from sensed points (map units).
pub const PLAN_MARGIN: f64 = 0.5;
/// Clearance the one-step guard demands; below [`PLAN_MARGIN`] so planned
/// motions pass it.
pub const GUARD_MARGIN: f64 = 0.25;
/// Pursuit radii above this drive straight (no cancellation in the drive).
const STRAIGHT_RADIUS: f64 = 1e6;
/// Remembered points closer than this to one already kept are dropped.
const MEMORY_SPACING: f64 = 0.5;
/// At most this many remembered points.
const MEMORY_CAP: usize = 4096;
/// A reversing leg backs at least this far (map units) before a forward
/// tentacle may end it, so that the legs of a multi-point turn are not
/// one step each.
const REVERSE_MIN: f64 = 4.0;
/// Backing up more than this many car lengths without a new hit point or
/// a leave point ends the run `stuck`: the multi-point turns are not
/// getting the car anywhere.
const REVERSE_BUDGET: f64 = 20.0;
/// Spacing of the samples on the body outline and along the reversing
/// path that the reversing checks test (map units).
const REVERSE_SAMPLE: f64 = 1.0;
/// A new viewpoint is kept when no kept one is this close (map units) and
/// within [`VIEWPOINT_TURN`] of its heading.
const VIEWPOINT_SPACING: f64 = 4.0;
/// Heading difference (radians) under which viewpoints count as alike.
const VIEWPOINT_TURN: f64 = 0.5;
/// At most this many viewpoints.
const VIEWPOINT_CAP: usize = 512;
/// A point counts as seen free when this much short of where its rays
/// stopped (map units).
const SEEN_MARGIN: f64 = 0.5;

/// What the car is doing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum State {
    /// Following the pursuit arc (or straight line) to T.
    GoToGoal,
    /// Turning away from the obstacle (避开转弯).
    AvoidTurn,
    /// Straight away from the obstacle: `travelled` of `target` = g(m).
    Straight {
        /// Distance driven on this leg.
        travelled: f64,
        /// Length of this leg, g(m).
        target: f64,
    },
    /// Turning back toward the obstacle (接近转弯).
    ApproachTurn {
        /// Heading change so far, radians.
        turned: f64,
    },
    /// Backing up on the tightest circle steered to `side` (the obstacle
    /// side), so the nose swings away from the obstacle: the reversing leg
    /// of a multi-point turn (module documentation).
    Reverse {
        /// Distance backed so far.
        travelled: f64,
        /// Steering side.
        side: Side,
    },
}

/// One boundary following, from hit point H to leave point L.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Circuit {
    /// Hit point H.
    pub hit: Point,
    /// d(H, T).
    pub hit_distance: f64,
    /// The side the obstacle is kept on, fixed from H to L: approach-turns
    /// turn toward it, avoid-turns away from it.
    pub follow: Side,
    /// Signed heading change since H, radians.
    pub turned: f64,
    /// Whether the car has been farther than twice the return radius from H.
    pub went_away: bool,
}

/// Distances derived from the parameters once.
#[derive(Debug, Clone)]
struct Sizes {
    step: f64,
    r_min: f64,
    limits: DriveLimits,
    real: Body,
    plan: Body,
    guard: Body,
    turn_room: f64,
    slack: f64,
    reserve: f64,
    horizon: f64,
    lookahead: f64,
    spacing: f64,
    sight: f64,
    reach: f64,
    memory_radius: f64,
    side_reach: f64,
    straight_distance: f64,
    approach_angle: f64,
    leave_margin: f64,
    reverse_min: f64,
    reverse_max: f64,
    sensor_range: f64,
}

impl Sizes {
    fn new(p: &Params) -> Self {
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
        }
    }
}

/// The arc Bug algorithm.
#[derive(Debug, Clone)]
pub struct ArcBug {
    antennae: [Antenna; 2],
    sizes: Sizes,
    state: State,
    circuit: Option<Circuit>,
    /// d(L′, T) of the last leave point (∞ before the first).
    last_leave_distance: f64,
    /// The circuit left at the last leave point, resumed when the next hit
    /// point is no closer to T than its H (the leave brought no progress).
    left: Option<Circuit>,
    /// Sensed points near the car, kept while it is blind to them.
    memory: Vec<Point>,
    last_theta: Option<f64>,
    want_tentacles: bool,
    /// The start pose: the body's footprint there is known free.
    start: Option<Pose>,
    /// Poses the sensor has looked from, a few units apart, kept while
    /// near the car ([`ArcBug::seen`]).
    viewpoints: Vec<Viewpoint>,
    /// Whether the last leg of a multi-point turn was a reversing one (the
    /// next is then a forward one).
    reversed: bool,
    /// Distance backed since the last new hit point or leave point.
    backed: f64,
}

/// One scan kept for [`ArcBug::seen`]: where it was taken from and how far
/// each ray went, so the space each ray crossed is known to be free.
#[derive(Debug, Clone)]
struct Viewpoint {
    pose: Pose,
    angle_min: f64,
    angle_increment: f64,
    ranges: Vec<f32>,
}

impl Viewpoint {
    /// Whether the world point `q` lies on a ray of this scan short of
    /// where the ray stopped (by [`SEEN_MARGIN`]), on both rays around its
    /// bearing.
    fn sees(&self, q: Point) -> bool {
        let d = q - self.pose.position();
        let r = libm::sqrt(d.x * d.x + d.y * d.y);
        if self.angle_increment.is_nan() || self.angle_increment <= 0.0 {
            return false;
        }
        let at = (wrap_angle(vector_heading(d) - self.pose.theta) - self.angle_min) / self.angle_increment;
        if at < 0.0 {
            return false;
        }
        let (i, j) = (libm::floor(at) as usize, libm::ceil(at) as usize);
        match (self.ranges.get(i), self.ranges.get(j)) {
            (Some(&a), Some(&b)) => r + SEEN_MARGIN < f64::from(a.min(b)),
            _ => false,
        }
    }
}

/// What one cycle's perception gives, in the car frame.
struct View<'a> {
    pose: Pose,
    goal: Point,
    /// Sensed and remembered points near enough to matter, car frame.
    local: Vec<Point>,
    /// Remembered points only, car frame.
    remembered: Vec<Point>,
    inner: AntennaReading,
    outer: AntennaReading,
    predictions: &'a [TentaclePrediction],
    set: &'a TentacleSet,
}

/// A chosen motion with its mode and tentacle.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Choice {
    motion: Motion,
    mode: Mode,
    tentacle: Option<usize>,
}

/// The outcome of one state's logic.
enum Flow {
    Drive(Choice),
    Enter(State),
}

impl ArcBug {
    /// An arc Bug driver for `params`.
    pub fn new(params: &Params) -> Self {
        Self {
            antennae: [
                Antenna {
                    name: "Drecs",
                    shape: AntennaShape::front_rectangle(params.rect_antenna_length, params.small_rect_width),
                },
                Antenna {
                    name: "Drecb",
                    shape: AntennaShape::front_rectangle(params.rect_antenna_length, params.large_rect_width),
                },
            ],
            sizes: Sizes::new(params),
            state: State::GoToGoal,
            circuit: None,
            last_leave_distance: f64::INFINITY,
            left: None,
            memory: Vec::new(),
            last_theta: None,
            want_tentacles: true,
            start: None,
            viewpoints: Vec::new(),
            reversed: false,
            backed: 0.0,
        }
    }

    /// The current state.
    pub fn state(&self) -> State {
        self.state
    }

    /// The current boundary following, if any.
    pub fn circuit(&self) -> Option<Circuit> {
        self.circuit
    }

    /// How close to H the car must come back to close a lap: the body's
    /// length plus width (the boundary-following band is about that wide).
    pub fn return_radius(&self) -> f64 {
        self.sizes.real.length + self.sizes.real.width
    }

    /// Free length along the straight line ahead for the planning body.
    fn straight_free(&self, local: &[Point], cap: f64) -> f64 {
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
    fn motion_free(&self, local: &[Point], motion: Motion, cap: f64) -> f64 {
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
    fn pursuit(&self, pose: &Pose, goal: Point) -> (Motion, f64) {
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

    /// Whether a Drecs contact is a wall: sensed points on one side only,
    /// or the body's path blocked within the tentacle length.
    fn contact(&self, v: &View<'_>, path_free: f64, path_length: f64) -> bool {
        let r = &v.inner;
        let gap = r.left_count > 0 && r.left_count < r.count;
        r.hit && (!gap || path_free < path_length.min(self.sizes.horizon))
    }

    /// Whether tentacle `index` passes for an avoid-turn (`avoid`) or an
    /// approach-turn: the selection rule of the module documentation.
    fn passable(&self, v: &View<'_>, index: usize, avoid: bool) -> bool {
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
    fn end_escapes(&self, v: &View<'_>, index: usize) -> bool {
        v.set
            .tentacles
            .get(index)
            .and_then(|t| t.samples.last())
            .is_some_and(|end| self.escape_exists(v, end))
    }

    /// The tightest passable tentacle on `side`.
    fn tightest(&self, v: &View<'_>, side: Side, avoid: bool) -> Option<(usize, f64)> {
        let per_side = v.set.tentacles.len() / 2;
        (0..per_side)
            .map(|k| v.set.index(side, k))
            .find(|&i| self.passable(v, i, avoid))
            .and_then(|i| v.set.tentacles.get(i).map(|t| (i, t.radius)))
    }

    fn arc(&self, side: Side, radius: f64, mode: Mode, tentacle: Option<usize>) -> Choice {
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

    fn straight_choice(&self, mode: Mode) -> Choice {
        Choice {
            motion: Motion::Straight {
                distance: self.sizes.step,
            },
            mode,
            tentacle: None,
        }
    }

    /// g(m): the straight leg's length (module documentation).
    fn straight_leg(&self, local: &[Point]) -> State {
        let m = local
            .iter()
            .map(|&p| self.sizes.real.distance_local(p))
            .fold(f64::INFINITY, f64::min);
        let factor = (2.0 - m / self.sizes.side_reach).clamp(0.5, 2.0);
        State::Straight {
            travelled: 0.0,
            target: self.sizes.straight_distance * factor,
        }
    }

    /// The side the obstacle lies on: where most of Drecb's points are,
    /// else Drecs's, else those of the strip the body sweeps straight ahead;
    /// `None` when it is dead ahead.
    fn obstacle_side(&self, v: &View<'_>) -> Option<Side> {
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
    fn follow_side(&self, v: &View<'_>, current: Option<Side>) -> Side {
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

    /// Starts a boundary following at X: hit point H and the obstacle side.
    /// A hit no closer to T than the H of the circuit last left resumes that
    /// circuit instead (same H, its turning kept), so leaving and hitting
    /// again without progress cannot go on for ever.
    fn hit(&mut self, v: &View<'_>, events: &mut Vec<Event>) {
        let x = v.pose.position();
        let d = distance(x, v.goal);
        let follow = self.follow_side(v, None);
        match self.left.take() {
            Some(c) if d >= c.hit_distance - self.sizes.leave_margin => {
                self.circuit = Some(Circuit { follow, ..c });
            }
            _ => {
                self.circuit = Some(Circuit {
                    hit: x,
                    hit_distance: d,
                    follow,
                    turned: 0.0,
                    went_away: false,
                });
                self.backed = 0.0;
                events.push(Event::Hit(x));
            }
        }
    }

    /// Enters an avoid-turn away from the obstacle now in the way. The side
    /// is decided anew, as the patent says, only when an antenna touches:
    /// an obstacle seen farther ahead is part of the one being followed.
    fn avoid_again(&mut self, v: &View<'_>) -> Flow {
        let current = self.circuit.map(|c| c.follow);
        let touched = v.outer.hit || v.inner.hit;
        let follow = if touched {
            Some(self.follow_side(v, current))
        } else {
            current
        };
        if let (Some(c), Some(f)) = (self.circuit.as_mut(), follow) {
            c.follow = f;
        }
        Flow::Enter(State::AvoidTurn)
    }

    /// Whether driving on along `motion` until the turn deadline (the free
    /// length `free` less `turn_room`) leaves no way out: from the pose
    /// there, no tentacle is free for its whole length. A car must then turn
    /// now, before the way narrows.
    fn doomed(&self, v: &View<'_>, motion: Motion, free: f64) -> bool {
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
    fn escape_exists(&self, v: &View<'_>, at: &Pose) -> bool {
        let s = &self.sizes;
        let there: Vec<Point> = v.local.iter().map(|&p| at.to_local(p)).collect();
        v.set
            .tentacles
            .iter()
            .any(|t| free_length_local(&there, t, s.spacing, s.horizon, &s.plan) >= s.horizon)
    }

    /// The leave condition (module documentation).
    fn leave_holds(&self, v: &View<'_>) -> bool {
        let Some(c) = self.circuit else {
            return false;
        };
        let s = &self.sizes;
        let d = distance(v.pose.position(), v.goal);
        let (motion, path) = self.pursuit(&v.pose, v.goal);
        if !path.is_finite() {
            // No direct arc (T behind or inside the turning circle): no
            // leave. Leaving for a manoeuvre toward a T behind sent the car
            // wandering through clutter; following on brings T ahead.
            return false;
        }
        let free = self.motion_free(&v.local, motion, path.min(s.sight));
        let f = free - s.turn_room - s.slack;
        let vis = free >= path;
        let dist =
            f > 0.0 && path - f <= c.hit_distance - s.leave_margin && d < self.last_leave_distance - s.leave_margin;
        // Leaving only to hit again at once would cycle.
        (vis || dist) && !self.blocked(v, motion, path)
    }

    /// Whether going on along the pursuit `motion` (path length `path`) is
    /// a hit: the way to T not free and the turn deadline reached, a Drecs
    /// contact with a wall, or no way out at the deadline.
    fn blocked(&self, v: &View<'_>, motion: Motion, path: f64) -> bool {
        let s = &self.sizes;
        if !path.is_finite() {
            // A manoeuvre, chosen free for the tentacle length: blocked when
            // there was none, or when Drecs touches a wall.
            let free = self.motion_free(&v.local, motion, s.horizon);
            return free < s.horizon || self.contact(v, free, f64::INFINITY);
        }
        let free = self.motion_free(&v.local, motion, path.min(s.lookahead));
        // A free way to T is never blocked, whatever the antennae touch beyond it.
        free < path && (free < s.turn_room + s.slack || self.contact(v, free, path) || self.doomed(v, motion, free))
    }

    fn leave(&mut self, v: &View<'_>, events: &mut Vec<Event>) -> Flow {
        let x = v.pose.position();
        events.push(Event::Leave(x));
        self.last_leave_distance = distance(x, v.goal);
        self.left = self.circuit.take();
        self.backed = 0.0;
        Flow::Enter(State::GoToGoal)
    }

    /// The way toward T: [`ArcBug::pursuit`] when it is a direct arc, or
    /// when its manoeuvre (tightest turn toward T, or straight while T is
    /// inside the turning circle) is free for the tentacle length.
    /// Otherwise the car takes, among the tentacles and the straight line
    /// free for their whole length, the one whose end E leaves the shortest
    /// car path to T ([`car_path_to_point`]).
    fn toward_goal(&self, v: &View<'_>) -> (Motion, f64, Option<usize>) {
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

    fn go_to_goal(&mut self, v: &View<'_>, events: &mut Vec<Event>) -> Flow {
        let s = &self.sizes;
        let (motion, path, tentacle) = self.toward_goal(v);
        let free = self.motion_free(&v.local, motion, path.min(s.lookahead));
        self.want_tentacles = free < path.min(s.lookahead) || v.outer.hit || !path.is_finite();
        if self.blocked(v, motion, path) {
            self.hit(v, events);
            return Flow::Enter(State::AvoidTurn);
        }
        Flow::Drive(Choice {
            motion,
            mode: Mode::GoToGoal,
            tentacle,
        })
    }

    fn avoid_turn(&mut self, v: &View<'_>) -> Flow {
        let Some(c) = self.circuit else {
            return Flow::Enter(State::GoToGoal);
        };
        self.want_tentacles = true;
        let ahead = self.straight_free(&v.local, self.sizes.lookahead);
        let straight = Motion::Straight {
            distance: self.sizes.step,
        };
        let room = ahead >= self.sizes.turn_room + self.sizes.slack && !self.doomed(v, straight, ahead);
        if !v.outer.hit && room {
            return Flow::Enter(self.straight_leg(&v.local));
        }
        let away = c.follow.opposite();
        match self.tightest(v, away, true) {
            Some((i, r)) => Flow::Drive(self.arc(away, r, Mode::AvoidTurn, Some(i))),
            // The avoid direction no longer passes: stop turning.
            None if room => Flow::Enter(self.straight_leg(&v.local)),
            None => self.manoeuvre(v, c.follow),
        }
    }

    /// No avoid tentacle passes and there is no room ahead: the freest
    /// motion while it has room to turn (`turn_room`), else a multi-point
    /// turn — forward on the tightest circle away from the `follow` side
    /// while the body has `slack` free along it, then back on the tightest
    /// circle steered toward that side ([`State::Reverse`]), alternating.
    fn manoeuvre(&mut self, v: &View<'_>, follow: Side) -> Flow {
        let s = &self.sizes;
        let (free, escape) = self.escape_free(v, Mode::AvoidTurn);
        if free >= s.turn_room {
            return Flow::Drive(escape);
        }
        let forward = self.arc(follow.opposite(), s.r_min, Mode::AvoidTurn, None);
        let ahead = self.motion_free(&v.local, forward.motion, s.horizon);
        let back = self.reverse_free(v, follow, s.reverse_min);
        let reverse = Flow::Enter(State::Reverse {
            travelled: 0.0,
            side: follow,
        });
        match (self.reversed, ahead >= s.slack, back >= s.reverse_min) {
            (true, true, _) | (false, true, false) => Flow::Drive(forward),
            (_, _, true) => {
                self.reversed = false;
                reverse
            }
            _ => Flow::Drive(escape),
        }
    }

    /// The reversing leg: back on the tightest circle steered to `side`
    /// until a forward avoid tentacle passes (after at least `reverse_min`),
    /// `reverse_max` has been backed, or the way back has less than `slack`.
    fn reverse(&mut self, v: &View<'_>, travelled: f64, side: Side) -> Flow {
        self.want_tentacles = true;
        let s = &self.sizes;
        let away = self.circuit.map_or(side.opposite(), |c| c.follow.opposite());
        let done = travelled >= s.reverse_max
            || (travelled >= s.reverse_min && self.tightest(v, away, true).is_some())
            || self.reverse_free(v, side, s.slack) < s.slack;
        if done {
            self.reversed = true;
            return Flow::Enter(State::AvoidTurn);
        }
        self.state = State::Reverse {
            travelled: travelled + s.step,
            side,
        };
        Flow::Drive(self.reverse_choice(side))
    }

    fn reverse_choice(&self, side: Side) -> Choice {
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
    fn reverse_free(&self, v: &View<'_>, side: Side, cap: f64) -> f64 {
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
    /// inside the body's footprint at the start. The sensor is blind behind
    /// the car, and an obstacle there that it has never seen must not be
    /// backed into.
    fn seen(&self, v: &View<'_>, at: &Pose) -> bool {
        let Some(start) = self.start else {
            return false;
        };
        let s = &self.sizes;
        let visible = |q: Point| self.viewpoints.iter().any(|vp| vp.sees(q));
        let (hl, hw) = (s.plan.length / 2.0, s.plan.width / 2.0);
        let (rl, rw) = (s.real.length / 2.0, s.real.width / 2.0);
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
            let w = pose.to_world(q);
            let p = start.to_local(w);
            (libm::fabs(p.x) <= rl && libm::fabs(p.y) <= rw) || visible(w)
        })
    }

    fn straight(&mut self, v: &View<'_>, travelled: f64, target: f64, events: &mut Vec<Event>) -> Flow {
        if self.leave_holds(v) {
            return self.leave(v, events);
        }
        let s = &self.sizes;
        let free = self.straight_free(&v.local, s.lookahead);
        let motion = Motion::Straight { distance: s.step };
        if free < s.turn_room + s.slack || self.contact(v, free, f64::INFINITY) || self.doomed(v, motion, free) {
            return self.avoid_again(v);
        }
        if travelled >= target {
            return Flow::Enter(State::ApproachTurn { turned: 0.0 });
        }
        self.want_tentacles =
            travelled + 2.0 * s.step >= target || free < s.turn_room + 3.0 * s.slack || v.inner.hit || v.outer.hit;
        self.state = State::Straight {
            travelled: travelled + s.step,
            target,
        };
        Flow::Drive(self.straight_choice(Mode::Straight))
    }

    fn approach_turn(&mut self, v: &View<'_>, turned: f64, events: &mut Vec<Event>) -> Flow {
        let Some(c) = self.circuit else {
            return Flow::Enter(State::GoToGoal);
        };
        if self.leave_holds(v) {
            return self.leave(v, events);
        }
        self.want_tentacles = true;
        let ahead = self.straight_free(&v.local, self.sizes.lookahead);
        if self.contact(v, ahead, f64::INFINITY) {
            return self.avoid_again(v);
        }
        if turned >= self.sizes.approach_angle {
            return Flow::Enter(self.straight_leg(&v.local));
        }
        match self
            .tightest(v, c.follow, false)
            .filter(|&(i, _)| self.end_escapes(v, i))
        {
            Some((i, r)) => {
                self.state = State::ApproachTurn {
                    turned: turned + self.sizes.step / r,
                };
                Flow::Drive(self.arc(c.follow, r, Mode::ApproachTurn, Some(i)))
            }
            None if ahead >= self.sizes.turn_room + self.sizes.slack => Flow::Enter(self.straight_leg(&v.local)),
            None => self.avoid_again(v),
        }
    }

    /// The freest motion: the tentacle or straight line with the longest
    /// predicted free length. Used when the patent's rule has no passable
    /// choice left.
    fn escape(&self, v: &View<'_>, mode: Mode) -> Choice {
        self.escape_free(v, mode).1
    }

    /// [`ArcBug::escape`] with its free length.
    fn escape_free(&self, v: &View<'_>, mode: Mode) -> (f64, Choice) {
        let mut best = (
            self.straight_free(&v.local, self.sizes.horizon),
            self.straight_choice(mode),
        );
        for (i, (pred, t)) in v.predictions.iter().zip(&v.set.tentacles).enumerate() {
            let free = pred.free_length.min(free_length_local(
                &v.remembered,
                t,
                self.sizes.spacing,
                self.sizes.horizon,
                &self.sizes.plan,
            ));
            if free > best.0 {
                best = (free, self.arc(t.side, t.radius, mode, Some(i)));
            }
        }
        best
    }

    /// Whether the guard body, one step along `motion`, holds no point.
    fn guard_passes(&self, local: &[Point], motion: Motion) -> bool {
        let next = drive(&Pose::new(0.0, 0.0, 0.0), motion, self.sizes.limits).pose;
        !local.iter().any(|&p| self.sizes.guard.contains_local(next.to_local(p)))
    }

    /// `choice` if it passes the guard, else the freest motion that does.
    fn guarded(&self, v: &View<'_>, choice: Choice) -> Option<Choice> {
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

    /// When no forward motion passes the guard: a reversing leg, if backing
    /// up passes for `reverse_min`, steered toward the obstacle side.
    fn back_out(&mut self, v: &View<'_>) -> Option<Choice> {
        let side = match self.circuit {
            Some(c) => c.follow,
            None => self.follow_side(v, None),
        };
        let c = self.reverse_choice(side);
        let room = self.sizes.reverse_min;
        let ok = self.reverse_free(v, side, room) >= room && self.guard_passes(&v.local, c.motion);
        ok.then(|| {
            self.reversed = false;
            self.state = State::Reverse {
                travelled: self.sizes.step,
                side,
            };
            c
        })
    }

    /// Keeps `scan` as a viewpoint unless one from a like pose is kept;
    /// drops those too far to see the body near the car.
    fn look_from(&mut self, scan: &Scan) {
        let pose = scan.pose;
        let far = self.sizes.sensor_range + self.sizes.plan.half_diagonal() + self.sizes.slack;
        self.viewpoints
            .retain(|vp| distance(vp.pose.position(), pose.position()) <= far);
        let alike = self.viewpoints.iter().any(|vp| {
            distance(vp.pose.position(), pose.position()) < VIEWPOINT_SPACING
                && libm::fabs(wrap_angle(vp.pose.theta - pose.theta)) < VIEWPOINT_TURN
        });
        if !alike {
            self.viewpoints.push(Viewpoint {
                pose,
                angle_min: scan.angle_min,
                angle_increment: scan.angle_increment,
                ranges: scan.ranges.iter().map(|&r| r as f32).collect(),
            });
        }
        if self.viewpoints.len() > VIEWPOINT_CAP {
            let excess = self.viewpoints.len() - VIEWPOINT_CAP;
            self.viewpoints.drain(..excess);
        }
    }

    /// Keeps the sensed points near the car, which it will not see again
    /// once they are beside or behind it.
    fn remember(&mut self, pose: &Pose, points: &[Point]) {
        let r = self.sizes.memory_radius;
        let near = |q: &Point| distance(*q, pose.position()) <= r;
        self.memory.retain(near);
        for q in points.iter().filter(|q| near(q)) {
            let fresh = !self.memory.iter().any(|m| distance(*m, *q) < MEMORY_SPACING);
            if fresh {
                self.memory.push(*q);
            }
        }
        if self.memory.len() > MEMORY_CAP {
            let excess = self.memory.len() - MEMORY_CAP;
            self.memory.drain(..excess);
        }
    }

    /// Heading bookkeeping of the boundary following; `Some` ends the run.
    fn track(&mut self, pose: &Pose) -> Option<Outcome> {
        let turned = self.last_theta.map_or(0.0, |t| wrap_angle(pose.theta - t));
        self.last_theta = Some(pose.theta);
        let r = self.return_radius();
        let c = self.circuit.as_mut()?;
        c.turned += turned;
        let d = distance(pose.position(), c.hit);
        c.went_away |= d > 2.0 * r;
        let lap = c.went_away && d <= r && libm::fabs(c.turned) >= PI;
        (lap || libm::fabs(c.turned) >= 4.0 * PI).then_some(Outcome::Unreachable)
    }
}

/// Length of the shortest forward path of curvature at most 1/`radius` from
/// `pose` to `goal` with any final heading, among the paths that turn on
/// the tightest circle and then go straight (Dubins' CS paths): for each
/// side whose circle leaves `goal` outside, the arc to the tangent through
/// `goal` plus that tangent. Infinite when `goal` lies inside both circles.
pub fn car_path_to_point(pose: &Pose, goal: Point, radius: f64) -> f64 {
    let mut best = f64::INFINITY;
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
        // and where the tangent to T leaves it (CCW for left turns).
        let start = vector_heading(pose.position() - centre);
        let leave = vector_heading(w) - sign * libm::atan2(tangent, radius);
        let turn = libm::fmod(sign * (leave - start), 2.0 * PI);
        let turn = if turn < 0.0 { turn + 2.0 * PI } else { turn };
        best = best.min(radius * turn + tangent);
    }
    best
}

impl Algorithm for ArcBug {
    fn name(&self) -> &'static str {
        "arc-bug"
    }

    fn antennae(&self) -> &[Antenna] {
        &self.antennae
    }

    fn tentacle_antenna(&self) -> Option<usize> {
        Some(OUTER)
    }

    fn tentacle_margin(&self) -> f64 {
        PLAN_MARGIN
    }

    fn needs(&self) -> Needs {
        Needs {
            scan: true,
            antennae: true,
            tentacles: self.want_tentacles,
        }
    }

    fn decide(&mut self, p: &Perception<'_>) -> Decision {
        let points: &[Point] = p.scan.map_or(&[], |s| &s.points);
        self.start.get_or_insert(p.pose);
        if let Some(scan) = p.scan {
            self.look_from(scan);
        }
        self.remember(&p.pose, points);
        if let Some(outcome) = self.track(&p.pose) {
            return Decision::finish(outcome);
        }
        let reach = self.sizes.reach;
        // Remembered points the sensor can still see are in the scan.
        let remembered: Vec<Point> = self
            .memory
            .iter()
            .map(|&q| p.pose.to_local(q))
            .filter(|q| q.x < 0.0)
            .collect();
        let mut local: Vec<Point> = points
            .iter()
            .map(|&q| p.pose.to_local(q))
            .filter(|q| q.x * q.x + q.y * q.y <= reach * reach)
            .collect();
        local.extend_from_slice(&remembered);
        let reading = |i: usize| p.antennae.get(i).copied().unwrap_or(AntennaReading::CLEAR);
        let v = View {
            pose: p.pose,
            goal: p.goal,
            local,
            remembered,
            inner: reading(INNER),
            outer: reading(OUTER),
            predictions: p.tentacles,
            set: p.tentacle_set,
        };
        let mut events = Vec::new();
        let mut choice = None;
        // A cycle may pass through a few states (e.g. a hit starts an
        // avoid-turn at once); more means the rule has no choice left.
        for _ in 0..4 {
            let flow = match self.state {
                State::GoToGoal => self.go_to_goal(&v, &mut events),
                State::AvoidTurn => self.avoid_turn(&v),
                State::Straight { travelled, target } => self.straight(&v, travelled, target, &mut events),
                State::ApproachTurn { turned } => self.approach_turn(&v, turned, &mut events),
                State::Reverse { travelled, side } => self.reverse(&v, travelled, side),
            };
            match flow {
                Flow::Drive(c) => {
                    choice = Some(c);
                    break;
                }
                Flow::Enter(s) => self.state = s,
            }
        }
        let mode = match self.state {
            State::GoToGoal => Mode::GoToGoal,
            State::AvoidTurn | State::Reverse { .. } => Mode::AvoidTurn,
            State::Straight { .. } => Mode::Straight,
            State::ApproachTurn { .. } => Mode::ApproachTurn,
        };
        let choice = choice.unwrap_or_else(|| self.escape(&v, mode));
        let guarded = self.guarded(&v, choice).or_else(|| self.back_out(&v));
        if let Some(Choice {
            motion: Motion::Arc { distance, .. },
            ..
        }) = guarded
            && distance < 0.0
        {
            self.backed -= distance;
        }
        let mut decision = match guarded {
            _ if self.backed > REVERSE_BUDGET * self.sizes.real.length => Decision::finish(Outcome::Stuck),
            Some(c) => {
                let mut d = Decision::new(c.motion, c.mode);
                d.tentacle = c.tentacle;
                d
            }
            None => Decision::finish(Outcome::Stuck),
        };
        decision.events = events;
        #[cfg(feature = "std")]
        if std::env::var("ARCDBG").is_ok() {
            std::eprintln!(
                "{} ({:.1},{:.1},{:.1}) {:?} {:?} t={:?} in={} out={} circ={:?}",
                p.step,
                p.pose.x,
                p.pose.y,
                p.pose.theta.to_degrees(),
                self.state,
                decision.motion,
                decision.tentacle,
                v.inner.hit,
                v.outer.hit,
                self.circuit.map(|c| c.follow)
            );
        }
        decision
    }
}
