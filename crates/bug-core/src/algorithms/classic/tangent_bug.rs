//! TangentBug (Kamon, Rivlin & Rimon, "A new range-sensor based globally
//! convergent navigation algorithm for mobile robots", ICRA 1996; "TangentBug:
//! a range-sensor-based navigation algorithm", IJRR 17(9), 1998).
//!
//! Two behaviours. **Motion to goal** heads along the local tangent graph
//! built from the range scan: straight for T when the way is free, else for
//! the tangent point O — an endpoint of a blocking obstacle's visible
//! boundary — that minimises the heuristic distance h = d(X, O) + d(O, T).
//! When h stops decreasing (a local minimum), **boundary following** starts
//! on the blocking obstacle, in the direction of the last O. It records
//! d_followed, the least d(·, T) along the followed boundary, and leaves as
//! soon as d_reach < d_followed: some point the car can reach from here in
//! a straight line is closer to T than anywhere the following has been.
//!
//! # Reading on a sampled car (with `polyline_bug::tangent`)
//! - Tangent points are read from the scan: where consecutive rays jump by
//!   more than the body's passing width, or a return is next to a ray that
//!   saw nothing, the nearer return ends an obstacle's visible boundary. O
//!   stands the body's turning radius beside it, away from the obstacle,
//!   so a body (not a point) can stand and turn there. Only an O whose
//!   straight corridor for the body is free all the way counts: that is an
//!   edge of the tangent graph. The edges of a field of view under 360°
//!   are not endpoints (the boundary may go on unseen).
//! - T not in the field of view: the car turns toward it first, so the
//!   scan looks along the way (the paper's sensor sees all round;
//!   `fov_deg=360` is its setting).
//! - The local minimum is measured while driving: h is compared after each
//!   straight step, not while the car turns on the spot and its 180° view
//!   sweeps new obstacles in. It counts when h has risen more than the
//!   body's turning radius above its least: a tangent point stands that
//!   far off the boundary and swings round a corner by up to about that
//!   much as the car passes it, which a point robot's O (on the boundary)
//!   does not (with a margin of 1 the cluttered map's first block was
//!   circled once: 930 path, against 331). At the minimum the car drives on toward T
//!   until its hit point (the paper's robot is then at the boundary; ours
//!   may see the minimum from afar), and follows from there.
//! - d_followed is the least d(X, T) of the car's own positions along the
//!   following (from H on): the car keeps its clearance from the boundary,
//!   so a boundary point would claim a closeness the car never had.
//!   d_reach is the least d(P, T) over the points P the car can reach in a
//!   straight line: its free way toward T (go, as DistBug reads it) and the
//!   tangent points O. The leave needs d_reach ≤ d_followed − Step
//!   (`leave_margin`, 1), and T in sight with its corridor free leaves at
//!   once.
//! - A closed lap round the obstacle that separates the car from T ends
//!   the run `unreachable` (polyline Bug's lap rule: the paper's "the robot
//!   completed a loop around the obstacle").

use crate::algorithms::LeaveView;
use crate::geom::{Point, Side, distance};

use super::Tuning;

/// Where motion to goal heads and why (computed by the follower from the
/// scan each cycle).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Aim {
    /// The point motion to goal drives toward: T or a tangent point.
    pub point: Point,
    /// Its heuristic distance d(X, aim) + d(aim, T); `None` when T is out
    /// of view (nothing measured).
    pub heuristic: Option<f64>,
    /// d_reach: the least d(P, T) over the points P the car can reach in
    /// a straight line: the tangent points and the free way toward T (0
    /// when T is in sight with its corridor free).
    pub reach: f64,
    /// The scan measured the way toward T.
    pub goal_seen: bool,
}

/// TangentBug's memory (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct TangentBug {
    margin: f64,
    /// The least h of the current motion to goal.
    least_heuristic: f64,
    /// The local minimum has been passed: drive toward T to the hit point.
    blocked: bool,
    /// The aim motion to goal keeps while it turns on the spot.
    aim: Option<Point>,
    /// The side of the line to T the last tangent point lay on.
    tangent_side: Option<Side>,
    /// d_followed of the current boundary following.
    followed: f64,
}

impl TangentBug {
    /// TangentBug for `tuning`.
    pub fn new(tuning: Tuning) -> Self {
        Self {
            margin: tuning.margin,
            least_heuristic: f64::INFINITY,
            blocked: false,
            aim: None,
            tangent_side: None,
            followed: f64::INFINITY,
        }
    }

