//! The study's two figures as SVG text: success over reachable runs per map
//! family (grouped bars) and path / optimal_body per algorithm (box plots).
//! Each bar is one `<rect class="bar">`, each box one `<g class="box">`, so
//! tests and readers can count them.

use core::fmt::Write as _;

use bug_core::prelude::AlgorithmKind;

use super::stats::box_stats;
use super::tally::Tally;
use crate::svg::{FONT_FAMILY, xml_escape};

/// What the whiskers of [`path_ratio_svg`] mean, for its caption.
pub const WHISKER_NOTE: &str = "boxes span the quartiles, the line is the median, whiskers reach the most \
extreme run within 1.5 IQR of the box (Tukey), dots are the runs beyond; quantiles interpolate linearly; \
log scale";

/// One colour per algorithm, by its place in [`AlgorithmKind::ALL`], so an
/// algorithm keeps its colour from one study to the next.
fn colour_of(algorithm: &str) -> &'static str {
    const PALETTE: [&str; 10] = [
        "#7f7f7f", "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#17becf", "#bcbd22",
    ];
    let at = AlgorithmKind::ALL.iter().position(|k| k.name() == algorithm);
    PALETTE[at.unwrap_or(PALETTE.len() - 1).min(PALETTE.len() - 1)]
}

/// Opens an SVG of `width × height` pixels on a white ground.
fn open_svg(out: &mut String, width: f64, height: f64, title: &str) {
    let _ = write!(
        out,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width:.0}\" height=\"{height:.0}\" \
viewBox=\"0 0 {width:.0} {height:.0}\" font-family=\"{FONT_FAMILY}\" font-size=\"11\">\n\
<title>{}</title>\n<rect class=\"ground\" width=\"100%\" height=\"100%\" fill=\"white\"/>\n\
<text x=\"{:.1}\" y=\"18\" text-anchor=\"middle\" font-size=\"13\">{}</text>\n",
        xml_escape(title),
        width / 2.0,
        xml_escape(title)
    );
}

/// Text at (x, y); `anchor` is `start`, `middle` or `end`.
fn text(out: &mut String, x: f64, y: f64, anchor: &str, s: &str) {
    let _ = writeln!(
        out,
        "<text x=\"{x:.1}\" y=\"{y:.1}\" text-anchor=\"{anchor}\">{}</text>",
        xml_escape(s)
    );
}

/// A line from (x1, y1) to (x2, y2).
fn line(out: &mut String, (x1, y1): (f64, f64), (x2, y2): (f64, f64), stroke: &str, extra: &str) {
    let _ = writeln!(
        out,
        "<line x1=\"{x1:.1}\" y1=\"{y1:.1}\" x2=\"{x2:.1}\" y2=\"{y2:.1}\" stroke=\"{stroke}\"{extra}/>"
    );
}

/// The legend: one swatch and name per algorithm, top to bottom from (x, y).
fn legend(out: &mut String, x: f64, y: f64, algorithms: &[&str]) {
    for (i, a) in algorithms.iter().enumerate() {
        let yy = y + 16.0 * i as f64;
        let _ = writeln!(
            out,
            "<rect class=\"swatch\" x=\"{x:.1}\" y=\"{:.1}\" width=\"10\" height=\"10\" fill=\"{}\"/>",
            yy - 9.0,
            colour_of(a)
        );
        text(out, x + 15.0, yy, "start", a);
    }
}

/// A vertical axis at x = `left` from pixel `top` to `bottom`, ticks at
/// `ticks` (value, label) with grid lines across to `right`, and its
/// `label`.
fn y_axis(
    out: &mut String,
    (left, right): (f64, f64),
    (top, bottom): (f64, f64),
    to_px: impl Fn(f64) -> f64,
    ticks: &[(f64, String)],
    label: &str,
) {
    for (v, l) in ticks {
        let y = to_px(*v);
        line(out, (left, y), (right, y), "#e0e0e0", "");
        line(out, (left - 4.0, y), (left, y), "black", "");
        text(out, left - 6.0, y + 4.0, "end", l);
    }
    line(out, (left, top), (left, bottom), "black", "");
    line(out, (left, bottom), (right, bottom), "black", "");
    let mid = (top + bottom) / 2.0;
    let _ = writeln!(
        out,
        "<text x=\"14\" y=\"{mid:.1}\" text-anchor=\"middle\" transform=\"rotate(-90 14 {mid:.1})\">{}</text>",
        xml_escape(label)
    );
}

const TOP: f64 = 34.0;
const PLOT_HEIGHT: f64 = 250.0;
const LEFT: f64 = 60.0;
const LEGEND_WIDTH: f64 = 150.0;

