//! Polyline Bug (折线 BUG), patent CN 104020674 A, paragraphs \[0118\]–\[0122\]:
//! Bug-family navigation for a car with a physical size and a range sensor
//! that sees less than 360°. It moves only by straight lines and rotations
//! on the spot, so its path is a polyline and no step both moves and turns.
//!
//! Entry points: [`PolylineBug`], a state machine over [`State`] with a pure
//! `decide` (same perceptions in, same decisions out), and [`Reach`], the
//! distances it reads off the sensed points.
//!
//! # The five antennae (三类五个虚拟触角)
//! The patent's figure 12a is lost; our reading, in the car frame (x ahead,
//! y left, origin at the body centre), in the order of `antennae()`:
//! 0. [`INNER`], Dscs: the half-disc of `small_arc_radius` (24) ahead;
//! 1. [`OUTER`], Dscb: the half-disc of `large_arc_radius` (26) ahead;
//! 2. [`FRONT`]: the rectangle `rect_length` (80) × `rect_width` (52, the
//!    Dscb diameter) ahead, the near part of the strip in which F is
//!    measured (drawn; F itself comes from the scan, out to the range);
//! 3. [`FRONT_LEFT`] and 4. [`FRONT_RIGHT`]: its two halves. At a hit
//!    point, the half whose nearest point is nearer holds the obstacle.
//!
//! # Distances ([`Reach`])
//! - **F**, the free distance (可自由行走的距离): how far the car can drive
//!   ahead before Dscs touches a sensed point of the body's corridor |y| ≤
//!   `car_width`/2 + `PASS_MARGIN` (a point (x, y) enters the pushed
//!   half-disc after x − √(r_s² − y²)), capped at `sensor_range` − r_s.
//!   Boundary following walks by it, and "Dscs touches" and "Dscb sees"
//!   count only the corridor's points (see "Doorways" below).
//! - **pass**: how far the body, `PASS_MARGIN` wider on each side, can
//!   drive ahead. "D(X,T) ≤ F, the way is free" is read with it: T is in
//!   sight and the body fits all the way to it.
//! - **go**: how far go-to-goal drives before its hit point. That is the
//!   farthest place ahead where the car has room to turn (no sensed point
//!   within the half-diagonal + `ROTATE_MARGIN`), before Dscs touches
//!   an obstacle *in the body's path*. Dscs brushing the sides of a gap the
//!   body fits through does not stop the car, but it never stops where it
//!   could not turn.
//!
//! # Leave condition (脱离条件)
//! Checked on every cycle of boundary following in which T lies within
//! `LEAVE_CONE` of the heading, with pass and go measured along the
//! direction to T. At X, with the current hit point H and the previous
//! leave point L(n−1), the car leaves when
//! - **VisBug**: pass ≥ d(X, T): T is in sight and the straight way to it
//!   is free (Lumelsky & Skewis, "Incorporating range sensing in the robot
//!   navigation function", IEEE Trans. SMC 20(5), 1990: leave the boundary
//!   for a visible point of the way to the target), or
//! - **DistBug**: go > 0 and d(X, T) − go ≤ d(H, T) − `leave_margin`: the
//!   free way toward T ends at least `leave_margin` closer to T than H
//!   (Kamon & Rivlin, "Sensory-based motion planning with global proofs",
//!   IEEE Trans. Robotics and Automation 13(6), 1997; `leave_margin` is
//!   their Step);
//!
//! and in both cases d(X, T) ≤ d(L(n−1), T) − `leave_margin`. Every leave
//! point is then a margin closer to T than the one before, so there are
//! at most d(S, T) / `leave_margin` of them and hit and leave points cannot
//! cycle (the reading both patent algorithms share: `algorithms::leave`).
//! H itself never qualifies: go = 0 there.
//!
//! # Lap closure and `unreachable`
//! The car records its path from H. When it comes back within
//! `large_arc_radius` of H after having been more than twice that far,
//! with no leave in between, it has closed a lap (Bug-family
//! completeness). A lap separates the car from T (module `lap`) when T
//! lies inside the loop and the loop goes round the obstacle, or outside
//! and it goes round the inside of an enclosure. Every closed lap turns
//! the following round; the second separating lap from the same H ends
//! the run `unreachable`. One is not enough: a follower that slipped
//! through a door onto a neighbouring wall can close a loop that looks
//! like one. A follower that never closes a second such lap runs into
//! the step limit, never into a false `unreachable`. Turning round means
//! the avoid-turn turns at least half a turn before the car walks again,
//! where the guard lets it: the car arrives heading along the boundary
//! with it on the side just given up, and walking on would approach-turn
//! toward open space (a small car curled there for ever). Where the guard
//! forbids the half turn the car walks on as the avoid-turn lets it.
//!
//! # Doorways (our reading; issue 12)
//! The patent's half-discs are 48 and 52 across, twice the car's width:
//! counted whole, they close every doorway under about 50 and the follower
//! circles past it. So while following, Dscs and Dscb count only the
//! points in the body's corridor (the car's width plus `PASS_MARGIN` each
//! side); the jambs of a doorway the body fits through do not stop it.
//! Three rules keep that safe and make it find the door:
//! - a straight step never ends where the car could not turn on the spot
//!   (no remembered point within `turn_radius`) unless go, the last place
//!   to turn before the corridor is blocked, lies further ahead;
//! - while walking straight, when the body's corridor along some heading
//!   20°–90° toward the obstacle is free for the Dscb diameter (a door's
//!   mouth, a corner), the approach-turn starts at once and stops at the
//!   first heading whose corridor ahead is free that far;
//! - a wedged car (its avoid-turn refused by the guard) steps ahead if the
//!   corridor allows, else retraces its last motions (the way in, swept
//!   clear by its own body) until it can turn freely — judged now and when
//!   it was first there, since a car backing up does not see where it goes
//!   and its memory may have forgotten it; it neither leaves nor turns round
//!   before — then avoid-turns at least `RETRACE_TURN` before it may walk
//!   again.
//!
//! The leave condition also needs the align-turn toward T to be allowed by
//! the guard at X, so the car does not leave between the jambs.
//!
//! # Safety
//! Straight steps never exceed F (boundary following) or go (go-to-goal),
//! so Dscs never takes in a point ahead in the body's path, and the body
//! keeps `PASS_MARGIN` from the sides of any gap it runs through. A
//! rotation changes no distance to the body centre, and every place where
//! the car turns has no point within the half-diagonal + `ROTATE_MARGIN`:
//! a rotation cannot sweep the body onto anything, not even in the
//! sensor's blind rear half. A guard checks every planned pose once more
//! against the sensed points near the car (remembered while within reach,
//! so the blind side is covered too) and refuses a step that would bring
//! the body within `GUARD_MARGIN` of one. This reasoning assumes the
//! sensor sees at least the front half-plane (`fov_deg` ≥ 180) at 1° or
//! finer.
//!
//! # The patent's loop (\[0122\]) sentence by sentence, and the code
//! | patent | code |
//! |---|---|
//! | from S, if not aligned with T, rotate on the spot until aligned (对准转向) | [`State::Align`], `align` |
//! | then go straight toward T (对准目标前进) | [`State::GoToGoal`], `go_to_goal` |
//! | D(X,T) ≤ F: the way is free, walk straight to T | `go_to_goal`: `d_goal <= pass` |
//! | D(X,T) > F: when Dscs touches the obstacle, stop: hit point H | `go_to_goal`: `go` used up → [`Event::Hit`](crate::action::Event::Hit), `start_following` |
//! | avoid-turn (避开转向): obstacle left of straight ahead → turn right, right → left | `start_following`: [`FRONT_LEFT`] vs [`FRONT_RIGHT`] |
//! | when Dscb just stops seeing the obstacle, stop turning; walk straight away from it | `avoid_turn`: `!outer_hit` → [`State::Straight`] |
//! | until the walked distance reaches a threshold, then approach-turn (接近转向) | `straight_segment`: `straight_distance` → [`State::ApproachTurn`] |
//! | the turn direction is global from H to L, the opposite of the avoid-turn | [`Circuit::obstacle`]: avoid-turns to [`Circuit::avoid_side`], approach-turns to [`Circuit::approach_side`] |
//! | if during the approach-turn the leave condition holds: leave (L), go straight for T | `decide_state`: `leave_holds` → [`Event::Leave`](crate::action::Event::Leave), [`State::Align`] → [`State::GoToGoal`] |
//! | if not, but the turned angle reaches a threshold, walk straight again | `approach_turn`: `approach_angle_deg` → [`State::Straight`] |
//! | if Dscs touches an obstacle while walking straight, avoid-turn again | `straight_segment`: `contact` → [`State::AvoidTurn`] |
//! | if the straight walk reaches its threshold without contact, approach-turn again | `straight_segment` → [`State::ApproachTurn`] |
//! | the algorithm ends when the car reaches T | the simulation's goal check |
//!
//! # The files and the one way to change state
//! `follow.rs` holds one function per [`State`]; `view.rs` the perception
//! of one cycle and the guard; `lap.rs` lap closure; `reach.rs` the
//! distances. The boundary following is a shared [`Circuit`], the sensed
//! points near the car a shared [`PointMemory`] (one per `MEMORY_CELL`
//! square), the leave condition the shared [`VisOrDist`] rule. Each state
//! function returns a [`Transition`] carrying the next state; `decide`
//! applies it ([`Transition::apply`]), and nothing else writes the state.
//!
//! # Where the patent is silent (our reading)
//! - The leave condition is checked on every cycle of the circumnavigation
//!   while T is near the heading, not only during approach-turns. An
//!   approach-turn is where the heading swings past T, and these checks
//!   include those moments; DistBug checks continuously. Since the heading
//!   is then up to `LEAVE_CONE` off T, the car align-turns before it goes.
//! - Go-to-goal's hit rule uses go (above), so a straight run can take a
//!   gap narrower than the Dscs diameter when the body fits; a literal
//!   "stop at any Dscs contact" never passes a gap under 2·r_s = 48.
//! - The avoid-turn side is fixed from H to L like the approach side, so
//!   the obstacle stays on one side. A square-on hit (both halves equally
//!   near and full) turns toward the half of the scan with the longer
//!   ranges, then right.
//! - A Dscs contact during an approach-turn ends it with an avoid-turn, as
//!   a contact while walking straight does.
//! - An avoid-turn that finds no heading clearing Dscb in a full turn
//!   takes the first heading it can walk from. After a second full turn
//!   the run ends `stuck`, as it does when the guard refuses an
//!   align-turn. A refused approach-turn walks straight instead.
//! - A refused avoid-turn is handled as in "Doorways"; the run ends
//!   `stuck` only when neither a step ahead nor a retrace is possible.
//! - Thresholds: `straight_distance` (20), `approach_angle_deg` (90) and
//!   `leave_margin` (1) keep their defaults from params. A margin of 1 is
//!   more than the contact slack (a quarter step), so H never qualifies
//!   as a leave point.

