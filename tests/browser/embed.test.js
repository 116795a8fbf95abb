// Embed mode in real iframes (tests/browser/fixtures/embed-host.html holds them): at 320×240, 640×360 and
// 1280×720 (and two tall frames) only the picture, the caption, the chosen panel and the link to the
// full page are rendered, with no scrollbars, and the picture equals the float64 reference at its size;
// the host drives the scene with postMessage (src/app/embed-messages.js), and every adversarial message
// leaves a valid state, runs nothing and pollutes nothing; the Embed button copies a snippet that opens
// the same scene. Every wait is for a state (a frame's ready message, a reply, a drawn frame).
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { axeScan } from './axe.js';
import { inRenderer, openPage, readCanvasPixels, startSession } from './harness.js';
import { compareImage, describeResult } from './oracle.js';
import { validate } from '../../src/scene/state.js';
import { PRESETS } from '../../src/scene/presets.js';

const HOST = 'tests/browser/fixtures/embed-host.html';
const WIDE = ['320x240', '640x360', '1280x720'];
/** What each ?embed value shows besides the canvas and the caption. */
const PANEL_SELECTOR = { '': null, inspector: '#inspector-panel', matrices: '#matrices-panel', equation: 'section.equation' };

let session;
before(async () => { session = await startSession(); });
after(async () => {
  await host?.close(); // the protocol tests' host page, below
  await session?.close();
});

/**
 * Opens the host page with its frames and waits until each frame said it is ready and drew at its
 * laid-out size.
 * @returns {Promise<{page, errors: string[], frame: (name: string) => import('puppeteer').Frame, close: () => Promise<void>}>}
 */
async function openHost(query = '') {
  const { page, errors } = await openPage(session.browser, `${session.url}${HOST}${query}`, {
    wait: false, before: (p) => p.setViewport({ width: 1400, height: 1100, deviceScaleFactor: 1 }),
  });
  await page.waitForFunction(() => window.ready.length === document.querySelectorAll('iframe').length);
  const frame = (name) => page.frames().find((f) => f.name() === name);
  for (const f of page.frames().filter((f) => f !== page.mainFrame())) await drawnAtSize(f);
  return { page, errors, frame, close: () => page.close() };
}

/** Waits for a frame's drawing buffer to follow the canvas' box and a frame drawn at it, then the panels. */
async function drawnAtSize(frame) {
  await frame.waitForFunction(() => {
    const canvas = document.getElementById('view');
    const laidOut = Math.max(1, Math.round(canvas.clientWidth * devicePixelRatio));
    const viewport = window.demo.scene()?.viewport;
    return canvas.width === laidOut && viewport?.[0] === canvas.width && viewport?.[1] === canvas.height;
  });
  await frame.evaluate(() => window.demo.settled());
}

/** In a frame: what is rendered beyond the allowed elements, the boxes, and the scroll sizes. */
const inspectFrame = (frame, allowed) => frame.evaluate((selectors) => {
  const keep = selectors.map((s) => document.querySelector(s));
  const extra = [...document.body.querySelectorAll('*')]
    .filter((el) => el.checkVisibility({ visibilityProperty: true }))
    .filter((el) => !keep.some((k) => k && (k.contains(el) || el.contains(k))))
    .map((el) => el.id || `${el.tagName.toLowerCase()}.${el.className}`);
  const box = (el) => {
    const { left, top, right, bottom, width, height } = el.getBoundingClientRect();
    return { left, top, right, bottom, width, height };
  };
  const root = document.documentElement;
  return {
    extra,
    shown: keep.map((el) => !!el && el.checkVisibility({ visibilityProperty: true })),
    boxes: keep.map((el) => (el ? box(el) : null)),
    scroll: [root.scrollWidth, root.scrollHeight, document.body.scrollWidth, document.body.scrollHeight],
    client: [root.clientWidth, root.clientHeight, innerWidth, innerHeight],
    canvas: [document.getElementById('view').width, document.getElementById('view').height],
    link: ((a) => a && { href: a.href, target: a.target })(document.querySelector('.embed-link')),
    href: location.href,
    messages: window.demo.messages(),
  };
}, allowed);

