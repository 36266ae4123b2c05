//! Map drawing and placing tools, as pure functions on world coordinates.
//!
//! Entry points: [`Tool`] (what a drag on the display does),
//! [`paint_stroke`], [`paint_rect`], [`paint_polyline`]. Each edits an
//! `OccupancyGrid` through `OccupancyGrid::edit`, so the distance field is
//! refreshed once per edit. The display (`view.rs`) turns mouse positions
//! into world points and calls these; tests call them directly.

use bug_core::map::GridEdit;
use bug_core::prelude::*;
use serde::{Deserialize, Serialize};

/// What the left mouse button does on the display.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Tool {
    /// Drag to pan the view.
    Pan,
    /// Drag to rotate the view about its centre.
    Rotate,
    /// Paint obstacles with a round brush.
    Brush,
    /// Erase obstacles with a round brush.
    Eraser,
    /// Drag a filled obstacle rectangle.
    Rectangle,
    /// Click vertices of a wall polyline; double-click or Enter ends it.
    Polyline,
    /// Click to place the start, drag to set its heading.
    Start,
    /// Click to place the goal.
    Goal,
    /// Click to place a labelled mark.
    Mark,
}

impl Tool {
    /// Every tool, in tool-bar order.
    pub const ALL: [Tool; 9] = [
        Tool::Pan,
        Tool::Rotate,
        Tool::Brush,
        Tool::Eraser,
        Tool::Rectangle,
        Tool::Polyline,
        Tool::Start,
        Tool::Goal,
        Tool::Mark,
    ];

    /// The label shown on its button and menu entry.
    pub fn label(self) -> &'static str {
        match self {
            Tool::Pan => "Pan",
            Tool::Rotate => "Rotate",
            Tool::Brush => "Brush",
            Tool::Eraser => "Eraser",
            Tool::Rectangle => "Rectangle",
            Tool::Polyline => "Polygon/line",
            Tool::Start => "Place start",
            Tool::Goal => "Place goal",
            Tool::Mark => "Mark",
        }
    }

    /// One line on what it does (tooltips and the help).
    pub fn hint(self) -> &'static str {
        match self {
            Tool::Pan => "Drag the map to move the view",
            Tool::Rotate => "Drag sideways to rotate the view",
            Tool::Brush => "Paint obstacles (black) with a round brush",
            Tool::Eraser => "Erase obstacles with a round brush",
            Tool::Rectangle => "Drag a filled obstacle rectangle",
            Tool::Polyline => "Click wall corners; double-click or Enter ends the wall, Esc cancels",
            Tool::Start => "Click to place the start S, drag to set the heading",
            Tool::Goal => "Click to place the goal T",
            Tool::Mark => "Click to place a labelled mark",
        }
    }

    /// Whether the tool edits the map (and so records an undo step).
    pub fn edits_map(self) -> bool {
        matches!(self, Tool::Brush | Tool::Eraser | Tool::Rectangle | Tool::Polyline)
    }
}

/// Map cell coordinates (fractional column, row from the top) of a world point.
pub fn cell_coords(map: &OccupancyGrid, p: Point) -> (f64, f64) {
    let o = map.origin();
    let s = map.cell_size();
    let col = (p.x - o.x) / s;
    let row = f64::from(map.height()) - (p.y - o.y) / s;
    (col, row)
}

fn disc_line(e: &mut GridEdit<'_>, a: (f64, f64), b: (f64, f64), radius: f64, occupied: bool) {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let len = (dx * dx + dy * dy).sqrt();
    let spacing = (radius * 0.5).max(0.5);
    let n = (len / spacing).ceil().clamp(1.0, 100_000.0) as usize;
    for i in 0..=n {
        let t = i as f64 / n as f64;
        e.fill_disc(a.0 + dx * t, a.1 + dy * t, radius, occupied);
    }
}

/// Paints (or erases, `occupied = false`) a brush stroke of radius `radius`
/// world units from `from` to `to`; returns whether any cell changed.
pub fn paint_stroke(map: &mut OccupancyGrid, from: Point, to: Point, radius: f64, occupied: bool) -> bool {
    let before = map.cells().to_vec();
    let r = (radius / map.cell_size()).max(0.5);
    let (a, b) = (cell_coords(map, from), cell_coords(map, to));
    map.edit(|e| disc_line(e, a, b, r, occupied));
    map.cells() != before.as_slice()
}

