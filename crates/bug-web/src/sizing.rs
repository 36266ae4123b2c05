//! The patent's mouse sizing of the car and its antennae ([0093]–[0107]),
//! as pure formulas.
//!
//! Entry points: [`SizingKind`], [`Step`], [`SizingClicks`],
//! [`SizingClicks::values`], [`SizingClicks::apply`]. Clicks are in the car
//! frame of the start pose: x forward from the reference point `posn` (the
//! body centre), y to the left, so posn = (0, 0) and the patent's
//! `x − posn(1)` is simply `x`.
//!
//! - body ([0094]–[0095]), click (xv, yv): length = 2·|xv − posn₁|,
//!   width = 2·|yv − posn₂|;
//! - polyline Bug ([0098]–[0100]), clicks (xDs, yDs), (xDb, yDb): the small
//!   and large semicircle radii W1, W2 are their distances from posn; the
//!   front rectangle's width is the large-arc diameter 2·W2 (the patent's
//!   rule), and a fourth click (xDr, ·) on its front edge gives its length;
//! - arc Bug ([0102]–[0104]): small and large rectangular antenna widths
//!   2·|yDs − posn₂| and 2·|yDb − posn₂|;
//! - rectangle length ([0106]): L = |xD − xv|, the reach beyond the body
//!   corner. bug-core measures antenna lengths from the reference point, so
//!   the value written is L + |xv − posn₁|.
//!
//! The window in `sizing_window.rs` collects the clicks and previews them.

use bug_core::prelude::*;

/// Which algorithm's antennae are sized.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum SizingKind {
    /// Polyline Bug: body, small/large semicircle radii, rectangle length.
    Polyline,
    /// Arc Bug: body, small/large rectangle widths and their length.
    Arc,
}

impl SizingKind {
    /// The clicks this kind asks for, in order.
    pub fn steps(self) -> &'static [Step] {
        match self {
            SizingKind::Polyline => &[Step::BodyCorner, Step::SmallArc, Step::LargeArc, Step::RectFront],
            SizingKind::Arc => &[Step::BodyCorner, Step::SmallRect, Step::LargeRect],
        }
    }

    /// The label of the kind.
    pub fn label(self) -> &'static str {
        match self {
            SizingKind::Polyline => "Polyline Bug",
            SizingKind::Arc => "Arc Bug",
        }
    }
}

/// One guided click.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Step {
    /// A body corner (xv, yv).
    BodyCorner,
    /// Tip of the small semicircle antenna Dscs (xDs, yDs).
    SmallArc,
    /// Tip of the large semicircle antenna Dscb (xDb, yDb).
    LargeArc,
    /// The front edge of polyline Bug's rectangle antenna (xDr, ·).
    RectFront,
    /// Front corner of the small rectangular antenna Drecs (xDs, yDs).
    SmallRect,
    /// A side of the large rectangular antenna Drecb (xDb, yDb).
    LargeRect,
}

impl Step {
    /// What to click, for the user.
    pub fn instruction(self) -> &'static str {
        match self {
            Step::BodyCorner => "Click a corner of the car body (any corner): sets body length and width",
            Step::SmallArc => "Click the edge of the small semicircle antenna Dscs: its distance from the centre is W1",
            Step::LargeArc => "Click the edge of the large semicircle antenna Dscb: its distance from the centre is W2",
            Step::RectFront => "Click the front edge of the rectangle antenna: sets its length",
            Step::SmallRect => {
                "Click the front corner of the small rectangular antenna Drecs: sets its width and the length"
            }
            Step::LargeRect => "Click a side of the large rectangular antenna Drecb: sets its width",
        }
    }
}

/// The clicks given so far, in the car frame, in the order of
/// [`SizingKind::steps`].
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SizingClicks {
    /// The clicks so far.
    pub clicks: Vec<Point>,
}

