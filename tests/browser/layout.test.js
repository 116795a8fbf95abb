// The room the page is used in, measured by bounding boxes: what stays in view at the window sizes
// people use, the guided tour by button and by key, and presentation mode's type size. Every wait is
// for a state (the canvas' drawing buffer at its laid-out size and a frame drawn at it, the panels
// settled), never for time.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { openPage, startSession } from './harness.js';
import { STEPS } from '../../src/scene/tour.js';
import { PRESETS } from '../../src/scene/presets.js';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

/** Opens the page at a window size and waits until the picture is drawn at the canvas' laid-out size. */
async function openAt(width, height, target = '', { deviceScaleFactor = 1 } = {}) {
  const before = (p) => p.setViewport({ width, height, deviceScaleFactor });
  const { page, errors } = await openPage(session.browser, session.url + target, { before });
  await drawnAtSize(page);
  return { page, errors };
}

/** Waits for the drawing buffer to follow the canvas' box and a frame drawn at it, then the panels. */
async function drawnAtSize(page) {
  await page.waitForFunction(() => {
    const canvas = document.getElementById('view');
    const laidOut = Math.max(1, Math.round(canvas.clientWidth * devicePixelRatio));
    const { viewport } = window.demo.scene();
    return canvas.width === laidOut && viewport[0] === canvas.width && viewport[1] === canvas.height;
  });
  await page.evaluate(() => window.demo.settled());
}

/** The client rectangles of the selectors, and the page's scroll width. */
const measure = (page, selectors) => page.evaluate((list) => ({
  scrollWidth: document.documentElement.scrollWidth,
  boxes: Object.fromEntries(list.map((s) => {
    const r = document.querySelector(s)?.getBoundingClientRect();
    return [s, r ? [r.left, r.top, r.right, r.bottom].map(Math.round) : null];
  })),
}), selectors);

const inView = ([left, top, right, bottom], width, height) => left >= 0 && top >= 0 && right <= width && bottom <= height && bottom > top;

/** Clicks the canvas on the torus of the two-lights preset (left of its hole) and waits for the inspector. */
async function clickObject(page) {
  const view = await (await page.$('#view')).boundingBox();
  await page.mouse.click(view.x + view.width * 0.35, view.y + view.height * 0.4);
  await page.waitForFunction(() => window.demo.inspected()?.hit);
  await page.evaluate(() => window.demo.settled());
}

const WIDE = [[1280, 800], [1366, 768], [1440, 900], [1920, 1080], [1024, 768]];
const EXPLAINS = ['#view', '#caption', '#equation', '#inspector .inspector-colour'];

for (const [width, height] of WIDE) {
  test(`${width}×${height}: the picture, the caption, the equation and the inspector's result show together, the page never widens`, async () => {
    const { page, errors } = await openAt(width, height, '#preset=two-lights');
    try {
      assert.ok((await measure(page, [])).scrollWidth <= width, 'no horizontal scroll before a click');
      await clickObject(page);
      const { scrollWidth, boxes } = await measure(page, EXPLAINS);
      assert.ok(scrollWidth <= width, `after a click the page is ${scrollWidth}px wide`);
      for (const [selector, box] of Object.entries(boxes)) {
        assert.ok(box && inView(box, width, height), `${selector} at ${box} is not all inside ${width}×${height}`);
      }
      const [, , w] = boxes['#view'];
      assert.ok(w - boxes['#view'][0] >= Math.min(400, width * 0.33), `the canvas is ${w - boxes['#view'][0]}px wide`);
      // The controls scroll in their own column: at their bottom, the picture has not moved.
      await page.evaluate(() => { const c = document.getElementById('controls'); c.scrollTop = c.scrollHeight; });
      const after = await measure(page, ['#view', '#controls .section:last-of-type']);
      assert.deepEqual(after.boxes['#view'], boxes['#view'], 'the picture stays put while the controls scroll');
      assert.ok(after.boxes['#controls .section:last-of-type'][3] <= height, 'the last controls are reachable');
      // Every panel open (the matrices, the stack listing, every light): nothing widens the page or a column.
      await page.evaluate(() => { document.querySelectorAll('details').forEach((d) => { d.open = true; }); });
      await page.evaluate(() => window.demo.settled());
      const widths = await page.evaluate(() => [document.documentElement.scrollWidth,
        ...['.notes', '.controls', '.stage'].map((s) => { const el = document.querySelector(s); return el.scrollWidth - el.clientWidth; })]);
      assert.deepEqual(widths, [Math.min(widths[0], width), 0, 0, 0], `page width, and each column's overflow: ${widths}`);
      // Nor does anything make the page taller than the window (the columns scroll, not the page): a
      // screen reader's hidden text placed by the page, not its column, once did.
      const pageHeight = await page.evaluate(() => document.documentElement.scrollHeight);
      assert.ok(pageHeight <= height, `the page is ${pageHeight}px high in a ${height}px window`);
      assert.deepEqual(errors, []);
    } finally {
      await page.close();
    }
  });
}

