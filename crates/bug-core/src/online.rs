//! Online sensing: the car starts knowing nothing and plans on the map it
//! builds from its own scans (the patent's map "built in real time from a
//! sensor", claim 1 and \[0041\]).
//!
//! Entry point: [`OnlineMap`], switched on with
//! [`Simulation::with_online`](crate::sim::Simulation::with_online). The true
//! map is used only by the sensor and the collision block. Each cycle the
//! simulated scan is fused into a [`LogOddsGrid`] with the geometry of the
//! true map plus a one-cell ring outside it (so the map border, which the
//! sensor sees as a wall, can be remembered too). The decision half of the
//! loop does not get the raw scan but a perception cast on the built map:
//! the sensor's own rays (same field of view, range and spacing), each
//! stopping at the first cell the built map holds occupied, give the ranges
//! and points; rays at the same spacing round the rest of the circle add
//! the remembered obstacle points outside the field of view (points only,
//! so the ranges keep the sensor's geometry). Unknown cells count as free
//! (the usual free-space assumption).
//!
//! Cost control: the built map and the perception are refreshed when the
//! car has moved at least half a cell or turned at least half a ray spacing
//! since the last refresh (and on the first cycle). In between the car acts
//! on the last perception; its obstacle points are world points, so they
//! stay exact, and nothing new can come into view from that small a move.

use alloc::vec::Vec;
use core::f64::consts::PI;

use crate::geom::{Pose, distance, heading_vector, wrap_angle};
use crate::map::OccupancyGrid;
use crate::mapping::{LogOddsGrid, LogOddsParams, MappingError};
use crate::maxrange::{Scan, SensorSpec};

/// The map the car builds as it drives, and what it perceives from it.
#[derive(Debug, Clone, PartialEq)]
pub struct OnlineMap {
    known: LogOddsGrid,
    perceived: Scan,
    refreshed_at: Option<Pose>,
    refresh_distance: f64,
    refresh_angle: f64,
    rays: usize,
    ring: u32,
}

impl OnlineMap {
    /// An empty built map with the geometry of `truth`, for a car carrying
    /// `sensor`.
    pub fn new(truth: &OccupancyGrid, sensor: &SensorSpec) -> Result<Self, MappingError> {
        let ring = 1;
        let rays = if sensor.resolution > 0.0 {
            libm::round(2.0 * PI / sensor.resolution).max(1.0) as usize
        } else {
            1
        };
        Ok(Self {
            known: LogOddsGrid::like(truth, ring, LogOddsParams::default())?,
            perceived: Scan::default(),
            refreshed_at: None,
            refresh_distance: truth.cell_size() / 2.0,
            refresh_angle: sensor.resolution / 2.0,
            rays,
            ring,
        })
    }

    /// Fuses `scan` (taken on the true map) when the car has moved or turned
    /// enough since the last refresh, and returns the perception for this
    /// cycle: a full circle of rays cast on the built map.
    pub fn sense(&mut self, scan: &Scan, sensor: &SensorSpec) -> &Scan {
        let pose = scan.pose;
        let due = self.refreshed_at.is_none_or(|last| {
            distance(last.position(), pose.position()) >= self.refresh_distance
                || libm::fabs(wrap_angle(pose.theta - last.theta)) >= self.refresh_angle
        });
        if due {
            self.known.insert_scan(scan, 1.0);
            self.perceived = self.perceive(pose, sensor);
            self.refreshed_at = Some(pose);
        }
        &self.perceived
    }

    /// The sensor's rays cast on the built map (ranges and points), then
    /// the rest of the circle at the same spacing (points only: what the car
    /// remembers outside its field of view).
    fn perceive(&self, pose: Pose, sensor: &SensorSpec) -> Scan {
        let in_view = sensor.ray_count();
        let angle_min = sensor.angle_min();
        let mut ranges = Vec::with_capacity(in_view);
        let mut points = Vec::new();
        for k in 0..self.rays.max(in_view) {
            let dir = heading_vector(pose.theta + angle_min + sensor.resolution * k as f64);
            let hit = self.known.cast(pose.position(), dir, sensor.range);
            if let Some(d) = hit {
                points.push(pose.position() + dir * d);
            }
            if k < in_view {
                ranges.push(hit.unwrap_or(sensor.range));
            }
        }
        Scan {
            pose,
            angle_min,
            angle_increment: sensor.resolution,
            max_range: sensor.range,
            ranges,
            points,
        }
    }

