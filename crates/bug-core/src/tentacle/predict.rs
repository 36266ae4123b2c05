//! What driving along a tentacle would bring: the free length before the
//! body meets a sensed point, and the arc length until the antenna clears.
//!
//! Entry points: [`predict`], [`predict_local`], [`free_length_local`] and
//! the [`TentaclePrediction`] they give.
//!
//! Speed: a point can only enter the body (or antenna) at a few samples.
//! [`predict`] builds each tentacle's swept region once (`swept.rs`, a
//! car-frame grid naming those samples per cell) and keeps it with the
//! tentacle; without one (another body, a one-off arc) the point's polar
//! coordinates about the turning centre name them (`circle.rs`). Either
//! way the names are a superset and the tests on them the exact rectangle
//! tests on the stored sample poses, so the predictions are bit for bit
//! those of testing every sample against every point.

use alloc::vec::Vec;

use super::circle::{Circle, Frames, first_body_hit};
use super::swept::Swept;
use super::{Tentacle, TentacleSet};
use crate::antenna::AntennaShape;
use crate::collision::Body;
use crate::geom::{Point, Pose};

/// What driving along one tentacle would bring.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TentaclePrediction {
    /// Arc length the body can drive before it would overlap a sensed
    /// obstacle point (the whole tentacle length when it never does).
    pub free_length: f64,
    /// Arc length after which the antenna no longer holds any sensed point,
    /// if that happens within the free length (the patent's time to clear).
    pub clear_distance: Option<f64>,
}

/// Predicts every tentacle of `set` from the car's `pose`, the sensed points
/// (world frame), the antenna whose clearing ends a turn, and the body.
pub fn predict(
    pose: &Pose,
    points: &[Point],
    set: &TentacleSet,
    antenna: &AntennaShape,
    body: &Body,
) -> Vec<TentaclePrediction> {
    // Only points the body or antenna could reach along a tentacle matter.
    let reach = set.length + body.half_diagonal() + antenna_reach(antenna);
    // `Pose::to_local` with the pose's sine and cosine taken once.
    let (s, c) = (libm::sin(pose.theta), libm::cos(pose.theta));
    let local: Vec<Point> = points
        .iter()
        .map(|&w| {
            let (dx, dy) = (w.x - pose.x, w.y - pose.y);
            Point::new(c * dx + s * dy, -s * dx + c * dy)
        })
        .filter(|p| p.x * p.x + p.y * p.y <= reach * reach)
        .collect();
    let held_at_start = antenna_holds_any(&local, antenna);
    let mut scratch = Scratch::default();
    set.tentacles
        .iter()
        .map(|t| match t.swept(body, antenna) {
            Some(sw) => predict_swept(&local, sw, set.spacing, set.length, held_at_start, &mut scratch),
            None => predict_circle(&local, t, set.spacing, set.length, antenna, body),
        })
        .collect()
}

/// Predicts one tentacle (`spacing` between its samples, `length` long)
/// from points already in the car frame: the free length of `body` and the
/// arc length after which `antenna` holds none of the points.
pub fn predict_local(
    local: &[Point],
    tentacle: &Tentacle,
    spacing: f64,
    length: f64,
    antenna: &AntennaShape,
    body: &Body,
) -> TentaclePrediction {
    match tentacle.swept_for_body(body).filter(|sw| sw.antenna == *antenna) {
        Some(sw) => predict_swept(
            local,
            sw,
            spacing,
            length,
            antenna_holds_any(local, antenna),
            &mut Scratch::default(),
        ),
        None => predict_circle(local, tentacle, spacing, length, antenna, body),
    }
}

/// The arc length `body` can drive along `tentacle` (samples `spacing`
/// apart, `length` long) before it holds one of the car-frame points: the
/// [`TentaclePrediction::free_length`] alone, without the antenna.
pub fn free_length_local(local: &[Point], tentacle: &Tentacle, spacing: f64, length: f64, body: &Body) -> f64 {
    let n = tentacle.samples.len();
    let hit = match tentacle.swept_for_body(body) {
        Some(sw) => swept_body_hit(local, sw, None),
        None => first_body_hit(local, tentacle, &Circle::new(tentacle, spacing, n), body),
    };
    free_of(hit, n, spacing, length)
}

fn free_of(hit: usize, n: usize, spacing: f64, length: f64) -> f64 {
    if hit < n { spacing * hit as f64 } else { length }
}

/// Whether `antenna` at the car holds one of the car-frame points, with
/// the arithmetic of mapping them through the pose (0, 0, 0).
fn antenna_holds_any(local: &[Point], antenna: &AntennaShape) -> bool {
    let origin = Pose::new(0.0, 0.0, 0.0);
    local.iter().any(|&p| antenna.contains_local(origin.to_local(p)))
}