for (const [width, height] of [[375, 667], [800, 1000]]) {
  test(`${width}×${height}: the picture sits at the top and stays while the page scrolls beneath it; nothing widens the page`, async () => {
    const { page } = await openAt(width, height, '#preset=two-lights');
    try {
      // The first screen: the picture, the step's caption and the equation's first line.
      const first = (await measure(page, ['#view', '#caption', '#equation .eq-total'])).boxes;
      for (const [selector, box] of Object.entries(first)) assert.ok(inView(box, width, height), `${selector} at ${box}`);
      await clickObject(page);
      await page.evaluate(() => { document.querySelectorAll('details').forEach((d) => { d.open = true; }); });
      await page.evaluate(() => window.demo.settled());
      const before = await measure(page, ['#view']);
      assert.ok(before.scrollWidth <= width, `the page is ${before.scrollWidth}px wide`);
      assert.ok(inView(before.boxes['#view'], width, height), `the canvas at ${before.boxes['#view']}`);
      await page.evaluate(() => window.scrollTo(0, document.documentElement.scrollHeight));
      await page.waitForFunction(() => window.scrollY > 0);
      const { boxes } = await measure(page, ['#view', '#controls .section:last-of-type']);
      assert.ok(inView(boxes['#view'], width, height), `scrolled to the bottom, the canvas is at ${boxes['#view']}`);
      assert.ok(boxes['#controls .section:last-of-type'][3] <= height, 'the last controls are reachable');
    } finally {
      await page.close();
    }
  });
}

test('the bare URL opens step 1 of the tour with its caption and the hint; the menu follows the tour', async () => {
  const { page } = await openAt(1280, 800);
  try {
    const shown = await page.evaluate(() => ({
      counter: document.getElementById('step-counter').textContent,
      title: document.getElementById('step-title').textContent,
      hint: document.getElementById('tour-hint').hidden ? null : document.getElementById('tour-hint').textContent,
      preset: document.getElementById('preset').value,
      menu: Array.from(document.querySelectorAll('#preset option:not([disabled])'), (o) => o.value),
      groups: document.querySelectorAll('#preset optgroup').length,
    }));
    assert.equal(shown.counter, `Step 1 of ${STEPS.length}`);
    assert.equal(shown.title, STEPS[0].title);
    assert.match(shown.hint, /Next/);
    assert.equal(shown.preset, STEPS[0].preset);
    assert.deepEqual(shown.menu, STEPS.map((s) => s.preset));
    assert.ok(shown.groups >= 4);
  } finally {
    await page.close();
  }
});

