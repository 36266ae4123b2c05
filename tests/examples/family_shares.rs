//! Each algorithm's shares on the seeded map families (`bug_tests::families`,
//! 100 maps each), at a field of view of the caller's choosing: reachable
//! maps (by `bug_core::reach`), goal, goal over the reachable, false
//! `unreachable`, `stuck`, step limits, the mean path of the goal runs, and
//! the first seeds of reachable maps not reached. Every trace goes through
//! the overlap checker.
//!
//! `cargo run --release -p bug-tests --example family_shares -- FOV_DEG ALGO…`
//! (e.g. `-- 360 tangent-bug dist-bug`).

use bug_core::prelude::*;
use bug_core::reach::{Reachable, reach_scenario};
use bug_tests::checker::assert_no_overlap;
use bug_tests::families::{FAMILY_MAPS, Family};
use bug_tests::run;

fn main() {
    let mut args = std::env::args().skip(1);
    let Some(fov) = args.next().and_then(|s| s.parse::<f64>().ok()) else {
        eprintln!("usage: family_shares FOV_DEG ALGO…");
        std::process::exit(2);
    };
    let kinds: Result<Vec<AlgorithmKind>, _> = args.map(|s| s.parse::<AlgorithmKind>()).collect();
    let kinds = kinds.unwrap_or_else(|e| {
        eprintln!("{e}");
        std::process::exit(2);
    });
    for kind in kinds {
        for family in [
            Family::Doorway,
            Family::Rectangles,
            Family::Rooms,
            Family::Slit,
            Family::Boxed,
        ] {
            shares(kind, family, fov);
        }
    }
}

fn shares(kind: AlgorithmKind, family: Family, fov: f64) {
    let (mut reachable, mut goal, mut goal_reachable, mut false_unreachable) = (0, 0, 0, 0);
    let (mut stuck, mut limit, mut path) = (0, 0, 0.0);
    let mut missed = Vec::new();
    for seed in 0..FAMILY_MAPS as u64 {
        let mut scenario = family.scenario(seed, kind);
        scenario.params.fov_deg = fov;
        let yes = reach_scenario(&scenario).is_ok_and(|r| r.verdict == Reachable::Yes);
        let r = run(scenario);
        assert_no_overlap(&r.scenario.map, &r.trace, &r.scenario.params);
        let outcome = r.report.outcome;
        reachable += usize::from(yes);
        if outcome == Outcome::Goal {
            goal += 1;
            path += r.report.path_length;
        }
        goal_reachable += usize::from(yes && outcome == Outcome::Goal);
        false_unreachable += usize::from(yes && outcome == Outcome::Unreachable);
        stuck += usize::from(outcome == Outcome::Stuck);
        limit += usize::from(outcome == Outcome::StepLimit);
        if yes && outcome != Outcome::Goal {
            missed.push((seed, outcome.name()));
        }
    }
    println!(
        "{} fov {fov} {}: reachable {reachable} goal {goal} goal_reachable {goal_reachable} \
         false_unreachable {false_unreachable} stuck {stuck} step_limit {limit} mean_path {:.1} missed {:?}",
        kind.name(),
        family.name(),
        path / goal.max(1) as f64,
        &missed[..missed.len().min(8)]
    );
}
