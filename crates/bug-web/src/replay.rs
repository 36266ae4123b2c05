//! Replay: the drawing block's frame of any cycle of the run so far —
//! the car, antennae, tentacle and sensor rays as they were — for the
//! timeline slider under the display.
//!
//! Entry point: [`Timeline`], kept by the [`Runner`](crate::run::Runner)
//! beside its simulation. Every few cycles it keeps a resumable copy of the
//! simulation (`Simulation::resumable_copy`: the map shared, the trail cut
//! to one point); the frame of cycle k is that of the last copy at or
//! before k, stepped on to k. The core is deterministic, so that frame is
//! the one the run drew at cycle k, and the run itself is never re-run from
//! S. The copies are at most [`MAX_CHECKPOINTS`]: when there would be more,
//! every other one is dropped and the spacing doubles, so a scrub re-steps
//! at most about `steps / (MAX_CHECKPOINTS / 2)` cycles.

use bug_core::prelude::*;

/// The most resumable copies kept.
pub const MAX_CHECKPOINTS: usize = 256;

/// The spacing of the copies of a short run, in cycles.
const FIRST_SPACING: u64 = 64;

/// A resumable copy and how long the full trail was when it was taken.
#[derive(Debug, Clone)]
struct Checkpoint {
    sim: Simulation,
    trail_len: usize,
}

/// The run's checkpoints; see the module docs.
#[derive(Debug, Clone)]
pub struct Timeline {
    checkpoints: Vec<Checkpoint>,
    spacing: u64,
}

impl Default for Timeline {
    fn default() -> Self {
        Self {
            checkpoints: Vec::new(),
            spacing: FIRST_SPACING,
        }
    }
}

impl Timeline {
    /// Notes `sim` after a cycle (or at S): keeps a copy when its cycle
    /// falls on the spacing. Cheap on every other cycle.
    pub fn record(&mut self, sim: &mut Simulation) {
        let due = match self.checkpoints.last() {
            None => true,
            Some(last) => sim.steps() > last.sim.steps() && sim.steps().is_multiple_of(self.spacing),
        };
        if !due {
            return;
        }
        let trail_len = sim.trail().len();
        self.checkpoints.push(Checkpoint {
            sim: sim.resumable_copy(),
            trail_len,
        });
        if self.checkpoints.len() > MAX_CHECKPOINTS {
            // Keep the copies on multiples of twice the spacing (S among them).
            self.spacing *= 2;
            let spacing = self.spacing;
            self.checkpoints.retain(|c| c.sim.steps().is_multiple_of(spacing));
        }
    }

    /// The copies kept.
    pub fn len(&self) -> usize {
        self.checkpoints.len()
    }

    /// Whether none is kept (no run yet).
    pub fn is_empty(&self) -> bool {
        self.checkpoints.is_empty()
    }

    /// The cycles between two copies.
    pub fn spacing(&self) -> u64 {
        self.spacing
    }

    /// The frame of cycle `step` of the run `live` (which this timeline
    /// recorded), its trail the live trail up to that cycle; `None` if
    /// `step` is beyond `live`'s cycles or nothing was recorded.
    pub fn frame_at(&self, step: u64, live: &Simulation) -> Option<Frame> {
        if step > live.steps() {
            return None;
        }
        let at = self
            .checkpoints
            .partition_point(|c| c.sim.steps() <= step)
            .checked_sub(1)?;
        let checkpoint = &self.checkpoints[at];
        let mut sim = checkpoint.sim.clone();
        while sim.steps() < step && sim.step().is_none() {}
        let mut frame = sim.frame();
        let trail_len = (checkpoint.trail_len + sim.trail().len()).saturating_sub(1);
        frame.trail = live.trail().get(..trail_len)?.to_vec();
        Some(frame)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::document::Document;

    fn sim(step: f64) -> Simulation {
        let mut doc = Document::default();
        doc.params.step = step;
        Simulation::new(doc.scenario()).expect("the default scenario runs")
    }

    #[test]
    fn the_frame_of_any_cycle_is_the_one_the_run_drew_then() {
        let mut live = sim(1.0);
        let mut timeline = Timeline::default();
        timeline.record(&mut live);
        let mut drawn = vec![live.frame()];
        loop {
            let ended = live.step().is_some();
            timeline.record(&mut live);
            drawn.push(live.frame());
            if ended {
                break;
            }
        }
        assert_eq!(drawn.len() as u64, live.steps() + 1);
        for k in [0, 1, 63, 64, 65, 200, live.steps() / 2, live.steps() - 1, live.steps()] {
            let replayed = timeline.frame_at(k, &live).expect("a recorded cycle");
            let then = &drawn[k as usize];
            assert_eq!(replayed.step, k);
            assert_eq!(replayed.pose, then.pose, "cycle {k}");
            assert_eq!(replayed.mode, then.mode, "cycle {k}");
            assert_eq!(replayed.scan_points, then.scan_points, "cycle {k}");
            assert_eq!(replayed.tentacle, then.tentacle, "cycle {k}");
            assert_eq!(replayed.trail, then.trail, "cycle {k}");
            assert_eq!(
                (&replayed.hits, &replayed.leaves),
                (&then.hits, &then.leaves),
                "cycle {k}"
            );
            assert_eq!(replayed.antennae.len(), then.antennae.len());
            for (a, b) in replayed.antennae.iter().zip(&then.antennae) {
                assert_eq!((&a.polygon, a.hit), (&b.polygon, b.hit), "cycle {k}");
            }
        }
        assert!(timeline.frame_at(live.steps() + 1, &live).is_none());
    }

    #[test]
    fn a_long_run_keeps_at_most_the_budget_of_copies() {
        let mut live = sim(0.02);
        let mut timeline = Timeline::default();
        timeline.record(&mut live);
        for _ in 0..40_000 {
            if live.step().is_some() {
                break;
            }
            timeline.record(&mut live);
        }
        assert!(timeline.len() <= MAX_CHECKPOINTS, "{}", timeline.len());
        assert!(timeline.len() > MAX_CHECKPOINTS / 2 - 2, "{} copies", timeline.len());
        // Copies cover the run evenly: S, then every `spacing` cycles.
        assert!(timeline.spacing() * MAX_CHECKPOINTS as u64 >= live.steps());
        let k = live.steps() - 7;
        let f = timeline.frame_at(k, &live).expect("recorded");
        assert_eq!(f.step, k);
    }
}
