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
//!   ahead before Dscs touches a sensed point of the strip |y| ≤
//!   `rect_width`/2 (a point (x, y) enters the pushed half-disc after
//!   x − √(r_s² − y²)), capped at `sensor_range` − r_s. Boundary
//!   following walks by it.
//! - **pass**: how far the body, [`PASS_MARGIN`] wider on each side, can
//!   drive ahead. "D(X,T) ≤ F, the way is free" is read with it: T is in
//!   sight and the body fits all the way to it.
//! - **go**: how far go-to-goal drives before its hit point. That is the
//!   farthest place ahead where the car has room to turn (no sensed point
//!   within the half-diagonal + [`ROTATE_MARGIN`]), before Dscs touches
//!   an obstacle *in the body's path*. Dscs brushing the sides of a gap the
//!   body fits through does not stop the car, but it never stops where it
//!   could not turn.
//!
//! # Leave condition (脱离条件)
//! Checked on every cycle of boundary following in which T lies within
//! [`LEAVE_CONE`] of the heading, with pass and go measured along the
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
//! cycle. H itself never qualifies: go = 0 there.
//!
//! # Lap closure and `unreachable`
//! The car records its path from H. When it comes back within
//! `large_arc_radius` of H after having been more than twice that far,
//! with no leave in between, it has closed a lap (Bug-family
//! completeness). The lap is believed only if it separates the car from T
//! (module `lap`): T inside the loop when the loop goes round the obstacle,
//! outside when it goes round the inside of an enclosure. Then the run
//! ends `unreachable`. A loop that does neither means the follower slipped
//! to a neighbouring obstacle across a gap near the Dscs diameter. The car
//! then turns round and follows the other way once; a second closed lap
//! ends the run `unreachable` all the same, so the run is bounded.
//!
//! # Safety
//! Straight steps never exceed F (boundary following) or go (go-to-goal),
//! so Dscs never takes in a point ahead in the body's path, and the body
//! keeps [`PASS_MARGIN`] from the sides of any gap it runs through. A
//! rotation changes no distance to the body centre, and every place where
//! the car turns has no point within the half-diagonal + [`ROTATE_MARGIN`]:
//! a rotation cannot sweep the body onto anything, not even in the
//! sensor's blind rear half. A guard checks every planned pose once more
//! against the sensed points near the car (remembered while within reach,
//! so the blind side is covered too) and refuses a step that would bring
//! the body within [`GUARD_MARGIN`] of one. This reasoning assumes the
//! sensor sees at least the front half-plane (`fov_deg` ≥ 180) at 1° or
//! finer.
//!
//! # The patent's loop (\[0122\]) sentence by sentence, and the code
//! | patent | code |
//! |---|---|
//! | from S, if not aligned with T, rotate on the spot until aligned (对准转向) | [`State::Align`], `align` |
//! | then go straight toward T (对准目标前进) | [`State::GoToGoal`], `go_to_goal` |
//! | D(X,T) ≤ F: the way is free, walk straight to T | `go_to_goal`: `d_goal <= pass` |
//! | D(X,T) > F: when Dscs touches the obstacle, stop: hit point H | `go_to_goal`: `go` used up → [`Event::Hit`], `start_following` |
//! | avoid-turn (避开转向): obstacle left of straight ahead → turn right, right → left | `start_following`: [`FRONT_LEFT`] vs [`FRONT_RIGHT`] |
//! | when Dscb just stops seeing the obstacle, stop turning; walk straight away from it | `avoid_turn`: `!outer_hit` → [`State::Straight`] |
//! | until the walked distance reaches a threshold, then approach-turn (接近转向) | `straight_segment`: `straight_distance` → [`State::ApproachTurn`] |
//! | the turn direction is global from H to L, the opposite of the avoid-turn | [`Circumnavigation::avoid`]; approach = `avoid.opposite()` |
//! | if during the approach-turn the leave condition holds: leave (L), go straight for T | `decide_state`: `leave_holds` → [`Event::Leave`], [`State::Align`] → [`State::GoToGoal`] |
//! | if not, but the turned angle reaches a threshold, walk straight again | `approach_turn`: `approach_angle_deg` → [`State::Straight`] |
//! | if Dscs touches an obstacle while walking straight, avoid-turn again | `straight_segment`: `contact` → [`State::AvoidTurn`] |
//! | if the straight walk reaches its threshold without contact, approach-turn again | `straight_segment` → [`State::ApproachTurn`] |
//! | the algorithm ends when the car reaches T | the simulation's goal check |
//!
//! # Where the patent is silent (our reading)
//! - The leave condition is checked on every cycle of the circumnavigation
//!   while T is near the heading, not only during approach-turns. An
//!   approach-turn is where the heading swings past T, and these checks
//!   include those moments; DistBug checks continuously. Since the heading
//!   is then up to [`LEAVE_CONE`] off T, the car align-turns before it goes.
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
//!   takes the first heading that clears Dscs. After a second full turn
//!   the run ends `stuck`, as it does when the guard refuses an align- or
//!   avoid-turn. A refused approach-turn walks straight instead.
//! - Thresholds: `straight_distance` (20), `approach_angle_deg` (90) and
//!   `leave_margin` (1) keep their defaults from params. A margin of 1 is
//!   more than the contact slack (a quarter step), so H never qualifies
//!   as a leave point.

