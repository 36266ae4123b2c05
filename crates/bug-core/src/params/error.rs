//! [`ParamError`]: why a parameter set or a scenario cannot run.

use alloc::string::String;
use core::fmt;

use super::PARAM_NAMES;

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
    /// `--set` named no parameter; the message lists every known key.
    #[error("unknown parameter '{0}' (known: {known})", known = KnownKeys)]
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

/// Every key of the table, comma separated, written straight into the
/// message (no allocation).
struct KnownKeys;

impl fmt::Display for KnownKeys {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write_list(f, PARAM_NAMES.iter().copied())
    }
}

/// Writes `items` separated by ", " (the "known: ..." lists of the
/// messages).
pub(super) fn write_list<'a>(f: &mut fmt::Formatter<'_>, items: impl IntoIterator<Item = &'a str>) -> fmt::Result {
    for (i, item) in items.into_iter().enumerate() {
        if i > 0 {
            f.write_str(", ")?;
        }
        f.write_str(item)?;
    }
    Ok(())
}
