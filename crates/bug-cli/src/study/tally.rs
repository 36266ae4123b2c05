//! What the study counts over a group of runs (one algorithm, or one
//! algorithm on one map family): the report's cells before formatting.

use bug_core::reach::Reachable;

use super::stats::{quantile, sorted_finite};
use crate::results::Row;

/// The counts and samples of a group of runs.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Tally {
    /// Runs in the group.
    pub runs: usize,
    /// Runs whose goal the car can reach (`reachable = yes`).
    pub reachable: usize,
    /// Of those, the runs that reached the goal.
    pub reachable_goal: usize,
    /// Runs that ended `unreachable` although `reachable = yes`.
    pub false_unreachable: usize,
    /// Runs that ended `stuck`.
    pub stuck: usize,
    /// path_length / optimal_body of the runs that reached the goal (those
    /// with a known, positive optimal_body), ascending.
    pub body_ratios: Vec<f64>,
    /// Steps of the runs that reached the goal, ascending.
    pub goal_steps: Vec<f64>,
    /// Sum of the runs' wall times, seconds (the reachability check not
    /// included).
    pub wall_s: f64,
}

impl Tally {
    /// The tally of `rows`.
    pub fn of<'a>(rows: impl IntoIterator<Item = &'a Row>) -> Self {
        let mut t = Tally::default();
        let (mut ratios, mut steps) = (Vec::new(), Vec::new());
        for r in rows {
            let goal = r.outcome == "goal";
            t.runs += 1;
            if r.reachable == Some(Reachable::Yes.name()) {
                t.reachable += 1;
                t.reachable_goal += usize::from(goal);
            }
            t.false_unreachable += usize::from(r.false_unreachable());
            t.stuck += usize::from(r.outcome == "stuck");
            if goal {
                if let (Some(len), Some(body)) = (r.path_length, r.optimal_body.filter(|b| *b > 0.0)) {
                    ratios.push(len / body);
                }
                if let Some(s) = r.steps {
                    steps.push(s as f64);
                }
            }
            t.wall_s += r.wall_ms / 1000.0;
        }
        t.body_ratios = sorted_finite(&ratios);
        t.goal_steps = sorted_finite(&steps);
        t
    }

    /// Goal runs among the reachable ones, in percent; `None` when no run
    /// is reachable.
    pub fn success_percent(&self) -> Option<f64> {
        (self.reachable > 0).then(|| 100.0 * self.reachable_goal as f64 / self.reachable as f64)
    }

    /// Quantile `q` of path_length / optimal_body over the goal runs.
    pub fn ratio_quantile(&self, q: f64) -> Option<f64> {
        quantile(&self.body_ratios, q)
    }

    /// Median steps of the goal runs.
    pub fn median_goal_steps(&self) -> Option<f64> {
        quantile(&self.goal_steps, 0.5)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(outcome: &str, reachable: Option<&'static str>, path: f64, body: Option<f64>, steps: u64) -> Row {
        let mut r = Row::error("p", "m.map", "bug2", None, String::new(), 500.0);
        r.outcome = outcome.to_string();
        r.reachable = reachable;
        r.path_length = Some(path);
        r.optimal_body = body;
        r.steps = Some(steps);
        r
    }

    #[test]
    fn success_counts_goal_runs_among_the_reachable_only() {
        let rows = [
            row("goal", Some("yes"), 12.0, Some(10.0), 30),
            row("unreachable", Some("yes"), 5.0, Some(10.0), 9),
            row("goal", Some("unsure"), 30.0, Some(20.0), 50),
            row("stuck", Some("no"), 1.0, None, 7),
        ];
        let t = Tally::of(&rows);
        assert_eq!((t.runs, t.reachable, t.reachable_goal), (4, 2, 1));
        assert_eq!((t.false_unreachable, t.stuck), (1, 1));
        // 1 goal of 2 reachable.
        assert_eq!(t.success_percent(), Some(50.0));
        // Goal runs: 12 / 10 = 1.2 and 30 / 20 = 1.5; median (1.2 + 1.5) / 2.
        assert_eq!(t.body_ratios, vec![1.2, 1.5]);
        assert_eq!(t.median_goal_steps(), Some(40.0));
        // Four runs of 500 ms.
        assert_eq!(t.wall_s, 2.0);
    }

    #[test]
    fn an_empty_group_has_no_rates() {
        let t = Tally::of(&[]);
        assert_eq!(t.success_percent(), None);
        assert_eq!(t.ratio_quantile(0.5), None);
        assert_eq!(t.median_goal_steps(), None);
    }
}
