//! Native (desktop) pieces: the path prompt that stands in for the
//! browser's file picker and downloads.
//!
//! Entry point: [`PathPrompt`]. Open asks for a path and reads it; Save
//! asks for a path (default: the file name in the current directory) and
//! writes it. Errors name the path and leave the prompt open.

use std::path::PathBuf;

use crate::files::{FileKind, Incoming};
use crate::notice::Notices;

/// What the prompt does on OK.
#[derive(Debug, Clone, PartialEq)]
enum Purpose {
    Open(FileKind),
    Save(Vec<u8>),
}

/// A small window asking for a file path.
#[derive(Debug, Clone, PartialEq)]
pub struct PathPrompt {
    purpose: Purpose,
    path: String,
    error: Option<String>,
}

/// What the prompt did this frame.
#[derive(Debug)]
pub enum PromptResult {
    /// Still open.
    Open,
    /// Closed (cancelled or saved).
    Closed,
    /// A file was read.
    Read(Incoming),
}

impl PathPrompt {
    /// A prompt to open a file as `kind`.
    pub fn open(kind: FileKind) -> Self {
        Self {
            purpose: Purpose::Open(kind),
            path: String::new(),
            error: None,
        }
    }

    /// A prompt to save `bytes`, proposing `name` in the current directory.
    pub fn save(name: &str, bytes: Vec<u8>) -> Self {
        let dir = std::env::current_dir().unwrap_or_default();
        Self {
            purpose: Purpose::Save(bytes),
            path: dir.join(name).display().to_string(),
            error: None,
        }
    }

    /// Replaces the path typed.
    pub fn set_path(&mut self, path: &str) {
        self.path = path.to_string();
    }

    /// Shows the prompt.
    pub fn show(&mut self, ctx: &egui::Context, notices: &mut Notices) -> PromptResult {
        let title = match self.purpose {
            Purpose::Open(FileKind::Map) => "Open map",
            Purpose::Open(FileKind::Scenario) => "Open scenario",
            Purpose::Save(_) => "Save as",
        };
        let mut result = PromptResult::Open;
        egui::Window::new(title)
            .collapsible(false)
            .pivot(egui::Align2::CENTER_CENTER)
            .default_pos(ctx.content_rect().center())
            .show(ctx, |ui| {
                ui.label("Path:");
                let r = ui.add(egui::TextEdit::singleline(&mut self.path).desired_width(420.0));
                let enter = r.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
                if let Some(e) = &self.error {
                    ui.colored_label(egui::Color32::RED, e);
                }
                ui.horizontal(|ui| {
                    let ok = match self.purpose {
                        Purpose::Open(_) => "Open",
                        Purpose::Save(_) => "Save",
                    };
                    if ui.button(ok).clicked() || enter {
                        result = self.confirm(notices);
                    }
                    if ui.button("Cancel").clicked() {
                        result = PromptResult::Closed;
                    }
                });
            });
        result
    }

    fn confirm(&mut self, notices: &mut Notices) -> PromptResult {
        let path = PathBuf::from(self.path.trim());
        match &self.purpose {
            Purpose::Open(kind) => match std::fs::read(&path) {
                Ok(bytes) => PromptResult::Read(Incoming {
                    kind: Some(*kind),
                    name: path
                        .file_name()
                        .map_or_else(|| path.display().to_string(), |n| n.to_string_lossy().into_owned()),
                    bytes,
                }),
                Err(e) => {
                    self.error = Some(format!("{}: {e}", path.display()));
                    PromptResult::Open
                }
            },
            Purpose::Save(bytes) => match std::fs::write(&path, bytes) {
                Ok(()) => {
                    notices.info(format!("Saved {}", path.display()));
                    PromptResult::Closed
                }
                Err(e) => {
                    self.error = Some(format!("{}: {e}", path.display()));
                    PromptResult::Open
                }
            },
        }
    }
}
