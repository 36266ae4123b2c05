//! `bugsim map convert` and `bugsim map info`: round trips between images,
//! Moving AI `.map` and ROS map_server maps, on hand-made files and on the
//! real ones in ../shared/data.

use std::path::Path;

use bug_core::io::{load_image_map, load_map_file, load_movingai_map, load_ros_map};
use crate::common::*;
use image::{GrayImage, Luma, RgbImage};

/// A 5 × 3 picture: black = obstacle.
fn tiny_png(dir: &Path) -> std::path::PathBuf {
    let rows = ["#..#.", ".....", "##..#"];
    let mut img = GrayImage::new(5, 3);
    for (r, row) in rows.iter().enumerate() {
        for (c, ch) in row.chars().enumerate() {
            img.put_pixel(c as u32, r as u32, Luma([if ch == '#' { 0 } else { 255 }]));
        }
    }
    let p = dir.join("tiny.png");
    img.save(&p).expect("save png");
    p
}

#[test]
fn image_to_movingai_to_image_keeps_every_cell() {
    let t = tempfile::tempdir().expect("tempdir");
    let png = tiny_png(t.path());
    assert_ok(&run_in(t.path(), &["map", "convert", "tiny.png", "tiny.map"]));
    let text = std::fs::read_to_string(t.path().join("tiny.map")).expect("map written");
    assert_eq!(text, "type octile\nheight 3\nwidth 5\nmap\n@..@.\n.....\n@@..@\n");
    assert_ok(&run_in(t.path(), &["map", "convert", "tiny.map", "back.png"]));
    let a = load_image_map(&png).expect("png");
    let b = load_image_map(&t.path().join("back.png")).expect("back");
    assert_eq!(a.cells(), b.cells());
}

/// map_server's rule, written out here independently of bug-core: p =
/// (255 − v)/255; occupied above 0.65, free below 0.196, unknown between
/// (an obstacle for bugsim).
fn ros_blocked(v: u8, negate: bool) -> bool {
    let v = f64::from(v);
    let p = if negate { v / 255.0 } else { (255.0 - v) / 255.0 };
    p >= 0.196
}

#[test]
fn tiny_ros_map_reads_thresholds_and_origin_and_converts() {
    let t = tempfile::tempdir().expect("tempdir");
    // Values: occupied 0, free 254, unknown 205, Levine's free grey 216.
    let values = [[0u8, 254, 205, 216], [254, 254, 0, 254]];
    let mut img = GrayImage::new(4, 2);
    for (r, row) in values.iter().enumerate() {
        for (c, &v) in row.iter().enumerate() {
            img.put_pixel(c as u32, r as u32, Luma([v]));
        }
    }
    img.save(t.path().join("m.pgm")).expect("pgm");
    write(
        t.path(),
        "m.yaml",
        "image: m.pgm\nresolution: 0.5\norigin: [-1.0, 2.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
    );
    let g = load_ros_map(&t.path().join("m.yaml")).expect("ros map");
    let expected: Vec<bool> = values.iter().flatten().map(|&v| ros_blocked(v, false)).collect();
    assert_eq!(g.cells(), expected.as_slice());
    assert_eq!(expected, vec![true, false, true, false, false, false, true, false]);
    // The lower-left pixel's corner is the origin: cell (0, 1) spans
    // x ∈ [-1, -0.5], y ∈ [2, 2.5].
    assert_eq!((g.cell_size(), g.origin().x, g.origin().y), (0.5, -1.0, 2.0));
    assert_eq!(g.cell_of(bug_core::geom::Point::new(-0.75, 2.25)), (0, 1));
    let info = assert_ok(&run_in(t.path(), &["map", "info", "m.yaml", "--json"]));
    let v: serde_json::Value = serde_json::from_str(&info).expect("json");
    assert_eq!(v["origin"], serde_json::json!([-1.0, 2.0]));
    assert_eq!(v["cell_size"], serde_json::json!(0.5));
    assert_eq!(v["free_cells"], serde_json::json!(5));
    // ROS → image → the same cells.
    assert_ok(&run_in(t.path(), &["map", "convert", "m.yaml", "m.png"]));
    assert_eq!(load_image_map(&t.path().join("m.png")).expect("png").cells(), g.cells());
    // Image → ROS with a resolution, and back.
    assert_ok(&run_in(
        t.path(),
        &["map", "convert", "m.png", "out.yaml", "--scale", "0.05"],
    ));
    let yaml = std::fs::read_to_string(t.path().join("out.yaml")).expect("yaml");
    assert!(
        yaml.contains("image: out.pgm") && yaml.contains("resolution: 0.05"),
        "{yaml}"
    );
    let back = load_ros_map(&t.path().join("out.yaml")).expect("reload");
    assert_eq!((back.cells(), back.cell_size()), (g.cells(), 0.05));
}

