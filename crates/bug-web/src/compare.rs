//! Run → Compare: two or more runs on the document's map from the same S
//! to the same T, each its own algorithm and parameter set, stepped in
//! lockstep, and their results side by side.
//!
//! Entry points: [`Comparison`] (owned by the app while the comparison is
//! open), [`CompareEntry`], [`CompareRow`] (a results table row, as
//! `bugsim.state().compare.rows` reports it), [`Comparison::csv`]. Like
//! [`Runner`](crate::run::Runner) a comparison builds its simulations from
//! the document when it starts, and a change of the document drops them
//! (the runs ran on the old one); its entries stay.
//!
//! Each run is the `Simulation` `bugsim run` makes of the same scenario, so
//! a row equals that command's report. Lockstep: every frame runs rounds in
//! which each unfinished run takes one cycle, so the runs are always at the
//! same cycle until they end.

use bug_core::prelude::*;
use bug_core::reach::{Reachable, reach_scenario};
use serde::Serialize;

use crate::document::Document;
use crate::run::{Pacer, Speed};

/// Where a run's parameters come from.
#[derive(Debug, Clone, PartialEq)]
pub enum ParamSource {
    /// The document's parameters when the comparison starts.
    Document,
    /// A named set of values kept by the comparison (defaults, a saved copy
    /// of the document's, or a script's).
    Set {
        /// Shown in the run's label.
        name: String,
        /// The values (boxed: a run on the document's holds none).
        params: Box<Params>,
    },
}

impl ParamSource {
    /// The name shown in labels and the table (`document` for the document's).
    pub fn name(&self) -> &str {
        match self {
            ParamSource::Document => "document",
            ParamSource::Set { name, .. } => name,
        }
    }

    fn params<'a>(&'a self, doc: &'a Document) -> &'a Params {
        match self {
            ParamSource::Document => &doc.params,
            ParamSource::Set { params, .. } => params,
        }
    }
}

/// One run of a comparison: an algorithm and its parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct CompareEntry {
    /// Which algorithm drives.
    pub algorithm: AlgorithmKind,
    /// Its parameters.
    pub params: ParamSource,
}

impl CompareEntry {
    /// An entry on the document's parameters.
    pub fn on_document(algorithm: AlgorithmKind) -> Self {
        Self {
            algorithm,
            params: ParamSource::Document,
        }
    }

    /// The label of the run in the table: the algorithm's CLI name, and the
    /// parameter set's name unless it is the document's.
    pub fn label(&self) -> String {
        match &self.params {
            ParamSource::Document => self.algorithm.name().to_string(),
            set => format!("{} · {}", self.algorithm.name(), set.name()),
        }
    }
}

/// Why a comparison cannot start.
#[derive(Debug, Clone, PartialEq)]
pub enum CompareError {
    /// Fewer than two runs were asked for.
    TooFew(usize),
    /// One run's scenario does not validate: its label and the core's reason.
    Invalid(String, ParamError),
}

impl core::fmt::Display for CompareError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            CompareError::TooFew(n) => write!(f, "a comparison needs two or more runs, not {n}"),
            CompareError::Invalid(label, e) => write!(f, "{label} cannot run: {e}"),
        }
    }
}

/// The most runs one comparison holds (every algorithm with two sets).
pub const MAX_RUNS: usize = 20;

/// Reachability for one car: the verdict and the shortest path, if the
/// check could run.
type CarReach = Option<(Reachable, Option<f64>)>;

/// One running simulation of a comparison, and the car's shortest path.
#[derive(Debug)]
struct CompareRun {
    sim: Simulation,
    /// Reachability for this run's car, computed when it was built.
    reach: CarReach,
}