use alloc::vec::Vec;
use core::f64::consts::PI;

use crate::action::{Algorithm, Decision, Mode, Needs, Outcome, Perception};
use crate::algorithms::classic::{Rule, Tuning};
use crate::algorithms::{Circuit, DistBug, PointMemory, Transition, VisOrDist};
use crate::antenna::{Antenna, AntennaShape, detect};
use crate::collision::Body;
use crate::drive::Motion;
use crate::geom::Point;
use crate::params::Params;

mod classic;
mod follow;
mod lap;
mod reach;
mod tangent;
#[cfg(test)]
mod tests;
mod view;

pub use reach::Reach;
use view::View;

/// Index of Dscs, the inner half-disc antenna.
pub const INNER: usize = 0;
/// Index of Dscb, the outer half-disc antenna.
pub const OUTER: usize = 1;
/// Index of the front rectangle.
pub const FRONT: usize = 2;
/// Index of the front rectangle's left half.
pub const FRONT_LEFT: usize = 3;
/// Index of the front rectangle's right half.
pub const FRONT_RIGHT: usize = 4;

/// Heading error up to which go-to-goal keeps driving instead of
/// re-aligning (floating-point drift along a straight line stays far below).
pub(crate) const DRIVE_TOLERANCE: f64 = 1e-6;

