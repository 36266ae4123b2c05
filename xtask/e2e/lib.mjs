// What the browser tests share: the configuration `cargo xtask e2e` passes in
// the environment, launching headless Chromium with the flags that work on
// these machines (see shared/WEB.md), and small helpers on the page and on
// the app's `window.bugsim` API.

import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { setTimeout as sleep } from 'node:timers/promises';
import { chromium } from 'playwright-core';

function required(name) {
  const v = process.env[name];
  if (!v) throw new Error(`${name} is not set: run the tests through \`cargo xtask e2e\``);
  return v;
}

/** The run's configuration, from `cargo xtask e2e`. */
export const config = {
  url: required('BUGSIM_URL'),
  backend: process.env.BUGSIM_BACKEND ?? 'webgl2',
  suite: process.env.BUGSIM_SUITE ?? 'full',
  runTimeoutMs: 1000 * Number(process.env.BUGSIM_RUN_TIMEOUT_S ?? 900),
  chromium: process.env.BUGSIM_CHROMIUM ?? '/usr/bin/chromium',
  out: required('BUGSIM_OUT'),
  // The list is cargo xtask e2e's (its DEFAULT_ALGOS, or --algo): one place to edit.
  algos: required('BUGSIM_ALGOS').split(',').filter(Boolean),
  wasm: required('BUGSIM_WASM'),
  maps: required('BUGSIM_MAPS'),
};

/** Chromium flags that work here for every backend. */
export const BASE_ARGS = [
  '--headless',
  '--no-sandbox',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
];

/** Added for WebGPU: Vulkan on SwiftShader (without `Vulkan` the canvas stays blank). */
export const WEBGPU_ARGS = [
  '--enable-unsafe-webgpu',
  '--enable-features=Vulkan',
  '--use-vulkan=swiftshader',
  '--use-angle=swiftshader',
];

/** The size of the page's viewport, CSS pixels. */
export const VIEWPORT = { width: 1280, height: 800 };

/** The page URL for this backend: WebGL2 is forced with `?backend=gl`. */
export function appUrl(fragment = '') {
  const query = config.backend === 'webgl2' ? '?backend=gl' : '';
  return `${config.url}${query}${fragment}`;
}

/**
 * Launches Chromium on a fresh profile directory and opens one page.
 * Every console error and uncaught page error is collected in `errors`.
 */
export async function launch() {
  const profile = mkdtempSync(join(tmpdir(), 'bugsim-e2e-'));
  const args = config.backend === 'webgpu' ? [...BASE_ARGS, ...WEBGPU_ARGS] : BASE_ARGS;
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: config.chromium,
    headless: true,
    args,
    viewport: VIEWPORT,
  });
  const page = context.pages()[0] ?? (await context.newPage());
  const errors = [];
  const logs = [];
  page.on('console', (msg) => {
    logs.push(`${msg.type()}: ${msg.text()}`);
    if (msg.type() === 'error') errors.push(`${msg.text()} [${msg.location().url}]`);
  });
  page.on('pageerror', (err) => errors.push(`uncaught: ${err.message}`));
  const close = async () => {
    await context.close();
    rmSync(profile, { recursive: true, force: true });
  };
  return { context, page, errors, logs, close };
}

/** Waits until `window.bugsim` exists; returns ms from navigation start to the first frame after it. */
export async function waitForApp(page, timeout = 60_000) {
  await page.waitForFunction(
    () => window.bugsim !== undefined || document.getElementById('bugsim-error')?.textContent?.trim(),
    null,
    { timeout, polling: 50 },
  );
  const failure = await page.evaluate(() => document.getElementById('bugsim-error')?.textContent?.trim());
  if (failure && !(await page.evaluate(() => window.bugsim !== undefined))) {
    throw new Error(`the app did not start: ${failure}`);
  }
  return page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => ok(performance.now()))));
}

/** `bugsim.state()`, parsed. */
export async function state(page) {
  return page.evaluate(() => {
    const s = window.bugsim.state();
    return typeof s === 'string' ? JSON.parse(s) : s;
  });
}

/** `bugsim.scenario()`, parsed. */
export async function scenario(page) {
  return page.evaluate(() => {
    const s = window.bugsim.scenario();
    return typeof s === 'string' ? JSON.parse(s) : s;
  });
}

/** Polls `state()` until `pred(state)` holds; throws with the last state on timeout. */
export async function waitForState(page, pred, what, timeout = 120_000) {
  const deadline = Date.now() + timeout;
  let last;
  while (Date.now() < deadline) {
    last = await state(page);
    if (pred(last)) return last;
    await sleep(100);
  }
  throw new Error(`timed out after ${timeout} ms waiting for ${what}; last state ${JSON.stringify(last)}`);
}

/** Saves a screenshot as target/e2e/<backend>-<name>.png and returns its bytes. */
export async function screenshot(page, name) {
  const path = join(config.out, `${config.backend}-${name}.png`);
  return page.screenshot({ path });
}

/** Writes a JSON file into target/e2e. */
export function writeJson(name, value) {
  writeFileSync(join(config.out, name), `${JSON.stringify(value, null, 2)}\n`);
}

/** Waits for `n` animation frames. */
export async function frames(page, n = 2) {
  await page.evaluate(
    (count) =>
      new Promise((ok) => {
        let left = count;
        const tick = () => (--left <= 0 ? ok() : requestAnimationFrame(tick));
        requestAnimationFrame(tick);
      }),
    n,
  );
}

/** Which context owns the canvas: 'webgl2', 'webgpu' or 'unknown'. */
export async function canvasBackend(page) {
  return page.evaluate(() => {
    const canvas = document.getElementById('the_canvas_id');
    if (!canvas) return 'no canvas';
    // A canvas hands out only the kind of context it already has.
    if (canvas.getContext('webgl2')) return 'webgl2';
    if (canvas.getContext('webgpu')) return 'webgpu';
    return 'unknown';
  });
}
