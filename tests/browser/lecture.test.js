// The lecture's points on screen, driven as a person would (select a mode, click a pixel, press keys):
// the pixel inspector against the float64 reference, the normal-matrix modes, the term views and the
// specular models against the reference renderer, the error view, the matrices panel, the stack
// listing, the copy-link button, keyboard labels and the narrow-screen layout.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { openPage, readCanvasPixels, startSession } from './harness.js';
import { compareCanvas, describeResult, letGoOfPixel, openTarget } from './oracle.js';
import { renderReference, to8bit } from '../../src/reference/rasterizer.js';
import { lightingTerms, newTerms } from '../../src/lighting/equation.js';
import { NORMAL_ERROR_RAMP } from '../../src/lighting/normal-error.js';

const SIZE = 256;
let session;
let target; // one page, reused: {page, errors, size, subpixelBits}
before(async () => {
  session = await startSession();
  target = await openTarget(session.browser, session.url, SIZE);
});
after(async () => { await session?.close(); });

const page = () => target.page;
const pixelOf = (png, x, y) => Array.from(png.data.subarray((y * png.width + x) * 4, (y * png.width + x) * 4 + 4));
const loadPreset = async (name) => {
  await page().bringToFront();
  await page().select('#preset', name);
  await page().evaluate(() => window.demo.ready); // the frame is drawn on the next animation frame
  await page().waitForFunction((n) => document.getElementById('preset').value === n, {}, name);
  await page().evaluate(() => new Promise((r) => { requestAnimationFrame(() => requestAnimationFrame(r)); }));
  await page().evaluate(() => window.demo.settled()); // the panels show after the frame
};
const choose = async (selector, value) => {
  await page().select(selector, value);
  await page().evaluate(() => new Promise((r) => { requestAnimationFrame(() => requestAnimationFrame(r)); }));
  await page().evaluate(() => window.demo.settled()); // the panels show after the frame
};
/** Clicks the canvas at drawing-buffer pixel (x, y), y from the top, as a mouse would. */
async function clickPixel(x, y) {
  const box = await (await page().$('#view')).boundingBox();
  await page().mouse.click(box.x + ((x + 0.5) / SIZE) * box.width, box.y + ((y + 0.5) / SIZE) * box.height);
  // The numbers come with the frame that draws the pixel.
  return page().evaluate(() => window.demo.settled().then(() => window.demo.inspected()));
}
const differingPixels = (a, b) => {
  let n = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    const off = Math.max(Math.abs(a.data[i] - b.data[i]), Math.abs(a.data[i + 1] - b.data[i + 1]), Math.abs(a.data[i + 2] - b.data[i + 2]));
    if (off > 2) n++;
  }
  return n;
};

