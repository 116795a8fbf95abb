// A phone's controls are big enough to touch. At 375×667 every input, button, select and
// summary the reader can see (every <details> opened) is at least 24×24 CSS px, or has the spacing WCAG
// 2.2's target size (minimum) allows: a 24 px circle on its centre meets no other target, nor another
// small target's circle. With a finger as the pointer (touch emulated: `pointer: coarse`), a slider's
// row takes a 40 px high touch.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { openPage, startSession } from './harness.js';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

/** WCAG 2.2 SC 2.5.8: the minimum target size, in CSS px. */
const MIN = 24;
const PHONE = { width: 375, height: 667, deviceScaleFactor: 1 };

/** The controls in view that are too small and too close to another, each with its size and its neighbour. */
const crowded = (page) => page.evaluate((min) => {
  const shown = (el) => el.getClientRects().length > 0 && getComputedStyle(el).visibility === 'visible' && !el.closest('[hidden]');
  const name = (el) => `${el.tagName.toLowerCase()}${el.id ? `#${el.id}` : ''}${el.getAttribute('aria-label') ? ` "${el.getAttribute('aria-label')}"` : ''}`;
  const targets = [...document.querySelectorAll('input, button, select, summary, textarea')].filter(shown).map((el) => {
    const r = el.getBoundingClientRect();
    return { el, r, centre: [r.left + r.width / 2, r.top + r.height / 2], small: r.width < min || r.height < min };
  });
  const bad = [];
  for (const t of targets) {
    if (!t.small) continue;
    const near = targets.find((o) => {
      if (o === t) return false;
      // The distance from this target's centre to the other's box: under 12 px, the circle meets it.
      const dx = Math.max(o.r.left - t.centre[0], 0, t.centre[0] - o.r.right);
      const dy = Math.max(o.r.top - t.centre[1], 0, t.centre[1] - o.r.bottom);
      if (Math.hypot(dx, dy) < min / 2) return true;
      return o.small && Math.hypot(o.centre[0] - t.centre[0], o.centre[1] - t.centre[1]) < min;
    });
    if (near) bad.push(`${name(t.el)} ${Math.round(t.r.width)}×${Math.round(t.r.height)} next to ${name(near.el)}`);
  }
  return { count: targets.length, bad };
}, MIN);

const openAll = (page) => page.evaluate(() => {
  for (const d of document.querySelectorAll('details')) d.open = true;
  return window.demo.settled();
});

for (const [name, target, prepare] of [
  ['the first step, every panel open', '', openAll],
  ['two lights, every panel open', '#preset=two-lights', openAll],
  ['Practice: compute N', '#practice=normal-matrix&seed=7', (page) => page.evaluate(() => window.demo.practice.ready())],
  ['Practice: light a pixel', '#practice=light-pixel&seed=7', (page) => page.evaluate(() => window.demo.practice.ready())],
]) {
  test(`375×667, ${name}: every control is at least ${MIN}×${MIN} px or spaced as WCAG 2.2 allows`, async () => {
    const { page, errors } = await openPage(session.browser, session.url + target, { before: (p) => p.setViewport(PHONE) });
    try {
      await prepare(page);
      const { count, bad } = await crowded(page);
      assert.ok(count > (target.includes('practice') ? 5 : 100), `${count} controls measured`);
      assert.deepEqual(bad, [], `too small and too close:\n  ${bad.join('\n  ')}`);
      assert.deepEqual(errors, []);
    } finally {
      await page.close();
    }
  });
}

test('with a finger (touch emulated, pointer: coarse) a slider\'s row is 40 px high and its number field 32', async () => {
  const { page, errors } = await openPage(session.browser, session.url, {
    before: (p) => p.setViewport({ ...PHONE, hasTouch: true, isMobile: true }),
  });
  try {
    assert.equal(await page.evaluate(() => matchMedia('(pointer: coarse)').matches), true, 'the page sees a finger');
    const heights = await page.$$eval('.slider input[type=range], .slider input.value', (inputs) => inputs
      .filter((input) => input.getClientRects().length)
      .map((input) => [input.type, Math.round(input.getBoundingClientRect().height)]));
    assert.ok(heights.length > 20, `${heights.length} sliders and fields`);
    for (const [type, height] of heights) assert.ok(height >= (type === 'range' ? 40 : 32), `a ${type} input ${height} px high`);
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});
