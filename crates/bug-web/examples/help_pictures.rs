//! Makes the help's pictures from the app itself: renders five views with
//! egui_kittest on wgpu (a GPU, or the software Vulkan driver of Debian's
//! `mesa-vulkan-drivers`) and writes them to `crates/bug-web/help/img/`.
//!
//! `cargo run -p bug-web --example help_pictures` after a change to what
//! those views show.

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

fn main() -> Result<(), String> {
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
