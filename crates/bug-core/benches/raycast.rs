//! Ray casting throughput on maps/default.png: 180-ray scans of range 150
//! from random free poses, with the distance-field path (as the sensor
//! casts them, a fan per pose; and one ray at a time) and the exact DDA.

use core::hint::black_box;
use std::path::Path;

use bug_core::geom::{Point, Pose, heading_vector};
use bug_core::io::load_image_map;
use bug_core::maxrange::{cast_fan_marching, cast_ray_dda, cast_ray_marching};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};

/// The poses both throughput figures cast from: `bugsim bench` and the
/// raycast bench use the same seed, so their numbers compare.
fn free_poses(map: &bug_core::map::OccupancyGrid, n: usize) -> Vec<Pose> {
    map.sample_free_poses(n, 0x9E37_79B9_7F4A_7C15)
}

fn bench(c: &mut Criterion) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../maps/default.png");
    let map = load_image_map(&path).expect("maps/default.png");
    let poses = free_poses(&map, 256);
    let rays: Vec<(Point, bug_core::geom::Vector)> = poses
        .iter()
        .flat_map(|p| {
            (0..180).map(move |k| {
                (
                    p.position(),
                    heading_vector(p.theta + (f64::from(k) - 89.5).to_radians()),
                )
            })
        })
        .collect();
    let mut group = c.benchmark_group("raycast");
    group.throughput(Throughput::Elements(rays.len() as u64));
    let fans: Vec<(Point, Vec<bug_core::geom::Vector>)> = rays
        .chunks(180)
        .map(|c| (c[0].0, c.iter().map(|r| r.1).collect()))
        .collect();
    group.bench_function("fan_180x256", |b| {
        let mut out = Vec::with_capacity(180);
        b.iter(|| {
            let mut sum = 0.0;
            for (o, dirs) in &fans {
                cast_fan_marching(&map, *o, dirs, 150.0, &mut out);
                sum += out.iter().map(|h| h.distance).sum::<f64>();
            }
            black_box(sum)
        })
    });
    group.bench_function("distance_field_180x256", |b| {
        b.iter(|| {
            let mut sum = 0.0;
            for &(o, d) in &rays {
                sum += cast_ray_marching(&map, o, d, 150.0).distance;
            }
            black_box(sum)
        })
    });
    group.bench_function("dda_180x256", |b| {
        b.iter(|| {
            let mut sum = 0.0;
            for &(o, d) in &rays {
                sum += cast_ray_dda(&map, o, d, 150.0).distance;
            }
            black_box(sum)
        })
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