/// Grouped bars: per family (in `families` order) one bar per algorithm,
/// the success % over its reachable runs; a group with no reachable run
/// shows "—" instead of a bar. `cells[f][a]` is family f's tally for
/// algorithm a.
pub fn success_by_family_svg(families: &[&str], algorithms: &[&str], cells: &[Vec<Tally>]) -> String {
    let bar = 16.0;
    let widest = families.iter().map(|f| f.chars().count()).max().unwrap_or(0) as f64;
    let group = (bar * algorithms.len() as f64 + 24.0).max(7.0 * widest + 16.0);
    let plot_width = group * families.len().max(1) as f64;
    let width = LEFT + plot_width + 20.0 + LEGEND_WIDTH;
    let height = TOP + PLOT_HEIGHT + 60.0;
    let bottom = TOP + PLOT_HEIGHT;
    let to_px = |v: f64| bottom - PLOT_HEIGHT * v / 100.0;
    let mut out = String::new();
    open_svg(&mut out, width, height, "Success over reachable runs, per map family");
    let ticks: Vec<(f64, String)> = (0..=5).map(|i| (20.0 * f64::from(i), format!("{}", 20 * i))).collect();
    y_axis(
        &mut out,
        (LEFT, LEFT + plot_width),
        (TOP, bottom),
        to_px,
        &ticks,
        "success % (goal / reachable)",
    );
    for (f, family) in families.iter().enumerate() {
        let x0 = LEFT + group * f as f64 + (group - bar * algorithms.len() as f64) / 2.0;
        for (a, algorithm) in algorithms.iter().enumerate() {
            let x = x0 + bar * a as f64;
            let tally = &cells[f][a];
            match tally.success_percent() {
                Some(p) => {
                    let y = to_px(p).min(bottom - 1.0);
                    let _ = writeln!(
                        out,
                        "<rect class=\"bar\" x=\"{x:.1}\" y=\"{y:.1}\" width=\"{:.1}\" height=\"{:.1}\" \
fill=\"{}\"><title>{}: {}: {p:.1} % ({} of {})</title></rect>",
                        bar - 2.0,
                        // 0 % still shows, as a line on the axis.
                        (bottom - y).max(1.0),
                        colour_of(algorithm),
                        xml_escape(family),
                        xml_escape(algorithm),
                        tally.reachable_goal,
                        tally.reachable
                    );
                }
                None => text(&mut out, x + bar / 2.0 - 1.0, bottom - 4.0, "middle", "—"),
            }
        }
        text(
            &mut out,
            LEFT + group * (f as f64 + 0.5),
            bottom + 16.0,
            "middle",
            family,
        );
    }
    text(
        &mut out,
        LEFT + plot_width / 2.0,
        bottom + 40.0,
        "middle",
        "map family (— : no reachable run)",
    );
    legend(&mut out, LEFT + plot_width + 20.0, TOP + 10.0, algorithms);
    out.push_str("</svg>\n");
    out
}

/// The ticks of a ratio axis from `lo` to `hi`: fine steps near 1 when
/// the range is narrow, else 1, 1.5, 2, 3, 5, 10, …
fn ratio_ticks(lo: f64, hi: f64) -> Vec<f64> {
    const FINE: [f64; 10] = [0.8, 0.85, 0.9, 0.95, 1.0, 1.05, 1.1, 1.2, 1.3, 1.5];
    const COARSE: [f64; 12] = [0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 5.0, 10.0, 20.0, 50.0, 100.0, 1000.0];
    let candidates: &[f64] = if hi <= 1.6 { &FINE } else { &COARSE };
    candidates.iter().copied().filter(|t| *t >= lo && *t <= hi).collect()
}

