//! What one row of the parameter table says: [`ParamSpec`], its
//! [`ParamGroup`] and its valid [`Range`].

use alloc::string::{String, ToString};

use super::{ParamError, Params};
use crate::number::MAX_LENGTH;

/// The group a parameter is shown in (the GUI dialog's sections, the
/// docs' tables), in display order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum ParamGroup {
    /// Where the goal lies and when it counts as reached.
    Scenario,
    /// The car body (车身).
    Car,
    /// How the car moves: the step per cycle and its turning limit.
    Motion,
    /// The range sensor (传感器).
    Sensor,
    /// Polyline Bug's semicircle and rectangle antennae (触角).
    PolylineAntennae,
    /// Arc Bug's rectangular antennae.
    ArcAntennae,
    /// Arc Bug's tentacles (转弯路径预测).
    Tentacles,
    /// Thresholds of boundary following, open in the patent.
    BoundaryFollowing,
    /// When a run stops and how much of it is kept.
    RunLimits,
}

impl ParamGroup {
    /// Every group, in display order.
    pub const ALL: &'static [ParamGroup] = &[
        ParamGroup::Scenario,
        ParamGroup::Car,
        ParamGroup::Motion,
        ParamGroup::Sensor,
        ParamGroup::PolylineAntennae,
        ParamGroup::ArcAntennae,
        ParamGroup::Tentacles,
        ParamGroup::BoundaryFollowing,
        ParamGroup::RunLimits,
    ];

    /// The group's title, as a heading ("Polyline Bug antennae").
    pub fn label(self) -> &'static str {
        match self {
            ParamGroup::Scenario => "Scenario",
            ParamGroup::Car => "Car",
            ParamGroup::Motion => "Motion",
            ParamGroup::Sensor => "Sensor",
            ParamGroup::PolylineAntennae => "Polyline Bug antennae",
            ParamGroup::ArcAntennae => "Arc Bug antennae",
            ParamGroup::Tentacles => "Arc Bug tentacles",
            ParamGroup::BoundaryFollowing => "Boundary following",
            ParamGroup::RunLimits => "Run limits",
        }
    }
}

/// The values one parameter may take on its own, checked by
/// [`Params::validate`]. Rules between parameters (the antennae's nesting)
/// are [`CROSS_RULES`](super::CROSS_RULES).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum Range {
    /// A number greater than 0, at most [`MAX_LENGTH`] (a size or a
    /// distance: bounded so its squares and sums stay finite and the work
    /// it asks for stays bounded).
    Positive,
    /// A number from 0 to [`MAX_LENGTH`].
    NonNegative,
    /// An angle in (0, 360] degrees.
    Degrees,
    /// A number greater than 1 and at most 100 (ρ: radii must grow, and
    /// ρ⁶⁴ must stay finite).
    AboveOne,
    /// Any whole number.
    Whole,
    /// A whole number, 1 or more.
    AtLeastOne,
    /// A whole number in 1..=64.
    OneTo64,
    /// A switch: 0 (off) or 1 (on).
    Switch,
}

/// The message of a value that is not above 0; the bounded ranges above 0
/// check this first, so their messages stay those of a plain size.
const GREATER_THAN_0: &str = "must be greater than 0";

/// The message of a length beyond [`MAX_LENGTH`].
const AT_MOST_MAX_LENGTH: &str = "must be at most 1e6";

impl Range {
    /// The range in symbols, as the docs and the dialog show it: `> 0`,
    /// `(0, 360]`, `1..=64`.
    pub fn text(self) -> &'static str {
        match self {
            Range::Positive => "(0, 1e6]",
            Range::NonNegative => "[0, 1e6]",
            Range::Whole => ">= 0",
            Range::Degrees => "(0, 360]",
            Range::AboveOne => "(1, 100]",
            Range::AtLeastOne => ">= 1",
            Range::OneTo64 => "1..=64",
            Range::Switch => "0 or 1",
        }
    }

    /// Checks `value` of parameter `field`: not finite is
    /// [`ParamError::NotFinite`], outside the range is
    /// [`ParamError::OutOfRange`] with the rule in words.
    pub fn check(self, field: &'static str, value: f64) -> Result<(), ParamError> {
        if !value.is_finite() {
            return Err(ParamError::NotFinite { field, value });
        }
        let (ok, rule) = match self {
            Range::Positive if value <= 0.0 => (false, GREATER_THAN_0),
            Range::Positive => (value <= MAX_LENGTH, AT_MOST_MAX_LENGTH),
            Range::NonNegative if value < 0.0 => (false, "must not be negative"),
            Range::NonNegative => (value <= MAX_LENGTH, AT_MOST_MAX_LENGTH),
            Range::Degrees if value <= 0.0 => (false, GREATER_THAN_0),
            Range::Degrees => (value <= 360.0, "must lie in (0, 360] degrees"),
            Range::AboveOne if value <= 0.0 => (false, GREATER_THAN_0),
            Range::AboveOne if value <= 1.0 => (false, "must be greater than 1"),
            Range::AboveOne => (value <= 100.0, "must be at most 100"),
            Range::Whole => (true, ""),
            Range::AtLeastOne => (value >= 1.0, "must be at least 1"),
            Range::OneTo64 => ((1.0..=64.0).contains(&value), "must lie in 1..=64"),
            Range::Switch => (value == 0.0 || value == 1.0, "must be 0 (off) or 1 (on)"),
        };
        if ok {
            Ok(())
        } else {
            Err(ParamError::OutOfRange { field, value, rule })
        }
    }
}

