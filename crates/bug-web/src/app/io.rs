//! The file actions of [`BugApp`]: opening maps and scenarios that were
//! picked, dropped, handed over by the JavaScript API or carried by a
//! share link, and saving, copying links, exporting and printing.

use bug_core::prelude::*;

use super::BugApp;
use crate::action::{Action, Actions};
use crate::document::Document;
use crate::files::{FileKind, Incoming};
use crate::share;

impl BugApp {
    /// Opens a map file's bytes (by extension); on failure the message is
    /// shown and the map is left as it was.
    fn open_map_bytes(&mut self, name: &str, bytes: &[u8]) -> Result<(), String> {
        let map = crate::files::decode_map(name, bytes).map_err(|e| self.fail(e))?;
        self.notices.info(format!("Opened map {name}"));
        self.replace_map(map);
        Ok(())
    }

    /// Opens a scenario file's text; on failure the message is shown and
    /// nothing changes.
    pub(super) fn open_scenario_text(&mut self, name: &str, text: &str) -> Result<(), String> {
        let doc = Document::from_json(text).map_err(|e| self.fail(format!("{name}: {e}")))?;
        self.adopt(doc, |why| format!("{name}: {why}"))
    }

    /// Puts `doc` in place of the document once its parameters validate;
    /// else nothing changes and the notice reads `refuse(why)`.
    fn adopt(&mut self, doc: Document, refuse: impl Fn(String) -> String) -> Result<(), String> {
        doc.params
            .validate()
            .map_err(|e| self.fail(refuse(format!("invalid parameter: {e}"))))?;
        self.replace_doc(doc);
        Ok(())
    }

    /// The scenario as a share link: the page's address and `#s=<data>`
    /// (natively the fragment alone). `bugsim.shareLink()` returns it; the
    /// error is one line (a scenario too large for a link).
    pub fn share_link(&self) -> Result<String, String> {
        let fragment = share::encode(&self.doc)
            .map_err(|e| format!("No link for this scenario: {e}; save it as a file instead."))?;
        Ok(format!("{}#{fragment}", self.files.page_address()))
    }

    /// File → Copy link: puts the link on the clipboard and shows it.
    ///
    /// The page's own fragment is left alone: the document already
    /// survives a reload (it is persisted), and an `#s=` left in the
    /// address bar would, on the next reload, put back the scenario as it
    /// was when copied over every edit made since.
    pub(super) fn copy_share_link(&mut self) -> Result<(), String> {
        let link = self.share_link().map_err(|e| self.fail(e))?;
        if let Some(ctx) = self.files.context() {
            ctx.copy_text(link.clone());
        }
        self.share_dialog.open(link);
        Ok(())
    }

    /// Opens the scenario a share link carries, exactly as opening its
    /// file would (the map undoable). A link that does not decode, or
    /// whose parameters are invalid, is reported in one line and nothing
    /// changes. Once opened, an `#s=` fragment is removed from the address
    /// bar, so a reload keeps later edits (see [`Self::copy_share_link`]).
    pub(super) fn open_share_link(&mut self, link: &str) -> Result<(), String> {
        let refuse = |why: String| format!("This link does not open: {why}; the scenario is unchanged.");
        let doc = share::decode(link).map_err(|e| self.fail(refuse(e.to_string())))?;
        self.adopt(doc, refuse)?;
        if self.files.location_hash().is_some_and(|h| share::is_share_fragment(&h)) {
            self.files.clear_location_hash();
            self.seen_hash = Some(String::new());
        }
        self.notices.info("Opened the scenario of the link");
        Ok(())
    }

    /// Opens a share link when the URL fragment becomes one (the page was
    /// opened on a link, or a link was pasted into the address bar).
    pub(super) fn follow_share_link(&mut self, actions: &mut Actions) {
        let Some(hash) = self.files.location_hash() else {
            return;
        };
        if self.seen_hash.as_deref() == Some(hash.as_str()) {
            return;
        }
        if share::is_share_fragment(&hash) {
            actions.push(Action::OpenShareLink(hash.clone()));
        }
        self.seen_hash = Some(hash);
    }

