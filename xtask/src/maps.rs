//! `cargo xtask gen-maps`: draws the maps the project ships in `maps/`.
//!
//! The maps are drawn from rectangles in world coordinates (X right, Y up,
//! origin at the bottom-left corner, one unit per pixel) so a reader can see
//! each scenario's geometry here. Run it after changing a map; the PNGs are
//! committed because the GUI embeds `default.png`.

use std::path::Path;

use anyhow::{Context, Result};
use image::{GrayImage, Luma};

/// An axis-aligned obstacle rectangle [x0, x1) × [y0, y1) in world units.
type Rect = (u32, u32, u32, u32);

struct MapSpec {
    name: &'static str,
    width: u32,
    height: u32,
    obstacles: Vec<Rect>,
}

/// The test maps are 400 × 240 with start (60, 120) heading 0° and goal
/// (340, 120), 280 apart as the patent's default walk distance.
fn specs() -> Vec<MapSpec> {
    let small = |name, obstacles| MapSpec {
        name,
        width: 400,
        height: 240,
        obstacles,
    };
    vec![
        MapSpec {
            name: "default",
            width: 640,
            height: 400,
            obstacles: vec![
                // A block in the way of the default start (120, 200) → goal (400, 200).
                (190, 240, 165, 235),
                // A concave pocket opening toward the start, the goal behind it.
                (290, 345, 140, 155),
                (290, 345, 255, 270),
                (330, 345, 140, 270),
                // A wall with a gap, across the top.
                (60, 380, 320, 332),
                (440, 600, 320, 332),
                // Scattered blocks.
                (90, 150, 50, 100),
                (450, 520, 60, 110),
                (540, 580, 200, 290),
                (220, 260, 40, 90),
            ],
        },
        small("empty", vec![]),
        small("single_box", vec![(170, 230, 90, 150)]),
        small("wall_gap", vec![(190, 210, 0, 150), (190, 210, 210, 240)]),
        small(
            "pocket",
            vec![(180, 235, 70, 82), (180, 235, 158, 170), (223, 235, 70, 170)],
        ),
        small(
            "u_trap",
            vec![(130, 260, 40, 55), (130, 260, 185, 200), (245, 260, 40, 200)],
        ),
        small(
            "enclosed_goal",
            vec![
                (290, 390, 70, 80),
                (290, 390, 160, 170),
                (290, 300, 70, 170),
                (380, 390, 70, 170),
            ],
        ),
        // A slit 34 wide (1.4 × the car width 24 ≈ 33.6) in a full-height
        // wall, 25 above the straight line S–T so that reaching it needs a
        // real avoidance manoeuvre, not a straight walk.
        small("narrow_slit", vec![(190, 206, 0, 128), (190, 206, 162, 240)]),
        // Eight blocks whose passages are 50–64 wide: wider than the 48 the
        // polyline Bug's small arcs keep clear and the 38.4 a 30 × 24 body
        // needs to turn on the spot, so a careful car can thread them.
        small(
            "cluttered",
            vec![
                (110, 135, 100, 140),
                (180, 205, 20, 55),
                (180, 205, 185, 220),
                (250, 275, 100, 140),
                (310, 335, 25, 55),
                (310, 335, 185, 215),
                (55, 80, 180, 210),
                (40, 70, 30, 55),
            ],
        ),
    ]
}

fn draw(spec: &MapSpec) -> GrayImage {
    let mut img = GrayImage::from_pixel(spec.width, spec.height, Luma([255]));
    for &(x0, x1, y0, y1) in &spec.obstacles {
        for y in y0..y1.min(spec.height) {
            // World y up; image row 0 at the top.
            let row = spec.height - 1 - y;
            for x in x0..x1.min(spec.width) {
                img.put_pixel(x, row, Luma([0]));
            }
        }
    }
    img
}

/// Writes every map into `dir`.
pub fn generate(dir: &Path) -> Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    for spec in specs() {
        let path = dir.join(format!("{}.png", spec.name));
        draw(&spec)
            .save(&path)
            .with_context(|| format!("writing {}", path.display()))?;
        println!("wrote {}", path.display());
    }
    Ok(())
}
