//! # bug-web — bugsim's window, in the browser and on the desktop
//!
//! An eframe app on the wgpu renderer that reproduces the window of patent
//! CN 104020674 A (claims 5–6): menu bar, tool bar, animated display, legend,
//! plus a status bar and a help browser. It holds no engine logic: maps,
//! parameters, validation and the simulation all come from `bug-core`.
//!
//! Entry points: [`BugApp`] (the `eframe::App`), [`Action`] (everything the
//! menus, tool bar, keyboard, mouse and JavaScript API ask of it, applied by
//! `BugApp::apply`), [`Document`] (the scenario
//! file: map, start, goal, algorithm, parameters, marks), [`sizing`] (the
//! patent's mouse-sizing formulas) and [`api`] (the state and commands behind
//! the `window.bugsim` JavaScript API). Natively `main.rs` opens a window; on
//! wasm32 the `start` function in `web.rs` runs the app on the canvas
//! `the_canvas_id`.

extern crate alloc;

pub mod action;
pub mod api;
pub mod app;
pub mod compare;
pub mod compare_window;
pub mod dialogs;
pub mod document;
pub mod files;
pub mod help;
pub mod history;
pub mod legend;
pub mod markdown;
pub mod markers;
pub mod menu;
pub mod notice;
pub mod params_dialog;
pub mod placement;
pub mod reach_readout;
pub mod replay;
pub mod run;
pub mod share;
pub mod sizing;
pub mod sizing_window;
pub mod status;
pub mod timeline;
pub mod toolbar;
pub mod tools;
pub mod view;

#[cfg(not(target_arch = "wasm32"))]
pub mod native;
#[cfg(target_arch = "wasm32")]
pub mod web;

pub use action::Action;
pub use app::BugApp;
pub use document::{Document, Mark};
