//! bug-web's GUI tests, one binary (linking egui, wgpu and the app once):
//! the whole window driven headless through egui_kittest — widgets found
//! by label and clicked, the app read through its accessors and changed
//! through its actions.

extern crate alloc;

mod algorithms;
mod api;
mod common;
mod compare;
mod editing;
mod help_pages;
mod menus;
mod preset;
mod reach;
mod replay;
mod share;
