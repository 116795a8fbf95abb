// The page skips whatever a frame does not need. Proved by counting work, never by timing: every
// WebGL2 call is counted by a wrapper installed before the page and its render worker load (the
// renderer's calls are the worker's, src/render/render-worker.js; the page's main thread makes none),
// and window.demo.stats() counts frames, compiles, mesh builds and matrix computations.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { beforeRenderWorker, inRenderer, openPage, startSession } from './harness.js';
import { URL_INTERVAL } from '../../src/app/url-writer.js';

let session;
let page;
let errors;

/** Counts every WebGL2 call in `globalThis.glCalls`, by name: run in the page and in the render worker. */
function countGlCalls() {
  const counts = {};
  globalThis.glCalls = counts;
  const proto = WebGL2RenderingContext.prototype;
  for (const name of Object.getOwnPropertyNames(proto)) {
    const descriptor = Object.getOwnPropertyDescriptor(proto, name);
    if (typeof descriptor.value !== 'function' || name === 'constructor') continue;
    const original = descriptor.value;
    proto[name] = function counted(...args) {
      counts[name] = (counts[name] ?? 0) + 1;
      return original.apply(this, args);
    };
  }
}

before(async () => {
  session = await startSession();
  ({ page, errors } = await openPage(session.browser, `${session.url}?size=256`, {
    before: async (p) => {
      await beforeRenderWorker(p, countGlCalls);
      await p.evaluateOnNewDocument(countGlCalls);
      await p.evaluateOnNewDocument(() => {
      // URL writes, counted the same way.
      window.urlWrites = 0;
      const replaceState = History.prototype.replaceState;
      History.prototype.replaceState = function counted(...args) {
        window.urlWrites++;
        return replaceState.apply(this, args);
      };
      });
    },
  }));
});
after(async () => { await session?.close(); });

/** The renderer's GL calls so far, by name: the render worker's (or, in the fallback, the page's). */
const rendererCalls = () => inRenderer(page, () => ({ ...globalThis.glCalls }));
/** The page's main thread's own GL calls so far. */
const pageCalls = () => page.evaluate(() => ({ ...window.glCalls }));
/** What grew from one count to the next. */
const grown = (before, after) => Object.fromEntries(Object.entries(after).filter(([name, n]) => n !== (before[name] ?? 0))
  .map(([name, n]) => [name, n - (before[name] ?? 0)]));

/** Applies a patch and returns the renderer's GL calls and the stats it cost (an idle page draws nothing meanwhile). */
async function cost(patch) {
  const calls = await rendererCalls();
  const stats = await page.evaluate(async (patch) => {
    const stats = window.demo.stats();
    await window.demo.set(patch);
    const statsDelta = {};
    for (const [name, n] of Object.entries(window.demo.stats())) if (n !== stats[name]) statsDelta[name] = n - stats[name];
    return statsDelta;
  }, patch);
  return { calls: grown(calls, await rendererCalls()), stats };
}
const uniformCalls = (calls) => Object.fromEntries(Object.entries(calls).filter(([name]) => name.startsWith('uniform')));

test('an idle page issues no GL calls and draws no frames', async () => {
  const totals = async () => ({
    calls: Object.values(await rendererCalls()).reduce((a, b) => a + b, 0),
    page: Object.values(await pageCalls()).reduce((a, b) => a + b, 0),
    frames: await page.evaluate(() => window.demo.stats().frames),
  });
  const before = await totals();
  await page.evaluate(() => new Promise((resolve) => {
    let n = 10;
    const f = () => (--n ? requestAnimationFrame(f) : resolve());
    requestAnimationFrame(f);
  }));
  const after = await totals();
  assert.deepEqual(after, before);
});

test('a frame where nothing changed issues no uniform calls, compiles nothing and uploads no buffers', async () => {
  const { calls, stats } = await cost({});
  assert.deepEqual(stats, { frames: 1 });
  assert.deepEqual(uniformCalls(calls), {});
  assert.equal(calls.compileShader, undefined);
  assert.equal(calls.bufferData, undefined);
  assert.equal(calls.drawElements, 1);
});

