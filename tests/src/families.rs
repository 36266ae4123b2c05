//! The seeded map families of issue 12's acceptance, each scenario drawn from
//! a u64 seed, deterministically (proptest's ChaCha `TestRng`, as the random
//! maps of [`crate::random`]):
//!
//! - [`Family::Doorway`] (a): a wall across a 400 × 240 map, 4–12 thick, at
//!   x ∈ [150, 250], with one doorway of 41–72 cells (1.71–3 × the 24-wide
//!   car; 41 is the first whole width at or above 1.7 × 24 = 40.8); S and T
//!   on opposite sides, each at least 10 off the doorway's edges
//!   across its line. Intended verdict: yes.
//! - [`Family::Rectangles`] (b): the random rectangle maps of
//!   [`crate::random::random_scenario`], as today. No intended verdict.
//! - [`Family::Rooms`] (c): a Moving-AI-like floor plan, 3–4 × 2–3 rooms on
//!   400 × 240 with walls 4 thick, joined by doors of 41–60 cells (at most the wall's length less
//!   24) along a
//!   random spanning tree plus about a third of the other walls; S and T in
//!   two different rooms. Intended verdict: yes.
//! - [`Family::Slit`] (d): the doorway wall with a slit of 34 cells (1.4 ×
//!   the car width, rounded up to a whole cell), S and T on opposite sides
//!   anywhere. Wider than the car, narrower than its circumdiameter 38.4, so
//!   reach answers unsure (the inscribed disk passes, the circumscribed one
//!   cannot): the car can pass only roughly aligned with the slit.
//! - [`Family::Boxed`]: the random rectangles of (b) with T inside a closed
//!   square ring 4 thick, 50 across inside (a map whose S lies within 55
//!   of T, Chebyshev, is replaced by the one of the seed plus 10 000).
//!   Intended verdict: no.
//!
//! Every scenario uses the patent's defaults with step 1.0 and a step limit
//! of 200 000, the start heading toward T, and S and T at least 30 from
//! every obstacle (the car fits at S at any heading).

use bug_core::prelude::*;
use bug_core::reach::Reachable;
use proptest::prelude::RngExt;
use proptest::strategy::{Strategy, ValueTree};
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};

use crate::random::random_scenario;

/// Maps per family in the suites.
pub const FAMILY_MAPS: usize = 100;
/// Width of the wall, slit and room maps.
pub const FAMILY_W: u32 = 400;
/// Height of the wall, slit and room maps.
pub const FAMILY_H: u32 = 240;
/// Smallest and largest doorway of (a): 1.7 and 3 × the car width, whole cells.
const DOORWAY: (i64, i64) = (41, 72);
/// The slit of (d): 1.4 × the car width, rounded up to a whole cell.
pub const SLIT: i64 = 34;
/// Doors between rooms (at most the wall's length less 24, so a door keeps
/// 12 from each corner).
const ROOM_DOOR: (i64, i64) = (41, 60);
/// Wall thickness between rooms.
const ROOM_WALL: i64 = 4;
/// S and T keep this far from every wall and the border.
const CLEAR: i64 = 30;

/// One of the four families.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Family {
    /// (a) a wall with one doorway 1.7–3 × the car width.
    Doorway,
    /// (b) random rectangles.
    Rectangles,
    /// (c) rooms joined by doors.
    Rooms,
    /// (d) a wall with a slit 1.4 × the car width.
    Slit,
    /// T boxed in by a closed ring on a random rectangle map.
    Boxed,
}

impl Family {
    /// The four, in the order.
    pub const ALL: [Family; 5] = [
        Family::Doorway,
        Family::Rectangles,
        Family::Rooms,
        Family::Slit,
        Family::Boxed,
    ];

