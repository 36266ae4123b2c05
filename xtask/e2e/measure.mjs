// Watching a run from inside the page: every animation frame records the
// time, `bugsim.state().steps` and the app's own frame-cost estimate until
// the run ends, so the tests get the simulation speed (steps per second at
// the app's maximum speed), the frame times while the view animates, and
// how a frame splits into painting and stepping.

/** Samples each animation frame until the run ends (or `timeout` ms pass). */
export async function observeRun(page, timeout = 180_000) {
  return page.evaluate(
    (limit) =>
      new Promise((done) => {
        const read = () => {
          const s = window.bugsim.state();
          return typeof s === 'string' ? JSON.parse(s) : s;
        };
        const t = [];
        const steps = [];
        const overhead = [];
        const budget = [];
        const tick = (now) => {
          const s = read();
          t.push(now);
          steps.push(s.steps);
          if (s.frame_overhead_ms != null) overhead.push(s.frame_overhead_ms);
          budget.push(s.step_budget_ms);
          const timedOut = now - t[0] > limit;
          if (s.outcome !== null || (!s.running && steps.length > 2) || timedOut) {
            // A run that outlives the test is stopped, so it cannot slow the next one.
            if (timedOut) window.bugsim.stop();
            done({ t, steps, overhead, budget, outcome: s.outcome, timedOut });
          } else {
            requestAnimationFrame(tick);
          }
        };
        requestAnimationFrame(tick);
      }),
    timeout,
  );
}

function quantile(sorted, q) {
  return sorted.length ? sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))] : 0;
}

/** Steps per second and frame-time statistics of an observed run. */
export function summarise(run) {
  const ms = run.t[run.t.length - 1] - run.t[0];
  const deltas = run.t.slice(1).map((v, i) => v - run.t[i]).sort((a, b) => a - b);
  const steps = run.steps[run.steps.length - 1] - run.steps[0];
  const round = (v) => Math.round(v * 10) / 10;
  return {
    outcome: run.outcome,
    steps: run.steps[run.steps.length - 1],
    seconds: round(ms / 1000),
    steps_per_second: Math.round((steps * 1000) / ms),
    frames: run.t.length,
    frame_ms_median: round(quantile(deltas, 0.5)),
    frame_ms_p95: round(quantile(deltas, 0.95)),
    frame_ms_max: round(deltas[deltas.length - 1] ?? 0),
    // What the app measured itself: a frame's cost besides stepping, and its stepping budget.
    paint_ms_median: round(quantile([...(run.overhead ?? [])].sort((a, b) => a - b), 0.5)),
    step_budget_ms_median: round(quantile([...(run.budget ?? [])].sort((a, b) => a - b), 0.5)),
  };
}
