//! Unit tests of the polyline Bug's rules and one small scenario.

use super::*;
use crate::algorithms::Circuit;
use crate::geom::{Pose, Side};
use crate::map::OccupancyGrid;
use crate::params::{AlgorithmKind, Scenario};
use crate::sim::Simulation;

fn view(d_goal: f64, pass: f64, go: f64) -> View<'static> {
    View::fixed(d_goal, pass, go)
}

#[test]
fn leave_rule_is_visbug_or_distbug_closer_than_the_last_leave() {
    let mut bug = PolylineBug::new(&Params::default());
    let f = Circuit {
        hit_distance: 100.0,
        ..Circuit::new(Point::new(0.0, 0.0), Point::new(0.0, 0.0), Side::Right)
    };
    // T in sight and the corridor free: leave, however far.
    assert!(bug.leave_holds(&view(120.0, 120.0, 50.0), &f));
    assert!(!bug.leave_holds(&view(120.0, 119.0, 0.0), &f));
    // DistBug: 130 − 31 = 99 = d(H,T) − 1 holds; 130 − 30 = 100 does not.
    assert!(bug.leave_holds(&view(130.0, 31.0, 31.0), &f));
    assert!(!bug.leave_holds(&view(130.0, 31.0, 30.0), &f));
    // No free distance: no leave even if X itself is closer than H.
    assert!(!bug.leave_holds(&view(90.0, 0.0, 0.0), &f));
    // Not a margin closer than the previous leave point: no leave.
    bug.last_leave_distance = 130.5;
    assert!(!bug.leave_holds(&view(130.0, 31.0, 31.0), &f));
    assert!(bug.leave_holds(&view(129.5, 31.0, 31.0), &f));
    assert!(!bug.leave_holds(&view(130.0, 130.0, 0.0), &f));
}

#[test]
fn wall_met_square_on_is_hit_where_dscs_meets_it_and_passed_over_the_top() {
    // A 400 × 240 room with a wall x ∈ [200, 210] and y ∈ [0, 180):
    // the goal beyond it can be reached over the top.
    let mut map = OccupancyGrid::new(400, 240, 1.0, crate::geom::Vector::zeros()).expect("map");
    map.edit(|e| e.fill_rect(200, 60, 209, 239, true));
    let params = Params {
        step: 1.0,
        ..Params::default()
    };
    let scenario = Scenario::new(
        map,
        Pose::new(60.0, 120.0, 0.0),
        Point::new(340.0, 120.0),
        params,
        AlgorithmKind::PolylineBug,
    );
    let report = Simulation::new(scenario).expect("valid").run();
    assert_eq!(report.outcome, Outcome::Goal, "{report:?}");
    // The first hit lies where Dscs (24) meets the wall face x = 200.
    let h = report.hits[0];
    assert!((h[0] - 176.0).abs() <= 0.25 && (h[1] - 120.0).abs() < 1e-9, "{h:?}");
    assert!(!report.leaves.is_empty());
}
