//! Reachability (`bug_core::reach`) with the patent's 30 × 24 body: the
//! default scenario on maps/default.png (640 × 400), and the longest problem
//! with room for the body at both ends of
//! two 512² Moving AI maps blown up to 1024² (every cell doubled, cell
//! size 1: the benchmark page's own rule for maps of another size), read in
//! place from `../shared/data/movingai` beside the repository (skipped when
//! it is absent). The map's distance field is built once outside the timing:
//! reach reuses it.

use core::hint::black_box;
use std::path::{Path, PathBuf};

use bug_core::collision::Body;
use bug_core::io::{load_image_map, load_movingai_map, load_scen};
use bug_core::prelude::*;
use bug_core::reach::reach;
use criterion::{Criterion, criterion_group, criterion_main};

/// `map` with every cell blown up to `k` × `k` cells of the same size.
fn blow_up(map: &OccupancyGrid, k: u32) -> OccupancyGrid {
    let (w, h) = (map.width() * k, map.height() * k);
    let cells = (0..h)
        .flat_map(|r| (0..w).map(move |c| (c / k, r / k)))
        .map(|(c, r)| map.is_occupied(i64::from(c), i64::from(r)))
        .collect();
    OccupancyGrid::from_cells(w, h, map.cell_size(), Vector::zeros(), cells).expect("blown-up map")
}

/// The longest problem of `name`'s scenario file whose start and goal have
/// room for the body's circumscribed disk, on the map blown up to 1024²:
/// (map, start, goal).
fn movingai_1024(dir: &Path, name: &str, room: f64) -> (OccupancyGrid, Point, Point) {
    let map = load_movingai_map(&dir.join("maps").join(name)).expect("Moving AI map");
    let scen = load_scen(&dir.join("scen").join(format!("{name}.scen"))).expect("Moving AI scen");
    let k = 1024 / map.width();
    let big = blow_up(&map, k);
    let at = |(c, r): (u32, u32)| big.cell_center(i64::from(c * k), i64::from(r * k));
    let mut problems: Vec<_> = scen.entries.iter().collect();
    problems.sort_by(|a, b| b.optimal.total_cmp(&a.optimal));
    let longest = problems
        .into_iter()
        .find(|e| big.clearance_at(at(e.start)) > room && big.clearance_at(at(e.goal)) > room)
        .expect("a problem with room at both ends");
    let (start, goal) = (at(longest.start), at(longest.goal));
    (big, start, goal)
}

fn bench(c: &mut Criterion) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let body = Body::new(30.0, 24.0);
    let mut group = c.benchmark_group("reach");
    let default = load_image_map(&root.join("maps/default.png")).expect("maps/default.png");
    let (s, t) = (Point::new(120.0, 200.0), Point::new(400.0, 200.0));
    group.bench_function("default_640x400", |b| {
        b.iter(|| black_box(reach(&default, &body, s, t).expect("inside")))
    });
    let data: PathBuf = root.join("../shared/data/movingai");
    if data.is_dir() {
        group.sample_size(20);
        for name in ["maze512-32-0.map", "AR0011SR.map"] {
            let room = bug_core::reach::DiskRadii::new(&body, 1.0).circumscribed;
            let (map, s, t) = movingai_1024(&data, name, room);
            let report = reach(&map, &body, s, t).expect("inside");
            eprintln!(
                "{name} x2: {} (shortest {:?}, {} cells settled)",
                report.verdict.name(),
                report.shortest,
                report.settled
            );
            group.bench_function(format!("{}_1024x1024", name.trim_end_matches(".map")), |b| {
                b.iter(|| black_box(reach(&map, &body, s, t).expect("inside")))
            });
        }
    } else {
        eprintln!("{} is absent: the Moving AI benches are skipped", data.display());
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
