//! Painting a comparison: every run's trail, car, hit and leave points in
//! the run's own colour over the map, S and T once.

use bug_core::collision::body_polygon;
use bug_core::prelude::*;
use egui::{Pos2, Shape, Stroke};

use super::ViewTransform;
use super::paint::decimated;
use crate::compare::Comparison;
use crate::compare_window::run_colour;
use crate::markers::{self, Symbol};

/// Paints every run of `c` (which has been started).
pub(super) fn paint_comparison(painter: &egui::Painter, t: &ViewTransform, c: &Comparison, show_trail: bool) {
    let mut first = None;
    for (i, sim) in c.sims().enumerate() {
        let colour = run_colour(i);
        if show_trail && sim.trail().len() >= 2 {
            painter.add(Shape::line(decimated(t, sim.trail()), Stroke::new(2.0, colour)));
        }
        let pose = sim.pose();
        let body = body_polygon(&pose, &sim.params().body());
        let pts: Vec<Pos2> = body.iter().map(|p| t.to_screen(*p)).collect();
        painter.add(Shape::convex_polygon(
            pts,
            colour.gamma_multiply(0.75),
            Stroke::new(1.5, egui::Color32::WHITE),
        ));
        for h in sim.hits() {
            markers::paint_run_symbol(painter, Symbol::Hit, t.to_screen(*h), 11.0, colour);
        }
        for l in sim.leaves() {
            markers::paint_run_symbol(painter, Symbol::Leave, t.to_screen(*l), 11.0, colour);
        }
        if sim.outcome() == Some(Outcome::Collision) {
            markers::paint_symbol(painter, Symbol::Collision, t.to_screen(pose.position()), 12.0);
        }
        first.get_or_insert(sim);
    }
    if let Some(sim) = first {
        let s = sim.scenario();
        markers::paint_symbol(painter, Symbol::Start, t.to_screen(s.start.position()), 12.0);
        markers::paint_symbol(painter, Symbol::Goal, t.to_screen(s.goal), 12.0);
    }
}
