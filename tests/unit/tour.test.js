import { test } from 'node:test';
import assert from 'node:assert/strict';
import { DEFAULT_PRESET, PRESETS } from '../../src/scene/presets.js';
import { SECTIONS, STEPS, stepOf } from '../../src/scene/tour.js';
import { schemaAt } from '../../src/scene/state.js';

test('the tour shows every preset exactly once, starting with the default one', () => {
  assert.deepEqual(STEPS.map((s) => s.preset).sort(), Object.keys(PRESETS).sort());
  assert.equal(new Set(STEPS.map((s) => s.preset)).size, STEPS.length);
  assert.equal(STEPS[0].preset, DEFAULT_PRESET, 'the bare URL opens step 1');
  assert.equal(stepOf('mirrored'), STEPS.findIndex((s) => s.preset === 'mirrored'));
  assert.equal(stepOf('no-such-preset'), -1);
  assert.equal(stepOf(null), -1);
});

test('the tour follows the lecture: terms, lights, normals under each transform, eye space, shading', () => {
  const order = ['lecture', 'two-lights', 'normals-are-directions', 'translation-only', 'rotation-only', 'uniform-scale',
    'non-uniform-scale', 'naive-normals', 'rotate-scale-rotate', 'mirrored', 'flattened', 'eye-coordinates', 'matrix-stack', 'per-vertex'];
  const at = order.map(stepOf);
  assert.deepEqual([...at].sort((a, b) => a - b), at, `steps ${at}`);
  assert.ok(SECTIONS.every((s) => s.title && s.steps.length > 0));
});

test('each step has a title, and the values it presents are state paths', () => {
  for (const s of STEPS) {
    assert.ok(s.title.length > 5, s.preset);
    for (const path of s.values) assert.ok(schemaAt(path.split('.')), `${s.preset}: ${path}`);
  }
});

test('the tour\'s hint names keys for a keyboard and only taps, drags and pinches for a touch screen', async () => {
  const { HINT, TOUCH_HINT, hintFor } = await import('../../src/scene/tour.js');
  assert.equal(hintFor(false), HINT);
  assert.match(hintFor(false), /→ or Page Down.*P presents/);
  assert.equal(hintFor(true), TOUCH_HINT);
  assert.match(hintFor(true), /tap the picture/);
  assert.doesNotMatch(hintFor(true), /→|←|Page ?(Down|Up)|\bP\b|\bkeys?\b|click|Enter|Esc/i);
});
