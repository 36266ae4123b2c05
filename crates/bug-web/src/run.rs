//! Driving a `bug_core::sim::Simulation` from the window: Start, Stop
//! (pause), Step, Reset, and the speed control.
//!
//! Entry points: [`Runner`], [`Speed`], [`step_budget`]. A run is built
//! from the document when it starts (validated by the core, whose message
//! is returned on failure) and advanced a number of steps per frame within a
//! time budget, so the window stays responsive at any speed.
//!
//! At maximum speed the budget adapts to what a frame costs besides
//! stepping (building, painting and presenting the window): it fills a
//! frame period of [`TARGET_FRAME`] when painting is cheap (a GPU), and is
//! [`STEP_SHARE`] times the painting cost when painting is dear (a software
//! renderer such as headless Chromium's SwiftShader, where one frame takes
//! hundreds of milliseconds), so the simulation gets most of the wall time
//! either way while the window keeps repainting — never less often than
//! every [`MAX_BUDGET`] plus one painting.

use bug_core::prelude::*;
use serde::{Deserialize, Serialize};
use web_time::{Duration, Instant};

use crate::document::Document;
use crate::replay::Timeline;

/// The frame period aimed at when stepping at maximum speed.
pub const TARGET_FRAME: Duration = Duration::from_millis(66);

/// At maximum speed, stepping gets at least this many times the time the
/// rest of a frame takes (3: three quarters of the wall time).
pub const STEP_SHARE: u32 = 3;

/// The least time a frame steps for at maximum speed.
pub const MIN_BUDGET: Duration = Duration::from_millis(4);

/// The most time one frame steps for, however dear painting is: the window
/// answers the mouse at least this often (plus one painting).
pub const MAX_BUDGET: Duration = Duration::from_millis(1000);

/// The stepping budget of a first frame, before any painting was timed.
const FIRST_BUDGET: Duration = Duration::from_millis(10);

/// Longer gaps between frames are not painting (a hidden tab, a debugger)
/// and are left out of the painting estimate.
const MAX_OVERHEAD_SAMPLE: Duration = Duration::from_millis(3000);

/// How long a frame steps for at maximum speed when the rest of the frame
/// (everything but stepping) takes `overhead`: the rest of a
/// [`TARGET_FRAME`] period, or [`STEP_SHARE`] × `overhead` if that is more,
/// within [`MIN_BUDGET`]..=[`MAX_BUDGET`].
pub fn step_budget(overhead: Duration) -> Duration {
    TARGET_FRAME
        .saturating_sub(overhead)
        .max(overhead * STEP_SHARE)
        .clamp(MIN_BUDGET, MAX_BUDGET)
}

/// How many steps each frame runs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Speed {
    /// Steps per frame (1 = real time, one step per frame).
    pub steps_per_frame: u32,
    /// Ignore `steps_per_frame` and step for the whole frame budget
    /// ([`step_budget`]).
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

/// How long each frame steps for: measures what the rest of a frame costs
/// and gives stepping its budget ([`step_budget`]). The single run and a
/// comparison each have one.
#[derive(Debug, Default)]
pub struct Pacer {
    /// When the last frame's stepping ended, while running.
    stepped_until: Option<Instant>,
    /// Smoothed time of a frame without its stepping (painting and the rest).
    overhead: Option<Duration>,
}

impl Pacer {
    /// Runs `cycle` for one frame at `speed` — up to `steps_per_frame`
    /// times, or for the frame's budget at maximum speed — until it returns
    /// `true` (the run ended); returns how often it ran and whether it
    /// ended. A pacer not called in a frame (paused) forgets its last frame.
    pub fn frame(&mut self, speed: Speed, mut cycle: impl FnMut() -> bool) -> (u64, bool) {
        let started = Instant::now();
        if let Some(last) = self.stepped_until {
            let sample = started.duration_since(last);
            if sample <= MAX_OVERHEAD_SAMPLE {
                self.overhead = Some(match self.overhead {
                    // Smoothed over a few frames: one slow frame does not swing the budget.
                    Some(old) => (old * 3 + sample) / 4,
                    None => sample,
                });
            }
        }
        let budget = self.budget();
        let limit = if speed.max {
            u64::MAX
        } else {
            u64::from(speed.steps_per_frame.max(1))
        };
        let mut done = 0u64;
        let mut ended = false;
        while done < limit {
            done += 1;
            if cycle() {
                ended = true;
                break;
            }
            // Check the clock every 16 cycles: cheap, and fine-grained enough.
            if done.is_multiple_of(16) && started.elapsed() >= budget {
                break;
            }
        }
        self.stepped_until = (!ended).then(Instant::now);
        (done, ended)
    }

    /// A frame without stepping (paused): the next frame's gap is not
    /// painting and is not measured.
    pub fn pause(&mut self) {
        self.stepped_until = None;
    }

    /// The stepping budget the next frame at maximum speed would use.
    pub fn budget(&self) -> Duration {
        self.overhead.map_or(FIRST_BUDGET, step_budget)
    }