impl SizingClicks {
    /// Clicks from a list, in step order.
    pub fn from_points(points: &[Point]) -> Self {
        Self {
            clicks: points.to_vec(),
        }
    }

    /// The next click wanted, or `None` when all are in.
    pub fn next_step(&self, kind: SizingKind) -> Option<Step> {
        kind.steps().get(self.clicks.len()).copied()
    }

    /// Records the next click; ignored once all are in.
    pub fn push(&mut self, kind: SizingKind, p: Point) {
        if self.next_step(kind).is_some() {
            self.clicks.push(p);
        }
    }

    /// Forgets the last click.
    pub fn undo(&mut self) {
        self.clicks.pop();
    }

    fn click(&self, kind: SizingKind, step: Step) -> Option<Point> {
        let i = kind.steps().iter().position(|s| *s == step)?;
        self.clicks.get(i).copied()
    }

    /// The parameter values the clicks give, as (name, value) pairs with
    /// the names of `Params::set`; only those whose clicks are in.
    pub fn values(&self, kind: SizingKind) -> Vec<(&'static str, f64)> {
        let mut out = Vec::new();
        let body = self.click(kind, Step::BodyCorner);
        if let Some(v) = body {
            out.push(("car_length", 2.0 * v.x.abs()));
            out.push(("car_width", 2.0 * v.y.abs()));
        }
        // Patent [0106]: L = |xD − xv|; bug-core measures from the centre.
        let length = |xd: f64| body.map(|v| (xd - v.x.abs()).abs() + v.x.abs());
        match kind {
            SizingKind::Polyline => {
                if let Some(s) = self.click(kind, Step::SmallArc) {
                    out.push(("small_arc_radius", s.coords.norm()));
                }
                if let Some(b) = self.click(kind, Step::LargeArc) {
                    let w2 = b.coords.norm();
                    out.push(("large_arc_radius", w2));
                    out.push(("rect_width", 2.0 * w2));
                }
                if let Some(l) = self.click(kind, Step::RectFront).and_then(|r| length(r.x)) {
                    out.push(("rect_length", l));
                }
            }
            SizingKind::Arc => {
                if let Some(s) = self.click(kind, Step::SmallRect) {
                    out.push(("small_rect_width", 2.0 * s.y.abs()));
                    if let Some(l) = length(s.x) {
                        out.push(("rect_antenna_length", l));
                    }
                }
                if let Some(b) = self.click(kind, Step::LargeRect) {
                    out.push(("large_rect_width", 2.0 * b.y.abs()));
                }
            }
        }
        out
    }

    /// `params` with the clicked values written in (not validated).
    pub fn apply(&self, kind: SizingKind, params: &Params) -> Params {
        let mut p = params.clone();
        for (name, value) in self.values(kind) {
            // Every name above is a known float parameter, so `set` succeeds.
            let _ = p.set(name, &value.to_string());
        }
        // The values count the antenna length from the centre; measured from
        // the body's front it is [0106]'s |xDs − xv| itself.
        if p.rect_antenna_from_front && self.values(kind).iter().any(|(k, _)| *k == "rect_antenna_length") {
            p.rect_antenna_length = round_tenth(p.rect_antenna_length - p.car_length / 2.0);
        }
        p
    }
}

/// Rounds a length to 0.1 (clicks are at screen resolution anyway).
pub fn round_tenth(v: f64) -> f64 {
    (v * 10.0).round() / 10.0
}

