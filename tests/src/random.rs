//! The random rectangle maps both Bug suites run on: the same strategy and,
//! with the suites' fixed seed, the same 500 maps for every algorithm.

use bug_core::map::GridEdit;
use bug_core::prelude::*;
use proptest::prelude::*;

/// A rectangle [x0, x1) × [y0, y1) in world units.
pub type Rect = (f64, f64, f64, f64);

/// Width of the random maps, cells of side 1.
pub const RANDOM_W: u32 = 320;
/// Height of the random maps.
pub const RANDOM_H: u32 = 240;
/// Start and goal keep this clear of every rectangle and the border, so
/// the car can turn at the start and stop at the goal.
pub const RANDOM_CLEAR: f64 = 30.0;

/// Fills world rectangle `r` of a map `rows` high with `value` (world y
/// up, image rows down).
pub fn fill_world_rect(e: &mut GridEdit<'_>, rows: i64, r: &Rect, value: bool) {
    e.fill_rect(
        r.0 as i64,
        rows - r.3 as i64,
        r.1 as i64 - 1,
        rows - 1 - r.2 as i64,
        value,
    );
}

/// Distance from `p` to rectangle `r` (0 inside it).
pub fn rect_distance(p: Point, r: &Rect) -> f64 {
    let dx = (r.0 - p.x).max(0.0).max(p.x - r.1);
    let dy = (r.2 - p.y).max(0.0).max(p.y - r.3);
    (dx * dx + dy * dy).sqrt()
}

/// A random map of 3–8 rectangles 6–75 on a side, with a free start (any
/// heading) and a free goal 80–250 away; rectangles too near either are
/// dropped. Step 1.0, step limit 200 000, algorithm `kind`.
pub fn random_scenario(kind: AlgorithmKind) -> impl Strategy<Value = Scenario> {
    let (w, h, c) = (f64::from(RANDOM_W), f64::from(RANDOM_H), RANDOM_CLEAR);
    let rect = (0.0..w, 0.0..h, 6.0..76.0f64, 6.0..76.0f64).prop_map(|(x, y, rw, rh)| {
        let (x, y) = (x.floor(), y.floor());
        (x, x + rw.floor(), y, y + rh.floor())
    });
    (
        prop::collection::vec(rect, 3..=8),
        (c..w - c, c..h - c, -180.0..180.0f64),
        (80.0..250.0f64, -180.0..180.0f64),
    )
        .prop_map(move |(mut rects, (sx, sy, deg), (dist, bearing))| {
            let start = Pose::new(sx, sy, deg.to_radians());
            let goal = Point::new(
                (sx + dist * bearing.to_radians().cos()).clamp(c, w - c),
                (sy + dist * bearing.to_radians().sin()).clamp(c, h - c),
            );
            rects.retain(|r| rect_distance(start.position(), r) >= c && rect_distance(goal, r) >= c);
            let mut map = OccupancyGrid::new(RANDOM_W, RANDOM_H, 1.0, Vector::zeros()).expect("map");
            let rows = i64::from(RANDOM_H);
            map.edit(|e| {
                for r in &rects {
                    fill_world_rect(e, rows, r, true);
                }
            });
            let params = Params {
                step: 1.0,
                max_steps: 200_000,
                ..Params::default()
            };
            Scenario::new(map, start, goal, params, kind)
        })
}
