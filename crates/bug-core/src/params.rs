//! Run parameters (the patent's Run → parameter settings) and scenarios.
//!
//! Entry points: [`Params`] with the patent's defaults, [`Params::validate`],
//! [`Params::set`] (by documented name, as `bugsim run --set KEY=VALUE`),
//! [`Scenario`] = map + start + goal + parameters + algorithm.

use alloc::string::{String, ToString};
use core::f64::consts::PI;

use crate::collision::{Body, body_collides};
use crate::geom::{Point, Pose, distance};
use crate::map::OccupancyGrid;

/// Every parameter of a run. Units are map units (cells of the patent's
/// 640 × 400 map) unless the name says otherwise.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(default, deny_unknown_fields))]
pub struct Params {
    /// Straight-line distance start → goal when the goal is placed by walk
    /// distance (行走距离); must keep the goal inside the map. Default 280.
    pub walk_distance: f64,
    /// Body length (车身长). Default 30.
    pub car_length: f64,
    /// Body width (车身宽). Default 24.
    pub car_width: f64,
    /// Sensor range (传感器探测范围), also the straight free-walk check. Default 150.
    pub sensor_range: f64,
    /// Sensor field of view in degrees, in (0, 360]. Default 180.
    pub fov_deg: f64,
    /// Angle between two sensor rays in degrees (open in the patent). Default 1.
    pub sensor_resolution_deg: f64,
    /// Standard deviation of Gaussian range noise (0 = exact). Default 0.
    pub range_noise: f64,
    /// Seed of the range-noise generator. Default 0.
    pub noise_seed: u64,
    /// Distance travelled per sensor reading (步长). Default 0.02.
    pub step: f64,
    /// Polyline Bug inner semicircle antenna radius, Dscs. Default 24.
    pub small_arc_radius: f64,
    /// Polyline Bug outer semicircle antenna radius, Dscb. Default 26.
    pub large_arc_radius: f64,
    /// Polyline Bug front rectangle antenna length. Default 80.
    pub rect_length: f64,
    /// Polyline Bug front rectangle antenna width (= large-arc diameter). Default 52.
    pub rect_width: f64,
    /// Tentacle distribution factor ρ: radii grow as R_min·ρ^k. Default 1.3.
    pub rho: f64,
    /// Minimum turning radius of the car-like vehicle. Default 60.
    pub min_turn_radius: f64,
    /// Tentacles on each side (open in the patent). Default 8.
    pub tentacles_per_side: u32,
    /// Arc length of each tentacle (open in the patent). Default 120.
    pub tentacle_length: f64,
    /// Spacing of a tentacle's sample points (open in the patent). Default 2.
    pub tentacle_spacing: f64,
    /// Arc Bug inner rectangular antenna width, Drecs. Default 32.
    pub small_rect_width: f64,
    /// Arc Bug outer rectangular antenna width, Drecb. Default 38.
    pub large_rect_width: f64,
    /// Arc Bug rectangular antennae length, from the body centre. Default 65.
    pub rect_antenna_length: f64,
    /// Straight-phase distance threshold of boundary following. Default 20.
    pub straight_distance: f64,
    /// Approach-turn angle threshold, degrees. Default 90.
    pub approach_angle_deg: f64,
    /// Leave-condition margin: a leave point must be this much closer to T. Default 1.
    pub leave_margin: f64,
    /// The run ends at the goal when the reference point is this close. Default 0.5.
    pub goal_tolerance: f64,
    /// Step limit: the run ends with `step_limit` after this many cycles. Default 2 000 000.
    pub max_steps: u64,
    /// Cycles with an unchanged pose after which a run is `stuck`. Default 50 000.
    pub stuck_steps: u64,
    /// Keep every Nth pose in the trace (1 = all). Default 1.
    pub trace_every: u64,
}

impl Default for Params {
    fn default() -> Self {
        Self {
            walk_distance: 280.0,
            car_length: 30.0,
            car_width: 24.0,
            sensor_range: 150.0,
            fov_deg: 180.0,
            sensor_resolution_deg: 1.0,
            range_noise: 0.0,
            noise_seed: 0,
            step: 0.02,
            small_arc_radius: 24.0,
            large_arc_radius: 26.0,
            rect_length: 80.0,
            rect_width: 52.0,
            rho: 1.3,
            min_turn_radius: 60.0,
            tentacles_per_side: 8,
            tentacle_length: 120.0,
            tentacle_spacing: 2.0,
            small_rect_width: 32.0,
            large_rect_width: 38.0,
            rect_antenna_length: 65.0,
            straight_distance: 20.0,
            approach_angle_deg: 90.0,
            leave_margin: 1.0,
            goal_tolerance: 0.5,
            max_steps: 2_000_000,
            stuck_steps: 50_000,
            trace_every: 1,
        }
    }
}

