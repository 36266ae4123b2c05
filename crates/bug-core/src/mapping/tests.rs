use super::*;
use crate::geom::Pose;
use crate::geom::{Point, SimilarityTransform, Vector, heading_vector};
use crate::map::OccupancyGrid;
use crate::maxrange::{SensorSpec, cast_ray_dda, scan};
use alloc::string::String;
use alloc::vec::Vec;
use core::f64::consts::PI;

fn close(a: Point, x: f64, y: f64) -> bool {
    (a.x - x).abs() < 1e-9 && (a.y - y).abs() < 1e-9
}

fn grid(w: u32, h: u32) -> LogOddsGrid {
    LogOddsGrid::new(w, h, 1.0, Vector::zeros(), LogOddsParams::default()).expect("grid")
}

/// The fused grid as text rows: `#` occupied, `.` free, `?` unknown.
fn picture(g: &LogOddsGrid) -> Vec<String> {
    (0..g.height())
        .map(|r| {
            (0..g.width())
                .map(|c| {
                    let i = g.index(i64::from(c), i64::from(r)).expect("inside");
                    match g.state(i) {
                        CellState::Occupied => '#',
                        CellState::Free => '.',
                        CellState::Unknown => '?',
                    }
                })
                .collect()
        })
        .collect()
}

#[test]
fn scan_points_follow_the_patent_transform() {
    // Frame A at t_A = (10, 5), rotated −90° in W (the patent's example frame).
    let t = SimilarityTransform::new(1.0, -PI / 2.0, Vector::new(10.0, 5.0));
    let ranges = [3.0, 2.0, 100.0, f64::NAN];
    let fan = BeamFan {
        angle_min: 0.0,
        angle_increment: PI / 2.0,
        ranges: &ranges,
        max_range: 50.0,
    };
    let pts = scan_points(&t, &fan);
    // Beam 0 along A's +x = W's −y: (10, 5 − 3). Beam 1 along A's +y = W's +x:
    // (10 + 2, 5). Beams 2 (≥ max range) and 3 (NaN) are no return.
    assert_eq!(pts.len(), 2);
    assert!(close(pts[0], 10.0, 2.0), "{:?}", pts[0]);
    assert!(close(pts[1], 12.0, 5.0), "{:?}", pts[1]);
    // k = 2, θ = 30°: p_A = (1, 0) → 2·(cos 30°, sin 30°) + (1, 1).
    let t = SimilarityTransform::new(2.0, PI / 6.0, Vector::new(1.0, 1.0));
    let fan = BeamFan { ranges: &[1.0], ..fan };
    let p = scan_points(&t, &fan)[0];
    assert!(close(p, 1.0 + 3f64.sqrt(), 2.0), "{p:?}");
}

#[test]
fn one_beam_marks_crossed_cells_free_and_its_end_occupied() {
    let mut g = grid(8, 3);
    // From the centre of cell (1, 1) along +x, range 4.0 ends in column 5.
    let t = SimilarityTransform::new(1.0, 0.0, Vector::new(1.5, 1.5));
    let fan = BeamFan {
        angle_min: 0.0,
        angle_increment: 0.0,
        ranges: &[4.0],
        max_range: 10.0,
    };
    g.insert(&t, &fan);
    g.insert(&t, &fan);
    assert_eq!(picture(&g), ["????????", "?....#??", "????????"]);
    // A max-range reading marks free space only, up to the max range.
    let mut g = grid(8, 3);
    let fan = BeamFan {
        ranges: &[f64::INFINITY],
        max_range: 4.0,
        ..fan
    };
    g.insert(&t, &fan);
    g.insert(&t, &fan);
    assert_eq!(picture(&g), ["????????", "?.....??", "????????"]);
}

#[test]
fn a_hit_wins_over_misses_of_the_same_scan() {
    let mut g = grid(8, 3);
    let t = SimilarityTransform::new(1.0, 0.0, Vector::new(1.5, 1.5));
    // Beam 0 ends in column 3; beam 1 (same direction) runs through it.
    let fan = BeamFan {
        angle_min: 0.0,
        angle_increment: 0.0,
        ranges: &[2.0, 5.0],
        max_range: 10.0,
    };
    g.insert(&t, &fan);
    let i = g.index(3, 1).expect("inside");
    assert_eq!(g.log_odds(i), LogOddsParams::default().hit);
    // Column 2 was crossed by both beams but changes once.
    let j = g.index(2, 1).expect("inside");
    assert_eq!(g.log_odds(j), LogOddsParams::default().miss);
}