use alloc::collections::BTreeMap;
use alloc::vec::Vec;
use core::f64::consts::PI;

use crate::action::{Algorithm, Decision, Event, Mode, Needs, Outcome, Perception};
use crate::algorithms::go_to_goal::ALIGN_TOLERANCE;
use crate::antenna::{Antenna, AntennaReading, AntennaShape, detect};
use crate::collision::Body;
use crate::drive::Motion;
use crate::geom::{Point, Pose, Side, distance, vector_heading, wrap_angle};
use crate::params::Params;

mod lap;
mod reach;

pub use reach::Reach;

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
pub const DRIVE_TOLERANCE: f64 = 1e-6;

/// Clearance the guard keeps between the body and any sensed point.
pub const GUARD_MARGIN: f64 = 0.5;

/// Largest angle between the heading and the direction to T at which the
/// leave condition is checked: the strip toward T then lies in the sensor's
/// view but for a sliver beside the car (covered by the remembered points).
pub const LEAVE_CONE: f64 = PI / 6.0;

/// Spacing of the recorded lap path.
pub const LAP_SPACING: f64 = 1.0;

/// Side of the squares in which one remembered point stands for all the
/// sensed points (a fraction of [`GUARD_MARGIN`]).
pub const MEMORY_CELL: f64 = 0.25;

/// Clearance each side of the body in the corridor a straight run needs.
pub const PASS_MARGIN: f64 = 2.0;

/// A place where the car may stop and turn has no sensed point within the
/// body's half-diagonal plus this (the guard margin and the sensor's
/// sampling of a boundary between two rays).
pub const ROTATE_MARGIN: f64 = 1.0;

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
    },
    /// The run is over.
    Finished(Outcome),
}

/// One boundary following, from its hit point H to its leave point L.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Circumnavigation {
    /// Hit point H (相遇点).
    pub hit: Point,
    /// d(H, T).
    pub hit_distance: f64,
    /// Avoid-turn side; approach-turns go the opposite way (the patent's
    /// global turn direction).
    pub avoid: Side,
    /// Whether the car has been far from H since the hit (a later return
    /// near H closes a lap).
    pub left_hit: bool,
    /// Whether a lap that did not separate the car from T has already
    /// turned the following round.
    pub reversed: bool,
}

/// What one cycle's perception says, computed once.
#[derive(Debug, Clone, Copy)]
struct View {
    pose: Pose,
    goal: Point,
    d_goal: f64,
    /// Heading error toward T, wrapped to (−π, π].
    goal_error: f64,
    /// Free distance F along the heading (boundary following).
    free: f64,
    /// The way toward T, when T lies within [`LEAVE_CONE`] of the heading.
    toward: Option<Toward>,
    /// Dscs touches (or will within the contact slack).
    contact: bool,
    /// Dscb sees a point.
    outer_hit: bool,
    /// Nearest-point distance and count in the rectangle's left and right halves.
    left: (f64, u32),
    right: (f64, u32),
    /// Sum of the scan's ranges left and right of the heading.
    open: (f64, f64),
}

/// Distances measured along the direction to T.
#[derive(Debug, Clone, Copy)]
struct Toward {
    /// Free length of the body's corridor ([`Reach::pass_distance`]).
    pass: f64,
    /// Go-to-goal's distance to its next hit point ([`Reach::go_distance`]).
    go: f64,
}