/** Checks one frame's layout: only the allowed elements, inside the frame, no scrollbars; returns the measures. */
async function checkLayout(frame, panel) {
  const selectors = ['#view', '#caption', '.embed-link', ...(PANEL_SELECTOR[panel] ? [PANEL_SELECTOR[panel]] : [])];
  const m = await inspectFrame(frame, [...selectors, 'header']);
  // The page's title stays for screen readers, in a 1-pixel clipped box (as in presentation mode).
  const header = m.boxes.pop();
  m.shown.pop();
  assert.ok(header.width <= 1 && header.height <= 1, `the title is out of sight (${JSON.stringify(header)})`);
  const [width, height] = frame.name().split('x').map(Number);
  const where = `${frame.name()} ?embed=${panel}`;
  assert.deepEqual(m.extra, [], `${where}: nothing else is rendered`);
  assert.deepEqual(m.shown, selectors.map(() => true), `${where}: ${selectors.join(', ')} are rendered`);
  assert.deepEqual(m.client, [width, height, width, height], `${where}: the frame's size, without scrollbars`);
  assert.ok(m.scroll[0] <= width && m.scroll[1] <= height && m.scroll[2] <= width && m.scroll[3] <= height,
    `${where}: nothing to scroll (${m.scroll} within ${width}×${height})`);
  const [canvas, ...words] = m.boxes;
  for (const [i, b] of m.boxes.entries()) {
    assert.ok(b.left >= 0 && b.top >= 0 && b.right <= width + 0.5 && b.bottom <= height + 0.5 && b.width > 0 && b.height > 0,
      `${where}: ${selectors[i]} lies inside the frame (${JSON.stringify(b)})`);
  }
  for (const [i, b] of words.entries()) {
    const apart = b.left >= canvas.right - 0.5 || b.top >= canvas.bottom - 0.5;
    assert.ok(apart, `${where}: ${selectors[i + 1]} is beside or under the picture, not over it`);
  }
  assert.ok(Math.abs(canvas.width - canvas.height) < 0.5, `${where}: the picture is square`);
  assert.deepEqual(m.canvas, [Math.round(canvas.width), Math.round(canvas.height)], `${where}: the drawing buffer follows the picture's box`);
  const full = new URL(m.href);
  full.search = '';
  assert.deepEqual(m.link, { href: full.href, target: '_blank' }, `${where}: the link opens this scene on the full page, in a new tab`);
  return { ...m, canvas, width, height };
}

for (const panels of [['', 'inspector', 'matrices'], ['equation', '', 'inspector'], ['matrices', 'equation', '']]) {
  test(`wide frames with ?embed=${panels.join(', ?embed=')}: only the picture, the caption, the panel and the link, with no scrollbars`, async () => {
    const host = await openHost(`?panels=${panels.join(',')}`);
    try {
      for (const [i, name] of WIDE.entries()) {
        const m = await checkLayout(host.frame(name), panels[i]);
        // The picture is as large as the frame allows beside the words' column: the full height where
        // the frame is wide enough (16:9), and at least 85% of it in the 4:3 320×240 frame.
        if (name === '320x240') assert.ok(m.canvas.height >= 0.85 * m.height, `${name}: a ${m.canvas.height}-pixel picture`);
        else assert.equal(Math.round(m.canvas.height), m.height, `${name}: the picture is the frame's height`);
        assert.deepEqual(m.messages, [], `${name}: no messages`);
      }
      assert.deepEqual(host.errors, []);
    } finally {
      await host.close();
    }
  });
}

test('tall frames: the picture across the frame\'s width, the caption and the panel under it', async () => {
  const host = await openHost('?panels=,matrices&sizes=240x320,360x640');
  try {
    for (const [name, panel] of [['240x320', ''], ['360x640', 'matrices']]) {
      const m = await checkLayout(host.frame(name), panel);
      const caption = m.boxes[1];
      assert.ok(caption.top >= m.canvas.bottom - 0.5, `${name}: the caption is under the picture`);
      assert.ok(m.canvas.width >= 0.9 * m.width, `${name}: the picture is ${m.canvas.width} of ${m.width} pixels wide`);
    }
    assert.deepEqual(host.errors, []);
  } finally {
    await host.close();
  }
});

