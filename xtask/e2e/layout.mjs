// Where the GUI's widgets are, and the mouse helpers that use them.
//
// egui paints on a canvas, so its menus and buttons are not DOM elements:
// the tests click at coordinates. The fixed ones below were read off the
// screenshots at the 1280 × 800 viewport (lib.mjs VIEWPORT) with egui's
// default font; every action is then checked through `bugsim.state()` or
// `bugsim.scenario()`, so a changed layout fails a test instead of passing
// silently. Positions on the map are never fixed: `calibrate` finds the
// world → screen mapping with the Place-start tool itself.

import { frames, state } from './lib.mjs';

/** The menu bar's titles. */
export const MENU = { file: [19, 12], run: [53, 12], view: [90, 12], help: [131, 12] };
/** Rows of an open menu are this far apart. */
export const ROW = 23;
/** File menu entries. */
export const FILE = { newMap: [50, 39], openMap: [50, 62] };
/** Run menu entries and where their sub-menus open. */
export const RUN = {
  algorithm: [78, 39],
  algorithmSub: { x: 350, firstY: 39 },
  mapDrawing: [86, 131],
  clearMap: [338, 232],
  start: [63, 186],
};
/** A spot on the status bar: clicking it focuses the canvas and closes menus. */
export const NEUTRAL = [600, 790];
/** The colour egui paints hyperlinks in (the help's links). */
export const LINK_RGB = [86, 187, 252];

async function click(page, [x, y]) {
  await page.mouse.click(x, y);
  await frames(page, 3);
}

async function hover(page, [x, y]) {
  await page.mouse.move(x, y, { steps: 4 });
  await frames(page, 4);
}

/** Closes menus and gives the canvas the keyboard. */
export async function neutral(page) {
  await page.keyboard.press('Escape');
  await click(page, NEUTRAL);
}

/** Presses a tool's key (B brush, G rectangle, S start, T goal, …) on the canvas. */
export async function key(page, k) {
  await page.keyboard.press(k);
  await frames(page, 2);
}

/**
 * Chooses `name` in Run → Algorithm with the mouse. The entry's row is where
 * `state().algorithms` (the menu's order) puts it, at `RUN.algorithmSub`'s
 * first row plus `ROW` a row; the choice is checked through `state()`.
 * A click that picks another entry tells how far off the row was, and the
 * next try is moved by that many rows, so a long list (ten entries and
 * more) whose rows are not exactly `ROW` apart is still hit. A click that
 * picks nothing (a slow frame can swallow it) is retried where it was.
 */
export async function chooseAlgorithm(page, name) {
  const { algorithms } = await state(page);
  const row = algorithms.indexOf(name);
  if (row < 0) throw new Error(`Run → Algorithm has no entry ${name}`);
  let y = RUN.algorithmSub.firstY + row * ROW;
  const tried = [];
  for (let attempt = 0; attempt < 4; attempt++) {
    const before = (await state(page)).algorithm;
    await neutral(page);
    await click(page, MENU.run);
    await hover(page, RUN.algorithm);
    await hover(page, [RUN.algorithmSub.x, RUN.algorithmSub.firstY]);
    await click(page, [RUN.algorithmSub.x, y]);
    const got = (await state(page)).algorithm;
    tried.push(`y ${Math.round(y)} → ${got}`);
    if (got === name) {
      await neutral(page);
      return;
    }
    // Clicking the entry already selected changes nothing either; twice
    // unchanged at the same place is taken as that.
    const unchanged = got === before && !(attempt > 0 && tried[attempt - 1] === tried[attempt]);
    if (!unchanged) y += (row - algorithms.indexOf(got)) * ROW;
  }
  throw new Error(`Run → Algorithm → ${name} (row ${row}) did not select it: ${tried.join('; ')}`);
}

/** Run → Map drawing → Clear map. */
export async function clearMap(page) {
  await neutral(page);
  await click(page, MENU.run);
  await hover(page, RUN.mapDrawing);
  await hover(page, [RUN.clearMap[0], RUN.mapDrawing[1]]);
  await click(page, RUN.clearMap);
  await neutral(page);
}

/**
 * Run → Start. (The tool bar's Start button moves: the bar wraps, and its
 * slider depends on the tool, so the menu is the stable place to click.)
 * A slow frame can swallow a click: if the run did not start, try again.
 */
export async function pressStart(page) {
  for (let attempt = 0; attempt < 3; attempt++) {
    await neutral(page);
    await click(page, MENU.run);
    await click(page, RUN.start);
    const s = await state(page);
    if (s.running || s.steps > 0) return;
  }
  throw new Error('Run → Start run did not start the run in three tries');
}

/**
 * The world → screen mapping of the display, found by placing the start
 * with the mouse at two screen points and reading the pose the app reports
 * (the view is unrotated: `F` fits it first). The start is left at the
 * second point; callers place it again.
 */
export async function calibrate(page) {
  await neutral(page);
  await key(page, 'f');
  await key(page, 's');
  const a = [300, 300];
  const b = [800, 600];
  await click(page, a);
  const pa = (await state(page)).pose;
  await click(page, b);
  const pb = (await state(page)).pose;
  const sx = (b[0] - a[0]) / (pb[0] - pa[0]);
  const sy = (b[1] - a[1]) / (pb[1] - pa[1]);
  if (!(sx > 0 && sy < 0 && Math.abs(sx + sy) < 0.05 * sx)) {
    throw new Error(`the start did not follow the mouse: (${a}) → ${pa}, (${b}) → ${pb}`);
  }
  return {
    toScreen: ([x, y]) => [a[0] + (x - pa[0]) * sx, a[1] + (y - pa[1]) * sy],
    scale: sx,
  };
}

/** Drags the left button from world point `from` to `to` in `steps` moves. */
export async function drag(page, view, from, to, steps = 12) {
  const [x0, y0] = view.toScreen(from);
  const [x1, y1] = view.toScreen(to);
  await page.mouse.move(x0, y0);
  await frames(page, 2);
  await page.mouse.down();
  await frames(page, 2);
  for (let i = 1; i <= steps; i++) {
    await page.mouse.move(x0 + ((x1 - x0) * i) / steps, y0 + ((y1 - y0) * i) / steps);
    await frames(page, 1);
  }
  await page.mouse.up();
  await frames(page, 3);
}

/** Clicks at world point `p`. */
export async function clickWorld(page, view, p) {
  await click(page, view.toScreen(p));
}

/** The first pixel in reading order whose colour is within `tol` of `rgb`, inside `box` [x0, y0, x1, y1]. */
export function findColour(img, rgb, box, tol = 12) {
  const [x0, y0, x1, y1] = box;
  for (let y = y0; y < Math.min(y1, img.height); y++) {
    for (let x = x0; x < Math.min(x1, img.width); x++) {
      const o = (y * img.width + x) * 4;
      const near = [0, 1, 2].every((c) => Math.abs(img.rgba[o + c] - rgb[c]) <= tol);
      if (near) return [x, y];
    }
  }
  return null;
}
