//! The animated display: the map, the car, its antennae, the tentacle about
//! to be driven, sensor rays, the trail and the markers — and the mouse on
//! it (drawing, placing start and goal, marks, panning, rotating, sizing).
//!
//! Entry points: [`display`], [`Scene`] (what it shows), [`ViewSettings`]
//! (persisted zoom, pan, rotation and show/hide switches), [`ViewTransform`]
//! (world ↔ screen), [`ViewCache`] (the display's own state: textures, the
//! drag and the wall being drawn). The mouse handling (`input.rs`) turns
//! the pointer into actions; the painting is in `paint.rs`.
//! Everything is kept in world coordinates (X right, Y up, map units) and
//! mapped to the screen only when painted, like egui's painting demo; the
//! mapping adds a rotation, which `emath::RectTransform` cannot express, so
//! [`ViewTransform`] composes the fit, zoom, pan and rotation itself.

mod compare;
mod input;
mod paint;

use bug_core::prelude::*;
use egui::{Color32, Pos2, Rect, Sense, pos2};
use serde::{Deserialize, Serialize};

use crate::action::{Action, Actions};
use crate::app::Settings;
use crate::compare::Comparison;
use crate::document::Document;
use crate::sizing_window::SizingWindow;

pub use input::heading_deg;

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
    /// Brush or eraser stroke: the last painted point, and whether a
    /// segment of this stroke was sent already (later ones join its undo step).
    Paint {
        /// The last painted point.
        last: Point,
        /// Whether the stroke has begun its undo step.
        continues: bool,
    },
    /// Rectangle from this corner.
    Rect(Point),
    /// Start placed here, heading follows the pointer.
    Start(Point),
}

/// Per-frame display state that is not persisted.
pub struct ViewCache {
    /// The map texture and the document version it shows.
    texture: Option<(u64, egui::TextureHandle)>,
    /// The car standing at the start, and the document version it is of.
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

/// What the display shows: the document, the settings and the run, read only.
#[derive(Debug, Clone, Copy)]
pub struct Scene<'a> {
    /// The scenario.
    pub doc: &'a Document,
    /// Its version (the caches follow it).
    pub doc_version: u64,
    /// Tool, sizes and view.
    pub settings: &'a Settings,
    /// The run, once started.
    pub sim: Option<&'a Simulation>,
    /// The cycle of the run the timeline shows instead, while scrubbing.
    pub replay: Option<&'a Frame>,
    /// The open comparison, which the display shows instead of the run.
    pub compare: Option<&'a Comparison>,
    /// The mouse sizing (its clicks come from the display).
    pub sizing: &'a SizingWindow,
}

/// Shows the display in the remaining space of `ui`; what the mouse asks
/// for is pushed to `out`. The zoom, pan and rotation the mouse makes are
/// worked on a copy of the view settings and sent as one action.
pub fn display(ui: &mut egui::Ui, cache: &mut ViewCache, scene: &Scene<'_>, out: &mut Actions) {
    let rect = ui.available_rect_before_wrap();
    let response = ui
        .allocate_rect(rect, Sense::click_and_drag())
        .on_hover_text_at_pointer(scene.settings.tool.hint());
    let painter = ui.painter_at(rect);
    painter.rect_filled(rect, 0.0, Color32::from_gray(90));
    cache.display_rect = rect;

    let map = &scene.doc.map;
    let mut view = scene.settings.view.clone();
    input::handle_zoom(&mut view, map, ui, &response, rect);
    let t = ViewTransform::new(rect, map, &view);
    cache.transform = Some(t);
    cache.hover = response.hover_pos().map(|p| t.to_world(p));

    paint::paint_scene(ui.ctx(), &painter, &t, cache, scene);
    input::handle_pointer(ui, &response, &t, cache, scene, &mut view, out);
    paint::paint_tool_preview(&painter, &t, cache, scene);
    if view != scene.settings.view {
        out.push(Action::SetView(view));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use egui::vec2;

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
