// The key on the picture lists exactly what a frame's overlays are, and the axes' letters sit at the
// axes' tips as the scene's own V and P project them.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { axisLabels, keyEntries } from '../../src/scene/overlay-key.js';
import { buildScene } from '../../src/scene/scene.js';
import { validate } from '../../src/scene/state.js';

const scene = (patch) => buildScene(validate(patch).state, [400, 400]);
const ids = (entries) => entries.map((e) => e.id);

test('no overlay, no key; each overlay its own entries; arrows only when drawn', () => {
  assert.deepEqual(keyEntries(scene({})), []);
  assert.deepEqual(ids(keyEntries(scene({ view: { normals: true } }))), ['normals-correct', 'normals-naive']);
  assert.deepEqual(ids(keyEntries(scene({ view: { axes: true } }))), ['axes-object', 'axes-world', 'axes-eye']);
  const two = scene({ view: { lights: true }, lights: [{}, { enabled: true }, { enabled: false }] });
  assert.deepEqual(ids(keyEntries(two)), ['light-1', 'light-2'], 'the enabled lights only');
  const arrows = [{ origin: [0, 0, -3], direction: [0, 0, 1] }];
  assert.deepEqual(ids(keyEntries(scene({}), arrows)), ['arrows']);
  assert.deepEqual(ids(keyEntries(scene({}), [])), []);
  // The split view draws its halves' overlays: the key follows them.
  assert.deepEqual(ids(keyEntries(scene({ view: { split: 'normal-matrix', normals: true } }))), ['normals-correct', 'normals-naive']);
});

test('with the tangent argument on, the key names its four lines in the theme\'s colours instead of the arrows', () => {
  const arrows = [{ origin: [0, 0, -3], direction: [0, 0, 1] }];
  const dark = keyEntries(scene({ view: { tangents: true } }), arrows);
  assert.deepEqual(ids(dark), ['tangents']);
  assert.deepEqual(dark[0].swatches.map((s) => s.name), ['M·t', 'M·n', 'N·n', '⊥']);
  // The same colours the colour test checks for 3:1 on each background: the dark theme's white ⊥, the light's near-black.
  assert.deepEqual(dark[0].swatches[3].color, [1, 1, 1]);
  const light = keyEntries(scene({ view: { tangents: true }, background: 'light' }), arrows);
  assert.deepEqual(light[0].swatches[3].color, [0.12, 0.12, 0.12]);
  assert.deepEqual(ids(keyEntries(scene({ view: { tangents: true } }), null)), [], 'no point, no lines, no key');
});

test('the world\'s X sits just past its tip, V·(1.68, 0, 0) projected by P; the object\'s letters are lower case', () => {
  const s = scene({ view: { axes: true }, camera: { yaw: 50, pitch: 20 } });
  const labels = axisLabels(s);
  assert.deepEqual(labels.map((l) => l.text).sort(), ['X', 'Y', 'Z', 'x', 'x', 'y', 'y', 'z', 'z'].sort());
  const V = s.viewMatrix;
  const P = s.projection;
  const eye = [0, 1, 2, 3].map((r) => V[r] * 1.68 + V[12 + r]);
  const clip = [0, 1, 3].map((r) => P[r] * eye[0] + P[4 + r] * eye[1] + P[8 + r] * eye[2] + P[12 + r] * eye[3]);
  const X = labels.find((l) => l.text === 'X');
  assert.ok(Math.abs(X.left - (clip[0] / clip[2] + 1) / 2) < 1e-6 && Math.abs(X.top - (1 - clip[1] / clip[2]) / 2) < 1e-6, `${X.left}, ${X.top}`);
  assert.equal(X.set, 'world');
  assert.deepEqual(axisLabels(scene({})), [], 'no axes, no letters');
  assert.equal(axisLabels(scene({ scene: 'arm', view: { axes: true } })).length, 12, 'the world\'s, the base\'s, the arm\'s and the eye\'s');
  for (const l of axisLabels(scene({ view: { axes: true }, camera: { yaw: 90, distance: 2 } }))) {
    assert.ok(l.left >= 0 && l.left <= 1 && l.top >= 0 && l.top <= 1, `${l.text} at ${l.left}, ${l.top}: inside the picture`);
  }
});
