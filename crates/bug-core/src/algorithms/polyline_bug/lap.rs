//! Lap geometry for Polyline Bug's unreachable test: does the path the car
//! followed from H back to H separate it from T?
//!
//! A lap keeps the obstacle on one side. Going round an obstacle, the loop
//! has the obstacle inside and its orientation matches the obstacle side
//! (obstacle on the left: counter-clockwise); T is then cut off when it lies
//! inside the loop. Going round the inside of an enclosure (the map border
//! and what touches it), the orientation is the opposite one and T is cut
//! off when it lies outside. A loop that passes neither test came from a
//! follower that slipped from one obstacle to a neighbour.

use crate::action::Outcome;
use crate::geom::{Point, Side, distance};

use super::{LAP_SPACING, PolylineBug, State, View};
use crate::algorithms::Circuit;

/// The least path, in lap radii, of a loop that closes away from H.
const LOOP_LENGTH: f64 = 8.0;

/// Twice the signed area of the closed polygon (positive counter-clockwise).
fn double_area(poly: &[Point]) -> f64 {
    let n = poly.len();
    (0..n)
        .map(|i| {
            let (a, b) = (poly[i], poly[(i + 1) % n]);
            a.x * b.y - b.x * a.y
        })
        .sum()
}

/// Winding number of the closed polygon around `p` (crossings of the ray
/// to +X, signed by direction).
fn winding(poly: &[Point], p: Point) -> i32 {
    let n = poly.len();
    let mut w = 0;
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        let side = (b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y);
        if a.y <= p.y && b.y > p.y && side > 0.0 {
            w += 1;
        } else if a.y > p.y && b.y <= p.y && side < 0.0 {
            w -= 1;
        }
    }
    w
}

/// Whether the closed path `lap` (obstacle on its left when
/// `obstacle_left`) separates the car from `goal`.
pub fn separates(lap: &[Point], obstacle_left: bool, goal: Point) -> bool {
    if lap.len() < 3 {
        return false;
    }
    let area = double_area(lap);
    if area == 0.0 {
        return false;
    }
    let goal_inside = winding(lap, goal) != 0;
    let around_obstacle = (area > 0.0) == obstacle_left;
    goal_inside == around_obstacle
}

impl PolylineBug {
    /// Records the lap path and tells whether it closed: back within
    /// `lap_radius` of H after having been twice that far from it.
    pub(super) fn lap_closed(&mut self, v: &View) -> bool {
        let here = v.pose.position();
        if self.lap.last().is_none_or(|q| distance(*q, here) >= LAP_SPACING) {
            self.lap.push(here);
            if self.rule.restarts_on_loops()
                && self.loop_closed_elsewhere()
                && let Some(c) = self.circuit
            {
                self.restart_following(v, c);
                return false;
            }
        }
        let radius = self.lap_radius;
        self.circuit.as_mut().is_some_and(|c| c.observe(here, radius))
    }

    /// Whether the path since H has come back round to a point of itself
    /// away from H: within `lap_radius` of a recorded point at least
    /// `LOOP_LENGTH` lap radii of path back, having been more than twice
    /// that far from it in between. Checked as each lap point is
    /// recorded.
    pub(super) fn loop_closed_elsewhere(&self) -> bool {
        let Some((&here, before)) = self.lap.split_last() else {
            return false;
        };
        let r = self.lap_radius;
        let back = libm::ceil(LOOP_LENGTH * r / LAP_SPACING) as usize;
        let Some(older) = before.len().checked_sub(back) else {
            return false;
        };
        // Near H (point 0) the lap closure decides.
        let hit = self.lap[0];
        (1..older).any(|i| {
            let p = self.lap[i];
            distance(p, here) <= r
                && distance(p, hit) > 2.0 * r
                && before[i..].iter().any(|q| distance(*q, p) > 2.0 * r)
        })
    }

    /// The following starts afresh here, round what the car now circles
    /// (see [`Rule::restarts_on_loops`](crate::algorithms::classic::Rule::restarts_on_loops)):
    /// a new H without a hit event (the car touched nothing new), the
    /// rule's hit memory reset, the same side.
    pub(super) fn restart_following(&mut self, v: &View, c: Circuit) {
        let here = v.pose.position();
        let _ = self.rule.on_hit(here, v.d_goal, self.last_leave_distance);
        self.circuit = Some(Circuit::new(here, v.goal, c.obstacle));
        self.separating_laps = 0;
        self.lap.clear();
        self.lap.push(here);
    }