    /// Motion to goal at X, with `fresh` this cycle's aim and `driving`
    /// true after a straight step (where h is compared): the point to head
    /// for. While the car turns it keeps the aim it turns toward. The local
    /// minimum is h more than `rise` above the least h so far.
    pub fn motion_aim(&mut self, position: Point, goal: Point, fresh: Aim, driving: bool, rise: f64) -> Point {
        if self.blocked {
            return goal;
        }
        match (self.aim, driving) {
            (Some(kept), false) => return kept,
            // A new motion to goal first looks toward T.
            (None, _) if !fresh.goal_seen => return goal,
            _ => {}
        }
        if let Some(h) = fresh.heuristic {
            if driving && h > self.least_heuristic + rise {
                // The local minimum: on toward T to the boundary.
                self.blocked = true;
                self.aim = None;
                return goal;
            }
            self.least_heuristic = self.least_heuristic.min(h);
        }
        if fresh.point != goal {
            let (t, o) = (goal - position, fresh.point - position);
            // O left of the line to T: the car goes round the left, the
            // obstacle on its right.
            self.tangent_side = Some(if t.x * o.y - t.y * o.x > 0.0 {
                Side::Right
            } else {
                Side::Left
            });
        }
        self.aim = Some(fresh.point);
        fresh.point
    }

    /// The tangent point motion to goal heads for, if any.
    pub fn kept_aim(&self) -> Option<Point> {
        self.aim
    }

    /// The side the following keeps the obstacle on: toward the last
    /// tangent point, if motion to goal had one.
    pub fn follow_side(&self) -> Option<Side> {
        self.tangent_side
    }

    /// Hit point H at d(H, T) = `hit_distance`: the following starts.
    pub fn on_hit(&mut self, hit_distance: f64) {
        self.followed = hit_distance;
        self.blocked = false;
        self.aim = None;
    }

    /// Left the boundary: a new motion to goal.
    pub fn on_leave(&mut self) {
        self.least_heuristic = f64::INFINITY;
        self.blocked = false;
        self.aim = None;
        self.tangent_side = None;
    }

    /// Leaves when d_reach ([`Aim::reach`]) is a Step under d_followed.
    pub fn leaves(&self, d_reach: f64) -> bool {
        d_reach <= self.followed - self.margin
    }

    /// Records X: d_followed.
    pub fn observe(&mut self, v: &LeaveView) {
        self.followed = self.followed.min(distance(v.position, v.goal));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bug() -> TangentBug {
        TangentBug::new(Tuning {
            step: 1.0,
            margin: 1.0,
            min_reach: 0.25,
            follow_band: 2.0,
        })
    }

    fn aim(point: Point, heuristic: f64) -> Aim {
        Aim {
            point,
            heuristic: Some(heuristic),
            reach: f64::INFINITY,
            goal_seen: true,
        }
    }

    #[test]
    fn motion_to_goal_stops_following_tangents_at_the_local_minimum() {
        let mut b = bug();
        let (x, t) = (Point::new(0.0, 0.0), Point::new(100.0, 0.0));
        let o = Point::new(50.0, 20.0);
        let unseen = Aim {
            goal_seen: false,
            ..aim(o, 110.0)
        };
        assert_eq!(b.motion_aim(x, t, unseen, false, 1.0), t, "look toward T first");
        assert_eq!(b.motion_aim(x, t, aim(o, 110.0), true, 1.0), o);
        assert_eq!(b.follow_side(), Some(Side::Right), "O left of S–T: round the left");
        // Turning keeps the aim, whatever the scan says meanwhile.
        assert_eq!(b.motion_aim(x, t, aim(Point::new(50.0, -20.0), 150.0), false, 1.0), o);
        // h down to 105, then up by no more than the rise: still tangents,
        // T in view or not.
        assert_eq!(
            b.motion_aim(
                x,
                t,
                Aim {
                    goal_seen: false,
                    ..aim(o, 105.0)
                },
                true,
                1.0
            ),
            o
        );
        assert_eq!(b.motion_aim(x, t, aim(o, 106.0), true, 1.0), o);
        // More than the rise above the least h: toward T, to the boundary.
        assert_eq!(b.motion_aim(x, t, aim(o, 106.5), true, 1.0), t);
        assert_eq!(b.motion_aim(x, t, aim(o, 90.0), true, 1.0), t, "until the hit");
        b.on_hit(60.0);
        b.on_leave();
        assert_eq!(b.motion_aim(x, t, aim(o, 200.0), true, 1.0), o, "a new motion to goal");
    }

    #[test]
    fn leaves_when_a_reachable_point_is_a_step_closer_than_the_followed_boundary() {
        let mut b = bug();
        b.on_hit(100.0);
        let at = |x: f64| LeaveView {
            position: Point::new(x, 0.0),
            goal: Point::new(0.0, 0.0),
            goal_distance: x,
            path: x,
            sight: 0.0,
            reach: 0.0,
            hit_distance: 100.0,
            last_leave_distance: f64::INFINITY,
        };
        assert!(!b.leaves(99.5), "d_followed = d(H, T) = 100 at H");
        b.observe(&at(110.0));
        b.observe(&at(95.0));
        b.observe(&at(120.0));
        // d_followed = 95, the least distance the following has had.
        assert!(b.leaves(94.0));
        assert!(!b.leaves(94.5));
        b.on_hit(80.0);
        assert!(!b.leaves(94.0), "a new following starts from its own H");
    }
}
