//! Makes the help's pictures from the app itself: renders five views of the
//! window and a run of each classic algorithm with egui_kittest on wgpu (a
//! GPU, or the software Vulkan driver of Debian's `mesa-vulkan-drivers`) and
//! writes them to `crates/bug-web/help/img/`.
//!
//! `cargo run -p bug-web --example help_pictures` after a change to what
//! those views show. `... --example help_pictures -- classic` makes only the
//! classic algorithms' pictures, `-- compare` only Run → Compare's,
//! `-- replay` only the timeline's.

use bug_core::prelude::*;
use bug_web::sizing::SizingKind;
use bug_web::{Action, BugApp};

type Harness = egui_kittest::Harness<'static, BugApp>;

fn save(h: &mut Harness, name: &str) -> Result<(), String> {
    let img = h
        .render()
        .map_err(|e| format!("render {name} (needs wgpu: a GPU or mesa-vulkan-drivers): {e}"))?;
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/help/img/").to_string() + name;
    img.save(&path).map_err(|e| format!("{path}: {e}"))?;
    println!("wrote {path}");
    Ok(())
}

fn rendering_harness(app: BugApp) -> Harness {
    let mut h = egui_kittest::Harness::builder()
        .with_size(egui::vec2(1280.0, 760.0))
        .with_max_steps(16)
        .wgpu()
        .build_ui_state(|ui, app: &mut BugApp| app.show(ui), app);
    h.run_steps(3);
    h
}

/// A smaller window than the others' (the picture is cropped to the map).
fn classic_harness(app: BugApp) -> Harness {
    let mut h = egui_kittest::Harness::builder()
        .with_size(egui::vec2(960.0, 600.0))
        .with_max_steps(16)
        .wgpu()
        .build_ui_state(|ui, app: &mut BugApp| app.show(ui), app);
    h.run_steps(3);
    h
}

/// A fresh window after `actions`, in order.
fn after(actions: Vec<Action>) -> Result<BugApp, String> {
    let mut app = BugApp::default();
    for action in actions {
        app.apply(action)?;
    }
    Ok(app)
}

fn finished(kind: AlgorithmKind) -> Result<BugApp, String> {
    after(vec![Action::SetAlgorithm(kind), Action::RunToEnd])
}

/// The classic algorithms' pages and the run each shows: the default map
/// at step 1, the run their "On the default map" paragraph quotes (at the
/// patent's step 0.02 Bug0 and DistBug run on toward the step limit there,
/// BENCHMARKS.md).
const CLASSIC: &[(AlgorithmKind, &str)] = &[
    (AlgorithmKind::Bug0, "bug0-run.png"),
    (AlgorithmKind::Bug1, "bug1-run.png"),
    (AlgorithmKind::Bug2, "bug2-run.png"),
    (AlgorithmKind::DistBug, "dist-bug-run.png"),
    (AlgorithmKind::Alg1, "alg1-run.png"),
    (AlgorithmKind::Alg2, "alg2-run.png"),
    (AlgorithmKind::TangentBug, "tangent-bug-run.png"),
];

/// A run of `kind` on the default map at step 1, to its end, with only the
/// trail, the car and the marks drawn (the sensor fan is the patent
/// algorithms' picture; here it would hide the path).
fn classic_run(kind: AlgorithmKind) -> Result<BugApp, String> {
    let params = Params {
        step: 1.0,
        ..Params::default()
    };
    let view = bug_web::view::ViewSettings {
        show_rays: false,
        show_tentacle: false,
        ..Default::default()
    };
    after(vec![
        Action::SetAlgorithm(kind),
        Action::SetParams(params),
        Action::SetView(view),
        Action::RunToEnd,
    ])
}