    /// Handles files picked or dropped together: a ROS `.yaml` is paired
    /// with the picture it names; every other file is handled alone.
    pub(super) fn receive_all(&mut self, files: Vec<Incoming>) {
        let is_yaml = |f: &Incoming| {
            let n = f.name.to_ascii_lowercase();
            n.ends_with(".yaml") || n.ends_with(".yml")
        };
        let (yamls, mut rest): (Vec<Incoming>, Vec<Incoming>) = files.into_iter().partition(is_yaml);
        for y in yamls {
            let text = String::from_utf8_lossy(&y.bytes).into_owned();
            let wanted = bug_core::io::parse_ros_yaml(&text, &y.name)
                .map(|m| crate::files::base_name(&m.image.display().to_string()).to_string());
            let picture = match &wanted {
                Ok(w) => rest.iter().position(|f| f.name == *w),
                Err(_) => None,
            };
            let result = match (wanted, picture) {
                (Err(e), _) => Err(e.to_string()),
                (Ok(w), None) => Err(format!(
                    "{}: a ROS map needs its picture {w} too: open or drop both files together",
                    y.name
                )),
                (Ok(_), Some(i)) => {
                    let img = rest.remove(i);
                    crate::files::decode_ros_map(&y.name, &text, &img.bytes)
                }
            };
            match result {
                Ok(map) => {
                    self.replace_map(map);
                    self.notices.info(format!("Opened ROS map {}", y.name));
                }
                Err(e) => {
                    self.fail(e);
                }
            }
        }
        for f in rest {
            self.receive(f);
        }
    }

    /// Handles a file picked or dropped.
    fn receive(&mut self, file: Incoming) {
        let kind = file.kind.unwrap_or_else(|| FileKind::guess(&file.name));
        let _ = match kind {
            FileKind::Scenario => match core::str::from_utf8(&file.bytes) {
                Ok(text) => self.open_scenario_text(&file.name, text),
                Err(_) => Err(self.fail(format!("{}: not a bugsim scenario: not UTF-8 text", file.name))),
            },
            FileKind::Map => self.open_map_bytes(&file.name, &file.bytes),
        };
    }

    /// File → Save map (PNG).
    pub(super) fn save_map(&mut self) {
        match bug_core::io::map_to_png_bytes(&self.doc.map) {
            Ok(png) => self.files.save("map.png", "image/png", png),
            Err(e) => {
                self.fail(e.to_string());
            }
        }
    }

    /// File → Save scenario (JSON).
    pub(super) fn save_scenario(&mut self) {
        let json = self.doc.to_json();
        self.files.save("scenario.json", "application/json", json.into_bytes());
    }

    /// File → Export run → report (JSON), as `bugsim run --json` writes it.
    pub(super) fn export_report(&mut self) {
        let Some(sim) = self.runner.sim() else {
            self.fail("There is no run to export yet: press Start first.".to_string());
            return;
        };
        match serde_json::to_string_pretty(&sim.report()) {
            Ok(json) => self
                .files
                .save("report.json", "application/json", (json + "\n").into_bytes()),
            Err(e) => {
                self.fail(e.to_string());
            }
        }
    }

    /// File → Export run → trace (CSV), as `bugsim run --trace` writes it.
    pub(super) fn export_trace(&mut self) {
        let Some(trace) = self.runner.sim().and_then(Simulation::trace) else {
            self.fail("There is no run to export yet: press Start first.".to_string());
            return;
        };
        let csv = trace.to_csv();
        self.files.save("trace.csv", "text/csv", csv.into_bytes());
    }

    /// File → Export picture: asks for a screenshot; it is saved when it
    /// arrives (`BugApp::receive_screenshot`).
    pub(super) fn export_picture(&mut self) {
        let Some(ctx) = self.files.context().cloned() else {
            return;
        };
        self.screenshot_pending = true;
        let slot = self.screenshot_slot.clone();
        let wake = ctx.clone();
        ctx.request_screenshot(move |image| {
            if let Ok(mut s) = slot.lock() {
                *s = Some(image);
            }
            wake.request_repaint();
        });
    }

    /// File → Print.
    pub(super) fn print(&mut self) {
        if !self.files.print() {
            // No print dialog natively: export the picture instead, to print it.
            self.notices
                .info("Printing needs the browser; the picture is exported as PNG instead.");
            self.export_picture();
        }
    }
}