/// The names accepted by [`Params::set`], in declaration order.
pub const PARAM_NAMES: &[&str] = &[
    "walk_distance",
    "car_length",
    "car_width",
    "sensor_range",
    "fov_deg",
    "sensor_resolution_deg",
    "range_noise",
    "noise_seed",
    "step",
    "small_arc_radius",
    "large_arc_radius",
    "rect_length",
    "rect_width",
    "rho",
    "min_turn_radius",
    "tentacles_per_side",
    "tentacle_length",
    "tentacle_spacing",
    "small_rect_width",
    "large_rect_width",
    "rect_antenna_length",
    "straight_distance",
    "approach_angle_deg",
    "leave_margin",
    "goal_tolerance",
    "max_steps",
    "stuck_steps",
    "trace_every",
];

/// A parameter or scenario that cannot run, naming the field and value.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ParamError {
    /// A value is NaN or infinite.
    #[error("{field} = {value} is not a finite number")]
    NotFinite {
        /// Parameter name.
        field: &'static str,
        /// Its value.
        value: f64,
    },
    /// A value is outside its allowed range.
    #[error("{field} = {value} is out of range: {rule}")]
    OutOfRange {
        /// Parameter name.
        field: &'static str,
        /// Its value.
        value: f64,
        /// The rule it breaks, in words.
        rule: &'static str,
    },
    /// Two antenna sizes are not nested as the patent requires.
    #[error("antennae not nested: {inner} = {inner_value} must be less than {outer} = {outer_value}")]
    NotNested {
        /// The parameter that must be smaller.
        inner: &'static str,
        /// Its value.
        inner_value: f64,
        /// The parameter that must be larger.
        outer: &'static str,
        /// Its value.
        outer_value: f64,
    },
    /// `--set` named no parameter.
    #[error("unknown parameter '{0}' (known: walk_distance, car_length, car_width, step, ...)")]
    UnknownName(String),
    /// `--set` gave a value that does not parse.
    #[error("parameter {field}: '{text}' is not a valid {kind}")]
    BadValue {
        /// Parameter name.
        field: &'static str,
        /// The text given.
        text: String,
        /// What was expected ("number", "whole number").
        kind: &'static str,
    },
    /// The start pose is not finite or its body overlaps an obstacle.
    #[error("start ({x:.2}, {y:.2}) is inside an obstacle or outside the map")]
    StartInObstacle {
        /// Start x.
        x: f64,
        /// Start y.
        y: f64,
    },
    /// The goal lies on an obstacle cell or outside the map.
    #[error("goal ({x:.2}, {y:.2}) is inside an obstacle or outside the map")]
    GoalInObstacle {
        /// Goal x.
        x: f64,
        /// Goal y.
        y: f64,
    },
    /// The start or goal coordinates are not finite.
    #[error("{field} has a coordinate that is not a finite number")]
    NotFinitePoint {
        /// `start` or `goal`.
        field: &'static str,
    },
    /// The goal placed by walk distance falls outside the map.
    #[error("walk_distance = {value} leaves the map: the goal ({x:.2}, {y:.2}) is outside it")]
    WalkLeavesMap {
        /// The walk distance.
        value: f64,
        /// Goal x it gives.
        x: f64,
        /// Goal y it gives.
        y: f64,
    },
}

fn finite(field: &'static str, value: f64) -> Result<f64, ParamError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ParamError::NotFinite { field, value })
    }
}

fn positive(field: &'static str, value: f64) -> Result<(), ParamError> {
    finite(field, value)?;
    if value > 0.0 {
        Ok(())
    } else {
        Err(ParamError::OutOfRange {
            field,
            value,
            rule: "must be greater than 0",
        })
    }
}

fn non_negative(field: &'static str, value: f64) -> Result<(), ParamError> {
    finite(field, value)?;
    if value >= 0.0 {
        Ok(())
    } else {
        Err(ParamError::OutOfRange {
            field,
            value,
            rule: "must not be negative",
        })
    }
}

