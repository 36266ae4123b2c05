//! Files in and out: picking, dropping, saving, printing and the URL
//! fragment, with one interface on both platforms.
//!
//! Entry points: [`Files`] (open/save/print; the browser's file picker and
//! downloads on wasm32, a path prompt natively), [`decode_map`] (a map from
//! a file's bytes, by extension), [`screenshot_png`] (Export picture).
//! Picked files arrive asynchronously in an inbox the app drains each frame.

use alloc::rc::Rc;
use core::cell::RefCell;

use bug_core::prelude::*;

use crate::notice::Notices;

/// What a picked file is read as.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FileKind {
    /// A map: PNG, JPEG, BMP, PGM picture (or another format bug-core reads).
    Map,
    /// A bugsim scenario (JSON).
    Scenario,
}

impl FileKind {
    /// Guesses from the file name: `.json` is a scenario, anything else a map.
    pub fn guess(name: &str) -> FileKind {
        if name.to_ascii_lowercase().ends_with(".json") {
            FileKind::Scenario
        } else {
            FileKind::Map
        }
    }

    /// The `accept` filter of the browser's file picker.
    pub fn accept(self) -> &'static str {
        match self {
            FileKind::Map => ".png,.jpg,.jpeg,.bmp,.pgm,.pnm,.map,.yaml,.yml,image/*",
            FileKind::Scenario => ".json,application/json",
        }
    }
}

/// A file that arrived (picked or dropped).
#[derive(Debug, Clone, PartialEq)]
pub struct Incoming {
    /// What it was opened as (`None`: guess from the name).
    pub kind: Option<FileKind>,
    /// Its name.
    pub name: String,
    /// Its bytes.
    pub bytes: Vec<u8>,
}

/// Files that arrived since the last frame (shared with browser callbacks).
pub type Inbox = Rc<RefCell<Vec<Incoming>>>;

/// Decodes a map file from its bytes, choosing the reader by extension;
/// the error is one line naming the file.
pub fn decode_map(name: &str, bytes: &[u8]) -> Result<OccupancyGrid, String> {
    let lower = name.to_ascii_lowercase();
    if lower.ends_with(".map") {
        let text = core::str::from_utf8(bytes).map_err(|_| format!("{name}: a Moving AI map must be text"))?;
        return bug_core::io::parse_movingai_map(text, name).map_err(|e| e.to_string());
    }
    if lower.ends_with(".yaml") || lower.ends_with(".yml") {
        return Err(format!(
            "{name}: a ROS map needs its picture too: open or drop the .yaml and its image together"
        ));
    }
    bug_core::io::load_image_map_bytes(bytes, name, bug_core::io::MAX_IMAGE_SIDE).map_err(|e| e.to_string())
}

/// A ROS map_server map from its YAML text and the bytes of its picture:
/// cell size = resolution, origin = the YAML's (x, y), each pixel's grey
/// level (the mean of R, G, B) read by the YAML's mode and thresholds.
pub fn decode_ros_map(yaml_name: &str, yaml: &str, image_bytes: &[u8]) -> Result<OccupancyGrid, String> {
    let meta = bug_core::io::parse_ros_yaml(yaml, yaml_name).map_err(|e| e.to_string())?;
    let image_name = meta.image.display().to_string();
    let img = image::load_from_memory(image_bytes).map_err(|e| format!("{image_name}: not a readable image ({e})"))?;
    let (w, h) = (img.width(), img.height());
    if w > bug_core::io::MAX_IMAGE_SIDE || h > bug_core::io::MAX_IMAGE_SIDE {
        return Err(format!("{image_name}: image is {w} x {h}, larger than the limit"));
    }
    let cells = img
        .to_rgb8()
        .pixels()
        .map(|p| {
            let [r, g, b] = p.0;
            meta.is_obstacle(((u32::from(r) + u32::from(g) + u32::from(b)) / 3) as u8)
        })
        .collect();
    let origin = Vector::new(meta.origin[0], meta.origin[1]);
    OccupancyGrid::from_cells(w, h, meta.resolution, origin, cells).map_err(|e| format!("{image_name}: {e}"))
}

/// The file name part of a path written in a ROS YAML (`maps/a.pgm` → `a.pgm`).
pub fn base_name(path: &str) -> &str {
    path.rsplit(['/', '\\']).next().unwrap_or(path)
}