/// One row of the results table.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CompareRow {
    /// The run's label.
    pub label: String,
    /// The algorithm's CLI name.
    pub algorithm: String,
    /// The parameter set's name.
    pub params: String,
    /// `null` while running; else the CLI report's outcome.
    pub outcome: Option<String>,
    /// Cycles run.
    pub steps: u64,
    /// Path length so far.
    pub path_length: f64,
    /// Whether this car can reach T (`yes`, `no`, `unsure`), if computed.
    pub reachable: Option<String>,
    /// The car's own shortest path S → T (`bug_core::reach`), if any.
    pub shortest: Option<f64>,
    /// `path_length / shortest`, once the run reached the goal.
    pub ratio: Option<f64>,
    /// Hit points H.
    pub hits: usize,
    /// Leave points L.
    pub leaves: usize,
    /// Least body clearance so far.
    pub min_clearance: f64,
}

/// A comparison; see the module docs.
#[derive(Debug)]
pub struct Comparison {
    entries: Vec<CompareEntry>,
    /// Built at Start from the document; `None` before and after a reset.
    runs: Option<Vec<CompareRun>>,
    running: bool,
    pacer: Pacer,
}

impl Comparison {
    /// A comparison of `entries`, not started.
    pub fn new(entries: Vec<CompareEntry>) -> Result<Self, CompareError> {
        if entries.len() < 2 || entries.len() > MAX_RUNS {
            return Err(CompareError::TooFew(entries.len()));
        }
        Ok(Self {
            entries,
            runs: None,
            running: false,
            pacer: Pacer::default(),
        })
    }

    /// The runs asked for.
    pub fn entries(&self) -> &[CompareEntry] {
        &self.entries
    }

    /// Builds every run from `doc` if there are none; checks each run's
    /// scenario first, so nothing changes if one cannot run.
    fn build(&mut self, doc: &Document) -> Result<(), CompareError> {
        if self.runs.is_some() {
            return Ok(());
        }
        let mut runs = Vec::with_capacity(self.entries.len());
        // Runs of the same car share one reachability check.
        let mut reached: Vec<((f64, f64, f64), CarReach)> = Vec::new();
        for entry in &self.entries {
            let mut scenario = doc.scenario();
            scenario.algorithm = entry.algorithm;
            scenario.params = entry.params.params(doc).clone();
            let p = &scenario.params;
            let car = (p.car_length, p.car_width, p.goal_tolerance);
            let reach = match reached.iter().find(|(c, _)| *c == car) {
                Some((_, r)) => *r,
                None => {
                    let r = reach_scenario(&scenario).ok().map(|r| (r.verdict, r.shortest));
                    reached.push((car, r));
                    r
                }
            };
            let sim = Simulation::new(scenario).map_err(|e| CompareError::Invalid(entry.label(), e))?;
            runs.push(CompareRun { sim, reach });
        }
        self.runs = Some(runs);
        Ok(())
    }

    /// Starts (or resumes) the runs; a finished comparison starts over.
    pub fn start(&mut self, doc: &Document) -> Result<(), CompareError> {
        if self.finished() {
            self.runs = None;
        }
        self.build(doc)?;
        self.running = true;
        Ok(())
    }

    /// Pauses the runs.
    pub fn stop(&mut self) {
        self.running = false;
    }

    /// Runs one round (one cycle of each unfinished run); pauses.
    pub fn step_once(&mut self, doc: &Document) -> Result<(), CompareError> {
        self.build(doc)?;
        self.running = false;
        if let Some(runs) = self.runs.as_mut() {
            round(runs);
        }
        Ok(())
    }

    /// Drops the runs: the cars go back to the start; the entries stay.
    pub fn reset(&mut self) {
        self.runs = None;
        self.running = false;
    }

    /// Runs every run to its end at once (tests and pictures).
    pub fn finish(&mut self, doc: &Document) -> Result<(), CompareError> {
        self.build(doc)?;
        if let Some(runs) = self.runs.as_mut() {
            while !round(runs) {}
        }
        self.running = false;
        Ok(())
    }