test('the tour: next and previous by button, by the arrow keys and by PageUp/PageDown; the step is in the URL and survives a reload', async () => {
  const { page } = await openAt(1280, 800);
  const step = () => page.evaluate(() => document.getElementById('step-counter').textContent.match(/^Step (\d+)/)[1]).then(Number);
  const go = async (action) => {
    const from = await step();
    await action();
    await page.waitForFunction((n) => !document.getElementById('step-counter').textContent.startsWith(`Step ${n} `), {}, from);
    await page.evaluate(() => window.demo.settled());
    return step();
  };
  try {
    assert.equal(await go(() => page.click('#tour-next')), 2);
    assert.equal(await go(() => page.click('#tour-next')), 3);
    assert.equal(await go(() => page.click('#tour-previous')), 2);
    await page.evaluate(() => document.activeElement?.blur());
    assert.equal(await go(() => page.keyboard.press('ArrowRight')), 3);
    assert.equal(await go(() => page.keyboard.press('PageDown')), 4);
    assert.equal(await go(() => page.keyboard.press('PageUp')), 3);
    assert.equal(await go(() => page.keyboard.press('ArrowLeft')), 2);
    // A slider keeps its own arrow keys.
    await page.focus('#shininess');
    const s = await page.evaluate(() => window.demo.get().material.shininess);
    await page.keyboard.press('ArrowRight');
    await page.evaluate(() => window.demo.settled());
    assert.equal(await step(), 2, 'an arrow on a slider moves the slider, not the tour');
    assert.notEqual(await page.evaluate(() => window.demo.get().material.shininess), s);
    // The step's preset is in the URL (the page writes it a few times a second; ask for it now).
    await page.click('#tour-next'); // step 3, unchanged
    await page.waitForFunction(() => document.getElementById('step-counter').textContent === 'Step 3 of 23');
    await page.evaluate(() => window.dispatchEvent(new Event('pagehide')));
    await page.waitForFunction((name) => location.hash === `#v=3&preset=${name}`, {}, STEPS[2].preset);
    await page.reload({ waitUntil: 'load' });
    await page.waitForFunction(() => window.demo).then(() => page.evaluate(() => window.demo.settled()));
    assert.equal(await step(), 3, 'a reload restores the step');
    // #step=n opens a step by number; the last step has no Next.
    await page.evaluate((n) => { location.hash = `#v=3&step=${n}`; }, STEPS.length);
    await page.waitForFunction((n) => document.getElementById('step-counter').textContent === `Step ${n} of ${n}`, {}, STEPS.length);
    assert.equal(await page.$eval('#tour-next', (b) => b.disabled), true);
  } finally {
    await page.close();
  }
});

test('a changed step says so and Reset brings the step back', async () => {
  const { page } = await openAt(1280, 800, '#preset=mirrored');
  try {
    await page.evaluate(() => window.demo.set({ material: { shininess: 8 } }));
    await page.waitForFunction(() => /\(changed\)/.test(document.getElementById('step-counter').textContent));
    assert.equal(await page.$eval('#caption', (el) => el.textContent), PRESETS.mirrored.caption, 'the caption stays');
    assert.equal(await page.$eval('#step-changes', (el) => el.textContent), 'Changed: shininess 64 → 8.');
    await page.click('#tour-reset');
    await page.waitForFunction(() => !/\(changed\)/.test(document.getElementById('step-counter').textContent));
    assert.equal((await page.evaluate(() => window.demo.get())).material.shininess, 64);
  } finally {
    await page.close();
  }
});

/** The smallest computed font size of the visible text in the selector's elements, sub- and superscripts aside. */
const smallestText = (page, selector) => page.$$eval(selector, (roots) => Math.min(...roots.flatMap((root) => [root, ...root.querySelectorAll('*')])
  .filter((el) => !el.closest('sub, sup') && el.getClientRects().length
    && Array.from(el.childNodes).some((n) => n.nodeType === 3 && n.textContent.trim()))
  .map((el) => parseFloat(getComputedStyle(el).fontSize))));

