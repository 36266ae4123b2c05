//! The tentacle block alone on arc Bug's avoid-turn perception of the
//! default scenario (maps/default.png, patent defaults): `predict` over the
//! 16 tentacles with their swept regions kept (every step but the first),
//! and with a fresh set (the first step, which builds them).

use core::hint::black_box;
use std::path::Path;

use bug_core::collision::Body;
use bug_core::io::load_image_map;
use bug_core::prelude::*;
use bug_core::tentacle::{TentacleSet, predict};
use criterion::{BatchSize, Criterion, criterion_group, criterion_main};

/// The body arc Bug predicts with: grown by its planning margin (0.5).
const PLAN_MARGIN: f64 = 0.5;

fn bench(c: &mut Criterion) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../maps/default.png");
    let map = load_image_map(&path).expect("maps/default.png");
    let params = Params::default();
    let scenario = Scenario::new(
        map,
        Pose::new(120.0, 200.0, 0.0),
        Point::new(400.0, 200.0),
        params.clone(),
        AlgorithmKind::ArcBug,
    );
    let mut sim = Simulation::new(scenario).expect("default scenario is valid");
    while sim.mode() != Mode::AvoidTurn && sim.step().is_none() {}
    let pose = sim.pose();
    let points = sim.last_scan().map(|s| s.points.clone()).unwrap_or_default();
    // Drecb, the antenna whose clearing ends arc Bug's avoid-turn.
    let antenna = sim.pilot().antennae()[1].shape;
    let body = Body::new(
        params.car_length + 2.0 * PLAN_MARGIN,
        params.car_width + 2.0 * PLAN_MARGIN,
    );
    let set = TentacleSet::from_params(&params);
    let mut group = c.benchmark_group("tentacle");
    group.bench_function("predict_avoid_turn", |b| {
        b.iter(|| black_box(predict(&pose, &points, &set, &antenna, &body)))
    });
    group.bench_function("predict_first_step", |b| {
        b.iter_batched_ref(
            || TentacleSet::from_params(&params),
            |s| black_box(predict(&pose, &points, s, &antenna, &body)),
            BatchSize::PerIteration,
        )
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