/// Saves the map as the window shows it (a few pixels round it), as a PNG
/// at the best compression: the pictures stay small.
fn save_map_view(h: &mut Harness, name: &str) -> Result<(), String> {
    let img = h
        .render()
        .map_err(|e| format!("render {name} (needs wgpu: a GPU or mesa-vulkan-drivers): {e}"))?;
    let doc = h.state().doc();
    let t = h.state().view_transform().ok_or("the display was not shown")?;
    let corners = [
        t.to_screen(Point::new(0.0, 0.0)),
        t.to_screen(Point::new(f64::from(doc.map.width()), f64::from(doc.map.height()))),
    ];
    let rect = egui::Rect::from_two_pos(corners[0], corners[1]).expand(4.0);
    let scale = h.ctx.pixels_per_point();
    let (x, y) = (
        (rect.min.x * scale).max(0.0) as u32,
        (rect.min.y * scale).max(0.0) as u32,
    );
    let w = ((rect.width() * scale) as u32).min(img.width() - x);
    let hgt = ((rect.height() * scale) as u32).min(img.height() - y);
    let crop = image::imageops::crop_imm(&img, x, y, w, hgt).to_image();
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/help/img/").to_string() + name;
    let file = std::fs::File::create(&path).map_err(|e| format!("{path}: {e}"))?;
    let encoder = image::codecs::png::PngEncoder::new_with_quality(
        std::io::BufWriter::new(file),
        image::codecs::png::CompressionType::Best,
        image::codecs::png::FilterType::Adaptive,
    );
    crop.write_with_encoder(encoder).map_err(|e| format!("{path}: {e}"))?;
    println!("wrote {path}");
    Ok(())
}

/// Run → Compare of four algorithms on the default scenario (the patent's
/// step), run to the end: the window with the results table.
fn compare_picture() -> Result<(), String> {
    let entries = [
        AlgorithmKind::PolylineBug,
        AlgorithmKind::ArcBug,
        AlgorithmKind::Bug2,
        AlgorithmKind::TangentBug,
    ]
    .into_iter()
    .map(bug_web::compare::CompareEntry::on_document)
    .collect();
    let app = after(vec![Action::StartCompare(entries), Action::RunToEnd])?;
    save(&mut rendering_harness(app), "compare.png")
}

/// The default polyline Bug run, finished, then scrubbed back on the
/// timeline to a cycle where the car follows the first obstacle.
fn replay_picture() -> Result<(), String> {
    let app = after(vec![Action::RunToEnd, Action::ReplayAt(Some(4_000))])?;
    save(&mut rendering_harness(app), "replay.png")
}

fn main() -> Result<(), String> {
    let only = std::env::args().nth(1);
    match only.as_deref() {
        Some("compare") => return compare_picture(),
        Some("replay") => return replay_picture(),
        _ => {}
    }
    compare_picture()?;
    replay_picture()?;
    for &(kind, name) in CLASSIC {
        save_map_view(&mut classic_harness(classic_run(kind)?), name)?;
    }
    if std::env::args().nth(1).as_deref() == Some("classic") {
        return Ok(());
    }
    save(&mut rendering_harness(BugApp::default()), "window.png")?;
    save(
        &mut rendering_harness(finished(AlgorithmKind::PolylineBug)?),
        "polyline-run.png",
    )?;
    save(&mut rendering_harness(finished(AlgorithmKind::ArcBug)?), "arc-run.png")?;
    save(
        &mut rendering_harness(after(vec![Action::OpenParams])?),
        "parameters.png",
    )?;

    // Arc Bug sizing after two guided clicks, the pointer on the third.
    let view = bug_web::view::ViewSettings {
        zoom: 3.0,
        pan: [-200.0, 0.0],
        ..Default::default()
    };
    let app = after(vec![
        Action::SetView(view),
        Action::BeginSizing(SizingKind::Arc),
        Action::SizingClick(Point::new(15.0, 12.0)),
        Action::SizingClick(Point::new(65.0, 16.0)),
    ])?;
    let mut h = rendering_harness(app);
    let at = h
        .state()
        .view_transform()
        .ok_or("the display was not shown")?
        .to_screen(Point::new(160.0, 181.0));
    h.hover_at(at);
    h.run_steps(2);
    save(&mut h, "sizing.png")
}