/// How a row reads and writes its field of [`Params`]: the field's type
/// decides how `--set` text parses.
#[derive(Debug, Clone, Copy)]
pub(super) enum Field {
    /// A floating-point field, parsed as a number.
    Real {
        get: fn(&Params) -> f64,
        set: fn(&mut Params, f64),
    },
    /// A `u64` field, parsed as a whole number.
    Whole {
        get: fn(&Params) -> u64,
        set: fn(&mut Params, u64),
    },
    /// A `u32` field (a count), parsed as a whole number.
    Count {
        get: fn(&Params) -> u32,
        set: fn(&mut Params, u32),
    },
    /// A `bool` field (a switch), read as 0 or 1 and parsed from `0`/`1`,
    /// `off`/`on` or `false`/`true`.
    Switch {
        get: fn(&Params) -> bool,
        set: fn(&mut Params, bool),
    },
}

/// One parameter, written once: its key (the `--set` name and the
/// TOML/JSON field), what a person calls it, where it is shown, its unit,
/// its doc line, its default, its valid range and how to reach its field.
/// The rows are [`PARAM_TABLE`](super::PARAM_TABLE).
#[derive(Debug, Clone, Copy)]
pub struct ParamSpec {
    /// The key: `--set` name, TOML/JSON field (`car_length`).
    pub key: &'static str,
    /// The human label ("Car length").
    pub label: &'static str,
    /// The group it is shown in.
    pub group: ParamGroup,
    /// Its unit: `"cells"` (map units), `"°"`, `"cycles"`, or `""`.
    pub unit: &'static str,
    /// What it is, in one line.
    pub doc: &'static str,
    /// The values it may take on its own.
    pub range: Range,
    /// The patent's (or bugsim's) default.
    pub(super) default: f64,
    /// How to read and write it.
    pub(super) field: Field,
}

impl ParamSpec {
    /// Its value in `p`, as a number (whole numbers convert exactly up to 2⁵³).
    pub fn get(&self, p: &Params) -> f64 {
        match self.field {
            Field::Real { get, .. } => get(p),
            Field::Whole { get, .. } => get(p) as f64,
            Field::Count { get, .. } => f64::from(get(p)),
            Field::Switch { get, .. } => f64::from(u8::from(get(p))),
        }
    }

    /// Sets it in `p` from text, as `--set KEY=VALUE` does. The value is
    /// parsed, not validated: call [`Params::validate`].
    pub fn set_text(&self, p: &mut Params, text: &str) -> Result<(), ParamError> {
        let bad = |kind| ParamError::BadValue {
            field: self.key,
            text: text.to_string(),
            kind,
        };
        let trimmed = text.trim();
        match self.field {
            Field::Real { set, .. } => set(p, trimmed.parse().map_err(|_| bad("number"))?),
            Field::Whole { set, .. } => set(p, trimmed.parse().map_err(|_| bad("whole number"))?),
            Field::Count { set, .. } => {
                let n: u64 = trimmed.parse().map_err(|_| bad("whole number"))?;
                // Too large for a `u32`: reported as its range reports it
                // (every count's range ends far below `u32::MAX`).
                let count = u32::try_from(n).or_else(|_| self.check(n as f64).map(|()| u32::MAX))?;
                set(p, count);
            }
            Field::Switch { set, .. } => match trimmed {
                "1" | "on" | "true" => set(p, true),
                "0" | "off" | "false" => set(p, false),
                _ => return Err(bad("switch (0 or 1)")),
            },
        }
        Ok(())
    }

    /// Its default, as a number.
    pub fn default_value(&self) -> f64 {
        self.default
    }

    /// Whether it takes whole numbers only (counts, seeds, limits,
    /// switches).
    pub fn is_whole(&self) -> bool {
        !matches!(self.field, Field::Real { .. })
    }

    /// Its valid range in symbols (`> 0`, `1..=64`); see [`Range::text`].
    pub fn range_text(&self) -> String {
        self.range.text().to_string()
    }

    /// Checks `value` against its own range (not the rules between
    /// parameters).
    pub fn check(&self, value: f64) -> Result<(), ParamError> {
        self.range.check(self.key, value)
    }

    /// Whether it is a switch (0 off, 1 on).
    pub fn is_switch(&self) -> bool {
        matches!(self.field, Field::Switch { .. })
    }

    /// Writes its default into `p` (used by `Params::default`).
    pub(super) fn write_default(&self, p: &mut Params) {
        self.write(p, self.default);
    }

    /// Writes `value` into `p`, unchecked (the defaults and the presets'
    /// values, which the tests check against the ranges).
    pub(super) fn write(&self, p: &mut Params, value: f64) {
        // These values are small whole numbers where the field is whole,
        // so these casts are exact (the table's tests check each one).
        match self.field {
            Field::Real { set, .. } => set(p, value),
            Field::Whole { set, .. } => set(p, value as u64),
            Field::Count { set, .. } => set(p, value as u32),
            Field::Switch { set, .. } => set(p, value != 0.0),
        }
    }
}
