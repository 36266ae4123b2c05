//! Where start and goal may go: the checks behind Place start, Place goal
//! and Goal from walk distance, with the core's rules and messages, and the
//! move of both onto a new map ([`Document::fit_to_map`]).

use bug_core::collision::body_collides;
use bug_core::prelude::*;

use crate::document::{Document, StartPose};

impl Document {
    /// Checks whether the car fits at `start` on this map (the core's rule
    /// and message); `Ok` if it does.
    pub fn check_start(&self, start: StartPose) -> Result<(), ParamError> {
        let pose = start.pose();
        if !pose.is_finite() {
            return Err(ParamError::NotFinitePoint { field: "start" });
        }
        if !self.map.contains(pose.position()) || body_collides(&pose, &self.params.body(), &self.map) {
            return Err(ParamError::StartInObstacle { x: start.x, y: start.y });
        }
        Ok(())
    }

    /// Checks whether `goal` is a free cell of this map (the core's rule and message).
    pub fn check_goal(&self, goal: Point) -> Result<(), ParamError> {
        if !(goal.x.is_finite() && goal.y.is_finite()) {
            return Err(ParamError::NotFinitePoint { field: "goal" });
        }
        if self.map.is_occupied_at(goal) {
            return Err(ParamError::GoalInObstacle { x: goal.x, y: goal.y });
        }
        Ok(())
    }

    /// Moves the start and the goal onto this map when they no longer fit
    /// (after a smaller or different map is opened): each goes to the free
    /// place nearest to where it was, with room for the car where the map
    /// has it. Returns one message per point moved, for the status; empty
    /// when both still fit.
    pub fn fit_to_map(&mut self) -> Vec<String> {
        let room = self.params.body().half_diagonal() + self.params.step;
        let (w, h) = (self.map.width(), self.map.height());
        let mut moved = Vec::new();
        if let Err(why) = self.check_start(self.start) {
            let start = self.start;
            let fits = |p: Point| {
                self.check_start(StartPose {
                    x: p.x,
                    y: p.y,
                    ..start
                })
                .is_ok()
            };
            match nearest_free(&self.map, start.pose().position(), room, fits) {
                Some(p) => {
                    self.start.x = p.x;
                    self.start.y = p.y;
                    moved.push(format!(
                        "Start moved to ({:.0}, {:.0}) on the {w} × {h} map ({why})",
                        p.x, p.y
                    ));
                }
                None => moved.push(format!(
                    "The start does not fit on the {w} × {h} map ({why}): place it with S"
                )),
            }
        }
        if let Err(why) = self.check_goal(self.goal) {
            let fits = |p: Point| self.check_goal(p).is_ok();
            match nearest_free(&self.map, self.goal, room, fits) {
                Some(p) => {
                    self.goal = p;
                    moved.push(format!(
                        "Goal moved to ({:.0}, {:.0}) on the {w} × {h} map ({why})",
                        p.x, p.y
                    ));
                }
                None => moved.push(format!(
                    "The goal does not fit on the {w} × {h} map ({why}): place it with T"
                )),
            }
        }
        moved
    }

    /// The goal `params.walk_distance` ahead of the start (the patent's walk
    /// distance), or the core's message if it leaves the map.
    pub fn goal_from_walk(&self) -> Result<Point, ParamError> {
        Scenario::with_walk(self.map.clone(), self.start.pose(), self.params.clone(), self.algorithm).map(|s| s.goal)
    }
}

/// The centre of the map cell nearest to `near` that is at least `room`
/// from every obstacle and from the map's edge and that `accept` takes; if
/// no cell has that much room, the nearest cell `accept` takes at all.
fn nearest_free(map: &OccupancyGrid, near: Point, room: f64, accept: impl Fn(Point) -> bool) -> Option<Point> {
    let (w, h) = (i64::from(map.width()), i64::from(map.height()));
    let o = map.origin();
    let (x1, y1) = (o.x + map.world_width(), o.y + map.world_height());
    let mut roomy = Vec::new();
    let mut free = Vec::new();
    for row in 0..h {
        for col in 0..w {
            let Some(i) = map.index(col, row) else { continue };
            if map.cells()[i] {
                continue;
            }
            let c = map.cell_center(col, row);
            let d2 = (c.x - near.x).powi(2) + (c.y - near.y).powi(2);
            let edge = (c.x - o.x).min(x1 - c.x).min(c.y - o.y).min(y1 - c.y);
            let clear = f64::from(map.distance_cells(i)) * map.cell_size();
            if clear.min(edge) >= room {
                roomy.push((d2, c));
            } else {
                free.push((d2, c));
            }
        }
    }
    for mut candidates in [roomy, free] {
        candidates.sort_by(|a, b| a.0.total_cmp(&b.0));
        if let Some((_, p)) = candidates.into_iter().find(|(_, p)| accept(*p)) {
            return Some(p);
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::document::blank_map;

    #[test]
    fn a_smaller_map_moves_the_goal_onto_it_and_says_so() {
        let mut d = Document {
            map: blank_map(300, 240).expect("map"),
            ..Document::default()
        };
        let moved = d.fit_to_map();
        assert_eq!(moved.len(), 1, "{moved:?}");
        assert!(moved[0].starts_with("Goal moved to ("), "{}", moved[0]);
        assert!(d.check_goal(d.goal).is_ok());
        assert!(d.goal.x < 300.0 && (d.goal.y - 200.0).abs() < 1.0, "{:?}", d.goal);
        d.scenario().validate().expect("the moved scenario runs");
        assert!(d.fit_to_map().is_empty(), "nothing more to move");
    }

    #[test]
    fn a_start_off_the_new_map_moves_to_the_nearest_place_the_car_fits() {
        let mut d = Document {
            map: blank_map(100, 100).expect("map"),
            goal: Point::new(50.0, 50.0),
            ..Document::default()
        };
        let moved = d.fit_to_map();
        assert_eq!(moved.len(), 1, "{moved:?}");
        assert!(moved[0].starts_with("Start moved to ("), "{}", moved[0]);
        assert!(d.check_start(d.start).is_ok());
    }

    #[test]
    fn walk_distance_goal_is_checked_against_the_map() {
        let mut d = Document::default();
        assert_eq!(d.goal_from_walk().expect("inside"), Point::new(400.0, 200.0));
        d.params.walk_distance = 600.0;
        let e = d.goal_from_walk().expect_err("leaves the map");
        assert_eq!(
            e.to_string(),
            "walk_distance = 600 leaves the map: the goal (720.00, 200.00) is outside it"
        );
    }
}
