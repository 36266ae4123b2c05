//! [`ParamError`]: why a parameter set or a scenario cannot run.

use alloc::string::String;
use alloc::vec::Vec;
use core::fmt;

use super::PARAM_NAMES;
use crate::number::Short;

/// A parameter or scenario that cannot run, naming the field and value.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ParamError {
    /// A value is NaN or infinite.
    #[error("{field} = {} is not a finite number", Short(*value))]
    NotFinite {
        /// Parameter name.
        field: &'static str,
        /// Its value.
        value: f64,
    },
    /// A value is outside its allowed range.
    #[error("{field} = {} is out of range: {rule}", Short(*value))]
    OutOfRange {
        /// Parameter name.
        field: &'static str,
        /// Its value.
        value: f64,
        /// The rule it breaks, in words.
        rule: &'static str,
    },
    /// Two antenna sizes are not nested as the patent requires.
    #[error("antennae not nested: {inner} = {} must be less than {outer} = {}", Short(*inner_value), Short(*outer_value))]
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
    /// `--set` or a parameter file named no parameter; the message names
    /// the nearest key (see [`nearest_key`]).
    #[error("unknown parameter '{0}' ({hint})", hint = NearestKeyHint(.0))]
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
    #[error("walk_distance = {} leaves the map: the goal ({x:.2}, {y:.2}) is outside it", Short(*value))]
    WalkLeavesMap {
        /// The walk distance.
        value: f64,
        /// Goal x it gives.
        x: f64,
        /// Goal y it gives.
        y: f64,
    },
}

/// "did you mean 'KEY'?" for the nearest key, or where the keys are
/// listed when none is near: one short line instead of all 28 keys.
struct NearestKeyHint<'a>(&'a str);

impl fmt::Display for NearestKeyHint<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match nearest_key(self.0) {
            Some(key) => write!(f, "did you mean '{key}'?"),
            None => f.write_str("the keys are listed in docs/cli.md"),
        }
    }
}

/// The key of the parameter table nearest to `name` by edit distance
/// (case-insensitive), if it is near enough to be a slip: at most a third
/// of the name's length, and at least 2, edits away.
pub fn nearest_key(name: &str) -> Option<&'static str> {
    let name = name.to_ascii_lowercase();
    let limit = (name.chars().count() / 3).max(2);
    PARAM_NAMES
        .iter()
        .map(|&key| (edit_distance(&name, key), key))
        .filter(|&(d, _)| d <= limit)
        .min_by_key(|&(d, _)| d)
        .map(|(_, key)| key)
}

/// Levenshtein distance between two short strings, by characters.
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut diagonal = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let above = row[j + 1];
            row[j + 1] = (above + 1).min(row[j] + 1).min(diagonal + usize::from(ca != cb));
            diagonal = above;
        }
    }
    row[b.len()]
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
