//! Painting the display: the map texture, the drawing block's frame (or
//! the car standing at the start), the marks, the sizing preview and what
//! the tool in use is about to do.

use bug_core::collision::body_polygon;
use bug_core::prelude::*;
use egui::{Color32, Pos2, Shape, Stroke, pos2, vec2};

use super::{Drag, Scene, ViewCache, ViewTransform, heading_deg};
use crate::document::Document;
use crate::markers::{self, Symbol};
use crate::tools::Tool;

/// Paints the map, the frame to draw, the marks and the sizing preview.
pub(super) fn paint_scene(
    ctx: &egui::Context,
    painter: &egui::Painter,
    t: &ViewTransform,
    cache: &mut ViewCache,
    scene: &Scene<'_>,
) {
    let tex = map_texture(cache, scene, ctx);
    paint_map(&tex, &scene.doc.map, painter, t);
    let comparing = scene.compare.filter(|c| c.sims().next().is_some());
    if let Some(c) = comparing {
        super::compare::paint_comparison(painter, t, c, scene.settings.view.show_trail);
    } else {
        match &current_frame(cache, scene) {
            Some(f) => paint_frame(scene, painter, t, f),
            None => paint_start_goal(scene.doc, painter, t),
        }
    }
    if scene.settings.view.show_marks {
        for m in &scene.doc.marks {
            let at = t.to_screen(Point::new(m.x, m.y));
            markers::paint_symbol(painter, Symbol::Mark, at, 12.0);
            painter.text(
                at + vec2(9.0, 0.0),
                egui::Align2::LEFT_CENTER,
                &m.label,
                egui::FontId::proportional(14.0),
                markers::MARK,
            );
        }
    }
    if scene.sizing.is_open() {
        let start = scene.doc.start.pose();
        scene
            .sizing
            .paint_preview(&start, &scene.doc.params, cache.hover, painter, t);
    }
}

/// The map as a texture, rebuilt when the document version changes.
fn map_texture(cache: &mut ViewCache, scene: &Scene<'_>, ctx: &egui::Context) -> egui::TextureHandle {
    if let Some((v, t)) = &cache.texture
        && *v == scene.doc_version
    {
        return t.clone();
    }
    let map = &scene.doc.map;
    let size = [map.width() as usize, map.height() as usize];
    let grey: Vec<u8> = map.cells().iter().map(|&o| if o { 0 } else { 255 }).collect();
    let image = egui::ColorImage::from_gray(size, &grey);
    let tex = match cache.texture.take() {
        Some((_, mut t)) if t.size() == size => {
            t.set(image, egui::TextureOptions::NEAREST);
            t
        }
        _ => ctx.load_texture("map", image, egui::TextureOptions::NEAREST),
    };
    cache.texture = Some((scene.doc_version, tex.clone()));
    tex
}

/// The frame to draw: the run's, or the car standing at the start.
fn current_frame(cache: &mut ViewCache, scene: &Scene<'_>) -> Option<Frame> {
    if let Some(f) = scene.replay {
        return Some(f.clone());
    }
    if let Some(sim) = scene.sim {
        return Some(sim.frame());
    }
    if let Some((v, f)) = &cache.preview
        && *v == scene.doc_version
    {
        return f.clone();
    }
    let f = Simulation::new(scene.doc.scenario()).ok().map(|s| s.frame());
    cache.preview = Some((scene.doc_version, f.clone()));
    f
}

fn paint_map(tex: &egui::TextureHandle, map: &OccupancyGrid, painter: &egui::Painter, t: &ViewTransform) {
    let o = map.origin();
    let (w, h) = (map.world_width(), map.world_height());
    // Corners: top-left, top-right, bottom-right, bottom-left (uv 0,0 at top-left).
    let corners = [
        Point::new(o.x, o.y + h),
        Point::new(o.x + w, o.y + h),
        Point::new(o.x + w, o.y),
        Point::new(o.x, o.y),
    ];
    let uvs = [pos2(0.0, 0.0), pos2(1.0, 0.0), pos2(1.0, 1.0), pos2(0.0, 1.0)];
    let mut mesh = egui::Mesh::with_texture(tex.id());
    for (c, uv) in corners.iter().zip(uvs) {
        mesh.vertices.push(egui::epaint::Vertex {
            pos: t.to_screen(*c),
            uv,
            color: Color32::WHITE,
        });
    }
    mesh.indices.extend_from_slice(&[0, 1, 2, 0, 2, 3]);
    painter.add(Shape::mesh(mesh));
    let outline: Vec<Pos2> = corners.iter().map(|c| t.to_screen(*c)).collect();
    painter.add(Shape::closed_line(outline, Stroke::new(1.0, Color32::from_gray(40))));
}

/// Screen distance (points) below which a trail point is left out: a long
/// run's trail is drawn with about one vertex per pixel it covers, not one
/// per cycle.
const TRAIL_SPACING: f32 = 0.75;

/// `pts` on screen, leaving out points closer than [`TRAIL_SPACING`] to the
/// last one kept (the last point is always kept).
pub(super) fn decimated(t: &ViewTransform, pts: &[Point]) -> Vec<Pos2> {
    let mut out: Vec<Pos2> = Vec::new();
    for (i, p) in pts.iter().enumerate() {
        let s = t.to_screen(*p);
        let last = i + 1 == pts.len();
        if last || out.last().is_none_or(|q| q.distance(s) >= TRAIL_SPACING) {
            out.push(s);
        }
    }
    out
}

fn screen(t: &ViewTransform, pts: &[Point]) -> Vec<Pos2> {
    pts.iter().map(|p| t.to_screen(*p)).collect()
}

