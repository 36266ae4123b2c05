//! Grid Bug2 on grids small enough to follow by hand. Text rows are image
//! rows, top first, so toolbox cell (x, y) is character x of row
//! `height − 1 − y`. Each expected path was worked out by hand from the
//! toolbox's rules (and the toolbox 1.5.0 gives the same on these grids).

use super::*;

fn map(rows: &[&str]) -> OccupancyGrid {
    OccupancyGrid::from_text(rows).unwrap()
}

fn cells(list: &[(i64, i64)]) -> Vec<Cell> {
    list.iter().map(|&(x, y)| Cell::new(x, y)).collect()
}

const EMPTY: [&str; 5] = [".......", ".......", ".......", ".......", "......."];

/// A wall three cells high across the m-line y = 2.
const WALL: [&str; 5] = [".......", "...#...", "...#...", "...#...", "......."];

/// A closed box around (3, 3) with free space all round it.
const BOX: [&str; 7] = [
    ".........",
    ".#####...",
    ".#...#...",
    ".#...#...",
    ".#...#...",
    ".#####...",
    ".........",
];

#[test]
fn empty_grid_follows_the_rounded_m_line() {
    let m = map(&EMPTY);
    let path = GridBug2::new(&m).run(Cell::new(0, 0), Cell::new(6, 3)).unwrap();
    // Slope ½: one step in x each move, y the line's height rounded half
    // to even (0.5 → 0, 1.5 → 2 from 1 is +0.5 → 0, ...).
    assert_eq!(
        path.cells,
        cells(&[(0, 0), (1, 0), (2, 1), (3, 1), (4, 2), (5, 2), (6, 3)])
    );
    assert!(path.hit_points.is_empty() && path.leave_points.is_empty());
    assert!((path.length() - (3.0 + 3.0 * core::f64::consts::SQRT_2)).abs() < 1e-12);
}

#[test]
fn steep_and_diagonal_lines_step_along_their_long_axis() {
    let m = map(&EMPTY);
    let up = GridBug2::new(&m).run(Cell::new(2, 0), Cell::new(3, 4)).unwrap();
    // x at y = 1..4 is 2.25, 2.5, 2.75, 3 in exact arithmetic, but the
    // normalised line's floats give 2.5000000000000004 at y = 2 (as the
    // toolbox's do), so the half is rounded up there: 2, 3, 3, 3.
    assert_eq!(up.cells, cells(&[(2, 0), (2, 1), (3, 2), (3, 3), (3, 4)]));
    let diagonal = GridBug2::new(&m).run(Cell::new(4, 4), Cell::new(0, 0)).unwrap();
    assert_eq!(diagonal.cells, cells(&[(4, 4), (3, 3), (2, 2), (1, 1), (0, 0)]));
}

#[test]
fn a_wall_is_hit_followed_clockwise_and_left_on_the_m_line() {
    let m = map(&WALL);
    let path = GridBug2::new(&m).run(Cell::new(0, 2), Cell::new(6, 2)).unwrap();
    // Hit at (2, 2): (3, 2) is the wall. The first outside neighbour in
    // W, SW, S, SE order is SE (3, 3); turning on from it the trace goes
    // N to (2, 1), round the wall's foot by (3, 0), up to (4, 1) and
    // (4, 2). There it is on the m-line, 2 from the goal (the hit was 4)
    // and (5, 2) is free, so it leaves — but, as the toolbox does, takes
    // the edge cell it had picked, (4, 3), first; the m-line step from
    // there is (1, −1).
    assert_eq!(
        path.cells,
        cells(&[
            (0, 2),
            (1, 2),
            (2, 2),
            (2, 1),
            (3, 0),
            (4, 1),
            (4, 2),
            (4, 3),
            (5, 2),
            (6, 2)
        ])
    );
    assert_eq!(path.hit_points, cells(&[(2, 2)]));
    assert_eq!(path.leave_points, cells(&[(4, 2)]));
    let (straight, diagonal) = (6.0, 3.0);
    assert!((path.length() - (straight + diagonal * core::f64::consts::SQRT_2)).abs() < 1e-12);
}

