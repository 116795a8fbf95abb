// The split view: the scene builder's two halves, the pixel → half mapping, the reference renderer's
// side-by-side picture, and view.split in the state and the link.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { buildScene } from '../../src/scene/scene.js';
import { SPLIT_KINDS, halfAt, splitLabels } from '../../src/scene/split.js';
import { setLanguage } from '../../src/i18n/i18n.js';
import { validate } from '../../src/scene/state.js';
import { PRESETS, presetState } from '../../src/scene/presets.js';
import { decodeHash, encodeHash } from '../../src/scene/url.js';
import { renderReference } from '../../src/reference/rasterizer.js';

// Written out here, not taken from split.js: what each pairing's halves must draw, left then right.
const PAIRINGS = {
  'normal-matrix': [{ view: { normalMatrix: 'correct' } }, { view: { normalMatrix: 'naive' } }, 'N = (M⁻¹)ᵀ', 'M (naive)'],
  shading: [{ shading: 'fragment' }, { shading: 'vertex' }, 'per fragment', 'per vertex (Gouraud)'],
  specular: [{ specularModel: 'blinn' }, { specularModel: 'phong' }, 'Blinn (ĥ·n̂)^s', 'Phong (r̂·v̂)^s'],
  output: [{ view: { output: 'shaded' } }, { view: { output: 'normal-error' } }, 'lit', 'normal error θ'],
  'object-space': [{ view: { normalMatrix: 'correct' } }, { view: { normalMatrix: 'object' } }, 'N = (M⁻¹)ᵀ', 'object space (no N)'],
};
// A stretched sphere lit with the naive M, per vertex, Phong, in the error view: each pairing changes one of these.
const BASE = { transform: { scale: [1.5, 0.6, 1] }, view: { normalMatrix: 'naive', output: 'normal-error' }, shading: 'vertex', specularModel: 'phong' };
const state = (patch) => {
  const { state: s, messages } = validate(patch, validate(BASE).state);
  assert.deepEqual(messages, []);
  return s;
};

test('the split view is off by default: no halves, and every preset but four keeps one picture', () => {
  assert.equal(validate({}).state.view.split, 'none');
  assert.equal(buildScene(validate({}).state, [512, 512]).halves, null);
  const split = Object.keys(PRESETS).filter((name) => presetState(name).view.split !== 'none');
  assert.deepEqual(split.sort(), ['naive-normals', 'object-space-normals', 'per-vertex', 'phong-specular']);
  assert.equal(presetState('naive-normals').view.split, 'normal-matrix');
  assert.equal(presetState('per-vertex').view.split, 'shading');
  assert.equal(presetState('phong-specular').view.split, 'specular', 'Blinn beside Phong');
  assert.equal(presetState('object-space-normals').view.split, 'object-space', 'N beside object-space normals');
});

for (const [split, [left, right, leftLabel, rightLabel]] of Object.entries(PAIRINGS)) {
  test(`split ${split}: each half is the single-view scene of its setting in its half of the viewport`, () => {
    const scene = buildScene(state({ view: { split } }), [512, 512]);
    assert.equal(scene.halves.length, 2);
    const [l, r] = scene.halves;
    assert.deepEqual([l.side, l.label, l.origin, r.side, r.label, r.origin], ['left', leftLabel, [0, 0], 'right', rightLabel, [256, 0]]);
    const single = (patch, origin) => ({ ...buildScene(state({ ...patch, view: { ...patch.view, split: 'none' } }), [256, 512]), viewportOrigin: origin });
    assert.deepEqual(l.scene, single(left, [0, 0]));
    assert.deepEqual(r.scene, single(right, [256, 0]));
    const setting = ({ view, shading, specularModel }) => ({ view, shading, specularModel });
    assert.notDeepEqual(setting(l.scene), setting(r.scene), 'the halves differ in the setting');
    assert.equal(l.scene.halves, null, 'a half is one view');
  });
}

