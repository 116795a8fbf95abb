// The overlays as a hall sees them: line widths measured in the GPU's own pixels at presentation size
// and at smaller pictures and pixel ratios; the key on the picture, listing exactly what a frame draws;
// and the axes' letters, which follow an orbit.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { loaded, openPage, readCanvasPixels, startSession } from './harness.js';
import { AXIS_TINTS, LINE_COLORS, LINE_COLORS_ON_LIGHT, lightColor } from '../../src/core/colors.js';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

/** A page at a window size and pixel ratio, once its drawing buffer has the canvas' laid-out size and it settled. */
async function open(target, { width = 1280, height = 800, ratio = 1 } = {}) {
  const before = (p) => p.setViewport({ width, height, deviceScaleFactor: ratio });
  const { page, errors } = await openPage(session.browser, session.url + target, { wait: false, before });
  await loaded(page);
  // ?size=N keeps N buffer pixels whatever the ratio.
  if (!target.includes('size=')) {
    await page.waitForFunction(() => {
      const c = document.getElementById('view');
      return c.width === Math.round(c.clientWidth * devicePixelRatio);
    });
  }
  await page.evaluate(() => window.demo.settled());
  return { page, errors };
}

const to8 = (rgb) => rgb.map((c) => Math.round(c * 255));

/**
 * The width, in drawing-buffer pixels, of the object's x axis where it leaves the sphere: the run of its
 * colour down the buffer's column through the point 1.3 along it (outside the unit sphere's silhouette).
 */
async function axisWidth(page) {
  const scene = await page.evaluate(() => window.demo.scene());
  const [MV, P] = [scene.objects[0].modelView, scene.projection];
  const eye = [0, 1, 2, 3].map((r) => MV[r] * 1.3 + MV[12 + r]);
  const clip = [0, 1, 3].map((r) => P[r] * eye[0] + P[4 + r] * eye[1] + P[8 + r] * eye[2] + P[12 + r] * eye[3]);
  const [width, height] = scene.viewport;
  const x = Math.floor(((clip[0] / clip[2] + 1) / 2) * width);
  const y = Math.floor(((1 - clip[1] / clip[2]) / 2) * height);
  // The canvas' picture (its rows top-down), one column of it, bottom-up as readPixels gives them.
  const picture = await readCanvasPixels(page);
  const column = [];
  for (let row = height - 1; row >= 0; row--) column.push(...picture.data.subarray((row * width + x) * 4, (row * width + x) * 4 + 4));
  const red = to8(LINE_COLORS.axes[0].map((c, k) => c * AXIS_TINTS.object[k]));
  // To within one 8-bit step: 0.3 · 255 is 76.5.
  const isRed = (row) => { const i = 4 * (height - 1 - row); return red.every((v, c) => Math.abs(column[i + c] - v) <= 1); };
  let top = y;
  let bottom = y;
  // The line's centre is at y to within half a pixel; its run is the red rows about it.
  if (!isRed(y)) [top, bottom] = isRed(y - 1) ? [y - 1, y - 1] : [y + 1, y + 1];
  if (!isRed(top)) return { run: 0, buffer: width, css: await page.evaluate(() => document.getElementById('view').clientWidth) };
  while (isRed(top - 1)) top--;
  while (isRed(bottom + 1)) bottom++;
  return { run: bottom - top + 1, buffer: width, css: await page.evaluate(() => document.getElementById('view').clientWidth) };
}

const AXES = '#v=1&state={"view":{"axes":true}}';

