// The lecture given live, start to end, as an instructor gives it: presentation mode at a projector's
// sizes, every step reached by a clicker's PageDown; at each step the picture, the caption and the step's
// panel are in the window and the split view's labels sit over their own halves; then the picture is
// orbited and zoomed, and the caption is still the step's. In the working layout a slider is dragged with
// the mouse at every step and PageDown still moves the tour on.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { openPage, startSession } from './harness.js';
import { PRESETS } from '../../src/scene/presets.js';
import { STEPS } from '../../src/scene/tour.js';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

/** What a projector shows of the step's panel in presentation mode: the element that carries its point. */
const PANEL_IN_PRESENTATION = { matrices: '#matrices-panel', stack: '#stack-panel', inspector: '#pixel-equation' };

/** Waits until the tour shows step `n` (1-based), its frame drawn at the canvas' size and its panels filled. */
async function atStep(page, n) {
  try {
    await page.waitForFunction((k) => document.getElementById('step-counter')?.textContent.startsWith(`Step ${k} of`), {}, n);
  } catch (error) {
    const shown = await page.$eval('#step-counter', (el) => el.textContent).catch(() => 'no step counter');
    throw new Error(`the tour did not reach step ${n}: it shows "${shown}"`, { cause: error });
  }
  await page.waitForFunction(() => {
    const c = /** @type {HTMLCanvasElement} */ (document.getElementById('view'));
    return c.width === Math.round(c.clientWidth * devicePixelRatio) && c.height === Math.round(c.clientHeight * devicePixelRatio);
  });
  await page.evaluate(() => window.demo.settled());
}

/**
 * The boxes the rehearsal checks, as the page lays them out now.
 * @returns {Promise<{window: number[], canvas: DOMRect, caption: DOMRect, captionText: string, changes: string,
 *   panel: DOMRect|null, panelVisible: boolean, split: null|{group: DOMRect, left: DOMRect, right: DOMRect, divider: number}}>}
 */
function boxes(page, panelSelector) {
  return page.evaluate((selector) => {
    const rect = (el) => el.getBoundingClientRect().toJSON();
    const group = document.querySelector('.split-labels');
    const splitShown = group && !group.hidden && getComputedStyle(group).display !== 'none';
    let split = null;
    if (splitShown) {
      const g = group.getBoundingClientRect();
      const line = getComputedStyle(group, '::before');
      split = {
        group: g.toJSON(),
        left: rect(document.getElementById('split-left')),
        right: rect(document.getElementById('split-right')),
        divider: g.left + parseFloat(line.left) + parseFloat(line.borderLeftWidth) / 2,
      };
    }
    const panel = selector ? document.querySelector(selector) : null;
    // The visible box of the column an element scrolls in (the page's window if none).
    const columnOf = (el) => {
      let scroller = el.parentElement;
      while (scroller && !/(auto|scroll)/.test(getComputedStyle(scroller).overflowY)) scroller = scroller.parentElement;
      return (scroller ? scroller.getBoundingClientRect() : new DOMRect(0, 0, innerWidth, innerHeight)).toJSON();
    };
    return {
      window: [innerWidth, innerHeight],
      column: columnOf(document.getElementById('tour')),
      panelColumn: panel ? columnOf(panel) : null,
      head: ['step-counter', 'step-title', 'caption'].map((id) => [id, rect(document.getElementById(id))]),
      canvas: rect(document.getElementById('view')),
      caption: rect(document.getElementById('caption')),
      captionText: document.getElementById('caption').textContent,
      changes: document.getElementById('step-changes')?.hidden === false ? document.getElementById('step-changes').textContent : '',
      panel: panel ? rect(panel) : null,
      panelVisible: panel ? panel.checkVisibility() : false,
      split,
      scrolled: [scrollX, scrollY],
    };
  }, panelSelector);
}

const inside = (box, [width, height], slack = 1) =>
  box.width > 0 && box.height > 0 && box.left >= -slack && box.top >= -slack && box.right <= width + slack && box.bottom <= height + slack;