#[test]
fn log_odds_are_clamped() {
    let mut g = grid(4, 1);
    let t = SimilarityTransform::new(1.0, 0.0, Vector::new(0.5, 0.5));
    let fan = BeamFan {
        angle_min: 0.0,
        angle_increment: 0.0,
        ranges: &[2.0],
        max_range: 10.0,
    };
    for _ in 0..50 {
        g.insert(&t, &fan);
    }
    let p = LogOddsParams::default();
    assert_eq!(g.log_odds(2), p.max);
    assert_eq!(g.log_odds(1), p.min);
    assert!(g.probability(2) > 0.96 && g.probability(1) < 0.13);
    assert!(!g.is_observed(3) && g.is_observed(0));
}

#[test]
fn fusing_a_simulated_scan_marks_exactly_the_cells_the_sensor_hit() {
    let map = OccupancyGrid::from_text(&[
        "....................",
        "..####..............",
        "..........#.........",
        "..........#....##...",
        "....................",
        "...#................",
        "......#######.......",
        "....................",
    ])
    .expect("map");
    let spec = SensorSpec {
        range: 30.0,
        fov: 2.0 * PI,
        resolution: PI / 90.0,
        noise: 0.0,
    };
    for pose in [
        Pose::new(7.3, 4.6, 0.4),
        Pose::new(14.5, 1.5, -2.0),
        Pose::new(1.25, 6.75, PI / 2.0),
    ] {
        let s = scan(&pose, &spec, &map, None);
        let mut g = LogOddsGrid::like(&map, 0, LogOddsParams::default()).expect("grid");
        g.insert_scan(&s, 1.0);
        for k in 0..s.ranges.len() {
            let hit = cast_ray_dda(&map, pose.position(), heading_vector(s.ray_angle(k)), spec.range);
            if let Some((c, r)) = hit.cell
                && let Some(i) = map.index(c, r)
            {
                assert!(g.is_occupied(i), "ray {k} from {pose:?}: cell ({c}, {r}) not marked");
            }
        }
        for i in 0..map.cells().len() {
            if g.is_observed(i) && g.log_odds(i) > 0.0 {
                assert!(map.cells()[i], "cell {i} marked occupied but free in the map");
            }
        }
    }
}

#[test]
fn three_positions_rebuild_the_room_within_one_cell() {
    // The patent's example: one room scanned from three positions at three
    // angles, one of them −90°, merged into one map. The scanner reports in
    // half-units, so k = 0.5 brings its ranges into map units.
    let mut room = OccupancyGrid::new(80, 60, 1.0, Vector::zeros()).expect("room");
    room.edit(|e| {
        e.fill_rect(0, 0, 79, 0, true);
        e.fill_rect(0, 59, 79, 59, true);
        e.fill_rect(0, 0, 0, 59, true);
        e.fill_rect(79, 0, 79, 59, true);
        e.fill_rect(35, 25, 44, 32, true);
    });
    let spec = SensorSpec {
        range: 200.0,
        fov: PI,
        resolution: 0.25 * PI / 180.0,
        noise: 0.0,
    };
    let poses = [
        Pose::new(15.5, 15.5, 0.0),
        Pose::new(64.2, 44.7, PI / 2.0),
        Pose::new(40.0, 50.3, -PI / 2.0),
    ];
    let mut fused = LogOddsGrid::like(&room, 0, LogOddsParams::default()).expect("grid");
    for pose in poses {
        let s = scan(&pose, &spec, &room, None);
        let half_units: Vec<f64> = s.ranges.iter().map(|r| r * 2.0).collect();
        let fan = BeamFan {
            angle_min: s.angle_min,
            angle_increment: s.angle_increment,
            ranges: &half_units,
            max_range: 2.0 * spec.range,
        };
        fused.insert(
            &SimilarityTransform::new(0.5, pose.theta, Vector::new(pose.x, pose.y)),
            &fan,
        );
    }
    let near_fused = |c: i64, r: i64| {
        (-1..=1).any(|dr| (-1..=1).any(|dc| fused.index(c + dc, r + dr).is_some_and(|i| fused.is_occupied(i))))
    };
    let (mut walls, mut matched) = (0usize, 0usize);
    for r in 0..60 {
        for c in 0..80 {
            let wall = room.is_occupied(c, r);
            let i = room.index(c, r).expect("inside");
            if fused.is_occupied(i) {
                assert!(
                    wall || near_wall(&room, c, r),
                    "({c}, {r}) fused occupied far from any wall"
                );
            }
            if wall && is_surface(&room, c, r) {
                walls += 1;
                matched += usize::from(near_fused(c, r));
            }
        }
    }
    let share = matched as f64 / walls as f64;
    #[cfg(feature = "std")]
    std::eprintln!("room from three positions: {matched} of {walls} wall cells within one cell ({share:.3})");
    assert!(share >= 0.95, "{matched} of {walls} wall cells matched ({share:.3})");
}