test('presentation mode: P enters it, the picture fills the height, the step, caption, equation and values read from the back; Esc leaves', async () => {
  const { page } = await openAt(1920, 1080, '#preset=non-uniform-scale');
  try {
    await page.evaluate(() => document.activeElement?.blur());
    await page.keyboard.press('p');
    await page.waitForFunction(() => document.documentElement.classList.contains('presenting'));
    await drawnAtSize(page);
    assert.match(await page.evaluate(() => location.search), /present/);
    const { boxes } = await measure(page, ['#view', '#caption', '#equation', '#step-values', '#controls']);
    const [left, top, right, bottom] = boxes['#view'];
    assert.ok(bottom - top >= 1000 && right - left >= 1000, `the picture is ${right - left}×${bottom - top}`);
    for (const s of ['#view', '#caption', '#equation', '#step-values']) assert.ok(inView(boxes[s], 1920, 1080), `${s} at ${boxes[s]}`);
    assert.equal(boxes['#controls'][3] - boxes['#controls'][1], 0, 'the controls are hidden');
    const words = await smallestText(page, '#step-title, #caption, #step-values');
    assert.ok(words >= 28, `the step's smallest text is ${words}px`);
    // The equation's base size (KaTeX sets its sub- and superscripts smaller, as print does).
    const formula = Math.min(...await page.$$eval('#equation .katex', (els) => els.map((el) => parseFloat(getComputedStyle(el).fontSize))));
    assert.ok(formula >= 28, `the equation's type is ${formula}px`);
    assert.match(await page.$eval('#step-values', (el) => el.textContent), /1\.5, 0\.6, 1/);
    // The steps with the longest equations (a warning on the normal; the error view) fit too.
    for (const preset of ['naive-normals', 'normal-error', 'object-space-normals', 'per-vertex']) {
      await page.evaluate((name) => { location.hash = `#preset=${name}`; }, preset);
      await page.waitForFunction((n) => document.getElementById('step-counter').textContent.startsWith(`Step ${n} `), {}, STEPS.findIndex((st) => st.preset === preset) + 1);
      await page.evaluate(() => window.demo.settled());
      const shown = (await measure(page, ['#equation', '#step-values', '#caption'])).boxes;
      for (const [s, box] of Object.entries(shown)) assert.ok(inView(box, 1920, 1080), `${preset}: ${s} at ${box}`);
    }
    await page.keyboard.press('Escape');
    await page.waitForFunction(() => !document.documentElement.classList.contains('presenting'));
    assert.doesNotMatch(await page.evaluate(() => location.search), /present/);
  } finally {
    await page.close();
  }
});

for (const [width, height] of [[375, 667], [768, 1024], [1080, 1920]]) {
  test(`presentation mode in a tall window (${width}×${height}): the picture on top, as wide as the window or 62% of its height, then the words`, async () => {
    const { page } = await openAt(width, height, '?present#preset=non-uniform-scale');
    try {
      const { boxes } = await measure(page, ['#view', '#caption']);
      const [left, top, right, bottom] = boxes['#view'];
      // The stage's room: the layout's width inside its padding, at most 62vh.
      const room = await page.evaluate(() => {
        const layout = document.querySelector('main.layout');
        const style = getComputedStyle(layout);
        return layout.clientWidth - parseFloat(style.paddingLeft) - parseFloat(style.paddingRight);
      });
      const side = Math.min(room, height * 0.62);
      assert.ok(side >= width * 0.6, `the stage has ${side}px`);
      assert.ok(right - left >= side - 2 && bottom - top >= side - 2, `the picture is ${right - left}×${bottom - top}, not about ${side}`);
      assert.ok(inView(boxes['#view'], width, height), `the picture at ${boxes['#view']}`);
      assert.ok(boxes['#caption'][1] >= bottom, 'the caption under the picture');
    } finally {
      await page.close();
    }
  });
}

