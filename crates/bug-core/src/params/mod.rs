//! Run parameters (the patent's Run → parameter settings) and scenarios.
//!
//! Entry points: [`Params`], whose every field is one row of
//! [`PARAM_TABLE`] (key, label, group, unit, doc, default, range,
//! accessor: see [`ParamSpec`]); [`Params::set`] / [`Params::get`] by key,
//! as `bugsim run --set KEY=VALUE`; [`Params::validate`] (each row's
//! [`Range`], then the [`CROSS_RULES`] between parameters);
//! [`Scenario`] = map + start + goal + parameters + [`AlgorithmKind`];
//! [`Preset`], a named set of values on top of the defaults
//! (`--preset patent-literal`).

mod error;
mod preset;
mod scenario;
mod spec;
mod table;
mod validate;

#[cfg(test)]
mod tests;

use alloc::string::ToString;
use core::f64::consts::PI;

pub use error::{ParamError, nearest_key};
pub use preset::{Preset, PresetValue, UnknownPreset};
pub use scenario::{AlgorithmKind, Scenario, UnknownAlgorithm};
pub use spec::{ParamGroup, ParamSpec, Range};
pub use table::{PARAM_NAMES, PARAM_TABLE, param_spec};
pub use validate::{CROSS_RULES, CrossRule};

use crate::collision::Body;

/// Every parameter of a run. Units are map units (cells of the patent's
/// 640 × 400 map) unless the name says otherwise; each field's label,
/// unit, default and valid range are its row of [`PARAM_TABLE`].
///
/// ```
/// use bug_core::params::{Params, param_spec};
///
/// let mut p = Params::default();
/// assert_eq!(p.get("car_length"), Some(30.0));
/// p.set("step", "1.0")?;
/// assert_eq!(p.step, 1.0);
/// p.validate()?;
///
/// p.set("car_width", "-3")?; // parsed, not yet checked
/// let e = p.validate().unwrap_err();
/// assert_eq!(e.to_string(), "car_width = -3 is out of range: must be greater than 0");
///
/// let e = p.set("warp", "9").unwrap_err();
/// assert_eq!(e.to_string(), "unknown parameter 'warp' (the keys are listed in docs/cli.md)");
/// let e = p.set("car_lenght", "9").unwrap_err();
/// assert_eq!(e.to_string(), "unknown parameter 'car_lenght' (did you mean 'car_length'?)");
///
/// let spec = param_spec("fov_deg").unwrap();
/// assert_eq!((spec.label, spec.unit, spec.range_text().as_str()), ("Field of view", "°", "(0, 360]"));
/// # Ok::<(), bug_core::params::ParamError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(default, deny_unknown_fields))]
pub struct Params {
    /// Straight-line distance start → goal when the goal is placed by walk
    /// distance (行走距离); must keep the goal inside the map.
    pub walk_distance: f64,
    /// Body length (车身长).
    pub car_length: f64,
    /// Body width (车身宽).
    pub car_width: f64,
    /// Sensor range (传感器探测范围), also the straight free-walk check.
    pub sensor_range: f64,
    /// Sensor field of view in degrees, in (0, 360].
    pub fov_deg: f64,
    /// Angle between two sensor rays in degrees (open in the patent).
    pub sensor_resolution_deg: f64,
    /// Standard deviation of Gaussian range noise (0 = exact).
    pub range_noise: f64,
    /// Seed of the range-noise generator.
    pub noise_seed: u64,
    /// Distance travelled per sensor reading (步长).
    pub step: f64,
    /// Polyline Bug inner semicircle antenna radius, Dscs.
    pub small_arc_radius: f64,
    /// Polyline Bug outer semicircle antenna radius, Dscb.
    pub large_arc_radius: f64,
    /// Polyline Bug front rectangle antenna length.
    pub rect_length: f64,
    /// Polyline Bug front rectangle antenna width (= large-arc diameter).
    pub rect_width: f64,
    /// Tentacle distribution factor ρ: radii grow as R_min·ρ^k.
    pub rho: f64,
    /// Minimum turning radius of the car-like vehicle.
    pub min_turn_radius: f64,
    /// Tentacles on each side (open in the patent).
    pub tentacles_per_side: u32,
    /// Arc length of each tentacle (open in the patent).
    pub tentacle_length: f64,
    /// Spacing of a tentacle's sample points (open in the patent).
    pub tentacle_spacing: f64,
    /// Arc Bug inner rectangular antenna width, Drecs.
    pub small_rect_width: f64,
    /// Arc Bug outer rectangular antenna width, Drecb.
    pub large_rect_width: f64,
    /// Arc Bug rectangular antennae length, from the body centre (or, with
    /// [`rect_antenna_from_front`](Params::rect_antenna_from_front), from
    /// its front).
    pub rect_antenna_length: f64,
    /// Whether `rect_antenna_length` is measured from the body's front, as
    /// the patent's mouse sizing \[0106\] reads (L = |xDs − xv|, xv the
    /// click on the body's front), rather than from the body centre (off:
    /// bugsim's default, where Drecs reaches 50 past the front).
    pub rect_antenna_from_front: bool,
    /// Straight-phase distance threshold of boundary following.
    pub straight_distance: f64,
    /// Approach-turn angle threshold, degrees.
    pub approach_angle_deg: f64,
    /// Leave-condition margin: a leave point must be this much closer to T.
    pub leave_margin: f64,
    /// Whether arc Bug may back up in a multi-point turn (on: bugsim's
    /// default). The patent's arc Bug (\[0124\]–\[0129\]) drives forward
    /// arcs only; off, it never reverses and ends `stuck` where only
    /// backing up would go on.
    pub arc_reverse: bool,
    /// Whether arc Bug keeps the obstacle side judged at H until L, as
    /// \[0128\]–\[0129\] read (the side is judged on entering boundary
    /// following, each later turn repeats it). Off (bugsim's default), the
    /// side is judged again whenever an antenna touches during the circuit.
    pub arc_side_fixed: bool,
    /// The run ends at the goal when the reference point is this close.
    pub goal_tolerance: f64,
    /// Step limit: the run ends with `step_limit` after this many cycles.
    pub max_steps: u64,
    /// Cycles with an unchanged pose after which a run is `stuck`.
    pub stuck_steps: u64,
    /// Keep every Nth pose in the trace (1 = all).
    pub trace_every: u64,
}