/// The outcome of one state's decision.
enum Step {
    Act(Motion, Mode),
    Next,
}

/// Polyline Bug: see the module documentation for the loop and its rules.
#[derive(Debug, Clone)]
pub struct PolylineBug {
    antennae: [Antenna; 5],
    state: State,
    follow: Option<Circumnavigation>,
    /// d(L(n−1), T); infinite before the first leave.
    last_leave_distance: f64,
    /// The path since H (or since the following was turned round), one
    /// point per [`LAP_SPACING`].
    lap: Vec<Point>,
    /// Sensed points near the car, one per [`MEMORY_CELL`] square: what
    /// the guard and the sliver of the way to T beside the car need.
    nearby: BTreeMap<(i64, i64), Point>,
    body: Body,
    step: f64,
    max_turn: f64,
    reach: Reach,
    lap_radius: f64,
    straight_distance: f64,
    approach_angle: f64,
    leave_margin: f64,
}

impl PolylineBug {
    /// A Polyline Bug for `params` (not validated here).
    pub fn new(params: &Params) -> Self {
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
            follow: None,
            last_leave_distance: f64::INFINITY,
            lap: Vec::new(),
            nearby: BTreeMap::new(),
            body: params.body(),
            step: params.step,
            max_turn: params.turn_per_step(),
            reach: Reach::from_params(params),
            lap_radius: params.large_arc_radius,
            straight_distance: params.straight_distance,
            approach_angle: params.approach_angle_deg * PI / 180.0,
            leave_margin: params.leave_margin,
        }
    }

    /// The current phase.
    pub fn state(&self) -> State {
        self.state
    }

    /// The boundary following in progress, if any.
    pub fn circumnavigation(&self) -> Option<Circumnavigation> {
        self.follow
    }

    /// F at or below which Dscs counts as touching: a quarter step, so the
    /// car stops before a step could carry the antenna onto the point and
    /// does not creep toward it in ever smaller steps.
    pub fn contact_slack(&self) -> f64 {
        0.25 * self.step
    }

    /// Radius around the body centre within which points are remembered:
    /// every point a turn of the body could meet, and every point that can
    /// forbid a stop on the way to T in the sliver the sensor does not see
    /// when T lies [`LEAVE_CONE`] off the heading.
    fn memory_radius(&self) -> f64 {
        self.reach.turn_radius / libm::cos(LEAVE_CONE) + 2.0 * self.step
    }

    /// Keeps the sensed points near the car, old and new.
    fn remember(&mut self, pose: &Pose, points: &[Point]) {
        let reach = self.memory_radius();
        let here = pose.position();
        self.nearby.retain(|_, q| distance(*q, here) <= reach);
        for &p in points {
            if distance(p, here) <= reach {
                let key = (
                    libm::floor(p.x / MEMORY_CELL) as i64,
                    libm::floor(p.y / MEMORY_CELL) as i64,
                );
                self.nearby.entry(key).or_insert(p);
            }
        }
    }

    /// Whether the body at `pose`, grown by [`GUARD_MARGIN`], keeps clear of
    /// every remembered point.
    fn clear_at(&self, pose: &Pose) -> bool {
        let (hl, hw) = (
            self.body.length / 2.0 + GUARD_MARGIN,
            self.body.width / 2.0 + GUARD_MARGIN,
        );
        self.nearby.values().all(|&q| {
            let l = pose.to_local(q);
            libm::fabs(l.x) >= hl || libm::fabs(l.y) >= hw
        })
    }

    fn turn(&self, pose: &Pose, angle: f64, mode: Mode) -> Option<Step> {
        let next = Pose::new(pose.x, pose.y, pose.theta + angle);
        self.clear_at(&next).then_some(Step::Act(Motion::Turn { angle }, mode))
    }

    fn straight(&self, pose: &Pose, d: f64, mode: Mode) -> Option<Step> {
        let next = Pose::new(pose.x + d * pose.forward().x, pose.y + d * pose.forward().y, pose.theta);
        self.clear_at(&next)
            .then_some(Step::Act(Motion::Straight { distance: d }, mode))
    }

    fn view(&self, p: &Perception<'_>, readings: &[AntennaReading]) -> View {
        let points: &[Point] = p.scan.map_or(&[], |s| &s.points);
        let free = self.reach.free_distance(&p.pose, points);
        let reading = |i: usize| readings.get(i).copied().unwrap_or(AntennaReading::CLEAR);
        let half = |r: AntennaReading| (r.nearest_distance, r.count);
        let to_goal = p.goal - p.pose.position();
        let goal_error = wrap_angle(vector_heading(to_goal) - p.pose.theta);
        let toward = (libm::fabs(goal_error) <= LEAVE_CONE).then(|| {
            let aim = Pose::new(p.pose.x, p.pose.y, vector_heading(to_goal));
            let mut known: Vec<Point> = points.to_vec();
            known.extend(self.nearby.values());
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
            toward,
            contact: reading(INNER).hit || free <= self.contact_slack(),
            outer_hit: reading(OUTER).hit,
            left: half(reading(FRONT_LEFT)),
            right: half(reading(FRONT_RIGHT)),
            open,
        }
    }

    fn align(&self, v: &View) -> Step {
        if libm::fabs(v.goal_error) <= ALIGN_TOLERANCE {
            return Step::Next;
        }
        let angle = v.goal_error.clamp(-self.max_turn, self.max_turn);
        self.turn(&v.pose, angle, Mode::Align)
            .unwrap_or(Step::Act(Motion::Stop, Mode::Align))
    }

    fn go_to_goal(&mut self, v: &View, events: &mut Vec<Event>) -> Step {
        if libm::fabs(v.goal_error) > DRIVE_TOLERANCE {
            self.state = State::Align;
            return Step::Next;
        }
        let Toward { pass, go } = v.toward.unwrap_or(Toward { pass: 0.0, go: 0.0 });
        if v.d_goal <= pass
            && let Some(s) = self.straight(&v.pose, v.d_goal.min(self.step), Mode::GoToGoal)
        {
            return s;
        }
        if go > self.contact_slack()
            && let Some(s) = self.straight(&v.pose, go.min(self.step), Mode::GoToGoal)
        {
            return s;
        }
        events.push(Event::Hit(v.pose.position()));
        self.start_following(v);
        Step::Next
    }

    /// Hit point H: the obstacle's side decides the avoid-turn (obstacle
    /// left → turn right), fixed with the approach direction until L.
    fn start_following(&mut self, v: &View) {
        let (l, r) = (v.left, v.right);
        let obstacle_left = if libm::fabs(l.0 - r.0) > 1e-9 {
            l.0 < r.0
        } else if l.1 != r.1 {
            // Ties (a wall met square on) go by the number of points, then
            // away from the side the scan finds more closed in, then right.
            l.1 > r.1
        } else {
            v.open.0 <= v.open.1
        };
        self.follow = Some(Circumnavigation {
            hit: v.pose.position(),
            hit_distance: v.d_goal,
            avoid: if obstacle_left { Side::Right } else { Side::Left },
            left_hit: false,
            reversed: false,
        });
        self.lap.clear();
        self.lap.push(v.pose.position());
        self.state = State::AvoidTurn { turned: 0.0 };
    }

    fn avoid_turn(&mut self, v: &View, f: Circumnavigation, turned: f64) -> Step {
        let full = 2.0 * PI;
        if !v.outer_hit || (turned >= full && !v.contact) {
            self.state = State::Straight { walked: 0.0 };
            return Step::Next;
        }
        if turned >= 2.0 * full {
            self.state = State::Finished(Outcome::Stuck);
            return Step::Next;
        }
        let angle = f.avoid.sign() * self.max_turn;
        match self.turn(&v.pose, angle, Mode::AvoidTurn) {
            Some(s) => {
                self.state = State::AvoidTurn {
                    turned: turned + self.max_turn,
                };
                s
            }
            None => {
                self.state = State::Finished(Outcome::Stuck);
                Step::Next
            }
        }
    }

    fn straight_segment(&mut self, v: &View, walked: f64) -> Step {
        if v.contact {
            self.state = State::AvoidTurn { turned: 0.0 };
            return Step::Next;
        }
        let left = self.straight_distance - walked;
        if left <= 1e-12 {
            self.state = State::ApproachTurn { turned: 0.0 };
            return Step::Next;
        }
        let d = self.step.min(left).min(v.free);
        match self.straight(&v.pose, d, Mode::Straight) {
            Some(s) => {
                self.state = State::Straight { walked: walked + d };
                s
            }
            None => {
                self.state = State::AvoidTurn { turned: 0.0 };
                Step::Next
            }
        }
    }

    fn approach_turn(&mut self, v: &View, f: Circumnavigation, turned: f64) -> Step {
        if v.contact {
            self.state = State::AvoidTurn { turned: 0.0 };
            return Step::Next;
        }
        let remaining = self.approach_angle - turned;
        if remaining <= 1e-12 {
            self.state = State::Straight { walked: 0.0 };
            return Step::Next;
        }
        let sign = f.avoid.opposite().sign();
        let angle = self.max_turn.min(remaining);
        match self.turn(&v.pose, sign * angle, Mode::ApproachTurn) {
            Some(s) => {
                self.state = State::ApproachTurn { turned: turned + angle };
                s
            }
            None => {
                self.state = State::Straight { walked: 0.0 };
                Step::Next
            }
        }
    }

    /// The leave condition at X, measured toward T (module docs); never
    /// while T lies outside [`LEAVE_CONE`] of the heading.
    fn leave_holds(&self, v: &View, f: &Circumnavigation) -> bool {
        let Some(Toward { pass, go }) = v.toward else {
            return false;
        };
        let visible = pass >= v.d_goal;
        let dist_bug = go > self.contact_slack() && v.d_goal - go <= f.hit_distance - self.leave_margin;
        (visible || dist_bug) && v.d_goal <= self.last_leave_distance - self.leave_margin
    }

    /// Records the lap path and tells whether it closed: back within
    /// `lap_radius` of H after having been twice that far from it.
    fn lap_closed(&mut self, v: &View) -> bool {
        let here = v.pose.position();
        if self.lap.last().is_none_or(|q| distance(*q, here) >= LAP_SPACING) {
            self.lap.push(here);
        }
        let Some(f) = self.follow.as_mut() else {
            return false;
        };
        let d = distance(here, f.hit);
        if d > 2.0 * self.lap_radius {
            f.left_hit = true;
        }
        f.left_hit && d <= self.lap_radius
    }

    /// A closed lap: `unreachable` when it separates the car from T, or
    /// after a second lap; otherwise the following turns round once.
    fn close_lap(&mut self, v: &View, f: Circumnavigation) {
        let obstacle_left = f.avoid == Side::Right;
        if f.reversed || lap::separates(&self.lap, obstacle_left, v.goal) {
            self.state = State::Finished(Outcome::Unreachable);
            return;
        }
        self.follow = Some(Circumnavigation {
            avoid: f.avoid.opposite(),
            left_hit: false,
            reversed: true,
            ..f
        });
        self.lap.clear();
        self.lap.push(v.pose.position());
        self.state = State::AvoidTurn { turned: 0.0 };
    }

    fn decide_state(&mut self, v: &View, events: &mut Vec<Event>) -> Step {
        if matches!(
            self.state,
            State::AvoidTurn { .. } | State::Straight { .. } | State::ApproachTurn { .. }
        ) && let Some(f) = self.follow
        {
            if self.leave_holds(v, &f) {
                events.push(Event::Leave(v.pose.position()));
                self.last_leave_distance = v.d_goal;
                self.follow = None;
                self.state = State::Align;
            } else if self.lap_closed(v) {
                self.close_lap(v, f);
            }
        }
        match (self.state, self.follow) {
            (State::Align, _) => match self.align(v) {
                Step::Next => {
                    self.state = State::GoToGoal;
                    Step::Next
                }
                s => s,
            },
            (State::GoToGoal, _) => self.go_to_goal(v, events),
            (State::AvoidTurn { turned }, Some(f)) => self.avoid_turn(v, f, turned),
            (State::Straight { walked }, Some(_)) => self.straight_segment(v, walked),
            (State::ApproachTurn { turned }, Some(f)) => self.approach_turn(v, f, turned),
            // Boundary following always has its circumnavigation; without
            // one, head for the goal again.
            (State::AvoidTurn { .. } | State::Straight { .. } | State::ApproachTurn { .. }, None) => {
                self.state = State::Align;
                Step::Next
            }
            (State::Finished(_), _) => Step::Next,
        }
    }
}

