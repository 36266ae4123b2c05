//! The help system: a browser with a contents tree of the patent's five
//! sections, hyperlinks between pages, pictures made from the app, and a
//! URL fragment per page (`#help/<page-id>`).
//!
//! Entry points: [`PAGES`] (every page, compiled in from `help/*.md`),
//! [`SECTIONS`], [`HelpBrowser`] (its `show` draws the window). Pictures are `help/img/*.png`,
//! compiled in too, so the help works offline and in the native build.

use std::collections::HashMap;

use crate::files::Files;
use crate::markdown;

/// One help page.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Page {
    /// Id, used in links and in `#help/<id>`.
    pub id: &'static str,
    /// Title in the contents tree.
    pub title: &'static str,
    /// The section it belongs to (its own id for a section page).
    pub section: &'static str,
    /// Markdown text.
    pub text: &'static str,
}

/// The contents page id.
pub const CONTENTS: &str = "contents";

/// The five sections of the patent's help system: (page id, title).
pub const SECTIONS: &[(&str, &str)] = &[
    ("getting-started", "Getting started"),
    ("user-manual", "User manual"),
    ("examples", "Worked examples"),
    ("reference", "Function reference"),
    ("roadmap", "Roadmap"),
];

macro_rules! page {
    ($id:literal, $title:literal, $section:literal) => {
        Page {
            id: $id,
            title: $title,
            section: $section,
            text: include_str!(concat!("../help/", $id, ".md")),
        }
    };
}

/// Every page, in contents order.
pub const PAGES: &[Page] = &[
    page!("contents", "Contents", "contents"),
    page!("getting-started", "Getting started", "getting-started"),
    page!("overview", "Overview", "getting-started"),
    page!("first-run", "Your first run", "getting-started"),
    page!("shortcuts", "Shortcut keys", "getting-started"),
    page!("cautions", "Cautions", "getting-started"),
    page!("user-manual", "User manual", "user-manual"),
    page!("polyline-bug", "Polyline Bug", "user-manual"),
    page!("arc-bug", "Arc Bug", "user-manual"),
    page!("bug0", "Bug0", "user-manual"),
    page!("bug1", "Bug1", "user-manual"),
    page!("bug2", "Bug2", "user-manual"),
    page!("dist-bug", "DistBug", "user-manual"),
    page!("alg1", "Alg1", "user-manual"),
    page!("alg2", "Alg2", "user-manual"),
    page!("tangent-bug", "TangentBug", "user-manual"),
    page!("compare", "Comparing runs", "user-manual"),
    page!("blocks", "The seven blocks", "user-manual"),
    page!(
        "gui-and-simulation",
        "How the window drives the simulation",
        "user-manual"
    ),
    page!("drawing", "Maps and drawing tools", "user-manual"),
    page!("coordinates", "Coordinate frames", "user-manual"),
    page!("examples", "Worked examples", "examples"),
    page!("example-polyline", "A polyline Bug run", "examples"),
    page!("example-arc", "An arc Bug run", "examples"),
    page!("reference", "Function reference", "reference"),
    page!("core-types", "bug-core's main types", "reference"),
    page!("cli", "The bugsim command line", "reference"),
    page!("js-api", "The window.bugsim JS API", "reference"),
    page!("scenario-file", "The scenario file", "reference"),
    page!("roadmap", "Roadmap", "roadmap"),
];

/// The pictures the pages show: (path used in the pages, PNG bytes).
pub const IMAGES: &[(&str, &[u8])] = &[
    ("img/window.png", include_bytes!("../help/img/window.png")),
    ("img/polyline-run.png", include_bytes!("../help/img/polyline-run.png")),
    ("img/arc-run.png", include_bytes!("../help/img/arc-run.png")),
    ("img/parameters.png", include_bytes!("../help/img/parameters.png")),
    ("img/sizing.png", include_bytes!("../help/img/sizing.png")),
    ("img/compare.png", include_bytes!("../help/img/compare.png")),
    ("img/replay.png", include_bytes!("../help/img/replay.png")),
    ("img/bug0-run.png", include_bytes!("../help/img/bug0-run.png")),
    ("img/bug1-run.png", include_bytes!("../help/img/bug1-run.png")),
    ("img/bug2-run.png", include_bytes!("../help/img/bug2-run.png")),
    ("img/dist-bug-run.png", include_bytes!("../help/img/dist-bug-run.png")),
    ("img/alg1-run.png", include_bytes!("../help/img/alg1-run.png")),
    ("img/alg2-run.png", include_bytes!("../help/img/alg2-run.png")),
    (
        "img/tangent-bug-run.png",
        include_bytes!("../help/img/tangent-bug-run.png"),
    ),
];