/** The step's counter, title and caption: in the window and not scrolled out of their column. */
function assertHeadInView(shown, where) {
  for (const [id, box] of shown.head) {
    assert.ok(inside(box, shown.window), `${where}: #${id} ${show(box)} is in the window`);
    assert.ok(box.top >= shown.column.top - 1 && box.bottom <= shown.column.bottom + 1, `${where}: #${id} ${show(box)} is in sight in its column ${show(shown.column)}`);
  }
}
const show = (box) => `${Math.round(box.left)},${Math.round(box.top)} ${Math.round(box.width)}×${Math.round(box.height)}`;

/** Orbits the picture by a mouse drag of 80 px from left of its centre, then zooms it by one wheel turn. */
async function orbitAndZoom(page, canvas) {
  const [x, y] = [canvas.left + canvas.width * 0.3, canvas.top + canvas.height * 0.7];
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let i = 1; i <= 4; i++) await page.mouse.move(x + 20 * i, y - 5 * i);
  await page.mouse.up();
  await page.mouse.wheel({ deltaY: 120 });
  await page.waitForFunction(() => document.getElementById('step-counter').textContent.includes('(changed)'));
  await page.evaluate(() => window.demo.settled());
}

/** A step's own work takes a clicker's presses before the tour moves on: the derivation's stages, four. */
const MAX_PRESSES = 8;

/**
 * Presses `key` until the tour shows step `n` (1-based), as an instructor clicks through a step's builds;
 * each press is drawn before the next. Fails if the step is not reached within MAX_PRESSES.
 * @param {import('puppeteer').Page} page
 * @param {'PageDown'|'PageUp'} key
 * @param {number} n
 * @returns {Promise<number>} the presses it took
 */
async function pressUntilStep(page, key, n) {
  for (let presses = 1; presses <= MAX_PRESSES; presses++) {
    await page.keyboard.press(key);
    await page.evaluate(() => window.demo.settled());
    const shown = await page.$eval('#step-counter', (el) => el.textContent);
    if (shown.startsWith(`Step ${n} of`)) return presses;
  }
  const shown = await page.$eval('#step-counter', (el) => el.textContent);
  throw new Error(`${MAX_PRESSES} presses of ${key} did not reach step ${n}: the tour shows "${shown}"`);
}

/**
 * Opens the page at a window size and gives the lecture: step 1, then PageDown to each next step (as many
 * presses as the step's own work takes), with
 * `atEach` run once the step is shown. No console or page errors on the way.
 * @param {[number, number]} size
 * @param {string} query '?present' or ''
 * @param {(page: import('puppeteer').Page, step: import('../../src/scene/tour.js').TourStep, where: string) => Promise<void>} atEach
 * @returns {Promise<import('puppeteer').Page>} the page, at the last step
 */
async function giveLecture([width, height], query, atEach) {
  const { page, errors } = await openPage(session.browser, `${session.url}${query}#step=1`, {
    before: (p) => p.setViewport({ width, height, deviceScaleFactor: 1 }),
  });
  for (let i = 0; i < STEPS.length; i++) {
    if (i > 0) {
      const presses = await pressUntilStep(page, 'PageDown', i + 1);
      // The step left: one press, or one per stage it built first, or, presenting, one more at a
      // prediction step (the instructor's reveal).
      const builds = { stages: 3, predict: query === '?present' ? 1 : 0 }[STEPS[i - 1].activity ?? ''] ?? 0;
      assert.equal(presses, builds + 1, `${width}×${height}${query}: presses to leave step ${i} (${STEPS[i - 1].preset})`);
    }
    await atStep(page, i + 1);
    await atEach(page, STEPS[i], `${width}×${height} step ${i + 1} (${STEPS[i].preset})`);
  }
  assert.deepEqual(errors, []);
  return page;
}

