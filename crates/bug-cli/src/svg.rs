//! The picture of one moment of a run as SVG text: map, trail, markers S T
//! H L, collision, the car and its antennae, the tentacle being driven, and
//! a legend. Plain code on plain data ([`Frame`]): no files, no rasteriser,
//! so the web GUI can reuse it.
//!
//! Entry point: [`frame_to_svg`]. The picture is `width × zoom` by
//! `height × zoom` pixels for a map of `width × height` cells; world points
//! map to pixels with Y flipped (world Y up, SVG y down).

use core::fmt::Write as _;

use bug_core::prelude::*;

/// The font family the pictures ask for; PNG/GIF rendering embeds Hack.
pub const FONT_FAMILY: &str = "Hack, DejaVu Sans Mono, monospace";

/// Colours of the picture, shared with the legend.
mod colour {
    pub const OBSTACLE: &str = "#202020";
    pub const TRAIL: &str = "#1f6fd0";
    pub const START: &str = "#2ca02c";
    pub const GOAL: &str = "#d62728";
    pub const HIT: &str = "#ff7f0e";
    pub const LEAVE: &str = "#9467bd";
    pub const COLLISION: &str = "#e00000";
    pub const CAR: &str = "#f2c12e";
    pub const GHOST: &str = "#7a7a7a";
    pub const ANTENNA: &str = "#2a9d8f";
    pub const ANTENNA_HIT: &str = "#e63946";
    pub const TENTACLE: &str = "#c026d3";
    pub const SCAN: &str = "#00a5c8";
    pub const FRAME: &str = "#444444";
}

/// What to draw besides the frame itself.
#[derive(Debug, Clone)]
pub struct SvgOptions<'a> {
    /// Pixels per map cell.
    pub zoom: f64,
    /// Draw the legend box (top right).
    pub legend: bool,
    /// Car outlines at earlier poses (every Nth pose of the run).
    pub ghosts: &'a [[Point; 4]],
    /// Label of the ghost entry in the legend (e.g. "car every 500 steps").
    pub ghost_label: &'a str,
    /// Draw the last scan's obstacle points.
    pub scan: bool,
    /// A line of text at the bottom left (algorithm, outcome, ...).
    pub caption: Option<&'a str>,
}

impl Default for SvgOptions<'_> {
    fn default() -> Self {
        Self {
            zoom: 1.0,
            legend: true,
            ghosts: &[],
            ghost_label: "car, earlier poses",
            scan: true,
            caption: None,
        }
    }
}

/// A zoom that makes the longer side at least 640 pixels (whole pixels per
/// cell, 1 to 64).
pub fn default_zoom(map: &OccupancyGrid) -> f64 {
    let side = f64::from(map.width().max(map.height()));
    (640.0 / side).ceil().clamp(1.0, 64.0)
}

/// World → pixel transform of one picture.
struct View {
    origin: Vector,
    per_unit: f64,
    height_px: f64,
}

impl View {
    fn px(&self, p: Point) -> (f64, f64) {
        (
            (p.x - self.origin.x) * self.per_unit,
            self.height_px - (p.y - self.origin.y) * self.per_unit,
        )
    }

    fn points(&self, pts: &[Point]) -> String {
        let mut s = String::with_capacity(pts.len() * 14);
        for &p in pts {
            let (x, y) = self.px(p);
            let _ = write!(s, "{x:.2},{y:.2} ");
        }
        s.pop();
        s
    }
}

/// Escapes text for an XML attribute or element.
pub fn xml_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Obstacles as one path of horizontal runs per row.
fn obstacle_path(map: &OccupancyGrid, zoom: f64) -> String {
    let mut d = String::new();
    let w = map.width() as usize;
    for (row, cells) in map.cells().chunks(w).enumerate() {
        let mut col = 0;
        while col < w {
            if !cells[col] {
                col += 1;
                continue;
            }
            let start = col;
            while col < w && cells[col] {
                col += 1;
            }
            let (x, y, len) = (start as f64 * zoom, row as f64 * zoom, (col - start) as f64 * zoom);
            let _ = write!(d, "M{x} {y}h{len}v{zoom}h-{len}z");
        }
    }
    d
}