impl Algorithm for PolylineBug {
    fn name(&self) -> &'static str {
        "polyline-bug"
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
        self.remember(&p.pose, points);
        // A pilot that skipped the antenna block: read them here.
        let own;
        let readings = if p.antennae.len() == self.antennae.len() {
            p.antennae
        } else {
            own = detect(&p.pose, points, &self.antennae, &self.body);
            &own
        };
        let view = self.view(p, readings);
        let mut events = Vec::new();
        for _ in 0..MAX_TRANSITIONS {
            if let State::Finished(outcome) = self.state {
                return Decision {
                    events,
                    ..Decision::finish(outcome)
                };
            }
            if let Step::Act(motion, mode) = self.decide_state(&view, &mut events) {
                if motion == Motion::Stop {
                    self.state = State::Finished(Outcome::Stuck);
                    continue;
                }
                return Decision {
                    events,
                    ..Decision::new(motion, mode)
                };
            }
        }
        self.state = State::Finished(Outcome::Stuck);
        Decision {
            events,
            ..Decision::finish(Outcome::Stuck)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::map::OccupancyGrid;
    use crate::params::{AlgorithmKind, Scenario};
    use crate::sim::Simulation;

    fn view(d_goal: f64, pass: f64, go: f64) -> View {
        View {
            pose: Pose::new(0.0, 0.0, 0.0),
            goal: Point::new(d_goal, 0.0),
            d_goal,
            goal_error: 0.0,
            free: go,
            toward: Some(Toward { pass, go }),
            contact: false,
            outer_hit: false,
            left: (f64::INFINITY, 0),
            right: (f64::INFINITY, 0),
            open: (0.0, 0.0),
        }
    }

    #[test]
    fn leave_rule_is_visbug_or_distbug_closer_than_the_last_leave() {
        let mut bug = PolylineBug::new(&Params::default());
        let f = Circumnavigation {
            hit: Point::new(0.0, 0.0),
            hit_distance: 100.0,
            avoid: Side::Left,
            left_hit: false,
            reversed: false,
        };
        // T in sight and the corridor free: leave, however far.
        assert!(bug.leave_holds(&view(120.0, 120.0, 50.0), &f));
        assert!(!bug.leave_holds(&view(120.0, 119.0, 0.0), &f));
        // DistBug: 130 − 31 = 99 = d(H,T) − 1 holds; 130 − 30 = 100 does not.
        assert!(bug.leave_holds(&view(130.0, 31.0, 31.0), &f));
        assert!(!bug.leave_holds(&view(130.0, 31.0, 30.0), &f));
        // No free distance: no leave even if X itself is closer than H.
        assert!(!bug.leave_holds(&view(90.0, 0.0, 0.0), &f));
        // Not a margin closer than the previous leave point: no leave.
        bug.last_leave_distance = 130.5;
        assert!(!bug.leave_holds(&view(130.0, 31.0, 31.0), &f));
        assert!(bug.leave_holds(&view(129.5, 31.0, 31.0), &f));
        assert!(!bug.leave_holds(&view(130.0, 130.0, 0.0), &f));
    }

    #[test]
    fn wall_met_square_on_is_hit_where_dscs_meets_it_and_passed_over_the_top() {
        // A 400 × 240 room with a wall x ∈ [200, 210] and y ∈ [0, 180):
        // the goal beyond it can be reached over the top.
        let mut map = OccupancyGrid::new(400, 240, 1.0, crate::geom::Vector::zeros()).expect("map");
        map.edit(|e| e.fill_rect(200, 60, 209, 239, true));
        let params = Params {
            step: 1.0,
            ..Params::default()
        };
        let scenario = Scenario::new(
            map,
            Pose::new(60.0, 120.0, 0.0),
            Point::new(340.0, 120.0),
            params,
            AlgorithmKind::PolylineBug,
        );
        let report = Simulation::new(scenario).expect("valid").run();
        assert_eq!(report.outcome, Outcome::Goal, "{report:?}");
        // The first hit lies where Dscs (24) meets the wall face x = 200.
        let h = report.hits[0];
        assert!((h[0] - 176.0).abs() <= 0.25 && (h[1] - 120.0).abs() < 1e-9, "{h:?}");
        assert!(!report.leaves.is_empty());
    }
}
