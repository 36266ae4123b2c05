//! Every help page opens and lays out (every glyph it uses exists in the
//! app's fonts: the harness panics on a missing glyph), and the pictures
//! of the help are made from the app itself (`--ignored`, needs a GPU or
//! the software Vulkan driver).

mod common;

use bug_core::prelude::*;
use bug_web::BugApp;
use bug_web::sizing::SizingKind;
use common::*;

#[test]
fn every_help_page_opens_and_renders_its_text() {
    let mut h = harness();
    for p in bug_web::help::PAGES {
        h.state_mut().help.open_page(p.id);
        frames(&mut h, 2);
        assert_eq!(h.state().help.page, p.id);
        assert!(
            shows(&h, &format!("#help/{}", p.id)),
            "{}: the page address is shown",
            p.id
        );
    }
}

fn save(h: &mut egui_kittest::Harness<'_, BugApp>, name: &str) {
    let img = h.render().expect("render (needs wgpu: a GPU or mesa-vulkan-drivers)");
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/help/img/").to_string() + name;
    img.save(&path).expect("write the picture");
}

fn rendering_harness(app: BugApp) -> egui_kittest::Harness<'static, BugApp> {
    let mut h = egui_kittest::Harness::builder()
        .with_size(egui::vec2(1280.0, 760.0))
        .with_max_steps(16)
        .wgpu()
        .build_ui_state(|ui, app: &mut BugApp| app.show(ui), app);
    h.run_steps(3);
    h
}

fn finished(kind: AlgorithmKind) -> BugApp {
    let mut app = BugApp::default();
    app.doc.algorithm = kind;
    let doc = app.doc.clone();
    let _ = app.runner.finish(&doc);
    app
}

#[test]
#[ignore = "writes help/img/*.png; run with --ignored where wgpu can render"]
fn make_help_pictures() {
    let mut h = rendering_harness(BugApp::default());
    save(&mut h, "window.png");

    let mut h = rendering_harness(finished(AlgorithmKind::PolylineBug));
    save(&mut h, "polyline-run.png");

    let mut h = rendering_harness(finished(AlgorithmKind::ArcBug));
    save(&mut h, "arc-run.png");

    let mut app = BugApp::default();
    app.params_dialog.open(&Params::default());
    let mut h = rendering_harness(app);
    save(&mut h, "parameters.png");

    let mut app = BugApp::default();
    app.settings.view.zoom = 3.0;
    app.settings.view.pan = [-200.0, 0.0];
    app.sizing.begin(SizingKind::Arc);
    app.sizing.click(Point::new(15.0, 12.0));
    app.sizing.click(Point::new(65.0, 16.0));
    let mut h = rendering_harness(app);
    h.hover_at(screen(&h, Point::new(160.0, 181.0)));
    h.run_steps(2);
    save(&mut h, "sizing.png");
}