/// The name a dropped file shows.
pub fn dropped_name(f: &dyn egui::DroppedFile) -> String {
    let path = f.path();
    path.file_name()
        .map_or_else(|| path.display().to_string(), |n| n.to_string_lossy().into_owned())
}

/// Crops a screenshot to `rect` (points) and encodes it as PNG.
pub fn screenshot_png(image: &egui::ColorImage, rect: egui::Rect, pixels_per_point: f32) -> Result<Vec<u8>, String> {
    let [w, h] = image.size;
    let to_px = |v: f32, max: usize| ((v * pixels_per_point).round().max(0.0) as usize).min(max);
    let (x0, y0) = (to_px(rect.min.x, w), to_px(rect.min.y, h));
    let (x1, y1) = (to_px(rect.max.x, w), to_px(rect.max.y, h));
    let (x0, y0, x1, y1) = if x1 > x0 && y1 > y0 {
        (x0, y0, x1, y1)
    } else {
        (0, 0, w, h)
    };
    let mut rgba = Vec::with_capacity((x1 - x0) * (y1 - y0) * 4);
    for y in y0..y1 {
        for x in x0..x1 {
            let c = image.pixels[y * w + x];
            rgba.extend_from_slice(&[c.r(), c.g(), c.b(), 255]);
        }
    }
    let img = image::RgbaImage::from_raw((x1 - x0) as u32, (y1 - y0) as u32, rgba)
        .ok_or_else(|| "the screenshot has an unexpected size".to_string())?;
    let mut out = std::io::Cursor::new(Vec::new());
    img.write_to(&mut out, image::ImageFormat::Png)
        .map_err(|e| format!("could not encode the picture: {e}"))?;
    Ok(out.into_inner())
}

/// Open, save and print on this platform.
#[derive(Debug, Default)]
pub struct Files {
    inbox: Inbox,
    ctx: Option<egui::Context>,
    /// Names of the files saved, latest last (shown in the status and used by tests).
    pub saved: Vec<String>,
    /// Natively: the bytes of the last save, for tests (`None` on wasm).
    pub last_saved: Option<(String, Vec<u8>)>,
    #[cfg(not(target_arch = "wasm32"))]
    prompt: Option<crate::native::PathPrompt>,
    /// Natively: the URL fragment the app would have in a browser, so the
    /// fragment's handling (help pages, share links) runs and is tested
    /// natively too.
    #[cfg(not(target_arch = "wasm32"))]
    hash: String,
}

impl Files {
    /// Remembers the egui context, to wake the app when a file arrives.
    pub fn set_context(&mut self, ctx: &egui::Context) {
        if self.ctx.is_none() {
            self.ctx = Some(ctx.clone());
        }
    }

    /// The egui context, once a frame has been shown.
    pub fn context(&self) -> Option<&egui::Context> {
        self.ctx.as_ref()
    }

    /// Asks for a repaint (after a change from outside a frame).
    pub fn request_repaint(&self) {
        if let Some(ctx) = &self.ctx {
            ctx.request_repaint();
        }
    }

    /// The shared inbox (browser callbacks push into it).
    pub fn inbox(&self) -> Inbox {
        self.inbox.clone()
    }

    /// Files that arrived since the last call.
    pub fn take_incoming(&mut self) -> Vec<Incoming> {
        core::mem::take(&mut *self.inbox.borrow_mut())
    }

    /// Reads dropped files into the inbox (at once natively, when the
    /// browser has read them on the web). A file that cannot be read lands
    /// empty, so its import fails with the file's name.
    pub fn receive_dropped(&mut self, dropped: Vec<egui::DroppedFileHandle>) {
        #[cfg(not(target_arch = "wasm32"))]
        {
            let batch = dropped.iter().map(|f| Incoming {
                kind: None,
                name: dropped_name(&**f),
                bytes: f.bytes().unwrap_or_default(),
            });
            self.inbox.borrow_mut().extend(batch);
        }
        #[cfg(target_arch = "wasm32")]
        {
            let inbox = self.inbox.clone();
            let ctx = self.ctx.clone();
            wasm_bindgen_futures::spawn_local(async move {
                let mut batch = Vec::with_capacity(dropped.len());
                for f in dropped {
                    batch.push(Incoming {
                        kind: None,
                        name: dropped_name(&*f),
                        bytes: f.bytes_async().await.unwrap_or_default(),
                    });
                }
                inbox.borrow_mut().extend(batch);
                if let Some(ctx) = ctx {
                    ctx.request_repaint();
                }
            });
        }
    }