fn near_wall(map: &OccupancyGrid, c: i64, r: i64) -> bool {
    (-1..=1).any(|dr| (-1..=1).any(|dc| map.is_occupied(c + dc, r + dr)))
}

/// An obstacle cell with a free 4-neighbour inside the map.
fn is_surface(map: &OccupancyGrid, c: i64, r: i64) -> bool {
    [(1, 0), (-1, 0), (0, 1), (0, -1)]
        .iter()
        .any(|&(dc, dr)| map.index(c + dc, r + dr).is_some() && !map.is_occupied(c + dc, r + dr))
}

#[test]
fn covering_grid_is_aligned_and_contains_the_data() {
    let mut b = Bounds::empty();
    assert!(b.is_empty());
    assert!(matches!(
        LogOddsGrid::covering(&b, 0.5, 1, LogOddsParams::default()),
        Err(MappingError::NoData)
    ));
    b.include(Point::new(-1.2, 3.1));
    b.include(Point::new(2.9, 4.0));
    b.include(Point::new(f64::NAN, 100.0));
    let g = LogOddsGrid::covering(&b, 0.5, 2, LogOddsParams::default()).expect("grid");
    // x: floor(−2.4) − 2 = −5 … floor(5.8) + 1 + 2 = 8 → 13 cells from −2.5.
    assert_eq!((g.width(), g.height(), g.origin()), (13, 7, Vector::new(-2.5, 2.0)));
    assert_eq!(g.cell_of(Point::new(-1.2, 3.1)), (2, 4));
    let huge = LogOddsGrid::covering(&b, 1e-4, 0, LogOddsParams::default());
    assert!(matches!(huge, Err(MappingError::TooLarge { .. })), "{huge:?}");
}

#[test]
fn segments_outside_the_grid_are_clipped() {
    // The sensor stands left of the grid; its beam enters at x = 0.
    let mut g = grid(6, 1);
    let t = SimilarityTransform::new(1.0, 0.0, Vector::new(-3.0, 0.5));
    let fan = BeamFan {
        angle_min: 0.0,
        angle_increment: 0.0,
        ranges: &[7.5],
        max_range: 20.0,
    };
    g.insert(&t, &fan);
    g.insert(&t, &fan);
    assert_eq!(picture(&g), ["....#?"]);
    // A beam that never enters the grid changes nothing.
    let t = SimilarityTransform::new(1.0, PI / 2.0, Vector::new(-3.0, 0.5));
    g.insert(&t, &fan);
    assert_eq!(picture(&g), ["....#?"]);
}

#[test]
fn cast_finds_the_first_occupied_cell_boundary() {
    // The return at x = 7.0 lies on a boundary: it belongs to cell 7, the
    // cell the beam enters there.
    let mut g = grid(10, 1);
    let t = SimilarityTransform::new(1.0, 0.0, Vector::new(0.5, 0.5));
    let fan = BeamFan {
        angle_min: 0.0,
        angle_increment: 0.0,
        ranges: &[6.5],
        max_range: 20.0,
    };
    g.insert(&t, &fan);
    assert_eq!(g.cast(Point::new(2.25, 0.5), Vector::new(1.0, 0.0), 20.0), Some(4.75));
    assert_eq!(g.cast(Point::new(2.25, 0.5), Vector::new(1.0, 0.0), 3.0), None);
    assert_eq!(g.cast(Point::new(2.25, 0.5), Vector::new(-1.0, 0.0), 20.0), None);
    let occupied = g.to_occupancy_grid(false).expect("grid");
    assert_eq!(occupied.cells().iter().filter(|&&o| o).count(), 1);
    let cautious = g.to_occupancy_grid(true).expect("grid");
    // Cells 0–6 were crossed once (unknown: one miss is not enough), 8–9 never.
    assert_eq!(cautious.cells().iter().filter(|&&o| o).count(), 10);
    assert_eq!(
        g.counts(),
        CellCounts {
            occupied: 1,
            free: 0,
            unknown: 9
        }
    );
}