    /// The smoothed time of a frame besides stepping, once two frames ran.
    pub fn overhead(&self) -> Option<Duration> {
        self.overhead
    }
}

/// The current run, if any.
#[derive(Debug, Default)]
pub struct Runner {
    sim: Option<Simulation>,
    running: bool,
    /// The frame budget.
    pacer: Pacer,
    /// Checkpoints of the run, for the timeline slider.
    timeline: Timeline,
    /// The cycle the timeline shows and its frame, while scrubbing.
    replay: Option<Frame>,
}

impl Runner {
    /// Starts (or resumes) the run. A finished run starts over. Returns the
    /// core's message if the scenario cannot run.
    pub fn start(&mut self, doc: &Document) -> Result<(), ParamError> {
        if self.sim.as_ref().is_some_and(|s| s.outcome().is_some()) {
            self.sim = None;
        }
        self.build(doc)?;
        self.replay = None;
        self.running = true;
        Ok(())
    }

    /// Builds the run from `doc` if there is none, noting S on the timeline.
    fn build(&mut self, doc: &Document) -> Result<(), ParamError> {
        if self.sim.is_none() {
            let mut sim = Simulation::new(doc.scenario())?.with_trace();
            self.timeline = Timeline::default();
            self.timeline.record(&mut sim);
            self.sim = Some(sim);
        }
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
        self.build(doc)?;
        self.running = false;
        self.replay = None;
        if let Some(sim) = self.sim.as_mut() {
            sim.step();
            self.timeline.record(sim);
        }
        Ok(())
    }

    /// Drops the run; the car goes back to the start.
    pub fn reset(&mut self) {
        self.sim = None;
        self.running = false;
        self.timeline = Timeline::default();
        self.replay = None;
    }

    /// Shows cycle `step` of the run on the display (the timeline slider),
    /// pausing it; `None`, or the run's last cycle, shows the run as it is.
    pub fn replay_at(&mut self, step: Option<u64>) {
        let Some(sim) = self.sim.as_ref() else {
            return;
        };
        self.running = false;
        self.replay = step
            .filter(|&k| k < sim.steps())
            .and_then(|k| self.timeline.frame_at(k, sim));
    }

    /// The frame the timeline shows, while scrubbing.
    pub fn replay_frame(&self) -> Option<&Frame> {
        self.replay.as_ref()
    }

    /// The cycle the timeline shows, while scrubbing (`None`: the run as it is).
    pub fn replay_step(&self) -> Option<u64> {
        self.replay.as_ref().map(|f| f.step)
    }

    /// The run's checkpoints.
    pub fn timeline(&self) -> &Timeline {
        &self.timeline
    }

    /// Advances a running simulation for one frame; returns the steps run.
    pub fn advance(&mut self, speed: Speed) -> u64 {
        if !self.running {
            self.pacer.pause();
            return 0;
        }
        let Some(sim) = self.sim.as_mut() else {
            self.running = false;
            return 0;
        };
        let timeline = &mut self.timeline;
        let (done, ended) = self.pacer.frame(speed, || {
            let ended = sim.step().is_some();
            timeline.record(sim);
            ended
        });
        if ended {
            self.running = false;
        }
        done
    }

    /// The stepping budget the next frame at maximum speed would use.
    pub fn budget(&self) -> Duration {
        self.pacer.budget()
    }

    /// The smoothed time of a frame besides stepping (building, painting and
    /// presenting the window), once a run has drawn two frames.
    pub fn frame_overhead(&self) -> Option<Duration> {
        self.pacer.overhead()
    }

    /// Runs to the end without a time budget (tests and automation).
    pub fn finish(&mut self, doc: &Document) -> Result<Report, ParamError> {
        self.start(doc)?;
        self.running = false;
        match self.sim.as_mut() {
            Some(sim) => {
                while sim.step().is_none() {
                    self.timeline.record(sim);
                }
                self.timeline.record(sim);
                Ok(sim.report())
            }
            None => Ok(Simulation::new(doc.scenario())?.run()),
        }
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
    fn the_budget_fills_the_frame_when_painting_is_cheap_and_scales_with_it_when_dear() {
        let ms = Duration::from_millis;
        // A GPU: 6 ms of painting leaves 60 ms of a 66 ms period for stepping.
        assert_eq!(step_budget(ms(6)), ms(60));
        // Break-even at a quarter of the period.
        assert_eq!(step_budget(ms(20)), ms(60));
        // Software rendering: three times the painting, at most a second.
        assert_eq!(step_budget(ms(200)), ms(600));
        assert_eq!(step_budget(ms(500)), MAX_BUDGET);
        assert_eq!(step_budget(Duration::ZERO), TARGET_FRAME);
    }

    #[test]
    fn an_invalid_scenario_returns_the_core_message() {
        let mut doc = Document::default();
        doc.params.rho = 0.5;
        let e = Runner::default().start(&doc).expect_err("invalid");
        assert_eq!(e.to_string(), "rho = 0.5 is out of range: must be greater than 1");
    }
}