    /// Asks the user for a file to open as `kind`.
    pub fn open(&mut self, kind: FileKind) {
        #[cfg(target_arch = "wasm32")]
        crate::web::pick_file(kind, self.inbox.clone(), self.ctx.clone());
        #[cfg(not(target_arch = "wasm32"))]
        {
            self.prompt = Some(crate::native::PathPrompt::open(kind));
        }
    }

    /// Saves `bytes` as `name` (a download in the browser; natively a path prompt).
    pub fn save(&mut self, name: &str, mime: &str, bytes: Vec<u8>) {
        self.saved.push(name.to_string());
        #[cfg(target_arch = "wasm32")]
        {
            if let Err(e) = crate::web::download(name, mime, &bytes) {
                log::warn!("download of {name} failed: {e}");
            }
        }
        #[cfg(not(target_arch = "wasm32"))]
        {
            let _ = mime;
            self.last_saved = Some((name.to_string(), bytes.clone()));
            self.prompt = Some(crate::native::PathPrompt::save(name, bytes));
        }
    }

    /// Opens the print dialog; `false` where there is none (natively).
    pub fn print(&mut self) -> bool {
        #[cfg(target_arch = "wasm32")]
        {
            crate::web::print()
        }
        #[cfg(not(target_arch = "wasm32"))]
        {
            false
        }
    }

    /// The URL fragment without `#` (natively, the one last set).
    pub fn location_hash(&self) -> Option<String> {
        #[cfg(target_arch = "wasm32")]
        {
            crate::web::location_hash()
        }
        #[cfg(not(target_arch = "wasm32"))]
        {
            Some(self.hash.clone())
        }
    }

    /// Sets the URL fragment (natively, the one `location_hash` reports;
    /// tests hand the app a link's fragment with it, as a browser does
    /// when a link is opened).
    pub fn set_location_hash(&mut self, hash: &str) {
        #[cfg(target_arch = "wasm32")]
        crate::web::set_location_hash(hash);
        #[cfg(not(target_arch = "wasm32"))]
        {
            self.hash = hash.trim_start_matches('#').to_string();
        }
    }

    /// Removes the URL fragment without a new history entry (and without
    /// leaving a bare `#` in the address bar).
    pub fn clear_location_hash(&mut self) {
        #[cfg(target_arch = "wasm32")]
        crate::web::clear_location_hash();
        #[cfg(not(target_arch = "wasm32"))]
        self.hash.clear();
    }

    /// The page's address without its fragment (natively empty: a share
    /// link is then its fragment alone, `#s=…`).
    pub fn page_address(&self) -> String {
        #[cfg(target_arch = "wasm32")]
        {
            crate::web::page_address().unwrap_or_default()
        }
        #[cfg(not(target_arch = "wasm32"))]
        {
            String::new()
        }
    }

    /// Natively: fills the open path prompt's path (as typing would).
    #[cfg(not(target_arch = "wasm32"))]
    pub fn set_prompt_path(&mut self, path: &str) {
        if let Some(p) = self.prompt.as_mut() {
            p.set_path(path);
        }
    }

    /// Shows the native path prompt, if one is open.
    pub fn show_dialogs(&mut self, ctx: &egui::Context, notices: &mut Notices) {
        #[cfg(not(target_arch = "wasm32"))]
        if let Some(mut prompt) = self.prompt.take() {
            match prompt.show(ctx, notices) {
                crate::native::PromptResult::Open => self.prompt = Some(prompt),
                crate::native::PromptResult::Closed => {}
                crate::native::PromptResult::Read(file) => self.inbox.borrow_mut().push(file),
            }
        }
        #[cfg(target_arch = "wasm32")]
        let _ = (ctx, notices);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn corrupt_bytes_are_rejected_with_the_file_name() {
        let e = decode_map("broken.png", b"\x89PNG\r\n\x1a\nnot really").expect_err("corrupt");
        assert!(e.starts_with("broken.png: "), "{e}");
        assert_eq!(FileKind::guess("a/b/Scenario.JSON"), FileKind::Scenario);
        assert_eq!(FileKind::guess("map.png"), FileKind::Map);
    }
}