/// Box plots of path / optimal_body, one per algorithm (in `algorithms`
/// order) over `tallies[a]`'s goal runs, on a log scale (a ratio of 2 is as
/// far above 1 as 0.5 below); an algorithm without one shows "—". The
/// dashed line is 1, the car's own shortest path.
pub fn path_ratio_svg(algorithms: &[&str], tallies: &[Tally]) -> String {
    let boxes: Vec<_> = tallies.iter().map(|t| box_stats(&t.body_ratios)).collect();
    let values = tallies
        .iter()
        .flat_map(|t| t.body_ratios.iter().copied())
        .filter(|v| *v > 0.0);
    let (lo, hi) = values.fold((1.0f64, 1.0f64), |(lo, hi), v| (lo.min(v), hi.max(v)));
    // A margin of 3 % each side, and at least 0.95–1.05 around the optimum.
    let (lo, hi) = ((lo / 1.03).min(0.95), (hi * 1.03).max(1.05));
    let slot = 90.0;
    let plot_width = slot * algorithms.len().max(1) as f64;
    let width = LEFT + plot_width + 20.0;
    let height = TOP + PLOT_HEIGHT + 72.0;
    let bottom = TOP + PLOT_HEIGHT;
    let (ln_lo, ln_hi) = (lo.ln(), hi.ln());
    let to_px = |v: f64| bottom - PLOT_HEIGHT * (v.max(lo).ln() - ln_lo) / (ln_hi - ln_lo);
    let mut out = String::new();
    open_svg(
        &mut out,
        width.max(460.0),
        height,
        "path / optimal_body of the goal runs",
    );
    let ticks: Vec<(f64, String)> = ratio_ticks(lo, hi).into_iter().map(|v| (v, format!("{v}"))).collect();
    y_axis(
        &mut out,
        (LEFT, LEFT + plot_width),
        (TOP, bottom),
        to_px,
        &ticks,
        "path / optimal_body (log scale)",
    );
    line(
        &mut out,
        (LEFT, to_px(1.0)),
        (LEFT + plot_width, to_px(1.0)),
        "#888888",
        " stroke-dasharray=\"4 3\"",
    );
    for (a, (algorithm, b)) in algorithms.iter().zip(&boxes).enumerate() {
        let cx = LEFT + slot * (a as f64 + 0.5);
        let half = slot * 0.25;
        match b {
            Some(b) => {
                let c = colour_of(algorithm);
                let _ = writeln!(
                    out,
                    "<g class=\"box\"><title>{}: median {:.3}, quartiles {:.3}–{:.3}, whiskers {:.3}–{:.3}, {} run(s)</title>",
                    xml_escape(algorithm),
                    b.median,
                    b.q1,
                    b.q3,
                    b.low_whisker,
                    b.high_whisker,
                    b.count
                );
                line(&mut out, (cx, to_px(b.low_whisker)), (cx, to_px(b.q1)), "black", "");
                line(&mut out, (cx, to_px(b.q3)), (cx, to_px(b.high_whisker)), "black", "");
                for w in [b.low_whisker, b.high_whisker] {
                    line(
                        &mut out,
                        (cx - half / 2.0, to_px(w)),
                        (cx + half / 2.0, to_px(w)),
                        "black",
                        "",
                    );
                }
                let _ = writeln!(
                    out,
                    "<rect x=\"{:.1}\" y=\"{:.1}\" width=\"{:.1}\" height=\"{:.1}\" fill=\"{c}\" fill-opacity=\"0.6\" stroke=\"black\"/>",
                    cx - half,
                    to_px(b.q3),
                    2.0 * half,
                    (to_px(b.q1) - to_px(b.q3)).max(0.5)
                );
                line(
                    &mut out,
                    (cx - half, to_px(b.median)),
                    (cx + half, to_px(b.median)),
                    "black",
                    " stroke-width=\"2\"",
                );
                for o in &b.outliers {
                    let _ = writeln!(
                        out,
                        "<circle cx=\"{cx:.1}\" cy=\"{:.1}\" r=\"2.5\" fill=\"none\" stroke=\"{c}\"/>",
                        to_px(*o)
                    );
                }
                out.push_str("</g>\n");
            }
            None => text(&mut out, cx, bottom - 6.0, "middle", "—"),
        }
        text(&mut out, cx, bottom + 16.0, "middle", algorithm);
        let n = b.as_ref().map_or(0, |b| b.count);
        text(&mut out, cx, bottom + 30.0, "middle", &format!("n = {n}"));
    }
    text(
        &mut out,
        8.0,
        bottom + 50.0,
        "start",
        "Box: quartiles; line: median; whiskers: the last",
    );
    text(
        &mut out,
        8.0,
        bottom + 64.0,
        "start",
        "run within 1.5 IQR (Tukey); dots: beyond. Dashed: 1.",
    );
    out.push_str("</svg>\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ratio_ticks_are_fine_near_one_and_coarse_beyond() {
        assert_eq!(ratio_ticks(0.93, 1.12), vec![0.95, 1.0, 1.05, 1.1]);
        assert_eq!(ratio_ticks(0.9, 7.7), vec![1.0, 1.5, 2.0, 3.0, 5.0]);
    }

    #[test]
    fn a_group_without_reachable_runs_draws_no_bar() {
        let reached = Tally {
            runs: 2,
            reachable: 2,
            reachable_goal: 1,
            ..Tally::default()
        };
        let svg = success_by_family_svg(&["a.map", "b.map"], &["bug2"], &[vec![reached], vec![Tally::default()]]);
        assert!(svg.starts_with("<svg"));
        assert_eq!(svg.matches("<rect class=\"bar\"").count(), 1);
        assert!(svg.contains("50.0 % (1 of 2)") && svg.contains("—"));
        assert!(!svg.contains("NaN"));
    }

    #[test]
    fn one_box_per_algorithm_with_goal_runs() {
        let with = Tally {
            body_ratios: vec![1.0, 1.1, 1.2, 3.0],
            ..Tally::default()
        };
        let svg = path_ratio_svg(&["bug1", "bug2"], &[with, Tally::default()]);
        assert_eq!(svg.matches("<g class=\"box\">").count(), 1);
        assert!(svg.contains("n = 4") && svg.contains("n = 0"));
        assert!(!svg.contains("NaN"));
    }
}