for (const [width, height] of [[1920, 1080], [1366, 768], [1024, 768]]) {
  test(`the whole lecture presented at ${width}×${height}: picture, caption and panel in view, labels on their halves, the caption kept after an orbit, PageDown on`, async () => {
    const page = await giveLecture([width, height], '?present', async (page, step, where) => {
      const shown = await boxes(page, step.panel ? PANEL_IN_PRESENTATION[step.panel] : null);
      assert.ok(inside(shown.canvas, shown.window), `${where}: the picture ${show(shown.canvas)} is in the window`);
      assertHeadInView(shown, where);
      assert.equal(shown.captionText, PRESETS[step.preset].caption, `${where}: the step's caption`);
      assert.deepEqual(shown.scrolled, [0, 0], `${where}: the page does not scroll`);
      if (step.panel) {
        assert.ok(shown.panelVisible && inside(shown.panel, shown.window), `${where}: the ${step.panel} panel ${shown.panel && show(shown.panel)} is shown in the window`);
      }
      if (shown.split) {
        const { group, left, right, divider } = shown.split;
        const middle = shown.canvas.left + shown.canvas.width / 2;
        for (const side of ['left', 'top', 'right', 'bottom']) {
          assert.ok(Math.abs(group[side] - shown.canvas[side]) <= 1, `${where}: the labels' box is the picture's (${side})`);
        }
        assert.ok(Math.abs(divider - middle) <= 1, `${where}: the divider at ${divider} is over the picture's middle ${middle}`);
        assert.ok(left.left >= shown.canvas.left - 1 && left.right <= middle + 1 && left.top >= shown.canvas.top - 1, `${where}: the left label ${show(left)} is over the left half`);
        assert.ok(right.left >= middle - 1 && right.right <= shown.canvas.right + 1 && right.top >= shown.canvas.top - 1, `${where}: the right label ${show(right)} is over the right half`);
      }
      await orbitAndZoom(page, shown.canvas);
      const orbited = await boxes(page, null);
      assert.equal(orbited.captionText, PRESETS[step.preset].caption, `${where}: the caption stays after an orbit and a zoom`);
      assert.match(orbited.changes, /camera/, `${where}: the step says what changed`);
      assertHeadInView(orbited, `${where}, orbited`);
    });
    await page.close();
  });
}

for (const [width, height] of [[1280, 800], [1920, 1080]]) {
  test(`the lecture in the working layout at ${width}×${height}: a slider dragged with the mouse at every step, then PageDown moves the tour on`, async () => {
    const page = await giveLecture([width, height], '', async (page, step, where) => {
      const entered = await boxes(page, step.panel ? `#${step.panel}-panel` : null);
      assertHeadInView(entered, where);
      if (step.panel) {
        const { panel, panelColumn: column } = entered;
        assert.ok(entered.panelVisible && panel.top >= column.top - 1 && panel.top < column.bottom - 40, `${where}: the ${step.panel} panel's top ${show(panel)} is in sight in its column ${show(column)}`);
      }
      // The first slider in the controls that is on screen (the controls' column scrolls to it).
      const slider = await page.evaluateHandle(() => Array.from(document.querySelectorAll('#controls input[type=range]'))
        .find((el) => el.checkVisibility() && !el.disabled));
      const element = /** @type {import('puppeteer').ElementHandle<HTMLInputElement>} */ (slider.asElement());
      assert.ok(element, `${where}: a slider to drag`);
      await element.scrollIntoView();
      const box = await element.boundingBox();
      const before = await element.evaluate((el) => el.value);
      await page.mouse.move(box.x + box.width * 0.2, box.y + box.height / 2);
      await page.mouse.down();
      await page.mouse.move(box.x + box.width * 0.5, box.y + box.height / 2, { steps: 3 });
      await page.mouse.up();
      await page.waitForFunction((el, v) => el.value !== v, {}, element, before);
      await page.evaluate(() => window.demo.settled());
      const dragged = await boxes(page, null);
      assert.equal(dragged.captionText, PRESETS[step.preset].caption, `${where}: the caption stays after a slider drag`);
      assert.notEqual(dragged.changes, '', `${where}: the step says what changed`);
      assertHeadInView(dragged, `${where}, a slider dragged`);
      assert.equal(await element.evaluate((el) => el === document.activeElement), true, `${where}: the dragged slider has the focus`);
    });
    // PageUp goes back although the last step's dragged slider has the focus.
    await pressUntilStep(page, 'PageUp', STEPS.length - 1);
    await atStep(page, STEPS.length - 1);
    await page.close();
  });
}
