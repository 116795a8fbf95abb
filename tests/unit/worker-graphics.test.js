// The page's end of the render worker (src/render/worker-graphics.js), driven with a fake worker and a
// fake canvas: where the engine ends up, what a frame sends and what comes back.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { NoGraphics, createRenderHome } from '../../src/render/worker-graphics.js';
import { ShaderError } from '../../src/gl/program.js';

const NO_WEBGL2 = /** @type {[string, string]} */ (['no WebGL2', 'details']);
const scene = (viewport = [4, 4]) => /** @type {any} */ ({ viewport, background: [0.4, 0.4, 0.4, 1], objects: [] });

function fakes({ bitmaprenderer = true } = {}) {
  const sent = [];
  const shown = [];
  const contexts = [];
  const worker = {
    onmessage: null, onerror: null, terminated: false,
    postMessage: (message) => sent.push(message),
    terminate() { this.terminated = true; },
    say(data) { this.onmessage({ data }); },
  };
  const canvas = {
    style: {},
    getContext(type) {
      contexts.push(type);
      return type === 'bitmaprenderer' && bitmaprenderer ? { transferFromImageBitmap: (bitmap) => shown.push(bitmap) } : null;
    },
  };
  const pageDrawn = [];
  const page = {
    draw: (s, probe) => { pageDrawn.push(probe); return { lookup: null }; },
    isLost: () => false,
    prepare: () => {},
    stats: { frames: 7, compiles: 1, meshBuilds: 1 },
  };
  return { sent, shown, contexts, worker, canvas, page, pageDrawn };
}

const home = (f, { pageGraphics = () => f.page, startWorker = () => f.worker } = {}) => createRenderHome({
  startWorker, canvas: f.canvas, pageGraphics, pixelRatio: () => 2, fileMesh: () => null, noWebGL2: NO_WEBGL2,
  events: { ready: () => {}, lost: () => {}, restored: () => {} },
});

test('a frame asked for before the worker answers waits for it, then goes to the worker and shows its bitmap', async () => {
  const f = fakes();
  const graphics = home(f);
  graphics.prepare(scene());
  const drawn = graphics.draw(scene(), [1, 2]);
  assert.equal(graphics.renderer, null, 'not known yet');
  assert.deepEqual(f.sent.map((m) => m.type), ['prepare'], 'the frame waits for the worker\'s answer');
  assert.deepEqual(f.contexts, [], 'and the canvas has no context yet');
  f.worker.say({ type: 'ready', subpixelBits: 4, highp: 23 });
  await graphics.home;
  await Promise.resolve();
  assert.equal(graphics.renderer, 'worker');
  assert.deepEqual(f.contexts, ['bitmaprenderer']);
  const frame = f.sent.at(-1);
  assert.deepEqual([frame.type, frame.probe, frame.pixelRatio, frame.size], ['frame', [1, 2], 2, [4, 4]]);
  const stats = { frames: 1, compiles: 1, meshBuilds: 1, inspectorLookups: 1, inspectorTriangles: 9 };
  const lookup = { x: 1, y: 2, hit: null, explained: null, arrows: null, tangent: null, half: null, gpu: [1, 2, 3, 255] };
  f.worker.say({ type: 'frame', id: frame.id, result: { stats, lookup }, bitmap: 'bitmap-1' });
  assert.deepEqual(await drawn, { lookup });
  assert.deepEqual(f.shown, ['bitmap-1'], 'the canvas shows the frame');
  assert.deepEqual(graphics.stats, stats, 'the counters are the worker\'s, mirrored');
});

test('a worker without WebGL2 hands the engine to the page, which draws synchronously on its own canvas', async () => {
  const f = fakes();
  const graphics = home(f);
  const drawn = graphics.draw(scene(), null);
  f.worker.say({ type: 'noWebGL2' });
  assert.equal(await graphics.home, 'main');
  assert.equal(f.worker.terminated, true);
  assert.deepEqual(await drawn, { lookup: null });
  assert.deepEqual(graphics.draw(scene(), [0, 0]), { lookup: null }, 'now on the page, a frame is drawn at once');
  assert.deepEqual(f.pageDrawn, [null, [0, 0]]);
  assert.equal(graphics.stats.frames, 7, 'the page engine\'s counters');
  assert.deepEqual(f.contexts, [], 'the canvas is left for the page\'s webgl2 context');
});

test('a worker that cannot start, and no WebGL2 on the page either: the frame rejects with the fatal box\'s words', async () => {
  const f = fakes();
  const graphics = home(f, { startWorker: () => { throw new Error('no workers here'); }, pageGraphics: () => null });
  assert.equal(await graphics.home, null);
  await assert.rejects(graphics.draw(scene(), null), (error) => error instanceof NoGraphics && error.words === NO_WEBGL2);
});

test('a shader error in the worker comes back as a ShaderError with its summary and details', async () => {
  const f = fakes();
  const graphics = home(f);
  f.worker.say({ type: 'ready', subpixelBits: 4, highp: 23 });
  await graphics.home;
  const drawn = graphics.draw(scene(), null);
  const { id } = f.sent.at(-1);
  f.worker.say({ type: 'failed', id, error: { name: 'ShaderError', message: 'x', summary: 'The shader failed', details: '1: #version' } });
  await assert.rejects(drawn, (error) => error instanceof ShaderError && error.summary === 'The shader failed' && error.details === '1: #version');
  const other = graphics.draw(scene(), null);
  f.worker.say({ type: 'failed', id: f.sent.at(-1).id, error: { name: 'TypeError', message: 'boom' } });
  await assert.rejects(other, /boom/);
});

test('the worker\'s context loss and restore reach the page', async () => {
  const f = fakes();
  const seen = [];
  const graphics = createRenderHome({
    startWorker: () => f.worker, canvas: f.canvas, pageGraphics: () => f.page, pixelRatio: () => 1, fileMesh: () => null,
    noWebGL2: NO_WEBGL2, events: { lost: () => seen.push('lost'), restored: () => seen.push('restored') },
  });
  f.worker.say({ type: 'ready', subpixelBits: 4, highp: 23 });
  await graphics.home;
  f.worker.say({ type: 'lost' });
  assert.equal(graphics.isLost(), true);
  f.worker.say({ type: 'restored' });
  assert.equal(graphics.isLost(), false);
  assert.deepEqual(seen, ['lost', 'restored']);
});
