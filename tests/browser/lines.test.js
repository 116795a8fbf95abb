// The line overlays (src/render/lines.js) on a canvas of their own: the shaded object drawn by the
// main Renderer, then normals and axes, read back with readPixels and classified by exact line colour.
// LINES_SHOTS=/some/dir writes the read pixels of the main cases there as PNGs, to look at.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { PNG } from 'pngjs';
import { mat3, vec3, vec4 } from 'gl-matrix';
import { createMesh } from '../../src/scene/meshes.js';
import { BACKGROUND, buildScene } from '../../src/scene/scene.js';
import { validate } from '../../src/scene/state.js';
import { AXIS_TINTS, LINE_COLORS } from '../../src/core/colors.js';
import { openPage, startSession } from './harness.js';

const SIZE = 256;
let session;
let page;
let errors;
before(async () => {
  session = await startSession({ source: 'installLines imports src/ modules and the line shaders into the page' });
  ({ page, errors } = await openPage(session.browser, `${session.sourceUrl}?size=${SIZE}`));
  await installLines(page, SIZE);
});
after(async () => { await session?.close(); });

/**
 * Installs window.lines in the page: a WebGL2 canvas of its own whose GL calls are counted, a Renderer
 * and a LineRenderer on it, and frame(), which draws one frame and returns its pixels and costs.
 */