/// Buffers one [`predict`] reuses from tentacle to tentacle.
#[derive(Default)]
struct Scratch {
    /// Points the antenna may hold, with the samples at which it may.
    pending: Vec<(Point, (u32, u32))>,
}

/// Index of the first sample at which the grid's body holds a point (the
/// sample count when none does); with `pending`, also keeps the points the
/// antenna may hold and where.
fn swept_body_hit(local: &[Point], sw: &Swept, mut pending: Option<&mut Vec<(Point, (u32, u32))>>) -> usize {
    let body = &sw.body;
    let mut hit = sw.frames.len();
    for &p in local {
        if let Some(pending) = pending.as_deref_mut() {
            let range = sw.antenna_grid.range(p);
            if range.0 <= range.1 {
                pending.push((p, range));
            }
        }
        // Only samples before the first hit so far can lower it.
        let (lo, hi) = sw.body_grid.range(p);
        let end = (hi as usize + 1).min(hit);
        for i in lo as usize..end {
            if body.contains_local(sw.frames[i].to_local(p)) {
                hit = i;
                break;
            }
        }
    }
    hit
}

/// [`predict_local`] on a tentacle's swept region; `held_at_start` says
/// whether the antenna holds a point at the car.
fn predict_swept(
    local: &[Point],
    sw: &Swept,
    spacing: f64,
    length: f64,
    held_at_start: bool,
    scratch: &mut Scratch,
) -> TentaclePrediction {
    scratch.pending.clear();
    let pending = held_at_start.then_some(&mut scratch.pending);
    let hit = swept_body_hit(local, sw, pending);
    let free_length = free_of(hit, sw.frames.len(), spacing, length);
    if !held_at_start {
        return TentaclePrediction {
            free_length,
            clear_distance: Some(0.0),
        };
    }
    // The first sample before the body's hit at which the antenna holds no
    // point. The point that held at the last sample likely holds at this
    // one, so it is tried first; only when it fails are the others tried.
    let pending = &scratch.pending;
    let holds = |k: usize, i: usize| {
        let (p, (lo, hi)) = pending[k];
        (lo as usize..=hi as usize).contains(&i) && sw.antenna.contains_local(sw.frames[i].to_local(p))
    };
    let mut holder = None;
    for i in 0..hit {
        if holder.is_some_and(|k| holds(k, i)) {
            continue;
        }
        holder = (0..pending.len()).find(|&k| holds(k, i));
        if holder.is_none() {
            return TentaclePrediction {
                free_length,
                clear_distance: Some(spacing * (i + 1) as f64),
            };
        }
    }
    TentaclePrediction {
        free_length,
        clear_distance: None,
    }
}

/// [`predict_local`] by the samples each point's polar coordinates allow.
fn predict_circle(
    local: &[Point],
    tentacle: &Tentacle,
    spacing: f64,
    length: f64,
    antenna: &AntennaShape,
    body: &Body,
) -> TentaclePrediction {
    let samples = &tentacle.samples;
    let circle = Circle::new(tentacle, spacing, samples.len());
    let hit = first_body_hit(local, tentacle, &circle, body);
    let free_length = free_of(hit, samples.len(), spacing, length);
    if !antenna_holds_any(local, antenna) {
        return TentaclePrediction {
            free_length,
            clear_distance: Some(0.0),
        };
    }
    // Which samples before the body's hit still hold a point in the antenna.
    let (ay0, ay1) = antenna_y_range(antenna);
    let mut ranges = [(0usize, 0usize); 4];
    let mut held = alloc::vec![false; hit];
    let mut frames = Frames::new(samples);
    for &p in local {
        let count = circle.candidates(p, ay0, ay1, &mut ranges);
        for &(i0, i1) in &ranges[..count] {
            for (i, h) in held.iter_mut().enumerate().take((i1 + 1).min(hit)).skip(i0) {
                if !*h && antenna.contains_local(frames.sample_local(i, p)) {
                    *h = true;
                }
            }
        }
    }
    TentaclePrediction {
        free_length,
        clear_distance: held.iter().position(|h| !h).map(|i| spacing * (i + 1) as f64),
    }
}

/// The y-extent of an antenna in the car frame.
fn antenna_y_range(shape: &AntennaShape) -> (f64, f64) {
    match *shape {
        AntennaShape::FrontHalfDisc { radius } => (-radius, radius),
        AntennaShape::Rectangle { y_min, y_max, .. } => (y_min, y_max),
    }
}

fn antenna_reach(shape: &AntennaShape) -> f64 {
    match *shape {
        AntennaShape::FrontHalfDisc { radius } => radius,
        AntennaShape::Rectangle {
            x_min,
            x_max,
            y_min,
            y_max,
        } => {
            let (x, y) = (x_min.abs().max(x_max.abs()), y_min.abs().max(y_max.abs()));
            libm::sqrt(x * x + y * y)
        }
    }
}
