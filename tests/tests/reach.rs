//! `bug_core::reach` checked independently of its code: text-grid fixtures
//! with hand-known verdicts, and a proptest against a brute-force BFS and
//! Dijkstra written plainly here (own clearance by scanning every obstacle
//! cell, no shared code).
//!
//! The fixtures use a 4 × 3 body on cells of side 1: circumradius 2.5, so the
//! circumscribed threshold is 2.5 + √2 ≈ 3.91 (a cell needs clearance 4); the
//! inscribed threshold is 1.5 − 0.001 (a cell needs clearance 2, i.e. no
//! obstacle among its 12 nearest cells). A doorway of g cells in a one-cell
//! wall gives its middle cell clearance (g + 1)/2 (g odd): 7 cells (wider
//! than the circumdiameter 5) → 4 → Yes; 3 cells (the body width, less than
//! 5) → 2 → Unsure; 2 cells (narrower than the width) → 1 → No.

extern crate alloc;

use alloc::collections::{BinaryHeap, VecDeque};

use bug_core::collision::Body;
use bug_core::prelude::*;
use bug_core::reach::{Disk, Reachable, reach};
use proptest::prelude::*;

/// The fixtures' body.
const BODY: Body = Body {
    length: 4.0,
    width: 3.0,
};

/// The map of text rows and the centres of its `S` and `T` cells.
fn fixture(rows: &[&str]) -> (OccupancyGrid, Point, Point) {
    let map = OccupancyGrid::from_text(rows).expect("fixture");
    let find = |ch: char| {
        rows.iter()
            .enumerate()
            .find_map(|(r, row)| {
                row.chars()
                    .position(|c| c == ch)
                    .map(|c| map.cell_center(c as i64, r as i64))
            })
            .unwrap_or_else(|| panic!("no {ch} in the fixture"))
    };
    let (s, t) = (find('S'), find('T'));
    (map, s, t)
}

/// A wall across row 9 of a 21 × 19 map with a doorway `door` (columns).
fn doorway(door: &str) -> [String; 19] {
    core::array::from_fn(|r| match r {
        4 => ".........S...........".to_string(),
        9 => door.to_string(),
        14 => "...............T.....".to_string(),
        _ => ".....................".to_string(),
    })
}

fn verdict_of(rows: &[String]) -> (Reachable, Option<f64>, Point, Point) {
    let refs: Vec<&str> = rows.iter().map(String::as_str).collect();
    let (map, s, t) = fixture(&refs);
    let report = reach(&map, &BODY, s, t).expect("inside");
    (report.verdict, report.shortest, s, t)
}

#[test]
fn doorway_wider_than_the_circumdiameter_is_yes() {
    let (verdict, shortest, s, t) = verdict_of(&doorway("#######.......#######"));
    assert_eq!(verdict, Reachable::Yes);
    let straight = (s - t).norm();
    let length = shortest.expect("a path");
    // A path by hand through cells of clearance ≥ 4: (9,4) → (10,5) →
    // (10,12) → (12,14) → (15,14), √2 + 7 + 2√2 + 3 ≈ 14.24.
    let by_hand = 3.0 * 2f64.sqrt() + 10.0;
    assert!(
        length >= straight - 1e-9 && length <= by_hand + 1e-9,
        "{length} vs {straight}, {by_hand}"
    );
}

#[test]
fn doorway_of_the_body_width_is_unsure() {
    let (verdict, shortest, ..) = verdict_of(&doorway("#########...#########"));
    assert_eq!(verdict, Reachable::Unsure);
    assert!(shortest.is_some(), "the inscribed disk's length");
}

#[test]
fn doorway_narrower_than_the_body_width_is_no() {
    let (verdict, shortest, ..) = verdict_of(&doorway("#########..##########"));
    assert_eq!((verdict, shortest), (Reachable::No, None));
}

#[test]
fn enclosed_goal_is_no() {
    let (map, s, t) = fixture(&[
        "......................",
        "......................",
        "......................",
        "...S.........#######..",
        ".............#.....#..",
        ".............#..T..#..",
        ".............#.....#..",
        ".............#######..",
        "......................",
        "......................",
        "......................",
    ]);
    let report = reach(&map, &BODY, s, t).expect("inside");
    assert_eq!(report.verdict, Reachable::No);
}

