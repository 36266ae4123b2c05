//! The fuzz targets: each takes any bytes, hands them to one reader of
//! outside input the way bugsim's own callers do, and uses what comes back
//! the way those callers use it. A target returns normally for every input;
//! a panic (or an assertion on a property every input must keep) is a crash.
//!
//! Where a target needs a choice besides the bytes (a flag, a scale), it
//! takes it from the input's length, so the file alone replays the run.

use alloc::borrow::Cow;
use alloc::string::String;
use std::path::{Component, Path, PathBuf};
use std::sync::OnceLock;

use bug_cli::hil::protocol::{Config, Session, encode};
use bug_core::io::{self, ScanFormat};
use bug_core::prelude::*;
use bug_web::Document;

/// Side limit for pictures: small, so that a 16 KiB input cannot ask for a
/// decode of minutes; the limit check itself is what is fuzzed.
pub const IMAGE_LIMIT: u32 = 256;

/// The bytes as text, the way a caller that read a file would see them
/// (invalid UTF-8 replaced, so every input still reaches the parser).
fn text(data: &[u8]) -> Cow<'_, str> {
    String::from_utf8_lossy(data)
}

/// Splits at the first NUL: the text part and the binary part.
fn split_nul(data: &[u8]) -> (&[u8], &[u8]) {
    match data.iter().position(|&b| b == 0) {
        Some(i) => (&data[..i], &data[i + 1..]),
        None => (data, &[]),
    }
}

/// Map pictures through [`io::load_image_map_bytes`] with a side limit.
pub fn image_map(data: &[u8]) {
    if let Ok(map) = io::load_image_map_bytes(data, "fuzz.png", IMAGE_LIMIT) {
        assert!(
            map.width() <= IMAGE_LIMIT && map.height() <= IMAGE_LIMIT,
            "the limit held"
        );
    }
}

/// Moving AI `.map` grids.
pub fn movingai_map(data: &[u8]) {
    if let Ok(map) = io::parse_movingai_map(&text(data), "fuzz.map") {
        // What `bugsim batch` does with a map it read: write it back out.
        let again = io::parse_movingai_map(&io::movingai_map_string(&map), "again.map");
        assert_eq!(
            again.ok().as_ref().map(OccupancyGrid::cells),
            Some(map.cells()),
            "round trip"
        );
    }
}

/// Moving AI `.scen` files, each problem turned into world points on a map.
pub fn movingai_scen(data: &[u8]) {
    let Ok(scen) = io::parse_scen(&text(data), "fuzz.scen") else {
        return;
    };
    let Ok(map) = OccupancyGrid::from_text(&["....", "....", "....", "...."]) else {
        return;
    };
    for e in &scen.entries {
        let _ = (
            e.map_file_name(),
            e.start_point(&map),
            e.goal_point(&map),
            e.optimal_world(&map),
        );
    }
    let _ = io::scen_string(&scen);
}

/// A folder of this process for the files a reader must open by path: in
/// memory (`/dev/shm`) where the system has one, else the temp folder.
/// Rewriting two files per input on a disk file system made `ros_map` four
/// times slower than `web_ros_map`, the same parse without files; the
/// reader still opens them by path either way.
fn scratch() -> Option<&'static Path> {
    static DIR: OnceLock<Option<PathBuf>> = OnceLock::new();
    DIR.get_or_init(|| {
        let name = format!("bug-fuzz-{}", std::process::id());
        [PathBuf::from("/dev/shm"), std::env::temp_dir()]
            .into_iter()
            .filter(|base| base.is_dir())
            .map(|base| base.join(&name))
            .find(|dir| std::fs::create_dir_all(dir).is_ok())
    })
    .as_deref()
}

/// Whether `p` is one plain file name (no folder, no `..`, not absolute), so
/// that the image a fuzzed YAML names stays inside the scratch folder.
fn plain_name(p: &Path) -> bool {
    let mut parts = p.components();
    matches!((parts.next(), parts.next()), (Some(Component::Normal(_)), None))
}