#[test]
fn bad_params_are_rejected() {
    let d = LogOddsParams::default();
    assert_eq!(d.validate(), Ok(()));
    let p = LogOddsParams { hit: -1.0, ..d };
    assert!(matches!(p.validate(), Err(MappingError::BadParam { field: "hit", .. })));
    assert!(
        LogOddsParams {
            free_threshold: 1.0,
            ..d
        }
        .validate()
        .is_err()
    );
    assert!(LogOddsParams { miss: f32::NAN, ..d }.validate().is_err());
    assert!(
        LogOddsParams {
            occupied_threshold: 9.0,
            ..d
        }
        .validate()
        .is_err()
    );
}

#[cfg(feature = "std")]
#[test]
fn twenty_simulated_scans_of_the_default_map_reproduce_its_obstacles() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../maps/default.png");
    let map = crate::io::load_image_map(std::path::Path::new(path)).expect("maps/default.png");
    let spec = SensorSpec {
        range: 150.0,
        fov: PI,
        resolution: 0.25 * PI / 180.0,
        noise: 0.0,
    };
    let mut poses = Vec::new();
    for (k, (x, y)) in [60.0, 180.0, 300.0, 420.0, 600.0]
        .iter()
        .flat_map(|&x| [40.0, 120.0, 220.0, 370.0].map(|y| (x, y)))
        .enumerate()
    {
        let pose = Pose::new(x, y, k as f64 * 2.0 * PI / 7.0);
        assert!(!map.is_occupied_at(pose.position()), "pose {pose:?} in an obstacle");
        poses.push(pose);
    }
    assert_eq!(poses.len(), 20);
    let mut fused = LogOddsGrid::like(&map, 0, LogOddsParams::default()).expect("grid");
    for pose in &poses {
        fused.insert_scan(&scan(pose, &spec, &map, None), 1.0);
    }
    // Visible: a surface obstacle cell in some pose's field of view and
    // range whose centre is reached by the sight line before any other
    // obstacle cell (sampled every 0.05 cells, independent of the ray walk).
    let visible = |c: i64, r: i64| {
        let target = map.cell_center(c, r);
        poses.iter().any(|pose| {
            let d = target - pose.position();
            let dist = d.norm();
            let bearing = crate::geom::wrap_angle(libm::atan2(d.y, d.x) - pose.theta);
            if dist > spec.range - 1.0 || bearing.abs() > spec.fov / 2.0 {
                return false;
            }
            let n = (dist / 0.05) as usize;
            (0..=n).all(|s| {
                let p = pose.position() + d * (s as f64 / n as f64);
                let cell = map.cell_of(p);
                cell == (c, r) || !map.is_occupied(cell.0, cell.1)
            })
        })
    };
    let (mut seen, mut recalled, mut claimed, mut right) = (0usize, 0usize, 0usize, 0usize);
    for r in 0..i64::from(map.height()) {
        for c in 0..i64::from(map.width()) {
            let i = map.index(c, r).expect("inside");
            if fused.is_occupied(i) {
                claimed += 1;
                right += usize::from(map.cells()[i]);
            }
            if map.cells()[i] && is_surface(&map, c, r) && visible(c, r) {
                seen += 1;
                recalled += usize::from(fused.is_occupied(i));
            }
        }
    }
    let precision = right as f64 / claimed as f64;
    let recall = recalled as f64 / seen as f64;
    std::eprintln!(
        "default.png, 20 poses: precision {precision:.4} ({right}/{claimed}), recall {recall:.4} ({recalled}/{seen})"
    );
    assert!(
        precision >= 0.9 && recall >= 0.9,
        "precision {precision}, recall {recall}"
    );
}
