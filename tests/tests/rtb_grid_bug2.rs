//! `bug_core::grid_bug2` against the Robotics Toolbox itself: the toolbox's
//! Bug2 path on the house floorplan from br3 to the kitchen, written by
//! `scripts/rtb_reference.py` (roboticstoolbox-python 1.5.0) into
//! `tests/data/rtb/house_bug2_br3_kitchen.csv`, compared cell by cell.
//!
//! The map is read in place from `../shared/data/rtb/house.png` (see
//! `../shared/data/SOURCES.md` §5: toolbox cell (x, y) is image column x,
//! row 396 − y). The counts are the (1 302 cells, length 1 397.5 to
//! the one decimal it gives, 2 hit points); the length is recomputed here
//! from the CSV's cells by counting axis and diagonal moves.

extern crate alloc;

use alloc::string::String;
use alloc::vec::Vec;

use bug_core::grid_bug2::{Cell, GridBug2};
use bug_core::io::load_image_map;
use bug_tests::{repo_root, shared_data};

/// The toolbox's path and hit points, as its script wrote them.
struct Reference {
    cells: Vec<Cell>,
    hit_points: Vec<Cell>,
}

fn parse_cell(text: &str) -> Cell {
    let (x, y) = text.split_once(',').unwrap_or_else(|| panic!("'{text}' is not x,y"));
    Cell::new(x.trim().parse().unwrap(), y.trim().parse().unwrap())
}

fn load_reference() -> Reference {
    let path = repo_root().join("tests/data/rtb/house_bug2_br3_kitchen.csv");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = text.lines();
    let provenance: String = lines.next().unwrap_or_default().into();
    assert!(
        provenance.starts_with("# written by scripts/rtb_reference.py: roboticstoolbox-python 1.5.0"),
        "the CSV names its script and toolbox version: {provenance}"
    );
    let hits = lines.next().unwrap_or_default();
    let hit_points = hits
        .strip_prefix("# toolbox hit points:")
        .unwrap_or_else(|| panic!("second line lists the hit points: {hits}"))
        .split_whitespace()
        .map(parse_cell)
        .collect();
    assert_eq!(lines.next(), Some("x,y"));
    let cells = lines.filter(|l| !l.is_empty()).map(parse_cell).collect();
    Reference { cells, hit_points }
}

/// Length of a path of 8-connected moves: axis moves count 1, diagonal √2.
fn length_by_counting(cells: &[Cell]) -> f64 {
    let (mut axis, mut diagonal) = (0u32, 0u32);
    for w in cells.windows(2) {
        match ((w[1].x - w[0].x).abs(), (w[1].y - w[0].y).abs()) {
            (1, 0) | (0, 1) => axis += 1,
            (1, 1) => diagonal += 1,
            step => panic!("{:?} → {:?} is no 8-connected move ({step:?})", w[0], w[1]),
        }
    }
    f64::from(axis) + f64::from(diagonal) * core::f64::consts::SQRT_2
}

#[test]
fn house_br3_to_kitchen_is_the_toolbox_path_cell_by_cell() {
    let data = shared_data().expect("../shared/data beside the repository (the house floorplan)");
    let map = load_image_map(&data.join("rtb/house.png")).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(
        (map.width(), map.height()),
        (596, 397),
        "SOURCES.md §5: 397 rows × 596 columns"
    );
    let reference = load_reference();

    let path = GridBug2::new(&map)
        .run(Cell::new(50, 50), Cell::new(320, 190))
        .unwrap_or_else(|e| panic!("{e}"));

    // The counts, from the toolbox's own CSV.
    assert_eq!(reference.cells.len(), 1302);
    assert_eq!(reference.hit_points.len(), 2);
    let length = length_by_counting(&reference.cells);
    assert!(
        (length - 1397.5).abs() < 0.05,
        "toolbox path length {length} is not 1397.5 to one decimal"
    );

    // Cell by cell: the first difference, if any, is the one reported.
    let first_difference = path
        .cells
        .iter()
        .zip(&reference.cells)
        .position(|(ours, theirs)| ours != theirs);
    assert_eq!(
        first_difference,
        None,
        "paths part at step {first_difference:?}: ours {:?}, toolbox {:?}",
        first_difference.map(|i| path.cells[i]),
        first_difference.map(|i| reference.cells[i])
    );
    assert_eq!(path.cells.len(), reference.cells.len());
    assert_eq!(path.hit_points, reference.hit_points);
    assert!((path.length() - length).abs() < 1e-9, "{} vs {length}", path.length());
    // Leaving happens on the m-line: every leave point is a cell of the path.
    assert_eq!(path.leave_points.len(), 2);
    assert!(path.leave_points.iter().all(|p| reference.cells.contains(p)));
}
