//! The animated display: the map, the car, its antennae, the tentacle about
//! to be driven, sensor rays, the trail and the markers — and the mouse on
//! it (drawing, placing start and goal, marks, panning, rotating, sizing).
//!
//! Entry points: [`display`], [`ViewSettings`] (persisted zoom, pan,
//! rotation and show/hide switches), [`ViewTransform`] (world ↔ screen).
//! Everything is kept in world coordinates (X right, Y up, map units) and
//! mapped to the screen only when painted, like egui's painting demo; the
//! mapping adds a rotation, which `emath::RectTransform` cannot express, so
//! [`ViewTransform`] composes the fit, zoom, pan and rotation itself.

use bug_core::collision::body_polygon;
use bug_core::prelude::*;
use egui::{Color32, Pos2, Rect, Sense, Shape, Stroke, pos2, vec2};
use serde::{Deserialize, Serialize};

use crate::app::{BugApp, PendingMark};
use crate::document::StartPose;
use crate::markers::{self, Symbol};
use crate::tools::{self, Tool};

/// Zoom, pan, rotation and what the display shows (persisted).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct ViewSettings {
    /// Zoom relative to "fit the map" (1 = fit).
    pub zoom: f64,
    /// Offset of the view centre from the map centre, world units.
    pub pan: [f64; 2],
    /// View rotation, degrees counter-clockwise.
    pub rotation_deg: f64,
    /// Show the sensor rays and hit points.
    pub show_rays: bool,
    /// Show the antenna outlines.
    pub show_antennae: bool,
    /// Show the tentacle about to be driven.
    pub show_tentacle: bool,
    /// Show the trail.
    pub show_trail: bool,
    /// Show the marks.
    pub show_marks: bool,
}

impl Default for ViewSettings {
    fn default() -> Self {
        Self {
            zoom: 1.0,
            pan: [0.0, 0.0],
            rotation_deg: 0.0,
            show_rays: true,
            show_antennae: true,
            show_tentacle: true,
            show_trail: true,
            show_marks: true,
        }
    }
}

/// Smallest and largest zoom.
pub const ZOOM_RANGE: (f64, f64) = (0.1, 64.0);

impl ViewSettings {
    /// Fit the map to the display, unrotated.
    pub fn fit(&mut self) {
        self.zoom = 1.0;
        self.pan = [0.0, 0.0];
        self.rotation_deg = 0.0;
    }

    /// Multiplies the zoom by `factor` (clamped).
    pub fn zoom_by(&mut self, factor: f64) {
        self.zoom = (self.zoom * factor).clamp(ZOOM_RANGE.0, ZOOM_RANGE.1);
    }

    /// Rotates the view by `deg` degrees, wrapped to (−180, 180].
    pub fn rotate_by(&mut self, deg: f64) {
        let mut r = (self.rotation_deg + deg) % 360.0;
        if r > 180.0 {
            r -= 360.0;
        } else if r <= -180.0 {
            r += 360.0;
        }
        self.rotation_deg = r;
    }
}

/// World ↔ screen mapping of the display.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ViewTransform {
    center: Pos2,
    focus: Point,
    scale: f64,
    cos: f64,
    sin: f64,
}

impl ViewTransform {
    /// The mapping for a display `rect` showing `map` with `view` settings.
    pub fn new(rect: Rect, map: &OccupancyGrid, view: &ViewSettings) -> Self {
        let (w, h) = (map.world_width(), map.world_height());
        let fit = (f64::from(rect.width()) / w).min(f64::from(rect.height()) / h) * 0.96;
        let o = map.origin();
        let focus = Point::new(o.x + w / 2.0 + view.pan[0], o.y + h / 2.0 + view.pan[1]);
        let a = view.rotation_deg.to_radians();
        Self {
            center: rect.center(),
            focus,
            scale: (fit * view.zoom).max(1e-6),
            cos: a.cos(),
            sin: a.sin(),
        }
    }

    /// Screen points per world unit.
    pub fn scale(&self) -> f64 {
        self.scale
    }