fn nested(inner: &'static str, a: f64, outer: &'static str, b: f64) -> Result<(), ParamError> {
    if a < b {
        Ok(())
    } else {
        Err(ParamError::NotNested {
            inner,
            inner_value: a,
            outer,
            outer_value: b,
        })
    }
}

fn rule(field: &'static str, value: f64, ok: bool, rule: &'static str) -> Result<(), ParamError> {
    if ok {
        Ok(())
    } else {
        Err(ParamError::OutOfRange { field, value, rule })
    }
}

impl Params {
    /// The car's body rectangle.
    pub fn body(&self) -> Body {
        Body::new(self.car_length, self.car_width)
    }

    /// Largest rotation per cycle, radians: a pure rotation moves no point of
    /// the body farther than one `step` (the body corner is at half the
    /// diagonal from the reference point).
    pub fn turn_per_step(&self) -> f64 {
        self.step / self.body().half_diagonal()
    }

    /// Field of view in radians.
    pub fn fov(&self) -> f64 {
        self.fov_deg * PI / 180.0
    }

    /// Checks every rule a run relies on; the first broken one is returned.
    pub fn validate(&self) -> Result<(), ParamError> {
        for (field, value) in [
            ("walk_distance", self.walk_distance),
            ("car_length", self.car_length),
            ("car_width", self.car_width),
            ("sensor_range", self.sensor_range),
            ("fov_deg", self.fov_deg),
            ("sensor_resolution_deg", self.sensor_resolution_deg),
            ("step", self.step),
            ("small_arc_radius", self.small_arc_radius),
            ("large_arc_radius", self.large_arc_radius),
            ("rect_length", self.rect_length),
            ("rect_width", self.rect_width),
            ("rho", self.rho),
            ("min_turn_radius", self.min_turn_radius),
            ("tentacle_length", self.tentacle_length),
            ("tentacle_spacing", self.tentacle_spacing),
            ("small_rect_width", self.small_rect_width),
            ("large_rect_width", self.large_rect_width),
            ("rect_antenna_length", self.rect_antenna_length),
            ("straight_distance", self.straight_distance),
            ("approach_angle_deg", self.approach_angle_deg),
            ("goal_tolerance", self.goal_tolerance),
        ] {
            positive(field, value)?;
        }
        non_negative("range_noise", self.range_noise)?;
        non_negative("leave_margin", self.leave_margin)?;
        rule(
            "fov_deg",
            self.fov_deg,
            self.fov_deg <= 360.0,
            "must lie in (0, 360] degrees",
        )?;
        rule(
            "sensor_resolution_deg",
            self.sensor_resolution_deg,
            self.sensor_resolution_deg <= self.fov_deg && self.fov_deg / self.sensor_resolution_deg <= 7200.0,
            "must not exceed fov_deg and give at most 7200 rays",
        )?;
        rule("rho", self.rho, self.rho > 1.0, "must be greater than 1")?;
        rule(
            "approach_angle_deg",
            self.approach_angle_deg,
            self.approach_angle_deg <= 360.0,
            "must lie in (0, 360] degrees",
        )?;
        let count = f64::from(self.tentacles_per_side);
        rule(
            "tentacles_per_side",
            count,
            (1..=64).contains(&self.tentacles_per_side),
            "must lie in 1..=64",
        )?;
        rule(
            "tentacle_spacing",
            self.tentacle_spacing,
            self.tentacle_spacing <= self.tentacle_length,
            "must not exceed tentacle_length",
        )?;
        rule(
            "max_steps",
            self.max_steps as f64,
            self.max_steps >= 1,
            "must be at least 1",
        )?;
        rule(
            "stuck_steps",
            self.stuck_steps as f64,
            self.stuck_steps >= 1,
            "must be at least 1",
        )?;
        rule(
            "trace_every",
            self.trace_every as f64,
            self.trace_every >= 1,
            "must be at least 1",
        )?;
        // The patent's nesting: the small arc reaches past the body's front,
        // small arc < large arc < rectangle length, the rectangle contains both
        // arcs, and every antenna lies inside the sensor range.
        let half_length = self.car_length / 2.0;
        nested("car_length / 2", half_length, "small_arc_radius", self.small_arc_radius)?;
        nested(
            "small_arc_radius",
            self.small_arc_radius,
            "large_arc_radius",
            self.large_arc_radius,
        )?;
        nested(
            "large_arc_radius",
            self.large_arc_radius,
            "rect_length",
            self.rect_length,
        )?;
        rule(
            "rect_width",
            self.rect_width,
            self.rect_width >= 2.0 * self.large_arc_radius,
            "must be at least the large-arc diameter (the rectangle contains both arcs)",
        )?;
        nested(
            "rect_length",
            self.rect_length,
            "sensor_range",
            self.sensor_range + f64::EPSILON,
        )?;
        nested("car_width", self.car_width, "small_rect_width", self.small_rect_width)?;
        nested(
            "small_rect_width",
            self.small_rect_width,
            "large_rect_width",
            self.large_rect_width,
        )?;
        nested(
            "car_length / 2",
            half_length,
            "rect_antenna_length",
            self.rect_antenna_length,
        )?;
        nested(
            "rect_antenna_length",
            self.rect_antenna_length,
            "sensor_range",
            self.sensor_range + f64::EPSILON,
        )?;
        // A contact must be seen before the body can reach the obstacle: one
        // step may not cross the gap between the body front and Dscs.
        rule(
            "step",
            self.step,
            self.step < self.small_arc_radius - half_length && self.step < self.car_width / 2.0,
            "must be less than small_arc_radius - car_length/2 and car_width/2",
        )?;
        Ok(())
    }

