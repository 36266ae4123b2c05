//! One full `Simulation::step()` on maps/default.png with the patent
//! defaults, for every algorithm, measured once the run is boundary
//! following (or at its start for algorithms that never follow a boundary).

use core::hint::black_box;
use std::path::Path;

use bug_core::io::load_image_map;
use bug_core::prelude::*;
use criterion::{BatchSize, Criterion, criterion_group, criterion_main};

fn bench(c: &mut Criterion) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../maps/default.png");
    let map = load_image_map(&path).expect("maps/default.png");
    let mut group = c.benchmark_group("step");
    for &kind in AlgorithmKind::ALL {
        let params = Params::default();
        let scenario = Scenario::new(
            map.clone(),
            Pose::new(120.0, 200.0, 0.0),
            Point::new(400.0, 200.0),
            params,
            kind,
        );
        let mut sim = Simulation::new(scenario).expect("default scenario is valid");
        // Advance to boundary following, if the algorithm ever does it.
        for _ in 0..200_000 {
            if matches!(sim.mode(), Mode::AvoidTurn | Mode::Straight | Mode::ApproachTurn) || sim.step().is_some() {
                break;
            }
        }
        let label = format!("{}_{}", kind.name(), sim.mode().name());
        group.bench_function(label, |b| {
            b.iter_batched_ref(|| sim.clone(), |s| black_box(s.step()), BatchSize::PerIteration)
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
