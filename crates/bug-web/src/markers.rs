//! The symbols of the display and the legend: trail, start S, goal T, hit
//! H, leave L, collision, marks — drawn by the same functions in both, so
//! the legend always matches the picture.
//!
//! Entry points: [`Symbol`], [`paint_symbol`], and the colours.

use egui::{Color32, Painter, Pos2, Stroke, Vec2, vec2};

/// Trail of the reference point.
pub const TRAIL: Color32 = Color32::from_rgb(30, 110, 230);
/// Start S.
pub const START: Color32 = Color32::from_rgb(20, 160, 60);
/// Goal T.
pub const GOAL: Color32 = Color32::from_rgb(220, 40, 40);
/// Hit points H.
pub const HIT: Color32 = Color32::from_rgb(235, 130, 0);
/// Leave points L.
pub const LEAVE: Color32 = Color32::from_rgb(150, 60, 200);
/// Collision.
pub const COLLISION: Color32 = Color32::from_rgb(200, 0, 0);
/// User marks.
pub const MARK: Color32 = Color32::from_rgb(0, 140, 140);
/// Car body.
pub const BODY: Color32 = Color32::from_rgb(40, 60, 140);
/// Antenna outlines with nothing inside.
pub const ANTENNA: Color32 = Color32::from_rgb(0, 150, 90);
/// Antenna outlines touching an obstacle.
pub const ANTENNA_HIT: Color32 = Color32::from_rgb(230, 30, 30);
/// The tentacle about to be driven.
pub const TENTACLE: Color32 = Color32::from_rgb(230, 0, 200);
/// Sensor rays.
pub const RAY: Color32 = Color32::from_rgba_premultiplied(200, 170, 0, 60);
/// Sensor hit points.
pub const SCAN_POINT: Color32 = Color32::from_rgb(240, 170, 0);

/// A legend entry and display symbol.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Symbol {
    /// Trail line.
    Trail,
    /// Start S.
    Start,
    /// Goal T.
    Goal,
    /// Hit point H.
    Hit,
    /// Leave point L.
    Leave,
    /// Collision point.
    Collision,
    /// Labelled mark.
    Mark,
}

impl Symbol {
    /// Legend order.
    pub const ALL: [Symbol; 7] = [
        Symbol::Trail,
        Symbol::Start,
        Symbol::Goal,
        Symbol::Hit,
        Symbol::Leave,
        Symbol::Collision,
        Symbol::Mark,
    ];

    /// Legend text.
    pub fn label(self) -> &'static str {
        match self {
            Symbol::Trail => "Trail",
            Symbol::Start => "Start S",
            Symbol::Goal => "Goal T",
            Symbol::Hit => "Hit point H",
            Symbol::Leave => "Leave point L",
            Symbol::Collision => "Collision",
            Symbol::Mark => "Mark",
        }
    }
}

fn letter(painter: &Painter, at: Pos2, text: &str, color: Color32, size: f32) {
    painter.text(
        at + vec2(size * 0.9, -size * 0.9),
        egui::Align2::LEFT_BOTTOM,
        text,
        egui::FontId::proportional((size * 2.2).max(11.0)),
        color,
    );
}

/// Paints `symbol` centred at `at`, `size` points across (half-size radius),
/// with its letter (S, T, H, L) where it has one.
pub fn paint_symbol(painter: &Painter, symbol: Symbol, at: Pos2, size: f32) {
    paint_symbol_lettered(painter, symbol, at, size, true);
}

/// [`paint_symbol`], with the letter only if `lettered`.
pub fn paint_symbol_lettered(painter: &Painter, symbol: Symbol, at: Pos2, size: f32, lettered: bool) {
    let label = |text: &str, color: Color32, r: f32| {
        if lettered {
            letter(painter, at, text, color, r);
        }
    };
    let r = size / 2.0;
    let white = Stroke::new(1.0, Color32::WHITE);
    match symbol {
        Symbol::Trail => {
            painter.line_segment(
                [at - vec2(r * 1.6, 0.0), at + vec2(r * 1.6, 0.0)],
                Stroke::new(2.5, TRAIL),
            );
        }
        Symbol::Start => {
            painter.circle(at, r, START, white);
            label("S", START, r);
        }
        Symbol::Goal => {
            painter.circle(at, r, GOAL, white);
            painter.circle_stroke(at, r * 1.7, Stroke::new(1.5, GOAL));
            label("T", GOAL, r);
        }
        Symbol::Hit => {
            hit_shape(painter, at, r, HIT);
            label("H", HIT, r);
        }
        Symbol::Leave => {
            leave_shape(painter, at, r, LEAVE);
            label("L", LEAVE, r);
        }
        Symbol::Collision => {
            let s = Stroke::new(3.0, COLLISION);
            painter.line_segment([at + vec2(-r, -r), at + vec2(r, r)], s);
            painter.line_segment([at + vec2(-r, r), at + vec2(r, -r)], s);
        }
        Symbol::Mark => {
            let pts = vec![
                at + vec2(0.0, -r * 1.3),
                at + vec2(r, 0.0),
                at + vec2(0.0, r * 1.3),
                at + vec2(-r, 0.0),
            ];
            painter.add(egui::Shape::convex_polygon(pts, MARK, white));
        }
    }
}

/// The hit point's triangle, filled with `fill`.
fn hit_shape(painter: &Painter, at: Pos2, r: f32, fill: Color32) {
    let pts = vec![
        at + vec2(0.0, -r * 1.2),
        at + vec2(r * 1.1, r * 0.8),
        at + vec2(-r * 1.1, r * 0.8),
    ];
    painter.add(egui::Shape::convex_polygon(pts, fill, Stroke::new(1.0, Color32::WHITE)));
}

/// The leave point's square, filled with `fill`.
fn leave_shape(painter: &Painter, at: Pos2, r: f32, fill: Color32) {
    let rect = egui::Rect::from_center_size(at, Vec2::splat(r * 1.8));
    painter.rect(
        rect,
        0.0,
        fill,
        Stroke::new(1.0, Color32::WHITE),
        egui::StrokeKind::Middle,
    );
}

/// A hit (triangle) or leave (square) point of one run of a comparison, in
/// that run's colour and without a letter; other symbols as usual.
pub fn paint_run_symbol(painter: &Painter, symbol: Symbol, at: Pos2, size: f32, fill: Color32) {
    match symbol {
        Symbol::Hit => hit_shape(painter, at, size / 2.0, fill),
        Symbol::Leave => leave_shape(painter, at, size / 2.0, fill),
        other => paint_symbol_lettered(painter, other, at, size, false),
    }
}