test('the pixel inspector: a click shows the float64 equation at that pixel and the GPU colour within 1 level', async () => {
  await loadPreset('two-lights');
  const scene = await page().evaluate(() => window.demo.scene());
  const reference = renderReference(scene, { subpixelBits: target.subpixelBits });
  const shot = await readCanvasPixels(page());
  // Four pixels on the torus, spread over it, and one of the background.
  const covered = [];
  for (let i = 0; i < SIZE * SIZE; i++) if (reference.coverage[i]) covered.push([i % SIZE, Math.floor(i / SIZE)]);
  const pixels = [0.1, 0.35, 0.6, 0.85].map((f) => covered[Math.floor(f * covered.length)]).concat([[3, 3]]);
  let checked = 0;
  for (const [x, y] of pixels) {
    const result = await clickPixel(x, y);
    assert.deepEqual(result.pixel, [x, y]);
    assert.deepEqual(result.gpu, pixelOf(shot, x, y), 'the GPU colour is what the canvas shows');
    const k = (y * SIZE + x) * 4;
    assert.deepEqual(result.reference.slice(0, 3), Array.from(reference.rgba.subarray(k, k + 3)), 'the reference colour is the reference renderer\'s');
    if (!reference.coverage[y * SIZE + x]) { assert.equal(result.hit, null); continue; }
    checked++;
    for (let c = 0; c < 3; c++) assert.ok(Math.abs(result.gpu[c] - result.reference[c]) <= 1, `pixel ${x},${y}: GPU ${result.gpu} vs reference ${result.reference}`);
    // The terms it lists are the equation's at the surface point it found, and they sum to the colour.
    const terms = lightingTerms(newTerms(), result.hit.positionEye, result.hit.normalEye, scene);
    assert.deepEqual(result.explained.terms, terms);
    const sum = [0, 1, 2].map((c) => to8bit(terms.ambient[c] + terms.diffuse[c] + terms.specular[c]));
    assert.deepEqual(sum, result.reference.slice(0, 3));
    // The vectors, recomputed here from the scene: p_eye projects into the clicked pixel, v̂ points
    // back to the eye, l̂_i toward each point light.
    const p = result.hit.positionEye;
    const P = scene.projection;
    const clip = [0, 1, 3].map((r) => P[r] * p[0] + P[4 + r] * p[1] + P[8 + r] * p[2] + P[12 + r]);
    const window = [((clip[0] / clip[2]) * 0.5 + 0.5) * SIZE, (0.5 - (clip[1] / clip[2]) * 0.5) * SIZE];
    assert.ok(Math.abs(window[0] - (x + 0.5)) < 0.51 && Math.abs(window[1] - (y + 0.5)) < 0.51, `p_eye lands at ${window}, not in pixel ${x},${y}`);
    const unit = (v) => v.map((c) => c / Math.hypot(...v));
    const close = (a, b, what) => a.forEach((c, i) => assert.ok(Math.abs(c - b[i]) < 1e-12, `${what}: ${a} vs ${b}`));
    close(result.explained.v, unit(p.map((c) => -c)), 'v̂');
    close(result.explained.n, unit(result.hit.normalEye), 'n̂');
    assert.equal(result.explained.lights.length, 2);
    result.explained.lights.forEach((l, i) => {
      const q = scene.lights[i].positionEye;
      close(l.l, unit([q[0] - p[0], q[1] - p[1], q[2] - p[2]]), `l̂_${i + 1}`);
      close(l.specularVector, unit(l.l.map((c, k) => c + result.explained.v[k])), `ĥ_${i + 1}`);
    });
    // And the panel says so.
    const text = await page().$eval('#inspector', (el) => el.textContent);
    assert.match(text, new RegExp(`Pixel \\(${x}, ${y}\\)`));
    assert.match(text, new RegExp(`GPU wrote \\(${result.gpu.slice(0, 3).join(', ')}\\)`));
    assert.match(text, /within 1 level/);
  }
  assert.equal(checked, 4);
});

test('the inspector moves with the arrow keys and follows the scene as it changes', async () => {
  await loadPreset('lecture');
  await clickPixel(100, 100);
  await page().focus('#view');
  await page().keyboard.press('ArrowRight');
  await page().keyboard.press('ArrowDown');
  await page().evaluate(() => window.demo.settled());
  assert.deepEqual((await page().evaluate(() => window.demo.inspected())).pixel, [101, 101]);
  await page().keyboard.down('Shift');
  await page().keyboard.press('ArrowLeft');
  await page().keyboard.up('Shift');
  await page().evaluate(() => window.demo.settled());
  const before = await page().evaluate(() => window.demo.inspected());
  assert.deepEqual(before.pixel, [91, 101]);
  await choose('#term-view', 'diffuse');
  const after = await page().evaluate(() => window.demo.inspected());
  assert.deepEqual(after.pixel, [91, 101]);
  assert.notDeepEqual(after.gpu, before.gpu, 'the colour changed with the terms');
  assert.ok(Math.max(...[0, 1, 2].map((c) => Math.abs(after.gpu[c] - after.reference[c]))) <= 1);
  // Escape on the canvas lets go of the pixel and its arrows: the pictures after this carry none.
  await letGoOfPixel(page());
  assert.equal(await page().evaluate(() => window.demo.inspected()), null);
});

