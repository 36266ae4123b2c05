//! Virtual antenna block (虚拟触角探测): regions ahead of the car that report
//! whether sensed obstacle points lie inside them.
//!
//! Entry points: [`AntennaShape`], [`Antenna`], [`detect`], [`AntennaReading`].
//! Shapes live in the car frame (x forward, y left, origin at the reference
//! point). Polyline Bug uses two front half-discs (Dscs, Dscb) and a front
//! rectangle with its two halves; arc Bug uses two front rectangles
//! (Drecs, Drecb).

use alloc::vec::Vec;
use core::f64::consts::PI;

use crate::collision::Body;
use crate::geom::{Point, Pose};

/// An antenna region in the car frame.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum AntennaShape {
    /// The half-disc of `radius` ahead of the reference point (x ≥ 0).
    FrontHalfDisc {
        /// Radius from the reference point.
        radius: f64,
    },
    /// The rectangle x ∈ [x_min, x_max], y ∈ [y_min, y_max].
    Rectangle {
        /// Rear edge (along the heading).
        x_min: f64,
        /// Front edge.
        x_max: f64,
        /// Right edge.
        y_min: f64,
        /// Left edge.
        y_max: f64,
    },
}

impl AntennaShape {
    /// A rectangle from the reference point forward, `length` long and
    /// `width` wide, centred on the heading.
    pub fn front_rectangle(length: f64, width: f64) -> Self {
        AntennaShape::Rectangle {
            x_min: 0.0,
            x_max: length,
            y_min: -width / 2.0,
            y_max: width / 2.0,
        }
    }

    /// Whether a car-frame point lies in the region (boundary included).
    pub fn contains_local(&self, p: Point) -> bool {
        match *self {
            AntennaShape::FrontHalfDisc { radius } => p.x >= 0.0 && p.x * p.x + p.y * p.y <= radius * radius,
            AntennaShape::Rectangle {
                x_min,
                x_max,
                y_min,
                y_max,
            } => p.x >= x_min && p.x <= x_max && p.y >= y_min && p.y <= y_max,
        }
    }

    /// The outline in the car frame, as a closed polygon (half-discs with 24
    /// segments on the arc).
    pub fn outline_local(&self) -> Vec<Point> {
        match *self {
            AntennaShape::FrontHalfDisc { radius } => {
                let mut pts = Vec::with_capacity(26);
                pts.push(Point::new(0.0, 0.0));
                for k in 0..=24 {
                    let a = -PI / 2.0 + PI * f64::from(k) / 24.0;
                    pts.push(Point::new(radius * libm::cos(a), radius * libm::sin(a)));
                }
                pts
            }
            AntennaShape::Rectangle {
                x_min,
                x_max,
                y_min,
                y_max,
            } => alloc::vec![
                Point::new(x_min, y_min),
                Point::new(x_max, y_min),
                Point::new(x_max, y_max),
                Point::new(x_min, y_max),
            ],
        }
    }
}

/// A named antenna.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Antenna {
    /// Short name, as in the patent (`Dscs`, `Dscb`, `Drecs`, ...).
    pub name: &'static str,
    /// Its region.
    pub shape: AntennaShape,
}

/// What one antenna reports for one cycle (its state flag and distance).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AntennaReading {
    /// True when at least one sensed obstacle point lies inside.
    pub hit: bool,
    /// Distance from the body rectangle to the nearest point inside
    /// (`f64::INFINITY` when none).
    pub nearest_distance: f64,
    /// That nearest point, in the world frame.
    pub nearest_point: Option<Point>,
    /// That nearest point, in the car frame (y > 0: left of the heading).
    pub nearest_local: Option<Point>,
    /// How many sensed points lie inside.
    pub count: u32,
    /// How many of them lie left of the heading (y > 0).
    pub left_count: u32,
}

impl AntennaReading {
    /// A reading with nothing inside.
    pub const CLEAR: AntennaReading = AntennaReading {
        hit: false,
        nearest_distance: f64::INFINITY,
        nearest_point: None,
        nearest_local: None,
        count: 0,
        left_count: 0,
    };
}

/// Reads every antenna against the sensed obstacle points (world frame).
pub fn detect(pose: &Pose, points: &[Point], antennae: &[Antenna], body: &Body) -> Vec<AntennaReading> {
    let mut out = alloc::vec![AntennaReading::CLEAR; antennae.len()];
    // `Pose::to_local` with the pose's sine and cosine taken once, not per
    // point: the same arithmetic, so the same bits.
    let (s, c) = (libm::sin(pose.theta), libm::cos(pose.theta));
    for &p in points {
        let (dx, dy) = (p.x - pose.x, p.y - pose.y);
        let local = Point::new(c * dx + s * dy, -s * dx + c * dy);
        for (reading, antenna) in out.iter_mut().zip(antennae) {
            if !antenna.shape.contains_local(local) {
                continue;
            }
            reading.hit = true;
            reading.count += 1;
            if local.y > 0.0 {
                reading.left_count += 1;
            }
            let d = body.distance_local(local);
            if d < reading.nearest_distance {
                reading.nearest_distance = d;
                reading.nearest_point = Some(p);
                reading.nearest_local = Some(local);
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flags_follow_points_inside_and_outside() {
        let body = Body::new(30.0, 24.0);
        let antennae = [
            Antenna {
                name: "Dscs",
                shape: AntennaShape::FrontHalfDisc { radius: 24.0 },
            },
            Antenna {
                name: "Dscb",
                shape: AntennaShape::FrontHalfDisc { radius: 26.0 },
            },
            Antenna {
                name: "rect",
                shape: AntennaShape::front_rectangle(80.0, 52.0),
            },
        ];
        let pose = Pose::new(100.0, 100.0, PI / 2.0); // heading +Y
        // 25 ahead: outside Dscs (24), inside Dscb (26) and the rectangle.
        let r = detect(&pose, &[Point::new(100.0, 125.0)], &antennae, &body);
        assert_eq!((r[0].hit, r[1].hit, r[2].hit), (false, true, true));
        // Body front is 15 ahead, so the distance to the body is 10.
        assert!((r[1].nearest_distance - 10.0).abs() < 1e-9);
        // Behind the car: in no antenna.
        let r = detect(&pose, &[Point::new(100.0, 90.0)], &antennae, &body);
        assert!(r.iter().all(|a| !a.hit));
        // 20 ahead and 10 to the left (world −X when heading +Y).
        let r = detect(&pose, &[Point::new(90.0, 120.0)], &antennae, &body);
        assert!(r[0].hit && r[0].left_count == 1);
        assert!((r[0].nearest_distance - 5.0).abs() < 1e-9);
    }
}