    /// Sets one parameter by its documented name from text, as `--set`
    /// does. The value is not validated here; call [`Params::validate`].
    pub fn set(&mut self, name: &str, text: &str) -> Result<(), ParamError> {
        let field: &'static str = PARAM_NAMES
            .iter()
            .copied()
            .find(|n| *n == name)
            .ok_or_else(|| ParamError::UnknownName(name.to_string()))?;
        let number = || {
            text.trim().parse::<f64>().map_err(|_| ParamError::BadValue {
                field,
                text: text.to_string(),
                kind: "number",
            })
        };
        let whole = || {
            text.trim().parse::<u64>().map_err(|_| ParamError::BadValue {
                field,
                text: text.to_string(),
                kind: "whole number",
            })
        };
        match field {
            "noise_seed" => self.noise_seed = whole()?,
            "max_steps" => self.max_steps = whole()?,
            "stuck_steps" => self.stuck_steps = whole()?,
            "trace_every" => self.trace_every = whole()?,
            "tentacles_per_side" => {
                let n = whole()?;
                self.tentacles_per_side = u32::try_from(n).map_err(|_| ParamError::OutOfRange {
                    field,
                    value: n as f64,
                    rule: "must lie in 1..=64",
                })?;
            }
            _ => {
                let v = number()?;
                *self
                    .float_mut(field)
                    .ok_or_else(|| ParamError::UnknownName(name.to_string()))? = v;
            }
        }
        Ok(())
    }

    /// The floating-point parameter called `name`, if there is one.
    pub fn get(&self, name: &str) -> Option<f64> {
        let mut copy = self.clone();
        match name {
            "noise_seed" => Some(self.noise_seed as f64),
            "max_steps" => Some(self.max_steps as f64),
            "stuck_steps" => Some(self.stuck_steps as f64),
            "trace_every" => Some(self.trace_every as f64),
            "tentacles_per_side" => Some(f64::from(self.tentacles_per_side)),
            _ => copy.float_mut(name).map(|v| *v),
        }
    }

    fn float_mut(&mut self, name: &str) -> Option<&mut f64> {
        Some(match name {
            "walk_distance" => &mut self.walk_distance,
            "car_length" => &mut self.car_length,
            "car_width" => &mut self.car_width,
            "sensor_range" => &mut self.sensor_range,
            "fov_deg" => &mut self.fov_deg,
            "sensor_resolution_deg" => &mut self.sensor_resolution_deg,
            "range_noise" => &mut self.range_noise,
            "step" => &mut self.step,
            "small_arc_radius" => &mut self.small_arc_radius,
            "large_arc_radius" => &mut self.large_arc_radius,
            "rect_length" => &mut self.rect_length,
            "rect_width" => &mut self.rect_width,
            "rho" => &mut self.rho,
            "min_turn_radius" => &mut self.min_turn_radius,
            "tentacle_length" => &mut self.tentacle_length,
            "tentacle_spacing" => &mut self.tentacle_spacing,
            "small_rect_width" => &mut self.small_rect_width,
            "large_rect_width" => &mut self.large_rect_width,
            "rect_antenna_length" => &mut self.rect_antenna_length,
            "straight_distance" => &mut self.straight_distance,
            "approach_angle_deg" => &mut self.approach_angle_deg,
            "leave_margin" => &mut self.leave_margin,
            "goal_tolerance" => &mut self.goal_tolerance,
            _ => return None,
        })
    }
}

