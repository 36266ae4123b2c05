//! The distances Polyline Bug reads off the sensed points along a heading:
//! the free distance F of the boundary following, the free corridor of the
//! body (is T in sight?), and how far go-to-goal drives to its next hit
//! point. Car frame: x ahead, y left, origin at the body centre.

use alloc::vec::Vec;

use super::{PASS_MARGIN, ROTATE_MARGIN};
use crate::geom::{Point, Pose};
use crate::params::Params;

/// The sizes the distances depend on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reach {
    /// Dscs radius r_s.
    pub inner_radius: f64,
    /// Dscb radius r_b.
    pub outer_radius: f64,
    /// Half-width of the strip F is measured in (`rect_width` / 2).
    pub strip_half_width: f64,
    /// Half the body length: the body's front edge.
    pub half_length: f64,
    /// Half-width of the corridor a straight run needs (body + `PASS_MARGIN`).
    pub pass_half_width: f64,
    /// Clearance a place to turn needs (half-diagonal + `ROTATE_MARGIN`).
    pub turn_radius: f64,
    /// Sensor range.
    pub sensor_range: f64,
}

impl Reach {
    /// The distances for `params`.
    pub fn from_params(params: &Params) -> Self {
        let body = params.body();
        Self {
            inner_radius: params.small_arc_radius,
            outer_radius: params.large_arc_radius,
            strip_half_width: params.rect_width / 2.0,
            half_length: body.length / 2.0,
            pass_half_width: body.width / 2.0 + PASS_MARGIN,
            turn_radius: body.half_diagonal() + ROTATE_MARGIN,
            sensor_range: params.sensor_range,
        }
    }

    /// Distance the inner antenna can be pushed ahead before it contains a
    /// point of the strip; with `corridor_only`, counting only the points
    /// in the body's corridor (obstacles in the way, not beside it).
    fn inner_sweep(&self, f: &Frame, points: impl Iterator<Item = Point>, corridor_only: bool) -> f64 {
        let r = self.inner_radius;
        let reach = if corridor_only {
            self.pass_half_width.min(r)
        } else {
            self.strip_half_width.min(r)
        };
        let mut free = (self.sensor_range - r).max(0.0);
        for p in points {
            let l = f.local(p);
            if l.x >= 0.0 && libm::fabs(l.y) <= reach {
                free = free.min((l.x - libm::sqrt(r * r - l.y * l.y)).max(0.0));
            }
        }
        free
    }

    /// F: how far the car can drive ahead before Dscs touches any point of
    /// the strip, capped at `sensor_range − r_s` (the depth to which an
    /// empty strip is known to be empty).
    pub fn free_distance(&self, pose: &Pose, points: &[Point]) -> f64 {
        self.inner_sweep(&Frame::new(pose), points.iter().copied(), false)
    }

    /// F of the boundary following: how far the car can drive ahead before
    /// Dscs touches a point in the body's corridor (`PASS_MARGIN` each
    /// side), capped as [`Reach::free_distance`]. Points beside the
    /// corridor (the jambs of a doorway the body fits through) do not count.
    pub fn corridor_free_distance(&self, pose: &Pose, points: &[Point]) -> f64 {
        self.inner_sweep(&Frame::new(pose), points.iter().copied(), true)
    }

    /// Whether Dscb holds a point of the body's corridor.
    pub fn outer_in_corridor(&self, pose: &Pose, points: &[Point]) -> bool {
        let (r, hw) = (self.outer_radius, self.pass_half_width);
        let f = Frame::new(pose);
        points.iter().any(|&p| {
            let l = f.local(p);
            l.x >= 0.0 && libm::fabs(l.y) <= hw && l.x * l.x + l.y * l.y <= r * r
        })
    }

    /// How far the body, with `PASS_MARGIN` each side, can drive ahead
    /// before it meets a point, capped where the corridor leaves the sensor
    /// range: the way is free to T when this is at least d(X, T).
    pub fn pass_distance(&self, pose: &Pose, points: &[Point]) -> f64 {
        self.pass_within(&Frame::new(pose), points.iter().copied())
    }

    /// [`Reach::pass_distance`] in frame `f`, over `points` in any order.
    pub(super) fn pass_within(&self, f: &Frame, points: impl Iterator<Item = Point>) -> f64 {
        let (hw, front) = (self.pass_half_width, self.half_length + PASS_MARGIN);
        let mut free = self.pass_cap();
        for p in points {
            let l = f.local(p);
            if l.x >= 0.0 && libm::fabs(l.y) <= hw {
                free = free.min((l.x - front).max(0.0));
            }
        }
        free
    }