    /// A closed lap. One lap that separates the car from T is not enough:
    /// the lap of a follower that slipped through a door to a neighbouring
    /// wall can look like one that cuts T off. So every closed lap turns
    /// the following round, and the second lap from this H that separates
    /// the car from T (either way round) ends the run `unreachable`; the
    /// step limit bounds a follower that never closes such a lap. The state
    /// the car is in next.
    pub(super) fn close_lap(&mut self, v: &View, c: Circuit) -> State {
        let obstacle_left = c.obstacle == Side::Left;
        if separates(&self.lap, obstacle_left, v.goal) {
            self.separating_laps += 1;
            if self.separating_laps >= 2 {
                return State::Finished(Outcome::Unreachable);
            }
        }
        self.turn_round_here(v, c)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(ccw: bool) -> alloc::vec::Vec<Point> {
        let mut v = alloc::vec![
            Point::new(0.0, 0.0),
            Point::new(10.0, 0.0),
            Point::new(10.0, 10.0),
            Point::new(0.0, 10.0),
        ];
        if !ccw {
            v.reverse();
        }
        v
    }

    /// A follower whose lap is `path` (H first), points `LAP_SPACING`
    /// apart as `lap_closed` records them.
    fn following(path: &[Point]) -> PolylineBug {
        let mut bug = PolylineBug::new(&crate::params::Params::default());
        bug.lap = path.to_vec();
        bug
    }

    /// `n` points from `a` toward `b`, one apart, `a` first.
    fn line(a: Point, b: Point) -> alloc::vec::Vec<Point> {
        let n = distance(a, b) as usize;
        (0..n).map(|k| a + (b - a) * (k as f64 / n as f64)).collect()
    }

    /// The circle through `start` round `centre`, one apart, `start`
    /// first, up to `turns` of a full turn.
    fn circle(start: Point, centre: Point, turns: f64) -> alloc::vec::Vec<Point> {
        let r = distance(start, centre);
        let n = (2.0 * core::f64::consts::PI * r * turns) as usize;
        let a0 = libm::atan2(start.y - centre.y, start.x - centre.x);
        (0..=n)
            .map(|k| {
                let a = a0 - k as f64 / r;
                Point::new(centre.x + r * libm::cos(a), centre.y + r * libm::sin(a))
            })
            .collect()
    }

    #[test]
    fn a_loop_away_from_h_is_found_and_a_lap_back_to_h_is_not() {
        // The default lap radius is 26: a loop needs 8 × 26 of path.
        let (h, far) = (Point::new(0.0, 0.0), Point::new(400.0, 0.0));
        let mut path = line(h, far);
        // Round a circle of radius 80 beside the way out, back to `far`.
        let round = circle(far, Point::new(400.0, 80.0), 1.0);
        let half = round.len() / 2;
        path.extend_from_slice(&round[..half]);
        assert!(!following(&path).loop_closed_elsewhere(), "half way round");
        path.extend_from_slice(&round[half..]);
        assert!(following(&path).loop_closed_elsewhere(), "round and back");
        // Out and straight back to H: that is the lap closure's to judge.
        let mut back = line(h, far);
        back.extend(line(far, h));
        back.push(h);
        assert!(!following(&back).loop_closed_elsewhere());
        // A short wiggle (under 8 lap radii of path) is no loop.
        let mut wiggle = line(h, far);
        wiggle.extend(circle(far, Point::new(400.0, 25.0), 1.0));
        assert!(!following(&wiggle).loop_closed_elsewhere());
    }

    #[test]
    fn winding_and_area_of_a_square() {
        assert_eq!(double_area(&square(true)), 200.0);
        assert_eq!(double_area(&square(false)), -200.0);
        assert_eq!(winding(&square(true), Point::new(5.0, 5.0)), 1);
        assert_eq!(winding(&square(false), Point::new(5.0, 5.0)), -1);
        assert_eq!(winding(&square(true), Point::new(15.0, 5.0)), 0);
    }

    #[test]
    fn a_lap_cuts_the_goal_off_only_on_the_obstacle_side() {
        let inside = Point::new(5.0, 5.0);
        let outside = Point::new(50.0, 5.0);
        // Round an obstacle on the left (counter-clockwise): T inside is
        // enclosed with it, T outside is not.
        assert!(separates(&square(true), true, inside));
        assert!(!separates(&square(true), true, outside));
        // Inside an enclosure on the left (clockwise): the car is boxed in,
        // T outside is cut off, T inside is with the car.
        assert!(separates(&square(false), true, outside));
        assert!(!separates(&square(false), true, inside));
        // The same with the obstacle on the right.
        assert!(separates(&square(false), false, inside));
        assert!(separates(&square(true), false, outside));
        // Out and back along a line encloses nothing.
        let line = [Point::new(0.0, 0.0), Point::new(10.0, 0.0), Point::new(20.0, 0.0)];
        assert!(!separates(&line, true, inside));
    }
}