    /// Short name for tables.
    pub fn name(self) -> &'static str {
        match self {
            Family::Doorway => "doorway",
            Family::Rectangles => "rectangles",
            Family::Rooms => "rooms",
            Family::Slit => "slit",
            Family::Boxed => "boxed",
        }
    }

    /// The reachability verdict the generator builds for, if any.
    pub fn intended(self) -> Option<Reachable> {
        match self {
            Family::Doorway | Family::Rooms => Some(Reachable::Yes),
            Family::Rectangles => None,
            Family::Slit => Some(Reachable::Unsure),
            Family::Boxed => Some(Reachable::No),
        }
    }

    /// The scenario of this family drawn from `seed`, run by `kind`.
    pub fn scenario(self, seed: u64, kind: AlgorithmKind) -> Scenario {
        let mut rng = seeded(self, seed);
        match self {
            Family::Doorway => wall_with_gap(&mut rng, DOORWAY, true, kind),
            Family::Rectangles => {
                let mut runner = TestRunner::new_with_rng(Config::default(), rng);
                random_scenario(kind)
                    .new_tree(&mut runner)
                    .expect("random rectangle map")
                    .current()
            }
            Family::Rooms => rooms(&mut rng, kind),
            Family::Slit => wall_with_gap(&mut rng, (SLIT, SLIT), false, kind),
            Family::Boxed => boxed_goal(seed, kind),
        }
    }

    /// Scenarios for seeds `0..n`.
    pub fn scenarios(self, n: usize, kind: AlgorithmKind) -> Vec<Scenario> {
        (0..n as u64).map(|seed| self.scenario(seed, kind)).collect()
    }
}

/// A ChaCha generator for (family, seed): 32 bytes, the family's name then
/// the seed.
fn seeded(family: Family, seed: u64) -> TestRng {
    let mut bytes = [0u8; 32];
    let name = family.name().as_bytes();
    bytes[..name.len()].copy_from_slice(name);
    bytes[24..].copy_from_slice(&seed.to_le_bytes());
    TestRng::from_seed(RngAlgorithm::ChaCha, &bytes)
}

/// The patent defaults at step 1.0 with the suites' step limit.
fn family_params() -> Params {
    Params {
        step: 1.0,
        max_steps: 200_000,
        ..Params::default()
    }
}

/// A scenario on `map` from `s` toward `t`, heading at T.
fn toward(map: OccupancyGrid, s: Point, t: Point, kind: AlgorithmKind) -> Scenario {
    let heading = (t.y - s.y).atan2(t.x - s.x);
    Scenario::new(map, Pose::new(s.x, s.y, heading), t, family_params(), kind)
}

/// A free map of the family size with the world rectangles `rects`
/// ([x0, x1) × [y0, y1), whole numbers) filled.
fn map_with(rects: &[(i64, i64, i64, i64)]) -> OccupancyGrid {
    let mut map = OccupancyGrid::new(FAMILY_W, FAMILY_H, 1.0, Vector::zeros()).expect("family map");
    let rows = i64::from(FAMILY_H);
    map.edit(|e| {
        for &(x0, x1, y0, y1) in rects {
            // World y up, image rows down.
            e.fill_rect(x0, rows - y1, x1 - 1, rows - 1 - y0, true);
        }
    });
    map
}

/// A vertical wall across the map with one gap of width in `gap` (cells);
/// S left of it, T right of it; with `off_line` both stay at least 10 off
/// the gap's edges across its line.
fn wall_with_gap(rng: &mut TestRng, gap: (i64, i64), off_line: bool, kind: AlgorithmKind) -> Scenario {
    let (w, h) = (i64::from(FAMILY_W), i64::from(FAMILY_H));
    let width = rng.random_range(gap.0..=gap.1);
    let thick = rng.random_range(4..=12i64);
    let x0 = rng.random_range(150..=250 - thick);
    let y0 = rng.random_range(CLEAR..=h - CLEAR - width);
    let map = map_with(&[(x0, x0 + thick, 0, y0), (x0, x0 + thick, y0 + width, h)]);
    let mut side = |lo: i64, hi: i64| loop {
        let (x, y) = (rng.random_range(lo..=hi), rng.random_range(CLEAR..=h - CLEAR));
        if !off_line || y < y0 - 10 || y > y0 + width + 10 {
            return Point::new(x as f64 + 0.5, y as f64 + 0.5);
        }
    };
    let s = side(CLEAR, x0 - CLEAR);
    let t = side(x0 + thick + CLEAR, w - CLEAR);
    toward(map, s, t, kind)
}

