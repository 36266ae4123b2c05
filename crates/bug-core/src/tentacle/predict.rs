//! What driving along a tentacle would bring: the free length before the
//! body meets a sensed point, and the arc length until the antenna clears.
//!
//! Entry points: [`predict`], [`predict_local`], [`free_length_local`] and
//! the [`TentaclePrediction`] they give.
//!
//! Speed: a point can only enter the body (or antenna) at a few samples.
//! [`predict`] builds its set's swept regions once (`swept.rs`: car-frame
//! grids whose cells name those samples for every tentacle) and keeps
//! them with the tentacles; without them (another body, a one-off arc)
//! the point's polar coordinates about the turning centre name them
//! (`circle.rs`). Either way the names are a superset and the tests on
//! them the exact rectangle tests on the stored sample poses, so the
//! predictions are bit for bit those of testing every sample against every
//! point.

use alloc::vec::Vec;

use super::circle::{Circle, Frames, first_body_hit};
use super::swept::{SampleFrame, Swept};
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
    if let Some(sw) = set.swept(body, antenna) {
        return predict_all(&local, sw, set.spacing, set.length, held_at_start);
    }
    set.tentacles
        .iter()
        .map(|t| predict_one(&local, t, set.spacing, set.length, antenna, body, held_at_start))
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
    predict_one(
        local,
        tentacle,
        spacing,
        length,
        antenna,
        body,
        antenna_holds_any(local, antenna),
    )
}

/// The arc length `body` can drive along `tentacle` (samples `spacing`
/// apart, `length` long) before it holds one of the car-frame points: the
/// [`TentaclePrediction::free_length`] alone, without the antenna.
pub fn free_length_local(local: &[Point], tentacle: &Tentacle, spacing: f64, length: f64, body: &Body) -> f64 {
    let n = tentacle.samples.len();
    let hit = match tentacle.swept_for(body, None) {
        Some((sw, k)) => body_hit_of(local, sw, k),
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
    // `Pose::to_local` of (0, 0, 0) with its sine and cosine taken once.
    let (s, c) = (libm::sin(0.0), libm::cos(0.0));
    local.iter().any(|&p| {
        let (dx, dy) = (p.x - 0.0, p.y - 0.0);
        antenna.contains_local(Point::new(c * dx + s * dy, -s * dx + c * dy))
    })
}

/// The first sample in `lo..end` at which `body` holds `p`.
fn first_holding(frames: &[SampleFrame], body: &Body, p: Point, lo: usize, end: usize) -> Option<usize> {
    (lo..end.min(frames.len())).find(|&i| body.contains_local(frames[i].to_local(p)))
}

/// Tentacle `k`'s first sample at which the body of `sw` holds a point
/// (its sample count when none does).
fn body_hit_of(local: &[Point], sw: &Swept, k: usize) -> usize {
    let frames = sw.frames(k);
    let mut hit = frames.len();
    for &p in local {
        // Only samples before the first hit so far can lower it.
        let (lo, hi) = sw.body_grid.range(p, k);
        if let Some(i) = first_holding(frames, &sw.body, p, lo.into(), (usize::from(hi) + 1).min(hit)) {
            hit = i;
        }
    }
    hit
}

/// The first sample before `hit` at which the antenna of `sw` holds none
/// of the `pending` points of tentacle `k` (each with the sample range at
/// which it may be held). The point that held at the last sample likely
/// holds at this one, so it is tried first; only when it fails are the
/// others tried.
fn first_clear(pending: &[(Point, (u16, u16))], sw: &Swept, k: usize, hit: usize) -> Option<usize> {
    let frames = sw.frames(k);
    let holds = |j: usize, i: usize| {
        let (p, (lo, hi)) = pending[j];
        (usize::from(lo)..=usize::from(hi)).contains(&i) && sw.antenna.contains_local(frames[i].to_local(p))
    };
    let mut holder = None;
    for i in 0..hit.min(frames.len()) {
        if holder.is_some_and(|j| holds(j, i)) {
            continue;
        }
        holder = (0..pending.len()).find(|&j| holds(j, i));
        if holder.is_none() {
            return Some(i);
        }
    }
    None
}

/// The prediction from tentacle `k`'s body hit and the pending antenna
/// points (`None`: the antenna holds nothing at the car).
fn prediction(
    sw: &Swept,
    k: usize,
    hit: usize,
    pending: Option<&[(Point, (u16, u16))]>,
    spacing: f64,
    length: f64,
) -> TentaclePrediction {
    let n = sw.frames(k).len();
    let clear = match pending {
        None => Some(0),
        Some(pending) => first_clear(pending, sw, k, hit).map(|i| i + 1),
    };
    TentaclePrediction {
        free_length: free_of(hit, n, spacing, length),
        clear_distance: clear.map(|i| spacing * i as f64),
    }
}

/// Every tentacle of `sw` at once: one grid cell per point names each
/// tentacle's candidate samples.
fn predict_all(local: &[Point], sw: &Swept, spacing: f64, length: f64, held_at_start: bool) -> Vec<TentaclePrediction> {
    let count = sw.tentacles();
    let mut hits: Vec<usize> = (0..count).map(|k| sw.frames(k).len()).collect();
    for &p in local {
        let Some(cell) = sw.body_grid.cell(p) else { continue };
        for (k, (&(lo, hi), hit)) in cell.iter().zip(hits.iter_mut()).enumerate() {
            // Only samples before the first hit so far can lower it.
            let end = (usize::from(hi) + 1).min(*hit);
            if usize::from(lo) < end
                && let Some(i) = first_holding(sw.frames(k), &sw.body, p, lo.into(), end)
            {
                *hit = i;
            }
        }
    }
    let mut pending: Vec<Vec<(Point, (u16, u16))>> = Vec::new();
    if held_at_start {
        pending.resize_with(count, Vec::new);
        for &p in local {
            let Some(cell) = sw.antenna_grid.cell(p) else { continue };
            for ((&(lo, hi), hit), list) in cell.iter().zip(&hits).zip(pending.iter_mut()) {
                if usize::from(lo) <= usize::from(hi).min(hit.saturating_sub(1)) {
                    list.push((p, (lo, hi)));
                }
            }
        }
    }
    (0..count)
        .map(|k| prediction(sw, k, hits[k], pending.get(k).map(Vec::as_slice), spacing, length))
        .collect()
}

/// One tentacle, by its share of the swept regions if it has one for these
/// shapes, else by the samples each point's polar coordinates allow.
fn predict_one(
    local: &[Point],
    tentacle: &Tentacle,
    spacing: f64,
    length: f64,
    antenna: &AntennaShape,
    body: &Body,
    held_at_start: bool,
) -> TentaclePrediction {
    if let Some((sw, k)) = tentacle.swept_for(body, Some(antenna)) {
        let hit = body_hit_of(local, sw, k);
        let pending: Option<Vec<(Point, (u16, u16))>> = held_at_start.then(|| {
            local
                .iter()
                .map(|&p| (p, sw.antenna_grid.range(p, k)))
                .filter(|&(_, (lo, hi))| lo <= hi)
                .collect()
        });
        return prediction(sw, k, hit, pending.as_deref(), spacing, length);
    }
    let samples = &tentacle.samples;
    let circle = Circle::new(tentacle, spacing, samples.len());
    let hit = first_body_hit(local, tentacle, &circle, body);
    let free_length = free_of(hit, samples.len(), spacing, length);
    if !held_at_start {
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
