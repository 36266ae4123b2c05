//! One full `Simulation::step()` on maps/default.png with the patent
//! defaults, for every algorithm, measured once the run is boundary
//! following (or at its start for algorithms that never follow a boundary).
//!
//! What is timed: runs of `RUN` consecutive steps from that state, the way
//! a simulation steps. The state is cloned (map and all, ~2.5 MB) before
//! each run, outside the timing; cloning it before every single step, as
//! this bench once did, timed a step on a freshly copied map whose copy
//! had just pushed the step's own data out of the caches.

use core::hint::black_box;
use core::time::Duration;
use std::path::Path;
use std::time::Instant;

use bug_core::io::load_image_map;
use bug_core::prelude::*;
use criterion::{Criterion, criterion_group, criterion_main};

/// Consecutive steps timed per clone: short enough that the run stays in
/// the mode the bench is named after (checked before measuring), long
/// enough that the first, cold step weighs little.
const RUN: u64 = 64;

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
        let mode = sim.mode();
        let mut probe = sim.clone();
        for _ in 0..RUN {
            probe.step();
            assert_eq!(
                probe.mode(),
                mode,
                "{}: a timed run must stay in {}",
                kind.name(),
                mode.name()
            );
        }
        let label = format!("{}_{}", kind.name(), mode.name());
        group.bench_function(label, |b| {
            b.iter_custom(|iters| {
                let mut timed = Duration::ZERO;
                let mut done = 0;
                while done < iters {
                    let mut s = sim.clone();
                    let n = RUN.min(iters - done);
                    let start = Instant::now();
                    for _ in 0..n {
                        black_box(s.step());
                    }
                    timed += start.elapsed();
                    done += n;
                }
                timed
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
