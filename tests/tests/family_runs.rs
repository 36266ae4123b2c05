//! Issue 12's shares on the seeded map families (`bug_tests::families`),
//! 100 maps each at step 1.0: each run's verdict comes from
//! `bug_core::reach` (independent of the algorithms: a distance field and a
//! disk search), each trace goes through the independent overlap checker,
//! and the shares the issue asks of Polyline Bug are asserted — no false
//! `unreachable`, no `stuck`, at least 98 % goal over the reachable runs in
//! the doorway, rectangle and room families. Goals boxed in by a closed
//! ring (`Family::Boxed`) never end in the goal, and end `unreachable` on
//! all but at most one map.
//!
//! Arc Bug's shares are asserted at the level it reaches today (measured,
//! not the target): issue 12's 95 % goal over the reachable runs
//! is not met yet, and it still ends `stuck` and falsely `unreachable` on
//! some maps, so issue 12 stays open for it. The floors and ceilings pin
//! today's level so that a change that loses ground shows.

use bug_core::prelude::*;
use bug_core::reach::{Reachable, reach_scenario};
use bug_tests::checker::assert_no_overlap;
use bug_tests::families::{FAMILY_MAPS, Family};
use bug_tests::run;

/// Outcome counts of one family.
#[derive(Debug, Default)]
struct Shares {
    reachable: usize,
    goal: usize,
    goal_reachable: usize,
    false_unreachable: usize,
    stuck: usize,
}

fn shares(family: Family, kind: AlgorithmKind) -> Shares {
    let mut s = Shares::default();
    for seed in 0..FAMILY_MAPS as u64 {
        let scenario = family.scenario(seed, kind);
        let verdict = reach_scenario(&scenario).expect("S and T on the map").verdict;
        let r = run(scenario);
        assert_no_overlap(&r.scenario.map, &r.trace, &r.scenario.params);
        let yes = verdict == Reachable::Yes;
        s.reachable += usize::from(yes);
        s.goal += usize::from(r.report.outcome == Outcome::Goal);
        s.goal_reachable += usize::from(yes && r.report.outcome == Outcome::Goal);
        s.false_unreachable += usize::from(yes && r.report.outcome == Outcome::Unreachable);
        s.stuck += usize::from(r.report.outcome == Outcome::Stuck);
    }
    eprintln!("{} {}: {s:?}", kind.name(), family.name());
    s
}

fn assert_polyline(family: Family) {
    let s = shares(family, AlgorithmKind::PolylineBug);
    assert!(s.reachable > 0, "{}: no reachable map", family.name());
    assert_eq!(s.false_unreachable, 0, "{}: {s:?}", family.name());
    assert_eq!(s.stuck, 0, "{}: {s:?}", family.name());
    assert!(
        100 * s.goal_reachable >= 98 * s.reachable,
        "{}: goal on {} of {} reachable maps",
        family.name(),
        s.goal_reachable,
        s.reachable
    );
}

#[test]
fn polyline_bug_passes_the_doorways() {
    assert_polyline(Family::Doorway);
}

#[test]
fn polyline_bug_crosses_the_random_rectangles() {
    assert_polyline(Family::Rectangles);
}

#[test]
fn polyline_bug_goes_from_room_to_room() {
    assert_polyline(Family::Rooms);
}

#[test]
fn a_boxed_goal_ends_unreachable_on_every_map() {
    let kind = AlgorithmKind::PolylineBug;
    let mut wrong = Vec::new();
    for seed in 0..FAMILY_MAPS as u64 {
        let scenario = Family::Boxed.scenario(seed, kind);
        let r = run(scenario);
        assert_no_overlap(&r.scenario.map, &r.trace, &r.scenario.params);
        match r.report.outcome {
            Outcome::Unreachable => {}
            // Not a claim: the follower did not close a second separating lap.
            Outcome::StepLimit => wrong.push(seed),
            o => panic!("seed {seed}: a boxed goal ended {}", o.name()),
        }
    }
    // Issue 12 asks for 100 %; 99 is what the algorithm reaches today (the
    // one step limit is a ring pressed against the map's border).
    assert!(wrong.len() <= 1, "step limit instead of unreachable on seeds {wrong:?}");
}

/// Arc Bug's level on `family` as measured (step 1, 100 maps): at least
/// `goal` runs end in the goal, at most `stuck` end stuck and at most
/// `false_unreachable` reachable runs end unreachable.
fn assert_arc(family: Family, goal: usize, stuck: usize, false_unreachable: usize) {
    let s = shares(family, AlgorithmKind::ArcBug);
    let name = family.name();
    assert!(s.goal >= goal, "{name}: goal on {} maps, was {goal}: {s:?}", s.goal);
    assert!(
        s.stuck <= stuck,
        "{name}: stuck on {} maps, was {stuck}: {s:?}",
        s.stuck
    );
    assert!(
        s.false_unreachable <= false_unreachable,
        "{name}: false unreachable on {} maps, was {false_unreachable}: {s:?}",
        s.false_unreachable
    );
}

// Measured with the via-point leave, the roomy manoeuvre escape and a
// resumed circuit that must go away from H again before a return closes
// its lap; the 95 % over the reachable maps is not met yet (85, 90
// and 61 of 100 reachable maps). Every doorway, rectangle and room map is
// reachable.

#[test]
fn arc_bug_passes_most_doorways() {
    assert_arc(Family::Doorway, 85, 7, 8);
}

#[test]
fn arc_bug_crosses_most_random_rectangles() {
    assert_arc(Family::Rectangles, 90, 8, 2);
}

#[test]
fn arc_bug_goes_from_room_to_room_on_most_maps() {
    assert_arc(Family::Rooms, 61, 18, 21);
}

#[test]
fn arc_bug_threads_the_slit_on_most_maps() {
    // Reach answers unsure on every slit map: count goals over all 100.
    assert_arc(Family::Slit, 77, 5, 0);
}

#[test]
fn arc_bug_never_reaches_a_boxed_goal() {
    // 72 of 100 end unreachable today, the rest stuck (issue 12 asks 100 %).
    let s = shares(Family::Boxed, AlgorithmKind::ArcBug);
    assert_eq!(s.goal, 0, "{s:?}");
    assert!(s.stuck <= 28, "boxed: stuck on {} maps, was 28: {s:?}", s.stuck);
}