test('the embed layout is on before the page\'s body is parsed, so the full page never paints in a frame', async () => {
  const before = (page) => page.evaluateOnNewDocument(() => {
    // Whether <html> is embedded when <body> first exists: nothing of the page can paint before that.
    const seen = new MutationObserver(() => {
      if (!document.body) return;
      window.embeddedAtBody = document.documentElement.classList.contains('embedded');
      seen.disconnect();
    });
    seen.observe(document, { childList: true, subtree: true });
  });
  for (const [query, expected] of [['?embed', true], ['?embed=matrices', true], ['', false]]) {
    const { page, errors } = await openPage(session.browser, `${session.url}${query}#preset=lecture`, { before });
    assert.equal(await page.evaluate(() => window.embeddedAtBody), expected, query || 'the full page');
    assert.deepEqual(errors, []);
    await page.close();
  }
});

test('the normal-error view brings its colour legend, beside or under the picture, with no scrollbars', async () => {
  const host = await openHost('?panels=,,&hash=%23preset%3Dnormal-error&sizes=320x240,640x360,360x640');
  try {
    for (const name of ['320x240', '640x360', '360x640']) {
      const m = await inspectFrame(host.frame(name), ['#view', '#caption', '#legend', '.embed-link', 'header']);
      const [width, height] = name.split('x').map(Number);
      assert.deepEqual(m.extra, [], `${name}: nothing else is rendered`);
      assert.deepEqual(m.shown.slice(0, 4), [true, true, true, true], `${name}: the picture, the caption, the legend and the link`);
      assert.ok(m.scroll[0] <= width && m.scroll[1] <= height, `${name}: nothing to scroll (${m.scroll})`);
      const [canvas, , legendBox] = m.boxes;
      assert.ok(legendBox.left >= canvas.right - 0.5 || legendBox.top >= canvas.bottom - 0.5, `${name}: the legend is not over the picture`);
      assert.ok(legendBox.bottom <= height + 0.5 && legendBox.right <= width + 0.5, `${name}: the legend lies inside the frame`);
      assert.equal(await host.frame(name).$eval('#legend', (el) => el.tabIndex), 0, `${name}: the keyboard reaches the legend (it may scroll)`);
    }
    assert.deepEqual(host.errors, []);
  } finally {
    await host.close();
  }
});

test('an unknown ?embed value: a message on the page and no panel', async () => {
  const host = await openHost('?panels=bogus,inspector%3F,Matrices&sizes=320x240,640x360,1280x720');
  try {
    for (const [name, value] of [['320x240', 'bogus'], ['640x360', 'inspector?'], ['1280x720', 'Matrices']]) {
      const frame = host.frame(name);
      const m = await inspectFrame(frame, ['#view', '#caption', '.embed-link', '#messages', 'header']);
      assert.deepEqual(m.extra, [], `${name}: no panel`);
      assert.deepEqual(m.shown, [true, true, true, true, true], `${name}: the message is shown`);
      assert.deepEqual(m.messages, [`URL: embed: expected nothing or one of inspector, matrices, equation, got "${value}"; showing the picture and its caption only`]);
      assert.ok(m.scroll[0] <= m.client[0] && m.scroll[1] <= m.client[1], `${name}: no scrollbars`);
    }
    assert.deepEqual(host.errors, []);
  } finally {
    await host.close();
  }
});

