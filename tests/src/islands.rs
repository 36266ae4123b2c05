//! Seeded maps of disjoint rectangles ("islands") for a small car at 360°,
//! on which the Bug family's guarantees are checked
//! (tests/tests/guarantees.rs). Each map comes from a u64 seed through
//! proptest's ChaCha `TestRng`, as the [`crate::families`] do.
//!
//! - The car is given ([`point_car_params`]); the
//!   map's clearances come from its antennae ([`Clearances`]).
//! - 2–8 axis-aligned rectangles 8–60 a side on [`ISLAND_W`] ×
//!   [`ISLAND_H`] cells of side 1, whole-numbered corners, so each is
//!   exactly the union of its cells and its perimeter is 2(w + h). Every
//!   two keep at least [`Clearances::gap`] apart and from the border, so
//!   no two merge and the follower never meets two at once.
//! - S and T keep [`Clearances::clear`] from every rectangle and
//!   [`Clearances::border`] from the border; T lies 80–240 from S; S has a
//!   random heading.
//! - On every [`RING_EVERY`]th seed a closed square ring
//!   ([`RING_THICK`] thick) encloses T, or S on odd such seeds: the goal
//!   cannot be reached. The ring is not convex and is not an island.

use bug_core::prelude::*;
use proptest::prelude::RngExt;
use proptest::test_runner::{RngAlgorithm, TestRng};

use crate::random::{Rect, fill_world_rect as fill, rect_distance};

/// Width of the island maps, cells of side 1.
pub const ISLAND_W: u32 = 320;
/// Height of the island maps.
pub const ISLAND_H: u32 = 240;
/// Every this many seeds a ring encloses T (even multiples) or S.
pub const RING_EVERY: u64 = 4;
/// Thickness of the ring.
pub const RING_THICK: f64 = 2.0;
/// The ring's inner half-side exceeds [`Clearances::clear`] by 0 to this.
pub const RING_SPREAD: f64 = 8.0;

/// Parameters shrunk through the table's keys, as `--set` would, then
/// validated.
fn shrunk(sets: &[(&str, f64)]) -> Params {
    let mut p = Params::default();
    for &(key, value) in sets {
        p.set(key, &value.to_string()).expect("a parameter of the table");
    }
    p.validate().expect("the shrunk car is valid");
    p
}

/// A 2 × 2 car at `fov_deg = 360`, step 0.5 (`step < car_width / 2`
/// asks less than 1), Dscs 4 (3 past the body's front), Dscb 5, the front
/// rectangle 12 × 10, arc Bug's rectangles 3 and 4 wide and 6 long, a
/// straight phase of 4, a sensor range of 40 and a step limit of 10 000
/// (the longest run to the goal took 1 862 cycles; the suite's table
/// prints it): the guarantees suite's point-like car.
pub fn point_car_params() -> Params {
    shrunk(&[
        ("car_length", 2.0),
        ("car_width", 2.0),
        ("small_arc_radius", 4.0),
        ("large_arc_radius", 5.0),
        ("rect_length", 12.0),
        ("rect_width", 10.0),
        ("straight_distance", 4.0),
        ("small_rect_width", 3.0),
        ("large_rect_width", 4.0),
        ("rect_antenna_length", 6.0),
        ("fov_deg", 360.0),
        ("sensor_range", 40.0),
        ("step", 0.5),
        ("max_steps", 10_000.0),
    ])
}

/// The distances the maps keep, from the car's antennae.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Clearances {
    /// Dscb's radius: the follower avoid-turns until Dscb sees nothing
    /// ahead, its documented clearance from the boundary.
    pub follow: f64,
    /// Least distance between two islands and from an island to the
    /// border: the follower walks at most `straight_distance` after Dscb
    /// clears, so it stays within `follow + straight_distance` of the
    /// obstacle it follows, and there Dscb is still clear of any other one
    /// `gap` away.
    pub gap: f64,
    /// S and T keep this far from every island and the ring: twice Dscb,
    /// so they lie outside every island grown by `follow` and the car
    /// starts and stops free.
    pub clear: f64,
    /// S and T keep this far from the border: the largest ring round
    /// either still keeps `gap` from the border.
    pub border: f64,
}

impl Clearances {
    /// The clearances of the car of `params`.
    pub fn of(params: &Params) -> Self {
        let follow = params.large_arc_radius;
        let (gap, clear) = (2.0 * follow + params.straight_distance, 2.0 * follow);
        Self {
            follow,
            gap,
            clear,
            border: gap + clear.ceil() + RING_THICK + RING_SPREAD + 1.0,
        }
    }
}

