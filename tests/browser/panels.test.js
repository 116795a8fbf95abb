// The panels say what the page does: the matrices panel shows the factors the sliders set (M = R1·S·R2,
// the SVD only for the arm scene), a singular M's cofactor N and the derivation with the inverse in the
// right order; the equation names the normal used, where it is evaluated, and the error view's angle.
// No preset leaves "null", "undefined" or "NaN" on the page.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { mat3, mat4 } from 'gl-matrix';
import { openPage, startSession } from './harness.js';
import { PRESETS } from '../../src/scene/presets.js';
import { random } from '../support/random.js';

let session;
let page;
before(async () => {
  session = await startSession();
  ({ page } = await openPage(session.browser, `${session.url}?size=256`));
});
after(async () => { await session?.close(); });

const settled = () => page.evaluate(() => window.demo.settled());
const set = async (patch) => {
  const { messages } = await page.evaluate((p) => window.demo.set(p), patch);
  assert.deepEqual(messages, [], JSON.stringify(patch));
  await settled();
};
const loadPreset = async (name) => {
  await page.select('#preset', name);
  await page.waitForFunction((n) => document.getElementById('preset').value === n, {}, name);
  await settled();
};

/** Each matrix table of the matrices panel by its label, as rows of numbers. */
const tables = () => page.$$eval('#matrices table.matrix', (els) => Object.fromEntries(els.map((el) => [
  el.getAttribute('aria-label'),
  Array.from(el.querySelectorAll('tbody tr'), (tr) => Array.from(tr.querySelectorAll('td'), (td) => Number(td.textContent))),
])));
/** A column-major 3×3 as rows. */
const rows = (m) => [0, 1, 2].map((r) => [0, 1, 2].map((c) => m[3 * c + r]));
const multiply = (a, b) => a.map((row) => [0, 1, 2].map((j) => row.reduce((sum, x, k) => sum + x * b[k][j], 0)));
const transpose = (a) => [0, 1, 2].map((i) => [0, 1, 2].map((j) => a[j][i]));
const identity = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
function assertNear(actual, expected, tolerance, message) {
  assert.ok(actual.length === expected.length, `${message}: ${actual.length} rows`);
  actual.forEach((row, i) => row.forEach((x, j) => {
    assert.ok(Math.abs(x - expected[i][j]) <= tolerance, `${message}: [${i}][${j}] ${x} vs ${expected[i][j]}\n${JSON.stringify(actual)}\n${JSON.stringify(expected)}`);
  }));
}
/** Rx·Ry·Rz for degrees, built here from gl-matrix's elementary rotations (as rows). */
function rotationXYZ([x, y, z]) {
  const r = (f, deg) => mat3.fromMat4([], f(mat4.create(), (deg * Math.PI) / 180));
  const m = mat3.multiply([], mat3.multiply([], r(mat4.fromXRotation, x), r(mat4.fromYRotation, y)), r(mat4.fromZRotation, z));
  return rows(m);
}
/** No "null", "undefined" or "NaN" in the page's text (a missing value printed as text). */
async function assertNoPlaceholders(label) {
  const text = await page.evaluate(() => document.body.innerText);
  const found = text.match(/.{0,40}\b(null|undefined|NaN)\b.{0,40}/);
  assert.equal(found, null, `${label}: ${found?.[0]}`);
}
/** Half a unit in the last shown place: the panel prints 3 decimals. */
const SHOWN = 5e-4;

test('no preset leaves "null", "undefined" or "NaN" on the page, with every panel open and a pixel inspected', async () => {
  await page.evaluate(() => { for (const d of document.querySelectorAll('details')) d.open = true; });
  for (const name of Object.keys(PRESETS)) {
    await loadPreset(name);
    const box = await (await page.$('#view')).boundingBox();
    await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
    await settled();
    await assertNoPlaceholders(`preset ${name}`);
  }
});

test('flattened (scale z = 0): the panel shows the cofactor N the renderer uses and why it still works', async () => {
  await loadPreset('flattened');
  await assertNoPlaceholders('flattened');
  const shown = await tables();
  const object = (await page.evaluate(() => window.demo.scene())).objects[0];
  assert.ok(shown['normal matrix'], `no N among ${Object.keys(shown)}`);
  assertNear(shown['normal matrix'], rows(object.correctNormalMatrix), SHOWN, 'N as uploaded');
  assertNear(shown['normal matrix'], rows(object.normalMatrix), SHOWN, 'the N the lighting uses');
  const note = await page.$eval('#singular-note', (el) => el.textContent);
  assert.match(note, /M is singular/);
  assert.match(note, /\(M⁻¹\)ᵀ·det M/, 'the cofactor matrix is (M⁻¹)ᵀ·det M where M is invertible');
  assert.match(note, /cof\(S\) = .* = diag\(0\.000, 0\.000, 1\.000\)/);
  assert.match(note, /R1's third column, the flattened surface's one normal/);
  assert.deepEqual(shown.S, [[1, 0, 0], [0, 1, 0], [0, 0, 0]], 'S = diag(the scale sliders)');
  assert.equal(await page.$('#derivation'), null, 'no S⁻¹ to derive with');
});