    /// The most [`Reach::pass_distance`] can be: where the body's corridor
    /// leaves the sensor range.
    pub fn pass_cap(&self) -> f64 {
        let (hw, front) = (self.pass_half_width, self.half_length + PASS_MARGIN);
        (libm::sqrt((self.sensor_range * self.sensor_range - hw * hw).max(0.0)) - front).max(0.0)
    }

    /// How far go-to-goal drives before its hit point: to the farthest place
    /// ahead where the car can turn (no point within `turn_radius`) that
    /// comes before Dscs touches an obstacle in the way. Side contacts on
    /// the way (the walls of a gap the body fits through) do not stop it.
    /// `points` should include remembered ones beside and behind the car.
    /// 0 when no such place exists.
    pub fn go_distance(&self, pose: &Pose, points: &[Point]) -> f64 {
        self.go_within(&Frame::new(pose), points.iter().copied())
    }

    /// [`Reach::go_distance`] in frame `f`, over `points` in the order the
    /// caller would list them.
    pub(super) fn go_within(&self, f: &Frame, points: impl Iterator<Item = Point> + Clone) -> f64 {
        let front = self.inner_sweep(f, points.clone(), true);
        let rr = self.turn_radius;
        // Each point within `rr` of the heading line forbids the stops
        // closer to it than `rr`: an open interval of distances ahead.
        let mut forbidden: Vec<(f64, f64)> = points
            .filter_map(|p| {
                let l = f.local(p);
                let half = rr * rr - l.y * l.y;
                (half > 0.0).then(|| {
                    let c = libm::sqrt(half);
                    (l.x - c, l.x + c)
                })
            })
            .filter(|&(lo, hi)| hi > 0.0 && lo < front)
            .collect();
        // The largest s ≤ front in no interval: walk down from `front`
        // through the intervals by decreasing upper end.
        forbidden.sort_by(|a, b| b.1.total_cmp(&a.1));
        let mut s = front;
        for (lo, hi) in forbidden {
            if hi <= s {
                break;
            }
            if lo < s {
                s = lo;
            }
        }
        s.max(0.0)
    }
}

/// A pose with its heading's sine and cosine taken once, so that
/// [`Frame::local`] is [`Pose::to_local`] to the bit without two libm calls
/// per point (they were most of Polyline Bug's cycle).
#[derive(Debug, Clone, Copy)]
pub(super) struct Frame {
    x: f64,
    y: f64,
    sin: f64,
    cos: f64,
}

impl Frame {
    /// The frame of `pose`.
    pub(super) fn new(pose: &Pose) -> Self {
        Self {
            x: pose.x,
            y: pose.y,
            sin: libm::sin(pose.theta),
            cos: libm::cos(pose.theta),
        }
    }

