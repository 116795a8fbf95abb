// The embed protocol without a browser (src/app/embed-messages.js): which messages are requests, what
// each is answered, and the adversarial ones (not objects, script text, prototype keys, NaN, 10 000
// lights, a megabyte, holes, cycles), each leaving a valid state. Also embed mode's URLs and the Embed
// button's snippet (src/ui/embed.js).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import {
  MAX_ID_LENGTH, MAX_REQUEST_SIZE, answerRequest, checkPlainData, readRequest, readyMessage, replyOrigin,
} from '../../src/app/embed-messages.js';
import { MAX_LIGHTS, validate } from '../../src/scene/state.js';
import { presetState } from '../../src/scene/presets.js';
import { encodeHash } from '../../src/scene/url.js';
import { embedSnippet, embedTitle, embedUrl, fullPageUrl, readEmbedQuery } from '../../src/ui/embed.js';
import { setLanguage } from '../../src/i18n/i18n.js';

/** A page's doors over one state, as main.js wires them to the app: set() is window.demo.set's validate(). */
function fakePage(start = presetState('lecture')) {
  const page = {
    state: start,
    sets: 0,
    presets: [],
    steps: [],
    door: {
      set(patch) {
        page.sets++;
        const result = validate(patch, page.state);
        page.state = result.state;
        return Promise.resolve({ messages: result.messages });
      },
      get: () => page.state,
      preset(name) {
        page.presets.push(name);
        page.state = presetState(name);
        return Promise.resolve();
      },
      step(at) {
        page.steps.push(at);
        return Promise.resolve();
      },
      steps: () => 6,
    },
  };
  return page;
}

/** The state is one validate() accepts unchanged, with no holes: a state the page can draw. */
function assertValid(state) {
  const again = validate(structuredClone(state), state);
  assert.deepEqual(again.messages, []);
  assert.deepEqual(again.state, state);
  assert.ok(Object.keys(state.lights).length === state.lights.length, 'no holes in the lights');
}

/** Answers a message as the page would: through a structured clone, as postMessage delivers it. */
const send = (page, data) => answerRequest(structuredClone(data), page.door);

const assertPrototypesClean = () => {
  for (const proto of [Object.prototype, Array.prototype, Function.prototype]) {
    assert.deepEqual(Object.getOwnPropertyNames(proto).filter((k) => /polluted|evil/.test(k)), []);
  }
  assert.equal(({}).polluted, undefined);
  assert.equal(({}).evil, undefined);
};

test('a valid phong:set is merged through validate() and answered with no messages', async () => {
  const page = fakePage();
  const reply = await send(page, { type: 'phong:set', id: 7, patch: { material: { shininess: 8 }, camera: { yaw: 30 } } });
  assert.deepEqual(reply, { type: 'phong:result', id: 7, messages: [] });
  assert.equal(page.state.material.shininess, 8);
  assert.equal(page.state.camera.yaw, 30);
  assertValid(page.state);
  // The reply itself crosses postMessage: plain data.
  assert.deepEqual(structuredClone(reply), reply);
});

test('phong:get answers the state; phong:preset loads a preset; an id is echoed, null when absent', async () => {
  const page = fakePage();
  assert.deepEqual(await send(page, { type: 'phong:get', id: 'a' }), { type: 'phong:state', id: 'a', state: page.state, messages: [] });
  assert.deepEqual(await send(page, { type: 'phong:preset', name: 'two-lights' }), { type: 'phong:result', id: null, messages: [] });
  assert.deepEqual(page.presets, ['two-lights']);
  assert.deepEqual(page.state, presetState('two-lights'));
});