    /// Screen position of a world point.
    pub fn to_screen(&self, p: Point) -> Pos2 {
        let (dx, dy) = (p.x - self.focus.x, p.y - self.focus.y);
        let (qx, qy) = (self.cos * dx - self.sin * dy, self.sin * dx + self.cos * dy);
        pos2(
            self.center.x + (qx * self.scale) as f32,
            self.center.y - (qy * self.scale) as f32,
        )
    }

    /// World point under a screen position.
    pub fn to_world(&self, s: Pos2) -> Point {
        let qx = f64::from(s.x - self.center.x) / self.scale;
        let qy = -f64::from(s.y - self.center.y) / self.scale;
        let (dx, dy) = (self.cos * qx + self.sin * qy, -self.sin * qx + self.cos * qy);
        Point::new(self.focus.x + dx, self.focus.y + dy)
    }
}

/// A drag in progress on the display.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Drag {
    /// None.
    #[default]
    None,
    /// Brush or eraser stroke; the last painted point.
    Paint(Point),
    /// Rectangle from this corner.
    Rect(Point),
    /// Start placed here, heading follows the pointer.
    Start(Point),
}

/// Per-frame display state that is not persisted.
pub struct ViewCache {
    texture: Option<(u64, egui::TextureHandle)>,
    preview: Option<(u64, Option<Frame>)>,
    /// The display's screen rectangle last frame (Export picture crops to it).
    pub display_rect: Rect,
    /// The drag in progress.
    pub drag: Drag,
    /// Vertices of the polygon/line being drawn.
    pub polyline: Vec<Point>,
    /// World point under the pointer.
    pub hover: Option<Point>,
    /// The mapping used last frame.
    pub transform: Option<ViewTransform>,
}

impl Default for ViewCache {
    fn default() -> Self {
        Self {
            texture: None,
            preview: None,
            display_rect: Rect::NOTHING,
            drag: Drag::None,
            polyline: Vec::new(),
            hover: None,
            transform: None,
        }
    }
}

impl core::fmt::Debug for ViewCache {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("ViewCache")
            .field("display_rect", &self.display_rect)
            .field("drag", &self.drag)
            .field("polyline", &self.polyline)
            .field("hover", &self.hover)
            .finish_non_exhaustive()
    }
}

fn round_tenth(v: f64) -> f64 {
    (v * 10.0).round() / 10.0
}

fn rounded(p: Point) -> Point {
    Point::new(round_tenth(p.x), round_tenth(p.y))
}

fn map_texture(app: &mut BugApp, ctx: &egui::Context) -> egui::TextureHandle {
    if let Some((v, t)) = &app.view_cache.texture
        && *v == app.doc_version
    {
        return t.clone();
    }
    let map = &app.doc.map;
    let size = [map.width() as usize, map.height() as usize];
    let grey: Vec<u8> = map.cells().iter().map(|&o| if o { 0 } else { 255 }).collect();
    let image = egui::ColorImage::from_gray(size, &grey);
    let tex = match app.view_cache.texture.take() {
        Some((_, mut t)) if t.size() == size => {
            t.set(image, egui::TextureOptions::NEAREST);
            t
        }
        _ => ctx.load_texture("map", image, egui::TextureOptions::NEAREST),
    };
    app.view_cache.texture = Some((app.doc_version, tex.clone()));
    tex
}

/// The frame to draw: the run's, or the car standing at the start.
fn current_frame(app: &mut BugApp) -> Option<Frame> {
    if let Some(sim) = app.runner.sim() {
        return Some(sim.frame());
    }
    if let Some((v, f)) = &app.view_cache.preview
        && *v == app.doc_version
    {
        return f.clone();
    }
    let f = Simulation::new(app.doc.scenario()).ok().map(|s| s.frame());
    app.view_cache.preview = Some((app.doc_version, f.clone()));
    f
}