    /// `p` in the frame, with the arithmetic of [`Pose::to_local`].
    #[inline]
    pub(super) fn local(&self, p: Point) -> Point {
        let dx = p.x - self.x;
        let dy = p.y - self.y;
        Point::new(self.cos * dx + self.sin * dy, -self.sin * dx + self.cos * dy)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use core::f64::consts::PI;

    fn reach() -> Reach {
        Reach::from_params(&Params::default())
    }

    #[test]
    fn free_distance_pushes_the_inner_half_disc_to_the_first_point() {
        let pose = Pose::new(10.0, 10.0, PI / 2.0); // heading +Y
        let r = reach();
        // Dead ahead at 50: Dscs (24) reaches it after 26.
        assert!((r.free_distance(&pose, &[Point::new(10.0, 60.0)]) - 26.0).abs() < 1e-12);
        // 40 ahead and 14.4 to the right (world +X): √(24² − 14.4²) = 19.2,
        // so 40 − 19.2 = 20.8.
        assert!((r.free_distance(&pose, &[Point::new(24.4, 50.0)]) - 20.8).abs() < 1e-9);
        // 25 to the side is outside the antenna's sweep; behind never counts.
        let out = [Point::new(-15.0, 40.0), Point::new(10.0, 0.0)];
        assert_eq!(r.free_distance(&pose, &out), 126.0);
        // Inside Dscs already: no free distance.
        assert_eq!(r.free_distance(&pose, &[Point::new(10.0, 30.0)]), 0.0);
    }

    #[test]
    fn the_following_counts_only_the_body_corridor() {
        let pose = Pose::new(0.0, 0.0, 0.0);
        let r = reach();
        // A jamb 20 to the side, 30 ahead: inside the strip (26), so F
        // stops where Dscs meets it, 30 − √(24² − 20²); outside the body's
        // corridor (12 + 2), so the following's F ignores it (the cap,
        // 150 − 24).
        let jamb = [Point::new(30.0, 20.0)];
        let strip = 30.0 - (24.0f64 * 24.0 - 400.0).sqrt();
        assert!((r.free_distance(&pose, &jamb) - strip).abs() < 1e-12);
        assert_eq!(r.corridor_free_distance(&pose, &jamb), 126.0);
        // 10 to the side is in the corridor: both stop at 30 − √(24² − 10²).
        let inside = [Point::new(30.0, -10.0)];
        let both = 30.0 - (24.0f64 * 24.0 - 100.0).sqrt();
        assert!((r.corridor_free_distance(&pose, &inside) - both).abs() < 1e-12);
        assert!((r.free_distance(&pose, &inside) - both).abs() < 1e-12);
        // Dscb (26): (20, 10) is 22.4 away and in the corridor; (10, 20)
        // is nearer (22.4) but beside it; (25, 10) is 26.9 away.
        assert!(r.outer_in_corridor(&pose, &[Point::new(20.0, 10.0)]));
        assert!(!r.outer_in_corridor(&pose, &[Point::new(10.0, 20.0)]));
        assert!(!r.outer_in_corridor(&pose, &[Point::new(25.0, 10.0)]));
    }

    #[test]
    fn a_frame_maps_points_as_pose_to_local_does_to_the_bit() {
        // Headings all round (and beyond ±π) and points far and near: the
        // frame's one sine and cosine must give Pose::to_local's bits.
        for i in 0..200 {
            let k = f64::from(i);
            let pose = Pose::new(13.7 * k - 900.0, 0.37 * k * k - 50.0, 0.071 * k - 7.0);
            let f = Frame::new(&pose);
            for p in [
                Point::new(0.1 * k, -3.0 * k),
                Point::new(1e3 - k, 0.5),
                Point::new(pose.x, pose.y + 1.0),
            ] {
                let (a, b) = (f.local(p), pose.to_local(p));
                assert_eq!(
                    (a.x.to_bits(), a.y.to_bits()),
                    (b.x.to_bits(), b.y.to_bits()),
                    "{pose:?} {p:?}"
                );
            }
        }
    }

    #[test]
    fn pass_distance_is_the_body_corridor() {
        let pose = Pose::new(0.0, 0.0, 0.0);
        let r = reach();
        // Corridor half-width 12 + 2; body front 15 + 2.
        assert!((r.pass_distance(&pose, &[Point::new(50.0, 13.9)]) - 33.0).abs() < 1e-12);
        assert!(r.pass_distance(&pose, &[Point::new(50.0, 14.1)]) > 130.0);
        // Empty: √(150² − 14²) − 17.
        let cap = (150.0f64 * 150.0 - 196.0).sqrt() - 17.0;
        assert!((r.pass_distance(&pose, &[]) - cap).abs() < 1e-9);
    }

    #[test]
    fn go_distance_passes_a_gap_to_a_place_where_the_car_can_turn() {
        let pose = Pose::new(0.0, 0.0, 0.0);
        let r = reach();
        let rr = r.turn_radius; // 19.21 + 1
        // A wall across the way at x = 100: Dscs touches it after 76.
        let wall: Vec<Point> = (-40..=40).map(|k| Point::new(100.0, f64::from(k))).collect();
        assert!((r.go_distance(&pose, &wall) - 76.0).abs() < 1e-9);
        // Plus the two posts of a gap 36 wide at x = 40 (18 each side): the
        // car may not stop within `rr` of them, and x = 76 is beyond that.
        let mut gap = wall.clone();
        gap.extend([Point::new(40.0, 18.0), Point::new(40.0, -18.0)]);
        assert!((r.go_distance(&pose, &gap) - 76.0).abs() < 1e-9);
        // Posts at x = 70: the stop at 76 is too close to them; the last
        // place to turn comes before them, 70 − √(rr² − 18²).
        let mut late = wall.clone();
        late.extend([Point::new(70.0, 18.0), Point::new(70.0, -18.0)]);
        let expect = 70.0 - (rr * rr - 18.0 * 18.0).sqrt();
        assert!((r.go_distance(&pose, &late) - expect).abs() < 1e-9);
        // Side contacts do not limit it, but F (any Dscs contact) does.
        assert!(r.free_distance(&pose, &gap) < 40.0);
        // A remembered point beside the car forbids every stop before a
        // wall 30 ahead (Dscs touches it after 6): nowhere to turn, 0.
        let near_wall = [Point::new(30.0, 0.0)];
        assert!((r.go_distance(&pose, &near_wall) - 6.0).abs() < 1e-12);
        assert_eq!(r.go_distance(&pose, &[near_wall[0], Point::new(0.0, -15.0)]), 0.0);
    }
}
