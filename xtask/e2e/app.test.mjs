// Browser end-to-end tests of bugsim's GUI, run by `cargo xtask e2e` once per
// backend (BUGSIM_BACKEND = webgl2 | webgpu) in headless Chromium. The tests
// share one page, in order, like one person's session: load, run the default
// scenarios, compare two of them, draw a map with the mouse and run it, import a map, import a
// corrupt file, reload, read the help, open a damaged and a good share link
// (in a second browser, the link's recipient). Screenshots and measurements go to
// target/e2e/<backend>-*.

import assert from 'node:assert/strict';
import { readFileSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { after, before, describe, test } from 'node:test';
import { brotliCompressSync, constants as zlib, gzipSync } from 'node:zlib';

import {
  appUrl,
  canvasBackend,
  config,
  frames,
  launch,
  scenario,
  screenshot,
  state,
  waitForApp,
  waitForState,
  writeJson,
} from './lib.mjs';
import {
  LINK_RGB,
  MENU,
  FILE,
  calibrate,
  chooseAlgorithm,
  clearMap,
  clickWorld,
  drag,
  findColour,
  key,
  neutral,
  pressStart,
} from './layout.mjs';
import { decodePng, distinctColours } from './png.mjs';
import { observeRun, summarise } from './measure.mjs';

/** The map of a scenario file as a picture (a base64 PNG, or text rows with `#` = obstacle). */
function mapPicture(sc) {
  const { width, height, png_base64: png, rows } = sc.map;
  if (png) return decodePng(Buffer.from(png, 'base64'));
  assert.ok(rows, 'the scenario carries its map');
  const rgba = Buffer.alloc(width * height * 4, 255);
  rows.forEach((row, r) => [...row].forEach((c, x) => c === '#' && rgba.fill(0, (r * width + x) * 4, (r * width + x) * 4 + 3)));
  return { width, height, rgba };
}

/** Whether the world cell containing (x, y) is an obstacle. */
function occupied(img, [x, y]) {
  const col = Math.floor(x);
  const row = img.height - 1 - Math.floor(y);
  return img.rgba[(row * img.width + col) * 4] < 128;
}

function obstacleCount(img) {
  let n = 0;
  for (let o = 0; o < img.rgba.length; o += 4) if (img.rgba[o] < 128) n++;
  return n;
}

/**
 * On the full suite a run must reach the goal; on the smoke suite (WebGPU,
 * whose SwiftShader frames are too slow to wait for whole runs) the page
 * must load and draw, and each default run must advance and animate for a
 * few seconds, then it is stopped. The tests of the app's own logic
 * (drawing, import, reload, help) do not depend on the backend and run on
 * the full suite only.
 */
const full = config.suite === 'full';
const fullOnly = full ? {} : { skip: 'smoke suite: backend-independent, run on the full suite' };

async function runAndWatch(page, shot) {
  const run = await observeRun(page, full ? config.runTimeoutMs : 8_000);
  if (!full) await page.evaluate(() => window.bugsim.stop());
  await screenshot(page, shot);
  if (full && run.timedOut) {
    const { steps, steps_per_second: rate } = summarise(run);
    assert.fail(`the run did not end within ${config.runTimeoutMs / 1000} s (step ${steps}, ${rate} steps/s)`);
  }
  if (!full) {
    const s = await state(page);
    assert.ok(s.steps > 0, `the run advanced: ${JSON.stringify(s)}`);
    // Animated = the view was painted at two or more different step counts on
    // the way. A fast run may reach the goal within a handful of frames, so the
    // frame count alone says nothing; a run still going must show three.
    const painted = new Set(run.steps.filter((n) => n > 0)).size;
    const least = s.outcome === null ? 3 : 2;
    assert.ok(painted >= least, `the view animated: painted at ${painted} step counts (${run.steps.join(', ')}), want ${least}`);
  }
  return run;
}

describe(`bugsim in headless Chromium (${config.backend}, ${config.suite} suite)`, () => {
  let session;
  let page;
  // A second browser, on a fresh profile: the one a shared link is sent to.
  let recipient;
  let defaultScenario;
  const measurements = { backend: config.backend, runs: {} };

  before(async () => {
    session = await launch();
    page = session.page;
  });

  after(async () => {
    writeJson(`${config.backend}-measurements.json`, measurements);
    await recipient?.close();
    await session?.close();
  });

  test('the page loads with no console errors and draws the window', async () => {
    const started = Date.now();
    await page.goto(appUrl());
    measurements.first_frame_ms = Math.round(await waitForApp(page));
    measurements.first_frame_wall_ms = Date.now() - started;
    await frames(page, 10);
    defaultScenario = await page.evaluate(() => window.bugsim.scenario());
    const png = await screenshot(page, '01-loaded');
    assert.equal(await canvasBackend(page), config.backend, 'the canvas runs on the backend under test');
    assert.ok(distinctColours(decodePng(png)) > 20, 'the canvas is not blank');
    const s = await state(page);
    assert.deepEqual(s.map, { width: 640, height: 400 });
    assert.deepEqual(s.pose, [120, 200, 0]);
    assert.equal(s.outcome, null);
    assert.equal(s.error, null);
    const shown = await page.evaluate(() => getComputedStyle(document.getElementById('bugsim-error')).display);
    assert.equal(shown, 'none', 'no start-up error is shown');
    assert.deepEqual(session.errors, [], 'console errors');
  });

  for (const algo of config.algos) {
    const what = full ? "reaches the goal with exactly bugsim run's steps and path length" : 'runs and animates';
    test(`the default scenario of ${algo} ${what}`, async () => {
      const reference = JSON.parse(readFileSync(join(config.out, `cli-${algo}.json`), 'utf8'));
      if (full) assert.equal(reference.outcome, 'goal', `bugsim run ends the default ${algo} run with ${reference.outcome}, not goal`);
      await chooseAlgorithm(page, algo);
      await key(page, 'r');
      assert.equal((await state(page)).steps, 0);
      await pressStart(page);
      const run = await runAndWatch(page, `02-default-${algo}`);
      const s = await state(page);
      measurements.runs[algo] = summarise(run);
      // On the smoke suite a run that ended on its own must agree with bugsim run too.
      if (!full && s.outcome === null) return;
      assert.equal(s.outcome, reference.outcome, 'outcome in the browser = bugsim run');
      assert.equal(s.steps, reference.steps, 'steps in the browser = bugsim run');
      assert.equal(s.path_length, reference.path_length, 'path length in the browser = bugsim run');
    });
  }

  test("Run → Compare of the patent's two algorithms: both reach the goal, each row equal to bugsim run's", fullOnly, async () => {
    const algos = ['polyline-bug', 'arc-bug'].filter((a) => config.algos.includes(a));
    if (algos.length < 2) return;
    const started = Date.now();
    await page.evaluate((runs) => window.bugsim.compare(runs), algos);
    const s = await waitForState(page, (st) => st.compare?.state === 'finished', 'the comparison to finish', config.runTimeoutMs);
    measurements.compare_ms = Date.now() - started;
    await frames(page, 3);
    await screenshot(page, '03-compare');
    assert.deepEqual(s.compare.rows.map((r) => r.algorithm), algos);
    for (const row of s.compare.rows) {
      const reference = JSON.parse(readFileSync(join(config.out, `cli-${row.algorithm}.json`), 'utf8'));
      assert.equal(row.outcome, reference.outcome, `${row.algorithm}: outcome = bugsim run`);
      assert.equal(row.steps, reference.steps, `${row.algorithm}: steps = bugsim run`);
      assert.equal(row.path_length, reference.path_length, `${row.algorithm}: path length = bugsim run`);
      assert.equal(row.hits, reference.hits.length, `${row.algorithm}: hit points = bugsim run`);
      assert.ok(row.ratio >= 1, `${row.algorithm}: path / shortest ${row.ratio} is at least 1`);
    }
    await page.evaluate(() => window.bugsim.closeCompare());
    assert.equal((await state(page)).compare, null, 'Close ends the comparison');
  });

  test('draw an obstacle and place start and goal with the mouse; each algorithm runs to the goal', fullOnly, async () => {
    await clearMap(page);
    let sc = await scenario(page);
    assert.equal(obstacleCount(mapPicture(sc)), 0, 'Clear map leaves no obstacle');
    const view = await calibrate(page);

    await key(page, 'g'); // rectangle
    await drag(page, view, [260, 150], [300, 250]);
    await key(page, 'b'); // brush
    await drag(page, view, [480, 330], [600, 330]);
    sc = await scenario(page);
    const img = mapPicture(sc);
    assert.ok(occupied(img, [280, 200]), 'the rectangle is an obstacle');
    assert.ok(occupied(img, [540, 330]), 'the brush stroke is an obstacle');
    assert.ok(!occupied(img, [200, 200]) && !occupied(img, [280, 100]), 'around them is free');
    const cells = obstacleCount(img);
    assert.ok(cells > 4000 && cells < 7000, `${cells} obstacle cells for a 40 × 100 rectangle and a stroke`);

    await key(page, 's');
    await drag(page, view, [120, 200], [170, 200], 6);
    await key(page, 't');
    await clickWorld(page, view, [440, 200]);
    sc = await scenario(page);
    assert.ok(Math.hypot(sc.start.x - 120, sc.start.y - 200) < 1, `start at ${JSON.stringify(sc.start)}`);
    assert.ok(Math.abs(sc.start.theta_deg) < 2, `heading ${sc.start.theta_deg}° from a drag to the right`);
    assert.ok(Math.hypot(sc.goal[0] - 440, sc.goal[1] - 200) < 1, `goal at ${JSON.stringify(sc.goal)}`);

    for (const algo of config.algos) {
      await chooseAlgorithm(page, algo);
      await key(page, 'r');
      await pressStart(page);
      await runAndWatch(page, `03-drawn-${algo}`);
      const s = await state(page);
      if (full) assert.equal(s.outcome, 'goal', `${algo} on the drawn map ended with ${s.outcome} after ${s.steps} steps`);
    }
  });

  test('import a PNG map through File → Open map…', fullOnly, async () => {
    // A slow frame can swallow the click that opens the menu: try again.
    let chooser = null;
    for (let attempt = 0; attempt < 3 && !chooser; attempt++) {
      await neutral(page);
      await page.mouse.click(...MENU.file);
      await frames(page, 3);
      const opened = page.waitForEvent('filechooser', { timeout: 8_000 }).catch(() => null);
      await page.mouse.click(...FILE.openMap);
      chooser = await opened;
    }
    assert.ok(chooser, 'File → Open map… opens a file picker');
    await chooser.setFiles(join(config.maps, 'single_box.png'));
    const s = await waitForState(page, (st) => st.map.width === 400, 'the imported 400 × 240 map', 15_000);
    assert.deepEqual(s.map, { width: 400, height: 240 });
    assert.equal(s.error, null);
    const img = mapPicture(await scenario(page));
    assert.ok(occupied(img, [200, 120]) && !occupied(img, [100, 120]), 'the box of single_box.png is there');
    await neutral(page);
    await screenshot(page, '04-imported');
  });

  test('a corrupt file dropped on the window shows an error and leaves the map unchanged', fullOnly, async () => {
    const before = await scenario(page);
    const bytes = Buffer.from('this is not a PNG picture\n').toString('base64');
    const transfer = await page.evaluateHandle((b64) => {
      const dt = new DataTransfer();
      const data = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
      dt.items.add(new File([data], 'corrupt.png', { type: 'image/png' }));
      return dt;
    }, bytes);
    for (const type of ['dragenter', 'dragover', 'drop']) {
      await page.dispatchEvent('#the_canvas_id', type, { dataTransfer: transfer });
    }
    const s = await waitForState(page, (st) => st.error !== null, 'an error message', 15_000);
    assert.match(s.error, /corrupt\.png/, 'the message names the file');
    await frames(page, 5);
    await screenshot(page, '05-corrupt');
    const afterwards = await scenario(page);
    assert.deepEqual(afterwards.map, before.map, 'the map is unchanged');
    assert.deepEqual(afterwards.params, before.params, 'the parameters are unchanged');
  });

  test('after a reload the map and the parameters are still there', fullOnly, async () => {
    const changed = await scenario(page);
    changed.params.sensor_range = 140;
    changed.params.goal_tolerance = 1;
    await page.evaluate((json) => window.bugsim.loadScenario(json), JSON.stringify(changed));
    const expected = await scenario(page);
    assert.equal(expected.params.sensor_range, 140);
    await neutral(page);
    await page.reload();
    await waitForApp(page);
    await frames(page, 5);
    const reloaded = await scenario(page);
    assert.deepEqual(reloaded.map, expected.map, 'the map survives the reload');
    assert.deepEqual(reloaded.params, expected.params, 'the parameters survive the reload');
    assert.deepEqual((await state(page)).map, { width: 400, height: 240 });
    await screenshot(page, '06-reloaded');
  });

  test('the help opens on F1 and a hyperlink leads to another page with its own #help/ address', fullOnly, async () => {
    await neutral(page);
    await key(page, 'F1');
    await frames(page, 5);
    assert.match(new URL(page.url()).hash, /^#help\//, 'F1 opens the help at a #help/ address');
    const contents = new URL(page.url()).hash;
    const img = decodePng(await screenshot(page, '07-help'));
    const link = findColour(img, LINK_RGB, [0, 80, 1100, 780]);
    assert.ok(link, 'the help page shows a hyperlink');
    await page.mouse.click(link[0], link[1] + 1);
    await frames(page, 5);
    const hash = new URL(page.url()).hash;
    assert.match(hash, /^#help\/[a-z0-9-]+/, `a help page address, got ${hash}`);
    assert.notEqual(hash, contents, 'the link led to another page');
    await screenshot(page, '08-help-linked');
  });

  test('a damaged #s= link shows a one-line error and keeps the default map', fullOnly, async () => {
    recipient = await launch();
    await recipient.page.goto(appUrl('#s=garbage'));
    await waitForApp(recipient.page);
    const s = await waitForState(recipient.page, (st) => st.error !== null, 'the damaged link\'s message', 15_000);
    assert.match(s.error, /^This link does not open: the link is damaged[^\n]*the scenario is unchanged\.$/);
    await frames(recipient.page, 5);
    await screenshot(recipient.page, '09-share-damaged');
    const kept = await recipient.page.evaluate(() => window.bugsim.scenario());
    assert.equal(kept, defaultScenario, 'the default scenario stays open');
  });

  test('the link of bugsim.shareLink() opens the same scenario in a new page', fullOnly, async () => {
    // Whatever the earlier tests left open, make it differ from the default.
    const shared = await scenario(page);
    shared.params.sensor_range = 130;
    shared.marks = [{ x: 300, y: 100, label: 'shared' }];
    await page.evaluate((json) => window.bugsim.loadScenario(json), JSON.stringify(shared));
    const link = await page.evaluate(() => window.bugsim.shareLink());
    const expected = await page.evaluate(() => window.bugsim.scenario());
    assert.notEqual(expected, defaultScenario);
    assert.match(link, /^http[^#]*#s=[A-Za-z0-9_-]+$/, 'an address and #s=<base64url>');
    measurements.share_link_chars = link.length;
    recipient ??= await launch();
    // Same profile as the damaged link's page: its stored document is the
    // default scenario, so only the link can bring the shared one.
    const opened = await recipient.context.newPage();
    await opened.goto(link);
    await waitForApp(opened);
    let got;
    for (const deadline = Date.now() + 15_000; Date.now() < deadline; await frames(opened, 5)) {
      got = await opened.evaluate(() => window.bugsim.scenario());
      if (got === expected) break;
    }
    assert.equal(got, expected, 'the scenario is the one shared');
    assert.equal((await state(opened)).error, null);
    assert.equal(new URL(opened.url()).hash, '', 'once opened, the fragment is removed (a reload keeps later edits)');
    await screenshot(opened, '10-share-opened');
    await opened.close();
  });

  test('measure the module size (raw, gzip -9, brotli 9)', () => {
    const wasm = readFileSync(config.wasm);
    measurements.wasm_bytes = statSync(config.wasm).size;
    measurements.wasm_gzip_bytes = gzipSync(wasm, { level: 9 }).length;
    // Quality 9, not 11: 11 squeezes another tenth but takes 40 s here.
    const quality = { [zlib.BROTLI_PARAM_QUALITY]: 9, [zlib.BROTLI_PARAM_SIZE_HINT]: wasm.length };
    measurements.wasm_brotli9_bytes = brotliCompressSync(wasm, { params: quality }).length;
    assert.ok(measurements.wasm_gzip_bytes < measurements.wasm_bytes);
    assert.ok(measurements.wasm_brotli9_bytes < measurements.wasm_gzip_bytes);
  });
});