test('?present opens in presentation mode; at 200% zoom nothing is cut off: the words scroll in their column', async () => {
  // Browser zoom at 200% on a 1920×1080 screen is a 960×540 window at a device pixel ratio of 2.
  const { page } = await openAt(960, 540, '?present#preset=rotate-scale-rotate', { deviceScaleFactor: 2 });
  try {
    assert.ok(await page.evaluate(() => document.documentElement.classList.contains('presenting')));
    const layout = await page.evaluate(() => {
      const notes = document.querySelector('.notes');
      return {
        scrollWidth: document.documentElement.scrollWidth,
        notes: [notes.scrollWidth, notes.clientWidth, notes.scrollHeight, notes.clientHeight, getComputedStyle(notes).overflowY],
        eq: Array.from(document.querySelectorAll('#equation .eq-line'), (l) => l.scrollWidth <= l.clientWidth + 1),
      };
    });
    assert.ok(layout.scrollWidth <= 960, `the page is ${layout.scrollWidth}px wide`);
    const [sw, cw, sh, ch, overflow] = layout.notes;
    assert.ok(sw <= cw, `the words are ${sw}px wide in a ${cw}px column`);
    assert.ok(sh <= ch || overflow === 'auto', 'what does not fit scrolls');
    assert.ok(layout.eq.every(Boolean), 'no equation line is cut');
    const { boxes } = await measure(page, ['#view', '#caption']);
    assert.ok(inView(boxes['#view'], 960, 540) && inView(boxes['#caption'], 960, 540));
  } finally {
    await page.close();
  }
});

/**
 * Where the overlays sit against the canvas: each split label's box, the divider's x, and after a click
 * at (fx, fy) of the canvas' box the marker's centre and the pixel the inspector took.
 */
async function overlays(page, [fx, fy]) {
  const box = await (await page.$('#view')).boundingBox();
  const at = [box.x + box.width * fx, box.y + box.height * fy];
  await page.mouse.click(...at);
  await page.waitForFunction(() => window.demo.inspected());
  await page.evaluate(() => window.demo.settled());
  // Where the click was within the canvas: the page may scroll after it (a phone brings the readout into
  // sight), and the canvas with it.
  return page.evaluate(([dx, dy]) => {
    const rect = (el) => { const r = el.getBoundingClientRect(); return { left: r.left, top: r.top, right: r.right, bottom: r.bottom }; };
    const canvas = document.getElementById('view');
    const group = document.querySelector('.split-labels');
    const divider = group && !group.hidden
      ? group.getBoundingClientRect().left + parseFloat(getComputedStyle(group, '::before').left) : null;
    const marker = rect(document.getElementById('marker'));
    // The fatal box, shown for a moment: it covers the picture and nothing else.
    const fatal = document.getElementById('fatal');
    fatal.hidden = false;
    const fatalBox = rect(fatal);
    fatal.hidden = true;
    const c = rect(canvas);
    const [cx, cy] = [c.left + dx, c.top + dy];
    return {
      canvas: c, buffer: [canvas.width, canvas.height], divider, fatal: fatalBox,
      labels: group && !group.hidden ? [rect(document.getElementById('split-left')), rect(document.getElementById('split-right'))] : null,
      marker: [(marker.left + marker.right) / 2, (marker.top + marker.bottom) / 2],
      pixel: window.demo.inspected().pixel,
      expected: [Math.floor(((cx - c.left) / (c.right - c.left)) * canvas.width),
        Math.floor(((cy - c.top) / (c.bottom - c.top)) * canvas.height)],
      click: [cx, cy],
    };
  }, [at[0] - box.x, at[1] - box.y]);
}

/** The overlays belong to the picture: labels in their halves, the divider at its centre, the marker on the click. */
function assertOnPicture(o, what, { split = true } = {}) {
  const { canvas: c } = o;
  const centre = (c.left + c.right) / 2;
  if (split) {
    assert.ok(o.labels, `${what}: the split labels show`);
    const [left, right] = o.labels;
    const inside = (r, from, to) => r.left >= from - 0.5 && r.right <= to + 0.5
      && r.top >= c.top - 0.5 && r.bottom <= c.bottom + 0.5;
    assert.ok(inside(left, c.left, centre), `${what}: the left label at ${JSON.stringify(left)} is not in the left half of ${JSON.stringify(c)}`);
    assert.ok(inside(right, centre, c.right), `${what}: the right label at ${JSON.stringify(right)} is not in the right half of ${JSON.stringify(c)}`);
    assert.ok(Math.abs(o.divider - centre) <= 1, `${what}: the divider at x = ${o.divider}, the picture's centre at ${centre}`);
  }
  // The marker's box is 15 px around the pixel's centre: within a pixel of the click (and of half a buffer pixel).
  const slack = 1 + (c.right - c.left) / o.buffer[0] / 2;
  assert.ok(Math.abs(o.marker[0] - o.click[0]) <= slack && Math.abs(o.marker[1] - o.click[1]) <= slack,
    `${what}: the marker at ${o.marker}, the click at ${o.click}`);
  assert.deepEqual(o.pixel, o.expected, `${what}: the inspector took the pixel under the click`);
  const f = o.fatal;
  assert.ok([f.left - c.left, f.top - c.top, f.right - c.right, f.bottom - c.bottom].every((d) => Math.abs(d) <= 1),
    `${what}: the fatal box at ${JSON.stringify(f)} over the picture at ${JSON.stringify(c)}`);
}

