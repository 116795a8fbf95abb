// The layout in a test locale (src/i18n/i18n.js: ?lang=long, double or rtl, after PhET's stringTest) or a
// language (de, es: words no test locale has, such as German's long compounds), at the
// window sizes people use: the five wide windows, a phone, and presentation mode, every step of the tour, with
// every panel open and a pixel inspected, and Practice. Each check is a fault list measured on the page: no
// sideways scroll, no text cut off or spilling out of its box or the window, no two controls or headings on
// top of each other. tests/browser/locale-layout-<locale>.test.js run it, one file per locale so they
// run side by side. Waits are for states (a frame drawn at the canvas' size, the panels settled).
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { openPage, startSession } from './harness.js';
import { STEPS } from '../../src/scene/tour.js';

export const WIDE = [[1280, 800], [1366, 768], [1440, 900], [1920, 1080], [1024, 768]];
export const PHONE = [375, 667];
export const PRESENTING = [[1920, 1080], [1366, 768], [1024, 768]];

/**
 * What is wrong with the layout in the window now, in words (runs on the page). An element counts where it
 * is drawn and not clipped away by a scrolling box around it; what is inside a box that scrolls sideways
 * (a wide matrix) may leave the window, since its box scrolls.
 * @returns {string[]}
 */
export function layoutFaults() {
  const width = window.innerWidth;
  const faults = [];
  const name = (el) => `${el.localName}${el.id ? `#${el.id}` : ''}${el.classList.length ? `.${[...el.classList].join('.')}` : ''} "${(el.textContent ?? '').trim().slice(0, 40)}"`;
  if (document.documentElement.scrollWidth > width) faults.push(`the page is ${document.documentElement.scrollWidth}px wide in a ${width}px window`);
  // (What a closed <details> holds has boxes in Chrome, but is not drawn.)
  const skipped = (el) => el.closest('details:not([open]) > :not(summary)') || el.closest('[hidden], .sr-only, .sr-header, svg, .katex, canvas, script, style, template, [aria-hidden="true"], option, datalist');
  const shown = (el) => {
    if (skipped(el)) return null;
    const r = el.getBoundingClientRect();
    if (r.width < 1 || r.height < 1) return null;
    const style = getComputedStyle(el);
    if (style.visibility === 'hidden' || Number(style.opacity) === 0) return null;
    return r;
  };
  /** The visible part of r: clipped by every box around it that clips (overflow not visible). */
  const clip = (el, r) => {
    let [left, top, right, bottom] = [r.left, r.top, r.right, r.bottom];
    for (let p = el.parentElement; p && p !== document.documentElement; p = p.parentElement) {
      const s = getComputedStyle(p);
      if (s.overflowX === 'visible' && s.overflowY === 'visible') continue;
      const c = p.getBoundingClientRect();
      left = Math.max(left, c.left); top = Math.max(top, c.top); right = Math.min(right, c.right); bottom = Math.min(bottom, c.bottom);
    }
    return right - left >= 1 && bottom - top >= 1 ? [left, top, right, bottom] : null;
  };
  const scrollsSideways = (el) => {
    for (let p = el.parentElement; p && p !== document.body; p = p.parentElement) {
      const s = getComputedStyle(p).overflowX;
      if (s === 'auto' || s === 'scroll') return true;
    }
    return false;
  };
  const outside = (el, r) => (r.left < -1 || r.right > width + 1) && !scrollsSideways(el) && clip(el, r);
  const ownText = (el) => [...el.childNodes].some((n) => n.nodeType === 3 && n.textContent.trim());
  for (const el of document.body.querySelectorAll('*')) {
    const r = shown(el);
    if (!r) continue;
    const style = getComputedStyle(el);
    const text = ownText(el) || el.matches('button, summary, label, select, a');
    if (!text || style.display === 'inline' || style.display === 'contents') {
      if (text && outside(el, r)) faults.push(`${name(el)} leaves the window (${Math.round(r.left)}…${Math.round(r.right)})`);
      continue;
    }
    if (el.matches('input, textarea')) continue;
    if (el.scrollWidth > el.clientWidth + 1 && style.overflowX !== 'auto' && style.overflowX !== 'scroll') {
      faults.push(`${name(el)} is cut off or spills out: its text is ${el.scrollWidth}px wide in ${el.clientWidth}px`);
    }
    if (outside(el, r)) faults.push(`${name(el)} leaves the window (${Math.round(r.left)}…${Math.round(r.right)})`);
  }
  // Two controls or headings drawn on top of each other (neither inside the other). An inline element that
  // wraps is its line boxes, not the box around them.
  const PARTS = 'button, input:not([type=hidden]), select, textarea, summary, a, label, h1, h2, h3, [role=button], .tour-caption, #caption';
  const parts = [...document.body.querySelectorAll(PARTS)]
    .filter((el) => shown(el))
    .map((el) => ({ el, boxes: [...el.getClientRects()].map((r) => clip(el, r)).filter(Boolean) }))
    .filter(({ boxes }) => boxes.length);
  const overlap = (a, b) => Math.max(0, Math.min(Math.min(a[2], b[2]) - Math.max(a[0], b[0]), Math.min(a[3], b[3]) - Math.max(a[1], b[1])));
  for (let i = 0; i < parts.length; i++) {
    for (let j = i + 1; j < parts.length; j++) {
      const a = parts[i], b = parts[j];
      if (a.el.contains(b.el) || b.el.contains(a.el)) continue;
      if ((a.el.localName === 'label' && (a.el.control === b.el || a.el.htmlFor === b.el.id)) || (b.el.localName === 'label' && (b.el.control === a.el || b.el.htmlFor === a.el.id))) continue;
      const worst = Math.max(...a.boxes.flatMap((ra) => b.boxes.map((rb) => overlap(ra, rb))));
      if (worst > 2) faults.push(`${name(a.el)} and ${name(b.el)} overlap (by ${Math.round(worst)}px)`);
    }
  }
  return [...new Set(faults)];
}

