//! Behaviour pinned bit for bit: both patent algorithms on every map in
//! maps/ at step 1.0 and at the patent's 0.02, and on 100 seeded random
//! rectangle maps at step 1.0. Each run is reduced to one FNV-1a hash of
//! every cycle's pose (the bits of x, y, θ) and mode, then the hit and
//! leave points in order, the outcome, the step count, the path length and
//! the minimum clearance. The hashes were recorded from the code before the
//! house refactor (issue 11); a refactor or speed-up keeps them, and a
//! deliberate behaviour change re-records them in its own commit that
//! says why:
//!
//! ```sh
//! BUGSIM_RECORD_TRACES=1 cargo test -p bug-tests --test trace_hash
//! ```
//!
//! Recording rewrites the rows of the runs the test ran (each test function
//! owns its rows) and keeps the others.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::PathBuf;
use std::sync::Mutex;

use bug_core::prelude::*;
use bug_tests::random::random_scenario;
use bug_tests::{TEST_MAPS, repo_root, standard_scenario};
use proptest::strategy::{Strategy, ValueTree};
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};

/// Number of seeded random maps.
const RANDOM_MAPS: usize = 100;

/// The seed of the random maps (32 bytes for ChaCha).
const RANDOM_SEED: [u8; 32] = *b"bugsim trace hash, issue 11 seed";

/// Both patent algorithms.
const ALGORITHMS: [AlgorithmKind; 2] = [AlgorithmKind::PolylineBug, AlgorithmKind::ArcBug];

/// 64-bit FNV-1a: tiny, stable across versions and targets.
#[derive(Debug)]
struct Fnv(u64);

impl Fnv {
    fn new() -> Self {
        Fnv(0xcbf2_9ce4_8422_2325)
    }
    fn bytes(&mut self, b: &[u8]) {
        for &x in b {
            self.0 ^= u64::from(x);
            self.0 = self.0.wrapping_mul(0x0100_0000_01b3);
        }
    }
    fn f64(&mut self, v: f64) {
        self.bytes(&v.to_bits().to_le_bytes());
    }
    fn u64(&mut self, v: u64) {
        self.bytes(&v.to_le_bytes());
    }
}

/// One run's pinned summary: the hash, plus readable facts for the diff.
fn run_hash(scenario: Scenario) -> String {
    let mut sim = Simulation::new(scenario).expect("valid scenario");
    let mut h = Fnv::new();
    let pose_and_mode = |sim: &Simulation, h: &mut Fnv| {
        let p = sim.pose();
        h.f64(p.x);
        h.f64(p.y);
        h.f64(p.theta);
        h.bytes(sim.mode().name().as_bytes());
    };
    pose_and_mode(&sim, &mut h);
    while sim.step().is_none() {
        pose_and_mode(&sim, &mut h);
    }
    pose_and_mode(&sim, &mut h);
    let r = sim.report();
    for (tag, points) in [(b'H', &r.hits), (b'L', &r.leaves)] {
        for p in points {
            h.bytes(&[tag]);
            h.f64(p[0]);
            h.f64(p[1]);
        }
    }
    h.bytes(r.outcome.name().as_bytes());
    h.u64(r.steps);
    h.f64(r.path_length);
    h.f64(r.min_clearance);
    format!(
        "{:016x} {} steps={} hits={} leaves={}",
        h.0,
        r.outcome.name(),
        r.steps,
        r.hits.len(),
        r.leaves.len()
    )
}

/// The recorded hashes file.
fn hashes_path() -> PathBuf {
    repo_root().join("tests/data/trace_hashes.txt")
}

/// Recording rewrites the file; the test functions run in parallel.
static FILE: Mutex<()> = Mutex::new(());

/// Reads `name hash facts…` rows (`#` starts a comment line).
fn read_hashes() -> BTreeMap<String, String> {
    let text = std::fs::read_to_string(hashes_path()).unwrap_or_default();
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .filter_map(|l| l.split_once(' '))
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect()
}

fn write_hashes(rows: &BTreeMap<String, String>) {
    let mut text = String::from(
        "# Trace hashes of tests/tests/trace_hash.rs: run name, FNV-1a hash of every pose,\n\
         # mode and event, then readable facts. Regenerate (only for a deliberate behaviour\n\
         # change, in its own commit):\n\
         #   BUGSIM_RECORD_TRACES=1 cargo test -p bug-tests --test trace_hash\n",
    );
    for (k, v) in rows {
        let _ = writeln!(text, "{k} {v}");
    }
    let path = hashes_path();
    std::fs::create_dir_all(path.parent().expect("parent")).expect("create tests/data");
    std::fs::write(&path, text).expect("write trace hashes");
}