for (const [width, height] of [[1920, 1080], [1366, 768], [1024, 768], [768, 1024]]) {
  test(`presentation mode at ${width}×${height}: the split view's labels, divider and the inspector's marker sit on the picture`, async () => {
    const { page } = await openAt(width, height, '?present#preset=naive-normals');
    try {
      for (const preset of ['naive-normals', 'per-vertex']) {
        if (preset !== 'naive-normals') {
          await page.evaluate((name) => { location.hash = `#preset=${name}`; }, preset);
          await page.waitForFunction((name) => window.demo.scene()?.halves && location.hash.includes(name), {}, preset);
          await drawnAtSize(page);
        }
        for (const at of [[0.3, 0.5], [0.72, 0.35]]) assertOnPicture(await overlays(page, at), `${preset} at ${at}`);
      }
    } finally {
      await page.close();
    }
  });
}

for (const [what, width, height, target] of [
  ['embed mode', 800, 450, '?embed#preset=naive-normals'],
  ['a phone, scrolled', 375, 667, '#preset=naive-normals'],
  ['?size=300', 1280, 800, '?size=300#preset=naive-normals'],
  ['?size=300 presenting', 1280, 800, '?size=300&present#preset=naive-normals'],
  ['the normal layout', 1280, 800, '#preset=naive-normals'],
]) {
  test(`${what} (${width}×${height}): the split view's labels, divider and the inspector's marker sit on the picture`, async () => {
    const { page } = await openAt(width, height, target);
    try {
      if (what.includes('scrolled')) {
        await page.evaluate(() => window.scrollTo(0, 600));
        await page.waitForFunction(() => window.scrollY > 0);
      }
      for (const at of [[0.3, 0.5], [0.72, 0.35]]) assertOnPicture(await overlays(page, at), `${what} at ${at}`);
    } finally {
      await page.close();
    }
  });
}

test('375×667: a tap on the picture, with the page scrolled down, shows the readout right under the picture', async () => {
  const { page } = await openAt(375, 667, '#preset=two-lights');
  try {
    await page.evaluate(() => window.scrollTo(0, document.documentElement.scrollHeight));
    await page.waitForFunction(() => window.scrollY > 0);
    await clickObject(page);
    const { boxes } = await measure(page, ['#view', '#inspector .inspector-colour', '#inspector .inspector-result']);
    const picture = boxes['#view'];
    for (const s of ['#inspector .inspector-colour', '#inspector .inspector-result']) {
      assert.ok(inView(boxes[s], 375, 667) && boxes[s][1] >= picture[3], `${s} at ${boxes[s]}, the picture at ${picture}`);
    }
  } finally {
    await page.close();
  }
});

// The panel that carries a step's point: named by the step, shown beside the picture when presenting,
// opened and scrolled into view in its column otherwise.
const PANEL_SHOWN = { matrices: '#matrices-panel', stack: '#stack-panel', inspector: '#pixel-equation' };
const PANEL_STEPS = STEPS.map((s, i) => ({ ...s, number: i + 1 })).filter((s) => s.panel);

