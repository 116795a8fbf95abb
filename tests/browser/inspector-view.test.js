// The pixel inspector made visible: its arrows on the canvas at the selected pixel, ĥ·n̂ before the
// exponent, and the plot of max(ĥ·n̂, 0)^s against the angle for the current s.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { colorCounts } from '../support/pixels.js';
import { openPage, readCanvasPixels, startSession } from './harness.js';
import { ARROW_COLORS, lightColor } from '../../src/core/colors.js';

const SIZE = 512;
const PIXEL = [317, 194]; // on the sphere, up and right of the centre, where the arrows lean outward
let session;
let page;
before(async () => {
  session = await startSession();
  ({ page } = await openPage(session.browser, `${session.url}?size=${SIZE}#preset=high-shininess`));
});
after(async () => { await session?.close(); });

async function clickPixel([x, y]) {
  const box = await (await page.$('#view')).boundingBox();
  await page.mouse.click(box.x + ((x + 0.5) / SIZE) * box.width, box.y + ((y + 0.5) / SIZE) * box.height);
  await page.evaluate(() => window.demo.settled());
}

/**
 * Pixels of each arrow colour (exactly, in 8 bits): in the whole canvas, and within `radius` of `center`.
 * l is the first light's l̂, in that light's colour; l2 the second's, if there is one.
 */
async function arrowPixels(center = [0, 0], radius = 0) {
  const png = await readCanvasPixels(page);
  const { lights, background } = await page.evaluate(() => window.demo.scene());
  const colors = { ...ARROW_COLORS, ...Object.fromEntries(lights.map((l, i) => [i ? `l${i + 1}` : 'l', lightColor(l.diffuse, background)])) };
  return colorCounts(png, colors, center, radius);
}

test('no arrows without a selected pixel; with one, v̂, l̂ and ĥ are drawn from it in their colours', async () => {
  // A warm light: a white one's l̂ is white, the colour of the highlight.
  await page.evaluate(() => window.demo.set({ lights: [{ diffuse: [1, 0.6, 0.4] }] }));
  const { all: none } = await arrowPixels();
  assert.deepEqual({ v: none.v, l: none.l, h: none.h }, { v: 0, l: 0, h: 0 }, 'no arrow colours before a pixel is selected');
  await clickPixel(PIXEL);
  // 0.6 eye units at p_eye's depth of about 3 are about 90 pixels here.
  const { all, near } = await arrowPixels(PIXEL, 100);
  for (const key of ['v', 'l', 'h']) assert.ok(near[key] >= 5, `${key} arrow: ${near[key]} pixels near the selected pixel`);
  for (const key of ['v', 'l', 'h']) assert.equal(all[key], near[key], `${key}: every arrow pixel is near the selected pixel`);
  const inspected = await page.evaluate(() => window.demo.inspected());
  assert.deepEqual(inspected.gpu, inspected.reference, 'the inspected pixel is read before the arrows cover it');
});

test('ĥ·n̂ is shown before the exponent and equals the float64 dot product of ĥ and n̂', async () => {
  await clickPixel(PIXEL);
  const { explained } = await page.evaluate(() => window.demo.inspected());
  const [light] = explained.lights;
  const dot = light.specularVector.reduce((sum, hc, c) => sum + hc * explained.n[c], 0);
  assert.ok(Math.abs(light.specularDot - dot) < 1e-12, `${light.specularDot} against ${dot}`);
  const cells = await page.$$eval('#inspector .lights-table tr', (rows) => rows.map((r) => Array.from(r.children, (c) => c.textContent)));
  const column = cells[0].indexOf('ĥ·n̂');
  assert.equal(cells[0][column + 1], '(ĥ·n̂)^s', 'ĥ·n̂ comes just before (ĥ·n̂)^s');
  assert.equal(cells[1][column], dot.toFixed(4));
  assert.equal(cells[1][column + 1], (Math.max(dot, 0) ** 1024).toFixed(4));
});