/// Fills the cells whose centres lie in the rectangle spanned by two world
/// corners; returns whether any cell changed.
pub fn paint_rect(map: &mut OccupancyGrid, a: Point, b: Point, occupied: bool) -> bool {
    let before = map.cells().to_vec();
    let (ca, cb) = (cell_coords(map, a), cell_coords(map, b));
    let (c0, c1) = (ca.0.min(cb.0), ca.0.max(cb.0));
    let (r0, r1) = (ca.1.min(cb.1), ca.1.max(cb.1));
    // Cells whose centre (c + ½, r + ½) lies inside [c0, c1] × [r0, r1].
    let (first_c, last_c) = ((c0 - 0.5).ceil() as i64, (c1 - 0.5).floor() as i64);
    let (first_r, last_r) = ((r0 - 0.5).ceil() as i64, (r1 - 0.5).floor() as i64);
    if first_c <= last_c && first_r <= last_r {
        map.edit(|e| e.fill_rect(first_c, first_r, last_c, last_r, occupied));
    }
    map.cells() != before.as_slice()
}

/// Draws a wall of `width` world units through `points` (a polyline; pass
/// the first point again at the end for a closed polygon); returns whether
/// any cell changed.
pub fn paint_polyline(map: &mut OccupancyGrid, points: &[Point], width: f64) -> bool {
    let before = map.cells().to_vec();
    let r = (width / 2.0 / map.cell_size()).max(0.5);
    let cells: Vec<(f64, f64)> = points.iter().map(|&p| cell_coords(map, p)).collect();
    map.edit(|e| {
        if let [only] = cells.as_slice() {
            e.fill_disc(only.0, only.1, r, true);
        }
        for w in cells.windows(2) {
            disc_line(e, w[0], w[1], r, true);
        }
    });
    map.cells() != before.as_slice()
}

/// Frees every cell; returns whether any cell changed.
pub fn clear_map(map: &mut OccupancyGrid) -> bool {
    let had = map.cells().iter().any(|&c| c);
    map.edit(|e| e.fill_all(false));
    had
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid() -> OccupancyGrid {
        OccupancyGrid::new(10, 6, 1.0, Vector::zeros()).expect("map")
    }

    fn picture(m: &OccupancyGrid) -> Vec<String> {
        bug_core_rows(m)
    }

    fn bug_core_rows(m: &OccupancyGrid) -> Vec<String> {
        crate::document::map_rows(m)
    }

    #[test]
    fn rectangle_fills_the_cells_whose_centres_it_covers() {
        let mut m = grid();
        // World y = 6 is the top edge (row 0); y from 2 to 5 covers rows 1..=3.
        assert!(paint_rect(&mut m, Point::new(2.0, 5.0), Point::new(5.0, 2.0), true));
        assert_eq!(
            picture(&m),
            [
                "..........",
                "..###.....",
                "..###.....",
                "..###.....",
                "..........",
                "..........",
            ]
        );
        assert!(
            !paint_rect(&mut m, Point::new(2.0, 5.0), Point::new(5.0, 2.0), true),
            "no change"
        );
    }

    #[test]
    fn brush_paints_a_disc_and_the_eraser_removes_it() {
        let mut m = grid();
        assert!(paint_stroke(
            &mut m,
            Point::new(5.0, 3.0),
            Point::new(5.0, 3.0),
            1.0,
            true
        ));
        assert_eq!(
            picture(&m),
            [
                "..........",
                "..........",
                "....##....",
                "....##....",
                "..........",
                "..........",
            ]
        );
        assert!(paint_stroke(
            &mut m,
            Point::new(5.0, 3.0),
            Point::new(5.0, 3.0),
            1.5,
            false
        ));
        assert!(m.cells().iter().all(|&c| !c));
    }

    #[test]
    fn polyline_draws_a_wall_and_clear_frees_all() {
        let mut m = grid();
        assert!(paint_polyline(
            &mut m,
            &[Point::new(1.5, 3.5), Point::new(8.5, 3.5)],
            1.0
        ));
        assert_eq!(picture(&m)[2], ".########.");
        assert!(clear_map(&mut m));
        assert!(!clear_map(&mut m));
    }
}