test('naive normals (M) change the picture under a non-uniform scale and not under a uniform one', async () => {
  await loadPreset('non-uniform-scale');
  const correct = await readCanvasPixels(page());
  await choose('#normal-matrix', 'naive');
  assert.equal((await page().evaluate(() => window.demo.get())).view.normalMatrix, 'naive');
  const naive = await readCanvasPixels(page());
  assert.ok(differingPixels(correct, naive) > 1000, `only ${differingPixels(correct, naive)} pixels differ`);
  const result = await compareCanvas(target, 'lecture-naive-non-uniform');
  assert.ok(result.ok, describeResult(result));

  await loadPreset('uniform-scale');
  await choose('#output', 'shaded');
  await choose('#normal-matrix', 'correct');
  const uniformCorrect = await readCanvasPixels(page());
  await choose('#normal-matrix', 'naive');
  const uniformNaive = await readCanvasPixels(page());
  assert.equal(differingPixels(uniformCorrect, uniformNaive), 0, 'a uniform scale: M gives the same normals after normalize()');
});

for (const [view, terms] of [['ambient', [true, false, false]], ['diffuse', [false, true, false]], ['specular', [false, false, true]], ['all', [true, true, true]]]) {
  test(`term view "${view}" matches the reference renderer with the other terms off`, async () => {
    await loadPreset('two-lights');
    await choose('#term-view', view);
    const state = await page().evaluate(() => window.demo.get());
    assert.deepEqual([state.terms.ambient, state.terms.diffuse, state.terms.specular], terms);
    const result = await compareCanvas(target, `lecture-terms-${view}`);
    assert.ok(result.ok, describeResult(result));
  });
}

test('the Phong specular model (r̂·v̂) draws a different highlight, matching the reference', async () => {
  await loadPreset('lecture');
  const blinn = await readCanvasPixels(page());
  await choose('#specular-model', 'phong');
  const phong = await readCanvasPixels(page());
  assert.ok(differingPixels(blinn, phong) > 200);
  const result = await compareCanvas(target, 'lecture-phong');
  assert.ok(result.ok, describeResult(result));
});

test('the normal-error view: 0° everywhere with the correct N, large angles with M, as the reference says', async () => {
  await loadPreset('normal-error');
  const result = await compareCanvas(target, 'lecture-normal-error');
  assert.ok(result.ok, describeResult(result));
  assert.equal(await page().$eval('#legend', (el) => el.hidden), false, 'the legend is shown');
  const shot = await readCanvasPixels(page());
  const inside = pixelOf(shot, 128, 128);
  const angles = [];
  for (const [x, y] of [[180, 98], [160, 160], [100, 100], [76, 158]]) angles.push((await clickPixel(x, y)).angle);
  assert.ok(Math.max(...angles) > 20, `the naive normals are off by ${angles}° there`);
  await choose('#normal-matrix', 'correct');
  const zero = NORMAL_ERROR_RAMP[0].map(to8bit);
  const correct = await readCanvasPixels(page());
  const reference = renderReference(await page().evaluate(() => window.demo.scene()), { subpixelBits: target.subpixelBits });
  for (let i = 0; i < SIZE * SIZE; i++) {
    if (reference.coverage[i]) assert.deepEqual(Array.from(correct.data.subarray(4 * i, 4 * i + 3)), zero, `pixel ${i}`);
  }
  assert.notDeepEqual(inside.slice(0, 3), [0, 0, 0]);
});

test('the matrices panel shows det M, κ and the decomposition; similarity, mirror and singular notes', async () => {
  await loadPreset('non-uniform-scale'); // S = (1.5, 0.6, 1) turned 30° about z
  const panel = () => page().$eval('#matrices', (el) => el.textContent);
  assert.equal(await page().$eval('#det-m', (el) => el.textContent), '0.900');
  assert.equal(await page().$eval('#condition', (el) => el.textContent), '2.500');
  assert.match(await panel(), /S⁻¹ = diag\(0\.667, 1\.667, 1\.000\)/); // the sliders' order
  assert.doesNotMatch(await panel(), /similarity/i);
  await loadPreset('rotation-only');
  assert.match(await panel(), /A similarity/);
  await loadPreset('mirrored');
  assert.match(await panel(), /mirrors space/);
  await loadPreset('flattened');
  assert.match(await panel(), /M is singular/);
  assert.equal(await page().$eval('#condition', (el) => el.textContent), '∞');
});