test('a frame where one slider changed issues only that uniform', async () => {
  assert.deepEqual(uniformCalls((await cost({ material: { shininess: 12 } })).calls), { uniform1f: 1 });
  assert.deepEqual(uniformCalls((await cost({ material: { diffuse: [0.4, 0.5, 0.6] } })).calls), { uniform3fv: 1 });
  assert.deepEqual(uniformCalls((await cost({ lights: [{ position: [2, 1, 1] }] })).calls), { uniform3fv: 1 });
  // A rotation changes MV and N, and nothing else.
  assert.deepEqual(uniformCalls((await cost({ transform: { rotate: [0, 15, 0] } })).calls), { uniformMatrix4fv: 1, uniformMatrix3fv: 1 });
});

test('the render worker draws: a slider\'s input and its frame make no GL call on the page\'s main thread', async () => {
  assert.equal(await page.evaluate(() => window.demo.renderer), 'worker');
  const onPage = await pageCalls();
  const inWorker = await rendererCalls();
  await page.evaluate(() => {
    const slider = /** @type {HTMLInputElement} */ (document.getElementById('shininess'));
    slider.value = '4.5';
    slider.dispatchEvent(new Event('input'));
    return window.demo.settled();
  });
  assert.deepEqual(grown(onPage, await pageCalls()), {}, 'no GL call on the page');
  const drawn = grown(inWorker, await rendererCalls());
  assert.deepEqual(uniformCalls(drawn), { uniform1f: 1 }, 'the worker sends only the shininess');
  assert.equal(drawn.drawElements, 1, 'and draws the frame');
});

test('sliders that change only values never recompile; each variant is compiled once and cached', async () => {
  for (const patch of [{ material: { shininess: 300 } }, { globalAmbient: [0.2, 0.1, 0] }, { transform: { scale: [1, 0.5, 0] } },
    { lights: [{ type: 'directional', position: [0, 0, 3] }] }, { material: { specular: [0.5, 0.5, 0.5] } }]) {
    assert.equal((await cost(patch)).stats.compiles, undefined, JSON.stringify(patch));
  }
  assert.equal((await cost({ shading: 'vertex' })).stats.compiles, 1, 'per-vertex is a new variant');
  assert.equal((await cost({ shading: 'fragment' })).stats.compiles, undefined, 'per-fragment is cached');
  assert.equal((await cost({ shading: 'vertex' })).stats.compiles, undefined, 'and so is per-vertex now');
  assert.equal((await cost({ shading: 'fragment', terms: { specular: false } })).stats.compiles, 1, 'specular compiled out');
  assert.equal((await cost({ terms: { specular: true } })).stats.compiles, undefined);
});

test('eight lights of which seven are off use the one-light program', async () => {
  const one = await cost({ lights: [{ enabled: true }] });
  const eight = await cost({ lights: [{ enabled: true }, ...Array.from({ length: 7 }, () => ({ enabled: false }))] });
  assert.equal(eight.stats.compiles, undefined);
  assert.equal(one.stats.compiles, undefined);
  const sizes = await inRenderer(page, (gl) => {
    const program = gl.getParameter(gl.CURRENT_PROGRAM);
    const out = {};
    for (let i = 0; i < gl.getProgramParameter(program, gl.ACTIVE_UNIFORMS); i++) {
      const u = gl.getActiveUniform(program, i);
      out[u.name] = u.size;
    }
    return out;
  });
  assert.equal(sizes['u_lightPosEye[0]'], 1, 'the light arrays have one entry');
});