for (const s of [1, 64, 2048]) {
  test(`the plot follows max(cos θ, 0)^s at s = ${s}, with the pixel's point on it`, async () => {
    await clickPixel(PIXEL);
    await page.evaluate((shininess) => window.demo.set({ material: { shininess } }), s);
    const plot = await page.$eval('#inspector .specular-plot', (svg) => ({
      area: svg.dataset.plot.split(' ').map(Number),
      shininess: Number(svg.dataset.shininess),
      d: svg.querySelector('.plot-curve').getAttribute('d'),
      points: Array.from(svg.querySelectorAll('.plot-point'), (c) => ['cx', 'cy', 'data-dot'].map((a) => Number(c.getAttribute(a)))),
    }));
    assert.equal(plot.shininess, s);
    const [left, top, width, height] = plot.area;
    const points = plot.d.slice(1).split('L').map((p) => p.split(',').map(Number));
    assert.ok(points.length > 100, `${points.length} points`);
    assert.equal(points[0][0], left, 'starts at 0°');
    assert.equal(points.at(-1)[0], left + width, 'ends at 90°');
    const factor = (degrees) => Math.max(Math.cos((degrees * Math.PI) / 180), 0) ** s;
    for (const [x, y] of points) {
      const expected = top + (1 - factor(((x - left) / width) * 90)) * height;
      assert.ok(Math.abs(y - expected) < 0.05, `at x = ${x}: y ${y}, expected ${expected}`);
    }
    const { explained } = await page.evaluate(() => window.demo.inspected());
    const [[cx, cy, dot]] = plot.points;
    assert.equal(dot, explained.lights[0].specularDot);
    const degrees = (Math.acos(dot) * 180) / Math.PI;
    assert.ok(Math.abs(cx - (left + (degrees / 90) * width)) < 0.01, 'the point at the pixel\'s angle');
    assert.ok(Math.abs(cy - (top + (1 - factor(degrees)) * height)) < 0.05, 'the point on the curve');
  });
}

/** Opens a page of its own at a window size, clicks the canvas at (fx, fy) of its box and waits for the readout. */
async function openAndClick(width, height, target, [fx, fy]) {
  const before = (p) => p.setViewport({ width, height, deviceScaleFactor: 1 });
  const { page: own } = await openPage(session.browser, session.url + target, { before });
  await own.waitForFunction(() => document.getElementById('view').width === Math.round(document.getElementById('view').clientWidth * devicePixelRatio));
  await own.evaluate(() => window.demo.settled());
  const box = await (await own.$('#view')).boundingBox();
  await own.mouse.click(box.x + box.width * fx, box.y + box.height * fy);
  await own.waitForFunction(() => window.demo.inspected()?.hit);
  await own.evaluate(() => window.demo.settled());
  return own;
}

for (const [width, height] of [[1280, 800], [1920, 1080]]) {
  test(`${width}×${height}: the result (GPU against float64, I_a, I_d, I_s, I) shows without scrolling, each light's numbers fit their box`, async () => {
    const own = await openAndClick(width, height, '#preset=two-lights', [0.35, 0.4]);
    try {
      const shown = await own.evaluate(() => {
        const box = (el) => { const r = el.getBoundingClientRect(); return [r.left, r.top, r.right, r.bottom]; };
        const scroller = document.getElementById('inspector-panel');
        const s = scroller.getBoundingClientRect();
        // The scroll box's client rectangle: inside its borders, without its scroll bar.
        const client = [s.left + scroller.clientLeft, s.top + scroller.clientTop,
          s.left + scroller.clientLeft + scroller.clientWidth, s.top + scroller.clientTop + scroller.clientHeight];
        const rows = [document.querySelector('#inspector .inspector-colour'), ...document.querySelectorAll('#inspector .inspector-result tr')];
        return {
          client, scrollTop: scroller.scrollTop,
          rows: rows.map((el) => [el.textContent.slice(0, 60), box(el)]),
          tables: Array.from(document.querySelectorAll('#inspector .lights-table'), (t) => [t.scrollWidth, t.clientWidth]),
        };
      });
      assert.equal(shown.scrollTop, 0);
      assert.equal(shown.rows.length, 5, 'the colours and four rows: I_a, I_d, I_s, I');
      assert.match(shown.rows.map(([t]) => t).join(' | '), /GPU wrote.*I_a.*I_d.*I_s.*I = /);
      const [cl, ct, cr, cb] = shown.client;
      for (const [text, [l, t, r, b]] of shown.rows) {
        assert.ok(l >= cl - 0.5 && t >= ct - 0.5 && r <= cr + 0.5 && b <= cb + 0.5, `"${text}" at ${[l, t, r, b]} is clipped by its box ${shown.client}`);
        assert.ok(l >= 0 && t >= 0 && r <= width && b <= height, `"${text}" at ${[l, t, r, b]} is outside the window`);
      }
      assert.equal(shown.tables.length, 2);
      for (const [scrollWidth, clientWidth] of shown.tables) assert.ok(scrollWidth <= clientWidth, `a light table is ${scrollWidth}px wide in ${clientWidth}px`);
    } finally {
      await own.close();
    }
  });
}