/// The algorithms bugsim knows, by their CLI names.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum AlgorithmKind {
    /// Rotate toward the goal and drive straight; no avoidance (exercises the loop).
    GoToGoal,
    /// Polyline Bug (折线 BUG): straight lines and rotations on the spot.
    PolylineBug,
    /// Arc Bug (圆弧 BUG): car-like arcs chosen with tentacles; no turning on the spot.
    ArcBug,
}

impl AlgorithmKind {
    /// Every algorithm, in menu order.
    pub const ALL: &'static [AlgorithmKind] = &[
        AlgorithmKind::GoToGoal,
        AlgorithmKind::PolylineBug,
        AlgorithmKind::ArcBug,
    ];

    /// The CLI name (`go-to-goal`, ...).
    pub fn name(self) -> &'static str {
        match self {
            AlgorithmKind::GoToGoal => "go-to-goal",
            AlgorithmKind::PolylineBug => "polyline-bug",
            AlgorithmKind::ArcBug => "arc-bug",
        }
    }

    /// Parses a CLI name.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.iter().copied().find(|k| k.name() == name)
    }
}

/// Everything a run needs: the map, start pose, goal, parameters, algorithm
/// (the patent's initial settings).
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    /// The environment map.
    pub map: OccupancyGrid,
    /// Start pose S (reference point and heading).
    pub start: Pose,
    /// Goal point T.
    pub goal: Point,
    /// Run parameters.
    pub params: Params,
    /// Which algorithm drives.
    pub algorithm: AlgorithmKind,
}

impl Scenario {
    /// A scenario with an explicit goal.
    pub fn new(map: OccupancyGrid, start: Pose, goal: Point, params: Params, algorithm: AlgorithmKind) -> Self {
        Self {
            map,
            start,
            goal,
            params,
            algorithm,
        }
    }

    /// A scenario whose goal lies `params.walk_distance` ahead of the start
    /// along its heading (the patent's walk distance); fails if that leaves
    /// the map.
    pub fn with_walk(
        map: OccupancyGrid,
        start: Pose,
        params: Params,
        algorithm: AlgorithmKind,
    ) -> Result<Self, ParamError> {
        positive("walk_distance", params.walk_distance)?;
        let goal = start.position() + start.forward() * params.walk_distance;
        if !map.contains(goal) {
            return Err(ParamError::WalkLeavesMap {
                value: params.walk_distance,
                x: goal.x,
                y: goal.y,
            });
        }
        Ok(Self::new(map, start, goal, params, algorithm))
    }

    /// Validates parameters, then start and goal against the map.
    pub fn validate(&self) -> Result<(), ParamError> {
        self.params.validate()?;
        if !self.start.is_finite() {
            return Err(ParamError::NotFinitePoint { field: "start" });
        }
        if !(self.goal.x.is_finite() && self.goal.y.is_finite()) {
            return Err(ParamError::NotFinitePoint { field: "goal" });
        }
        if body_collides(&self.start, &self.params.body(), &self.map) || !self.map.contains(self.start.position()) {
            return Err(ParamError::StartInObstacle {
                x: self.start.x,
                y: self.start.y,
            });
        }
        if self.map.is_occupied_at(self.goal) {
            return Err(ParamError::GoalInObstacle {
                x: self.goal.x,
                y: self.goal.y,
            });
        }
        Ok(())
    }

    /// Straight-line distance start → goal.
    pub fn straight_distance(&self) -> f64 {
        distance(self.start.position(), self.goal)
    }
}

#[cfg(test)]
#[allow(clippy::field_reassign_with_default)]
mod tests {
    use super::*;
    use crate::geom::Vector;
    use alloc::format;

    fn err(p: &Params) -> String {
        format!("{}", p.validate().expect_err("must be rejected"))
    }

