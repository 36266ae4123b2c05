//! Run → Size car and antennae with the mouse: the guided clicks of the
//! patent ([0093]–[0107]) around the car standing at the start, a live
//! preview, and the numbers written into the parameters.
//!
//! Entry points: [`SizingWindow`] (its `show` hands back the parameters the
//! clicks give when the user writes them), [`SizingWindow::paint_preview`].
//! The formulas are in `sizing.rs`; this file only collects clicks and draws.

use bug_core::antenna::AntennaShape;
use bug_core::prelude::*;
use egui::{Color32, Shape, Stroke};

use crate::sizing::{SizingClicks, SizingKind, to_car_frame};
use crate::view::ViewTransform;

/// The sizing window's state.
#[derive(Debug, Clone)]
pub struct SizingWindow {
    /// Whether it is shown.
    open: bool,
    /// Which algorithm is being sized.
    kind: SizingKind,
    /// The clicks so far (car frame).
    clicks: SizingClicks,
}

impl Default for SizingWindow {
    fn default() -> Self {
        Self {
            open: false,
            kind: SizingKind::Polyline,
            clicks: SizingClicks::default(),
        }
    }
}

impl SizingWindow {
    /// Opens the window for `kind`, with no clicks yet.
    pub fn begin(&mut self, kind: SizingKind) {
        self.open = true;
        self.kind = kind;
        self.clicks = SizingClicks::default();
    }

    /// Closes the window.
    pub fn close(&mut self) {
        self.open = false;
    }

    /// Whether it is shown.
    pub fn is_open(&self) -> bool {
        self.open
    }

    /// Which algorithm is being sized.
    pub fn kind(&self) -> SizingKind {
        self.kind
    }

    /// The clicks so far (car frame).
    pub fn clicks(&self) -> &[Point] {
        &self.clicks.clicks
    }

    /// Whether clicks on the display go to the sizing.
    pub fn capturing(&self) -> bool {
        self.open && self.clicks.next_step(self.kind).is_some()
    }

    /// Records a click (car frame).
    pub fn click(&mut self, p: Point) {
        self.clicks.push(self.kind, p);
    }

    /// The parameters the clicks (plus `hover`, for the live preview) give.
    pub fn candidate(&self, params: &Params, hover: Option<Point>) -> Params {
        let mut c = self.clicks.clone();
        if let Some(h) = hover {
            c.push(self.kind, h);
        }
        c.apply(self.kind, params)
    }
}

/// The outlines the preview draws for `params`, in the car frame.
pub fn preview_outlines(kind: SizingKind, p: &Params) -> Vec<Vec<Point>> {
    let (hl, hw) = (p.car_length / 2.0, p.car_width / 2.0);
    let body = vec![
        Point::new(hl, hw),
        Point::new(-hl, hw),
        Point::new(-hl, -hw),
        Point::new(hl, -hw),
    ];
    let shapes = match kind {
        SizingKind::Polyline => vec![
            AntennaShape::FrontHalfDisc {
                radius: p.small_arc_radius,
            },
            AntennaShape::FrontHalfDisc {
                radius: p.large_arc_radius,
            },
            AntennaShape::front_rectangle(p.rect_length, p.rect_width),
        ],
        SizingKind::Arc => vec![
            AntennaShape::front_rectangle(p.rect_antenna_reach(), p.small_rect_width),
            AntennaShape::front_rectangle(p.rect_antenna_reach(), p.large_rect_width),
        ],
    };
    let mut out = vec![body];
    out.extend(shapes.iter().map(AntennaShape::outline_local));
    out
}

impl SizingWindow {
    /// Draws the candidate car and antennae at the `start` pose; `hover` is
    /// the world point under the pointer, which previews the next click.
    pub fn paint_preview(
        &self,
        start: &Pose,
        params: &Params,
        hover: Option<Point>,
        painter: &egui::Painter,
        t: &ViewTransform,
    ) {
        let candidate = self.candidate(params, self.hover_in_car_frame(start, hover));
        let colors = [
            Color32::WHITE,
            Color32::from_rgb(0, 220, 255),
            Color32::from_rgb(255, 220, 0),
            Color32::from_rgb(255, 120, 255),
        ];
        for (i, outline) in preview_outlines(self.kind, &candidate).iter().enumerate() {
            let pts: Vec<egui::Pos2> = outline.iter().map(|&p| t.to_screen(start.to_world(p))).collect();
            let color = colors[i.min(colors.len() - 1)];
            painter.add(Shape::closed_line(pts, Stroke::new(2.0, color)));
        }
        for c in &self.clicks.clicks {
            painter.circle_filled(t.to_screen(start.to_world(*c)), 4.0, Color32::from_rgb(255, 60, 60));
        }
        painter.circle_stroke(t.to_screen(start.position()), 4.0, Stroke::new(2.0, Color32::WHITE));
    }

    /// The pointer in the car frame of `start`, while clicks are wanted.
    fn hover_in_car_frame(&self, start: &Pose, hover: Option<Point>) -> Option<Point> {
        if self.capturing() {
            hover.map(|h| to_car_frame(start, h))
        } else {
            None
        }
    }

    /// Shows the window when open, around the car at `start` with the
    /// parameters in force and the pointer at world point `hover`; returns
    /// the parameters the clicks give when the user writes them in (not
    /// validated: the app refuses sizes that cannot run).
    pub fn show(&mut self, ctx: &egui::Context, start: &Pose, params: &Params, hover: Option<Point>) -> Option<Params> {
        if !self.open {
            return None;
        }
        let mut open = true;
        let mut write = false;
        let hover = self.hover_in_car_frame(start, hover);
        egui::Window::new("Size car and antennae")
            .open(&mut open)
            .default_width(380.0)
            .default_pos([820.0, 380.0])
            .show(ctx, |ui| {
                ui.horizontal(|ui| {
                    for kind in [SizingKind::Polyline, SizingKind::Arc] {
                        if ui.selectable_label(self.kind == kind, kind.label()).clicked() && self.kind != kind {
                            self.begin(kind);
                        }
                    }
                });
                ui.label("Clicks are taken relative to the car's reference point (the body centre) at the start S, x ahead, y to the left.");
                ui.separator();
                for (i, step) in self.kind.steps().iter().enumerate() {
                    let done = self.clicks.clicks.get(i);
                    let text = match done {
                        Some(p) => format!("done: {} — ({:.1}, {:.1})", step.instruction(), p.x, p.y),
                        None if i == self.clicks.clicks.len() => format!("next: {}", step.instruction()),
                        None => format!("later: {}", step.instruction()),
                    };
                    ui.label(text);
                }
                ui.separator();
                let mut preview = self.clicks.clone();
                if let Some(h) = hover {
                    preview.push(self.kind, h);
                }
                egui::Grid::new("sizing_values").num_columns(2).show(ui, |ui| {
                    for (name, value) in preview.values(self.kind) {
                        ui.label(name);
                        ui.label(format!("{value:.1}"));
                        ui.end_row();
                    }
                });
                ui.horizontal(|ui| {
                    if ui.button("Undo click").clicked() {
                        self.clicks.undo();
                    }
                    if ui.button("Start over").clicked() {
                        self.clicks = SizingClicks::default();
                    }
                    write = ui
                        .add_enabled(!self.clicks.clicks.is_empty(), egui::Button::new("Write into parameters"))
                        .clicked();
                });
            });
        if !open {
            self.open = false;
        }
        write.then(|| self.clicks.apply(self.kind, params))
    }
}