test('phong:step opens a step of the lecture played, by its number; a step it has not is refused', async () => {
  const page = fakePage();
  assert.deepEqual(await send(page, { type: 'phong:step', id: 's', step: 6 }), { type: 'phong:result', id: 's', messages: [] });
  assert.deepEqual(page.steps, [5], 'step 6 is the sixth, 0-based 5');
  assert.deepEqual(await send(page, { type: 'phong:step', step: 7 }),
    { type: 'phong:error', id: null, messages: ['request: step: 7 is not a step of the lecture (1 to 6); nothing changed'] });
  for (const bad of [0, -1, 2.5, '3', null, undefined, Infinity]) {
    const reply = await send(page, { type: 'phong:step', step: bad });
    assert.equal(reply.type, 'phong:error', String(bad));
    assert.match(reply.messages[0], /step: expected a step's number/);
  }
  assert.deepEqual(page.steps, [5], 'no refused request opened a step');
});

test('messages that are not requests are ignored: no reply, nothing done', () => {
  const page = fakePage();
  const ignored = [
    42, 'phong:set', '<img src=x onerror="globalThis.pwned = 1">', null, undefined, true, [], [{ type: 'phong:set', patch: {} }],
    new Map([['type', 'phong:set']]), new Date(0), {}, { type: 42 }, { type: null }, { type: 'reveal:slidechanged' },
    { type: 'PHONG:set', patch: {} }, { kind: 'phong:set' },
    // Our own replies, so two pages (or a page and its echo) never answer each other forever.
    { type: 'phong:result', id: 1, messages: [] }, { type: 'phong:error', messages: [] }, { type: 'phong:state' }, { type: 'phong:ready', protocol: 1 },
    // An inherited type is not the message's own.
    Object.create({ type: 'phong:set', patch: {} }),
  ];
  for (const data of ignored) {
    assert.equal(answerRequest(data, page.door), null, `${String(data?.type ?? data)} is ignored`);
  }
  assert.equal(page.sets, 0);
  assert.equal(globalThis.pwned, undefined);
});

test('a request that is ours but malformed is refused whole with a reply that names the problem', async () => {
  const cases = [
    [{ type: 'phong:set' }, /needs a patch/],
    [{ type: 'phong:set', patch: '<img src=x onerror="globalThis.pwned = 1">' }, /patch: expected an object.*got a string \("<img src=x onerror/],
    [{ type: 'phong:set', patch: 42 }, /patch: expected an object.*got 42/],
    [{ type: 'phong:set', patch: null }, /patch: expected an object.*got null/],
    [{ type: 'phong:set', patch: [{ material: {} }] }, /patch: expected an object.*got a list/],
    [{ type: 'phong:set', patch: new Map() }, /not plain data/],
    [{ type: 'phong:set', patch: { material: new Date(0) } }, /request\.patch\.material: a Date is not plain data/],
    [{ type: 'phong:set', patch: { lights: new Uint8Array(4) } }, /a Uint8Array is not plain data/],
    [{ type: 'phong:eval', patch: {} }, /unknown type "phong:eval"/],
    [{ type: 'phong:preset', name: 'nope' }, /name: expected a preset's name/],
    [{ type: 'phong:preset', name: '__proto__' }, /name: expected a preset's name/],
    [{ type: 'phong:preset', name: 'constructor' }, /name: expected a preset's name/],
    [{ type: 'phong:preset' }, /got undefined/],
    [{ type: 'phong:get', id: { toString: 'x' } }, /id must be a string.*got an object/],
    [{ type: 'phong:get', id: 'x'.repeat(MAX_ID_LENGTH + 1) }, /id must be a string of at most 64/],
    [{ type: 'phong:get', id: NaN }, /id must be .*got NaN/],
  ];
  for (const [data, pattern] of cases) {
    const page = fakePage();
    const reply = await send(page, data);
    assert.equal(reply.type, 'phong:error', JSON.stringify(data));
    assert.equal(reply.messages.length, 1);
    assert.match(reply.messages[0], pattern);
    assert.match(reply.messages[0], /nothing changed|not plain data/);
    assert.ok(reply.id === null || reply.id === data.id);
    assert.equal(page.sets, 0, 'nothing reached the state');
    assert.deepEqual(page.presets, []);
    assertValid(page.state);
  }
  assert.equal(globalThis.pwned, undefined);
});

test('__proto__, constructor and prototype keys pollute nothing and are reported as unknown fields', async () => {
  // JSON.parse (and a structured clone of its result) makes "__proto__" an own key, as a hostile page can.
  const patch = JSON.parse('{"__proto__": {"polluted": true}, "constructor": {"prototype": {"polluted": true}}, "prototype": {"evil": 1},' +
    '"material": {"__proto__": {"shininess": 2}, "constructor": {"prototype": {"evil": 1}}}, "lights": [{"__proto__": {"enabled": false}}]}');
  const page = fakePage();
  const before = page.state;
  const reply = await send(page, { type: 'phong:set', id: 1, patch });
  assert.equal(reply.type, 'phong:result');
  assert.deepEqual(reply.messages, [
    "state: unknown field '__proto__' ignored",
    "state: unknown field 'constructor' ignored",
    "state: unknown field 'prototype' ignored",
    "state.material: unknown field '__proto__' ignored",
    "state.material: unknown field 'constructor' ignored",
    "state.lights[0]: unknown field '__proto__' ignored",
  ]);
  assert.deepEqual(page.state, before, 'nothing changed');
  assertValid(page.state);
  assertPrototypesClean();
  // The same keys on the request itself.
  const request = JSON.parse('{"type": "phong:get", "id": 2, "__proto__": {"polluted": true}, "constructor": 1}');
  const got = await send(page, request);
  assert.deepEqual(got.messages, ["request: unknown field '__proto__' ignored", "request: unknown field 'constructor' ignored"]);
  assertPrototypesClean();
});

test('NaN and ±Infinity (a structured clone carries them) keep the current values, each named', async () => {
  const page = fakePage();
  const before = page.state;
  const reply = await send(page, {
    type: 'phong:set', id: 3,
    patch: {
      material: { shininess: NaN }, camera: { distance: Infinity }, transform: { scale: [1, -Infinity, 1] },
      lights: [{ position: [NaN, 1, 1] }],
    },
  });
  assert.equal(reply.type, 'phong:result');
  assert.deepEqual(reply.messages, [
    'state.transform.scale[1]: expected a number from -4 to 4, got -Infinity; kept 1',
    'state.camera.distance: expected a number from 1.5 to 20, got Infinity; kept 4',
    'state.material.shininess: expected a number from 1 to 2048, got NaN; kept 64',
    'state.lights[0].position[0]: expected a number from -20 to 20, got NaN; kept 1',
  ]);
  assert.deepEqual(page.state, before);
  assertValid(page.state);
});

test('a string of script in a field is only text in a message, and the state keeps its value', async () => {
  const page = fakePage();
  const script = '<img src=x onerror="globalThis.pwned = 1"><script>globalThis.pwned = 2</script>';
  const reply = await send(page, { type: 'phong:set', patch: { mesh: { kind: script }, shading: 'javascript:globalThis.pwned=3' } });
  assert.equal(reply.type, 'phong:result');
  assert.equal(reply.messages.length, 2);
  assert.match(reply.messages[0], /^state\.mesh\.kind: expected one of .* got "<img src=x onerror=.*…"; kept sphere$/);
  assert.match(reply.messages[1], /^state\.shading: expected one of fragment, vertex, got "javascript:/);
  assert.equal(page.state.mesh.kind, 'sphere');
  assert.equal(globalThis.pwned, undefined);
  assertValid(page.state);
});

test('10 000 lights: validate() keeps the first 8; 10 000 whole lights are over the size limit', async () => {
  const page = fakePage();
  const many = Array.from({ length: 10000 }, () => ({}));
  const reply = await send(page, { type: 'phong:set', id: 'lights', patch: { lights: many } });
  assert.equal(reply.type, 'phong:result');
  assert.deepEqual(reply.messages, [`state.lights: at most ${MAX_LIGHTS} entries, got 10000; kept the first ${MAX_LIGHTS}`]);
  assert.equal(page.state.lights.length, MAX_LIGHTS);
  assertValid(page.state);

  const whole = Array.from({ length: 10000 }, () => ({ enabled: true, type: 'point', position: [1, 2, 3], ambient: [0, 0, 0], diffuse: [1, 1, 1], specular: [1, 1, 1] }));
  const refused = await send(page, { type: 'phong:set', id: 'whole', patch: { lights: whole } });
  assert.equal(refused.type, 'phong:error');
  assert.match(refused.messages[0], new RegExp(`larger than the limit of ${MAX_REQUEST_SIZE}`));
  assert.equal(page.sets, 1);
});

test('a 1 MB payload is refused, and measuring it stops at the limit', async () => {
  const page = fakePage();
  const before = page.state;
  for (const patch of [
    { mesh: { kind: 'x'.repeat(1 << 20) } },
    { junk: 'x'.repeat(1 << 20) },
    { globalAmbient: new Array(1 << 20).fill(0) },
    Object.fromEntries(Array.from({ length: 1 << 17 }, (_, i) => [`k${i}`, 0])),
  ]) {
    const reply = await send(page, { type: 'phong:set', id: 'big', patch });
    assert.deepEqual(reply.type, 'phong:error');
    assert.match(reply.messages[0], /^request: larger than the limit of 65536 .*nothing changed$/);
  }
  // Beside the patch too: the whole request is measured.
  const beside = await send(page, { type: 'phong:get', id: 'big', padding: 'x'.repeat(1 << 20) });
  assert.equal(beside.type, 'phong:error');
  assert.equal(page.sets, 0);
  assert.deepEqual(page.state, before);

  // Cheaply: a list's length alone refuses it (no entry is read), and an object's values are read only
  // up to the limit (a proxy counts the reads).
  let reads = 0;
  const huge = new Proxy(Object.fromEntries(Array.from({ length: 200000 }, (_, i) => [`k${i}`, 1])), {
    get: (target, key) => { reads++; return target[key]; },
  });
  assert.match(checkPlainData({ patch: huge }), /larger than the limit/);
  assert.ok(reads <= MAX_REQUEST_SIZE, `${reads} values read`);
  const sparse = new Proxy(new Array(1e9), { get: (target, key) => { if (/^\d+$/.test(String(key))) reads = Infinity; return target[key]; } });
  assert.match(checkPlainData({ patch: { lights: sparse } }), /larger than the limit/);
  assert.ok(Number.isFinite(reads), 'no entry of the long list was read');
});

test('lists with holes (validate() would keep the holes) and self-references are refused', async () => {
  const page = fakePage();
  const sparse = await send(page, { type: 'phong:set', patch: { lights: new Array(3) } });
  assert.equal(sparse.type, 'phong:error');
  assert.match(sparse.messages[0], /^request\.patch\.lights: a list with holes \(entry 2 is missing\)/);
  const holey = [{}, {}];
  delete holey[0];
  assert.match((await send(page, { type: 'phong:set', patch: { lights: holey } })).messages[0], /entry 0 is missing/);

  const cyclic = { material: {} };
  cyclic.material.self = cyclic;
  const cycle = await send(page, { type: 'phong:set', patch: cyclic });
  assert.equal(cycle.type, 'phong:error');
  assert.match(cycle.messages[0], /larger than the limit/);
  assert.equal(page.sets, 0);
  assertValid(page.state);
});

test('a request\'s own unknown fields are reported, and the request is still carried out', async () => {
  const page = fakePage();
  const reply = await send(page, { type: 'phong:set', patch: { camera: { yaw: 10 } }, extra: 1 });
  assert.deepEqual(reply, { type: 'phong:result', id: null, messages: ["request: unknown field 'extra' ignored"] });
  assert.equal(page.state.camera.yaw, 10);
});

test('a page that fails to carry a request out replies with an error', async () => {
  const door = { set: () => Promise.reject(new Error('drawing failed')), get: () => ({}), preset: () => { throw new Error('no'); } };
  assert.deepEqual(await answerRequest({ type: 'phong:set', id: 1, patch: {} }, door),
    { type: 'phong:error', id: 1, messages: ['request: the page could not carry it out (drawing failed)'] });
  assert.equal((await answerRequest({ type: 'phong:preset', id: 2, name: 'lecture' }, door)).type, 'phong:error');
});

test('checkPlainData accepts the page\'s own states and patches', () => {
  assert.equal(checkPlainData(presetState('two-lights')), null);
  assert.equal(checkPlainData({ type: 'phong:set', patch: { lights: Array.from({ length: 8 }, () => presetState('lecture').lights[0]) } }), null);
  assert.equal(checkPlainData(Object.assign(Object.create(null), { a: 1 })), null, 'a null-prototype object is plain');
  assert.equal(checkPlainData({ a: undefined, b: null, c: [true, 'x', 1n] }), null, 'leaves validate() reports');
});

test('replies go to the asking window\'s origin; an opaque origin (file://, a sandbox) can only be named *', () => {
  assert.equal(replyOrigin('https://slides.example.edu'), 'https://slides.example.edu');
  assert.equal(replyOrigin('http://127.0.0.1:5173'), 'http://127.0.0.1:5173');
  assert.equal(replyOrigin('null'), '*');
  assert.deepEqual(readyMessage(), { type: 'phong:ready', protocol: 1 });
  assert.equal(readRequest(readyMessage()).kind, 'ignore');
});

test('?embed: on, with at most one panel; an unknown value is a message and no panel', () => {
  assert.deepEqual(readEmbedQuery(''), { on: false, panel: null, messages: [] });
  assert.deepEqual(readEmbedQuery('?size=256'), { on: false, panel: null, messages: [] });
  assert.deepEqual(readEmbedQuery('?embed'), { on: true, panel: null, messages: [] });
  assert.deepEqual(readEmbedQuery('?embed='), { on: true, panel: null, messages: [] });
  for (const panel of ['inspector', 'matrices', 'equation']) {
    assert.deepEqual(readEmbedQuery(`?present&embed=${panel}`), { on: true, panel, messages: [] });
  }
  const bad = readEmbedQuery('?embed=%3Cscript%3E');
  assert.equal(bad.on, true);
  assert.equal(bad.panel, null);
  assert.deepEqual(bad.messages, ['URL: embed: expected nothing or one of inspector, matrices, equation, got "<script>"; showing the picture and its caption only']);
  assert.equal(readEmbedQuery('?embed=__proto__').panel, null);
});

test('the full page\'s URL drops only embed; the embed\'s URL drops size and present; both keep the hash', () => {
  // A hash as the page writes it (src/scene/url.js): JSON with its quotes percent-encoded.
  const hash = `#${encodeHash(validate({ material: { shininess: 10 } }, presetState('lecture')).state, 'lecture')}`;
  assert.equal(hash, '#v=3&preset=lecture&state={%22material%22:{%22shininess%22:10}}');
  assert.equal(fullPageUrl(`http://h.test/sub/?embed=inspector${hash}`), `http://h.test/sub/${hash}`);
  assert.equal(fullPageUrl(`http://h.test/?size=256&embed&present${hash}`), `http://h.test/?size=256&present${hash}`);
  assert.equal(fullPageUrl('http://h.test/index.html?embed'), 'http://h.test/index.html');
  assert.equal(embedUrl(`http://h.test/sub/?size=256&present${hash}`), `http://h.test/sub/?embed${hash}`);
  assert.equal(embedUrl('http://h.test/#preset=two-lights', 'matrices'), 'http://h.test/?embed=matrices#preset=two-lights');
});

test('the Embed snippet is one iframe of 640×360 with the embed URL, a title, lazy loading and no border', () => {
  const href = `http://h.test/sub/?present#${encodeHash(validate({ camera: { yaw: 30 } }, presetState('two-lights')).state, 'two-lights')}`;
  const snippet = embedSnippet(href, embedTitle('two-lights'));
  assert.equal(snippet, '<iframe src="http://h.test/sub/?embed#v=3&amp;preset=two-lights&amp;state={%22camera%22:{%22yaw%22:30}}" ' +
    'width="640" height="360" title="Phong lighting and the normal matrix: The sum over lights" loading="lazy" style="border:0"></iframe>');
  const src = /src="([^"]*)"/.exec(snippet)[1].replace(/&amp;/g, '&');
  assert.equal(src, embedUrl(href));
  assert.equal(embedSnippet('http://h.test/#preset=lecture', 'a "quoted" <b>title</b> & more'),
    '<iframe src="http://h.test/?embed#preset=lecture" width="640" height="360" title="a &quot;quoted&quot; &lt;b&gt;title&lt;/b&gt; &amp; more" loading="lazy" style="border:0"></iframe>');
  assert.equal(embedTitle('no-such-preset'), 'Phong lighting and the normal matrix');
});

test('a reply\'s words are in the page\'s language; its type and the field names stay as the protocol has them', async (t2) => {
  t2.after(() => setLanguage('en'));
  setLanguage('es');
  const page = fakePage();
  const refused = await send(page, { type: 'phong:step', id: 'a', step: 99 });
  assert.deepEqual(refused, { type: 'phong:error', id: 'a', messages: ['request: step: 99 no es un paso de la clase (del 1 al 6); no se cambió nada'] });
  const odd = await send(page, { type: 'phong:get', id: 1, colour: 'red' });
  assert.equal(odd.type, 'phong:state');
  assert.deepEqual(odd.messages, ['request: campo desconocido «colour», ignorado']);
  setLanguage('en');
  assert.deepEqual((await send(page, { type: 'phong:get', id: 1, colour: 'red' })).messages, ['request: unknown field \'colour\' ignored']);
});