#[test]
fn yes_reports_the_circumscribed_disk_and_unsure_the_inscribed() {
    let rows = doorway("#######.......#######");
    let refs: Vec<&str> = rows.iter().map(String::as_str).collect();
    let (map, s, t) = fixture(&refs);
    assert_eq!(
        reach(&map, &BODY, s, t).expect("inside").shortest_disk,
        Some(Disk::Circumscribed)
    );
    let rows = doorway("#########...#########");
    let refs: Vec<&str> = rows.iter().map(String::as_str).collect();
    let (map, s, t) = fixture(&refs);
    assert_eq!(
        reach(&map, &BODY, s, t).expect("inside").shortest_disk,
        Some(Disk::Inscribed)
    );
}

// ---- the brute force: nothing below calls bug_core::reach's helpers ----

/// Clearance of every cell centre: the distance to the nearest obstacle
/// cell centre, the ring of cells just outside the map included, by
/// scanning them all.
fn brute_clearance(w: usize, h: usize, occupied: &[bool]) -> Vec<f64> {
    let mut obstacles = Vec::new();
    for r in -1..=h as i64 {
        for c in -1..=w as i64 {
            let outside = r < 0 || c < 0 || r >= h as i64 || c >= w as i64;
            if outside || occupied[r as usize * w + c as usize] {
                obstacles.push((c, r));
            }
        }
    }
    let mut out = vec![0.0; w * h];
    for r in 0..h {
        for c in 0..w {
            let mut best = f64::INFINITY;
            for &(oc, or) in &obstacles {
                let (dx, dy) = ((oc - c as i64) as f64, (or - r as i64) as f64);
                best = best.min((dx * dx + dy * dy).sqrt());
            }
            out[r * w + c] = best;
        }
    }
    out
}

/// The eight neighbours of cell `i` inside a `w` × `h` grid, with step cost.
fn neighbours(i: usize, w: usize, h: usize) -> Vec<(usize, f64)> {
    let (c, r) = ((i % w) as i64, (i / w) as i64);
    let mut out = Vec::new();
    for dr in -1..=1i64 {
        for dc in -1..=1i64 {
            let (nc, nr) = (c + dc, r + dr);
            if (dc, dr) != (0, 0) && nc >= 0 && nr >= 0 && nc < w as i64 && nr < h as i64 {
                let cost = if dc != 0 && dr != 0 { 2f64.sqrt() } else { 1.0 };
                out.push((nr as usize * w + nc as usize, cost));
            }
        }
    }
    out
}

/// Plain BFS: is `t` 8-connected to `s` through cells where `ok` holds?
fn bfs(s: usize, t: usize, w: usize, h: usize, ok: &dyn Fn(usize) -> bool) -> bool {
    if !ok(s) {
        return false;
    }
    let mut seen = vec![false; w * h];
    let mut queue = VecDeque::from([s]);
    seen[s] = true;
    while let Some(i) = queue.pop_front() {
        if i == t {
            return true;
        }
        for (j, _) in neighbours(i, w, h) {
            if !seen[j] && ok(j) {
                seen[j] = true;
                queue.push_back(j);
            }
        }
    }
    false
}

/// Plain Dijkstra: the 8-connected length from `s` to `t` through cells
/// where `ok` holds.
fn dijkstra(s: usize, t: usize, w: usize, h: usize, ok: &dyn Fn(usize) -> bool) -> Option<f64> {
    #[derive(PartialEq)]
    struct Item(f64, usize);
    impl Eq for Item {}
    impl PartialOrd for Item {
        fn partial_cmp(&self, other: &Self) -> Option<core::cmp::Ordering> {
            Some(self.cmp(other))
        }
    }
    impl Ord for Item {
        fn cmp(&self, other: &Self) -> core::cmp::Ordering {
            other.0.total_cmp(&self.0)
        }
    }
    if !ok(s) {
        return None;
    }
    let mut dist = vec![f64::INFINITY; w * h];
    let mut heap = BinaryHeap::from([Item(0.0, s)]);
    dist[s] = 0.0;
    while let Some(Item(d, i)) = heap.pop() {
        if i == t {
            return Some(d);
        }
        if d > dist[i] {
            continue;
        }
        for (j, cost) in neighbours(i, w, h) {
            if ok(j) && d + cost < dist[j] {
                dist[j] = d + cost;
                heap.push(Item(d + cost, j));
            }
        }
    }
    None
}

