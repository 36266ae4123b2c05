//! The circuit around an obstacle: one boundary following, from its hit
//! point H (相遇点) to its leave point L, in the words every Bug algorithm
//! uses.
//!
//! Entry point: [`Circuit`]. It holds H, d(H, T), the side the obstacle is
//! kept on, the heading turned since H and what closing a lap needs. The
//! side has one meaning everywhere: [`Circuit::obstacle`] is the side of the
//! car the obstacle lies on, so an avoid-turn turns to
//! [`Circuit::avoid_side`] (its opposite) and an approach-turn to
//! [`Circuit::approach_side`] (the obstacle's side).
//!
//! # Lap closure
//! A lap is closed when the car, having been farther than twice a return
//! radius from H since the circuit began ([`Circuit::went_away`]), comes
//! back within that radius ([`Circuit::observe`]). An algorithm may ask for
//! more (arc Bug also wants a half turn of heading, polyline Bug a loop that
//! separates the car from T); the winding ([`Circuit::turned`]) is kept for
//! that.

use crate::geom::{Point, Side, distance};

/// One boundary following, from hit point H to leave point L.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Circuit {
    /// Hit point H (相遇点).
    pub hit: Point,
    /// d(H, T).
    pub hit_distance: f64,
    /// The side of the car the obstacle is kept on: avoid-turns turn away
    /// from it, approach-turns toward it. Polyline Bug fixes it from H to
    /// L (\[0122\]) unless it turns the following round; arc Bug judges it
    /// again at antenna touches unless `arc_side_fixed` is on (its module
    /// documentation, "The obstacle side").
    pub obstacle: Side,
    /// Signed heading change since H (radians, counter-clockwise positive):
    /// the winding round the obstacle, one turn = 2π, as added by
    /// [`Circuit::turn_by`] (arc Bug does every cycle; polyline Bug closes
    /// laps by the loop's shape instead and leaves it 0).
    pub turned: f64,
    /// Whether the car has been farther than twice the return radius from H
    /// (a later return near H closes a lap).
    pub went_away: bool,
    /// Whether a lap that did not end the run has already turned the
    /// following round ([`Circuit::turn_round`]).
    pub turned_round: bool,
}

impl Circuit {
    /// A circuit starting at hit point `hit`, with T at `goal` and the
    /// obstacle on the `obstacle` side.
    pub fn new(hit: Point, goal: Point, obstacle: Side) -> Self {
        Self {
            hit,
            hit_distance: distance(hit, goal),
            obstacle,
            turned: 0.0,
            went_away: false,
            turned_round: false,
        }
    }

    /// The side avoid-turns (避开转向) turn to: away from the obstacle.
    pub fn avoid_side(&self) -> Side {
        self.obstacle.opposite()
    }

    /// The side approach-turns (接近转向) turn to: toward the obstacle.
    pub fn approach_side(&self) -> Side {
        self.obstacle
    }

    /// Adds `turn` radians of heading change to the winding.
    pub fn turn_by(&mut self, turn: f64) {
        self.turned += turn;
    }

    /// Records the car at `position`: whether it is back within
    /// `return_radius` of H after having been farther than twice that.
    pub fn observe(&mut self, position: Point, return_radius: f64) -> bool {
        let d = distance(position, self.hit);
        self.went_away |= d > 2.0 * return_radius;
        self.went_away && d <= return_radius
    }

    /// Follows the other way from here on, keeping H: the obstacle side
    /// flips and a new lap begins.
    pub fn turn_round(&mut self) {
        self.obstacle = self.obstacle.opposite();
        self.turned = 0.0;
        self.went_away = false;
        self.turned_round = true;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sides_and_hit_distance() {
        let c = Circuit::new(Point::new(0.0, 0.0), Point::new(3.0, 4.0), Side::Left);
        assert_eq!(c.hit_distance, 5.0);
        assert_eq!(c.avoid_side(), Side::Right);
        assert_eq!(c.approach_side(), Side::Left);
    }

    #[test]
    fn a_lap_closes_only_after_going_away_and_coming_back() {
        let mut c = Circuit::new(Point::new(0.0, 0.0), Point::new(100.0, 0.0), Side::Right);
        // Within the radius at the start: not a lap.
        assert!(!c.observe(Point::new(1.0, 0.0), 5.0));
        // Ten away is not farther than twice five.
        assert!(!c.observe(Point::new(10.0, 0.0), 5.0));
        assert!(!c.went_away);
        assert!(!c.observe(Point::new(10.5, 0.0), 5.0));
        assert!(c.went_away);
        // Back at exactly the radius: closed.
        assert!(c.observe(Point::new(0.0, 5.0), 5.0));
        c.turn_by(1.0);
        c.turn_by(-0.25);
        assert_eq!(c.turned, 0.75);
        c.turn_round();
        assert_eq!(
            (c.obstacle, c.turned, c.went_away, c.turned_round),
            (Side::Left, 0.0, false, true)
        );
        assert_eq!(c.hit, Point::new(0.0, 0.0));
    }
}
