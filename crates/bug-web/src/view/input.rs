//! The mouse on the display: wheel and pinch zoom, panning and rotating
//! (on the view settings' copy the display sends back), and the tools —
//! drawing, placing start, goal and marks, sizing clicks — as actions.
//! The display's own state (the drag, the wall being drawn) changes here.

use bug_core::prelude::*;
use egui::{PointerButton, Rect, pos2};

use super::{Drag, Scene, ViewCache, ViewSettings, ViewTransform};
use crate::action::{Action, Actions, MapEdit};
use crate::document::StartPose;
use crate::tools::Tool;

fn round_tenth(v: f64) -> f64 {
    (v * 10.0).round() / 10.0
}

fn rounded(p: Point) -> Point {
    Point::new(round_tenth(p.x), round_tenth(p.y))
}

/// Heading in whole degrees from `a` toward `b`, if they are apart.
pub fn heading_deg(a: Point, b: Point) -> Option<f64> {
    let (dx, dy) = (b.x - a.x, b.y - a.y);
    (dx * dx + dy * dy > 1.0).then(|| dy.atan2(dx).to_degrees().round())
}

/// Wheel and pinch zoom about the pointer.
pub(super) fn handle_zoom(
    view: &mut ViewSettings,
    map: &OccupancyGrid,
    ui: &egui::Ui,
    response: &egui::Response,
    rect: Rect,
) {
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
    let before = ViewTransform::new(rect, map, view);
    view.zoom_by(factor);
    if let Some(h) = hover {
        let after = ViewTransform::new(rect, map, view);
        let (a, b) = (before.to_world(h), after.to_world(h));
        view.pan[0] += a.x - b.x;
        view.pan[1] += a.y - b.y;
    }
}

fn pan_by_screen(view: &mut ViewSettings, t: &ViewTransform, delta: egui::Vec2) {
    let a = t.to_world(pos2(0.0, 0.0));
    let b = t.to_world(pos2(delta.x, delta.y));
    view.pan[0] -= b.x - a.x;
    view.pan[1] -= b.y - a.y;
}

/// What the primary button did this frame, and where (world).
struct Press {
    started: bool,
    dragged: bool,
    stopped: bool,
    clicked: bool,
    /// Where the press began.
    origin: Option<Point>,
    /// Where the pointer is while it interacts.
    pointer: Option<Point>,
}

/// Panning, rotating and the tools, for one frame of pointer input.
pub(super) fn handle_pointer(
    ui: &egui::Ui,
    response: &egui::Response,
    t: &ViewTransform,
    cache: &mut ViewCache,
    scene: &Scene<'_>,
    view: &mut ViewSettings,
    out: &mut Actions,
) {
    // Middle or right drag always pans.
    if response.dragged_by(PointerButton::Middle) || response.dragged_by(PointerButton::Secondary) {
        pan_by_screen(view, t, response.drag_delta());
    }
    let press = Press {
        started: response.drag_started_by(PointerButton::Primary),
        dragged: response.dragged_by(PointerButton::Primary),
        stopped: response.drag_stopped_by(PointerButton::Primary),
        clicked: response.clicked(),
        origin: ui.input(|i| i.pointer.press_origin()).map(|p| t.to_world(p)),
        pointer: response.interact_pointer_pos().map(|p| t.to_world(p)),
    };
    if scene.sizing.capturing() {
        if press.clicked
            && let Some(p) = press.pointer
        {
            let start = scene.doc.start.pose();
            out.push(Action::SizingClick(crate::sizing::to_car_frame(&start, p)));
        }
        return;
    }
    let settings = scene.settings;
    match settings.tool {
        Tool::Pan if press.dragged => pan_by_screen(view, t, response.drag_delta()),
        Tool::Rotate if press.dragged => view.rotate_by(f64::from(response.drag_delta().x) * 0.5),
        Tool::Brush | Tool::Eraser => {
            brush_input(cache, &press, settings.tool == Tool::Brush, settings.brush_radius, out)
        }
        Tool::Rectangle => {
            if press.started
                && let Some(p) = press.origin
            {
                cache.drag = Drag::Rect(p);
            }
            if press.stopped {
                if let (Drag::Rect(a), Some(b)) = (cache.drag, press.pointer) {
                    out.push(Action::EditMap(MapEdit::Rect(a, b)));
                }
                cache.drag = Drag::None;
            }
        }
        Tool::Polyline => polyline_input(ui, response, t, cache, press.pointer, settings.wall_width, out),
        Tool::Start => start_input(cache, &press, scene.doc.start.theta_deg, out),
        Tool::Goal => {
            if press.clicked
                && let Some(p) = press.pointer
            {
                out.push(Action::PlaceGoal(rounded(p)));
            }
        }
        Tool::Mark => {
            if press.clicked
                && let Some(p) = press.pointer
            {
                out.push(Action::AskMark(rounded(p)));
            }
        }
        Tool::Pan | Tool::Rotate => {}
    }
}