/// Heading error up to which TangentBug's motion to goal keeps driving
/// toward a tangent point (1°). The point moves a little with every scan,
/// so `DRIVE_TOLERANCE` re-aligned the car before every step: at step 0.02
/// half of the default run's cycles were align-turns of a few microradians.
/// Each step is still checked by the guard; the aim is taken exactly again
/// at each align-turn.
pub(crate) const TANGENT_DRIVE_TOLERANCE: f64 = PI / 180.0;

/// Clearance the guard keeps between the body and any sensed point.
pub(crate) const GUARD_MARGIN: f64 = 0.5;

/// Largest angle between the heading and the direction to T at which the
/// leave condition is checked: the strip toward T then lies in the sensor's
/// view but for a sliver beside the car (covered by the remembered points).
pub(crate) const LEAVE_CONE: f64 = PI / 6.0;

/// Spacing of the recorded lap path.
pub(crate) const LAP_SPACING: f64 = 1.0;

/// Side of the squares in which one remembered point stands for all the
/// sensed points (a fraction of `GUARD_MARGIN`).
pub(crate) const MEMORY_CELL: f64 = 0.25;
/// How many times the memory radius the guard's memory reaches: a car that
/// follows a boundary back and forth can return within a turn of a point
/// it drove more than the memory radius away from, which the sensor (180°
/// ahead) does not see again (slit family, seed 4: a turn on the spot
/// swung a corner into a jamb forgotten seven steps before).
pub(crate) const GUARD_MEMORY_FACTOR: f64 = 2.0;