/** The numbers of a text, in order. */
const numbers = (text) => Array.from(text.matchAll(/-?\d+(?:\.\d+)?/g), (m) => Number(m[0]));
/** A colour as the readout shows it (one number when its channels agree), to compare with an RGB. */
const closeTo = (shown, expected, what) => {
  const want = new Set(expected).size === 1 ? [expected[0]] : expected;
  assert.equal(shown.length, want.length, `${what}: ${shown} against ${expected}`);
  shown.forEach((x, i) => assert.ok(Math.abs(x - want[i]) <= 0.005 + 1e-9, `${what}: shows ${x}, the float64 value is ${want[i]}`));
};

for (const [width, height, preset] of [[1920, 1080, 'two-lights'], [1024, 768, 'lecture']]) {
  test(`presentation mode at ${width}×${height} (${preset}): a click shows the equation with the pixel's float64 numbers put in`, async () => {
    const own = await openAndClick(width, height, `?present#preset=${preset}`, [0.4, 0.4]);
    try {
      const { explained } = await own.evaluate(() => window.demo.inspected());
      const lines = await own.$$eval('#pixel-equation .pe-line', (els) => els.map((el) => ({
        term: el.dataset.term, light: el.dataset.light, expr: el.querySelector('.pe-expr').textContent,
        box: (({ left, top, right, bottom }) => [left, top, right, bottom])(el.getBoundingClientRect()),
      })));
      const one = (term, light) => lines.find((l) => l.term === term && l.light === light);
      // After the last "=" (and before an arrow) the term's value; a vector is in parentheses.
      const value = (expr) => numbers(expr.split(' = ').at(-1).split('→')[0]);
      const fontSize = await own.$eval('#pixel-equation .pe-line', (el) => parseFloat(getComputedStyle(el).fontSize));
      assert.ok(fontSize >= 18, `the equation's type is ${fontSize}px`);
      explained.lights.forEach((l, i) => {
        const diffuse = one('diffuse', String(i));
        assert.ok(diffuse, `light ${i + 1}'s diffuse line`);
        assert.ok(Math.abs(numbers(diffuse.expr)[0] - l.ln) <= 0.005, `l̂·n̂ shown in ${diffuse.expr}, ${l.ln} in float64`);
        closeTo(value(diffuse.expr), l.diffuseTerm, `light ${i + 1}'s I_d`);
        const specular = one('specular', String(i));
        if (l.ln > 0) assert.ok(Math.abs(numbers(specular.expr)[0] - l.specularDot) <= 0.005, `ĥ·n̂ in ${specular.expr}, ${l.specularDot}`);
        closeTo(value(specular.expr), l.specularTerm, `light ${i + 1}'s I_s`);
      });
      closeTo(value(one('ambient', undefined).expr), explained.terms.ambient, 'I_a');
      if (explained.lights.length > 1) {
        closeTo(value(one('diffuse', undefined).expr), explained.terms.diffuse, 'the sum I_d');
        closeTo(value(one('specular', undefined).expr), explained.terms.specular, 'the sum I_s');
      }
      const total = one('total', undefined);
      closeTo(value(total.expr), explained.color, 'I');
      assert.match(total.expr, new RegExp(`→ \\(${explained.color.map((c) => Math.round(Math.min(1, Math.max(0, c)) * 255)).join(', ')}\\)`));
      if (width === 1920) {
        for (const { term, box: [l, t, r, b] } of lines) assert.ok(l >= 0 && t >= 0 && r <= width && b <= height, `the ${term} line at ${[l, t, r, b]}`);
      }
    } finally {
      await own.close();
    }
  });
}

