//! Turn-path prediction block (转弯路径预测): tentacles, the candidate arcs a
//! car-like vehicle may drive, and what happens along each.
//!
//! Entry points: [`TentacleSet`] of [`Tentacle`]s, [`predict`] (every
//! tentacle from the car's pose and the sensed points), [`predict_local`]
//! (one tentacle, points in the car frame), [`free_length_local`] (the body
//! alone) and their [`TentaclePrediction`].
//! After von Hundelshausen et al., "Driving with tentacles" (J. Field
//! Robotics 25(9), 2008): each tentacle is a circular arc from the reference
//! point, stored as sample poses. Radii are r_k = R_min·ρ^k, k = 0 … n−1, on
//! each side (left and right symmetric), so a larger ρ spreads the radii out
//! and pulls the outer tentacles toward straight ahead. As in that paper,
//! each tentacle's swept region in the car frame is computed once, so that
//! a sensed point's cell names the few samples it can meet.

mod circle;
mod predict;
mod set;
mod swept;

pub use predict::{TentaclePrediction, free_length_local, predict, predict_local};
pub use set::{Tentacle, TentacleSet};

#[cfg(test)]
mod tests;
