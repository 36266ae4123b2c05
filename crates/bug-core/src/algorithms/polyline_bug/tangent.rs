//! TangentBug's eyes on the follower: the tangent points of this cycle's
//! scan and where motion to goal heads (the rule itself is
//! `algorithms::classic::tangent_bug`, whose module docs give the reading).

use core::f64::consts::{FRAC_PI_2, FRAC_PI_3, PI};

use crate::action::Perception;
use crate::algorithms::classic::Rule;
use crate::algorithms::classic::tangent_bug::Aim;
use crate::geom::{Point, Pose, distance, heading_vector, vector_heading, wrap_angle};
use crate::maxrange::Scan;

use super::reach::Frame;
use super::{LEAVE_CONE, PolylineBug, State};

impl PolylineBug {
    /// The point motion to goal heads for this cycle and d_reach of the
    /// tangent points: T and no tangent points, but for TangentBug.
    pub(super) fn aim(&mut self, p: &Perception<'_>) -> (Point, f64) {
        if !matches!(self.rule, Rule::TangentBug(_)) {
            return (p.goal, f64::INFINITY);
        }
        let kept = match &self.rule {
            Rule::TangentBug(t) => t.kept_aim(),
            _ => None,
        };
        let fresh = self.tangent_aim(p, kept);
        let driving = self.state == State::GoToGoal;
        let moving = matches!(self.state, State::Align | State::GoToGoal);
        let Rule::TangentBug(t) = &mut self.rule else {
            return (p.goal, f64::INFINITY);
        };
        let point = if moving {
            t.motion_aim(p.pose.position(), p.goal, fresh, driving, self.reach.turn_radius)
        } else {
            fresh.point
        };
        (point, fresh.reach)
    }

    /// T when its corridor is free as far as the scan sees (or T is out of
    /// view: turn toward it), else the reachable tangent point of least
    /// d(X, O) + d(O, T); with d_reach: the least d(P, T) of the reachable
    /// tangent points and of the way toward T (0 when T is in sight).
    ///
    /// A tangent point within the turning radius of `kept`, the one motion
    /// to goal heads for, wins unless another is a turning radius better:
    /// two ends of nearly equal h would otherwise take turns, the car
    /// turning to each in its turn (a room family map at 360°: 30 000
    /// cycles on the spot).
    fn tangent_aim(&self, p: &Perception<'_>, kept: Option<Point>) -> Aim {
        let (x, goal) = (p.pose.position(), p.goal);
        let d = distance(x, goal);
        let unseen = Aim {
            point: goal,
            heuristic: None,
            reach: f64::INFINITY,
            goal_seen: false,
        };
        let Some(scan) = p.scan else {
            return unseen;
        };
        let known = || scan.points.iter().chain(&self.near).copied();
        let along = |q: Point| Frame::new(&Pose::new(x.x, x.y, vector_heading(q - x)));
        let pass_to = |q: Point| self.reach.pass_within(&along(q), known());
        let clear = self.reach.turn_radius;
        let bonus = |o: Point| {
            if kept.is_some_and(|k| distance(k, o) <= clear) {
                clear
            } else {
                0.0
            }
        };
        // (score, h, O)
        let mut best: Option<(f64, f64, Point)> = None;
        let mut reach = f64::INFINITY;
        for o in self.tangent_points(scan) {
            let (to, from) = (distance(x, o), distance(o, goal));
            if pass_to(o) < to {
                continue;
            }
            reach = reach.min(from);
            let score = to + from - bonus(o);
            if best.is_none_or(|(s, _, _)| score < s) {
                best = Some((score, to + from, o));
            }
        }
        let best = best.map(|(_, h, o)| (h, o));
        if !goal_in_view(scan, &p.pose, goal) {
            // The best tangent point still is one; motion to goal that
            // has none yet turns toward T to look.
            return match best {
                Some((h, o)) => Aim {
                    point: o,
                    heuristic: Some(h),
                    reach,
                    goal_seen: false,
                },
                None => Aim { reach, ..unseen },
            };
        }
        // The way toward T: its end as DistBug reads it, all of it when
        // the corridor is free to T.
        let pass = pass_to(goal);
        let go = self.reach.go_within(&along(goal), known());
        if pass >= d {
            reach = 0.0;
        } else if go > self.contact_slack() {
            reach = reach.min(d - go);
        }
        // Free as far as the corridor is known (T nearer, or the sensor's
        // depth): straight for T.
        if pass >= d.min(self.reach.pass_cap()) {
            return Aim {
                point: goal,
                heuristic: Some(d),
                reach,
                goal_seen: true,
            };
        }
        match best {
            Some((h, o)) => Aim {
                point: o,
                heuristic: Some(h),
                reach,
                goal_seen: true,
            },
            // Blocked and no way round in sight: toward T, to the boundary.
            None => Aim {
                reach,
                goal_seen: true,
                ..unseen
            },
        }
    }

    /// The tangent points of `scan`: where a return is next to a ray that
    /// saw nothing or went more than the body's passing width further, the
    /// nearer return ends an obstacle's visible boundary; the point stands
    /// the turning radius beside it, on the open side. A full circle wraps;
    /// the edges of a partial view are not endpoints.
    fn tangent_points<'s>(&self, scan: &'s Scan) -> impl Iterator<Item = Point> + 's {
        let n = scan.ranges.len();
        let wraps = scan.angle_increment * n as f64 >= 2.0 * PI - 1e-9;
        let (gap, clear) = (2.0 * self.reach.pass_half_width, self.reach.turn_radius);
        let origin = scan.pose.position();
        (0..n).flat_map(move |i| {
            let r = scan.ranges[i];
            let neighbour = move |j: isize| {
                let j = if wraps {
                    Some(j.rem_euclid(n as isize) as usize)
                } else {
                    usize::try_from(j).ok().filter(|&j| j < n)
                };
                j.map(|j| scan.ranges[j])
            };
            let ends = move |side: f64, other: Option<f64>| {
                let open = other.is_some_and(|o| o >= scan.max_range || o - r > gap);
                (r < scan.max_range && open).then(|| {
                    let a = scan.ray_angle(i);
                    let hit = origin + heading_vector(a) * r;
                    hit + heading_vector(a + side * FRAC_PI_2) * clear
                })
            };
            // The increment's sign says which way the next ray turns.
            let up = scan.angle_increment.signum();
            let i = i as isize;
            ends(-up, neighbour(i - 1))
                .into_iter()
                .chain(ends(up, neighbour(i + 1)))
        })
    }
}

/// Whether the scan measures the way toward `goal` from `pose`: all round,
/// or `goal` within the view less 60° each side (at 180°, polyline Bug's
/// leave cone of 30°), never less than that cone.
fn goal_in_view(scan: &Scan, pose: &Pose, goal: Point) -> bool {
    let n = scan.ranges.len();
    let span = libm::fabs(scan.angle_increment) * n.saturating_sub(1) as f64;
    if libm::fabs(scan.angle_increment) * n as f64 >= 2.0 * PI - 1e-9 {
        return true;
    }
    let error = wrap_angle(vector_heading(goal - pose.position()) - pose.theta);
    libm::fabs(error) <= LEAVE_CONE.max(span / 2.0 - FRAC_PI_3)
}
