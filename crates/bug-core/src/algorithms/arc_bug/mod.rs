//! Arc Bug (圆弧 BUG), patent CN 104020674 A, paragraphs \[0123\]–\[0129\]:
//! the polyline Bug's two modes for a four-wheeled car that cannot turn on
//! the spot. Every step is a straight step or an arc of radius at least
//! `min_turn_radius`, forwards or (in a multi-point turn, unless
//! `arc_reverse` is off) backwards, never a turn on the spot; boundary
//! following picks its arcs from the tentacles.
//!
//! Entry point: [`ArcBug`], a state machine over [`State`] with a pure
//! `decide` (same perceptions in, same decisions out).
//!
//! # Antennae (触角)
//! Two rectangles from the body centre forward, centred on the heading,
//! reaching `rect_antenna_length` (65) ahead of the centre, 50 past the
//! front; with `rect_antenna_from_front` (the patent-literal preset) 65
//! past the front, as the mouse sizing \[0106\] measures it (L = |xDs −
//! xv|, xv on the body's front), 80 ahead of the centre
//! ([`Params::rect_antenna_reach`]). The patent prints the widths as "32, 38"
//! without saying which is which; the inner antenna must be the narrower,
//! so [`INNER`] = **Drecs**, `small_rect_width` 32, and [`OUTER`] =
//! **Drecb**, `large_rect_width` 38. Drecs touching starts boundary
//! following and ends approach-turns; Drecb clearing ends avoid-turns, and
//! it is the antenna whose clearing the tentacle prediction measures.
//!
//! # The files
//! `states.rs` holds one function per [`State`] (go to goal, avoid-turn,
//! straight leg, approach-turn) with the hit, leave and lap bookkeeping;
//! `select.rs` the tentacle selection rule (documented there);
//! `reverse.rs` the multi-point turn (documented there); `geometry.rs` the
//! pursuit arc and free lengths; `viewpoints.rs` the scans kept for
//! backing up; `sizes.rs` the distances derived from the parameters.
//! The boundary following is a shared [`Circuit`], the sensed points
//! near the car a shared [`PointMemory`], the leave condition the shared
//! [`VisOrDist`] rule.
//!
//! # One way to change state
//! Each state function returns a [`Transition`]: act and be in a state
//! next cycle, or enter a state now. `decide` applies it
//! ([`Transition::apply`]); nothing else writes the state, so a state's
//! progress (distance travelled, angle turned) changes there too.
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
//! ends straight legs and, with Drecb clear, avoid-turns. (Measured from
//! the front, Drecs reaches 65 past it, beyond `turn_room`: then a wall met
//! head-on is touched first.)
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
//!   driven before a new hit can trigger, f > 0 and |P| − f ≤ d(H, T) −
//!   `leave_margin`: the next hit point is closer to T than H;
//!
//! and in both cases d(X, T) ≤ d(L′, T) − `leave_margin` (L′ the last leave
//! point): leave points get closer to T, the one reading of the L(n−1)
//! clause both patent algorithms share (`algorithms::leave`).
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
//! the same lap; a return to H closes it only after the car has gone twice
//! the radius away again since the resumption, so the leave's own drive
//! back to near H is not taken for a lap. `stuck` only when neither a forward motion nor a reversing
//! step passes the guard (with `arc_reverse` off: when no forward motion
//! passes), or when the car has backed up 20 car lengths
//! (`REVERSE_BUDGET`) since the last new H or L: a dead end that backing
//! up cannot solve (multi-point turns that get it nowhere, e.g. a car
//! rocking between a forward and a reversing step), in bounded steps.
//!
//! # Safety
//! Planning uses the body grown by `PLAN_MARGIN`; every motion is then
//! checked one step ahead against the sensed points and the points
//! remembered near the car (the sensor is blind behind, where a turning
//! car's rear swings out) with the body grown by `GUARD_MARGIN`; a motion
//! that fails is replaced by the freest one that passes, or the run ends
//! `stuck`.
//!
//! # The patent's loop (\[0127\]–\[0129\]) and the code
//! | patent | code |
//! |---|---|
//! | from S, align with T, then go straight to it | [`State::GoToGoal`]: pursuit arc, then straight |
//! | when Drecs touches an obstacle: stop walking straight, hit point H | `go_to_goal`: `contact` or `turn_room` → [`Event::Hit`](crate::action::Event::Hit) |
//! | avoid-turn on the minimum-radius tentacle, away from the obstacle side (left → turn right) | [`State::AvoidTurn`]: tightest passable tentacle on [`Circuit::avoid_side`] |
//! | until Drecb just stops seeing the obstacle, or that direction can no longer pass | `avoid_turn`: `!outer.hit` (and room ahead) → [`State::Straight`]; none passable → straight |
//! | walk straight until g(m), or until the leave condition holds (then go straight for T) | [`State::Straight`]: `travelled ≥ target`; `leave_holds` → [`Event::Leave`](crate::action::Event::Leave) |
//! | approach-turn on the minimum-radius tentacle, opposite to the avoid-turn | [`State::ApproachTurn`]: tightest passable tentacle on [`Circuit::approach_side`] |
//! | until Drecs meets an obstacle (avoid-turn again) … | `approach_turn`: `contact` → [`State::AvoidTurn`] |
//! | … or the car is aligned with T and the leave condition holds (go to T) | `approach_turn`: `leave_holds` → [`State::GoToGoal`] |
//! | ends at T | the simulation's goal check |
//!
//! | (silent) no forward way on | `avoid_turn` → `manoeuvre`: multi-point turn with [`State::Reverse`] (none with `arc_reverse` off) |
//!
//! Our additions where the patent is silent: the approach-turn also ends
//! after `approach_angle_deg` of turning (as in polyline Bug) or when no
//! approach tentacle passes (then straight), and it takes no tentacle from
//! whose end no tentacle is free (it would lead into a pocket); reversing
//! as above (`arc_reverse`, on by default).
//!
//! # The obstacle side
//! The side the obstacle is kept on (avoid-turns turn away from it,
//! approach-turns toward it) is judged at H from where the obstacle lies
//! ahead (\[0128\]: on the left, turn right). By default it is judged
//! again whenever an antenna touches during the circuit (`avoid_again`),
//! so an obstacle met on the other side flips it; an obstacle seen only
//! farther ahead keeps it. With `arc_side_fixed` (the patent-literal
//! preset) it stays as judged at H until L, as \[0129\]'s "repeat the
//! avoid-turn and approach-turn" and polyline Bug's \[0122\] read. A
//! resumed circuit (a hit no closer to T than the last H) is a new entry
//! into boundary following, so it judges the side anew in both.

