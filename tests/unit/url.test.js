import { test } from 'node:test';
import assert from 'node:assert/strict';
import { PRESETS, presetState } from '../../src/scene/presets.js';
import { decodeHash, encodeHash, MAX_HASH_LENGTH } from '../../src/scene/url.js';
import { DEFAULT_STATE } from '../../src/scene/state.js';

test('the lecture asks for these presets, and each is a valid state', () => {
  for (const name of ['lecture', 'non-uniform-scale', 'high-shininess', 'ambient-only', 'mirrored', 'flattened', 'two-lights']) {
    assert.ok(Object.hasOwn(PRESETS, name), name);
  }
  for (const name of Object.keys(PRESETS)) {
    assert.ok(PRESETS[name].caption.length > 20, `${name} has a caption`);
    presetState(name); // throws if the preset does not validate cleanly
  }
  assert.deepEqual(presetState('lecture'), DEFAULT_STATE);
});

test('every preset survives encode → decode exactly', () => {
  for (const name of Object.keys(PRESETS)) {
    const state = presetState(name);
    const decoded = decodeHash(`#${encodeHash(state)}`);
    assert.deepEqual(decoded.messages, [], name);
    assert.deepEqual(decoded.state, state, name);
  }
});

test('#preset=name loads the preset; a state patch over it is a custom scene', () => {
  const plain = decodeHash('#preset=mirrored');
  assert.equal(plain.preset, 'mirrored');
  assert.deepEqual(plain.state, presetState('mirrored'));
  const patched = decodeHash(`#preset=mirrored&${new URLSearchParams({ state: '{"shading":"vertex"}' })}`);
  assert.equal(patched.preset, null);
  assert.equal(patched.state.shading, 'vertex');
  assert.deepEqual(patched.state.transform, presetState('mirrored').transform);
});

test('an empty hash is the lecture preset with no messages', () => {
  assert.deepEqual(decodeHash(''), { state: DEFAULT_STATE, messages: [], preset: null });
});

test('bad URLs fall back with a message that names the problem', () => {
  const cases = [
    ['#preset=teapot', /unknown preset "teapot"/],
    ['#state=%7Bnot json', /state: not valid JSON/],
    ['#colour=red', /unknown parameter 'colour'/],
    [`#${new URLSearchParams({ state: '{"material":{"shininess":"NaN"}}' })}`, /URL: state\.material\.shininess: expected a number/],
    [`#${new URLSearchParams({ state: '{"material":{"shininess":1e9}}' })}`, /clamped to 2048/],
    [`#state=${'x'.repeat(MAX_HASH_LENGTH + 1)}`, /over the limit of 16384/],
  ];
  for (const [hash, pattern] of cases) {
    const { state, messages } = decodeHash(hash);
    assert.match(messages.join('\n'), pattern, hash.slice(0, 60));
    assert.ok(state.lights.length >= 1, 'a sane scene is still there');
  }
});

test('the encoded hash of the lecture preset is short enough to share', () => {
  assert.ok(encodeHash(DEFAULT_STATE).length < 1200, `${encodeHash(DEFAULT_STATE).length} characters`);
});