test('with two lights each l̂ arrow is drawn in its own light\'s colour, and the key under the table shows both', async () => {
  // A warm and a cool directional light, both up and in front, so both arrows leave the surface.
  await page.evaluate(() => window.demo.set({
    lights: [{ type: 'directional', position: [1, 1, 2], diffuse: [0.9, 0.45, 0.2] }, { enabled: true, type: 'directional', position: [-1, 1, 2], diffuse: [0.2, 0.45, 0.9] }],
  }));
  await clickPixel(PIXEL);
  const { near, all } = await arrowPixels(PIXEL, 100);
  for (const key of ['l', 'l2']) {
    assert.ok(near[key] >= 5, `${key}: ${near[key]} pixels of its light's colour near the selected pixel`);
    assert.equal(all[key], near[key], `${key}: every pixel of its colour is near the selected pixel`);
  }
  const key = await page.$eval('#inspector .arrow-key', (p) => ({
    text: p.textContent, swatches: Array.from(p.querySelectorAll('.swatch'), (s) => getComputedStyle(s).backgroundColor),
  }));
  assert.match(key.text, /l̂_1 .*l̂_2 /);
  const { lights, background } = await page.evaluate(() => window.demo.scene());
  for (const light of lights) {
    const [r, g, b] = lightColor(light.diffuse, background).map((x) => Math.round(x * 255));
    assert.ok(key.swatches.includes(`rgb(${r}, ${g}, ${b})`), `a swatch of rgb(${r}, ${g}, ${b}) in ${key.swatches}`);
  }
});

test('a resized canvas keeps the inspected spot, and a click just after a resize is the pixel clicked', async () => {
  const { page: own } = await openPage(session.browser, `${session.url}#preset=high-shininess`, {
    before: (p) => p.setViewport({ width: 1280, height: 800, deviceScaleFactor: 1 }),
  });
  try {
    const drawnAtLayout = () => own.waitForFunction(() => {
      const canvas = document.getElementById('view');
      const { viewport } = window.demo.scene();
      const laidOut = canvas.width === Math.round(canvas.clientWidth * devicePixelRatio);
      return laidOut && viewport[0] === canvas.width && viewport[1] === canvas.height;
    });
    await drawnAtLayout();
    await own.evaluate(() => window.demo.settled());
    /** Clicks (fx, fy) of the canvas' box; returns the drawing-buffer pixel under the click, by the page's rule. */
    const click = async ([fx, fy]) => {
      const box = await (await own.$('#view')).boundingBox();
      const [x, y] = [box.x + box.width * fx, box.y + box.height * fy];
      const size = await own.evaluate(() => [document.getElementById('view').width, document.getElementById('view').height]);
      await own.mouse.click(x, y);
      await own.evaluate(() => window.demo.settled());
      return [Math.floor(((x - box.x) / box.width) * size[0]), Math.floor(((y - box.y) / box.height) * size[1])];
    };
    const first = await click([0.6, 0.38]);
    const from = (await own.evaluate(() => window.demo.scene())).viewport;
    assert.deepEqual((await own.evaluate(() => window.demo.inspected())).pixel, first);
    await own.setViewport({ width: 1024, height: 768, deviceScaleFactor: 1 });
    await drawnAtLayout();
    await own.evaluate(() => window.demo.settled());
    const to = (await own.evaluate(() => window.demo.scene())).viewport;
    assert.notDeepEqual(to, from, 'the drawing buffer changed size');
    const scaled = first.map((p, i) => Math.floor(((p + 0.5) / from[i]) * to[i]));
    const kept = await own.evaluate(() => window.demo.inspected());
    assert.deepEqual(kept.pixel, scaled, 'the pixel scales with the drawing buffer');
    assert.ok(kept.hit, 'still on the sphere');
    // Resized again and clicked as soon as the frame at the new size is built, before its panels may have run:
    // the click's pixel is the canvas' now, never scaled again.
    await own.setViewport({ width: 1280, height: 800, deviceScaleFactor: 1 });
    await drawnAtLayout();
    const second = await click([0.4, 0.45]);
    assert.deepEqual((await own.evaluate(() => window.demo.inspected())).pixel, second);
  } finally {
    await own.close();
  }
});
