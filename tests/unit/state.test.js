import { test } from 'node:test';
import assert from 'node:assert/strict';
import { DEFAULT_STATE, LIGHT_SCHEMA, MAX_LIGHTS, checkTyped, patchAt, schemaAt, validate } from '../../src/scene/state.js';

test('the defaults are valid and validate an empty patch to themselves', () => {
  const { state, messages } = validate({});
  assert.deepEqual(messages, []);
  assert.deepEqual(state, DEFAULT_STATE);
  assert.deepEqual(validate(structuredClone(DEFAULT_STATE)).messages, []);
});

test('a patch changes only what it names and returns a fresh object', () => {
  const { state } = validate({ material: { shininess: 8 } });
  assert.equal(state.material.shininess, 8);
  assert.deepEqual(state.material.diffuse, DEFAULT_STATE.material.diffuse);
  state.material.diffuse[0] = 0.5;
  assert.notEqual(DEFAULT_STATE.material.diffuse[0], 0.5);
});

test('a value of the wrong type keeps the current value and names the field', () => {
  const { state, messages } = validate({ material: { shininess: 'shiny' }, shading: 42, terms: { specular: 'yes' } });
  assert.equal(state.material.shininess, DEFAULT_STATE.material.shininess);
  assert.equal(state.shading, 'fragment');
  assert.equal(state.terms.specular, true);
  assert.equal(messages.length, 3);
  assert.match(messages[0], /state\.material\.shininess/);
  assert.match(messages.join('\n'), /state\.shading: expected one of fragment, vertex/);
  assert.match(messages.join('\n'), /state\.terms\.specular/);
});

test('NaN and Infinity are rejected; out-of-range numbers are clamped', () => {
  const { state, messages } = validate({
    transform: { scale: [NaN, Infinity, 99] },
    material: { shininess: 0 },
    mesh: { segments: 2 },
  });
  assert.deepEqual(state.transform.scale, [1, 1, 4]);
  assert.equal(state.material.shininess, 1);
  assert.equal(state.mesh.segments, 3);
  assert.match(messages.join('\n'), /scale\[0\]: expected a number.*got NaN/);
  assert.match(messages.join('\n'), /scale\[1\].*got Infinity/);
  assert.match(messages.join('\n'), /scale\[2\]: 99 is outside -4 to 4; clamped to 4/);
});

test('a segment count is a whole number', () => {
  const { state, messages } = validate({ mesh: { segments: 31.6 } });
  assert.equal(state.mesh.segments, 32);
  assert.match(messages[0], /rounded to 32/);
});

test('unknown fields are ignored with a message, and cannot reach the state', () => {
  const patch = JSON.parse('{"__proto__": {"polluted": 1}, "mesh": {"colour": "red"}, "extra": 1}');
  const { state, messages } = validate(patch);
  assert.equal(state.polluted, undefined);
  assert.equal({}.polluted, undefined);
  assert.equal('extra' in state, false);
  assert.match(messages.join('\n'), /unknown field '__proto__'/);
  assert.match(messages.join('\n'), /state\.mesh: unknown field 'colour'/);
});

test('lights: new entries start from the defaults; more than 8 are cut', () => {
  const { state } = validate({ lights: [{}, { type: 'point' }] });
  assert.equal(state.lights.length, 2);
  assert.equal(state.lights[1].type, 'point');
  assert.deepEqual(state.lights[1].diffuse, DEFAULT_STATE.lights[0].diffuse);
  const many = validate({ lights: Array.from({ length: 12 }, () => ({})) });
  assert.equal(many.state.lights.length, MAX_LIGHTS);
  assert.match(many.messages[0], /at most 8 entries, got 12/);
});

test('vectors of the wrong length, and garbage of every shape, never throw', () => {
  const { state, messages } = validate({ globalAmbient: [1, 2], transform: { translate: 'left' } });
  assert.deepEqual(state.globalAmbient, DEFAULT_STATE.globalAmbient);
  assert.equal(messages.length, 2);
  for (const junk of [null, undefined, 7, 'x', [], [1, 2], true, { lights: 'many' }, { lights: [null, 5] }, { material: [] }]) {
    const result = validate(junk);
    assert.ok(result.state.lights.length >= 0);
    assert.deepEqual(validate(result.state).messages, [], 'whatever comes out is valid');
  }
});

test('the number of messages is bounded', () => {
  const patch = Object.fromEntries(Array.from({ length: 500 }, (_, i) => [`k${i}`, i]));
  const { messages } = validate(patch);
  assert.ok(messages.length <= 21);
  assert.match(messages.at(-1), /and 480 more problems/);
});

test('schemaAt finds a field, a light\'s field and a vector component, and nothing else', () => {
  assert.deepEqual([schemaAt(['mesh', 'segments']).min, schemaAt(['mesh', 'segments']).max], [3, 512]);
  assert.equal(schemaAt(['lights', 7, 'type']).type, 'enum');
  assert.equal(schemaAt(['type'], LIGHT_SCHEMA), schemaAt(['lights', 0, 'type']));
  assert.deepEqual(schemaAt(['transform', 'scale', 2]), { type: 'number', min: -4, max: 4, default: 1, integer: false });
  for (const path of [['mesh', 'colour'], ['lights', 8], ['lights', 'x'], ['transform', 'scale', 3], ['shading', 0], ['__proto__']]) {
    assert.equal(schemaAt(path), undefined, JSON.stringify(path));
  }
});