test('in presentation mode at 1920×1080 the overlays\' lines are at least 3 CSS px wide, measured in the picture\'s pixels', async () => {
  const { page, errors } = await open(`?present${AXES}`, { width: 1920, height: 1080 });
  try {
    const { run, css } = await axisWidth(page);
    assert.ok(css > 900, `the picture is ${css} CSS px wide in presentation mode`);
    assert.ok(run >= 3, `the x axis is ${run} px wide`);
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

test('the lines grow with the picture, and keep their CSS width at a devicePixelRatio of 2', async () => {
  const widths = {};
  for (const [name, options, target] of [
    ['present', { width: 1920, height: 1080 }, `?present${AXES}`],
    ['layout', { width: 1280, height: 800 }, AXES],
    ['layout@2x', { width: 1280, height: 800, ratio: 2 }, AXES],
    ['small@2x', { width: 1280, height: 800, ratio: 2 }, `?size=200${AXES}`],
  ]) {
    const { page } = await open(target, options);
    try {
      widths[name] = await axisWidth(page);
    } finally {
      await page.close();
    }
  }
  const { present, layout } = widths;
  assert.ok(present.css > 1.5 * layout.css, `pictures of ${present.css} and ${layout.css} CSS px`);
  assert.ok(present.run > layout.run && layout.run >= 1, `${present.run} px at ${present.css} CSS px, ${layout.run} at ${layout.css}`);
  // At twice the pixel ratio the same CSS picture has twice the pixels, and its lines twice the pixels' width.
  const double = widths['layout@2x'];
  assert.equal(double.buffer, 2 * layout.buffer);
  assert.ok(double.run >= 3 && double.run >= 2 * layout.run - 1, `${double.run} px at 2x against ${layout.run} at 1x`);
  // ?size=200 draws 200 buffer pixels in 200 CSS px: the floor of 1.5 CSS px is 1 or 2 of them.
  assert.ok(widths['small@2x'].run >= 1 && widths['small@2x'].run <= 2, `${widths['small@2x'].run} px on a 200 px picture`);
});

/** The key's entries as shown: [data-key, text, swatch colours]; null while it is hidden. */
const shownKey = (page) => page.evaluate(() => {
  const key = document.getElementById('overlay-key');
  if (!key || key.hidden || key.getBoundingClientRect().width === 0) return null;
  return Array.from(key.querySelectorAll('li'), (li) => ({
    id: li.dataset.key,
    text: li.textContent.trim(),
    colors: Array.from(li.querySelectorAll('.key-line'), (s) => getComputedStyle(s).getPropertyValue('--line').trim()),
  }));
});
const rgb = (c) => `rgb(${to8(c).join(' ')})`;

test('the key on the picture names exactly the overlays the frame draws, in their colours, in both themes', async () => {
  for (const theme of ['dark', 'light']) {
    const { page, errors } = await open(`?theme=${theme}#preset=lecture`);
    try {
      const set = (patch) => page.evaluate((p) => window.demo.set(p).then(() => window.demo.settled()), patch);
      assert.equal(await shownKey(page), null, `${theme}: no overlay, no key`);
      await set({ view: { normals: true } });
      const normals = await shownKey(page);
      assert.deepEqual(normals.map((e) => e.id), ['normals-correct', 'normals-naive']);
      const lines = theme === 'light' ? LINE_COLORS_ON_LIGHT : LINE_COLORS;
      assert.deepEqual(normals.map((e) => e.colors), [[rgb(lines.correct)], [rgb(lines.naive)]]);
      assert.match(normals[0].text, /N·n/);
      assert.match(normals[1].text, /M·n/);
      await set({ view: { normals: false, axes: true } });
      const axes = await shownKey(page);
      assert.deepEqual(axes.map((e) => e.id), ['axes-object', 'axes-world', 'axes-eye']);
      assert.match(axes[0].text, /^x y z the object's axes$/);
      assert.match(axes[1].text, /^X Y Z the world's axes \(dashed\)$/);
      const [warm, cool] = [[0.9, 0.45, 0.2], [0.2, 0.45, 0.9]];
      await set({ view: { axes: false, lights: true }, lights: [{ diffuse: warm }, { enabled: true, diffuse: cool }] });
      const lights = await shownKey(page);
      assert.deepEqual(lights.map((e) => e.id), ['light-1', 'light-2']);
      const { background } = await page.evaluate(() => window.demo.scene());
      assert.deepEqual(lights.map((e) => e.colors[0]), [rgb(lightColor(warm, background)), rgb(lightColor(cool, background))]);
      await set({ view: { lights: false } });
      assert.equal(await shownKey(page), null, `${theme}: all off, the key goes`);
      assert.deepEqual(errors, []);
    } finally {
      await page.close();
    }
  }
});

test('a selected pixel\'s arrows join the key while they are drawn', async () => {
  const { page } = await open('?size=400#preset=lecture');
  try {
    const box = await (await page.$('#view')).boundingBox();
    await page.mouse.click(box.x + 0.6 * box.width, box.y + 0.4 * box.height);
    await page.evaluate(() => window.demo.settled());
    const key = await shownKey(page);
    assert.deepEqual(key.map((e) => e.id), ['arrows']);
    assert.match(key[0].text, /^n̂ v̂ l̂₁ ĥ the pixel's vectors$/);
  } finally {
    await page.close();
  }
});

test('the axes carry their letters at their tips, X/Y/Z for the world\'s and x/y/z for the object\'s, and the letters follow an orbit', async () => {
  const { page } = await open('#preset=eye-coordinates');
  try {
    /** Where the world's X tip (1.5 along x, and a little past it) projects, as a fraction of the picture. */
    const projected = async () => {
      const { viewMatrix: V, projection: P } = await page.evaluate(() => window.demo.scene());
      const p = [1.68, 0, 0, 1];
      const eye = [0, 1, 2, 3].map((r) => V[r] * p[0] + V[12 + r]);
      const clip = [0, 1, 3].map((r) => P[r] * eye[0] + P[4 + r] * eye[1] + P[8 + r] * eye[2] + P[12 + r] * eye[3]);
      return [(clip[0] / clip[2] + 1) / 2, (1 - clip[1] / clip[2]) / 2];
    };
    const letter = (text) => page.evaluate((text) => {
      const canvas = document.getElementById('view').getBoundingClientRect();
      const el = Array.from(document.querySelectorAll('.axis-label')).find((e) => !e.hidden && e.textContent === text);
      if (!el) return null;
      const r = el.getBoundingClientRect();
      return [(r.x + r.width / 2 - canvas.x) / canvas.width, (r.y + r.height / 2 - canvas.y) / canvas.height];
    }, text);
    const texts = await page.$$eval('.axis-label:not([hidden])', (els) => els.map((e) => e.textContent).sort());
    assert.deepEqual(texts, ['X', 'Y', 'Z', 'x', 'x', 'y', 'y', 'z', 'z'].sort(), 'the world\'s, the torus\' and the eye gizmo\'s');
    for (const yaw of [50, 70, 95]) {
      await page.evaluate((yaw) => window.demo.set({ camera: { yaw } }).then(() => window.demo.settled()), yaw);
      const [want, got] = [await projected(), await letter('X')];
      assert.ok(got, `an X at yaw ${yaw}`);
      const near = Math.hypot(want[0] - got[0], want[1] - got[1]);
      assert.ok(near < 0.01, `yaw ${yaw}: X at ${got}, its tip projects to ${want}`);
    }
  } finally {
    await page.close();
  }
});