/// Clearance each side of the body in the corridor a straight run needs.
pub(crate) const PASS_MARGIN: f64 = 2.0;

/// A place where the car may stop and turn has no sensed point within the
/// body's half-diagonal plus this (the guard margin and the sensor's
/// sampling of a boundary between two rays).
pub(crate) const ROTATE_MARGIN: f64 = 1.0;

/// Motions of the boundary following a wedged car can retrace.
pub(crate) const RETRACE_MOTIONS: usize = 256;

/// Grid a straight step that ends at go is rounded down to (1/1024).
pub(crate) const GO_QUANTUM: f64 = 1.0 / 1024.0;

/// Heading an avoid-turn after a retrace must turn before it may end (30°),
/// so the car does not drive straight back into the wedge.
pub(crate) const RETRACE_TURN: f64 = PI / 6.0;

/// Decisions one cycle may chain (state changes that move nothing) before
/// it must produce a motion; more means the states refuse every motion.
const MAX_TRANSITIONS: usize = 8;

/// The algorithm's phase (the patent's modes).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum State {
    /// Rotating on the spot toward T (对准转向, align-turn).
    Align,
    /// Driving straight toward T (对准目标前进).
    GoToGoal,
    /// Boundary following: rotating away from the obstacle (避开转向);
    /// `turned` radians so far.
    AvoidTurn {
        /// Angle turned in this avoid-turn.
        turned: f64,
    },
    /// Boundary following: straight segment; `walked` so far.
    Straight {
        /// Distance walked in this segment.
        walked: f64,
    },
    /// Boundary following: rotating back toward the obstacle (接近转向).
    ApproachTurn {
        /// Angle turned in this approach-turn.
        turned: f64,
        /// Turning into an opening of the boundary: stop where the body's
        /// corridor ahead is free.
        into_gap: bool,
    },
    /// Wedged in boundary following: undoing the last motions, the way
    /// in, back to a place where the car can turn freely.
    Retrace,
    /// The run is over.
    Finished(Outcome),
}

/// One state's decision: a motion with its mode and the next state, or a
/// state to enter at once.
type Step = Transition<State, (Motion, Mode)>;

