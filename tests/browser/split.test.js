// The split view on the page: each half of the canvas against the float64 reference of its own
// setting drawn alone, the inspector in each half, the labels, and the split in the link.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { buildScene } from '../../src/scene/scene.js';
import { validate } from '../../src/scene/state.js';
import { openPage, readCanvasPixels, startSession } from './harness.js';
import { compareImage, describeResult, openTarget } from './oracle.js';

const SIZE = 256;
const HALF = SIZE / 2;
// What each pairing's halves must draw, left then right, and their labels (written out, not read from split.js).
const PAIRINGS = {
  'normal-matrix': [{ view: { normalMatrix: 'correct' } }, { view: { normalMatrix: 'naive' } }, 'N = (M⁻¹)ᵀ', 'M (naive)'],
  shading: [{ shading: 'fragment' }, { shading: 'vertex' }, 'per fragment', 'per vertex (Gouraud)'],
  specular: [{ specularModel: 'blinn' }, { specularModel: 'phong' }, 'Blinn (ĥ·n̂)^s', 'Phong (r̂·v̂)^s'],
  output: [{ view: { output: 'shaded' } }, { view: { output: 'normal-error' } }, 'lit', 'normal error θ'],
};
// A stretched, turned sphere of 24 segments, lit with the naive M, per vertex, Phong: each pairing changes one of these.
const BASE = {
  mesh: { segments: 24 }, transform: { rotate: [0, 0, 30], scale: [1.5, 0.6, 1] },
  view: { normalMatrix: 'naive' }, shading: 'vertex', specularModel: 'phong', lights: [{ type: 'point', position: [2, 2, 3] }],
};
const state = (patch) => {
  const { state: s, messages } = validate(patch, validate(BASE).state);
  assert.deepEqual(messages, []);
  return s;
};
/** Columns x0 … x0 + width − 1 of a top-down RGBA image `size` pixels wide. */
const columns = (data, size, x0, width) => {
  const out = new Uint8ClampedArray(width * size * 4);
  for (let y = 0; y < size; y++) out.set(data.subarray(4 * (y * size + x0), 4 * (y * size + x0 + width)), 4 * y * width);
  return out;
};

let session;
let target;
before(async () => {
  session = await startSession();
  target = await openTarget(session.browser, session.url, SIZE);
});
after(async () => { await session?.close(); });

for (const [split, [left, right]] of Object.entries(PAIRINGS)) {
  test(`split ${split}: each half equals the float64 reference of its setting drawn alone`, async () => {
    const { page, subpixelBits } = target;
    await page.bringToFront();
    await page.evaluate((s) => window.demo.set(s), state({ view: { split } }));
    const gpu = new Uint8ClampedArray((await readCanvasPixels(page)).data);
    const halves = [left, right].map((patch, i) => {
      const alone = buildScene(state({ ...patch, view: { ...patch.view, split: 'none' } }), [HALF, SIZE]);
      const pixels = columns(gpu, SIZE, i * HALF, HALF);
      const result = compareImage(pixels, alone, { subpixelBits, name: `split-${split}-${i ? 'right' : 'left'}` });
      assert.ok(result.ok, `${split}, ${i ? 'right' : 'left'} half: ${describeResult(result)}`);
      return pixels;
    });
    assert.notDeepEqual(halves[0], halves[1], 'the two settings draw different pictures');
    assert.deepEqual(target.errors, []);
  });
}

/** Clicks drawing-buffer pixel (x, y) of the canvas and returns what the inspector says. */
const inspect = (page, x, y) => page.evaluate(async (x, y) => {
  const canvas = document.getElementById('view');
  const rect = canvas.getBoundingClientRect();
  const at = (p, size, start, length) => start + ((p + 0.5) / size) * length;
  canvas.dispatchEvent(new MouseEvent('click', {
    clientX: at(x, canvas.width, rect.left, rect.width), clientY: at(y, canvas.height, rect.top, rect.height), bubbles: true,
  }));
  await window.demo.settled(); // the numbers come with the frame that draws the pixel
  return { ...window.demo.inspected(), text: document.querySelector('.inspector-body p').textContent };
}, x, y);