test('the matrix-stack scene lists push, pop and both draws, each with the MV it drew with', async () => {
  await loadPreset('matrix-stack');
  const scene = await page().evaluate(() => window.demo.scene());
  assert.deepEqual(scene.objects.map((o) => o.name), ['base', 'arm']);
  const items = await page().$$eval('#stack li', (lis) => lis.map((li) => ({
    text: li.querySelector('code').textContent,
    cells: Array.from(li.querySelectorAll('tbody td'), (td) => Number(td.textContent)),
  })));
  const texts = items.map((i) => i.text);
  assert.equal(texts.filter((t) => t === 'push').length, 2);
  assert.equal(texts.filter((t) => t === 'pop').length, 2);
  for (const object of scene.objects) {
    const item = items.find((i) => i.text.startsWith(`draw ${object.name}`));
    // The table is row by row; the matrix is column-major.
    const rows = [0, 1, 2, 3].flatMap((r) => [0, 1, 2, 3].map((c) => object.modelView[c * 4 + r]));
    item.cells.forEach((v, i) => assert.ok(Math.abs(v - rows[i]) < 1e-3, `${object.name}: ${item.cells} vs ${rows}`));
  }
  await page().click('#show-axes'); // the axes are not part of the reference picture
  await page().evaluate(() => new Promise((r) => { requestAnimationFrame(() => requestAnimationFrame(r)); }));
  assert.equal((await page().evaluate(() => window.demo.get())).view.axes, false);
  const result = await compareCanvas(target, 'lecture-matrix-stack');
  assert.ok(result.ok, describeResult(result));
});

test('"Copy link" copies the address, and that link restores the scene exactly', async () => {
  const context = session.browser;
  await context.overridePermissions(session.url.replace(/\/$/, ''), ['clipboard-read', 'clipboard-write', 'clipboard-sanitized-write']);
  await loadPreset('eye-coordinates');
  await page().evaluate(() => window.demo.set({ camera: { yaw: 33 } }));
  await page().click('xpath/.//button[text()="Copy link"]');
  await page().waitForFunction(() => /copied/.test(document.querySelector('.hint[role="status"]').textContent));
  const link = await page().evaluate(() => navigator.clipboard.readText());
  assert.equal(link, await page().evaluate(() => location.href));
  const state = await page().evaluate(() => window.demo.get());
  const { page: other } = await openPage(session.browser, link);
  try {
    assert.deepEqual(await other.evaluate(() => window.demo.get()), state);
  } finally {
    await other.close();
  }
});

test('every control has a label, and the page fits 1280×720 and a 375-pixel phone screen', async () => {
  const unlabelled = await page().$$eval('input, select, button, canvas', (els) => els
    .filter((el) => !(el.labels?.length || el.getAttribute('aria-label') || el.textContent.trim()))
    .map((el) => el.id || el.outerHTML.slice(0, 60)));
  assert.deepEqual(unlabelled, []);
  for (const [width, height] of [[1280, 720], [375, 667]]) {
    const { page: p } = await openPage(session.browser, `${session.url}#preset=two-lights`);
    try {
      await p.setViewport({ width, height, deviceScaleFactor: 1 });
      // The resize reaches the page in steps: layout, then the ResizeObserver sets the drawing buffer's
      // size, then a frame draws at it. Until the observer has run, the old buffer and the old scene still
      // agree, so wait for all three: the buffer matches the laid-out box, and the scene was drawn at it.
      await p.waitForFunction(() => {
        const canvas = document.getElementById('view');
        const laidOut = Math.max(1, Math.round(canvas.clientWidth * devicePixelRatio));
        const { viewport } = window.demo.scene();
        return canvas.width === laidOut && viewport[0] === canvas.width && viewport[1] === canvas.height;
      });
      const view = await (await p.$('#view')).boundingBox();
      await p.mouse.click(view.x + view.width * 0.35, view.y + view.height * 0.4); // the inspector's tables too
      await p.evaluate(() => window.demo.settled()); // they come with the frame that draws the pixel
      assert.ok((await p.evaluate(() => window.demo.inspected())).hit, 'the click landed on the torus');
      const layout = await p.evaluate(() => {
        const canvas = document.getElementById('view').getBoundingClientRect();
        return { scrollWidth: document.documentElement.scrollWidth, canvas: [canvas.left, canvas.top, canvas.width, canvas.height] };
      });
      assert.ok(layout.scrollWidth <= width, `${width}px: the page is ${layout.scrollWidth}px wide`);
      const [left, top, w, h] = layout.canvas;
      assert.ok(left >= 0 && left + w <= width && top + h <= height, `${width}×${height}: the canvas ${layout.canvas} is not all in view`);
      assert.ok(w >= Math.min(300, width - 40), `${width}px: the canvas is only ${w}px wide`);
    } finally {
      await p.close();
    }
  }
});