#[test]
fn an_enclosed_goal_ends_trapped_after_one_lap() {
    // The toolbox raises NoPathError("robot is trapped") here with one hit
    // point: its edge list runs out (no m-line cell on the box's outside is
    // nearer the goal than the hit), not a repeated hit.
    let m = map(&BOX);
    for (start, hit) in [((8, 3), (6, 3)), ((8, 0), (6, 1)), ((8, 6), (6, 5))] {
        let err = GridBug2::new(&m)
            .run(Cell::new(start.0, start.1), Cell::new(3, 3))
            .unwrap_err();
        let GridBug2Error::Trapped { at, reason } = err else {
            panic!("from {start:?}: {err}");
        };
        assert_eq!(reason, TrapReason::EdgeClosed, "from {start:?}");
        // Back at the hit point after one lap round the box.
        assert_eq!(at, Cell::new(hit.0, hit.1), "from {start:?}");
    }
}

#[test]
fn a_pocket_facing_away_from_the_start_is_a_trap() {
    // Goal (2, 2) in a walled pocket: the robot hits its right side at
    // (4, 2) and walks all the way round it; the only m-line cells on the
    // way are the hit point itself and (0, 2), farther from the goal, so
    // the edge list runs out (the toolbox: NoPathError, one hit point).
    let m = map(&[".......", ".###...", ".#.#...", ".###...", "......."]);
    let err = GridBug2::new(&m).run(Cell::new(6, 2), Cell::new(2, 2)).unwrap_err();
    assert_eq!(
        err,
        GridBug2Error::Trapped {
            at: Cell::new(4, 2),
            reason: TrapReason::EdgeClosed
        }
    );
}

#[test]
fn the_step_limit_is_a_typed_error() {
    let m = map(&WALL);
    let planner = GridBug2::new(&m).with_max_steps(5);
    assert_eq!(
        planner.run(Cell::new(0, 2), Cell::new(6, 2)),
        Err(GridBug2Error::StepLimit { steps: 5 })
    );
    // Nine moves reach the goal: a limit of nine is enough.
    assert!(planner.with_max_steps(9).run(Cell::new(0, 2), Cell::new(6, 2)).is_ok());
}

#[test]
fn bad_endpoints_are_refused_before_any_move() {
    let m = map(&WALL);
    let planner = GridBug2::new(&m);
    let free = Cell::new(0, 0);
    assert_eq!(
        planner.run(Cell::new(-1, 0), free),
        Err(GridBug2Error::StartOutside(Cell::new(-1, 0)))
    );
    assert_eq!(
        planner.run(free, Cell::new(7, 0)),
        Err(GridBug2Error::GoalOutside(Cell::new(7, 0)))
    );
    assert_eq!(
        planner.run(Cell::new(3, 2), free),
        Err(GridBug2Error::StartOnObstacle(Cell::new(3, 2)))
    );
    assert_eq!(
        planner.run(free, Cell::new(3, 1)),
        Err(GridBug2Error::GoalOnObstacle(Cell::new(3, 1)))
    );
}

#[test]
fn start_at_the_goal_is_a_path_of_one_cell() {
    let m = map(&EMPTY);
    let path = GridBug2::new(&m).run(Cell::new(3, 3), Cell::new(3, 3)).unwrap();
    assert_eq!(path.cells, cells(&[(3, 3)]));
    assert_eq!(path.length(), 0.0);
}

#[test]
fn toolbox_cells_map_to_image_rows_bottom_up() {
    let m = map(&WALL);
    let grid = ToolboxGrid::new(&m);
    // Image row 1 (second text row) is toolbox y = 3.
    assert_eq!(grid.from_image(3, 1), Cell::new(3, 3));
    assert_eq!(grid.to_image(Cell::new(3, 3)), (3, 1));
    assert!(!grid.is_free(Cell::new(3, 3)) && grid.is_free(Cell::new(3, 4)));
}