/// One island map: the scenario and the obstacles it was drawn from.
#[derive(Debug, Clone)]
pub struct IslandMap {
    /// The scenario, run by the algorithm it was asked for.
    pub scenario: Scenario,
    /// The rectangles, [x0, x1) × [y0, y1), pairwise at least
    /// [`Clearances::gap`] apart: the map's convex obstacles.
    pub islands: Vec<Rect>,
    /// The outer square of the closed ring, if there is one (the ring is
    /// this square less the one [`RING_THICK`] inside it).
    pub ring: Option<Rect>,
}

/// Distance between two rectangles (0 when they overlap).
pub fn rect_gap(a: &Rect, b: &Rect) -> f64 {
    let dx = (a.0 - b.1).max(b.0 - a.1).max(0.0);
    let dy = (a.2 - b.3).max(b.2 - a.3).max(0.0);
    (dx * dx + dy * dy).sqrt()
}

fn seeded(seed: u64) -> TestRng {
    let mut bytes = [0u8; 32];
    bytes[..7].copy_from_slice(b"islands");
    bytes[24..].copy_from_slice(&seed.to_le_bytes());
    TestRng::from_seed(RngAlgorithm::ChaCha, &bytes)
}

/// A whole number in [lo, hi].
fn whole(rng: &mut TestRng, lo: f64, hi: f64) -> f64 {
    rng.random_range(lo as i64..=hi as i64) as f64
}

/// The island map of `seed` for the car of `params`, run by `kind`.
pub fn island_map(seed: u64, kind: AlgorithmKind, params: &Params) -> IslandMap {
    let c = Clearances::of(params);
    let mut rng = seeded(seed);
    let (w, h) = (f64::from(ISLAND_W), f64::from(ISLAND_H));
    let b = c.border.ceil();
    let (s, t) = loop {
        let s = Point::new(whole(&mut rng, b, w - b) + 0.5, whole(&mut rng, b, h - b) + 0.5);
        let t = Point::new(whole(&mut rng, b, w - b) + 0.5, whole(&mut rng, b, h - b) + 0.5);
        let d = ((t.x - s.x).powi(2) + (t.y - s.y).powi(2)).sqrt();
        if (80.0..=240.0).contains(&d) {
            break (s, t);
        }
    };
    let heading = rng.random_range(-180.0..180.0f64).to_radians();
    let ring = (seed % RING_EVERY == RING_EVERY - 1).then(|| {
        let centre = if (seed / RING_EVERY).is_multiple_of(2) { t } else { s };
        let least = c.clear.ceil() + RING_THICK;
        let half = whole(&mut rng, least, least + RING_SPREAD);
        let (cx, cy) = (centre.x.floor(), centre.y.floor());
        (cx - half, cx + half + 1.0, cy - half, cy + half + 1.0)
    });
    let border = (c.gap, w - c.gap, c.gap, h - c.gap);
    let inside = |r: &Rect| r.0 >= border.0 && r.1 <= border.1 && r.2 >= border.2 && r.3 <= border.3;
    let mut islands: Vec<Rect> = Vec::new();
    let count = rng.random_range(2..=8usize);
    for _ in 0..400 {
        if islands.len() == count {
            break;
        }
        let (x, y) = (whole(&mut rng, 0.0, w), whole(&mut rng, 0.0, h));
        let r = (x, x + whole(&mut rng, 8.0, 60.0), y, y + whole(&mut rng, 8.0, 60.0));
        let free = inside(&r)
            && rect_distance(s, &r) >= c.clear
            && rect_distance(t, &r) >= c.clear
            && ring.is_none_or(|g| rect_gap(&g, &r) >= c.gap)
            && islands.iter().all(|o| rect_gap(o, &r) >= c.gap);
        if free {
            islands.push(r);
        }
    }
    let mut map = OccupancyGrid::new(ISLAND_W, ISLAND_H, 1.0, Vector::zeros()).expect("island map");
    let rows = i64::from(ISLAND_H);
    map.edit(|e| {
        for r in &islands {
            fill(e, rows, r, true);
        }
        if let Some(g) = ring {
            let k = RING_THICK;
            fill(e, rows, &g, true);
            fill(e, rows, &(g.0 + k, g.1 - k, g.2 + k, g.3 - k), false);
        }
    });
    let scenario = Scenario::new(map, Pose::new(s.x, s.y, heading), t, params.clone(), kind);
    IslandMap {
        scenario,
        islands,
        ring,
    }
}
