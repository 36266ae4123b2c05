//! The algorithms, one folder each, the vocabulary they are written in,
//! and [`create`] to build one by kind.
//!
//! - [`go_to_goal::GoToGoal`]: align, then drive straight (no avoidance).
//! - [`polyline_bug::PolylineBug`]: the patent's polyline Bug (折线 BUG).
//! - [`arc_bug::ArcBug`]: the patent's arc Bug (圆弧 BUG), car-like, with tentacles.
//! - the classic family ([`classic`]): Bug0, Bug1, Bug2, DistBug, Alg1 and
//!   Alg2, each a [`classic::Rule`] on polyline Bug's boundary follower.
//!
//! # The shared vocabulary
//! Every Bug algorithm is a state enum with a pure `decide`, written in
//! these words (flat re-exports below):
//! - [`Circuit`] ([`circuit`]): one boundary following — hit point H,
//!   d(H, T), the side the obstacle is kept on, the heading turned, lap
//!   closure;
//! - [`PointMemory`] ([`memory`]): the sensed points near the car, one per
//!   grid cell, bounded by a radius;
//! - the leave rules ([`leave`]): [`MLine`] (Bug2), [`DistBug`], [`VisBug`],
//!   [`ClosestPoint`] (Bug1) and the patent's [`VisOrDist`], each a value
//!   read against a [`LeaveView`];
//! - [`Transition`] ([`transition`]): what a state's logic returns; `decide`
//!   applies it, the one place the state changes.
//!
//! A new algorithm is one folder using these and one line in [`create`].

pub mod arc_bug;
pub mod circuit;
pub mod classic;
pub mod go_to_goal;
pub mod leave;
pub mod memory;
pub mod polyline_bug;
pub mod transition;

pub use circuit::Circuit;
pub use leave::{ClosestPoint, DistBug, LeaveView, MLine, VisBug, VisOrDist};
pub use memory::PointMemory;
pub use transition::Transition;

use alloc::boxed::Box;

use crate::action::Algorithm;
use crate::params::{AlgorithmKind, Params};

/// Builds the algorithm `kind` for parameters `params`.
pub fn create(kind: AlgorithmKind, params: &Params) -> Box<dyn Algorithm> {
    match kind {
        AlgorithmKind::GoToGoal => Box::new(go_to_goal::GoToGoal::new(params)),
        AlgorithmKind::PolylineBug => Box::new(polyline_bug::PolylineBug::new(params)),
        AlgorithmKind::ArcBug => Box::new(arc_bug::ArcBug::new(params)),
        classic => {
            let rule = classic::Rule::for_kind(classic, polyline_bug::PolylineBug::tuning(params));
            Box::new(polyline_bug::PolylineBug::with_rule(params, rule))
        }
    }
}