test('one owner of the GL state: with both overlays on, a frame reads no GL state back and skips what is already set', async () => {
  await cost({ view: { normals: true, axes: true } });
  try {
    const { calls } = await cost({ material: { shininess: 20 } });
    assert.equal(calls.getParameter, undefined, 'no getParameter');
    assert.equal(calls.isEnabled, undefined, 'no isEnabled');
    // The shaded pass and the overlays alternate programs, but nothing is set twice in a row:
    // the Phong program, the naive and the correct normals, and three sets of axes.
    assert.equal(calls.useProgram, 6);
    assert.equal(calls.enable, 1, 'the depth test again after the eye gizmo');
    assert.equal(calls.disable, 1, 'the depth test off for the eye gizmo');
  } finally {
    await cost({ view: { normals: false, axes: false } });
  }
});

test('a split frame draws the scene twice, each half in its own viewport and scissor box; one picture again turns the scissor off', async () => {
  const first = await cost({ view: { split: 'normal-matrix' } });
  try {
    assert.equal(first.calls.enable, 1, 'the scissor test, once');
    const { calls, stats } = await cost({});
    assert.deepEqual(stats, { frames: 1 });
    assert.equal(calls.drawElements, 2, 'one draw per half');
    assert.equal(calls.clear, 2, 'each half clears its own box');
    if (process.env.COUNT_REPORT) console.log('a split frame where nothing changed:', JSON.stringify(calls));
    assert.equal(calls.viewport, 2);
    assert.equal(calls.scissor, 2);
    assert.equal(calls.compileShader, undefined);
    // Both halves use the one Phong variant; only the normal matrix differs (N on the left, M on the right).
    assert.deepEqual(uniformCalls(calls), { uniformMatrix3fv: 2 });
  } finally {
    const back = await cost({ view: { split: 'none' } });
    assert.equal(back.calls.disable, 1, 'the scissor test off');
    assert.equal(back.calls.drawElements, 1);
  }
});

test('mesh buffers are rebuilt only when the mesh or its segment count changes', async () => {
  assert.equal((await cost({ material: { diffuse: [0.1, 0.2, 0.3] } })).calls.bufferData, undefined);
  const rebuilt = await cost({ mesh: { segments: 40 } });
  assert.equal(rebuilt.calls.bufferData, 3, 'positions, normals, indices');
  assert.equal(rebuilt.stats.meshBuilds, 1);
  assert.equal((await cost({ mesh: { segments: 40 } })).calls.bufferData, undefined);
  assert.equal((await cost({ mesh: { kind: 'cube' } })).stats.meshBuilds, 1);
});

test('MV and N are recomputed only when the transform changes; similarities take the fast path', async () => {
  assert.equal((await cost({ material: { shininess: 5 } })).stats.modelViews, undefined);
  assert.deepEqual((await cost({ transform: { rotate: [5, 6, 7], scale: [1, 1, 1], translate: [0, 0, 0] } })).stats,
    { frames: 1, modelViews: 1, similarities: 1 });
  assert.deepEqual((await cost({ transform: { scale: [-2, -2, -2] } })).stats, { frames: 1, modelViews: 1, similarities: 1 });
  assert.deepEqual((await cost({ transform: { scale: [1, 3, 1] } })).stats, { frames: 1, modelViews: 1 }, 'a non-uniform scale takes the robust path');
});

test('a burst of slider input events draws at most one frame per animation frame', async () => {
  const drawn = await page.evaluate(async () => {
    const before = window.demo.stats().frames;
    const slider = document.getElementById('shininess');
    for (let i = 0; i < 20; i++) {
      slider.value = String(2 + i * 0.1);
      slider.dispatchEvent(new Event('input'));
    }
    // Every frame the burst asked for is drawn (and back from the render worker) once settled.
    await window.demo.settled();
    return window.demo.stats().frames - before;
  });
  assert.equal(drawn, 1);
  assert.deepEqual(errors, [], 'no page errors in the whole file');
});

/** Sets a slider's value and sends its input event, as a drag step would. */
const slide = (id, value) => page.evaluate((id, value) => {
  const slider = document.getElementById(id);
  slider.value = String(value);
  slider.dispatchEvent(new Event('input'));
}, id, value);

