import { test } from 'node:test';
import assert from 'node:assert/strict';
import { PRESETS, presetState } from '../../src/scene/presets.js';
import { decodeHash, encodeHash, MAX_HASH_LENGTH } from '../../src/scene/url.js';
import { STEPS } from '../../src/scene/tour.js';
import { LINK_VERSION } from '../../src/scene/link-format.js';
import { DEFAULT_STATE, diffState, validate } from '../../src/scene/state.js';
import { randomState } from '../support/random-state.js';
import { random } from '../support/random.js';
import { setLanguage } from '../../src/i18n/i18n.js';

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

test('an empty hash is the lecture preset, shown as itself (the tour\'s first step), with no messages', () => {
  assert.deepEqual(decodeHash(''), { state: DEFAULT_STATE, messages: [], preset: 'lecture', base: 'lecture' });
});

test('#step=n opens the tour\'s step n; a bad step says so and opens step 1', () => {
  for (const [i, { preset }] of STEPS.entries()) {
    assert.deepEqual(decodeHash(`#v=${LINK_VERSION}&step=${i + 1}`), { state: presetState(preset), messages: [], preset, base: preset });
  }
  // Without v, a link counts the steps as format 1 did: the tour before the tangent argument and the
  // staged derivation were added (tests/golden/links.json holds every such link).
  assert.equal(decodeHash('#step=13').preset, 'naive-normals');
  assert.equal(decodeHash(`#v=${LINK_VERSION}&step=13`).preset, 'tangent-argument');
  assert.match(decodeHash('#step=22').messages.join('\n'), /\(1 to 21\); loaded step 1 \(a link without v=3 counts the steps as link format 1 did\)/);
  for (const bad of ['0', String(STEPS.length + 1), 'two', '1e1', '-3', '']) {
    const { preset, messages } = decodeHash(`#step=${bad}`);
    assert.equal(preset, STEPS[0].preset, bad);
    assert.match(messages.join('\n'), /URL: step: .* is not a step of the tour \(1 to \d+\); loaded step 1/, bad);
  }
  const both = decodeHash('#preset=mirrored&step=2');
  assert.equal(both.preset, 'mirrored');
  assert.match(both.messages.join('\n'), /step: ignored, since the link names a preset/);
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

test('a link holds only what differs from its preset: an unchanged preset is just #preset=<name>', () => {
  for (const name of Object.keys(PRESETS)) assert.equal(encodeHash(presetState(name), name), `v=3&preset=${name}`);
  const state = validate({ material: { shininess: 10 } }).state;
  assert.equal(encodeHash(state), 'v=3&preset=lecture&state={%22material%22:{%22shininess%22:10}}');
  const decoded = decodeHash(`#${encodeHash(state)}`);
  assert.deepEqual(decoded.state, state);
  assert.equal(decoded.base, 'lecture');
});

test('short links round-trip exactly: every preset with a change, and 100 random states over random presets', () => {
  const names = Object.keys(PRESETS);
  const r = random(7);
  const cases = names.map((name) => [name, validate({ lights: [{ enabled: false }, {}] }, presetState(name)).state]);
  for (let seed = 1; seed <= 100; seed++) cases.push([names[Math.floor(r() * names.length)], randomState(seed)]);
  for (const [base, state] of cases) {
    const hash = encodeHash(state, base);
    const decoded = decodeHash(`#${hash}`);
    assert.deepEqual(decoded.messages, [], hash);
    assert.deepEqual(decoded.state, state, hash);
    // Never longer than the old link, the whole state form-encoded.
    const whole = new URLSearchParams({ state: JSON.stringify(state) }).toString().length;
    assert.ok(hash.length < whole, `${hash.length} characters, the whole state ${whole}`);
  }
});

test('diffState: only the fields that differ, vectors whole, lists entry by entry', () => {
  const base = presetState('two-lights');
  assert.deepEqual(diffState(base, base), {});
  const moved = validate({ lights: [{}, { position: [3, 0, 2.5] }], transform: { scale: [1, 2, 1] } }, base).state;
  assert.deepEqual(diffState(base, moved), { transform: { scale: [1, 2, 1] }, lights: [{}, { position: [3, 0, 2.5] }] });
  const fewer = validate({ lights: [{}] }, base).state;
  assert.deepEqual(diffState(base, fewer), { lights: [{}] });
});

test('a link cut inside a %-escape keeps its preset and says the state was cut off', () => {
  for (const hash of ['#v=1&preset=two-lights&state={%22camera%2', '#v=1&preset=two-lights&state={%22camera%22:%7B%22yaw%', '#preset=two-lights&state={"camera":{"yaw":1},"a":"%E2%80']) {
    const decoded = decodeHash(hash);
    assert.deepEqual([decoded.state, decoded.preset, decoded.base], [presetState('two-lights'), 'two-lights', 'two-lights'], hash);
    assert.equal(decoded.messages.length, 1, hash);
    assert.match(decoded.messages[0], /^URL: state: could not be read: the link was cut off inside it \(it ends in "[%0-9A-F]+"\); showed the 'two-lights' step without it/, hash);
  }
  // A broken escape inside the state, not at its end, is damage rather than a cut: said as such.
  const damaged = decodeHash('#preset=mirrored&state=%ZZ{}');
  assert.deepEqual([damaged.preset, damaged.messages], ['mirrored', [`URL: state: could not be read: "%ZZ" is not a %-escape; showed the 'mirrored' step without it`]]);
  // The other parameters are read even when one is broken: the step number, a known v.
  const cutStep = decodeHash('#v=1&step=7&state=%7B%2');
  assert.equal(cutStep.preset, STEPS[6].preset);
  // A cut inside the JSON keeps the preset too.
  const cutJson = decodeHash('#v=1&preset=two-lights&state={%22camera%22:{%22yaw');
  assert.deepEqual([cutJson.preset, cutJson.messages], ['two-lights', [`URL: state: not valid JSON (was the link cut off?); showed the 'two-lights' step without it`]]);
});

test('a patch that changes nothing leaves the step unchanged: an ignored field says so, no "(changed)"', () => {
  const unknown = decodeHash('#v=1&preset=two-lights&state={"colour":"red"}');
  assert.deepEqual([unknown.state, unknown.preset, unknown.base], [presetState('two-lights'), 'two-lights', 'two-lights']);
  assert.deepEqual(unknown.messages, ["URL: state: unknown field 'colour' ignored"]);
  const own = decodeHash(`#preset=mirrored&state=${JSON.stringify({ transform: { scale: presetState('mirrored').transform.scale } })}`);
  assert.deepEqual([own.preset, own.messages], ['mirrored', []], 'the preset\'s own values');
  // One real change among ignored ones is a changed step.
  assert.equal(decodeHash('#preset=mirrored&state={"colour":"red","shading":"vertex"}').preset, null);
});

test('a link typed or edited by hand reads as a person means it: 1e+3 is a number, %-escapes or not', () => {
  assert.equal(decodeHash('#state={"material":{"shininess":1e+3}}').state.material.shininess, 1000);
  assert.equal(decodeHash('#preset=lecture&state=%7B%22material%22%3A%7B%22shininess%22%3A1e%2B3%7D%7D').state.material.shininess, 1000);
  assert.match(decodeHash('#state=%E0%A4%A').messages.join(), /could not be read/);
  // Elsewhere a + is a space, as form encoding writes one.
  const formEncoded = `#${new URLSearchParams({ state: '{"shading": "vertex", "mesh": {"kind": "cube", "segments": 12}}' })}`;
  assert.ok(formEncoded.includes('+'), formEncoded);
  const decoded = decodeHash(formEncoded);
  assert.deepEqual([decoded.messages, decoded.state.shading, decoded.state.mesh.kind], [[], 'vertex', 'cube']);
  assert.match(decodeHash('#state={"a+b":1}').messages.join(), /unknown field 'a b'/);
});

test('a link\'s messages come in the page\'s language, and back in English after', (t2) => {
  t2.after(() => setLanguage('en'));
  setLanguage('de');
  const german = decodeHash('#v=2&preset=nope&colour=1&state={"material":{"shininess":9999}}').messages;
  assert.deepEqual(german, [
    'URL: Unbekannter Parameter „colour“ ignoriert',
    'URL: preset: unbekanntes Preset „nope“; „lecture“ wurde geladen (Presets: ' + Object.keys(PRESETS).join(', ') + ')',
    'URL: state.material.shininess: 9999 liegt außerhalb von 1 bis 2048; auf 2048 begrenzt',
  ]);
  setLanguage('en');
  const english = decodeHash('#v=2&preset=nope&colour=1&state={"material":{"shininess":9999}}').messages;
  assert.equal(english[0], 'URL: unknown parameter \'colour\' ignored');
  assert.match(english[2], /^URL: state\.material\.shininess: 9999 is outside 1 to 2048; clamped to 2048$/);
});