    /// The perception of the last refresh.
    pub fn perceived(&self) -> &Scan {
        &self.perceived
    }

    /// The built map (with its one-cell ring outside the true map).
    pub fn known(&self) -> &LogOddsGrid {
        &self.known
    }

    /// Share of the true map's cells some beam has crossed or ended in, in
    /// [0, 1] (the ring outside the map is not counted).
    pub fn revealed_share(&self) -> f64 {
        let ring = i64::from(self.ring);
        let (w, h) = (
            i64::from(self.known.width()) - 2 * ring,
            i64::from(self.known.height()) - 2 * ring,
        );
        let mut seen = 0usize;
        for r in ring..ring + h {
            for c in ring..ring + w {
                if self.known.index(c, r).is_some_and(|i| self.known.is_observed(i)) {
                    seen += 1;
                }
            }
        }
        seen as f64 / (w * h) as f64
    }

    /// The built map cropped to the true map's extent as an
    /// [`OccupancyGrid`]; unknown cells are obstacles when
    /// `unknown_is_obstacle`.
    pub fn known_grid(&self, unknown_is_obstacle: bool) -> Result<OccupancyGrid, MappingError> {
        let ring = i64::from(self.ring);
        let full = self.known.to_occupancy_grid(unknown_is_obstacle)?;
        let (w, h) = (self.known.width() - 2 * self.ring, self.known.height() - 2 * self.ring);
        let mut cells = Vec::with_capacity(w as usize * h as usize);
        for r in 0..i64::from(h) {
            for c in 0..i64::from(w) {
                cells.push(full.is_occupied(c + ring, r + ring));
            }
        }
        let s = self.known.cell_size();
        let origin = self.known.origin() + crate::geom::Vector::new(s, s) * f64::from(self.ring);
        Ok(OccupancyGrid::from_cells(w, h, s, origin, cells)?)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::{Point, Vector};
    use crate::maxrange::scan;

    fn spec() -> SensorSpec {
        SensorSpec {
            range: 40.0,
            fov: PI,
            resolution: PI / 180.0,
            noise: 0.0,
        }
    }

    #[test]
    fn perception_remembers_what_left_the_field_of_view() {
        let map = OccupancyGrid::from_text(&[
            "..............................",
            "..............................",
            ".....#........................",
            ".....#..................#.....",
            ".....#..................#.....",
            ".....#..................#.....",
            "..............................",
            "..............................",
        ])
        .expect("map");
        let sensor = spec();
        let mut online = OnlineMap::new(&map, &sensor).expect("online");
        // Facing +x from the middle: the right wall is in view, the left is not.
        let east = Pose::new(15.5, 4.5, 0.0);
        let seen = online.sense(&scan(&east, &sensor, &map, None), &sensor).clone();
        assert!(seen.points.iter().any(|p| p.x >= 24.0 && p.x < 25.5));
        assert!(
            !seen.points.iter().any(|p| p.x < 10.0),
            "the left wall is behind the car"
        );
        // Turn around: now both walls are known, though the right is behind.
        let west = Pose::new(15.5, 4.5, PI);
        let both = online.sense(&scan(&west, &sensor, &map, None), &sensor).clone();
        assert!(both.points.iter().any(|p| (p.x - 6.0).abs() < 1e-9));
        assert!(both.points.iter().any(|p| (p.x - 24.0).abs() < 1e-9), "remembered");
        // Every perceived point lies on an obstacle cell's boundary.
        for p in &both.points {
            let probe = *p + (*p - west.position()).normalize() * 1e-6;
            assert!(map.is_occupied_at(probe), "{p:?} is not on an obstacle");
        }
        // Ranges keep the sensor's geometry; memory adds points only.
        assert_eq!((both.ranges.len(), both.angle_min), (181, -PI / 2.0));
    }

    #[test]
    fn small_moves_reuse_the_last_perception() {
        let map = OccupancyGrid::new(20, 10, 1.0, Vector::zeros()).expect("map");
        let sensor = spec();
        let mut online = OnlineMap::new(&map, &sensor).expect("online");
        let a = Pose::new(5.5, 5.5, 0.0);
        let first = online.sense(&scan(&a, &sensor, &map, None), &sensor).pose;
        let b = Pose::new(5.7, 5.5, 0.001);
        assert_eq!(online.sense(&scan(&b, &sensor, &map, None), &sensor).pose, first);
        let c = Pose::new(6.1, 5.5, 0.0);
        assert_eq!(online.sense(&scan(&c, &sensor, &map, None), &sensor).pose, c);
        // The border, a wall to the sensor, is remembered in the ring.
        assert!(online.perceived().points.iter().any(|p| (p.x - 20.0).abs() < 1e-9));
    }

    #[test]
    fn revealed_share_counts_only_the_map() {
        let map = OccupancyGrid::new(10, 10, 1.0, Vector::zeros()).expect("map");
        let sensor = SensorSpec {
            fov: 2.0 * PI,
            ..spec()
        };
        let mut online = OnlineMap::new(&map, &sensor).expect("online");
        assert_eq!(online.revealed_share(), 0.0);
        online.sense(&scan(&Pose::new(5.0, 5.0, 0.0), &sensor, &map, None), &sensor);
        assert_eq!(online.revealed_share(), 1.0);
        let known = online.known_grid(false).expect("grid");
        assert_eq!(
            (known.width(), known.height(), known.origin()),
            (10, 10, Vector::zeros())
        );
        assert!(known.cells().iter().all(|&o| !o));
        assert!(!known.is_occupied_at(Point::new(9.5, 9.5)));
    }

    #[cfg(feature = "std")]
    fn default_map() -> OccupancyGrid {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../maps/default.png");
        crate::io::load_image_map(std::path::Path::new(path)).expect("maps/default.png")
    }

    #[cfg(feature = "std")]
    fn run_online(kind: crate::params::AlgorithmKind, start: Pose, goal: Point) -> crate::sim::Report {
        use crate::params::{Params, Scenario};
        let params = Params {
            step: 1.0,
            ..Params::default()
        };
        let scenario = Scenario::new(default_map(), start, goal, params, kind);
        let mut sim = crate::sim::Simulation::new(scenario)
            .expect("scenario")
            .with_online()
            .expect("online");
        let report = sim.run();
        let known = sim.online().expect("online").known_grid(false).expect("grid");
        // Everything the car learnt is true: no built obstacle on free ground.
        for (i, (&k, &t)) in known.cells().iter().zip(sim.map().cells()).enumerate() {
            assert!(!k || t, "cell {i} built as obstacle but free");
        }
        std::eprintln!(
            "online {} on default.png: {} after {} steps, path {:.1}, revealed {:.3}",
            report.algorithm,
            report.outcome.name(),
            report.steps,
            report.path_length,
            report.revealed.unwrap_or(f64::NAN)
        );
        report
    }

    #[cfg(feature = "std")]
    #[test]
    fn online_go_to_goal_reveals_part_of_the_default_map() {
        use crate::action::Outcome;
        use crate::params::AlgorithmKind;
        let r = run_online(
            AlgorithmKind::GoToGoal,
            Pose::new(60.0, 290.0, 0.0),
            Point::new(340.0, 290.0),
        );
        assert_eq!(r.outcome, Outcome::Goal);
        let revealed = r.revealed.expect("online report");
        // A 180° sensor of range 150 driven 280 along y = 290 sees at most
        // a 580 × 260 band of the 640 × 400 map; walls hide part of it.
        assert!(
            revealed > 0.2 && revealed < 580.0 * 260.0 / (640.0 * 400.0),
            "{revealed}"
        );
    }

    #[cfg(feature = "std")]
    #[test]
    fn online_bug_algorithms_reach_the_goal_on_the_default_map() {
        use crate::action::Outcome;
        use crate::params::AlgorithmKind;
        // The patent's default scenario: through the box and past the
        // bracket-shaped trap to (400, 200).
        let bugs: Vec<_> = AlgorithmKind::ALL
            .iter()
            .copied()
            .filter(|&k| k != AlgorithmKind::GoToGoal)
            .collect();
        for kind in bugs {
            let r = run_online(kind, Pose::new(120.0, 200.0, 0.0), Point::new(400.0, 200.0));
            assert_eq!(r.outcome, Outcome::Goal, "{}", r.algorithm);
            let revealed = r.revealed.expect("online report");
            assert!(revealed > 0.0 && revealed < 1.0, "{revealed}");
        }
    }
}