/// Shows the display in the remaining space of `ui`.
pub fn display(app: &mut BugApp, ui: &mut egui::Ui) {
    let rect = ui.available_rect_before_wrap();
    let response = ui
        .allocate_rect(rect, Sense::click_and_drag())
        .on_hover_text_at_pointer(app.settings.tool.hint());
    let painter = ui.painter_at(rect);
    painter.rect_filled(rect, 0.0, Color32::from_gray(90));
    app.view_cache.display_rect = rect;

    handle_zoom(app, ui, &response, rect);
    let t = ViewTransform::new(rect, &app.doc.map, &app.settings.view);
    app.view_cache.transform = Some(t);
    app.view_cache.hover = response.hover_pos().map(|p| t.to_world(p));

    paint_map(app, ui.ctx(), &painter, &t);
    let frame = current_frame(app);
    match &frame {
        Some(f) => paint_frame(app, &painter, &t, f),
        None => paint_start_goal(app, &painter, &t),
    }
    if app.settings.view.show_marks {
        for m in &app.doc.marks {
            let at = t.to_screen(Point::new(m.x, m.y));
            markers::paint_symbol(&painter, Symbol::Mark, at, 12.0);
            painter.text(
                at + vec2(9.0, 0.0),
                egui::Align2::LEFT_CENTER,
                &m.label,
                egui::FontId::proportional(14.0),
                markers::MARK,
            );
        }
    }
    if app.sizing.open {
        crate::sizing_window::paint_preview(app, &painter, &t);
    }
    handle_pointer(app, ui, &response, &t);
    paint_tool_preview(app, &painter, &t);
}

fn handle_zoom(app: &mut BugApp, ui: &egui::Ui, response: &egui::Response, rect: Rect) {
    if !response.hovered() {
        return;
    }
    let (scroll, zoom_delta, hover) = ui.input(|i| (i.smooth_scroll_delta.y, i.zoom_delta(), i.pointer.hover_pos()));
    let mut factor = f64::from(zoom_delta);
    if scroll.abs() > 0.0 {
        factor *= (f64::from(scroll) / 200.0).exp();
    }
    if (factor - 1.0).abs() < 1e-6 {
        return;
    }
    // Keep the world point under the pointer where it is.
    let before = ViewTransform::new(rect, &app.doc.map, &app.settings.view);
    app.settings.view.zoom_by(factor);
    if let Some(h) = hover {
        let after = ViewTransform::new(rect, &app.doc.map, &app.settings.view);
        let (a, b) = (before.to_world(h), after.to_world(h));
        app.settings.view.pan[0] += a.x - b.x;
        app.settings.view.pan[1] += a.y - b.y;
    }
}

fn pan_by_screen(app: &mut BugApp, t: &ViewTransform, delta: egui::Vec2) {
    let a = t.to_world(pos2(0.0, 0.0));
    let b = t.to_world(pos2(delta.x, delta.y));
    app.settings.view.pan[0] -= b.x - a.x;
    app.settings.view.pan[1] -= b.y - a.y;
}

fn press_world(ui: &egui::Ui, t: &ViewTransform) -> Option<Point> {
    ui.input(|i| i.pointer.press_origin()).map(|p| t.to_world(p))
}

