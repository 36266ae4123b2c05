//! The algorithms, one file each, and [`create`] to build one by kind.
//!
//! - [`go_to_goal::GoToGoal`]: align, then drive straight (no avoidance).
//! - [`polyline_bug::PolylineBug`]: the patent's polyline Bug (折线 BUG).
//! - [`arc_bug::ArcBug`]: the patent's arc Bug (圆弧 BUG), car-like, with tentacles.

pub mod arc_bug;
pub mod go_to_goal;
pub mod polyline_bug;

use alloc::boxed::Box;

use crate::action::Algorithm;
use crate::params::{AlgorithmKind, Params};

/// Builds the algorithm `kind` for parameters `params`.
pub fn create(kind: AlgorithmKind, params: &Params) -> Box<dyn Algorithm> {
    match kind {
        AlgorithmKind::GoToGoal => Box::new(go_to_goal::GoToGoal::new(params)),
        AlgorithmKind::PolylineBug => Box::new(polyline_bug::PolylineBug::new(params)),
        AlgorithmKind::ArcBug => Box::new(arc_bug::ArcBug::new(params)),
    }
}
