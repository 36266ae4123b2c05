//! Driving a `bug_core::sim::Simulation` from the window: Start, Stop
//! (pause), Step, Reset, and the speed control.
//!
//! Entry points: [`Runner`], [`Speed`]. A run is built from the document
//! when it starts (validated by the core, whose message is returned on
//! failure) and advanced a number of steps per frame within a time budget,
//! so the window stays responsive at any speed.

use bug_core::prelude::*;
use serde::{Deserialize, Serialize};
use web_time::{Duration, Instant};

use crate::document::Document;

/// The longest a frame spends stepping the simulation at full speed.
pub const FRAME_BUDGET: Duration = Duration::from_millis(10);

/// How many steps each frame runs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Speed {
    /// Steps per frame (1 = real time, one step per frame).
    pub steps_per_frame: u32,
    /// Ignore `steps_per_frame` and step for the whole frame budget.
    pub max: bool,
}

impl Default for Speed {
    fn default() -> Self {
        Self {
            steps_per_frame: 200,
            max: true,
        }
    }
}

/// The run state shown in the status bar.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RunState {
    /// No run yet (or reset).
    Idle,
    /// Stepping every frame.
    Running,
    /// Started, then stopped before the end.
    Paused,
    /// The run has ended.
    Finished(Outcome),
}

/// The current run, if any.
#[derive(Debug, Default)]
pub struct Runner {
    sim: Option<Simulation>,
    running: bool,
}

impl Runner {
    /// Starts (or resumes) the run. A finished run starts over. Returns the
    /// core's message if the scenario cannot run.
    pub fn start(&mut self, doc: &Document) -> Result<(), ParamError> {
        if self.sim.as_ref().is_some_and(|s| s.outcome().is_some()) {
            self.sim = None;
        }
        if self.sim.is_none() {
            self.sim = Some(Simulation::new(doc.scenario())?.with_trace());
        }
        self.running = true;
        Ok(())
    }

    /// Pauses the run (Stop).
    pub fn stop(&mut self) {
        self.running = false;
    }

    /// Runs exactly one cycle (starting a run if there is none); pauses.
    pub fn step_once(&mut self, doc: &Document) -> Result<(), ParamError> {
        if self.sim.as_ref().is_some_and(|s| s.outcome().is_some()) {
            return Ok(());
        }
        if self.sim.is_none() {
            self.sim = Some(Simulation::new(doc.scenario())?.with_trace());
        }
        self.running = false;
        if let Some(sim) = self.sim.as_mut() {
            sim.step();
        }
        Ok(())
    }

    /// Drops the run; the car goes back to the start.
    pub fn reset(&mut self) {
        self.sim = None;
        self.running = false;
    }

    /// Advances a running simulation for one frame; returns the steps run.
    pub fn advance(&mut self, speed: Speed) -> u64 {
        if !self.running {
            return 0;
        }
        let Some(sim) = self.sim.as_mut() else {
            self.running = false;
            return 0;
        };
        let started = Instant::now();
        let limit = if speed.max {
            u64::MAX
        } else {
            u64::from(speed.steps_per_frame.max(1))
        };
        let mut done = 0u64;
        while done < limit {
            done += 1;
            if sim.step().is_some() {
                self.running = false;
                break;
            }
            // Check the clock every 32 steps: cheap, and fine-grained enough.
            if done.is_multiple_of(32) && started.elapsed() >= FRAME_BUDGET {
                break;
            }
        }
        done
    }

    /// Runs to the end without a time budget (tests and automation).
    pub fn finish(&mut self, doc: &Document) -> Result<Report, ParamError> {
        self.start(doc)?;
        let report = match self.sim.as_mut() {
            Some(sim) => sim.run(),
            None => Simulation::new(doc.scenario())?.run(),
        };
        self.running = false;
        Ok(report)
    }

    /// The run state.
    pub fn state(&self) -> RunState {
        match &self.sim {
            None => RunState::Idle,
            Some(s) => match s.outcome() {
                Some(o) => RunState::Finished(o),
                None if self.running => RunState::Running,
                None => RunState::Paused,
            },
        }
    }

    /// Whether the simulation is stepping.
    pub fn is_running(&self) -> bool {
        self.running
    }

    /// The simulation, once started.
    pub fn sim(&self) -> Option<&Simulation> {
        self.sim.as_ref()
    }
}

#[cfg(test)]
#[allow(clippy::field_reassign_with_default)]
mod tests {
    use super::*;

    #[test]
    fn start_stop_step_reset() {
        let mut doc = Document::default();
        doc.algorithm = AlgorithmKind::GoToGoal;
        doc.params.step = 1.0;
        let mut r = Runner::default();
        assert_eq!(r.state(), RunState::Idle);
        r.step_once(&doc).expect("valid");
        assert_eq!(r.state(), RunState::Paused);
        assert_eq!(r.sim().map(Simulation::steps), Some(1));
        r.start(&doc).expect("valid");
        let n = r.advance(Speed {
            steps_per_frame: 5,
            max: false,
        });
        assert_eq!(n, 5);
        assert_eq!(r.sim().map(Simulation::steps), Some(6));
        r.stop();
        assert_eq!(r.advance(Speed::default()), 0);
        r.reset();
        assert_eq!(r.state(), RunState::Idle);
    }

    #[test]
    fn an_invalid_scenario_returns_the_core_message() {
        let mut doc = Document::default();
        doc.params.rho = 0.5;
        let e = Runner::default().start(&doc).expect_err("invalid");
        assert_eq!(e.to_string(), "rho = 0.5 is out of range: must be greater than 1");
    }
}