fn handle_pointer(app: &mut BugApp, ui: &egui::Ui, response: &egui::Response, t: &ViewTransform) {
    // Middle or right drag always pans.
    if response.dragged_by(egui::PointerButton::Middle) || response.dragged_by(egui::PointerButton::Secondary) {
        pan_by_screen(app, t, response.drag_delta());
    }
    let pointer = response.interact_pointer_pos().map(|p| t.to_world(p));
    if app.sizing.capturing() {
        if response.clicked()
            && let Some(p) = pointer
        {
            let start = app.doc.start.pose();
            app.sizing.click(crate::sizing::to_car_frame(&start, p));
        }
        return;
    }
    let tool = app.settings.tool;
    let primary_started = response.drag_started_by(egui::PointerButton::Primary);
    let primary_dragged = response.dragged_by(egui::PointerButton::Primary);
    let primary_stopped = response.drag_stopped_by(egui::PointerButton::Primary);
    match tool {
        Tool::Pan if primary_dragged => pan_by_screen(app, t, response.drag_delta()),
        Tool::Rotate if primary_dragged => app.settings.view.rotate_by(f64::from(response.drag_delta().x) * 0.5),
        Tool::Brush | Tool::Eraser => {
            let occupied = tool == Tool::Brush;
            let r = app.settings.brush_radius;
            if primary_started && let Some(p) = press_world(ui, t) {
                app.begin_edit();
                app.view_cache.drag = Drag::Paint(p);
            }
            if let (Drag::Paint(last), Some(p)) = (app.view_cache.drag, pointer)
                && (primary_dragged || primary_stopped)
            {
                if tools::paint_stroke(&mut app.doc.map, last, p, r, occupied) {
                    app.touch();
                }
                app.view_cache.drag = Drag::Paint(p);
            }
            if primary_stopped {
                app.view_cache.drag = Drag::None;
            }
            if response.clicked()
                && let Some(p) = pointer
            {
                app.begin_edit();
                if tools::paint_stroke(&mut app.doc.map, p, p, r, occupied) {
                    app.touch();
                }
            }
        }
        Tool::Rectangle => {
            if primary_started && let Some(p) = press_world(ui, t) {
                app.view_cache.drag = Drag::Rect(p);
            }
            if primary_stopped {
                if let (Drag::Rect(a), Some(b)) = (app.view_cache.drag, pointer) {
                    app.begin_edit();
                    if tools::paint_rect(&mut app.doc.map, a, b, true) {
                        app.touch();
                    }
                }
                app.view_cache.drag = Drag::None;
            }
        }
        Tool::Polyline => polyline_input(app, ui, response, t, pointer),
        Tool::Start => {
            if primary_started && let Some(p) = press_world(ui, t) {
                app.view_cache.drag = Drag::Start(rounded(p));
            }
            if primary_stopped {
                if let (Drag::Start(a), Some(b)) = (app.view_cache.drag, pointer) {
                    let heading = heading_deg(a, b).unwrap_or(app.doc.start.theta_deg);
                    let _ = app.place_start(StartPose {
                        x: a.x,
                        y: a.y,
                        theta_deg: heading,
                    });
                }
                app.view_cache.drag = Drag::None;
            }
            if response.clicked()
                && let Some(p) = pointer
            {
                let p = rounded(p);
                let theta_deg = app.doc.start.theta_deg;
                let _ = app.place_start(StartPose {
                    x: p.x,
                    y: p.y,
                    theta_deg,
                });
            }
        }
        Tool::Goal => {
            if response.clicked()
                && let Some(p) = pointer
            {
                let _ = app.place_goal(rounded(p));
            }
        }
        Tool::Mark => {
            if response.clicked()
                && let Some(p) = pointer
            {
                app.pending_mark = Some(PendingMark {
                    at: rounded(p),
                    label: String::new(),
                });
            }
        }
        Tool::Pan | Tool::Rotate => {}
    }
}

/// Heading in whole degrees from `a` toward `b`, if they are apart.
pub fn heading_deg(a: Point, b: Point) -> Option<f64> {
    let (dx, dy) = (b.x - a.x, b.y - a.y);
    (dx * dx + dy * dy > 1.0).then(|| dy.atan2(dx).to_degrees().round())
}

fn polyline_input(
    app: &mut BugApp,
    ui: &egui::Ui,
    response: &egui::Response,
    t: &ViewTransform,
    pointer: Option<Point>,
) {
    let (enter, escape) = ui.input(|i| (i.key_pressed(egui::Key::Enter), i.key_pressed(egui::Key::Escape)));
    if escape {
        app.view_cache.polyline.clear();
        return;
    }
    if response.clicked()
        && let Some(p) = pointer
    {
        let pts = &app.view_cache.polyline;
        let closes = pts.len() >= 3
            && pts
                .first()
                .is_some_and(|&f| (t.to_screen(f) - t.to_screen(p)).length() < 8.0);
        if closes {
            let first = pts[0];
            app.view_cache.polyline.push(first);
            finish_polyline(app);
            return;
        }
        if pts.last() != Some(&p) {
            app.view_cache.polyline.push(p);
        }
    }
    if response.double_clicked() || enter {
        finish_polyline(app);
    }
}

/// Draws the polygon/line being built into the map (undoable).
pub fn finish_polyline(app: &mut BugApp) {
    let pts = core::mem::take(&mut app.view_cache.polyline);
    if pts.len() >= 2 {
        app.begin_edit();
        if tools::paint_polyline(&mut app.doc.map, &pts, app.settings.wall_width) {
            app.touch();
        }
    }
}