test('the normals and axes toggles draw the overlays on the page, and switching them off removes them', async () => {
  const { LINE_COLORS } = await import('../../src/core/colors.js');
  const count = (png, rgb) => {
    const want = rgb.map(to8bit);
    let n = 0;
    for (let i = 0; i < png.data.length; i += 4) {
      if ([0, 1, 2].every((c) => Math.abs(png.data[i + c] - want[c]) <= 2)) n++;
    }
    return n;
  };
  await loadPreset('non-uniform-scale');
  // Let go of a pixel an earlier test inspected: its n̂ arrow is drawn in N·n's colour.
  await page().focus('#view');
  await page().keyboard.press('Escape');
  await page().evaluate(() => window.demo.settled());
  const plain = await readCanvasPixels(page());
  await page().click('#show-normals');
  await page().evaluate(() => window.demo.settled());
  const withNormals = await readCanvasPixels(page());
  assert.equal(count(plain, LINE_COLORS.correct) + count(plain, LINE_COLORS.naive), 0);
  assert.ok(count(withNormals, LINE_COLORS.correct) > 100 && count(withNormals, LINE_COLORS.naive) > 100, 'both sets of normals show');
  await page().click('#show-normals');
  await page().click('#show-axes');
  await page().evaluate(() => window.demo.settled());
  const withAxes = await readCanvasPixels(page());
  assert.equal(count(withAxes, LINE_COLORS.correct), 0, 'the normals are gone');
  assert.ok(count(withAxes, LINE_COLORS.axes[0]) > 20, 'a red x axis shows');
  await page().click('#show-axes');
  await page().evaluate(() => window.demo.settled());
  assert.equal(differingPixels(plain, await readCanvasPixels(page())), 0, 'all overlays off: the plain picture again');
});

test('the equation is typeset (KaTeX output with MathML, no plain-text fallback) and marks the terms that are off', async () => {
  const { ALL_TEX } = await import('../../src/ui/equation-source.js');
  await loadPreset('lecture');
  const shown = () => page().evaluate(() => {
    const root = document.getElementById('equation');
    const lines = [...root.querySelectorAll('.eq-line')];
    return {
      pieces: root.querySelectorAll('.eq-math').length,
      katex: root.querySelectorAll('.eq-math > .katex').length,
      mathml: root.querySelectorAll('.katex math').length,
      fallback: root.querySelectorAll('.eq-fallback').length,
      off: root.querySelectorAll('.eq-disabled').length,
      visibleLines: lines.filter((line) => !line.hidden).map((line) => line.textContent),
    };
  });
  const lit = await shown();
  assert.equal(lit.pieces, ALL_TEX.length);
  assert.deepEqual([lit.katex, lit.mathml, lit.fallback, lit.off], [ALL_TEX.length, ALL_TEX.length, 0, 0]);
  await page().click('#term-specular');
  await page().evaluate(() => window.demo.settled());
  const off = await shown();
  assert.equal(off.off, 3, 'I_s in the sum, and its line for each specular model (one of them hidden)');
  await choose('#specular-model', 'phong');
  await page().evaluate(() => window.demo.settled());
  const phong = await shown();
  // KaTeX's MathML spells r̂ as r^: the Phong line (r̂_i·v̂) shows, the Blinn line (ĥ_i·n̂) does not.
  assert.ok(phong.visibleLines.some((t) => t.includes('r^i⋅v^')), JSON.stringify(phong.visibleLines));
  assert.ok(!phong.visibleLines.some((t) => t.includes('h^i⋅n^')), JSON.stringify(phong.visibleLines));
  assert.notDeepEqual(phong.visibleLines, off.visibleLines, 'the Phong line replaces the Blinn one');
  await page().click('#term-specular');
  await choose('#specular-model', 'blinn');
});