impl Default for Params {
    /// The defaults of [`PARAM_TABLE`] (the patent's where it gives one).
    fn default() -> Self {
        // Every field is overwritten from its row below; the zeros are
        // placeholders (a test checks each field against its row).
        let mut p = Params {
            walk_distance: 0.0,
            car_length: 0.0,
            car_width: 0.0,
            sensor_range: 0.0,
            fov_deg: 0.0,
            sensor_resolution_deg: 0.0,
            range_noise: 0.0,
            noise_seed: 0,
            step: 0.0,
            small_arc_radius: 0.0,
            large_arc_radius: 0.0,
            rect_length: 0.0,
            rect_width: 0.0,
            rho: 0.0,
            min_turn_radius: 0.0,
            tentacles_per_side: 0,
            tentacle_length: 0.0,
            tentacle_spacing: 0.0,
            small_rect_width: 0.0,
            large_rect_width: 0.0,
            rect_antenna_length: 0.0,
            rect_antenna_from_front: false,
            straight_distance: 0.0,
            approach_angle_deg: 0.0,
            leave_margin: 0.0,
            arc_reverse: false,
            arc_side_fixed: false,
            goal_tolerance: 0.0,
            max_steps: 0,
            stuck_steps: 0,
            trace_every: 0,
        };
        for spec in PARAM_TABLE {
            spec.write_default(&mut p);
        }
        p
    }
}

impl Params {
    /// The car's body rectangle.
    pub fn body(&self) -> Body {
        Body::new(self.car_length, self.car_width)
    }

    /// How far arc Bug's rectangular antennae reach ahead of the reference
    /// point (the body centre): `rect_antenna_length`, plus half the body
    /// length when it is measured from the body's front.
    pub fn rect_antenna_reach(&self) -> f64 {
        match self.rect_antenna_from_front {
            true => self.car_length / 2.0 + self.rect_antenna_length,
            false => self.rect_antenna_length,
        }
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

    /// Sets one parameter by its key from text, as `--set` does. The value
    /// is parsed, not validated here; call [`Params::validate`].
    pub fn set(&mut self, name: &str, text: &str) -> Result<(), ParamError> {
        param_spec(name)
            .ok_or_else(|| ParamError::UnknownName(name.to_string()))?
            .set_text(self, text)
    }

    /// The parameter called `name` as a number (whole numbers too), if
    /// there is one.
    pub fn get(&self, name: &str) -> Option<f64> {
        param_spec(name).map(|spec| spec.get(self))
    }
}