test('the inspector works in either half and reports that half\'s setting', async () => {
  const { page } = target;
  await page.bringToFront();
  await page.evaluate((s) => window.demo.set(s), state({ view: { split: 'output' } }));
  const l = await inspect(page, HALF / 2, SIZE / 2);
  const r = await inspect(page, HALF + HALF / 2, SIZE / 2);
  assert.deepEqual(l.half, { side: 'left', label: 'lit', pixel: [HALF / 2, SIZE / 2] });
  assert.deepEqual(r.half, { side: 'right', label: 'normal error θ', pixel: [HALF / 2, SIZE / 2] });
  assert.ok(l.explained && l.angle === undefined, 'the left half is lit: the equation\'s numbers');
  assert.ok(r.angle > 1 && r.explained === undefined, `the right half is the error view: the angle (${r.angle}°)`);
  assert.match(r.text, /right half \(normal error θ\)/);
  for (const { gpu, reference } of [l, r]) assert.ok(gpu.every((c, i) => Math.abs(c - reference[i]) <= 1), `${gpu} against ${reference}`);

  await page.evaluate((s) => window.demo.set(s), state({ view: { split: 'normal-matrix' } }));
  const angle = ({ hit }) => {
    const [a, b] = [hit.normalEye, hit.correctNormalEye];
    const dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    return Math.acos(Math.min(1, dot / Math.hypot(...a) / Math.hypot(...b))) * 180 / Math.PI;
  };
  const nl = await inspect(page, HALF / 2 + 20, SIZE / 2 - 10);
  const nr = await inspect(page, HALF + HALF / 2 + 20, SIZE / 2 - 10);
  assert.equal(nl.half.label, 'N = (M⁻¹)ᵀ');
  assert.equal(nr.half.label, 'M (naive)');
  assert.ok(angle(nl) < 1e-3, `left: lit with N (${angle(nl)}°)`);
  assert.ok(angle(nr) > 1, `right: lit with M (${angle(nr)}°)`);
  assert.match(nr.text, /right half \(M \(naive\)\)/);
  await page.evaluate(() => window.demo.set({ view: { split: 'none' } }));
  assert.equal((await inspect(page, 10, 10)).half, null, 'one picture: no half');
});

test('the split is in the link and the labels: a select sets it, the URL keeps it, a new page restores it', async () => {
  const { page, errors } = await openPage(session.browser, `${session.url}?size=${SIZE}#state={"view":{"split":"specular"}}`);
  const labels = () => page.evaluate(() => {
    const group = document.querySelector('.split-labels');
    return group.hidden ? null : [...group.children].map((p) => p.textContent);
  });
  assert.equal(await page.evaluate(() => window.demo.get().view.split), 'specular');
  assert.equal((await page.evaluate(() => window.demo.scene().halves)).length, 2);
  assert.deepEqual(await labels(), ['Blinn (ĥ·n̂)^s', 'Phong (r̂·v̂)^s']);

  await page.select('#split', 'output');
  await page.evaluate(() => window.demo.settled());
  assert.deepEqual(await labels(), ['lit', 'normal error θ']);
  // Wait for the state, not for time: until the page has written the split to its URL.
  await page.waitForFunction(() => decodeURIComponent(location.hash).includes('"split":"output"'));
  const link = await page.evaluate(() => location.href);
  const expected = await page.evaluate(() => window.demo.get());
  const reopened = await openPage(session.browser, link);
  assert.deepEqual(await reopened.page.evaluate(() => window.demo.get()), expected);
  assert.deepEqual(await reopened.page.evaluate(() => window.demo.scene().halves.map((h) => h.label)), ['lit', 'normal error θ']);

  await page.bringToFront(); // a page in the background gets no animation frames
  await page.select('#split', 'none');
  await page.evaluate(() => window.demo.settled());
  assert.equal(await labels(), null, 'one picture: no labels');
  assert.deepEqual([...errors, ...reopened.errors], []);
  await reopened.page.close();
  await page.close();
});