mod geometry;
mod reverse;
mod select;
mod sizes;
mod states;
mod via;
mod view;
mod viewpoints;

use alloc::vec::Vec;

use crate::action::{Algorithm, Decision, Mode, Needs, Outcome, Perception};
use crate::algorithms::{Circuit, DistBug, PointMemory, Transition, VisOrDist};
use crate::antenna::{Antenna, AntennaShape};
use crate::drive::Motion;
use crate::geom::{Point, Pose, Side};
use crate::params::Params;

pub use geometry::car_path_to_point;
use sizes::Sizes;
use view::View;
use viewpoints::Viewpoint;

/// Index of Drecs, the inner (narrower) rectangular antenna.
pub const INNER: usize = 0;
/// Index of Drecb, the outer (wider) rectangular antenna.
pub const OUTER: usize = 1;
/// Clearance every planned path keeps from sensed points (map units).
pub(crate) const PLAN_MARGIN: f64 = 0.5;
/// Clearance the one-step guard demands; below `PLAN_MARGIN` so planned
/// motions pass it.
pub(crate) const GUARD_MARGIN: f64 = 0.25;
/// Pursuit radii above this drive straight (no cancellation in the drive).
const STRAIGHT_RADIUS: f64 = 1e6;
/// Remembered points closer than this to one already kept are dropped. The
/// memory is bounded by `memory_radius` alone: the former cap of 4096
/// points never evicted a point on the trace-hash runs, so dropping it
/// changed nothing.
const MEMORY_SPACING: f64 = 0.5;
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
/// A pose joins the trail when no kept one is this close (map units).
const TRAIL_SPACING: f64 = 2.0;
/// At most this many trail poses.
const TRAIL_CAP: usize = 256;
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
    /// Driving the car path to a via point, having left the boundary
    /// through a gap (`via.rs`).
    Via {
        /// Where this leg ends, world frame: Q, or T on the last leg.
        target: Point,
        /// Whether this is the last leg, Q to T.
        last: bool,
    },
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
    memory: PointMemory,
    last_theta: Option<f64>,
    want_tentacles: bool,
    /// Poses the car has been at, a few units apart, kept while near it:
    /// the body's footprint at each is known free (the world is static).
    trail: Vec<Pose>,
    /// Poses the sensor has looked from, a few units apart, kept while
    /// near the car ([`ArcBug::seen`]).
    viewpoints: Vec<Viewpoint>,
    /// The leave rule: VisBug or DistBug, closer than the last leave point.
    leave: VisOrDist,
    /// Whether the last leg of a multi-point turn was a reversing one (the
    /// next is then a forward one).
    reversed: bool,
    /// Distance backed since the last new hit point or leave point.
    backed: f64,
    /// Distance to drive before the next via search or via path check.
    via_wait: f64,
}