/// A grid of rooms joined by doors along a random spanning tree, plus a
/// door in about a third of the remaining walls; S and T in two rooms.
fn rooms(rng: &mut TestRng, kind: AlgorithmKind) -> Scenario {
    let (w, h) = (i64::from(FAMILY_W), i64::from(FAMILY_H));
    let (cols, rows) = (rng.random_range(3..=4i64), rng.random_range(2..=3i64));
    let (pitch_x, pitch_y) = (w / cols, h / rows);
    let room = |i: i64| (i % cols, i / cols);
    // Walls between neighbouring rooms: (room a, room b).
    let mut walls = Vec::new();
    for i in 0..cols * rows {
        let (c, r) = room(i);
        if c + 1 < cols {
            walls.push((i, i + 1));
        }
        if r + 1 < rows {
            walls.push((i, i + cols));
        }
    }
    // Random spanning tree: Kruskal over the walls in a shuffled order.
    for k in (1..walls.len()).rev() {
        walls.swap(k, rng.random_range(0..=k));
    }
    let mut parent: Vec<i64> = (0..cols * rows).collect();
    let find = |parent: &mut [i64], mut i: i64| {
        while parent[i as usize] != i {
            i = parent[i as usize];
        }
        i
    };
    let mut rects = Vec::new();
    for &(a, b) in &walls {
        let (ra, rb) = (find(&mut parent, a), find(&mut parent, b));
        let door = if ra != rb {
            parent[ra as usize] = rb;
            true
        } else {
            rng.random_range(0..3) == 0
        };
        let (c, r) = room(a);
        let vertical = b == a + 1;
        // The wall's span along its length and its position across.
        let (along0, along1, across) = if vertical {
            (r * pitch_y, (r + 1) * pitch_y, (c + 1) * pitch_x)
        } else {
            (c * pitch_x, (c + 1) * pitch_x, (r + 1) * pitch_y)
        };
        let (lo, hi) = (across - ROOM_WALL / 2, across + ROOM_WALL / 2);
        // Walls reach half a thickness past the room's corners, closing them.
        let (end0, end1) = (along0 - ROOM_WALL / 2, along1 + ROOM_WALL / 2);
        let mut pieces = vec![(end0, end1)];
        if door {
            let width = rng.random_range(ROOM_DOOR.0..=ROOM_DOOR.1.min(along1 - along0 - 24));
            let start = rng.random_range(along0 + 12..=along1 - 12 - width);
            pieces = vec![(end0, start), (start + width, end1)];
        }
        for (p0, p1) in pieces {
            rects.push(if vertical { (lo, hi, p0, p1) } else { (p0, p1, lo, hi) });
        }
    }
    let map = map_with(&rects);
    let n = cols * rows;
    let a = rng.random_range(0..n);
    let b = (a + rng.random_range(1..n)) % n;
    let mut point_in = |i: i64| {
        let (c, r) = room(i);
        let x = rng.random_range(c * pitch_x + CLEAR..=(c + 1) * pitch_x - CLEAR);
        let y = rng.random_range(r * pitch_y + CLEAR..=(r + 1) * pitch_y - CLEAR);
        Point::new(x as f64 + 0.5, y as f64 + 0.5)
    };
    let (s, t) = (point_in(a), point_in(b));
    toward(map, s, t, kind)
}

/// The rectangle map of `seed` (or of `seed` + 10 000, + 20 000, … while S
/// lies within 55 of T) with a closed square ring around T.
fn boxed_goal(seed: u64, kind: AlgorithmKind) -> Scenario {
    let (inner, wall) = (25, 4);
    let mut scenario = Family::Rectangles.scenario(seed, kind);
    let mut next = seed;
    while {
        let (dx, dy) = (scenario.start.x - scenario.goal.x, scenario.start.y - scenario.goal.y);
        dx.abs().max(dy.abs()) < f64::from(inner + wall + 26)
    } {
        next += 10_000;
        scenario = Family::Rectangles.scenario(next, kind);
    }
    let (tx, ty) = (scenario.goal.x as i64, scenario.goal.y as i64);
    let rows = i64::from(scenario.map.height());
    let (x0, x1) = (tx - i64::from(inner + wall), tx + i64::from(inner + wall));
    let (y0, y1) = (ty - i64::from(inner + wall), ty + i64::from(inner + wall));
    let w = i64::from(wall);
    scenario.map.edit(|e| {
        for (a, b, c, d) in [
            (x0, x1, y0, y0 + w),
            (x0, x1, y1 - w, y1),
            (x0, x0 + w, y0, y1),
            (x1 - w, x1, y0, y1),
        ] {
            e.fill_rect(a, rows - d, b - 1, rows - 1 - c, true);
        }
    });
    scenario
}