fn paint_map(app: &mut BugApp, ctx: &egui::Context, painter: &egui::Painter, t: &ViewTransform) {
    let tex = map_texture(app, ctx);
    let map = &app.doc.map;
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

fn screen(t: &ViewTransform, pts: &[Point]) -> Vec<Pos2> {
    pts.iter().map(|p| t.to_screen(*p)).collect()
}

/// Paints one frame of the drawing block.
pub fn paint_frame(app: &BugApp, painter: &egui::Painter, t: &ViewTransform, f: &Frame) {
    let v = &app.settings.view;
    if v.show_trail && f.trail.len() >= 2 {
        painter.add(Shape::line(screen(t, &f.trail), Stroke::new(2.0, markers::TRAIL)));
    }
    if v.show_rays {
        let from = t.to_screen(f.pose.position());
        for p in &f.scan_points {
            let to = t.to_screen(*p);
            painter.line_segment([from, to], Stroke::new(1.0, markers::RAY));
            painter.circle_filled(to, 1.8, markers::SCAN_POINT);
        }
    }
    if v.show_antennae && !app.sizing.open {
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
fn paint_start_goal(app: &BugApp, painter: &egui::Painter, t: &ViewTransform) {
    let pose = app.doc.start.pose();
    if pose.is_finite() {
        let body = body_polygon(&pose, &app.doc.params.body());
        paint_body(painter, t, &body, pose);
        paint_symbol_at(painter, t, Symbol::Start, pose.position());
    }
    paint_symbol_at(painter, t, Symbol::Goal, app.doc.goal);
}

fn paint_tool_preview(app: &BugApp, painter: &egui::Painter, t: &ViewTransform) {
    let hover = app.view_cache.hover;
    let outline = Stroke::new(1.5, Color32::from_rgb(255, 140, 0));
    match (app.view_cache.drag, hover) {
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
    if matches!(app.settings.tool, Tool::Brush | Tool::Eraser)
        && let Some(h) = hover
        && !app.sizing.capturing()
    {
        let r = (app.settings.brush_radius * t.scale()) as f32;
        painter.circle_stroke(t.to_screen(h), r, outline);
    }
    let poly = &app.view_cache.polyline;
    if !poly.is_empty() {
        let mut pts = screen(t, poly);
        if let Some(h) = hover {
            pts.push(t.to_screen(h));
        }
        let w = ((app.settings.wall_width * t.scale()) as f32).max(1.0);
        painter.add(Shape::line(
            pts,
            Stroke::new(w, Color32::from_rgba_unmultiplied(255, 140, 0, 160)),
        ));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn transform_round_trips_with_rotation_and_zoom() {
        let map = OccupancyGrid::new(640, 400, 1.0, Vector::zeros()).expect("map");
        let mut v = ViewSettings::default();
        let rect = Rect::from_min_size(pos2(10.0, 20.0), vec2(800.0, 500.0));
        let t = ViewTransform::new(rect, &map, &v);
        // Unrotated: the map centre is the display centre, +Y is up.
        let c = t.to_screen(Point::new(320.0, 200.0));
        assert!((c - rect.center()).length() < 1e-3);
        assert!(t.to_screen(Point::new(320.0, 300.0)).y < c.y);
        v.rotate_by(90.0);
        v.zoom_by(2.0);
        v.pan = [15.0, -7.0];
        let t = ViewTransform::new(rect, &map, &v);
        let p = Point::new(123.0, 45.0);
        let back = t.to_world(t.to_screen(p));
        assert!((back - p).norm() < 1e-3, "{back:?}");
        // Rotated 90° counter-clockwise: +X now points up the screen.
        let a = t.to_screen(Point::new(100.0, 100.0));
        let b = t.to_screen(Point::new(110.0, 100.0));
        assert!(b.y < a.y && (b.x - a.x).abs() < 1e-3);
    }

    #[test]
    fn rotation_wraps_and_heading_rounds() {
        let mut v = ViewSettings::default();
        v.rotate_by(270.0);
        assert_eq!(v.rotation_deg, -90.0);
        assert_eq!(heading_deg(Point::new(0.0, 0.0), Point::new(0.0, 10.0)), Some(90.0));
        assert_eq!(heading_deg(Point::new(0.0, 0.0), Point::new(-10.0, 0.0)), Some(180.0));
        assert_eq!(heading_deg(Point::new(0.0, 0.0), Point::new(0.2, 0.0)), None);
    }
}