#[test]
fn info_counts_free_share_and_regions() {
    let t = tempfile::tempdir().expect("tempdir");
    write(
        t.path(),
        "two.map",
        "type octile\nheight 3\nwidth 5\nmap\n..@..\n..@..\n@@@.G\n",
    );
    let out = assert_ok(&run_in(t.path(), &["map", "info", "two.map"]));
    assert!(out.contains("5 x 3 cells"), "{out}");
    assert!(out.contains("66.67 % (10 cells)"), "{out}");
    assert!(out.contains("free regions 2 (4-connected; largest 6 cells"), "{out}");
    write(t.path(), "room.map", ROOM_MAP);
    let v: serde_json::Value =
        serde_json::from_str(&assert_ok(&run_in(t.path(), &["map", "info", "room.map", "--json"]))).expect("json");
    // 10 + 9 + 9 + 9 + 10 + 8 free cells (T is trees, S swamp is passable).
    assert_eq!((v["free_cells"].as_u64(), v["regions"].as_u64()), (Some(55), Some(1)));
}

#[test]
fn map_errors_are_one_line_with_file_and_line() {
    let t = tempfile::tempdir().expect("tempdir");
    assert_error(
        &run_in(t.path(), &["map", "info", "nope.png"]),
        "nope.png: No such file",
    );
    write(t.path(), "bad.map", "type octile\nheight 2\nwidth 3\nmap\n...\n.x.\n");
    assert_error(
        &run_in(t.path(), &["map", "info", "bad.map"]),
        "bad.map:6: column 2: unknown terrain 'x'",
    );
    write(t.path(), "bad.yaml", "image: m.pgm\nresolution: 0.1\norigin: [0, 0]\n");
    assert_error(
        &run_in(t.path(), &["map", "info", "bad.yaml"]),
        "bad.yaml:3: origin: expected [x, y, yaw]",
    );
    write(
        t.path(),
        "lost.yaml",
        "image: gone.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n",
    );
    assert_error(&run_in(t.path(), &["map", "info", "lost.yaml"]), "gone.pgm");
    GrayImage::new(9000, 1).save(t.path().join("wide.png")).expect("png");
    assert_error(
        &run_in(t.path(), &["map", "convert", "wide.png", "w.map"]),
        "wide.png: image is 9000 x 1, larger than the limit 8192 x 8192",
    );
}

#[test]
fn real_movingai_maps_round_trip_through_images() {
    let Some(data) = shared_data("real_movingai_maps_round_trip_through_images") else {
        return;
    };
    let t = tempfile::tempdir().expect("tempdir");
    let dir = data.join("movingai/maps");
    let mut seen = 0;
    for entry in std::fs::read_dir(&dir).expect("maps dir") {
        let path = entry.expect("entry").path();
        if path.extension().and_then(|e| e.to_str()) != Some("map") {
            continue;
        }
        let original = load_movingai_map(&path).expect("real map parses");
        // Independent count of obstacles straight from the text.
        let text = std::fs::read_to_string(&path).expect("text");
        let blocked = text
            .lines()
            .skip(4)
            .flat_map(|l| l.trim_end_matches('\r').chars())
            .filter(|c| matches!(c, '@' | 'O' | 'T' | 'W'))
            .count();
        assert_eq!(
            original.cells().iter().filter(|&&o| o).count(),
            blocked,
            "{}",
            path.display()
        );
        let png = t.path().join("m.png");
        let map = t.path().join("m.map");
        assert_ok(
            &bugsim()
                .args(["map", "convert"])
                .arg(&path)
                .arg(&png)
                .output()
                .expect("runs"),
        );
        assert_ok(
            &bugsim()
                .args(["map", "convert"])
                .arg(&png)
                .arg(&map)
                .output()
                .expect("runs"),
        );
        assert_eq!(load_image_map(&png).expect("png").cells(), original.cells());
        assert_eq!(load_movingai_map(&map).expect("map").cells(), original.cells());
        seen += 1;
    }
    assert_eq!(seen, 13, "the 13 maps of SOURCES.md");
}

#[test]
fn real_ros_maps_convert_to_images_cell_for_cell() {
    let Some(data) = shared_data("real_ros_maps_convert_to_images_cell_for_cell") else {
        return;
    };
    let t = tempfile::tempdir().expect("tempdir");
    let cases = [
        ("willow_garage/willow-full.yaml", "willow-full.pgm", 0.1),
        ("mit_building_31/building_31.yaml", "building_31.png", 0.05),
        ("mit_stata_basement/stata_basement.yaml", "stata_basement.png", 0.0504),
        ("upenn_levine/levine.yaml", "levine.png", 0.05),
        ("turtlebot3_world/map.yaml", "map.pgm", 0.05),
    ];
    for (yaml, image, resolution) in cases {
        let yaml = data.join("ros_maps").join(yaml);
        let grid = load_map_file(&yaml).expect("ros map loads");
        assert_eq!(grid.cell_size(), resolution, "{}", yaml.display());
        // Independent reading: channels averaged, map_server thresholds.
        let img: RgbImage = image::open(yaml.with_file_name(image)).expect("image").to_rgb8();
        let expected: Vec<bool> = img
            .pixels()
            .map(|p| ros_blocked(((u32::from(p[0]) + u32::from(p[1]) + u32::from(p[2])) / 3) as u8, false))
            .collect();
        assert_eq!(grid.cells(), expected.as_slice(), "{}", yaml.display());
        let png = t.path().join("r.png");
        assert_ok(
            &bugsim()
                .args(["map", "convert"])
                .arg(&yaml)
                .arg(&png)
                .output()
                .expect("runs"),
        );
        assert_eq!(
            load_image_map(&png).expect("png").cells(),
            grid.cells(),
            "{}",
            yaml.display()
        );
    }
}