/** The tour's step number, from its counter. */
const stepNumber = (p) => p.evaluate(() => Number(document.getElementById('step-counter').textContent.match(/^Step (\d+)/)[1]));
/** Presses a key and waits for the tour to show step `n` (or for the key's frame, if it should not move). */
async function pressFor(p, key, n) {
  await p.keyboard.press(key);
  await p.waitForFunction((want) => document.getElementById('step-counter').textContent.startsWith(`Step ${want} `), {}, n);
  await p.evaluate(() => window.demo.settled());
}

test('a clicker after a slider dragged with the mouse: PageDown twice steps the tour, the slider keeps its value', async () => {
  const { presetState } = await import('../../src/scene/presets.js');
  const { STEPS } = await import('../../src/scene/tour.js');
  const { page: p, errors } = await openPage(session.browser, `${session.url}#step=5`);
  try {
    await p.$eval('#shininess', (el) => el.scrollIntoView({ block: 'center' }));
    const slider = await (await p.$('#shininess')).boundingBox();
    const y = slider.y + slider.height / 2;
    await p.mouse.move(slider.x + slider.width * 0.8, y);
    await p.mouse.down();
    await p.mouse.move(slider.x + slider.width * 0.6, y, { steps: 5 });
    await p.mouse.up();
    await p.evaluate(() => window.demo.settled());
    assert.equal(await p.evaluate(() => document.activeElement.id), 'shininess', 'the dragged slider has the focus');
    const dragged = (await p.evaluate(() => window.demo.get())).material.shininess;
    assert.notEqual(dragged, presetState(STEPS[4].preset).material.shininess, 'the drag moved the slider');
    await pressFor(p, 'PageDown', 6);
    await pressFor(p, 'PageDown', 7);
    assert.equal(await stepNumber(p), 7);
    assert.deepEqual(await p.evaluate(() => window.demo.get()), presetState(STEPS[6].preset), 'step 7 as its preset has it: no key reached the slider');
    assert.equal(await p.$eval('#step-counter', (el) => el.textContent.includes('(changed)')), false);
    assert.deepEqual(errors, []);
  } finally {
    await p.close();
  }
});

test('a clicker after a finger dragged the picture, a slider still focused from before: PageDown steps the tour', async () => {
  const { page: p, errors } = await openPage(session.browser, `${session.url}#step=8`, {
    before: (page) => page.setViewport({ width: 1280, height: 800, deviceScaleFactor: 1, hasTouch: true }),
  });
  try {
    const state = () => p.evaluate(() => window.demo.get());
    await p.focus('#shininess'); // reached by the keyboard, say; a finger moves no focus
    const view = await (await p.$('#view')).boundingBox();
    const [x, y] = [view.x + view.width / 2, view.y + view.height / 2];
    const yaw = (await state()).camera.yaw;
    await p.touchscreen.touchStart(x, y);
    for (let i = 1; i <= 4; i++) await p.touchscreen.touchMove(x + 20 * i, y);
    await p.touchscreen.touchEnd();
    await p.evaluate(() => window.demo.settled());
    assert.notEqual((await state()).camera.yaw, yaw, 'the finger orbited');
    assert.match(await p.$eval('#step-changes', (el) => el.textContent), /camera moved/);
    assert.equal(await p.evaluate(() => document.activeElement.id), 'shininess', 'the slider still has the focus');
    const shininess = (await state()).material.shininess;
    await pressFor(p, 'PageDown', 9);
    assert.equal((await state()).material.shininess, shininess, 'the slider took no key');
    assert.deepEqual(errors, []);
  } finally {
    await p.close();
  }
});