test('a slider shows its value in its own input event, and the panel pass after the frame changes nothing else', async () => {
  assert.equal(await page.evaluate(() => window.demo.inspected()), null, 'no pixel selected: the inspector has nothing to show');
  await slide('shininess', 3); // the step is now a changed one: the tour's box says so once
  await page.evaluate(() => window.demo.settled());
  const { field, aria, after } = await page.evaluate(async () => {
    const records = [];
    const observer = new MutationObserver((list) => records.push(...list));
    observer.observe(document.body, { subtree: true, childList: true, attributes: true, characterData: true });
    const slider = /** @type {HTMLInputElement} */ (document.getElementById('shininess'));
    slider.value = '5';
    slider.dispatchEvent(new Event('input'));
    // Still in the input's task, before any frame: the field and the spoken value show s = 2^5.
    const seen = { field: /** @type {HTMLInputElement} */ (document.getElementById('shininess-value')).value, aria: slider.getAttribute('aria-valuetext') };
    observer.takeRecords();
    records.length = 0;
    await window.demo.settled();
    // What is not rendered (the step's values, shown only in presentation mode) paints nothing.
    const shown = (r) => (r.target.nodeType === Node.ELEMENT_NODE ? r.target : r.target.parentElement).checkVisibility();
    const late = [...records, ...observer.takeRecords()].filter(shown).map((r) => `${r.type} ${r.attributeName ?? ''} on ${r.target.nodeName}#${r.target.id ?? ''}`);
    observer.disconnect();
    return { ...seen, after: late };
  });
  assert.equal(Number(field), 32);
  assert.match(aria, /32/);
  // Each visible DOM change after the frame is a second frame to lay out, paint and composite; on a
  // software compositor that doubled the input-to-pixels time (docs/speed.md). Seen red with the tour's
  // box rewritten on every change, and with the slider's field written after the frame (not in its input).
  assert.deepEqual(after, [], 'the panels found nothing to change');
});

test('the scrolling columns get no composited layers of their own: the root and the canvas only', async () => {
  const client = await page.createCDPSession();
  const trees = [];
  client.on('LayerTree.layerTreeDidChange', ({ layers }) => { if (layers) trees.push(layers); });
  await client.send('LayerTree.enable');
  await slide('shininess', 4); // a frame, so that the layer tree is sent
  await page.evaluate(() => window.demo.settled());
  await page.waitForFunction(() => new Promise((resolve) => { requestAnimationFrame(() => requestAnimationFrame(() => resolve(true))); }));
  await client.send('LayerTree.disable');
  await client.detach();
  assert.ok(trees.length > 0, 'a layer tree was sent');
  const { width, height } = page.viewport();
  const canvas = await page.$eval('#view', (c) => [Math.round(c.getBoundingClientRect().width), Math.round(c.getBoundingClientRect().height)]);
  // A scroller with an opaque background of its own (the controls' column, the inspector's box) is
  // composited into layers of its own, which a software compositor redraws in every frame.
  const others = trees.at(-1).filter((l) => l.width > 0 && l.height > 0 && !(l.width === width && l.height === height) &&
    !(l.width === canvas[0] && l.height === canvas[1]));
  assert.deepEqual(others.map((l) => `${l.width}×${l.height}`), []);
});