test('random R·S·R₂ from the sliders: the panel shows the sliders\' own factors, and R1·S·R2 = M', async () => {
  const rand = random(12);
  const angle = () => Math.round(360 * rand() - 180);
  for (let i = 0; i < 8; i++) {
    const rotate = [angle(), angle(), angle()];
    const preRotate = [angle(), angle(), angle()];
    const scale = [0, 1, 2].map(() => (rand() < 0.3 ? -1 : 1) * Math.round(50 + 250 * rand()) / 100); // ±[0.5, 3]
    const camera = { yaw: angle() / 2, pitch: angle() / 4 };
    await set({ transform: { rotate, scale, preRotate }, camera });
    const label = JSON.stringify({ rotate, scale, preRotate, camera });
    const shown = await tables();
    const scene = await page.evaluate(() => window.demo.scene());
    assert.deepEqual(shown.S, [[scale[0], 0, 0], [0, scale[1], 0], [0, 0, scale[2]]], `${label}: S`);
    assertNear(shown.R2, rotationXYZ(preRotate), SHOWN, `${label}: R2 = the preRotate sliders`);
    const V = rows(mat3.fromMat4([], scene.viewMatrix));
    assertNear(shown.R1, multiply(V, rotationXYZ(rotate)), SHOWN, `${label}: R1 = V·R`);
    // Each shown entry is off by up to SHOWN, and S multiplies R1's error.
    const bound = SHOWN + 6 * SHOWN * Math.max(...scale.map(Math.abs));
    assertNear(multiply(multiply(shown.R1, shown.S), shown.R2), shown.M, bound, `${label}: R1·S·R2 = M`);
    assertNear(shown['R1 times S inverse times R2'], shown['normal matrix'], 2 * SHOWN, `${label}: R1·S⁻¹·R2 = (M⁻¹)ᵀ`);
    const source = await page.$eval('#factors-source', (el) => el.textContent);
    assert.match(source, /from the sliders/);
    assert.ok(source.includes(`S = diag(${scale.map((s) => s.toFixed(3)).join(', ')})`), `${label}: ${source}`);
  }
});

test('the derivation inverts in the right order: M⁻¹ = R2⁻¹·S⁻¹·R1⁻¹, so N = R1·S⁻¹·R2', async () => {
  await loadPreset('rotate-scale-rotate');
  const text = await page.$eval('#derivation', (el) => el.textContent);
  assert.match(text, /M = R1 · S · R2/);
  assert.match(text, /M⁻¹ = R2⁻¹ · S⁻¹ · R1⁻¹ = R2ᵀ · S⁻¹ · R1ᵀ/);
  assert.match(text, /N = \(M⁻¹\)ᵀ = \(R1ᵀ\)ᵀ · \(S⁻¹\)ᵀ · \(R2ᵀ\)ᵀ = R1 · S⁻¹ · R2/);
  assert.doesNotMatch(text, /M⁻¹ = R1⁻¹ · S⁻¹/, 'the lecture\'s order is only quoted as the slide\'s');
  assert.ok(text.indexOf('M⁻¹ = R2⁻¹') < text.indexOf('N = (M⁻¹)ᵀ'), 'M⁻¹ first, then N');
});

test('the arm scene shows an SVD, its factors in the object\'s own axes: R1·S·R2 = M, rotations, S of the stack', async () => {
  await loadPreset('matrix-stack');
  const expected = { base: [0.9, 0.2, 0.9], arm: [0.25, 0.8, 0.25] }; // the stack's scale() of each
  for (const [index, name] of ['base', 'arm'].entries()) {
    await page.select('#matrices-object', String(index));
    await page.waitForFunction(() => document.querySelector('#matrices table[aria-label="R1"]'));
    const shown = await tables();
    assert.match(await page.$eval('#factors-source', (el) => el.textContent), /singular value decomposition/, name);
    for (const R of ['R1', 'R2']) assertNear(multiply(shown[R], transpose(shown[R])), identity, 4 * SHOWN, `${name}: ${R}·${R}ᵀ = I`);
    assert.deepEqual(shown.S.map((row, i) => row[i]), expected[name], `${name}: S`);
    assertNear(multiply(multiply(shown.R1, shown.S), shown.R2), shown.M, 7 * SHOWN, `${name}: R1·S·R2 = M`);
  }
  await page.select('#matrices-object', '0');
});

/**
 * The visible lines of the equation, each as its formulas' MathML text (KaTeX's; no TeX source, no
 * white space), words and badges; whether it is dimmed; and what is highlighted.
 */