test('a slider reached by Tab keeps its arrow keys and PageUp/PageDown', async () => {
  const { page: p, errors } = await openPage(session.browser, `${session.url}#step=5`);
  try {
    await p.click('#tour-next'); // a pointer on a button, then the keyboard takes over
    await p.waitForFunction(() => document.getElementById('step-counter').textContent.startsWith('Step 6 '));
    await p.evaluate(() => window.demo.settled());
    // Tab until the shininess slider has the focus, as a keyboard user would.
    for (let i = 0; i < 200 && await p.evaluate(() => document.activeElement?.id) !== 'shininess'; i++) await p.keyboard.press('Tab');
    assert.equal(await p.evaluate(() => document.activeElement.id), 'shininess');
    const s = () => p.evaluate(() => window.demo.get().material.shininess);
    const before = await s();
    await p.keyboard.press('ArrowRight');
    await p.evaluate(() => window.demo.settled());
    const after = await s();
    assert.ok(after > before, `ArrowRight moved the slider: ${before} → ${after}`);
    await p.keyboard.press('PageDown');
    await p.evaluate(() => window.demo.settled());
    assert.notEqual(await s(), after, 'PageDown moved the slider');
    assert.equal(await stepNumber(p), 6, 'and not the tour');
    assert.deepEqual(errors, []);
  } finally {
    await p.close();
  }
});

test('step 6 shows Blinn beside Phong: two split labels, and its caption says which is which', async () => {
  const { page: p, errors } = await openPage(session.browser, `${session.url}#step=5`);
  try {
    await p.click('#tour-next');
    await p.waitForFunction(() => document.getElementById('step-counter').textContent.startsWith('Step 6 '));
    await p.evaluate(() => window.demo.settled());
    const labels = await p.$$eval('.split-label', (els) => els.filter((el) => el.checkVisibility()).map((el) => el.textContent));
    assert.deepEqual(labels, ['Blinn (ĥ·n̂)^s', 'Phong (r̂·v̂)^s']);
    assert.match(await p.$eval('#caption', (el) => el.textContent), /Blinn.*\(left\).*Phong.*\(right\)/);
    assert.equal((await p.evaluate(() => window.demo.scene())).halves.length, 2);
    assert.deepEqual(errors, []);
  } finally {
    await p.close();
  }
});

test('presentation mode: an orbit and a zoom keep the caption and list the change, R resets; a view reset is no change', async () => {
  const { PRESETS, presetState } = await import('../../src/scene/presets.js');
  const { page: p, errors } = await openPage(session.browser, `${session.url}?present#step=8`);
  try {
    const name = 'normals-are-directions';
    const view = await (await p.$('#view')).boundingBox();
    const [x, y] = [view.x + view.width / 2, view.y + view.height / 2];
    await p.mouse.move(x, y);
    await p.mouse.down();
    await p.mouse.move(x + 80, y, { steps: 4 });
    await p.mouse.up();
    await p.mouse.wheel({ deltaY: 200 });
    await p.waitForFunction(() => /zoomed|moved/.test(document.getElementById('step-changes').textContent));
    await p.evaluate(() => window.demo.settled());
    assert.equal(await p.$eval('#caption', (el) => el.textContent), PRESETS[name].caption, 'the caption stays');
    assert.equal(await p.$eval('#step-changes', (el) => el.textContent), 'Changed: camera moved.');
    assert.equal(await p.$eval('#tour-reset', (el) => el.checkVisibility()), true, 'Reset this step, in presentation mode');
    await p.keyboard.press('r');
    await p.waitForFunction(() => !document.getElementById('step-counter').textContent.includes('(changed)'));
    assert.deepEqual(await p.evaluate(() => window.demo.get()), presetState(name));
    assert.equal(await p.$eval('#step-changes', (el) => el.checkVisibility()), false);
    // An orbit, then a double-click: the camera is the step's again, and so is the step.
    await p.mouse.move(x, y);
    await p.mouse.down();
    await p.mouse.move(x - 60, y, { steps: 4 });
    await p.mouse.up();
    await p.waitForFunction(() => document.getElementById('step-counter').textContent.includes('(changed)'));
    await p.mouse.click(x, y, { count: 2 });
    await p.waitForFunction(() => !document.getElementById('step-counter').textContent.includes('(changed)'));
    assert.equal(await p.$eval('#caption', (el) => el.textContent), PRESETS[name].caption);
    assert.deepEqual(errors, []);
  } finally {
    await p.close();
  }
});
