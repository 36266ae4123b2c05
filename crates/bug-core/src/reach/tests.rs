use super::*;
use crate::collision::body_collides;
use crate::geom::{Pose, Vector};

fn open_map(w: u32, h: u32) -> OccupancyGrid {
    OccupancyGrid::new(w, h, 1.0, Vector::zeros()).expect("map")
}

#[test]
fn reach_open_map_straight_row_is_yes_at_the_straight_distance() {
    let map = open_map(100, 60);
    let body = Body::new(10.0, 8.0);
    let report = reach(&map, &body, Point::new(20.5, 30.5), Point::new(80.5, 30.5)).expect("inside");
    assert_eq!(report.verdict, Reachable::Yes);
    assert_eq!(report.shortest_disk, Some(Disk::Circumscribed));
    assert!((report.shortest.expect("path") - 60.0).abs() < 1e-12);
}

#[test]
fn reach_enclosed_goal_is_no() {
    let mut map = open_map(100, 60);
    map.edit(|e| {
        e.fill_rect(60, 10, 90, 50, true);
        e.fill_rect(62, 12, 88, 48, false);
    });
    let report = reach(
        &map,
        &Body::new(4.0, 3.0),
        Point::new(20.5, 30.5),
        Point::new(75.5, 30.5),
    )
    .expect("inside");
    assert_eq!(report.verdict, Reachable::No);
    assert_eq!((report.shortest, report.shortest_disk), (None, None));
}

#[test]
fn reach_thresholds_are_the_collision_quick_accept_and_the_inscribed_disk() {
    let body = Body::new(30.0, 24.0);
    let radii = DiskRadii::new(&body, 2.0);
    assert!((radii.circumscribed - (body.half_diagonal() + 2.0 * core::f64::consts::SQRT_2)).abs() < 1e-12);
    assert!((radii.inscribed - (12.0 - 2.0 * INSCRIBED_SLACK_CELLS)).abs() < 1e-12);
    // Every cell that lets the circumscribed disk through is collision-free
    // for the body at any heading, anywhere in the cell.
    let mut map = open_map(80, 60);
    map.edit(|e| e.fill_rect(40, 0, 42, 35, true));
    let radii = DiskRadii::new(&body, 1.0);
    for row in 0..60 {
        for col in 0..80 {
            let i = map.index(col, row).expect("inside");
            if f64::from(map.distance_cells(i)) <= radii.circumscribed {
                continue;
            }
            let c = map.cell_center(col, row);
            for k in 0..8 {
                let (dx, dy) = (f64::from(k % 3) * 0.49 - 0.49, f64::from(k / 3) * 0.49 - 0.49);
                let pose = Pose::new(c.x + dx, c.y + dy, f64::from(k) * 0.7);
                assert!(!body_collides(&pose, &body, &map), "({col},{row}) k {k}");
            }
        }
    }
}

#[test]
fn reach_goal_tolerance_counts_cells_meeting_the_goal_disk() {
    // T sits on an obstacle cell: unreachable exactly, but with tolerance ½
    // its four side neighbours, ½ from T, are targets.
    let mut map = open_map(40, 40);
    map.set(20, 20, true);
    let goal = map.cell_center(20, 20);
    let body = Body::new(1.0, 1.0);
    let start = Point::new(5.5, 19.5);
    let exact = reach(&map, &body, start, goal).expect("inside");
    assert_eq!(exact.verdict, Reachable::No);
    let within = reach_within(&map, &body, start, goal, 0.5).expect("inside");
    assert_ne!(within.verdict, Reachable::No);
}

#[test]
fn reach_rejects_points_outside_and_bad_bodies() {
    let map = open_map(10, 10);
    let body = Body::new(1.0, 1.0);
    let inside = Point::new(5.0, 5.0);
    assert!(matches!(
        reach(&map, &body, Point::new(-1.0, 5.0), inside),
        Err(ReachError::StartOutsideMap { .. })
    ));
    assert!(matches!(
        reach(&map, &body, inside, Point::new(5.0, f64::NAN)),
        Err(ReachError::GoalOutsideMap { .. })
    ));
    assert!(matches!(
        reach(&map, &Body::new(0.0, 1.0), inside, inside),
        Err(ReachError::BadBody { .. })
    ));
    assert!(matches!(
        reach_within(&map, &body, inside, inside, -1.0),
        Err(ReachError::BadTolerance(_))
    ));
}