function installLines(page, size) {
  return page.evaluate(async (size) => {
    const raw = async (file) => (await import(`${file}?raw`)).default;
    const { Renderer } = await import('/src/render/renderer.js');
    const { PHONG_SHADERS } = await import('/src/render/shaders.js');
    const { LineRenderer } = await import('/src/render/lines.js');
    const { GLState } = await import('/src/gl/gl-state.js');
    const { buildScene } = await import('/src/scene/scene.js');
    const { validate } = await import('/src/scene/state.js');
    const canvas = document.createElement('canvas');
    canvas.width = canvas.height = size;
    const gl = canvas.getContext('webgl2', { antialias: false, preserveDrawingBuffer: true, alpha: false });
    const calls = {};
    const proto = WebGL2RenderingContext.prototype;
    for (const name of Object.getOwnPropertyNames(proto)) {
      const { value } = Object.getOwnPropertyDescriptor(proto, name);
      if (typeof value !== 'function' || name === 'constructor') continue;
      gl[name] = (...args) => { calls[name] = (calls[name] ?? 0) + 1; return value.apply(gl, args); };
    }
    // Both passes share one owner of the GL state, as on the page.
    const glState = new GLState(gl);
    const renderer = new Renderer(gl, PHONG_SHADERS, { state: glState });
    const lines = new LineRenderer(gl, { vertex: await raw('/shaders/lines.vert'), fragment: await raw('/shaders/lines.frag') }, { state: glState });

    /**
     * steps: [{normals: options} | {axes: {object: bool, world: bool, eye: bool, length}}], drawn in order
     * after the shaded object (or after a clear, with shaded: false).
     */
    window.lines = {
      stats: () => ({ ...lines.stats }),
      frame({ state = {}, shaded = true, steps = [] }) {
        const scene = buildScene(validate(state).state, [size, size]);
        const before = { ...calls };
        const stats = { ...lines.stats };
        if (shaded) {
          renderer.draw(scene);
        } else {
          gl.viewport(0, 0, size, size);
          gl.clearColor(...scene.background);
          gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
        }
        for (const step of steps) {
          if (step.normals) lines.drawNormals(scene, scene.objects, step.normals);
          if (step.axes) {
            const { object, world, ...rest } = step.axes;
            lines.drawAxes(scene, { ...rest, object: object ? scene.objects[0].modelView : null, world: world ? scene.viewMatrix : null });
          }
        }
        lines.endFrame();
        const delta = {};
        for (const [name, n] of Object.entries(calls)) if (n !== (before[name] ?? 0)) delta[name] = n - (before[name] ?? 0);
        const statsDelta = Object.fromEntries(Object.entries(lines.stats).map(([k, n]) => [k, n - stats[k]]));
        // Nothing is handed back any more: the shared state owner must know the GL state exactly, so
        // the renderer's next frame sets what the lines changed (read back here, never in the page).
        const known = (value, expected) => expected === undefined || value === expected;
        const restored = {
          program: known(gl.getParameter(gl.CURRENT_PROGRAM), glState.program),
          depthFunc: known(gl.getParameter(gl.DEPTH_FUNC), glState.depthFunction),
          depthTest: known(gl.isEnabled(gl.DEPTH_TEST), glState.capabilities.get(gl.DEPTH_TEST)),
          cullFace: known(gl.isEnabled(gl.CULL_FACE), glState.capabilities.get(gl.CULL_FACE)),
        };
        const pixels = new Uint8Array(size * size * 4);
        gl.readPixels(0, 0, size, size, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
        return { pixels: Array.from(pixels), calls: delta, stats: statsDelta, restored, error: gl.getError() };
      },
    };
  }, size);
}

/** Draws a frame in the page; `image` is a top-down PNG of the read pixels. */
async function frame(options) {
  const result = await page.evaluate((options) => window.lines.frame(options), options);
  const image = new PNG({ width: SIZE, height: SIZE });
  const row = SIZE * 4;
  for (let y = 0; y < SIZE; y++) {
    for (let i = 0; i < row; i++) image.data[y * row + i] = result.pixels[(SIZE - 1 - y) * row + i];
  }
  assert.equal(result.error, 0, 'no GL error');
  return { ...result, image };
}

function shoot(name, image) {
  const dir = process.env.LINES_SHOTS;
  if (!dir) return;
  mkdirSync(dir, { recursive: true });
  writeFileSync(path.join(dir, `${name}.png`), PNG.sync.write(image));
}

/** Pixels ([x, y], y down) whose colour is rgb (in [0, 1]) to within one 8-bit step. */
function pixelsOf(image, rgb) {
  const target = rgb.map((c) => Math.round(c * 255));
  const found = [];
  for (let i = 0; i < image.data.length; i += 4) {
    if (target.every((t, c) => Math.abs(image.data[i + c] - t) <= 1)) found.push([(i / 4) % SIZE, Math.floor(i / 4 / SIZE)]);
  }
  return found;
}
const keys = (pixels) => new Set(pixels.map(([x, y]) => y * SIZE + x));
const shared = (a, b) => { const kb = keys(b); return a.filter(([x, y]) => kb.has(y * SIZE + x)).length; };
const mean = (pixels, i) => pixels.reduce((s, p) => s + p[i], 0) / pixels.length;
const tinted = (color, tint) => color.map((c, i) => c * tint[i]);

// 16 segments: few enough lines to tell apart at 256 × 256.
const NON_UNIFORM = { mesh: { segments: 16 }, transform: { scale: [1.4, 0.6, 1], rotate: [20, 0, 30] } };
const UNIFORM = { mesh: { segments: 16 }, transform: { scale: [1.5, 1.5, 1.5], rotate: [20, 0, 30] } };
const CORRECT = { normals: { correct: true, naive: false } };
const NAIVE = { normals: { correct: false, naive: true } };
const BOTH = { normals: { length: 0.2 } };

test('under a non-uniform scale the correct and the naive normals both show, in different places', async () => {
  const both = await frame({ state: NON_UNIFORM, steps: [BOTH] });
  shoot('non-uniform-scale', both.image);
  assert.ok(pixelsOf(both.image, LINE_COLORS.correct).length > 300, 'correct normals');
  assert.ok(pixelsOf(both.image, LINE_COLORS.naive).length > 300, 'naive normals');
  const correct = pixelsOf((await frame({ state: NON_UNIFORM, steps: [CORRECT] })).image, LINE_COLORS.correct);
  const naive = pixelsOf((await frame({ state: NON_UNIFORM, steps: [NAIVE] })).image, LINE_COLORS.naive);
  assert.ok(correct.length > 300 && naive.length > 300);
  assert.ok(shared(correct, naive) < 0.5 * correct.length, `${shared(correct, naive)} of ${correct.length} pixels shared`);
});

test('under a uniform scale the two sets take the same directions', async () => {
  const correct = pixelsOf((await frame({ state: UNIFORM, steps: [CORRECT] })).image, LINE_COLORS.correct);
  const naive = pixelsOf((await frame({ state: UNIFORM, steps: [NAIVE] })).image, LINE_COLORS.naive);
  assert.ok(correct.length > 300);
  assert.ok(shared(correct, naive) > 0.95 * correct.length, `${shared(correct, naive)} of ${correct.length} pixels shared`);
});

test('with the identity transform the naive set exactly overdraws the correct one, and both calls draw correct on top', async () => {
  const correct = pixelsOf((await frame({ steps: [CORRECT] })).image, LINE_COLORS.correct);
  const overdrawn = (await frame({ steps: [CORRECT, NAIVE] })).image;
  assert.ok(correct.length > 1000);
  assert.equal(pixelsOf(overdrawn, LINE_COLORS.correct).length, 0, 'no correct-colour pixel remains');
  assert.deepEqual(keys(pixelsOf(overdrawn, LINE_COLORS.naive)), keys(correct));
  const both = (await frame({ steps: [{ normals: {} }] })).image;
  shoot('identity', both);
  assert.equal(pixelsOf(both, LINE_COLORS.naive).length, 0, 'drawNormals draws the naive set first');
  assert.deepEqual(keys(pixelsOf(both, LINE_COLORS.correct)), keys(correct));
});

test('each normal lands where p_eye + t·L·normalize(X·n) projects, X = N for the correct set and M for the naive', async () => {
  const state = { ...NON_UNIFORM, mesh: { kind: 'sphere', segments: 8 } }; // few, well-separated lines
  const scene = buildScene(validate(state).state, [SIZE, SIZE]);
  const { positions, normals } = createMesh('sphere', 8);
  const length = 0.4;
  const sets = { correct: scene.objects[0].normalMatrix, naive: mat3.fromMat4(mat3.create(), scene.objects[0].modelView) };
  for (const [set, matrix] of Object.entries(sets)) {
    const { image } = await frame({ state, shaded: false, steps: [{ normals: { length, correct: set === 'correct', naive: set === 'naive' } }] });
    const drawn = keys(pixelsOf(image, LINE_COLORS[set]));
    const pixelAt = (eye) => {
      const clip = vec4.transformMat4(vec4.create(), [...eye, 1], scene.projection);
      return [(clip[0] / clip[3] + 1) / 2 * SIZE, (1 - clip[1] / clip[3]) / 2 * SIZE];
    };
    let checked = 0;
    for (let i = 0; i < positions.length; i += 3) {
      const base = vec3.transformMat4(vec3.create(), positions.subarray(i, i + 3), scene.objects[0].modelView);
      const direction = vec3.normalize(vec3.create(), vec3.transformMat3(vec3.create(), normals.subarray(i, i + 3), matrix));
      const at = (t) => pixelAt(vec3.scaleAndAdd(vec3.create(), base, direction, t * length));
      const [x0, y0] = at(0);
      const [x1, y1] = at(1);
      if (Math.hypot(x1 - x0, y1 - y0) < 8) continue; // seen end-on: too short to place
      for (const t of [0.5, 0.85]) {
        const [x, y] = at(t).map(Math.floor);
        const near = [-1, 0, 1].some((dy) => [-1, 0, 1].some((dx) => drawn.has((y + dy) * SIZE + x + dx)));
        assert.ok(near, `${set} normal of vertex ${i / 3} at t = ${t}: nothing drawn near pixel (${x}, ${y})`);
      }
      checked++;
    }
    assert.ok(checked >= 15, `${checked} normals checked`);
  }
});

test('object and world axes: x right of the origin on screen, hidden behind the object, and the object\'s turn with it', async () => {
  const { image } = await frame({ steps: [{ axes: { object: true, length: 1.5 } }] });
  shoot('object-axes-identity', image);
  const [red, green] = LINE_COLORS.axes.map((color) => pixelsOf(image, color));
  assert.ok(red.length >= 15 && green.length >= 15);
  // The sphere's silhouette is ~79 pixels from the centre (128, 128): the axis inside it is hidden.
  for (const [x, y] of red) assert.ok(x > 128 + 75 && Math.abs(y - 127.5) <= 1.5, `red pixel at (${x}, ${y})`);
  for (const [x, y] of green) assert.ok(y < 128 - 75 && Math.abs(x - 127.5) <= 1.5, `green pixel at (${x}, ${y})`);

  const turned = (await frame({ state: { transform: { rotate: [0, 0, 90] } }, steps: [{ axes: { object: true, world: true } }] })).image;
  shoot('object-and-world-axes', turned);
  const objectX = pixelsOf(turned, tinted(LINE_COLORS.axes[0], AXIS_TINTS.object));
  const worldX = pixelsOf(turned, tinted(LINE_COLORS.axes[0], AXIS_TINTS.world));
  assert.ok(objectX.length >= 15 && worldX.length >= 15);
  assert.ok(mean(objectX, 1) < 128 - 75 && Math.abs(mean(objectX, 0) - 127.5) <= 1.5, 'the object x axis points up');
  assert.ok(mean(worldX, 0) > 128 + 75 && Math.abs(mean(worldX, 1) - 127.5) <= 1.5, 'the world x axis points right');
});

test('the eye gizmo sits in the lower-left corner, x right and y up, over an object that fills the view', async () => {
  // A sphere 0.36 from the eye along the view's corners, nearer than the gizmo (1 in front of the eye).
  const state = { transform: { translate: [0, 0, 2.5], scale: [1.2, 1.2, 1.2] } };
  const { image } = await frame({ state, steps: [{ axes: { eye: true } }] });
  shoot('eye-gizmo', image);
  const corner = Array.from(image.data.subarray(0, 3)); // the top-left pixel
  assert.notDeepEqual(corner, BACKGROUND.slice(0, 3).map((c) => Math.round(c * 255)), 'the object covers the corners');
  const [red, green, blue] = LINE_COLORS.axes.map((color) => pixelsOf(image, tinted(color, AXIS_TINTS.eye)));
  for (const set of [red, green, blue]) {
    assert.ok(set.length >= 3, 'every axis shows');
    for (const [x, y] of set) assert.ok(x < SIZE / 4 && y > (SIZE * 3) / 4, `gizmo pixel at (${x}, ${y})`);
  }
  assert.ok(red.length >= 12 && green.length >= 12);
  assert.ok(mean(red, 0) > mean(green, 0) + 5, 'x points right');
  assert.ok(mean(green, 1) < mean(red, 1) - 5, 'y points up');
});

test('an unchanged frame makes no uniform calls, compiles nothing and builds no lines; the shared GL state owner is never wrong', async () => {
  const steps = [BOTH, { axes: { object: true, world: true, eye: true } }];
  const first = await frame({ state: NON_UNIFORM, steps });
  const second = await frame({ state: NON_UNIFORM, steps });
  assert.deepEqual(Object.keys(second.calls).filter((name) => name.startsWith('uniform')), []);
  for (const name of ['compileShader', 'linkProgram', 'bufferData']) assert.equal(second.calls[name], undefined, name);
  assert.deepEqual(second.stats, { compiles: 0, lineBuilds: 0 });
  assert.deepEqual(second.pixels, first.pixels);
  assert.deepEqual(second.restored, { program: true, depthFunc: true, depthTest: true, cullFace: true });

  const rebuilt = await frame({ state: { ...NON_UNIFORM, mesh: { segments: 24 } }, steps });
  assert.deepEqual(rebuilt.stats, { compiles: 0, lineBuilds: 1 });
  const cube = await frame({ state: { mesh: { kind: 'cube' } }, steps });
  assert.deepEqual(cube.stats, { compiles: 0, lineBuilds: 1 });
  assert.equal(cube.calls.bufferData, 4, 'the cube for the renderer (3) and its normal lines (1)');

  // The arm scene has two objects and two meshes: one line buffer each, kept while both are drawn.
  const arm = await frame({ state: { scene: 'arm' }, steps });
  shoot('arm', arm.image);
  assert.deepEqual(arm.stats, { compiles: 0, lineBuilds: 2 }, 'the base cube and the arm sphere');
  const armAgain = await frame({ state: { scene: 'arm' }, steps });
  assert.deepEqual(armAgain.stats, { compiles: 0, lineBuilds: 0 });
  assert.deepEqual(armAgain.pixels, arm.pixels);
  assert.ok(pixelsOf(arm.image, LINE_COLORS.correct).length > 300);

  // The main renderer draws as before after the lines: same program, same depth test.
  const plain = await frame({ state: NON_UNIFORM });
  await frame({ state: NON_UNIFORM, steps });
  assert.deepEqual((await frame({ state: NON_UNIFORM })).pixels, plain.pixels);
  assert.deepEqual(errors, [], 'no page errors in the whole file');
});
