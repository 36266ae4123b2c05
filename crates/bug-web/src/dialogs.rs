//! The small dialogs: File → New map…, the label of a new mark and the
//! link File → Copy link made.
//!
//! Entry points: [`NewMapDialog`], [`MarkDialog`], [`ShareDialog`]. Each owns its state and
//! its `show(&mut self, ctx, …)` hands back what the user asked for, which
//! the app turns into an action (egui_demo_lib's per-window `ui(&mut self)`).

use bug_core::prelude::*;

use crate::document::Mark;

/// File → New map…: the size of the new map.
#[derive(Debug, Clone, PartialEq)]
pub struct NewMapDialog {
    open: bool,
    width: String,
    height: String,
    error: Option<String>,
}

impl Default for NewMapDialog {
    fn default() -> Self {
        Self {
            open: false,
            width: "640".into(),
            height: "400".into(),
            error: None,
        }
    }
}

impl NewMapDialog {
    /// Opens the dialog on the default size, 640 × 400.
    pub fn open(&mut self) {
        *self = Self {
            open: true,
            ..Self::default()
        };
    }

    /// Closes it (the map was made).
    pub fn close(&mut self) {
        self.open = false;
    }

    /// Whether it is shown.
    pub fn is_open(&self) -> bool {
        self.open
    }

    /// The width and height texts.
    pub fn size_text(&self) -> (&str, &str) {
        (&self.width, &self.height)
    }

    /// Sets the width and height texts (as typing would).
    pub fn set_size_text(&mut self, width: &str, height: &str) {
        self.width = width.to_string();
        self.height = height.to_string();
    }

    /// Shows why the size was refused; the dialog stays open.
    pub fn reject(&mut self, message: String) {
        self.error = Some(message);
    }

    /// Shows the dialog when open; returns the size when Create is pressed
    /// on two whole numbers no larger than the image limit.
    pub fn show(&mut self, ctx: &egui::Context) -> Option<(u32, u32)> {
        if !self.open {
            return None;
        }
        let mut size = None;
        egui::Window::new("New map")
            .collapsible(false)
            .resizable(false)
            .show(ctx, |ui| {
                egui::Grid::new("new_map_grid").show(ui, |ui| {
                    ui.label("Width (cells)");
                    ui.text_edit_singleline(&mut self.width);
                    ui.end_row();
                    ui.label("Height (cells)");
                    ui.text_edit_singleline(&mut self.height);
                    ui.end_row();
                });
                if let Some(e) = &self.error {
                    ui.colored_label(egui::Color32::RED, e);
                }
                ui.horizontal(|ui| {
                    if ui.button("Create").clicked() {
                        size = self.parse();
                    }
                    if ui.button("Cancel").clicked() {
                        self.open = false;
                    }
                });
            });
        size
    }

    fn parse(&mut self) -> Option<(u32, u32)> {
        let max = bug_core::io::MAX_IMAGE_SIDE;
        match (self.width.trim().parse::<u32>(), self.height.trim().parse::<u32>()) {
            (Ok(w), Ok(h)) if w <= max && h <= max => return Some((w, h)),
            (Ok(_), Ok(_)) => self.error = Some(format!("a side may be at most {max} cells")),
            _ => self.error = Some("width and height must be whole numbers".to_string()),
        }
        None
    }
}

/// A mark waiting for its label.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct MarkDialog {
    at: Option<Point>,
    label: String,
}

impl MarkDialog {
    /// Asks for the label of a mark at `at`.
    pub fn ask(&mut self, at: Point) {
        self.at = Some(at);
        self.label.clear();
    }

    /// Whether a label is being asked for.
    pub fn is_open(&self) -> bool {
        self.at.is_some()
    }

    /// Sets the label (as typing would).
    pub fn set_label(&mut self, label: &str) {
        self.label = label.to_string();
    }

    /// Shows the dialog when open; returns the mark on Add mark (or Enter).
    /// An empty label becomes `M<n>`, `n` being one more than the marks
    /// there are (`marks`).
    pub fn show(&mut self, ctx: &egui::Context, marks: usize) -> Option<Mark> {
        let at = self.at?;
        let mut mark = None;
        egui::Window::new("New mark")
            .collapsible(false)
            .resizable(false)
            .show(ctx, |ui| {
                ui.label(format!("Mark at ({:.1}, {:.1})", at.x, at.y));
                let r = ui.add(egui::TextEdit::singleline(&mut self.label).hint_text("label"));
                let enter = r.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
                ui.horizontal(|ui| {
                    if ui.button("Add mark").clicked() || enter {
                        let label = if self.label.trim().is_empty() {
                            format!("M{}", marks + 1)
                        } else {
                            self.label.trim().to_string()
                        };
                        mark = Some(Mark {
                            x: at.x,
                            y: at.y,
                            label,
                        });
                        self.at = None;
                    }
                    if ui.button("Cancel").clicked() {
                        self.at = None;
                    }
                });
            });
        mark
    }
}

/// File → Copy link: shows the link just copied, so the user sees what is
/// on the clipboard (and can copy it by hand where the clipboard is denied).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ShareDialog {
    link: Option<String>,
}

impl ShareDialog {
    /// Shows `link`.
    pub fn open(&mut self, link: String) {
        self.link = Some(link);
    }

    /// Closes it.
    pub fn close(&mut self) {
        self.link = None;
    }

    /// The link shown, while open.
    pub fn link(&self) -> Option<&str> {
        self.link.as_deref()
    }

    /// Shows the window when open: the link's length, the link itself
    /// (selectable, not editable), Copy again and Close.
    pub fn show(&mut self, ctx: &egui::Context) {
        let Some(link) = &self.link else {
            return;
        };
        let mut close = false;
        egui::Window::new("Share link")
            .collapsible(false)
            .resizable(false)
            .default_width(480.0)
            .show(ctx, |ui| {
                ui.label(format!(
                    "Link copied to the clipboard ({} characters). Opening it shows this scenario.",
                    link.chars().count()
                ));
                egui::ScrollArea::vertical().max_height(160.0).show(ui, |ui| {
                    let mut text = link.as_str();
                    ui.add(
                        egui::TextEdit::multiline(&mut text)
                            .desired_width(460.0)
                            .font(egui::TextStyle::Monospace),
                    );
                });
                ui.horizontal(|ui| {
                    if ui.button("Copy again").clicked() {
                        ui.ctx().copy_text(link.clone());
                    }
                    if ui.button("Close").clicked() {
                        close = true;
                    }
                });
            });
        if close {
            self.close();
        }
    }
}
