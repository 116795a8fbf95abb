import { test } from 'node:test';
import assert from 'node:assert/strict';
import { DEFAULT_PRESET, PRESETS, presetState } from '../../src/scene/presets.js';
import { STEPS, TOUR_SECTIONS, stepOf } from '../../src/scene/tour.js';
import { schemaAt, validate } from '../../src/scene/state.js';
import { describeChanges, stepStatus } from '../../src/ui/step-status.js';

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
  assert.ok(TOUR_SECTIONS.every((s) => s.title && s.steps.length > 0));
});

test('each step has a title, and the values it presents are state paths', () => {
  for (const s of STEPS) {
    assert.ok(s.title.length > 5, s.preset);
    for (const path of s.values) assert.ok(schemaAt(path.split('.')), `${s.preset}: ${path}`);
  }
});

test('the tour\'s hint names keys for a keyboard and only taps, drags and pinches for a touch screen', async () => {
  const { HINT, TOUCH_HINT, hintFor } = await import('../../src/scene/tour.js');
  assert.equal(hintFor(false), HINT());
  assert.match(hintFor(false), /→ or Page Down.*P presents/);
  assert.equal(hintFor(true), TOUCH_HINT());
  assert.match(hintFor(true), /tap the picture/);
  assert.doesNotMatch(hintFor(true), /→|←|Page ?(Down|Up)|\bP\b|\bkeys?\b|click|Enter|Esc/i);
});

const edited = (name, patch) => validate(patch, presetState(name)).state;

test('a changed step keeps its caption and says how it was changed', () => {
  const name = 'normals-are-directions';
  const orbited = stepStatus(edited(name, { camera: { yaw: 40, pitch: -10 } }), null, name);
  assert.equal(orbited.caption, PRESETS[name].caption, 'the caption stays');
  assert.equal(orbited.changed, true);
  assert.deepEqual(orbited.changes, ['camera moved']);
  assert.deepEqual(stepStatus(edited(name, { camera: { distance: 6 } }), null, name).changes, ['camera zoomed']);
  const slid = stepStatus(edited('lecture', { material: { shininess: 12 } }), null, 'lecture');
  assert.deepEqual(slid.changes, ['shininess 64 → 12']);
  assert.equal(slid.caption, PRESETS.lecture.caption);
  assert.deepEqual(describeChanges(presetState('mirrored'), edited('mirrored', { transform: { scale: [1, 1, 1] }, view: { axes: true } })),
    ['scale S (-1, 1, 1) → (1, 1, 1)', 'axes off → on']);
  assert.deepEqual(describeChanges(presetState('lecture'), edited('lecture', { view: { output: 'normal-error' }, lights: [{ diffuse: [1, 0, 0] }, { type: 'point' }] })),
    ['picture lit → normal error', 'light 1 diffuse (0.8, 0.8, 0.8) → (1, 0, 0)', 'light 2 added']);
  const many = describeChanges(presetState('lecture'), edited('lecture', { camera: { yaw: 5 }, material: { shininess: 3 }, globalAmbient: [0, 0, 0], shading: 'vertex' }));
  assert.deepEqual(many, ['camera moved', 'global ambient (0.05, 0.05, 0.05) → (0, 0, 0)', '2 more']);
});

test('the step\'s own state is unchanged, named or not; a named preset is unchanged while it plays', () => {
  for (const s of STEPS) {
    const status = stepStatus(presetState(s.preset), null, s.preset);
    assert.equal(status.changed, false, s.preset);
    assert.deepEqual(status.changes, []);
  }
  const turning = edited('object-space-normals', { transform: { rotate: [-60, 50, 40] } });
  assert.equal(stepStatus(turning, 'object-space-normals', 'object-space-normals').changed, false);
  assert.equal(stepStatus(turning, null, 'object-space-normals').changed, true, 'once the turn is committed');
});

test('what a caption asks for is a button, and doing it is not a change; its button goes back', () => {
  const name = 'translation-only';
  const start = stepStatus(presetState(name), name, name);
  assert.deepEqual(start.actions.map(({ label, on }) => [label, on]), [['Show the normal error', false]]);
  const error = validate(start.actions[0].patch, presetState(name)).state;
  assert.equal(error.view.output, 'normal-error');
  const shown = stepStatus(error, null, name);
  assert.equal(shown.changed, false, 'the step\'s own alternative');
  assert.equal(shown.caption, PRESETS[name].caption);
  assert.deepEqual(shown.actions.map(({ label, on }) => [label, on]), [['Show the lit picture', true]]);
  assert.deepEqual(validate(shown.actions[0].patch, error).state, presetState(name), 'back to the preset');
  // An orbit on top of it is one change, not two.
  assert.deepEqual(stepStatus(validate({ camera: { yaw: 30 } }, error).state, null, name).changes, ['camera moved']);
  // Steps 9 to 11 ask for it.
  for (const preset of ['translation-only', 'rotation-only', 'uniform-scale']) assert.equal(PRESETS[preset].actions?.length, 1, preset);
  assert.ok(STEPS.every((s) => !/in the controls/.test(PRESETS[s.preset].caption)), 'no caption sends the reader to hidden controls');
});