test('the URL is written off the input path: not in the input\'s frame, once for a burst of 50, exactly for Copy link', async () => {
  const inFrame = await page.evaluate(async (interval) => {
    const slider = document.getElementById('shininess');
    const nextFrame = () => new Promise((resolve) => { requestAnimationFrame(resolve); });
    // No write pending from before: a change, then a write after it that holds its value (the writer's
    // timer has run, and the next change sets a new one).
    const drained = window.urlWrites;
    slider.value = slider.value === '4' ? '3' : '4';
    slider.dispatchEvent(new Event('input'));
    const written = () => window.urlWrites > drained
      && decodeURIComponent(location.hash).includes(`"shininess":${window.demo.get().material.shininess}`);
    while (!written()) await nextFrame();
    // The URL writer's timer is held, so the only write that can come before the frame is one on the input's
    // path, however long the frame takes to reach the canvas on a busy machine.
    const held = [];
    const setTimeout = window.setTimeout;
    window.setTimeout = /** @type {typeof window.setTimeout} */ ((callback, ms, ...rest) => {
      if (ms !== interval) return setTimeout(callback, ms, ...rest);
      held.push(callback);
      return 0;
    });
    try {
      const before = window.urlWrites;
      slider.value = '5';
      slider.dispatchEvent(new Event('input'));
      const frames = window.demo.stats().frames;
      // Until the input's frame is on the canvas (the render worker's comes back when it is done).
      while (window.demo.stats().frames === frames) await nextFrame();
      const seen = { writes: window.urlWrites - before, drawn: window.demo.stats().frames - frames, timers: held.length };
      held.forEach((callback) => callback());
      return { ...seen, afterTimer: window.urlWrites - before };
    } finally {
      window.setTimeout = setTimeout;
    }
  }, URL_INTERVAL);
  assert.deepEqual(inFrame, { writes: 0, drawn: 1, timers: 1, afterTimer: 1 });

  const burst = await page.evaluate(async () => {
    const before = window.urlWrites;
    const slider = document.getElementById('shininess');
    for (let i = 0; i < 50; i++) {
      slider.value = String(2 + i * 0.1);
      slider.dispatchEvent(new Event('input'));
    }
    const shininess = window.demo.get().material.shininess;
    // Wait for the state, not for time: until the URL holds the burst's last value.
    while (!decodeURIComponent(location.hash).includes(`"shininess":${shininess}`)) {
      await new Promise((resolve) => { requestAnimationFrame(resolve); });
    }
    return window.urlWrites - before;
  });
  assert.equal(burst, 1, 'one URL write for 50 inputs');

  const context = session.browser;
  await context.overridePermissions(session.url.replace(/\/$/, ''), ['clipboard-read', 'clipboard-write', 'clipboard-sanitized-write']);
  await page.bringToFront();
  const copied = await page.evaluate(async () => {
    const slider = document.getElementById('shininess');
    slider.value = '7.5';
    slider.dispatchEvent(new Event('input'));
    const button = [...document.querySelectorAll('button')].find((b) => b.textContent === 'Copy link');
    button.click(); // in the same task as the input: no frame, no timer has run yet
    const status = document.querySelector('.hint[role="status"]');
    while (!/copied/.test(status.textContent)) await new Promise((resolve) => { requestAnimationFrame(resolve); });
    return { link: await navigator.clipboard.readText(), shininess: window.demo.get().material.shininess };
  });
  const { decodeHash } = await import('../../src/scene/url.js');
  assert.equal(decodeHash(new URL(copied.link).hash).state.material.shininess, copied.shininess);
});

