// Links that last: the golden links decode to their recorded states; the presets are as each link
// format defined them; a retuned preset keeps old links' scenes; schema migrations carry an old link
// to today's schema; versions from the future or nowhere get messages. Pictures: tests/browser/golden-links.test.js.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { PRESETS, presetState } from '../../src/scene/presets.js';
import { validate } from '../../src/scene/state.js';
import { decodeHash, encodeHash } from '../../src/scene/url.js';
import { LINKS, LINK_VERSION, MIGRATIONS, migrate, presetAt, readVersion } from '../../src/scene/link-format.js';
import { randomState } from '../support/random-state.js';

const golden = JSON.parse(readFileSync(new URL('../golden/links.json', import.meta.url), 'utf8'));
const goldenPresets = JSON.parse(readFileSync(new URL('../golden/presets.json', import.meta.url), 'utf8'));

/** The link format a hash was written in (1 without v). */
const formatOf = (hash) => Number(new URLSearchParams(hash.slice(1)).get('v') ?? 1);

test('every golden link decodes to its recorded state, preset and base, with no messages', () => {
  assert.ok(golden.links.length >= 40, 'the golden file is there');
  for (const link of golden.links) {
    const decoded = decodeHash(link.hash);
    assert.deepEqual(decoded.messages, [], link.name);
    if (link.follows === 'preset') {
      // A preset's name alone opens that step as it is today.
      const name = new URLSearchParams(link.hash.slice(1)).get('preset');
      assert.deepEqual(decoded.state, presetState(name), link.name);
      assert.equal(decoded.preset, name, link.name);
    } else if (link.follows === 'step') {
      // A step's number opens the step it opened when the link was written (recorded as its preset), as it is today.
      assert.deepEqual(decoded.state, presetState(link.preset), link.name);
      assert.equal(decoded.preset, link.preset, link.name);
    } else {
      // A recorded state in today's shape: a field added since, whose default keeps the old meaning (the
      // canvas' background, which follows the page's theme), takes its default; no recorded field changes.
      assert.deepEqual(decoded.state, validate(migrate(link.state, formatOf(link.hash)).raw).state, link.name);
      assert.equal(decoded.preset, link.preset, link.name);
      assert.equal(decoded.base, link.base, link.name);
    }
  }
});

test('the golden links hold one link per preset as written today, unversioned links, custom scenes and the short form', () => {
  const hashes = golden.links.map((l) => l.hash);
  for (const name of Object.keys(PRESETS)) {
    assert.ok(hashes.includes(`#preset=${name}`), `${name} by its name`);
    // In the first format that had the preset (format 1 for every preset format 1 knew).
    const since = Math.min(...Object.keys(goldenPresets.versions).map(Number).filter((k) => name in goldenPresets.versions[k]));
    assert.ok(hashes.some((h) => h.startsWith(`#v=${since}&preset=${name}&state=`)), `${name} changed, in the short form (what differs from it)`);
  }
  // Every step of the tour as format 1 numbered it, without v, and today's numbering under v=3.
  const steps = golden.links.filter((l) => l.follows === 'step').map((l) => l.hash);
  for (let n = 1; n <= 21; n++) assert.ok(steps.includes(`#step=${n}`), `#step=${n}`);
  for (let n = 1; n <= 23; n++) assert.ok(steps.includes(`#v=3&step=${n}`), `#v=3&step=${n}`);
  assert.ok(hashes.filter((h) => !h.includes('v=')).length >= 24, 'links from before v');
  assert.ok(hashes.some((h) => h.startsWith('#state=')), 'a patch over the default preset');
  assert.ok(golden.links.filter((l) => l.image).every((l) => /^golden-links\/\d\d-[\w-]+$/.test(l.image)), 'each changed link has its picture');
});

test('every preset is as each link format defined it, or keeps that definition for old links', () => {
  // Retune a preset (or change a default) in place and this goes red: that is a new link format, with the
  // old definition kept in RETIRED_PRESETS (src/scene/link-format.js) and a version added to tests/golden/presets.json.
  const versions = Object.keys(goldenPresets.versions).map(Number);
  assert.deepEqual(versions, Array.from({ length: LINK_VERSION }, (_, i) => i + 1), 'a snapshot for every link format');
  for (const version of versions) {
    const snapshot = goldenPresets.versions[version];
    assert.deepEqual(Object.keys(snapshot).sort(), Object.keys(PRESETS).sort().filter((n) => n in snapshot).sort());
    for (const [name, state] of Object.entries(snapshot)) {
      if (!Object.hasOwn(PRESETS, name)) continue; // a preset removed since: its links open the default (a message says so)
      assert.deepEqual(validate(presetAt(name, version)).state, validate(migrate(state, version).raw).state,
        `preset ${name} is not what link format ${version} defined: a changed preset is a new link format (see src/scene/link-format.js)`);
    }
  }
});