test('patchAt: a vector component sends the whole vector', () => {
  const base = validate({ transform: { scale: [1.5, 0.6, 1] } }).state;
  const patch = patchAt(base, ['transform', 'scale', 1], 2);
  assert.deepEqual(patch, { transform: { scale: [1.5, 2, 1] } });
  assert.deepEqual(base.transform.scale, [1.5, 0.6, 1], 'the state is not changed');
  const { state, messages } = validate(patch, base);
  assert.deepEqual(messages, []);
  assert.deepEqual(state.transform.scale, [1.5, 2, 1]);
});

test('patchAt: one light\'s field lists every light, so the others stay as they are', () => {
  const base = validate({ lights: [{ type: 'point' }, { position: [0, 3, 0] }, { diffuse: [1, 0, 0] }] }).state;
  const patch = patchAt(base, ['lights', 2, 'enabled'], false);
  assert.deepEqual(patch, { lights: [{}, {}, { enabled: false }] });
  const { state, messages } = validate(patch, base);
  assert.deepEqual(messages, []);
  assert.equal(state.lights.length, 3);
  assert.equal(state.lights[2].enabled, false);
  assert.deepEqual(state.lights.slice(0, 2), base.lights.slice(0, 2));
  assert.deepEqual({ ...state.lights[2], enabled: true }, base.lights[2]);
  // A light's vector component: the list, then the whole vector.
  assert.deepEqual(patchAt(base, ['lights', 1, 'position', 0], -2), { lights: [{}, { position: [-2, 3, 0] }, {}] });
});

test('patchAt: a top-level enum, and the value is left for validate() to check', () => {
  assert.deepEqual(patchAt(DEFAULT_STATE, ['specularModel'], 'phong'), { specularModel: 'phong' });
  const { state, messages } = validate(patchAt(DEFAULT_STATE, ['material', 'shininess'], 4096), DEFAULT_STATE);
  assert.equal(state.material.shininess, 2048);
  assert.deepEqual(messages, ['state.material.shininess: 4096 is outside 1 to 2048; clamped to 2048']);
  assert.throws(() => patchAt(DEFAULT_STATE, ['material', 'gloss'], 1), /no field at \["material","gloss"\]/);
});

test('a list with holes (new Array(2), from demo.set or a structured clone) gets valid entries and a message per hole', () => {
  const { state, messages } = validate({ lights: new Array(2) });
  assert.equal(state.lights.length, 2);
  assert.ok(state.lights.every((light) => light && typeof light.enabled === 'boolean'), 'no hole is kept');
  assert.equal(validate(state).messages.length, 0, 'the result is a valid state');
  assert.equal(messages.length, 2, messages.join('; '));
  assert.match(messages[0], /lights\[0\]/);
});

test('a control\'s door words its messages as the lecture does, one per typed value; the path doors keep the path', async () => {
  const { controlLabel } = await import('../../src/ui/control-table.js');
  const words = { name: (path) => controlLabel(path) };
  const typed = (path, value) => validate(patchAt(DEFAULT_STATE, path, value), DEFAULT_STATE, words).messages;
  assert.deepEqual(typed(['globalAmbient', 0], -5), ['g_a (global ambient), red: −5 is outside 0…1; set to 0']);
  assert.deepEqual(typed(['transform', 'scale', 2], 9), ['scale S, z: 9 is outside −4…4; set to 4']);
  assert.deepEqual(typed(['material', 'shininess'], 'abc'), ['s (shininess): "abc" is not a number from 1 to 2048; kept 64. Type digits, with a dot for decimals (1.5).']);
  assert.deepEqual(typed(['material', 'shininess'], Infinity), ['s (shininess): Infinity is not a number from 1 to 2048; kept 64']);
  assert.deepEqual(typed(['mesh', 'segments'], 12.5), ['segments: 12.5 is not a whole number; rounded to 13']);
  // The same value from a link or demo.set names the field's path, for the link's writer.
  assert.deepEqual(validate({ globalAmbient: [-5, 0.05, 0.05] }).messages, ['state.globalAmbient[0]: -5 is outside 0 to 1; clamped to 0']);
  // A colour's intensity is one number: out of range, one message, not one per channel.
  assert.deepEqual(checkTyped({ min: 0, max: 1 }, -5, 0.7, 'g_a (global ambient), intensity'),
    { value: 0, messages: ['g_a (global ambient), intensity: −5 is outside 0…1; set to 0'] });
  assert.deepEqual(checkTyped({ min: 0, max: 1 }, '1,5,3', 0.7, 'm_d (diffuse), intensity'),
    { value: 0.7, messages: ['m_d (diffuse), intensity: "1,5,3" is not a number from 0 to 1; kept 0.7. Type digits, with a dot for decimals (1.5).'] });
});