/// A random map of up to 30 × 24 cells: rectangles and loose cells.
fn random_grid() -> impl Strategy<Value = (usize, usize, Vec<bool>)> {
    (12usize..=30, 10usize..=24).prop_flat_map(|(w, h)| {
        let rect = (0..w, 0..h, 1usize..8, 1usize..8);
        (
            Just((w, h)),
            prop::collection::vec(rect, 0..7),
            prop::collection::vec((0..w, 0..h), 0..12),
        )
            .prop_map(|((w, h), rects, cells)| {
                let mut occ = vec![false; w * h];
                for (x, y, rw, rh) in rects {
                    for r in y..(y + rh).min(h) {
                        for c in x..(x + rw).min(w) {
                            occ[r * w + c] = true;
                        }
                    }
                }
                for (c, r) in cells {
                    occ[r * w + c] = true;
                }
                (w, h, occ)
            })
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn verdict_and_length_agree_with_brute_force(
        (w, h, occ) in random_grid(),
        (length, width_share) in (1.0f64..7.0, 0.3f64..1.0),
        (s_pick, t_pick) in (any::<prop::sample::Index>(), any::<prop::sample::Index>()),
    ) {
        let width = length * width_share;
        let free: Vec<usize> = (0..w * h).filter(|&i| !occ[i]).collect();
        prop_assume!(!free.is_empty());
        let (s, t) = (free[s_pick.index(free.len())], free[t_pick.index(free.len())]);
        let clearance = brute_clearance(w, h, &occ);
        // The documented thresholds, from the body alone.
        let yes_r = 0.5 * (length * length + width * width).sqrt() + 2f64.sqrt();
        let no_r = 0.5 * length.min(width) - 1e-3;
        // Keep away from exact ties, which f32 rounding in the map may flip.
        prop_assume!(clearance.iter().all(|&c| (c - yes_r).abs() > 1e-4 && (c - no_r).abs() > 1e-4));
        let yes_ok = |i: usize| clearance[i] > yes_r;
        let no_ok = |i: usize| clearance[i] > no_r;
        let expected = if bfs(s, t, w, h, &yes_ok) {
            Reachable::Yes
        } else if bfs(s, t, w, h, &no_ok) {
            Reachable::Unsure
        } else {
            Reachable::No
        };

        let rows: Vec<String> = (0..h)
            .map(|r| (0..w).map(|c| if occ[r * w + c] { '#' } else { '.' }).collect())
            .collect();
        let refs: Vec<&str> = rows.iter().map(String::as_str).collect();
        let map = OccupancyGrid::from_text(&refs).expect("map");
        let centre = |i: usize| map.cell_center((i % w) as i64, (i / w) as i64);
        let report = reach(&map, &Body::new(length, width), centre(s), centre(t)).expect("inside");
        prop_assert_eq!(report.verdict, expected);

        let ok: &dyn Fn(usize) -> bool = match expected {
            Reachable::Yes => &yes_ok,
            _ => &no_ok,
        };
        match (report.shortest, dijkstra(s, t, w, h, ok)) {
            (Some(shortest), Some(brute)) => {
                let straight = (centre(s) - centre(t)).norm();
                prop_assert!(shortest >= straight - 1e-9, "{} < straight {}", shortest, straight);
                prop_assert!(shortest <= brute + 1e-9, "{} > brute-force {}", shortest, brute);
                // The module promises the 8-connected optimum itself.
                prop_assert!((shortest - brute).abs() < 1e-9, "{} != brute-force {}", shortest, brute);
            }
            (None, None) => prop_assert_eq!(expected, Reachable::No),
            (got, brute) => prop_assert!(false, "shortest {:?} but brute force {:?}", got, brute),
        }
    }
}