/** A copy of the page with one more link format: `presets` today's definitions, the rest from the real table. */
const pageVersion = ({ version, presetState: presets = LINKS.presetState, retired = {}, migrations }) => ({
  ...LINKS, version, presetState: presets, retired, migrations,
});
const identity = (raw) => ({ raw, messages: [] });

test('a retuned preset: links written before keep their scene; links written after get the new one', () => {
  // The page retunes 'mirrored' (its shininess 64 → 200) in link format 2, and keeps format 1's definition.
  const retuned = (name) => (name === 'mirrored' ? validate({ material: { shininess: 200 } }, presetState('mirrored')).state : presetState(name));
  const next = pageVersion({ version: 2, presetState: retuned, retired: { 1: { mirrored: presetState('mirrored') } }, migrations: [identity] });
  const edit = { camera: { yaw: 20 } };

  const before = validate(edit, presetState('mirrored')).state;
  // Written by a format-1 page whose mirrored is today's.
  const oldLink = `#${encodeHash(before, 'mirrored', pageVersion({ version: 1, migrations: [] }))}`;
  assert.match(oldLink, /^#v=1&preset=mirrored&state=/);
  const reopened = decodeHash(oldLink, next);
  assert.deepEqual(reopened.messages, []);
  assert.deepEqual(reopened.state, before, 'the old link still shows the old scene');
  assert.equal(reopened.state.material.shininess, 64);

  const after = validate(edit, retuned('mirrored')).state;
  const newLink = `#${encodeHash(after, 'mirrored', next)}`;
  assert.match(newLink, /^#v=2&preset=mirrored&state=/);
  assert.deepEqual(decodeHash(newLink, next).state, after, 'a new link shows the retuned scene');
  assert.equal(decodeHash(newLink, next).state.material.shininess, 200);
  // A preset's name alone is the point of the lecture: it shows the improved version.
  assert.deepEqual(decodeHash('#preset=mirrored', next).state, retuned('mirrored'));
  assert.deepEqual(decodeHash('#v=1&preset=mirrored', next).state, retuned('mirrored'));
  // The unversioned form of the old link is format 1 too.
  assert.deepEqual(decodeHash(oldLink.replace('v=1&', ''), next).state, before);

  // Without the kept definition, the same old link would silently show the new scene: the mechanism is what holds it.
  const forgetful = pageVersion({ version: 2, presetState: retuned, retired: {}, migrations: [identity] });
  assert.notDeepEqual(decodeHash(oldLink, forgetful).state, before);
});

/**
 * A made-up schema history for the migration tests (the page has one format so far): format 1 called s
 * `material.exponent` and had a `view.wireframe` switch that format 2 dropped; format 3 counts the camera's
 * distance in tenths (`camera.tenths`), which today's schema calls `camera.distance` in units.
 */
const toFormat2 = (raw) => {
  const messages = [];
  const out = structuredClone(raw ?? {});
  if (out.material && 'exponent' in out.material) {
    out.material.shininess = out.material.exponent;
    delete out.material.exponent;
  }
  if (out.view && 'wireframe' in out.view) {
    delete out.view.wireframe;
    messages.push('state.view.wireframe: no longer exists; ignored');
  }
  return { raw: out, messages };
};
const toFormat3 = (raw) => {
  const out = structuredClone(raw ?? {});
  if (out.camera && 'tenths' in out.camera) {
    out.camera.distance = out.camera.tenths / 10;
    delete out.camera.tenths;
  }
  return { raw: out, messages: [] };
};

test('a schema step: a format-1 link opens under format 2 with the same scene, and a removed field is named', () => {
  const two = pageVersion({ version: 2, migrations: [toFormat2] });
  const link = `#v=1&preset=lecture&${new URLSearchParams({ state: JSON.stringify({ material: { exponent: 9 }, view: { wireframe: true } }) })}`;
  const { state, messages } = decodeHash(link, two);
  assert.equal(state.material.shininess, 9);
  assert.deepEqual(messages, ['URL: state.view.wireframe: no longer exists; ignored (link format 2)']);
  // The same fields in a format-2 link are not migrated: they are unknown there, and said so.
  const { messages: unknown } = decodeHash(link.replace('v=1', 'v=2'), two);
  assert.match(unknown.join('\n'), /unknown field 'exponent' ignored/);
  assert.match(unknown.join('\n'), /unknown field 'wireframe' ignored/);
});

test('format 1 under format 3: the migrations run in order, each once', () => {
  const three = pageVersion({ version: 3, migrations: [toFormat2, toFormat3] });
  const patch = { material: { exponent: 9 }, camera: { tenths: 45 } };
  const { state, messages } = decodeHash(`#v=1&${new URLSearchParams({ state: JSON.stringify(patch) })}`, three);
  assert.deepEqual(messages, []);
  assert.equal(state.material.shininess, 9);
  assert.equal(state.camera.distance, 4.5);
  assert.equal(decodeHash(`#v=2&${new URLSearchParams({ state: JSON.stringify({ camera: { tenths: 45 } }) })}`, three).state.camera.distance, 4.5);
  // A retired preset is migrated too: format 1's definition, in format 3's shape.
  const kept = pageVersion({ version: 3, migrations: [toFormat2, toFormat3], retired: { 1: { lecture: { material: { exponent: 7 } } } } });
  assert.equal(presetAt('lecture', 1, kept).material.shininess, 7);
  assert.equal(presetAt('lecture', 2, kept).material.shininess, 64);
});

/** The page's real migrations, each with examples: a schema step without a test here goes red. */
const MIGRATION_EXAMPLES = {
  // Format 2 retuned presets only: a format-1 patch is a format-2 patch.
  1: [
    { before: { material: { shininess: 9 }, view: { split: 'specular' } }, after: { material: { shininess: 9 }, view: { split: 'specular' } } },
    { before: {}, after: {} },
  ],
  // Format 3 renumbered the tour only: a format-2 patch is a format-3 patch.
  2: [
    { before: { camera: { yaw: 20 }, lights: [{}, { type: 'point' }] }, after: { camera: { yaw: 20 }, lights: [{}, { type: 'point' }] } },
    { before: {}, after: {} },
  ],
};

test('every real schema step has its migration and its examples', () => {
  assert.equal(MIGRATIONS.length, LINK_VERSION - 1, 'one migration per step between link formats');
  for (let k = 1; k < LINK_VERSION; k++) {
    const examples = MIGRATION_EXAMPLES[k];
    assert.ok(examples?.length, `link format ${k} → ${k + 1} has examples in MIGRATION_EXAMPLES`);
    for (const { before, after, messages = [] } of examples) {
      assert.deepEqual(MIGRATIONS[k - 1](before), { raw: after, messages });
    }
  }
});

test('a link from a newer page, or with a v that is no version, gets a message and the closest scene', () => {
  const newer = decodeHash(`#v=999&preset=mirrored&${new URLSearchParams({ state: JSON.stringify({ material: { shininess: 9 }, glow: 1 }) })}`);
  assert.match(newer.messages[0], /this link was made with a newer version of the page \(link format 999; this page reads up to 3\)/);
  assert.match(newer.messages.join('\n'), /unknown field 'glow' ignored/);
  assert.equal(newer.state.material.shininess, 9, 'what this page knows of it');
  assert.equal(newer.state.mesh.kind, 'letter-f');
  const cases = [
    ['#v=abc&preset=mirrored', /v: "abc" is not a link format version/],
    ['#v=-1&preset=mirrored', /v: "-1" is not a link format version/],
    ['#v=0&preset=mirrored', /v: "0" is not a link format version/],
    ['#v=1.5&preset=mirrored', /v: "1.5" is not a link format version/],
    ['#v=&preset=mirrored', /v: "" is not a link format version/],
    ['#v=1&v=2&preset=mirrored', /v: given 2 times \("1", "2"\); used the first/],
  ];
  for (const [hash, message] of cases) {
    const { state, messages } = decodeHash(hash);
    assert.equal(messages.length, 1, `${hash}: ${messages}`);
    assert.match(messages[0], message, hash);
    assert.deepEqual(state, presetState('mirrored'), hash);
  }
  for (const hash of ['#v=1&preset=mirrored', '#preset=mirrored', '#v=01&preset=mirrored']) assert.deepEqual(decodeHash(hash).messages, [], hash);
  assert.deepEqual(readVersion([]), { version: 1, messages: [] }, 'no v: format 1');
  assert.match(decodeHash('#v=1&preset=mirrored&preset=lecture').messages.join(''), /preset: given more than once; used the first/);
});

test('every link the page writes names its format, and reads back exactly', () => {
  for (let i = 0; i < 200; i++) {
    const state = randomState(1500 + i);
    const base = Object.keys(PRESETS)[i % Object.keys(PRESETS).length];
    const hash = encodeHash(state, base);
    assert.ok(hash.startsWith(`v=${LINK_VERSION}&preset=${base}`), hash.slice(0, 40));
    assert.deepEqual(decodeHash(`#${hash}`).state, JSON.parse(JSON.stringify(state))); // JSON has no −0
  }
});

test('format 2 retuned phong-specular and object-space-normals: their format-1 links keep the single picture', () => {
  for (const name of ['phong-specular', 'object-space-normals']) {
    const old = decodeHash(`#v=1&preset=${name}&state={"camera":{"yaw":20}}`);
    assert.deepEqual(old.messages, [], name);
    assert.equal(old.state.view.split, 'none', `${name}: a format-1 link opens the scene it was written for`);
    assert.equal(decodeHash(`#preset=${name}&state={"camera":{"yaw":20}}`).state.view.split, 'none', `${name}, unversioned`);
    const today = decodeHash(`#v=2&preset=${name}&state={"camera":{"yaw":20}}`);
    assert.notEqual(today.state.view.split, 'none', `${name}: a format-2 link is today's split view`);
    assert.notEqual(decodeHash(`#preset=${name}`).state.view.split, 'none', `${name} by its name: the step today`);
  }
});