/// A chosen motion with its mode and tentacle.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Choice {
    motion: Motion,
    mode: Mode,
    tentacle: Option<usize>,
}

/// One state's logic: drive a choice and be in a state next cycle, or
/// enter a state now.
type Flow = Transition<State, Choice>;

impl ArcBug {
    /// An arc Bug driver for `params`.
    pub fn new(params: &Params) -> Self {
        Self {
            antennae: [
                Antenna {
                    name: "Drecs",
                    shape: AntennaShape::front_rectangle(params.rect_antenna_reach(), params.small_rect_width),
                },
                Antenna {
                    name: "Drecb",
                    shape: AntennaShape::front_rectangle(params.rect_antenna_reach(), params.large_rect_width),
                },
            ],
            sizes: Sizes::new(params),
            state: State::GoToGoal,
            circuit: None,
            last_leave_distance: f64::INFINITY,
            left: None,
            memory: PointMemory::spaced(MEMORY_SPACING),
            last_theta: None,
            want_tentacles: true,
            trail: Vec::new(),
            viewpoints: Vec::new(),
            leave: VisOrDist {
                dist: DistBug {
                    margin: params.leave_margin,
                    min_reach: 0.0,
                },
            },
            reversed: false,
            backed: 0.0,
            via_wait: 0.0,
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
        self.walk(&p.pose);
        if let Some(scan) = p.scan {
            self.look_from(scan);
        }
        self.remember(&p.pose, points);
        if let Some(outcome) = self.track(&p.pose) {
            return Decision::finish(outcome);
        }
        let v = self.view(p);
        let mut events = Vec::new();
        let mut choice = None;
        // A cycle may pass through a few states (e.g. a hit starts an
        // avoid-turn at once); more means the rule has no choice left.
        for _ in 0..4 {
            let flow = match self.state {
                State::GoToGoal => self.go_to_goal(&v, &mut events),
                State::AvoidTurn => self.avoid_turn(&v, &mut events),
                State::Straight { travelled, target } => self.straight(&v, travelled, target, &mut events),
                State::ApproachTurn { turned } => self.approach_turn(&v, turned, &mut events),
                State::Reverse { travelled, side } => self.reverse(&v, travelled, side),
                State::Via { target, last } => self.via(&v, target, last),
            };
            if let Some(c) = flow.apply(&mut self.state) {
                choice = Some(c);
                break;
            }
        }
        let mode = match self.state {
            State::GoToGoal | State::Via { .. } => Mode::GoToGoal,
            State::AvoidTurn | State::Reverse { .. } => Mode::AvoidTurn,
            State::Straight { .. } => Mode::Straight,
            State::ApproachTurn { .. } => Mode::ApproachTurn,
        };
        let choice = choice.unwrap_or_else(|| self.escape(&v, mode));
        let guarded = match self.guarded(&v, choice) {
            Some(c) => Some(c),
            None => self.back_out(&v).and_then(|t| t.apply(&mut self.state)),
        };
        if let Some(Choice {
            motion: Motion::Arc { distance, .. },
            ..
        }) = guarded
            && distance < 0.0
        {
            self.backed -= distance;
        }
        self.via_wait -= self.sizes.step;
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
        decision
    }
}