test('a collapsed panel gets no DOM mutations while sliders move; the open matrices panel none for a colour', async () => {
  const watch = () => page.evaluate(() => {
    window.mutations = {};
    window.observers?.forEach((o) => o.disconnect());
    window.observers = ['matrices-panel', 'stack-panel', 'inspector-panel'].map((id) => {
      const observer = new MutationObserver((records) => { window.mutations[id] = (window.mutations[id] ?? 0) + records.length; });
      observer.observe(document.getElementById(id), { subtree: true, childList: true, attributes: true, characterData: true });
      return observer;
    });
  });
  const mutations = () => page.evaluate(() => window.demo.set({}).then(() => ({ ...window.mutations })));
  // A selected pixel, so the inspector has work to skip.
  await page.evaluate(() => document.getElementById('view').dispatchEvent(new MouseEvent('click', { clientX: 40, clientY: 40, bubbles: true })));
  await page.evaluate(() => {
    for (const id of ['matrices-panel', 'stack-panel', 'inspector-panel']) document.getElementById(id).open = false;
  });
  await page.evaluate(() => window.demo.set({}));
  await watch();
  for (const [id, value] of [['shininess', 4], ['rotate-0', 30], ['material-diffuse-0', 0.9], ['translate-1', 0.5]]) await slide(id, value);
  assert.deepEqual(await mutations(), {}, 'nothing happens in a collapsed panel');

  await page.evaluate(() => { document.getElementById('matrices-panel').open = true; });
  await page.evaluate(() => window.demo.set({}));
  await watch();
  await slide('material-diffuse-1', 0.2);
  await slide('shininess', 6);
  assert.deepEqual(await mutations(), {}, 'the matrices do not depend on the material');
  await slide('rotate-1', 40);
  assert.ok((await mutations())['matrices-panel'] > 0, 'a rotation updates the open matrices panel');
  await page.evaluate(() => {
    window.observers.forEach((o) => o.disconnect());
    document.getElementById('inspector-panel').open = true;
  });
});

test('with a pixel selected, a slider frame looks the pixel up once and examines few of the 65k triangles', async () => {
  await page.evaluate(() => window.demo.set({ mesh: { kind: 'sphere', segments: 256 } }));
  await page.evaluate(() => document.getElementById('view').dispatchEvent(new MouseEvent('click', { clientX: 120, clientY: 110, bubbles: true })));
  await slide('shininess', 5); // the first lookups of this geometry scan it and bin it into a grid
  await page.evaluate(() => window.demo.settled());
  const before = await page.evaluate(() => window.demo.stats());
  await slide('shininess', 7);
  const after = await page.evaluate(() => window.demo.settled().then(() => window.demo.stats()));
  assert.ok((await page.evaluate(() => window.demo.inspected())).hit, 'the pixel is on the sphere');
  assert.equal(after.frames - before.frames, 1);
  assert.equal(after.inspectorLookups - before.inspectorLookups, 1, 'one lookup for the frame');
  const triangles = 256 * 128 * 2;
  const examined = after.inspectorTriangles - before.inspectorTriangles;
  assert.ok(examined > 0 && examined <= 0.01 * triangles, `${examined} of ${triangles} triangles examined`);
  await page.evaluate(() => window.demo.set({ mesh: { segments: 64 } }));
});

test('with a pixel selected, a slider\'s frame changes the inspector\'s numbers in place: no element is added or removed', async () => {
  await page.evaluate(() => {
    const view = document.getElementById('view');
    const r = view.getBoundingClientRect(); // a little above the middle: on the sphere
    view.dispatchEvent(new MouseEvent('click', { clientX: r.left + r.width / 2, clientY: r.top + r.height * 0.4, bubbles: true }));
  });
  await slide('shininess', 5);
  await page.evaluate(() => window.demo.settled());
  assert.ok((await page.evaluate(() => window.demo.inspected())).hit, 'the pixel is on the object');
  const kinds = await page.evaluate(async () => {
    const records = [];
    const observer = new MutationObserver((list) => records.push(...list));
    observer.observe(document.getElementById('inspector'), { subtree: true, childList: true, attributes: true, characterData: true });
    const slider = /** @type {HTMLInputElement} */ (document.getElementById('shininess'));
    slider.value = '6';
    slider.dispatchEvent(new Event('input'));
    await window.demo.settled();
    records.push(...observer.takeRecords());
    observer.disconnect();
    return records.reduce((n, r) => ({ ...n, [r.type]: (n[r.type] ?? 0) + 1 }), {});
  });
  // (ĥ·n̂)^s, the specular terms, I and the plot's curve change; the tables around them stay.
  assert.ok(kinds.characterData > 0 && kinds.attributes > 0, JSON.stringify(kinds));
  assert.equal(kinds.childList, undefined, `no element added or removed: ${JSON.stringify(kinds)}`);
});