/**
 * The layout tests for one locale.
 * @param {string} locale a test locale (or a language, to check the checker on English)
 */
export function layoutTests(locale) {
  let session;
  before(async () => { session = await startSession(); });
  after(async () => { await session?.close(); });

  const open = async (width, height, target) => {
    const [search, hash = ''] = target.split('#');
    const query = new URLSearchParams(search.replace(/^\?/, ''));
    query.set('lang', locale);
    const { page, errors } = await openPage(session.browser, `${session.url}?${query}${hash ? `#${hash}` : ''}`, { before: (p) => p.setViewport({ width, height }) });
    await page.waitForFunction(() => {
      const canvas = document.getElementById('view');
      const laidOut = Math.max(1, Math.round(canvas.clientWidth * devicePixelRatio));
      const scene = window.demo.scene();
      return scene && canvas.width === laidOut && scene.viewport[0] === canvas.width;
    });
    await page.evaluate(() => window.demo.settled());
    return { page, errors };
  };
  const faults = (page) => page.evaluate(layoutFaults);
  const settle = (page) => page.evaluate(() => window.demo.settled());

  for (const [width, height] of [...WIDE, PHONE]) {
    test(`${locale}, ${width}×${height}: a pixel inspected, every panel open: nothing cut off, overlapping or wider than the window`, async () => {
      const { page, errors } = await open(width, height, '#preset=two-lights');
      try {
        assert.equal(await page.evaluate(() => document.documentElement.lang), locale === 'rtl' || locale === 'long' || locale === 'double' ? 'en' : locale);
        if (locale === 'rtl') assert.equal(await page.evaluate(() => document.documentElement.dir), 'rtl');
        assert.deepEqual(await faults(page), [], 'as it opens');
        const view = await (await page.$('#view')).boundingBox();
        await page.mouse.click(view.x + view.width * 0.35, view.y + view.height * 0.4);
        await page.waitForFunction(() => window.demo.inspected()?.hit);
        // Every panel and every light open (a colour's RGB channels open as a box over what follows, by design).
        await page.evaluate(() => { document.querySelectorAll('details:not(.rgb)').forEach((d) => { d.open = true; }); });
        await settle(page);
        assert.deepEqual(await faults(page), [], 'a pixel inspected, every panel open');
        assert.deepEqual(errors, []);
      } finally {
        await page.close();
      }
    });
  }

  for (const [width, height] of PRESENTING) {
    test(`${locale}, presentation mode at ${width}×${height}: every step of the tour fits`, async () => {
      const { page, errors } = await open(width, height, `?present#preset=${STEPS[0].preset}`);
      try {
        for (let i = 0; i < STEPS.length; i++) {
          if (i > 0) {
            const counter = await page.$eval('#step-counter', (el) => el.textContent);
            await page.evaluate((preset) => { location.hash = `#preset=${preset}`; }, STEPS[i].preset);
            await page.waitForFunction((shown) => document.getElementById('step-counter').textContent !== shown, {}, counter);
            await settle(page);
          }
          assert.deepEqual(await faults(page), [], `step ${i + 1} (${STEPS[i].preset})`);
        }
        assert.deepEqual(errors, []);
      } finally {
        await page.close();
      }
    });
  }

  for (const [width, height] of [[1280, 800], PHONE]) {
    test(`${locale}, Practice at ${width}×${height}: every kind of exercise fits`, async () => {
      const { page, errors } = await open(width, height, '#practice');
      try {
        await page.evaluate(() => window.demo.practice.ready());
        await settle(page);
        assert.deepEqual(await faults(page), [], 'Practice as it opens');
        assert.deepEqual(errors, []);
      } finally {
        await page.close();
      }
    });
  }
}