    /// Advances the running comparison for one frame; returns the rounds run.
    pub fn advance(&mut self, speed: Speed) -> u64 {
        let Some(runs) = self.runs.as_mut().filter(|_| self.running) else {
            self.running = false;
            self.pacer.pause();
            return 0;
        };
        let (done, ended) = self.pacer.frame(speed, || round(runs));
        if ended {
            self.running = false;
        }
        done
    }

    /// Whether the runs are stepping.
    pub fn is_running(&self) -> bool {
        self.running
    }

    /// Whether the runs exist and every one has ended.
    pub fn finished(&self) -> bool {
        self.runs
            .as_ref()
            .is_some_and(|runs| runs.iter().all(|r| r.sim.outcome().is_some()))
    }

    /// The simulations, in entry order, once started.
    pub fn sims(&self) -> impl Iterator<Item = &Simulation> {
        self.runs.iter().flatten().map(|r| &r.sim)
    }

    /// The results table, one row per entry (zeros before Start).
    pub fn rows(&self) -> Vec<CompareRow> {
        self.entries
            .iter()
            .enumerate()
            .map(|(i, entry)| {
                let run = self.runs.as_ref().and_then(|runs| runs.get(i));
                row(entry, run)
            })
            .collect()
    }

    /// The results table as CSV, a header and one line per run.
    pub fn csv(&self) -> String {
        let mut out = String::from(
            "run,algorithm,params,outcome,steps,path_length,reachable,shortest,ratio,hits,leaves,min_clearance\n",
        );
        let opt = |v: Option<f64>, digits: usize| v.map_or(String::new(), |v| format!("{v:.digits$}"));
        for r in self.rows() {
            out.push_str(&format!(
                "{},{},{},{},{},{:.3},{},{},{},{},{},{:.3}\n",
                csv_field(&r.label),
                r.algorithm,
                csv_field(&r.params),
                r.outcome.as_deref().unwrap_or("running"),
                r.steps,
                r.path_length,
                r.reachable.as_deref().unwrap_or(""),
                opt(r.shortest, 3),
                opt(r.ratio, 3),
                r.hits,
                r.leaves,
                r.min_clearance,
            ));
        }
        out
    }
}

/// One cycle of each unfinished run; returns whether all have ended.
fn round(runs: &mut [CompareRun]) -> bool {
    let mut all_ended = true;
    for run in runs {
        if run.sim.outcome().is_none() && run.sim.step().is_none() {
            all_ended = false;
        }
    }
    all_ended
}

fn row(entry: &CompareEntry, run: Option<&CompareRun>) -> CompareRow {
    let (outcome, steps, path_length, hits, leaves, min_clearance, reach) = match run {
        Some(run) => {
            let sim = &run.sim;
            let report = sim.report();
            (
                sim.outcome().map(|o| o.name().to_string()),
                sim.steps(),
                sim.path_length(),
                sim.hits().len(),
                sim.leaves().len(),
                report.min_clearance,
                run.reach,
            )
        }
        None => (None, 0, 0.0, 0, 0, f64::INFINITY, None),
    };
    let shortest = reach.and_then(|(_, s)| s);
    let goal = outcome.as_deref() == Some(Outcome::Goal.name());
    CompareRow {
        label: entry.label(),
        algorithm: entry.algorithm.name().to_string(),
        params: entry.params.name().to_string(),
        ratio: shortest.filter(|s| goal && *s > 0.0).map(|s| path_length / s),
        outcome,
        steps,
        path_length,
        reachable: reach.map(|(v, _)| v.name().to_string()),
        shortest,
        hits,
        leaves,
        min_clearance,
    }
}