/// Paints one frame of the drawing block.
pub fn paint_frame(scene: &Scene<'_>, painter: &egui::Painter, t: &ViewTransform, f: &Frame) {
    let v = &scene.settings.view;
    if v.show_trail && f.trail.len() >= 2 {
        painter.add(Shape::line(decimated(t, &f.trail), Stroke::new(2.0, markers::TRAIL)));
    }
    if v.show_rays {
        let from = t.to_screen(f.pose.position());
        for p in &f.scan_points {
            let to = t.to_screen(*p);
            painter.line_segment([from, to], Stroke::new(1.0, markers::RAY));
            painter.circle_filled(to, 1.8, markers::SCAN_POINT);
        }
    }
    if v.show_antennae && !scene.sizing.is_open() {
        for a in &f.antennae {
            let color = if a.hit { markers::ANTENNA_HIT } else { markers::ANTENNA };
            painter.add(Shape::closed_line(screen(t, &a.polygon), Stroke::new(1.5, color)));
        }
    }
    if v.show_tentacle
        && let Some(tentacle) = &f.tentacle
        && tentacle.len() >= 2
    {
        painter.add(Shape::line(screen(t, tentacle), Stroke::new(2.5, markers::TENTACLE)));
    }
    paint_body(painter, t, &f.body, f.pose);
    // Every symbol is drawn; a letter only where no earlier letter sits close
    // by, so hit and leave points a few cells apart (or a hit at S) do not
    // print their letters over each other.
    let mut lettered: Vec<Pos2> = Vec::new();
    let symbols = [(Symbol::Start, f.start.position()), (Symbol::Goal, f.goal)]
        .into_iter()
        .chain(f.hits.iter().map(|h| (Symbol::Hit, *h)))
        .chain(f.leaves.iter().map(|l| (Symbol::Leave, *l)));
    for (symbol, p) in symbols {
        let at = t.to_screen(p);
        let letter = !lettered.iter().any(|q| q.distance(at) < MARKER_LETTER_SPACING);
        if letter {
            lettered.push(at);
        }
        markers::paint_symbol_lettered(painter, symbol, at, 12.0, letter);
    }
    if let Some(c) = f.collision {
        paint_symbol_at(painter, t, Symbol::Collision, c);
    }
}

/// Screen distance below which a second marker's letter is left out.
const MARKER_LETTER_SPACING: f32 = 16.0;

fn paint_symbol_at(painter: &egui::Painter, t: &ViewTransform, s: Symbol, p: Point) {
    markers::paint_symbol(painter, s, t.to_screen(p), 12.0);
}

fn paint_body(painter: &egui::Painter, t: &ViewTransform, body: &[Point; 4], pose: Pose) {
    let pts = screen(t, body);
    painter.add(Shape::convex_polygon(
        pts,
        markers::BODY.gamma_multiply(0.85),
        Stroke::new(1.5, Color32::WHITE),
    ));
    let nose = pose.position() + pose.forward() * 12.0;
    painter.arrow(
        t.to_screen(pose.position()),
        t.to_screen(nose) - t.to_screen(pose.position()),
        Stroke::new(2.0, Color32::WHITE),
    );
}

/// Start and goal when the scenario does not validate (no frame to draw).
fn paint_start_goal(doc: &Document, painter: &egui::Painter, t: &ViewTransform) {
    let pose = doc.start.pose();
    if pose.is_finite() {
        let body = body_polygon(&pose, &doc.params.body());
        paint_body(painter, t, &body, pose);
        paint_symbol_at(painter, t, Symbol::Start, pose.position());
    }
    paint_symbol_at(painter, t, Symbol::Goal, doc.goal);
}

/// What the tool in use is about to do: the rectangle or heading being
/// dragged, the brush outline, the wall being drawn.
pub(super) fn paint_tool_preview(painter: &egui::Painter, t: &ViewTransform, cache: &ViewCache, scene: &Scene<'_>) {
    let hover = cache.hover;
    let settings = scene.settings;
    let outline = Stroke::new(1.5, Color32::from_rgb(255, 140, 0));
    match (cache.drag, hover) {
        (Drag::Rect(a), Some(b)) => {
            let pts = [a, Point::new(b.x, a.y), b, Point::new(a.x, b.y)];
            painter.add(Shape::closed_line(screen(t, &pts), outline));
        }
        (Drag::Start(a), Some(b)) => {
            painter.arrow(
                t.to_screen(a),
                t.to_screen(b) - t.to_screen(a),
                Stroke::new(2.5, markers::START),
            );
            if let Some(h) = heading_deg(a, b) {
                painter.text(
                    t.to_screen(b) + vec2(8.0, -8.0),
                    egui::Align2::LEFT_BOTTOM,
                    format!("{h:.0}°"),
                    egui::FontId::proportional(14.0),
                    markers::START,
                );
            }
        }
        _ => {}
    }
    if matches!(settings.tool, Tool::Brush | Tool::Eraser)
        && let Some(h) = hover
        && !scene.sizing.capturing()
    {
        let r = (settings.brush_radius * t.scale()) as f32;
        painter.circle_stroke(t.to_screen(h), r, outline);
    }
    let poly = &cache.polyline;
    if !poly.is_empty() {
        let mut pts = screen(t, poly);
        if let Some(h) = hover {
            pts.push(t.to_screen(h));
        }
        let w = ((settings.wall_width * t.scale()) as f32).max(1.0);
        painter.add(Shape::line(
            pts,
            Stroke::new(w, Color32::from_rgba_unmultiplied(255, 140, 0, 160)),
        ));
    }
}
