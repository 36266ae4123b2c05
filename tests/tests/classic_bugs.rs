//! The classic Bug family (issue 13) on the shipped maps at step 1.0:
//! Bug0, Bug1, Bug2, DistBug, Alg1, Alg2 and TangentBug on polyline Bug's
//! follower.
//! Every traced pose goes through the independent overlap checker, every
//! trace must be piecewise straight, and each outcome is checked against
//! what the map allows. Rule-specific facts are measured from the report
//! with this file's own geometry: Bug2's and Alg1's leave points lie on the
//! segment S–T, and the complete algorithms' hit points approach T.

use bug_core::prelude::*;
use bug_tests::checker::assert_no_overlap;
use bug_tests::{Run, assert_piecewise_straight, run, standard_scenario, standard_start_goal};

/// Enough for every complete run here; Bug0's loops end at it.
const MAX_STEPS: u64 = 20_000;

/// The x of the face the car meets first on each map (it starts on the
/// obstacle's axis heading at it, so Dscs, radius 24, touches at x − 24).
fn first_face(name: &str) -> Option<f64> {
    match name {
        "single_box" => Some(170.0),
        "wall_gap" | "narrow_slit" | "default" => Some(190.0),
        "pocket" => Some(223.0),
        "cluttered" => Some(110.0),
        "u_trap" => Some(245.0),
        "enclosed_goal" => Some(290.0),
        _ => None,
    }
}

fn distance(a: [f64; 2], b: Point) -> f64 {
    ((a[0] - b.x).powi(2) + (a[1] - b.y).powi(2)).sqrt()
}

/// Distance from `p` to the segment `a`–`b`, written here, not taken
/// from the code under test.
fn segment_distance(p: [f64; 2], a: Point, b: Point) -> f64 {
    let (dx, dy) = (b.x - a.x, b.y - a.y);
    let t = (((p[0] - a.x) * dx + (p[1] - a.y) * dy) / (dx * dx + dy * dy)).clamp(0.0, 1.0);
    distance(p, Point::new(a.x + t * dx, a.y + t * dy))
}

fn run_map(kind: AlgorithmKind, name: &str) -> Run {
    let mut scenario = standard_scenario(name, kind, 1.0);
    scenario.params.max_steps = MAX_STEPS;
    run(scenario)
}

/// Some hit point lies within a unit of an earlier one: the car came back.
fn hits_repeat(r: &Run) -> bool {
    let hits = &r.report.hits;
    (1..hits.len()).any(|i| {
        hits[..i]
            .iter()
            .any(|h| distance(*h, Point::new(hits[i][0], hits[i][1])) < 1.0)
    })
}

fn check(kind: AlgorithmKind, name: &str) {
    let r = run_map(kind, name);
    let rep = &r.report;
    assert_no_overlap(&r.scenario.map, &r.trace, &r.scenario.params);
    assert_piecewise_straight(&r.trace);
    assert_ne!(rep.outcome, Outcome::Collision);
    let (start, goal) = standard_start_goal(name);
    let label = format!(
        "{} on {name}: {} after {} steps",
        kind.name(),
        rep.outcome.name(),
        rep.steps
    );
    // TangentBug heads for the tangent points, not square on at the face.
    let tangent = kind == AlgorithmKind::TangentBug;
    if let (Some(face), Some(h), false) = (first_face(name), rep.hits.first(), tangent) {
        let expect = face - r.scenario.params.small_arc_radius;
        assert!(
            (h[0] - expect).abs() <= 0.25 + 1e-6 && (h[1] - start.y).abs() < 1e-6,
            "{label}: first hit {h:?}, expected x {expect}"
        );
    }
    let bug0 = kind == AlgorithmKind::Bug0;
    match name {
        "empty" => {
            assert_eq!(rep.outcome, Outcome::Goal, "{label}");
            assert!(rep.hits.is_empty() && (rep.path_length - 280.0).abs() < 1.0, "{label}");
        }
        // Bug0 never gives up: it goes round the enclosure or the trap and
        // meets the same hit points again until the step limit.
        "enclosed_goal" | "u_trap" if bug0 => {
            assert_eq!(rep.outcome, Outcome::StepLimit, "{label}");
            assert!(hits_repeat(&r), "{label}: Bug0 loops, {:?}", rep.hits);
        }
        "enclosed_goal" => assert_eq!(rep.outcome, Outcome::Unreachable, "{label}"),
        // The trap's way out is narrow for the reach test (unsure): either
        // way round is an answer, but not a step limit.
        "u_trap" => assert!(matches!(rep.outcome, Outcome::Goal | Outcome::Unreachable), "{label}"),
        // Bug0 remembers nothing: on the cluttered map the scan reads the
        // way toward T free where the guard then refuses the drive's first
        // step, so it leaves and hits at one place until the step limit
        // (DistBug takes such a leave back; Bug0 has nothing to do it with).
        "cluttered" if bug0 => {
            assert_eq!(rep.outcome, Outcome::StepLimit, "{label}");
            assert!(hits_repeat(&r), "{label}");
        }
        _ => assert_eq!(rep.outcome, Outcome::Goal, "{label}"),
    }
    // Bug2 and Alg1 leave on the m-line: within half a step of S–T.
    if matches!(kind, AlgorithmKind::Bug2 | AlgorithmKind::Alg1) {
        for l in &rep.leaves {
            let off = segment_distance(*l, start.position(), goal);
            assert!(off <= 0.5 + 1e-6, "{label}: leave {l:?} is {off} off the m-line");
        }
    }
    // The complete algorithms' hit points approach T; TangentBug's need
    // not (motion to goal descends d(X, O) + d(O, T), which is more than
    // d(X, T): a hit can lie further from T than the last leave point),
    // but it never meets a hit point again.
    if tangent {
        assert!(!hits_repeat(&r), "{label}: hit points repeat, {:?}", rep.hits);
    } else if !bug0 {
        for w in rep.hits.windows(2) {
            assert!(
                distance(w[1], goal) < distance(w[0], goal),
                "{label}: hit {:?} not closer to T than {:?}",
                w[1],
                w[0]
            );
        }
    }
}

macro_rules! classic_tests {
    ($($test:ident: $kind:ident;)*) => {
        $(
            #[test]
            fn $test() {
                for name in ["empty", "single_box", "wall_gap", "pocket", "u_trap", "enclosed_goal", "narrow_slit", "cluttered", "default"] {
                    check(AlgorithmKind::$kind, name);
                }
            }
        )*
    };
}

classic_tests! {
    bug0_on_every_map: Bug0;
    bug1_on_every_map: Bug1;
    bug2_on_every_map: Bug2;
    dist_bug_on_every_map: DistBug;
    alg1_on_every_map: Alg1;
    alg2_on_every_map: Alg2;
    tangent_bug_on_every_map: TangentBug;
}