test('each step whose caption points at a panel names that panel', () => {
  const MENTIONS = [[/matrices panel/, 'matrices'], [/stack listing/, 'stack'], [/pixel inspector/, 'inspector']];
  for (const s of STEPS) {
    const named = MENTIONS.filter(([words]) => words.test(PRESETS[s.preset].caption)).map(([, panel]) => panel);
    assert.deepEqual(s.panel ? [s.panel] : [], named, `${s.preset}: panel ${s.panel}, its caption points at ${named}`);
  }
  assert.deepEqual([...new Set(PANEL_STEPS.map((s) => s.panel))].sort(), ['inspector', 'matrices', 'stack'], 'every panel is some step\'s');
});

/** Goes to a step by its preset and waits until the tour shows it and the panels are filled. */
async function goToStep(page, { preset, number }, how = 'hash') {
  if (how === 'next') await page.click('#tour-next');
  else await page.evaluate((name) => { location.hash = `#preset=${name}`; }, preset);
  await page.waitForFunction((n) => document.getElementById('step-counter').textContent.startsWith(`Step ${n} `), {}, number);
  await drawnAtSize(page);
}

for (const [width, height] of [[1920, 1080], [1366, 768], [1024, 768]]) {
  test(`presentation mode at ${width}×${height}: a step's panel shows beside the picture, inside the window`, async () => {
    const { page } = await openAt(width, height, '?present#preset=lecture');
    try {
      for (const s of PANEL_STEPS) {
        await goToStep(page, s);
        const shown = await page.evaluate((selector) => {
          const r = document.querySelector(selector).getBoundingClientRect();
          const view = document.getElementById('view').getBoundingClientRect();
          return { box: [r.left, r.top, r.right, r.bottom].map(Math.round), view: [view.left, view.right],
            page: [document.documentElement.scrollWidth, document.documentElement.scrollHeight, window.scrollY] };
        }, PANEL_SHOWN[s.panel]);
        assert.ok(inView(shown.box, width, height), `${s.preset}: ${PANEL_SHOWN[s.panel]} at ${shown.box}`);
        assert.ok(shown.box[2] <= shown.view[0] || shown.box[0] >= shown.view[1], `${s.preset}: beside the picture at ${shown.view}`);
        assert.deepEqual(shown.page, [width, height, 0], `${s.preset}: the page does not scroll`);
      }
    } finally {
      await page.close();
    }
  });
}

test('1920×1080: entering a step opens its panel and scrolls it into view in its column; the picture stays put', async () => {
  const { page } = await openAt(1920, 1080, '#preset=lecture');
  try {
    for (const s of PANEL_STEPS) {
      await goToStep(page, STEPS[s.number - 2] && { preset: STEPS[s.number - 2].preset, number: s.number - 1 });
      const picture = (await measure(page, ['#view'])).boxes['#view'];
      await goToStep(page, s, 'next');
      const id = { matrices: 'matrices-panel', stack: 'stack-panel', inspector: 'inspector-panel' }[s.panel];
      const shown = await page.evaluate((panelId) => {
        const panel = /** @type {HTMLDetailsElement} */ (document.getElementById(panelId));
        // Its scrolling column: the panel itself (the inspector's box) or the column around it.
        let scroller = panel;
        while (!/(auto|scroll)/.test(getComputedStyle(scroller).overflowY)) scroller = scroller.parentElement;
        const c = scroller.getBoundingClientRect();
        const top = panel.getBoundingClientRect().top;
        return { open: panel.open, top, client: [c.top + scroller.clientTop, c.top + scroller.clientTop + scroller.clientHeight],
          page: [window.scrollY, document.documentElement.scrollTop, document.body.scrollTop] };
      }, id);
      assert.ok(shown.open, `${s.preset}: ${id} is open`);
      const [from, to] = shown.client;
      // Its top, and its heading's line under it, in the column's visible box.
      assert.ok(shown.top >= from - 1 && shown.top + 40 <= to, `${s.preset}: ${id}'s top at ${shown.top}, its column shows ${shown.client}`);
      assert.deepEqual(shown.page, [0, 0, 0], `${s.preset}: the page has not scrolled`);
      assert.deepEqual((await measure(page, ['#view'])).boxes['#view'], picture, `${s.preset}: the picture stays put`);
    }
  } finally {
    await page.close();
  }
});
