// The page skips whatever a frame does not need. Proved by counting work, never by timing: every
// WebGL2 call is counted by a wrapper installed before the page loads, and window.demo.stats() counts
// frames, compiles, mesh builds and matrix computations.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { openPage, startSession } from './harness.js';

let session;
let page;
let errors;
before(async () => {
  session = await startSession();
  ({ page, errors } = await openPage(session.browser, `${session.url}?size=256`, {
    before: (p) => p.evaluateOnNewDocument(() => {
      const counts = {};
      window.glCalls = counts;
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
    }),
  }));
});
after(async () => { await session?.close(); });

/** Applies a patch (or runs a page function) and returns the GL calls and stats it cost. */
async function cost(patch) {
  return page.evaluate(async (patch) => {
    const calls = { ...window.glCalls };
    const stats = window.demo.stats();
    await window.demo.set(patch);
    const delta = {};
    for (const [name, n] of Object.entries(window.glCalls)) if (n !== (calls[name] ?? 0)) delta[name] = n - (calls[name] ?? 0);
    const statsDelta = {};
    for (const [name, n] of Object.entries(window.demo.stats())) if (n !== stats[name]) statsDelta[name] = n - stats[name];
    return { calls: delta, stats: statsDelta };
  }, patch);
}
const uniformCalls = (calls) => Object.fromEntries(Object.entries(calls).filter(([name]) => name.startsWith('uniform')));

test('an idle page issues no GL calls and draws no frames', async () => {
  const totals = () => page.evaluate(() => ({
    calls: Object.values(window.glCalls).reduce((a, b) => a + b, 0), frames: window.demo.stats().frames,
  }));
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
  const sizes = await page.evaluate(() => {
    const gl = document.getElementById('view').getContext('webgl2');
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
    await new Promise((resolve) => { requestAnimationFrame(() => requestAnimationFrame(resolve)); });
    return window.demo.stats().frames - before;
  });
  assert.equal(drawn, 1);
  assert.deepEqual(errors, [], 'no page errors in the whole file');
});