/// A marker glyph centred at (x, y) with radius r.
fn marker(kind: &str, x: f64, y: f64, r: f64) -> String {
    match kind {
        "start" => format!(
            r#"<circle cx="{x:.2}" cy="{y:.2}" r="{r:.2}" fill="{}" stroke="black" stroke-width="1"/>"#,
            colour::START
        ),
        "goal" => format!(
            r#"<circle cx="{x:.2}" cy="{y:.2}" r="{r:.2}" fill="{}" stroke="black" stroke-width="1"/>"#,
            colour::GOAL
        ),
        "hit" => format!(
            r#"<rect x="{:.2}" y="{:.2}" width="{:.2}" height="{:.2}" fill="{}" stroke="black" stroke-width="1"/>"#,
            x - r,
            y - r,
            2.0 * r,
            2.0 * r,
            colour::HIT
        ),
        "leave" => format!(
            r#"<polygon points="{x:.2},{:.2} {:.2},{y:.2} {x:.2},{:.2} {:.2},{y:.2}" fill="{}" stroke="black" stroke-width="1"/>"#,
            y - r * 1.3,
            x + r * 1.3,
            y + r * 1.3,
            x - r * 1.3,
            colour::LEAVE
        ),
        _ => format!(
            r#"<path d="M{:.2} {:.2}L{:.2} {:.2}M{:.2} {:.2}L{:.2} {:.2}" stroke="{}" stroke-width="{:.2}"/>"#,
            x - r,
            y - r,
            x + r,
            y + r,
            x - r,
            y + r,
            x + r,
            y - r,
            colour::COLLISION,
            r * 0.6
        ),
    }
}

/// A marker with its letter beside it.
fn labelled(out: &mut String, kind: &str, letter: &str, (x, y): (f64, f64), u: f64) {
    out.push_str(&marker(kind, x, y, 1.5 * u));
    let _ = write!(
        out,
        r#"<text x="{:.2}" y="{:.2}" font-size="{:.1}" font-weight="bold" fill="black">{letter}</text>"#,
        x + 2.0 * u,
        y - 1.5 * u,
        3.5 * u
    );
}