/// ROS map_server maps: YAML text, a NUL, then the image's bytes. The YAML is
/// parsed by [`io::parse_ros_yaml`]; when it names a plain file, both are
/// written to a scratch folder and read by [`io::load_ros_map_with_meta`], the
/// reader `bugsim` uses.
pub fn ros_map(data: &[u8]) {
    let (yaml, image) = split_nul(data);
    let Ok(meta) = io::parse_ros_yaml(&text(yaml), "fuzz.yaml") else {
        return;
    };
    let Some(dir) = scratch() else {
        return;
    };
    if !plain_name(&meta.image) || meta.image == Path::new("map.yaml") {
        return;
    }
    let yaml_path = dir.join("map.yaml");
    if std::fs::write(&yaml_path, yaml).is_err() || std::fs::write(dir.join(&meta.image), image).is_err() {
        return;
    }
    if let Ok((map, _)) = io::load_ros_map_with_meta(&yaml_path) {
        assert!(
            map.width() <= io::MAX_IMAGE_SIDE && map.height() <= io::MAX_IMAGE_SIDE,
            "the limit held"
        );
    }
}

/// A scan log in `format`, strict or lenient by the input's length, each scan
/// then turned into a [`Scan`] as mapping and replay do.
fn scan_log(data: &[u8], format: ScanFormat) {
    let lenient = !data.len().is_multiple_of(2);
    let Ok(log) = io::parse_scan_log(&text(data), "fuzz.log", format, lenient) else {
        return;
    };
    let _ = log.saturation_range();
    for s in log.scans.iter().take(8) {
        let scan = s.to_scan(log.max_range_for(s, None));
        assert_eq!(scan.ranges.len(), s.ranges.len(), "one range per beam");
    }
}

/// CARMEN logs.
pub fn scan_carmen(data: &[u8]) {
    scan_log(data, ScanFormat::Carmen);
}

/// JSON Lines scan logs.
pub fn scan_jsonl(data: &[u8]) {
    scan_log(data, ScanFormat::JsonLines);
}

/// CSV scan logs.
pub fn scan_csv(data: &[u8]) {
    scan_log(data, ScanFormat::Csv);
}

/// `--params FILE.toml` as `bugsim` reads it: TOML into [`Params`], then
/// validated; valid parameters build every algorithm's pilot and take one
/// decision on a fixed scan.
pub fn params_toml(data: &[u8]) {
    let Ok(params) = toml::from_str::<Params>(&text(data)) else {
        return;
    };
    if params.validate().is_err() {
        return;
    }
    let pose = Pose::new(0.0, 0.0, 0.0);
    let beams = 64;
    let spread = params.fov();
    let ranges = alloc::vec![params.sensor_range * 0.5; beams];
    let scan = Scan::from_ranges(
        pose,
        -spread / 2.0,
        spread / (beams as f64 - 1.0),
        params.sensor_range,
        ranges,
    );
    for &kind in AlgorithmKind::ALL {
        let mut pilot = Pilot::new(kind, &params, Point::new(100.0, 0.0));
        let _ = pilot.decide(0, pose, Some(&scan));
    }
}

/// The GUI's scenario file: read, validated as a run would, saved, and read
/// back to the same document.
pub fn web_scenario(data: &[u8]) {
    let Ok(doc) = Document::from_json(&text(data)) else {
        return;
    };
    let _ = doc.scenario().validate();
    let again = Document::from_json(&doc.to_json());
    assert_eq!(again.ok().as_ref(), Some(&doc), "a saved scenario reads back the same");
}

/// The GUI's ROS map decoder: YAML text, a NUL, then the image's bytes.
pub fn web_ros_map(data: &[u8]) {
    let (yaml, image) = split_nul(data);
    if let Ok(map) = bug_web::files::decode_ros_map("fuzz.yaml", &text(yaml), image) {
        assert!(
            map.width() <= io::MAX_IMAGE_SIDE && map.height() <= io::MAX_IMAGE_SIDE,
            "the limit held"
        );
    }
}

/// HIL protocol lines: one session per input, each line handed to it in
/// order; every reply must encode to JSON. The algorithm and the client's
/// scale (1 or 40) come from the input's length.
pub fn hil_protocol(data: &[u8]) {
    let kinds = AlgorithmKind::ALL;
    let mut session = Session::new(Config {
        algorithm: kinds[data.len() % kinds.len()],
        params: Params::default(),
        map: None,
        scale: if (data.len() / kinds.len()).is_multiple_of(2) {
            1.0
        } else {
            40.0
        },
    });
    for line in text(data).lines() {
        for reply in session.handle(line) {
            let line = encode(&reply);
            assert!(
                line.starts_with('{') && !line.contains('\n'),
                "one JSON object per line: {line}"
            );
        }
    }
}