/// The page with this id.
pub fn page(id: &str) -> Option<&'static Page> {
    PAGES.iter().find(|p| p.id == id)
}

/// The page id a link target names (`arc-bug`, `#help/arc-bug`), if it is a page.
pub fn link_page(target: &str) -> Option<&'static str> {
    let id = target.trim_start_matches('#').trim_start_matches("help/");
    page(id).map(|p| p.id)
}

/// The help browser's state.
#[derive(Default)]
pub struct HelpBrowser {
    /// Whether the window is shown.
    open: bool,
    /// The page shown.
    page: String,
    back: Vec<String>,
    forward: Vec<String>,
    last_hash: Option<String>,
    hash_to_set: Option<String>,
    textures: HashMap<&'static str, egui::TextureHandle>,
}

impl HelpBrowser {
    /// Whether the window is shown.
    pub fn is_open(&self) -> bool {
        self.open
    }

    /// The id of the page shown.
    pub fn page(&self) -> &str {
        &self.page
    }

    /// Opens the help on page `id` (unknown ids open the contents).
    pub fn open_page(&mut self, id: &str) {
        let id = page(id).map_or(CONTENTS, |p| p.id);
        if self.open && self.page != id && !self.page.is_empty() {
            self.back.push(self.page.clone());
            self.forward.clear();
        }
        self.open = true;
        self.page = id.to_string();
        self.hash_to_set = Some(format!("help/{id}"));
    }

    /// Goes back one page.
    pub fn back(&mut self) {
        if let Some(p) = self.back.pop() {
            self.forward.push(core::mem::replace(&mut self.page, p));
            self.hash_to_set = Some(format!("help/{}", self.page));
        }
    }

    /// Goes forward one page.
    pub fn forward(&mut self) {
        if let Some(p) = self.forward.pop() {
            self.back.push(core::mem::replace(&mut self.page, p));
            self.hash_to_set = Some(format!("help/{}", self.page));
        }
    }

    /// Closes the help.
    pub fn close(&mut self) {
        self.open = false;
        self.hash_to_set = Some(String::new());
    }

    /// Follows the URL fragment (`#help/<id>` opens that page) and writes
    /// the fragment when the user navigates.
    pub fn sync_with_location(&mut self, _ctx: &egui::Context, files: &mut Files) {
        if let Some(hash) = self.hash_to_set.take() {
            files.set_location_hash(&hash);
            self.last_hash = Some(hash);
        }
        let Some(hash) = files.location_hash() else {
            return;
        };
        if self.last_hash.as_deref() == Some(hash.as_str()) {
            return;
        }
        self.last_hash = Some(hash.clone());
        if let Some(id) = hash.strip_prefix("help/") {
            self.open_page(id);
            self.hash_to_set = None;
        }
    }

    fn texture(&mut self, ctx: &egui::Context, path: &str) -> Option<egui::TextureHandle> {
        let (key, bytes) = IMAGES.iter().find(|(p, _)| *p == path)?;
        if let Some(t) = self.textures.get(key) {
            return Some(t.clone());
        }
        let img = image::load_from_memory(bytes).ok()?.to_rgba8();
        let size = [img.width() as usize, img.height() as usize];
        let color = egui::ColorImage::from_rgba_unmultiplied(size, img.as_raw());
        let tex = ctx.load_texture(*key, color, egui::TextureOptions::LINEAR);
        self.textures.insert(key, tex.clone());
        Some(tex)
    }
}

impl core::fmt::Debug for HelpBrowser {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("HelpBrowser")
            .field("open", &self.open)
            .field("page", &self.page)
            .finish_non_exhaustive()
    }
}

