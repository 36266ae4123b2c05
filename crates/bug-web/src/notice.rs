//! Messages to the user: an error banner that stays until dismissed, and
//! short information toasts.
//!
//! Entry point: [`Notices`]. Every failure the window meets (a file that
//! does not import, a parameter the core rejects, a start inside an
//! obstacle) is pushed here with the core's message; nothing else changes.

/// How a notice looks and how long it stays.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Level {
    /// Something failed; stays until dismissed.
    Error,
    /// Something happened; fades after a few seconds.
    Info,
}

/// One message.
#[derive(Debug, Clone, PartialEq)]
pub struct Notice {
    /// Error or info.
    pub level: Level,
    /// The text shown.
    pub text: String,
    /// When it was raised (egui time, seconds); `None` until first shown.
    pub shown_at: Option<f64>,
}

/// Seconds an info toast stays.
pub const INFO_SECONDS: f64 = 5.0;

/// The current messages, oldest first.
#[derive(Debug, Clone, Default)]
pub struct Notices {
    items: Vec<Notice>,
}

impl Notices {
    /// Raises an error (shown in the red banner).
    pub fn error(&mut self, text: impl Into<String>) {
        self.push(Level::Error, text.into());
    }

    /// Raises an information toast.
    pub fn info(&mut self, text: impl Into<String>) {
        self.push(Level::Info, text.into());
    }

    fn push(&mut self, level: Level, text: String) {
        log::info!("{text}");
        self.items.retain(|n| n.text != text);
        self.items.push(Notice {
            level,
            text,
            shown_at: None,
        });
        if self.items.len() > 6 {
            self.items.remove(0);
        }
    }

    /// The messages, oldest first.
    pub fn items(&self) -> &[Notice] {
        &self.items
    }

    /// The latest error, if any.
    pub fn last_error(&self) -> Option<&str> {
        self.items
            .iter()
            .rev()
            .find(|n| n.level == Level::Error)
            .map(|n| n.text.as_str())
    }

    /// Forgets every message.
    pub fn clear(&mut self) {
        self.items.clear();
    }

    /// Shows the messages at the top of the display area.
    pub fn show(&mut self, ui: &mut egui::Ui) {
        let now = ui.input(|i| i.time);
        let mut dismiss = None;
        for (i, n) in self.items.iter_mut().enumerate() {
            let shown = *n.shown_at.get_or_insert(now);
            if n.level == Level::Info && now - shown > INFO_SECONDS {
                dismiss = Some(i);
                continue;
            }
            let (fill, stroke, title) = match n.level {
                Level::Error => (
                    egui::Color32::from_rgb(120, 20, 20),
                    egui::Color32::from_rgb(255, 120, 120),
                    "Error",
                ),
                Level::Info => (
                    egui::Color32::from_rgb(20, 60, 100),
                    egui::Color32::from_rgb(120, 180, 255),
                    "Note",
                ),
            };
            egui::Frame::new()
                .fill(fill)
                .stroke(egui::Stroke::new(1.0, stroke))
                .inner_margin(6.0)
                .corner_radius(4.0)
                .show(ui, |ui| {
                    ui.horizontal(|ui| {
                        ui.colored_label(egui::Color32::WHITE, egui::RichText::new(title).strong());
                        ui.colored_label(egui::Color32::WHITE, &n.text);
                        if ui.small_button("×").on_hover_text("Dismiss").clicked() {
                            dismiss = Some(i);
                        }
                    });
                });
        }
        if let Some(i) = dismiss {
            self.items.remove(i);
        }
        if self.items.iter().any(|n| n.level == Level::Info) {
            ui.ctx().request_repaint_after(web_time::Duration::from_millis(500));
        }
    }
}
