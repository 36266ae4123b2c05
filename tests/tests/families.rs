//! The seeded map families of issue 12 (`bug_tests::families`): every one of
//! the 100 scenarios per family is valid (`Simulation::new` accepts it), the
//! same seed gives the same scenario, and its reachability verdict is the one
//! the generator builds for — yes through the doorways (a) and the rooms
//! (c), unsure through the 34-cell slits (d), which the inscribed disk
//! passes and the circumscribed one does not. The random rectangles (b)
//! intend no verdict; their shares are printed. The algorithms are not run
//! here.

use bug_core::prelude::*;
use bug_core::reach::{Reachable, reach_scenario};
use bug_tests::families::{FAMILY_MAPS, Family};

fn check(family: Family) -> [usize; 3] {
    let mut shares = [0; 3];
    for (seed, scenario) in family
        .scenarios(FAMILY_MAPS, AlgorithmKind::PolylineBug)
        .into_iter()
        .enumerate()
    {
        let seed = seed as u64;
        assert_eq!(
            scenario,
            family.scenario(seed, AlgorithmKind::PolylineBug),
            "{} seed {seed} is not deterministic",
            family.name()
        );
        let report = reach_scenario(&scenario).expect("start and goal inside the map");
        if let Err(e) = Simulation::new(scenario) {
            panic!("{} seed {seed}: invalid scenario: {e}", family.name());
        }
        if let Some(intended) = family.intended() {
            assert_eq!(report.verdict, intended, "{} seed {seed}", family.name());
        }
        shares[match report.verdict {
            Reachable::Yes => 0,
            Reachable::Unsure => 1,
            Reachable::No => 2,
        }] += 1;
    }
    eprintln!(
        "{}: yes {} / unsure {} / no {}",
        family.name(),
        shares[0],
        shares[1],
        shares[2]
    );
    shares
}

#[test]
fn doorway_family_is_reachable_on_every_map() {
    assert_eq!(check(Family::Doorway)[0], FAMILY_MAPS);
}

#[test]
fn rectangle_family_is_valid_on_every_map() {
    assert_eq!(check(Family::Rectangles).iter().sum::<usize>(), FAMILY_MAPS);
}

#[test]
fn room_family_is_reachable_on_every_map() {
    assert_eq!(check(Family::Rooms)[0], FAMILY_MAPS);
}

#[test]
fn slit_family_is_unsure_on_every_map() {
    assert_eq!(check(Family::Slit)[1], FAMILY_MAPS);
}

#[test]
fn boxed_family_is_cut_off_on_every_map() {
    assert_eq!(check(Family::Boxed)[2], FAMILY_MAPS);
}

#[test]
fn families_differ_by_seed() {
    for family in Family::ALL {
        assert_ne!(
            family.scenario(1, AlgorithmKind::ArcBug),
            family.scenario(2, AlgorithmKind::ArcBug),
            "{}",
            family.name()
        );
    }
}