/// Polyline Bug: see the module documentation for the loop and its rules.
#[derive(Debug, Clone)]
pub struct PolylineBug {
    antennae: [Antenna; 5],
    state: State,
    circuit: Option<Circuit>,
    /// d(L(n−1), T); infinite before the first leave.
    last_leave_distance: f64,
    /// The path since H (or since the following was turned round), one
    /// point per `LAP_SPACING`.
    lap: Vec<Point>,
    /// Sensed points near the car, one per `MEMORY_CELL` square: what
    /// the guard and the sliver of the way to T beside the car need.
    nearby: PointMemory,
    /// The same points kept `GUARD_MEMORY_FACTOR` times as far, for the
    /// guard alone: the car may come back beside or behind a point that
    /// `nearby` has forgotten and the sensor cannot see again.
    guarded: PointMemory,
    /// This cycle's points of `nearby`, listed once for the many passes
    /// over them.
    near: Vec<Point>,
    body: Body,
    step: f64,
    max_turn: f64,
    reach: Reach,
    lap_radius: f64,
    straight_distance: f64,
    approach_angle: f64,
    /// Free length of the side corridor that makes the side open: the Dscb
    /// diameter.
    open_side: f64,
    /// The last motions of the boundary following, newest last (at most
    /// `RETRACE_MOTIONS`): the way back a wedged car retraces, which its
    /// body swept clear on the way in; each with whether the car could turn
    /// where the motion began, judged then (a retrace ends only where it
    /// could: the memory that judged it may have forgotten since, and a
    /// car backing up does not see where it goes).
    retrace: Vec<(Motion, bool)>,
    /// The place the last retraced motion led back to was one where the
    /// car could turn when it was first there.
    retraced_to_turnable: bool,
    /// This cycle's motion retraces one: not to be recorded.
    retracing: bool,
    /// The last approach-turn into an opening turned its whole angle
    /// without finding the way ahead open: the opening was a misreading
    /// (with a 180° view, the side the sensor did not see), so the
    /// straight segment after it walks its full length before the side
    /// may open again (else the car turns round on the spot).
    opening_missed: bool,
    /// Closed laps from the current H that separated the car from T.
    separating_laps: u32,
    /// The leave rule: VisBug or DistBug, both a margin closer to T than
    /// the last leave point.
    leave: VisOrDist,
    /// Which algorithm drives this follower: the patent's rule or a
    /// classic one (`algorithms::classic`).
    rule: Rule,
    /// The last leave point L(n−1).
    last_leave: Option<Point>,
    /// A leave point at which go-to-goal hit at once: a classic rule that
    /// reads the way toward T from the scan does not leave again near it.
    failed_leave: Option<Point>,
    /// The circuit the last leave ended, resumed when that leave fails.
    left: Option<Circuit>,
}

impl PolylineBug {
    /// A Polyline Bug for `params` (not validated here).
    pub fn new(params: &Params) -> Self {
        Self::with_rule(params, Rule::Patent)
    }

    /// The follower driven by `rule` (a classic Bug algorithm on polyline
    /// Bug's boundary following), for `params` (not validated here).
    pub fn with_rule(params: &Params, rule: Rule) -> Self {
        let (length, width) = (params.rect_length, params.rect_width);
        let half = width / 2.0;
        let antenna = |name, shape| Antenna { name, shape };
        Self {
            antennae: [
                antenna(
                    "Dscs",
                    AntennaShape::FrontHalfDisc {
                        radius: params.small_arc_radius,
                    },
                ),
                antenna(
                    "Dscb",
                    AntennaShape::FrontHalfDisc {
                        radius: params.large_arc_radius,
                    },
                ),
                antenna("rect", AntennaShape::front_rectangle(length, width)),
                antenna(
                    "rect_left",
                    AntennaShape::Rectangle {
                        x_min: 0.0,
                        x_max: length,
                        y_min: 0.0,
                        y_max: half,
                    },
                ),
                antenna(
                    "rect_right",
                    AntennaShape::Rectangle {
                        x_min: 0.0,
                        x_max: length,
                        y_min: -half,
                        y_max: 0.0,
                    },
                ),
            ],
            state: State::Align,
            circuit: None,
            last_leave_distance: f64::INFINITY,
            lap: Vec::new(),
            nearby: PointMemory::new(MEMORY_CELL),
            guarded: PointMemory::new(MEMORY_CELL),
            near: Vec::new(),
            body: params.body(),
            step: params.step,
            max_turn: params.turn_per_step(),
            reach: Reach::from_params(params),
            lap_radius: params.large_arc_radius,
            straight_distance: params.straight_distance,
            approach_angle: params.approach_angle_deg * PI / 180.0,
            open_side: 2.0 * params.large_arc_radius,
            retrace: Vec::new(),
            retraced_to_turnable: true,
            retracing: false,
            opening_missed: false,
            separating_laps: 0,
            leave: VisOrDist {
                dist: DistBug {
                    margin: params.leave_margin,
                    min_reach: contact_slack(params.step),
                },
            },
            rule,
            last_leave: None,
            failed_leave: None,
            left: None,
        }
    }

