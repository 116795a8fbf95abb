// The GPU against the float64 reference renderer (src/reference/) for every preset and for seeded
// random scenes: interior pixels within 1 level per channel; in the edge band (within 1 px of a
// silhouette, crease, occlusion or depth tie, where rasterizers legitimately differ) only a few pixels,
// bounded by its length (see oracle.js).
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { PRESETS, presetState } from '../../src/scene/presets.js';
import { to8bit } from '../../src/reference/rasterizer.js';
import { renderAnalyticSphere } from '../../src/reference/analytic-sphere.js';
import { compareImages, coverageOf, edgeBand, errorHeatmap } from '../../src/reference/metrics.js';
import { validate } from '../../src/scene/state.js';
import { randomState } from '../support/random-state.js';
import { OUTPUT_DIR, screenshotCanvas, startSession } from './harness.js';
import { describeResult, measureState, openTarget, writeImage } from './oracle.js';

const RANDOM_STATES = Number(process.env.ACCURACY_STATES ?? 60);
const FIRST_SEED = Number(process.env.ACCURACY_SEED ?? 1);

let session;
let large;
let small;
before(async () => {
  session = await startSession();
  large = await openTarget(session.browser, session.url, 512);
  small = await openTarget(session.browser, session.url, 256);
});
after(async () => { await session?.close(); });

for (const name of Object.keys(PRESETS)) {
  test(`preset ${name}: the GPU matches the float64 reference`, async () => {
    const state = presetState(name);
    // The line overlays are not part of the reference picture; tests/browser/lines.test.js covers them.
    state.view.normals = state.view.axes = state.view.tangents = false;
    const result = await measureState(large, `accuracy-${name}`, state);
    assert.ok(result.ok, `${name}: ${describeResult(result)}`);
    assert.deepEqual(large.errors, []);
  });
}

// The light theme's background: the pictures whose point rests on it, against the reference on it.
for (const name of ['lecture', 'ambient-only', 'diffuse-only', 'normal-error']) {
  test(`preset ${name} on the light background: the GPU matches the float64 reference`, async () => {
    const state = { ...presetState(name), background: /** @type {const} */ ('light') };
    const result = await measureState(large, `accuracy-light-${name}`, state);
    assert.ok(result.ok, `${name}: ${describeResult(result)}`);
    assert.deepEqual(large.errors, []);
  });
}

// The letter F, the one mesh without a mirror symmetry, in every shading mode, plain and mirrored, lit
// from the side by a point light so each face gets its own shade, and in the error view.
const LETTER_STATES = {
  'per-fragment': { shading: 'fragment' },
  'per-vertex': { shading: 'vertex' },
  'mirrored in y, per-vertex': { shading: 'vertex', transform: { scale: [1, -1, 1] } },
  'the naive M in the error view': { transform: { scale: [1.4, 0.7, 1] }, view: { normalMatrix: 'naive', output: 'normal-error' } },
};
for (const [name, patch] of Object.entries(LETTER_STATES)) {
  test(`the letter F, ${name}: the GPU matches the float64 reference`, async () => {
    const base = { mesh: { kind: 'letter-f' }, transform: { rotate: [-20, 35, 10] }, lights: [{ type: 'point', position: [2, 1.5, 2] }] };
    const { state, messages } = validate({ ...patch, transform: { ...base.transform, ...patch.transform } }, validate(base).state);
    assert.deepEqual(messages, []);
    const result = await measureState(large, `accuracy-letter-${name.replace(/\W+/g, '-')}`, state);
    assert.ok(result.ok, `${name}: ${describeResult(result)}`);
    assert.deepEqual(large.errors, []);
  });
}

test(`${RANDOM_STATES} seeded random scenes: the GPU matches the float64 reference`, async () => {
  const failures = [];
  const rows = [];
  for (let seed = FIRST_SEED; seed < FIRST_SEED + RANDOM_STATES; seed++) {
    const state = randomState(seed);
    const result = await measureState(small, `accuracy-seed-${seed}`, state);
    rows.push([seed, result.interior.max, result.band.over1, result.band.pixels]);
    if (!result.ok) failures.push(`seed ${seed} (${state.mesh.kind}, ${state.shading}; replay: ACCURACY_SEED=${seed} ACCURACY_STATES=1): ${describeResult(result)}`);
  }
  if (process.env.ACCURACY_REPORT) console.log(`seed\tinterior max\tband over 1\tband pixels\n${rows.map((r) => r.join('\t')).join('\n')}`);
  assert.deepEqual(failures, []);
  assert.deepEqual(small.errors, []);
});

test('the 256-segment sphere, per-fragment, matches the analytic sphere within 2 levels inside', async () => {
  for (const [name, patch] of [['lecture', {}], ['non-uniform-scale', presetState('non-uniform-scale')], ['high-shininess', presetState('high-shininess')]]) {
    const { state } = validate({ ...patch, mesh: { kind: 'sphere', segments: 256 }, shading: 'fragment' });
    const { page } = large;
    await page.bringToFront();
    const scene = await page.evaluate(async (s) => { await window.demo.set(s); return window.demo.scene(); }, state);
    const gpu = await screenshotCanvas(page);
    const exact = renderAnalyticSphere(scene);
    const band = edgeBand(512, 512, coverageOf(gpu.data, scene.background.map(to8bit)), exact);
    const stats = compareImages(gpu.data, exact.rgba, band.map((b) => 1 - b));
    let files = '';
    if (stats.max > 2) {
      const base = path.join(OUTPUT_DIR, `analytic-${name}`);
      files = [
        writeImage(`${base}.gpu.png`, 512, 512, gpu.data),
        writeImage(`${base}.analytic.png`, 512, 512, exact.rgba),
        writeImage(`${base}.heatmap.png`, 512, 512, errorHeatmap(gpu.data, exact.rgba, band)),
      ].join(', ');
    }
    assert.ok(stats.max <= 2, `${name}: interior max ${stats.max} levels, mean ${stats.mean.toFixed(3)} ${files}`);
  }
});