/// A CSV field, quoted when it holds a comma or a quote.
fn csv_field(text: &str) -> String {
    if text.contains([',', '"', '\n']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn quick_doc() -> Document {
        let mut doc = Document::default();
        doc.params.step = 1.0;
        doc
    }

    #[test]
    fn each_row_is_the_report_of_the_same_scenario_run_alone() {
        let doc = quick_doc();
        let kinds = [AlgorithmKind::PolylineBug, AlgorithmKind::Bug2];
        let mut c = Comparison::new(kinds.iter().map(|&k| CompareEntry::on_document(k)).collect()).expect("two runs");
        c.finish(&doc).expect("valid");
        assert!(c.finished());
        for (row, kind) in c.rows().iter().zip(kinds) {
            let mut scenario = doc.scenario();
            scenario.algorithm = kind;
            let alone = Simulation::new(scenario).expect("valid").run();
            assert_eq!(row.outcome.as_deref(), Some(alone.outcome.name()));
            assert_eq!(row.steps, alone.steps);
            assert_eq!(row.path_length, alone.path_length);
            assert_eq!((row.hits, row.leaves), (alone.hits.len(), alone.leaves.len()));
            assert_eq!(row.min_clearance, alone.min_clearance);
        }
    }

    #[test]
    fn the_runs_step_in_lockstep_until_each_ends() {
        let doc = quick_doc();
        let entries = vec![
            CompareEntry::on_document(AlgorithmKind::GoToGoal),
            CompareEntry::on_document(AlgorithmKind::PolylineBug),
        ];
        let mut c = Comparison::new(entries).expect("two runs");
        for _ in 0..5 {
            c.step_once(&doc).expect("valid");
        }
        let steps: Vec<u64> = c.sims().map(Simulation::steps).collect();
        assert_eq!(steps, vec![5, 5]);
        c.start(&doc).expect("valid");
        let rounds = c.advance(Speed {
            steps_per_frame: 7,
            max: false,
        });
        assert_eq!(rounds, 7);
        assert!(c.sims().all(|s| s.steps() == 12 || s.outcome().is_some()));
        c.reset();
        assert_eq!(c.sims().count(), 0);
        assert_eq!(c.rows()[0].steps, 0);
    }

    #[test]
    fn a_second_parameter_set_is_its_own_run() {
        let doc = quick_doc();
        let mut wide = doc.params.clone();
        wide.sensor_range = 100.0;
        let entries = vec![
            CompareEntry::on_document(AlgorithmKind::PolylineBug),
            CompareEntry {
                algorithm: AlgorithmKind::PolylineBug,
                params: ParamSource::Set {
                    name: "range 100".to_string(),
                    params: Box::new(wide),
                },
            },
        ];
        let mut c = Comparison::new(entries).expect("two runs");
        c.finish(&doc).expect("valid");
        let rows = c.rows();
        assert_eq!(rows[1].label, "polyline-bug · range 100");
        let ranges: Vec<f64> = c.sims().map(|s| s.params().sensor_range).collect();
        assert_eq!(ranges, vec![doc.params.sensor_range, 100.0]);
        let csv = c.csv();
        assert_eq!(csv.lines().count(), 3, "{csv}");
        assert!(
            csv.lines()
                .nth(2)
                .is_some_and(|l| l.starts_with("polyline-bug · range 100,polyline-bug,range 100,"))
        );
    }

    #[test]
    fn too_few_runs_or_an_invalid_set_are_refused_with_the_reason() {
        assert_eq!(
            Comparison::new(vec![CompareEntry::on_document(AlgorithmKind::Bug2)]).map(drop),
            Err(CompareError::TooFew(1))
        );
        let doc = quick_doc();
        let mut bad = doc.params.clone();
        bad.rho = 0.5;
        let mut c = Comparison::new(vec![
            CompareEntry::on_document(AlgorithmKind::Bug2),
            CompareEntry {
                algorithm: AlgorithmKind::ArcBug,
                params: ParamSource::Set {
                    name: "bad".to_string(),
                    params: Box::new(bad),
                },
            },
        ])
        .expect("two runs");
        let e = c.start(&doc).expect_err("invalid");
        assert_eq!(
            e.to_string(),
            "arc-bug · bad cannot run: rho = 0.5 is out of range: must be greater than 1"
        );
        assert_eq!(c.sims().count(), 0, "nothing was built");
    }
}