    #[test]
    fn defaults_are_the_patent_table_and_valid() {
        let p = Params::default();
        assert_eq!((p.walk_distance, p.car_length, p.car_width), (280.0, 30.0, 24.0));
        assert_eq!((p.sensor_range, p.fov_deg, p.step), (150.0, 180.0, 0.02));
        assert_eq!(
            (p.large_arc_radius, p.small_arc_radius, p.rect_length, p.rect_width),
            (26.0, 24.0, 80.0, 52.0)
        );
        assert_eq!((p.rho, p.min_turn_radius), (1.3, 60.0));
        assert_eq!(
            (p.large_rect_width, p.small_rect_width, p.rect_antenna_length),
            (38.0, 32.0, 65.0)
        );
        p.validate().expect("defaults are valid");
    }

    #[test]
    fn each_rule_names_field_and_value() {
        let mut p = Params::default();
        p.car_length = f64::NAN;
        assert_eq!(err(&p), "car_length = NaN is not a finite number");
        let mut p = Params::default();
        p.car_width = -3.0;
        assert_eq!(err(&p), "car_width = -3 is out of range: must be greater than 0");
        let mut p = Params::default();
        p.fov_deg = 400.0;
        assert_eq!(err(&p), "fov_deg = 400 is out of range: must lie in (0, 360] degrees");
        let mut p = Params::default();
        p.fov_deg = 0.0;
        assert_eq!(err(&p), "fov_deg = 0 is out of range: must be greater than 0");
        let mut p = Params::default();
        p.small_arc_radius = 30.0;
        assert_eq!(
            err(&p),
            "antennae not nested: small_arc_radius = 30 must be less than large_arc_radius = 26"
        );
        let mut p = Params::default();
        p.large_arc_radius = 90.0;
        p.rect_width = 200.0;
        assert_eq!(
            err(&p),
            "antennae not nested: large_arc_radius = 90 must be less than rect_length = 80"
        );
        let mut p = Params::default();
        p.small_rect_width = 40.0;
        assert_eq!(
            err(&p),
            "antennae not nested: small_rect_width = 40 must be less than large_rect_width = 38"
        );
        let mut p = Params::default();
        p.rho = 1.0;
        assert_eq!(err(&p), "rho = 1 is out of range: must be greater than 1");
        let mut p = Params::default();
        p.step = 10.0;
        assert_eq!(
            err(&p),
            "step = 10 is out of range: must be less than small_arc_radius - car_length/2 and car_width/2"
        );
    }

    #[test]
    fn set_parses_by_name_and_rejects_unknown() {
        let mut p = Params::default();
        p.set("step", "1.0").expect("known");
        assert_eq!(p.step, 1.0);
        p.set("max_steps", "1000").expect("known");
        assert_eq!(p.max_steps, 1000);
        assert!(matches!(p.set("warp", "1"), Err(ParamError::UnknownName(_))));
        let e = p.set("rho", "fast").expect_err("bad");
        assert_eq!(format!("{e}"), "parameter rho: 'fast' is not a valid number");
        for name in PARAM_NAMES {
            assert!(p.get(name).is_some(), "{name} readable");
        }
    }

    #[test]
    fn scenario_rejects_start_goal_and_walk() {
        let mut map = OccupancyGrid::new(200, 100, 1.0, Vector::zeros()).expect("map");
        map.edit(|e| e.fill_rect(90, 0, 110, 99, true));
        let p = Params::default();
        let inside = Scenario::new(
            map.clone(),
            Pose::new(100.0, 50.0, 0.0),
            Point::new(20.0, 50.0),
            p.clone(),
            AlgorithmKind::GoToGoal,
        );
        assert_eq!(
            format!("{}", inside.validate().expect_err("start")),
            "start (100.00, 50.00) is inside an obstacle or outside the map"
        );
        let goal = Scenario::new(
            map.clone(),
            Pose::new(30.0, 50.0, 0.0),
            Point::new(100.0, 50.0),
            p.clone(),
            AlgorithmKind::GoToGoal,
        );
        assert_eq!(
            format!("{}", goal.validate().expect_err("goal")),
            "goal (100.00, 50.00) is inside an obstacle or outside the map"
        );
        let walk = Scenario::with_walk(map, Pose::new(30.0, 50.0, 0.0), p, AlgorithmKind::GoToGoal).expect_err("walk");
        assert_eq!(
            format!("{walk}"),
            "walk_distance = 280 leaves the map: the goal (310.00, 50.00) is outside it"
        );
    }
}