fn contents_tree(help: &mut HelpBrowser, ui: &mut egui::Ui) {
    if ui.selectable_label(help.page == CONTENTS, "Contents").clicked() {
        help.open_page(CONTENTS);
    }
    for (section, title) in SECTIONS {
        let children: Vec<&Page> = PAGES
            .iter()
            .filter(|p| p.section == *section && p.id != *section)
            .collect();
        if children.is_empty() {
            if ui.selectable_label(help.page == *section, *title).clicked() {
                help.open_page(section);
            }
            continue;
        }
        let in_section = page(&help.page).is_some_and(|p| p.section == *section);
        egui::CollapsingHeader::new(*title)
            .id_salt(section)
            .default_open(true)
            .open(in_section.then_some(true))
            .show(ui, |ui| {
                if ui
                    .selectable_label(help.page == *section, format!("About: {title}"))
                    .clicked()
                {
                    help.open_page(section);
                }
                for p in children {
                    if ui.selectable_label(help.page == p.id, p.title).clicked() {
                        help.open_page(p.id);
                    }
                }
            });
    }
}

impl HelpBrowser {
    /// Shows the help window when open; a link to a page opens it, any
    /// other link opens in a new browser tab.
    pub fn show(&mut self, ctx: &egui::Context) {
        let help = self;
        if !help.open {
            return;
        }
        let mut open = true;
        let mut clicked = None;
        let title = page(&help.page).map_or("Help", |p| p.title);
        egui::Window::new("bugsim help")
            .open(&mut open)
            .default_size([820.0, 560.0])
            .default_pos([160.0, 96.0])
            .resizable(true)
            .show(ctx, |ui| {
                ui.horizontal(|ui| {
                    if ui
                        .add_enabled(!help.back.is_empty(), egui::Button::new("Back"))
                        .clicked()
                    {
                        help.back();
                    }
                    if ui
                        .add_enabled(!help.forward.is_empty(), egui::Button::new("Forward"))
                        .clicked()
                    {
                        help.forward();
                    }
                    ui.separator();
                    ui.strong(title);
                    ui.weak(format!("#help/{}", help.page));
                });
                ui.separator();
                egui::Panel::left("help_contents")
                    .resizable(true)
                    .default_size(210.0)
                    .show(ui, |ui| {
                        egui::ScrollArea::vertical()
                            .id_salt("help_tree")
                            .show(ui, |ui| contents_tree(help, ui));
                    });
                egui::CentralPanel::default_margins().show(ui, |ui| {
                    egui::ScrollArea::vertical().id_salt("help_page").show(ui, |ui| {
                        let text = page(&help.page).map_or("", |p| p.text);
                        let blocks = markdown::parse_blocks(text);
                        let ctx = ui.ctx().clone();
                        clicked = markdown::show(ui, &blocks, |_, path| help.texture(&ctx, path));
                    });
                });
            });
        if let Some(target) = clicked {
            match link_page(&target) {
                Some(id) => help.open_page(id),
                None => ctx.open_url(egui::OpenUrl::new_tab(target)),
            }
        }
        if !open {
            help.close();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::markdown::{Block, Span, parse_blocks};

    #[test]
    fn every_link_and_picture_resolves() {
        for p in PAGES {
            for b in parse_blocks(p.text) {
                let spans: Vec<Span> = match &b {
                    Block::Heading(_, s) | Block::Paragraph(s) | Block::Quote(s) | Block::Item { spans: s, .. } => {
                        s.clone()
                    }
                    Block::Table(rows) => rows.iter().flatten().flatten().cloned().collect(),
                    Block::Image { path, .. } => {
                        assert!(IMAGES.iter().any(|(i, _)| i == path), "{}: picture {path}", p.id);
                        Vec::new()
                    }
                    Block::Code(_) => Vec::new(),
                };
                for s in spans {
                    if let Span::Link { target, .. } = s {
                        assert!(link_page(&target).is_some(), "{}: link to {target}", p.id);
                    }
                }
            }
        }
    }

    #[test]
    fn every_section_and_page_is_reachable() {
        for (id, _) in SECTIONS {
            assert!(page(id).is_some(), "section page {id}");
        }
        for p in PAGES {
            assert!(
                p.section == CONTENTS || SECTIONS.iter().any(|(s, _)| *s == p.section),
                "{}",
                p.id
            );
            assert!(p.text.lines().count() > 5, "{} is too short to help", p.id);
        }
        assert_eq!(link_page("#help/arc-bug"), Some("arc-bug"));
    }
}