    /// The tuning classic rules need for `params`.
    pub fn tuning(params: &Params) -> Tuning {
        Tuning::new(params, contact_slack(params.step))
    }

    /// Keeps the boundary following's motions for retracing (not the
    /// retracing ones themselves); other phases forget them, but for
    /// TangentBug's: its motion to goal ends beside obstacles it headed
    /// round, in corners the car may have to back out of.
    fn record(&mut self, motion: Motion, from: Point) {
        let following = matches!(
            self.state,
            State::AvoidTurn { .. } | State::Straight { .. } | State::ApproachTurn { .. } | State::Retrace
        ) || matches!(self.rule, Rule::TangentBug(_));
        if !following {
            self.retrace.clear();
        } else if !core::mem::take(&mut self.retracing) {
            if self.retrace.len() == RETRACE_MOTIONS {
                self.retrace.remove(0);
            }
            let turnable = self.turnable_at(from);
            self.retrace.push((motion, turnable));
        }
    }

    /// The current phase.
    pub fn state(&self) -> State {
        self.state
    }

    /// The boundary following in progress, if any.
    pub fn circuit(&self) -> Option<Circuit> {
        self.circuit
    }

    /// F at or below which Dscs counts as touching: a quarter step, so the
    /// car stops before a step could carry the antenna onto the point and
    /// does not creep toward it in ever smaller steps.
    pub fn contact_slack(&self) -> f64 {
        contact_slack(self.step)
    }
}

/// F at or below which Dscs counts as touching, for a step of `step`
/// ([`PolylineBug::contact_slack`]).
fn contact_slack(step: f64) -> f64 {
    0.25 * step
}

impl Algorithm for PolylineBug {
    fn name(&self) -> &'static str {
        self.rule.name()
    }

    fn antennae(&self) -> &[Antenna] {
        &self.antennae
    }

    fn needs(&self) -> Needs {
        Needs {
            scan: true,
            antennae: true,
            tentacles: false,
        }
    }

    fn decide(&mut self, p: &Perception<'_>) -> Decision {
        let points: &[Point] = p.scan.map_or(&[], |s| &s.points);
        self.rule.start(p.pose.position());
        self.remember(&p.pose, points);
        // A pilot that skipped the antenna block: read them here.
        let own;
        let readings = if p.antennae.len() == self.antennae.len() {
            p.antennae
        } else {
            own = detect(&p.pose, points, &self.antennae, &self.body);
            &own
        };
        let (aim, tangent_reach) = self.aim(p);
        // (tangent_reach: d_reach, TangentBug's alone)
        let view = View::new(self, p, readings, aim, tangent_reach);
        let mut events = Vec::new();
        for _ in 0..MAX_TRANSITIONS {
            if let State::Finished(outcome) = self.state {
                return Decision {
                    events,
                    ..Decision::finish(outcome)
                };
            }
            let step = self.decide_state(&view, &mut events);
            if let Some((motion, mode)) = step.apply(&mut self.state) {
                self.record(motion, p.pose.position());
                return Decision {
                    events,
                    ..Decision::new(motion, mode)
                };
            }
        }
        let stuck: Step = Transition::Enter(State::Finished(Outcome::Stuck));
        stuck.apply(&mut self.state);
        Decision {
            events,
            ..Decision::finish(Outcome::Stuck)
        }
    }
}