/// Brush and eraser: a drag paints segments from the last point to the
/// pointer (one undo step per stroke); a click paints a dot.
fn brush_input(cache: &mut ViewCache, press: &Press, occupied: bool, radius: f64, out: &mut Actions) {
    if press.started
        && let Some(p) = press.origin
    {
        cache.drag = Drag::Paint {
            last: p,
            continues: false,
        };
    }
    if let (Drag::Paint { last, continues }, Some(p)) = (cache.drag, press.pointer)
        && (press.dragged || press.stopped)
    {
        out.push(Action::EditMap(MapEdit::Stroke {
            from: last,
            to: p,
            radius,
            occupied,
            continues,
        }));
        cache.drag = Drag::Paint {
            last: p,
            continues: true,
        };
    }
    if press.stopped {
        cache.drag = Drag::None;
    }
    if press.clicked
        && let Some(p) = press.pointer
    {
        out.push(Action::EditMap(MapEdit::Stroke {
            from: p,
            to: p,
            radius,
            occupied,
            continues: false,
        }));
    }
}

/// Place start: a click keeps the heading, a drag sets it toward the pointer.
fn start_input(cache: &mut ViewCache, press: &Press, theta_deg: f64, out: &mut Actions) {
    if press.started
        && let Some(p) = press.origin
    {
        cache.drag = Drag::Start(rounded(p));
    }
    if press.stopped {
        if let (Drag::Start(a), Some(b)) = (cache.drag, press.pointer) {
            out.push(Action::PlaceStart(StartPose {
                x: a.x,
                y: a.y,
                theta_deg: heading_deg(a, b).unwrap_or(theta_deg),
            }));
        }
        cache.drag = Drag::None;
    }
    if press.clicked
        && let Some(p) = press.pointer
    {
        let p = rounded(p);
        out.push(Action::PlaceStart(StartPose {
            x: p.x,
            y: p.y,
            theta_deg,
        }));
    }
}

/// Polygon/line: clicks add corners; a click on the first corner closes
/// the polygon; a double click or Enter ends the wall; Esc drops it.
fn polyline_input(
    ui: &egui::Ui,
    response: &egui::Response,
    t: &ViewTransform,
    cache: &mut ViewCache,
    pointer: Option<Point>,
    width: f64,
    out: &mut Actions,
) {
    let (enter, escape) = ui.input(|i| (i.key_pressed(egui::Key::Enter), i.key_pressed(egui::Key::Escape)));
    if escape {
        cache.polyline.clear();
        return;
    }
    if response.clicked()
        && let Some(p) = pointer
    {
        let pts = &cache.polyline;
        let closes = pts.len() >= 3
            && pts
                .first()
                .is_some_and(|&f| (t.to_screen(f) - t.to_screen(p)).length() < 8.0);
        if closes {
            let first = pts[0];
            cache.polyline.push(first);
            finish_polyline(cache, width, out);
            return;
        }
        if pts.last() != Some(&p) {
            cache.polyline.push(p);
        }
    }
    if response.double_clicked() || enter {
        finish_polyline(cache, width, out);
    }
}

/// Sends the wall being built to the map (undoable) and starts afresh.
fn finish_polyline(cache: &mut ViewCache, width: f64, out: &mut Actions) {
    let points = core::mem::take(&mut cache.polyline);
    if points.len() >= 2 {
        out.push(Action::EditMap(MapEdit::Wall { points, width }));
    }
}
