//! `cargo run -p bug-web`: the bugsim window on the desktop. In the browser
//! the same app starts from `web.rs` instead (the wasm32 build of the library).

#[cfg(not(target_arch = "wasm32"))]
fn main() -> eframe::Result {
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("bugsim — Bug obstacle avoidance")
            .with_app_id("bugsim")
            .with_inner_size([1280.0, 800.0])
            .with_min_inner_size([640.0, 420.0])
            .with_drag_and_drop(true),
        ..Default::default()
    };
    eframe::run_native("bugsim", options, Box::new(|cc| Ok(Box::new(bug_web::BugApp::new(cc)))))
}

/// On wasm32 the library's `#[wasm_bindgen(start)]` function runs the app.
#[cfg(target_arch = "wasm32")]
fn main() {}