/// Runs the named scenarios (two threads) and checks or records them.
fn check(runs: Vec<(String, Scenario)>) {
    let names: Vec<String> = runs.iter().map(|(n, _)| n.clone()).collect();
    let queue = Mutex::new(runs.into_iter().enumerate().collect::<Vec<_>>());
    let results = Mutex::new(BTreeMap::new());
    std::thread::scope(|s| {
        for _ in 0..2 {
            s.spawn(|| {
                loop {
                    let next = queue.lock().expect("queue").pop();
                    let Some((_, (name, scenario))) = next else { break };
                    let line = run_hash(scenario);
                    results.lock().expect("results").insert(name, line);
                }
            });
        }
    });
    let got = results.into_inner().expect("results");
    let _guard = FILE.lock().expect("file lock");
    let mut recorded = read_hashes();
    if std::env::var_os("BUGSIM_RECORD_TRACES").is_some() {
        recorded.extend(got);
        write_hashes(&recorded);
        return;
    }
    let mut wrong = String::new();
    for name in &names {
        let want = recorded.get(name).map_or("(not recorded)", String::as_str);
        let have = &got[name];
        if want != have {
            let _ = writeln!(wrong, "{name}\n  recorded {want}\n  now      {have}");
        }
    }
    assert!(wrong.is_empty(), "traces differ from the recorded ones:\n{wrong}");
}

fn all_maps() -> Vec<&'static str> {
    let mut maps = vec!["default"];
    maps.extend_from_slice(TEST_MAPS);
    maps
}

fn map_runs(algorithm: AlgorithmKind, step: f64) -> Vec<(String, Scenario)> {
    all_maps()
        .into_iter()
        .map(|m| {
            let name = format!("{}/{m}/step{step}", algorithm.name());
            (name, standard_scenario(m, algorithm, step))
        })
        .collect()
}

/// Every map in maps/ is covered: a new map without rows fails here.
#[test]
fn every_shipped_map_is_in_the_run_list() {
    let mut on_disk: Vec<String> = std::fs::read_dir(repo_root().join("maps"))
        .expect("maps/")
        .filter_map(|e| e.ok())
        .filter_map(|e| e.file_name().to_str()?.strip_suffix(".png").map(str::to_string))
        .collect();
    on_disk.sort();
    let mut listed: Vec<String> = all_maps().into_iter().map(str::to_string).collect();
    listed.sort();
    assert_eq!(on_disk, listed);
}

#[test]
fn polyline_bug_on_the_maps_at_step_1() {
    check(map_runs(AlgorithmKind::PolylineBug, 1.0));
}

#[test]
fn polyline_bug_on_the_maps_at_step_0_02() {
    check(map_runs(AlgorithmKind::PolylineBug, 0.02));
}

#[test]
fn arc_bug_on_the_maps_at_step_1() {
    check(map_runs(AlgorithmKind::ArcBug, 1.0));
}

#[test]
fn arc_bug_on_the_maps_at_step_0_02() {
    check(map_runs(AlgorithmKind::ArcBug, 0.02));
}

/// The same 100 maps for both algorithms, from a fixed seed.
fn random_runs(algorithm: AlgorithmKind) -> Vec<(String, Scenario)> {
    let rng = TestRng::from_seed(RngAlgorithm::ChaCha, &RANDOM_SEED);
    let mut runner = TestRunner::new_with_rng(Config::default(), rng);
    let strategy = random_scenario(algorithm);
    (0..RANDOM_MAPS)
        .map(|i| {
            let scenario = strategy.new_tree(&mut runner).expect("random map").current();
            (format!("{}/random{i:03}", algorithm.name()), scenario)
        })
        .collect()
}

#[test]
fn polyline_bug_on_100_random_maps() {
    check(random_runs(AlgorithmKind::PolylineBug));
}

#[test]
fn arc_bug_on_100_random_maps() {
    check(random_runs(ALGORITHMS[1]));
}

/// The two algorithms' random runs start from the same maps.
#[test]
fn both_algorithms_get_the_same_random_maps() {
    let a = random_runs(ALGORITHMS[0]);
    let b = random_runs(ALGORITHMS[1]);
    for ((_, x), (_, y)) in a.iter().zip(&b) {
        assert_eq!((x.start, x.goal), (y.start, y.goal));
        assert!(x.map == y.map, "same cells");
    }
}