test('axe finds no accessibility violations in embed mode, with each panel, at 320×240 and 640×360', async () => {
  for (const [width, height, target] of [[320, 240, '?embed=equation'], [320, 240, '?embed#preset=two-lights'],
    [640, 360, '?embed=inspector#preset=two-lights'], [640, 360, '?embed=matrices'], [640, 360, '?embed=equation']]) {
    const before = (p) => p.setViewport({ width, height, deviceScaleFactor: 1 });
    const { page, errors } = await openPage(session.browser, session.url + target, { before });
    try {
      if (target.includes('inspector')) {
        const box = await (await page.$('#view')).boundingBox();
        await page.mouse.click(box.x + box.width * 0.3, box.y + box.height * 0.45);
        await page.waitForFunction(() => window.demo.inspected()?.hit);
        await page.evaluate(() => window.demo.settled());
      }
      const results = await axeScan(page);
      const found = results.violations.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`);
      assert.deepEqual(found, [], `${width}×${height} ${target}`);
      assert.deepEqual(errors, []);
    } finally {
      await page.close();
    }
  }
});

/** A frame's canvas against the float64 reference of the scene it drew. */
async function comparePicture(frame, name) {
  const scene = await frame.evaluate(() => window.demo.scene());
  const { glError, subpixelBits } = await inRenderer(frame, (gl) => ({
    glError: gl.getError(), subpixelBits: gl.getParameter(gl.SUBPIXEL_BITS),
  }));
  const gpu = await readCanvasPixels(frame);
  assert.deepEqual([gpu.width, gpu.height], scene.viewport);
  return { result: compareImage(gpu.data, scene, { glError, subpixelBits, name }), scene };
}

test('in each wide frame the picture equals the float64 reference at the frame\'s size', async () => {
  const host = await openHost('?hash=%23preset%3Dtwo-lights');
  try {
    for (const name of WIDE) {
      const { result, scene } = await comparePicture(host.frame(name), `embed-${name}`);
      assert.ok(result.ok, `${name} (${scene.viewport.join('×')}): ${describeResult(result)}`);
    }
    assert.deepEqual(host.errors, []);
  } finally {
    await host.close();
  }
});

// The protocol, with one host page (opened by the first test that needs it, so each can run alone):
// its 640×360 frame is the one driven, the 320×240 one a sibling.
let host = null;
async function drivenHost() {
  host ??= await openHost('?panels=,inspector,');
  await host.page.bringToFront(); // a page in the background gets no animation frames
  return host;
}

const TARGET = '640x360';
const SIBLING = '320x240';
/** Posts a request from the host page and resolves with the reply. */
const ask = (message) => host.page.evaluate((name, m) => window.ask(name, m), TARGET, message);
/** The state in the driven frame. */
const stateOf = (name = TARGET) => host.frame(name).evaluate(() => window.demo.get());
/** The driven frame's state is one validate() takes unchanged: one the page can draw. */
async function assertValidState(name = TARGET) {
  const state = await stateOf(name);
  const again = validate(structuredClone(state), state);
  assert.deepEqual(again.messages, [], 'the state is valid');
  assert.deepEqual(again.state, state, 'the state is valid as it is');
  return state;
}
/** Nothing ran and nothing was polluted in the frame. */
async function assertNothingRan(name = TARGET) {
  const found = await host.frame(name).evaluate(() => ({
    pwned: window.pwned ?? null,
    polluted: [Object.prototype, Array.prototype, Function.prototype].flatMap((p) => Object.getOwnPropertyNames(p).filter((k) => /polluted|evil/.test(k))),
    plain: ({}).polluted ?? null,
    injected: document.querySelectorAll('#messages *:not(li), #caption *, img').length,
  }));
  assert.deepEqual(found, { pwned: null, polluted: [], plain: null, injected: 0 });
}

test('postMessage: a valid patch changes the scene, drawn before the reply, which has no messages', async () => {
  await drivenHost();
  const reply = await ask({ type: 'phong:set', id: 1, patch: { material: { shininess: 8 }, camera: { yaw: 25 }, lights: [{ diffuse: [1, 0.5, 0.2] }] } });
  assert.deepEqual(reply, { type: 'phong:result', id: 1, messages: [] });
  const frame = host.frame(TARGET);
  const scene = await frame.evaluate(() => window.demo.scene());
  assert.equal(scene.material.shininess, 8, 'the frame drawn before the reply shows the patch');
  assert.deepEqual(scene.lights[0].diffuse, [1, 0.5, 0.2]);
  const { result } = await comparePicture(frame, 'embed-after-set');
  assert.ok(result.ok, describeResult(result));
  assert.equal((await assertValidState()).camera.yaw, 25);

  const got = await ask({ type: 'phong:get', id: 'g' });
  assert.deepEqual(got, { type: 'phong:state', id: 'g', state: await stateOf(), messages: [] });

  const preset = await ask({ type: 'phong:preset', id: 'p', name: 'two-lights' });
  assert.deepEqual(preset, { type: 'phong:result', id: 'p', messages: [] });
  assert.equal(await frame.$eval('#caption', (el) => el.textContent), PRESETS['two-lights'].caption, 'the preset\'s caption shows');
  // The link to the full page follows the scene once it is used.
  const link = await frame.evaluate(() => {
    const a = document.querySelector('.embed-link');
    a.dispatchEvent(new PointerEvent('pointerenter'));
    return a.href;
  });
  assert.ok(link.endsWith('#v=3&preset=two-lights') && !link.includes('embed'), link);
  assert.deepEqual(host.errors, []);
});

/**
 * Posts `make()`'s messages to the driven frame, then asks it for its state. `make` runs in the window
 * that posts (so NaN, holes and prototype keys survive): the host page, or with `from` a sibling frame
 * or the driven frame itself ('self'). A window posts as itself only from its own scripts: the event's
 * source is the caller's window, not the one whose postMessage is called.
 */
async function postThenGet(make, from = null) {
  const mark = await host.page.evaluate(() => Object.fromEntries(Object.entries(window.inbox).map(([k, v]) => [k, v.length])));
  const poster = from === null ? host.page.mainFrame() : host.frame(from === 'self' ? TARGET : from);
  await poster.evaluate((source, target, self) => {
    const messages = new Function(`return (${source})()`)();
    const to = self ? window : window.frames[target] ?? window.parent.frames[target];
    for (const m of messages) to.postMessage(m, '*');
  }, make.toString(), TARGET, from === 'self');
  // Messages from one window arrive in order, and tasks of one event loop run in order: a get posted
  // after them is answered after they were read.
  const got = await ask({ type: 'phong:get', id: `after-${from}` });
  const inbox = await host.page.evaluate(() => window.inbox);
  return { got, since: Object.fromEntries(Object.entries(inbox).map(([k, v]) => [k, v.slice(mark[k])])) };
}

test('postMessage: messages that are not ours, and our own reply types, are ignored without a reply', async () => {
  await drivenHost();
  const before = await stateOf();
  const { got, since } = await postThenGet(() => [
    42, null, [1, 2], '<img src=x onerror="window.pwned = 1">', '{"type":"phong:set","patch":{"camera":{"yaw":1}}}',
    { type: 'reveal:slidechanged', patch: { camera: { yaw: 2 } } }, { patch: { camera: { yaw: 3 } } },
    { type: 'phong:result', id: 'loop', messages: [] }, { type: 'phong:ready', protocol: 1 },
  ]);
  assert.deepEqual(since[TARGET], [got], 'only the get was answered');
  assert.deepEqual(got.state, before, 'nothing changed');
  await assertValidState();
  await assertNothingRan();
});

test('postMessage: from a sibling frame or from the page itself, even a valid request is ignored', async () => {
  await drivenHost();
  const before = await stateOf();
  const set = { type: 'phong:set', id: 'sibling', patch: { camera: { yaw: -40 } } };
  const sibling = await postThenGet(new Function(`return () => [${JSON.stringify(set)}]`)(), SIBLING);
  assert.deepEqual(sibling.got.state, before, 'a sibling frame\'s patch is not applied');
  assert.deepEqual(sibling.since[SIBLING], [], 'and the sibling gets no reply');
  assert.deepEqual(sibling.since[TARGET], [sibling.got]);
  const self = await postThenGet(new Function(`return () => [${JSON.stringify({ ...set, id: 'self' })}]`)(), 'self');
  assert.deepEqual(self.got.state, before, 'the frame\'s own message is not applied');
  assert.deepEqual(self.since[TARGET], [self.got]);
  // A reply to the sibling would have come after a frame: one more round trip that waits for a frame.
  assert.deepEqual(await ask({ type: 'phong:set', id: 'frame', patch: {} }), { type: 'phong:result', id: 'frame', messages: [] });
  assert.deepEqual(await host.page.evaluate((name) => window.inbox[name].filter((m) => m.id === 'sibling' || m.id === 'self'), SIBLING), []);
  await assertValidState();
});

/** Sends one adversarial request from the host and checks the reply, the state and that nothing ran. */
async function adversarial(label, make, check) {
  const before = await stateOf();
  const reply = await host.page.evaluate((source, name) => window.ask(name, new Function(`return (${source})()`)()), make.toString(), TARGET);
  await check(reply, before, await assertValidState());
  await assertNothingRan();
  const messages = await host.frame(TARGET).evaluate(() => window.demo.messages());
  return { reply, messages };
}

test('postMessage: a string of script, as the patch or in a field, is refused or kept as text', async () => {
  await drivenHost();
  await adversarial('script patch', () => ({ type: 'phong:set', id: 's1', patch: '<img src=x onerror="window.pwned = 1"><script>window.pwned = 2</script>' }),
    (reply, before, after) => {
      assert.equal(reply.type, 'phong:error');
      assert.match(reply.messages[0], /^request: patch: expected an object, as window.demo.set takes, got a string \("<img src=x/);
      assert.deepEqual(after, before);
    });
  const kind = (await stateOf()).mesh.kind;
  const { messages } = await adversarial('script field', () => ({ type: 'phong:set', id: 's2', patch: { mesh: { kind: '<img src=x onerror="window.pwned = 1">' } } }),
    (reply, before, after) => {
      assert.equal(reply.type, 'phong:result');
      assert.deepEqual(reply.messages, [`state.mesh.kind: expected one of sphere, cube, torus, letter-f, teapot, file, got "<img src=x onerror="window.pwned = 1">"; kept ${before.mesh.kind}`]);
      assert.deepEqual(after, before);
    });
  assert.deepEqual(messages, [`state.mesh.kind: expected one of sphere, cube, torus, letter-f, teapot, file, got "<img src=x onerror="window.pwned = 1">"; kept ${kind}`],
    'the page shows it as text');
});

test('postMessage: __proto__, constructor and prototype keys are unknown fields and pollute nothing', async () => {
  await drivenHost();
  await adversarial('prototype keys', () => ({
    type: 'phong:set', id: 'proto',
    patch: JSON.parse('{"__proto__": {"polluted": true}, "constructor": {"prototype": {"polluted": true}}, "prototype": {"evil": 1}, "material": {"__proto__": {"shininess": 2}}}'),
  }), (reply, before, after) => {
    assert.deepEqual(reply, { type: 'phong:result', id: 'proto', messages: [
      "state: unknown field '__proto__' ignored", "state: unknown field 'constructor' ignored",
      "state: unknown field 'prototype' ignored", "state.material: unknown field '__proto__' ignored",
    ] });
    assert.deepEqual(after, before);
  });
  await adversarial('prototype keys on the request', () => JSON.parse('{"type": "phong:get", "id": "proto2", "__proto__": {"polluted": true}}'),
    (reply) => assert.deepEqual(reply.messages, ["request: unknown field '__proto__' ignored"]));
});

test('postMessage: NaN and Infinity keep the current values, each named', async () => {
  await drivenHost();
  await adversarial('NaN', () => ({ type: 'phong:set', id: 'nan', patch: { material: { shininess: NaN }, camera: { distance: Infinity, yaw: -Infinity } } }),
    (reply, before, after) => {
      assert.equal(reply.type, 'phong:result');
      assert.deepEqual(reply.messages, [
        `state.camera.yaw: expected a number from -180 to 180, got -Infinity; kept ${before.camera.yaw}`,
        `state.camera.distance: expected a number from 1.5 to 20, got Infinity; kept ${before.camera.distance}`,
        `state.material.shininess: expected a number from 1 to 2048, got NaN; kept ${before.material.shininess}`,
      ]);
      assert.deepEqual(after, before);
    });
});

test('postMessage: 10 000 lights keep the first 8; a list with holes is refused', async () => {
  await drivenHost();
  await adversarial('10 000 lights', () => ({ type: 'phong:set', id: 'many', patch: { lights: Array.from({ length: 10000 }, () => ({})) } }),
    (reply, before, after) => {
      assert.deepEqual(reply, { type: 'phong:result', id: 'many', messages: ['state.lights: at most 8 entries, got 10000; kept the first 8'] });
      assert.equal(after.lights.length, 8);
    });
  const drawn = await host.frame(TARGET).evaluate(() => window.demo.scene().lights.length);
  assert.equal(drawn, 8, 'the frame draws 8 lights');
  await adversarial('holes', () => ({ type: 'phong:set', id: 'holes', patch: { lights: new Array(3) } }),
    (reply, before, after) => {
      assert.equal(reply.type, 'phong:error');
      assert.match(reply.messages[0], /^request\.patch\.lights: a list with holes/);
      assert.deepEqual(after, before);
    });
});

test('postMessage: a 1 MB payload is refused above the limit; malformed requests name their problem', async () => {
  await drivenHost();
  for (const [make, pattern] of [
    [() => ({ type: 'phong:set', id: 'mb', patch: { mesh: { kind: 'x'.repeat(1 << 20) } } }), /^request: larger than the limit of 65536/],
    [() => ({ type: 'phong:set', id: 'mb2', patch: {}, padding: new Array(1 << 20).fill(0) }), /^request: larger than the limit of 65536/],
    [() => ({ type: 'phong:set', id: 'map', patch: { material: new Map([['shininess', 2]]) } }), /a Map is not plain data/],
    [() => ({ type: 'phong:set', id: 'none' }), /needs a patch/],
    [() => ({ type: 'phong:run', id: 'run', code: 'window.pwned = 1' }), /unknown type "phong:run"/],
    [() => ({ type: 'phong:preset', id: 'np', name: '__proto__' }), /expected a preset's name/],
  ]) {
    await adversarial(String(make), make, (reply, before, after) => {
      assert.equal(reply.type, 'phong:error', String(make));
      assert.match(reply.messages[0], pattern);
      assert.deepEqual(after, before);
    });
  }
  const bad = await host.page.evaluate((name) => new Promise((resolve) => {
    // A bad id cannot be echoed: the reply's id is null.
    const listener = (event) => { if (event.data?.id === null) { removeEventListener('message', listener); resolve(event.data); } };
    addEventListener('message', listener);
    window.post(name, { type: 'phong:get', id: { nested: true } });
  }), TARGET);
  assert.equal(bad.type, 'phong:error');
  assert.match(bad.messages[0], /id must be a string/);
  assert.deepEqual(host.errors, [], 'no console errors');
});

test('the Embed button copies an iframe snippet of the current scene (after a URL flush) that opens it in embed mode', async () => {
  const context = session.browser;
  await context.overridePermissions(session.url.replace(/\/$/, ''), ['clipboard-read', 'clipboard-write', 'clipboard-sanitized-write']);
  const { page, errors } = await openPage(session.browser, `${session.url}?size=256#preset=two-lights`);
  try {
    assert.equal(await page.evaluate(() => document.documentElement.classList.contains('embedded') || !!document.querySelector('.embed-link')), false,
      'without ?embed the page is the full page');
    // A change whose URL write is not due yet: the button flushes it first.
    await page.evaluate(() => window.demo.set({ camera: { yaw: 33 } }));
    await page.click('#copy-embed');
    await page.waitForFunction(() => document.querySelector('#copy-embed ~ [role=status]').textContent === 'Embed code copied.');
    const snippet = await page.evaluate(() => navigator.clipboard.readText());
    const match = /^<iframe src="([^"]+)" width="640" height="360" title="Phong lighting and the normal matrix: The sum over lights" loading="lazy" style="border:0"><\/iframe>$/.exec(snippet);
    assert.ok(match, snippet);
    const src = match[1].replace(/&amp;/g, '&');
    assert.equal(new URL(src).search, '?embed', 'embed mode, without ?size');
    assert.equal(new URL(src).hash, await page.evaluate(() => location.hash), 'the current scene');
    const expected = await page.evaluate(() => window.demo.get());
    assert.equal(expected.camera.yaw, 33);
    const embedded = await openPage(session.browser, src);
    try {
      assert.deepEqual(await embedded.page.evaluate(() => window.demo.get()), expected);
      assert.equal(await embedded.page.evaluate(() => document.documentElement.classList.contains('embedded')), true);
      assert.deepEqual(embedded.errors, []);
    } finally {
      await embedded.page.close();
    }
    // Without a clipboard the snippet is shown in a field to copy by hand.
    await page.bringToFront();
    await page.evaluate(() => { navigator.clipboard.writeText = () => Promise.reject(new Error('denied')); });
    await page.click('#copy-embed');
    await page.waitForFunction(() => !document.querySelector('.embed-code').hidden);
    assert.equal(await page.$eval('.embed-code', (el) => el.value), snippet);
    assert.match(await page.$eval('#copy-embed ~ [role=status]', (el) => el.textContent), /clipboard is not available/);
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});