/// The sample drawn beside a legend label.
#[derive(Debug, Clone, Copy)]
enum Sample {
    /// A line; dashed or not.
    Line(&'static str, bool),
    /// A marker glyph.
    Glyph(&'static str),
    /// A small rectangle: stroke, fill.
    Outline(&'static str, &'static str),
    /// A sensor return dot.
    Dot,
}

fn sample_svg(sample: Sample, x: f64, y: f64, u: f64) -> String {
    match sample {
        Sample::Line(c, dashed) => {
            let dash = if dashed {
                format!(r#" stroke-dasharray="{u:.1}""#)
            } else {
                String::new()
            };
            format!(
                r#"<path d="M{x:.2} {y:.2}h{:.2}" stroke="{c}" stroke-width="{:.2}"{dash}/>"#,
                4.0 * u,
                0.6 * u
            )
        }
        Sample::Glyph(kind) => marker(kind, x + 2.0 * u, y, 1.3 * u),
        Sample::Outline(stroke, fill) => format!(
            r#"<rect x="{x:.2}" y="{:.2}" width="{:.2}" height="{:.2}" fill="{fill}" stroke="{stroke}" stroke-width="1"/>"#,
            y - 1.2 * u,
            4.0 * u,
            2.4 * u
        ),
        Sample::Dot => format!(
            r#"<circle cx="{:.2}" cy="{y:.2}" r="{:.2}" fill="{}"/>"#,
            x + 2.0 * u,
            0.5 * u,
            colour::SCAN
        ),
    }
}

/// The legend's rows: one per element of the picture.
fn legend_rows(ghost_label: &str) -> [(&str, Sample); 12] {
    [
        ("trail", Sample::Line(colour::TRAIL, false)),
        ("start S", Sample::Glyph("start")),
        ("goal T", Sample::Glyph("goal")),
        ("hit point H", Sample::Glyph("hit")),
        ("leave point L", Sample::Glyph("leave")),
        ("collision", Sample::Glyph("collision")),
        ("car at the end", Sample::Outline("black", colour::CAR)),
        (ghost_label, Sample::Outline(colour::GHOST, "none")),
        ("antenna (clear)", Sample::Outline(colour::ANTENNA, "none")),
        ("antenna (hit)", Sample::Outline(colour::ANTENNA_HIT, "none")),
        ("tentacle driven", Sample::Line(colour::TENTACLE, true)),
        ("sensor returns", Sample::Dot),
    ]
}

/// Width and height of the legend box in pixels.
fn legend_size(u: f64, ghost_label: &str) -> (f64, f64) {
    let rows = legend_rows(ghost_label);
    let longest = rows.iter().map(|(t, _)| t.chars().count()).max().unwrap_or(0) as f64;
    (7.0 * u + longest * 2.1 * u, 4.5 * u * rows.len() as f64 + 2.0 * u)
}

/// The top-left corner of the legend: of six places along the top and
/// bottom edges (top right first), the one whose box hides the fewest
/// `markers` (S, T, H, L, the collision), then the fewest `shapes` (the
/// car's and antennae's corners), then the fewest trail points, so the
/// legend keeps off the markers whenever the picture has room for that.
/// (Counted together, an antenna's many corners outweighed S and H: the
/// legend covered them on the default map.)
fn legend_corner(
    size: (f64, f64),
    picture: (f64, f64),
    u: f64,
    markers: &[(f64, f64)],
    shapes: &[(f64, f64)],
    trail: &[(f64, f64)],
) -> (f64, f64) {
    let (box_w, box_h) = size;
    let (w, h) = picture;
    let (left, right) = (2.0 * u, w - box_w - 2.0 * u);
    let centre = (w - box_w) / 2.0;
    // The bottom corners stay above the caption line.
    let (top, bottom) = (2.0 * u, h - box_h - 6.0 * u);
    let hidden = |x0: f64, y0: f64, pts: &[(f64, f64)]| {
        pts.iter()
            .filter(|&&(x, y)| {
                x >= x0 - 3.0 * u && x <= x0 + box_w + 3.0 * u && y >= y0 - 3.0 * u && y <= y0 + box_h + 3.0 * u
            })
            .count()
    };
    [
        (right, top),
        (left, top),
        (centre, top),
        (right, bottom),
        (left, bottom),
        (centre, bottom),
    ]
    .into_iter()
    .filter(|&(x0, y0)| x0 >= 0.0 && y0 >= 0.0)
    .min_by_key(|&(x0, y0)| (hidden(x0, y0, markers), hidden(x0, y0, shapes), hidden(x0, y0, trail)))
    .unwrap_or((right.max(0.0), top))
}

/// The legend box with its top-left corner at (x0, y0).
fn legend(out: &mut String, (x0, y0): (f64, f64), u: f64, ghost_label: &str) {
    let rows = legend_rows(ghost_label);
    let row_h = 4.5 * u;
    let (box_w, box_h) = legend_size(u, ghost_label);
    let _ = write!(
        out,
        r##"<g id="legend" font-family="{FONT_FAMILY}" font-size="{:.1}"><rect x="{x0:.2}" y="{y0:.2}" width="{box_w:.2}" height="{box_h:.2}" fill="white" fill-opacity="0.95" stroke="{}" stroke-width="1"/>"##,
        3.4 * u,
        colour::FRAME
    );
    for (i, (text, sample)) in rows.iter().enumerate() {
        let y = y0 + u + row_h * (i as f64 + 0.5);
        out.push_str(&sample_svg(*sample, x0 + u, y, u));
        let _ = write!(
            out,
            r#"<text x="{:.2}" y="{:.2}" fill="black">{}</text>"#,
            x0 + 6.0 * u,
            y + 1.2 * u,
            xml_escape(text)
        );
    }
    out.push_str("</g>");
}

/// The SVG picture of `frame` on `map`.
pub fn frame_to_svg(map: &OccupancyGrid, frame: &Frame, opts: &SvgOptions<'_>) -> String {
    let zoom = opts.zoom;
    let (w, h) = (f64::from(map.width()) * zoom, f64::from(map.height()) * zoom);
    let view = View {
        origin: map.origin(),
        per_unit: zoom / map.cell_size(),
        height_px: h,
    };
    // Marker unit: readable at any picture size.
    let u = (w.min(h) / 110.0).clamp(3.0, 14.0);
    let mut s = String::with_capacity(64 * 1024);
    let _ = write!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="{FONT_FAMILY}">"#
    );
    let _ = write!(
        s,
        r#"<rect width="{w}" height="{h}" fill="white"/><path id="obstacles" d="{}" fill="{}"/>"#,
        obstacle_path(map, zoom),
        colour::OBSTACLE
    );
    if opts.scan && !frame.scan_points.is_empty() {
        s.push_str(r#"<g id="scan">"#);
        for &p in &frame.scan_points {
            let (x, y) = view.px(p);
            let _ = write!(
                s,
                r#"<circle cx="{x:.2}" cy="{y:.2}" r="{:.2}" fill="{}"/>"#,
                0.35 * u,
                colour::SCAN
            );
        }
        s.push_str("</g>");
    }
    for g in opts.ghosts {
        let _ = write!(
            s,
            r#"<polygon class="ghost" points="{}" fill="none" stroke="{}" stroke-width="1"/>"#,
            view.points(g),
            colour::GHOST
        );
    }
    let _ = write!(
        s,
        r#"<polyline id="trail" points="{}" fill="none" stroke="{}" stroke-width="{:.2}" stroke-linejoin="round"/>"#,
        view.points(&frame.trail),
        colour::TRAIL,
        0.5 * u
    );
    if let Some(t) = &frame.tentacle {
        let _ = write!(
            s,
            r#"<polyline id="tentacle" points="{}" fill="none" stroke="{}" stroke-width="{:.2}" stroke-dasharray="{:.1}"/>"#,
            view.points(t),
            colour::TENTACLE,
            0.4 * u,
            u
        );
    }
    for a in &frame.antennae {
        let c = if a.hit { colour::ANTENNA_HIT } else { colour::ANTENNA };
        let _ = write!(
            s,
            r#"<polygon class="antenna" data-name="{}" points="{}" fill="none" stroke="{c}" stroke-width="1.2"/>"#,
            xml_escape(&a.name),
            view.points(&a.polygon)
        );
    }
    let _ = write!(
        s,
        r#"<polygon id="car" points="{}" fill="{}" fill-opacity="0.75" stroke="black" stroke-width="1.2"/>"#,
        view.points(&frame.body),
        colour::CAR
    );
    for &p in &frame.hits {
        labelled(&mut s, "hit", "H", view.px(p), u);
    }
    for &p in &frame.leaves {
        labelled(&mut s, "leave", "L", view.px(p), u);
    }
    // S and T on top: a first hit often lies on the start.
    labelled(&mut s, "start", "S", view.px(frame.start.position()), u);
    labelled(&mut s, "goal", "T", view.px(frame.goal), u);
    if let Some(c) = frame.collision {
        let (x, y) = view.px(c);
        s.push_str(&marker("collision", x, y, 2.0 * u));
    }
    if let Some(text) = opts.caption {
        let _ = write!(
            s,
            r#"<text x="{:.2}" y="{:.2}" font-size="{:.1}" fill="black" stroke="white" stroke-width="3" paint-order="stroke">{}</text>"#,
            u,
            h - u,
            3.4 * u.min(4.0),
            xml_escape(text)
        );
    }
    if opts.legend {
        // Text stays small on large pictures: the legend must not hide the map.
        let lu = u.min(4.0);
        let markers: Vec<(f64, f64)> = [frame.start.position(), frame.goal]
            .into_iter()
            .chain(frame.hits.iter().copied())
            .chain(frame.leaves.iter().copied())
            .chain(frame.collision)
            .map(|p| view.px(p))
            .collect();
        let shapes: Vec<(f64, f64)> = frame
            .body
            .iter()
            .copied()
            .chain(frame.antennae.iter().flat_map(|a| a.polygon.iter().copied()))
            .map(|p| view.px(p))
            .collect();
        let trail: Vec<(f64, f64)> = frame.trail.iter().map(|&p| view.px(p)).collect();
        let size = legend_size(lu, opts.ghost_label);
        let corner = legend_corner(size, (w, h), lu, &markers, &shapes, &trail);
        legend(&mut s, corner, lu, opts.ghost_label);
    }
    s.push_str("</svg>\n");
    s
}

#[cfg(test)]
mod tests {
    use super::legend_corner;

    #[test]
    fn the_legend_keeps_off_the_markers() {
        let (size, picture, u) = ((100.0, 50.0), (400.0, 300.0), 1.0);
        // Nothing to hide: top right.
        assert_eq!(legend_corner(size, picture, u, &[], &[], &[]), (298.0, 2.0));
        // The goal in the top-right corner: top left.
        assert_eq!(legend_corner(size, picture, u, &[(350.0, 20.0)], &[], &[]), (2.0, 2.0));
        // A marker in every place but the top right, where an antenna's
        // four corners are: the top right, as one marker outweighs them.
        let antenna = [(340.0, 10.0), (360.0, 10.0), (340.0, 40.0), (360.0, 40.0)];
        let others = [
            (20.0, 20.0),
            (200.0, 20.0),
            (20.0, 270.0),
            (200.0, 270.0),
            (350.0, 270.0),
        ];
        assert_eq!(legend_corner(size, picture, u, &others, &antenna, &[]), (298.0, 2.0));
        // Markers in both top corners, trail along the top middle: a bottom
        // place, right first (bottom edge above the caption: 300 − 50 − 6).
        let markers = [(350.0, 20.0), (20.0, 20.0)];
        let trail = [(200.0, 30.0)];
        assert_eq!(legend_corner(size, picture, u, &markers, &[], &trail), (298.0, 244.0));
    }
}
