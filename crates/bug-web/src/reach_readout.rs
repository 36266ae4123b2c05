//! The status bar's reachability readout: "reachable: yes, shortest 412"
//! (or no / unsure), from [`bug_core::reach`] on the document's map, car,
//! S and T.
//!
//! Entry point: [`ReachReadout`], owned by the app. The check costs about
//! 8 ms on a 640 × 400 map and up to ~0.2 s on a 1024² one, and wasm has no
//! threads, so it never runs in the frame that changed the document. Like
//! the display's caches it is keyed by the document version that
//! `BugApp::apply` bumps on every change (`edit_map` for the map):
//! [`ReachReadout::refresh`] (once per frame, after the actions) computes
//! it when a new version has held still for a whole frame — once per
//! change, and once per brush stroke rather than once per dab.
//! It recomputes only when what it depends on (map, car size, goal
//! tolerance, S, T) changed, not on a new algorithm or mark.

use bug_core::prelude::*;
use bug_core::reach::{Reachable, reach_scenario};

use crate::document::Document;

/// What the check depends on: a new value of any of these needs a new check.
#[derive(Debug, Clone, PartialEq)]
struct Inputs {
    map: OccupancyGrid,
    car: (f64, f64),
    goal_tolerance: f64,
    start: Pose,
    goal: Point,
}

impl Inputs {
    fn of(doc: &Document) -> Self {
        Self {
            map: doc.map.clone(),
            car: (doc.params.car_length, doc.params.car_width),
            goal_tolerance: doc.params.goal_tolerance,
            start: doc.start.pose(),
            goal: doc.goal,
        }
    }
}

/// The readout and what it was computed from; see the module docs.
#[derive(Debug, Default)]
pub struct ReachReadout {
    /// The inputs of the shown text, once computed.
    computed: Option<Inputs>,
    /// The shown text.
    text: String,
    /// The document version the shown text is up to date with.
    shown_for: Option<u64>,
    /// The document version first seen out of date in the last frame: a
    /// check is due when it is still current in this one.
    due: Option<u64>,
}

impl ReachReadout {
    /// Brings the readout up to date with the document at `version` if
    /// that version has held since the last frame; returns whether a later
    /// frame must call this again (the caller asks for a repaint).
    pub fn refresh(&mut self, doc: &Document, version: u64) -> bool {
        if self.shown_for == Some(version) {
            return false;
        }
        if self.due != Some(version) {
            // New in this frame: wait for a frame without a change.
            self.due = Some(version);
            return true;
        }
        let inputs = Inputs::of(doc);
        if self.computed.as_ref() != Some(&inputs) {
            self.text = readout(doc);
            self.computed = Some(inputs);
        }
        self.shown_for = Some(version);
        self.due = None;
        false
    }

    /// The text to show for the document at `version`: `reachable: …`,
    /// marked `(updating)` while the document has changed since.
    pub fn text(&self, version: u64) -> String {
        match (self.computed.is_some(), self.shown_for == Some(version)) {
            (false, _) => String::from("reachable: …"),
            (true, false) => format!("{} (updating)", self.text),
            (true, true) => self.text.clone(),
        }
    }
}

/// The readout for `doc`, computed now: the verdict and shortest length,
/// or why there is none, in words.
pub fn readout(doc: &Document) -> String {
    let scenario = doc.scenario();
    // S inside an obstacle or off the map, T inside one: the core's reason.
    if let Err(e) = scenario.validate() {
        return format!("reachable: — ({e})");
    }
    match reach_scenario(&scenario) {
        Err(e) => format!("reachable: — ({e})"),
        Ok(r) => match (r.verdict, r.shortest) {
            (Reachable::No, _) | (_, None) => format!("reachable: {}", r.verdict.name()),
            (verdict, Some(len)) => format!("reachable: {}, shortest {len:.0}", verdict.name()),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_change_is_computed_one_frame_later_and_only_once() {
        let mut doc = Document::default();
        let mut r = ReachReadout::default();
        assert!(r.refresh(&doc, 1), "the first frame only schedules the check");
        assert_eq!(r.text(1), "reachable: …");
        assert!(!r.refresh(&doc, 1));
        assert!(r.text(1).starts_with("reachable: yes, shortest "), "{}", r.text(1));
        // A change the check does not depend on: new version, same text.
        doc.algorithm = AlgorithmKind::GoToGoal;
        let before = r.text(1);
        assert!(r.refresh(&doc, 2));
        assert_eq!(r.text(2), format!("{before} (updating)"));
        assert!(!r.refresh(&doc, 2));
        assert_eq!(r.text(2), before);
        // A goal off the map reads as the core's reason.
        doc.goal = Point::new(-50.0, 10.0);
        assert!(r.refresh(&doc, 3) && !r.refresh(&doc, 3));
        assert!(r.text(3).starts_with("reachable: — ("), "{}", r.text(3));
    }
}