/// Converts a world click to the car frame of `start`, rounded to 0.1.
pub fn to_car_frame(start: &Pose, world: Point) -> Point {
    let p = start.to_local(world);
    Point::new(round_tenth(p.x), round_tenth(p.y))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn value(v: &[(&str, f64)], name: &str) -> f64 {
        v.iter().find(|(n, _)| *n == name).map(|(_, x)| *x).expect(name)
    }

    #[test]
    fn polyline_clicks_give_the_patent_defaults() {
        // Corner (15, 12) → 30 × 24. Small tip straight ahead at (24, 0):
        // W1 = 24. Large tip to the side at (0, 26): W2 = 26, width 52.
        // Rectangle front at x = 80: L = |80 − 15| = 65, from the centre 80.
        let pts = [
            Point::new(15.0, 12.0),
            Point::new(24.0, 0.0),
            Point::new(0.0, 26.0),
            Point::new(80.0, -3.0),
        ];
        let v = SizingClicks::from_points(&pts).values(SizingKind::Polyline);
        assert_eq!(value(&v, "car_length"), 30.0);
        assert_eq!(value(&v, "car_width"), 24.0);
        assert_eq!(value(&v, "small_arc_radius"), 24.0);
        assert_eq!(value(&v, "large_arc_radius"), 26.0);
        assert_eq!(value(&v, "rect_width"), 52.0);
        assert_eq!(value(&v, "rect_length"), 80.0);
        let p = SizingClicks::from_points(&pts).apply(SizingKind::Polyline, &Params::default());
        assert_eq!(p, Params::default(), "the patent's polyline Bug defaults");
    }

    #[test]
    fn arc_clicks_give_widths_and_length() {
        // Corner (−15, −12) (any corner): 30 × 24. Small antenna corner
        // (65, 16): width 32, L = |65 − 15| = 50, from the centre 65.
        // Large side click (40, −19): width 38.
        let pts = [
            Point::new(-15.0, -12.0),
            Point::new(65.0, 16.0),
            Point::new(40.0, -19.0),
        ];
        let p = SizingClicks::from_points(&pts).apply(SizingKind::Arc, &Params::default());
        assert_eq!((p.car_length, p.car_width), (30.0, 24.0));
        assert_eq!(
            (p.small_rect_width, p.large_rect_width, p.rect_antenna_length),
            (32.0, 38.0, 65.0)
        );
        assert_eq!(p, Params::default(), "the patent's arc Bug defaults");
        // Measured from the front ([0106]), the same clicks give 50.
        let literal = bug_core::params::Preset::PatentLiteral.params();
        let p = SizingClicks::from_points(&pts).apply(SizingKind::Arc, &literal);
        assert_eq!(p.rect_antenna_length, 50.0);
        assert_eq!(p.rect_antenna_reach(), 65.0, "the same rectangle");
    }

    #[test]
    fn other_clicks_give_hand_computed_numbers() {
        // Corner (20, −9): 40 × 18. Small tip (18, 24): W1 = √(18² + 24²) = 30.
        // Large tip (−21, 28): W2 = 35, width 70. Front at x = 50:
        // L = |50 − 20| = 30, from the centre 50.
        let mut c = SizingClicks::default();
        for p in [
            Point::new(20.0, -9.0),
            Point::new(18.0, 24.0),
            Point::new(-21.0, 28.0),
            Point::new(50.0, 0.0),
        ] {
            c.push(SizingKind::Polyline, p);
        }
        let v = c.values(SizingKind::Polyline);
        assert_eq!(
            v,
            vec![
                ("car_length", 40.0),
                ("car_width", 18.0),
                ("small_arc_radius", 30.0),
                ("large_arc_radius", 35.0),
                ("rect_width", 70.0),
                ("rect_length", 50.0),
            ]
        );
        assert_eq!(c.next_step(SizingKind::Polyline), None);
        c.undo();
        assert_eq!(c.next_step(SizingKind::Polyline), Some(Step::RectFront));
    }

    #[test]
    fn world_clicks_are_taken_relative_to_the_car() {
        // Car at (100, 50) heading 90° (up): a click 10 up and 5 left in
        // the world is 10 ahead and 5 to the left in the car frame.
        let start = Pose::new(100.0, 50.0, core::f64::consts::FRAC_PI_2);
        let p = to_car_frame(&start, Point::new(95.0, 60.0));
        assert_eq!((p.x, p.y), (10.0, 5.0));
    }
}
