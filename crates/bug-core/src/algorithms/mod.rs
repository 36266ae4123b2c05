//! The algorithms, one file each, and [`create`] to build one by kind.
//!
//! - [`go_to_goal::GoToGoal`]: align, then drive straight (no avoidance).

pub mod go_to_goal;

use alloc::boxed::Box;

use crate::action::Algorithm;
use crate::params::{AlgorithmKind, Params};

/// Builds the algorithm `kind` for parameters `params`.
pub fn create(kind: AlgorithmKind, params: &Params) -> Box<dyn Algorithm> {
    match kind {
        AlgorithmKind::GoToGoal => Box::new(go_to_goal::GoToGoal::new(params)),
    }
}