test('an odd width gives the left half floor(width / 2) columns and the right the rest', () => {
  const { halves } = buildScene(state({ view: { split: 'specular' } }), [101, 60]);
  assert.deepEqual(halves.map((h) => [h.origin, h.scene.viewport]), [[[0, 0], [50, 60]], [[50, 0], [51, 60]]]);
});

test('a half, taller than wide, keeps the 45° field across its width: the object is as wide in it as the full view is tall', () => {
  const full = buildScene(validate({}).state, [512, 512]).projection;
  const half = buildScene(validate({ view: { split: 'shading' } }).state, [512, 512]).halves[0].scene.projection;
  assert.equal(half[0], full[5], 'x scale of the half = y scale of the square view');
  assert.equal(half[5], Math.fround(full[5] / 2), 'y scale halved: twice the height in view');
});

test('a drawing-buffer column belongs to the half it lies in, counted from the half\'s own left edge', () => {
  const { halves } = buildScene(state({ view: { split: 'normal-matrix' } }), [512, 512]);
  const where = (x) => { const at = halfAt(halves, x); return at && [at.half.side, at.x]; };
  assert.deepEqual([0, 255, 256, 511].map(where), [['left', 0], ['left', 255], ['right', 0], ['right', 255]]);
  assert.equal(where(-1), null);
  assert.equal(where(512), null);
});

test('the reference renderer draws a split scene as its two halves side by side', () => {
  const scene = buildScene(state({ view: { split: 'normal-matrix', output: 'shaded' } }), [48, 40]);
  const whole = renderReference(scene);
  for (const { origin, scene: half } of scene.halves) {
    const alone = renderReference(half);
    for (let y = 0; y < 40; y++) {
      const row = (image, x0, w) => Array.from(image.rgba.subarray(4 * (y * image.width + x0), 4 * (y * image.width + x0 + w)));
      assert.deepEqual(row(whole, origin[0], 24), row(alone, 0, 24), `row ${y} of the half at ${origin[0]}`);
    }
  }
  assert.notDeepEqual(whole.rgba.subarray(0, whole.rgba.length / 2), whole.rgba.subarray(whole.rgba.length / 2));
  // The right half's triangles are numbered after the left's: never continuous across the seam.
  const ids = (x0) => new Set(Array.from({ length: 40 * 24 }, (_, i) => whole.triangle[Math.floor(i / 24) * 48 + x0 + (i % 24)])
    .filter((t) => t >= 0));
  const left = ids(0), right = ids(24);
  assert.ok(left.size > 0 && right.size > 0);
  assert.ok([...right].every((t) => !left.has(t)));
});

test('view.split takes its pairings, keeps the old value for anything else, and round-trips through the link', () => {
  assert.deepEqual(SPLIT_KINDS, ['none', 'normal-matrix', 'shading', 'specular', 'output', 'object-space']);
  const { state: bad, messages } = validate({ view: { split: 'halves' } });
  assert.equal(bad.view.split, 'none');
  assert.match(messages[0], /state\.view\.split: expected one of none, normal-matrix, shading, specular, output, object-space/);
  for (const split of SPLIT_KINDS) {
    const s = validate({ view: { split } }).state;
    assert.deepEqual(decodeHash(`#${encodeHash(s, 'lecture')}`).state, s, split);
  }
  assert.equal(encodeHash(presetState('naive-normals'), 'naive-normals'), 'v=3&preset=naive-normals');
});

test('a label in words is read in the page\'s language; a formula\'s is the same in all', (t2) => {
  t2.after(() => setLanguage('en'));
  const state = presetState('naive-normals');
  setLanguage('es');
  assert.deepEqual(splitLabels(state), ['N = (M⁻¹)ᵀ', 'M (ingenua)']);
  setLanguage('de');
  assert.deepEqual(splitLabels({ ...state, view: { ...state.view, split: 'shading' } }), ['pro Fragment', 'pro Vertex (Gouraud)']);
  setLanguage('en');
  assert.deepEqual(splitLabels(state), ['N = (M⁻¹)ᵀ', 'M (naive)']);
});