const equation = () => page.evaluate(() => {
  const root = document.getElementById('equation');
  const visible = (el) => el.offsetParent !== null;
  // A term's line fades in 0.15 s: finish its transitions to read the colour it settles at. Dimmed is
  // the muted colour instead of the equation's own.
  const dimmed = (el) => {
    for (const animation of el.getAnimations()) animation.finish();
    return getComputedStyle(el).color !== getComputedStyle(root).color;
  };
  const text = (el) => (el.classList.contains('eq-math') ? el.querySelector('semantics > :first-child')?.textContent ?? el.textContent : el.textContent);
  return {
    lines: [...root.querySelectorAll('.eq-line')].filter(visible).map((line) => ({
      text: [...line.querySelectorAll('.eq-math, .eq-words, .eq-badge')].filter(visible).map(text).join(' ').replace(/[\u2061\s]+/g, ''),
      dimmed: dimmed(line),
    })),
    highlighted: [...root.querySelectorAll('.eq-on')].filter(visible).length,
    note: [...root.querySelectorAll('.eq-idle-note')].filter(visible).map((el) => el.textContent).join(''),
  };
});

test('the equation says what is drawn: the normal used, per fragment or per vertex, and the error view\'s angle', async () => {
  await loadPreset('lecture');
  const normalLine = {
    correct: /^n\^=normalize\(Nnobject\),N=\(M−1\)T,/,
    naive: /^n\^=normalize\(Mnobject\),.*wrongforanon-uniformscale.*wrong$/,
    object: /^n\^=normalize\(nobject\).*untransformed$/,
  };
  for (const normalMatrix of ['correct', 'naive', 'object']) {
    for (const shading of ['fragment', 'vertex']) {
      for (const output of ['shaded', 'normal-error']) {
        await set({ shading, view: { normalMatrix, output } });
        const label = `${normalMatrix}, ${shading}, ${output}`;
        const { lines, highlighted, note } = await equation();
        const texts = lines.map((l) => l.text);
        const all = JSON.stringify(texts, null, 1);
        const normals = texts.filter((t) => t.startsWith('n^='));
        assert.equal(normals.length, 1, `${label}: one n̂ line ${all}`);
        assert.match(normals[0], normalLine[normalMatrix], label);
        const where = texts.filter((t) => /^Evaluatedper(fragment|vertex)/.test(t));
        const angle = texts.filter((t) => t.startsWith('θ=arccos(n^used⋅n^correct)'));
        const lighting = lines.filter((l) => /^I(=clamp|a=|d=|s=)/.test(l.text));
        assert.equal(lighting.length, 4, `${label}: I and its three terms ${all}`);
        if (output === 'shaded') {
          assert.deepEqual(where.length, 1, `${label}: ${all}`);
          assert.match(where[0], shading === 'fragment' ? /^Evaluatedperfragment\(Phongshading\).*n̂isnormalizedagain/ : /^Evaluatedpervertex\(Gouraudshading\).*coloursareinterpolated/, label);
          assert.deepEqual(angle, [], `${label}: no angle line`);
          assert.equal(highlighted, 3 + 3, `${label}: the three terms are highlighted, in the sum and on their lines`);
          assert.ok(lighting.every((l) => !l.dimmed), `${label}: nothing dimmed`);
          assert.equal(note, '');
        } else {
          assert.deepEqual(where, [], `${label}: the error view is per fragment whatever the shading ${all}`);
          assert.equal(angle.length, 1, `${label}: ${all}`);
          assert.match(angle[0], /betweenthenormalthepagewouldlightwith.*andthecorrectNn/, label);
          assert.match(angle[0], /colourrampfrom0°to90°:thepictureisanangle,notlighting/, label);
          assert.equal(highlighted, 0, `${label}: no lighting term highlighted`);
          assert.ok(lighting.every((l) => l.dimmed), `${label}: the lighting is dimmed`);
          assert.match(note, /Not evaluated in the normal-error view/, label);
        }
      }
    }
  }
  await loadPreset('lecture');
});

test('presenting, the equation keeps its formulas and the words inside one (M = upper-left 3×3 of MV), not its prose', async () => {
  await loadPreset('lecture');
  await page.click('#present');
  await page.waitForFunction(() => document.documentElement.classList.contains('presenting'));
  try {
    await settled();
    const texts = (await equation()).lines.map((l) => l.text);
    const all = JSON.stringify(texts, null, 1);
    assert.equal(texts.filter((t) => t.startsWith('n^=')).length, 1, all);
    assert.match(texts.find((t) => t.startsWith('n^=')) ?? '', /^n\^=normalize\(Nnobject\),N=\(M−1\)T,M=upper-left3×3ofMV$/, all);
    assert.deepEqual(texts.filter((t) => /^Evaluatedper/.test(t)), [], `the shading's prose is the caption's to say ${all}`);
    assert.ok(texts.every((t) => !t.includes('forapointlight')), `the light direction's words are not shown ${all}`);
  } finally {
    await page.keyboard.press('Escape');
    await page.waitForFunction(() => !document.documentElement.classList.contains('presenting'));
    await settled();
  }
});
