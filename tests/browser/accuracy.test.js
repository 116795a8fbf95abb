// The GPU against the float64 reference renderer (src/reference/) for every preset and for seeded
// random scenes: interior pixels within 1 level per channel; in the edge band (within 1 px of a
// silhouette or crease, where rasterizers legitimately differ) only a few pixels, bounded by its length.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { PNG } from 'pngjs';
import { PRESETS, presetState } from '../../src/scene/presets.js';
import { renderReference, to8bit } from '../../src/reference/rasterizer.js';
import { renderAnalyticSphere } from '../../src/reference/analytic-sphere.js';
import { compareImages, coverageOf, edgeBand, errorHeatmap } from '../../src/reference/metrics.js';
import { validate } from '../../src/scene/state.js';
import { randomState } from '../support/random-state.js';
import { OUTPUT_DIR, openPage, screenshotCanvas, startSession } from './harness.js';

const RANDOM_STATES = Number(process.env.ACCURACY_STATES ?? 60);
const FIRST_SEED = Number(process.env.ACCURACY_SEED ?? 1);
/** Interior tolerance, in 8-bit levels per channel: one rounding step of the 8-bit output. */
const INTERIOR_MAX = 1;
/**
 * Band pixels off by more than a level, as a share of the band. The band is about 3 px wide along
 * every silhouette, crease and occlusion, so this bounds them by the edges' length: at most 0.15 per
 * pixel of edge. A band pixel differs when the two rasterizers disagree about which side of an edge
 * its centre lies on (the reference snaps vertices to the GPU's sub-pixel grid, but the GPU evaluates
 * edges in fixed point, the reference in float64), which happens only for centres within rounding
 * distance of an edge. Measured over 300 seeds: at most 3.1% of a band, median 0.
 */
const BAND_SHARE = 0.05;

let session;
let pages;
/** The GPU snaps vertex positions to 2^-SUBPIXEL_BITS of a pixel (4 in SwiftShader); so does the reference. */
let subpixelBits;
before(async () => {
  session = await startSession();
  pages = {
    512: (await openPage(session.browser, `${session.url}?size=512`)),
    256: (await openPage(session.browser, `${session.url}?size=256`)),
  };
  subpixelBits = await pages[256].page.evaluate(() => {
    const gl = document.getElementById('view').getContext('webgl2');
    return gl.getParameter(gl.SUBPIXEL_BITS);
  });
});
after(async () => { await session?.close(); });

function writeImage(file, width, height, rgba) {
  const png = new PNG({ width, height });
  png.data.set(rgba);
  mkdirSync(path.dirname(file), { recursive: true });
  writeFileSync(file, PNG.sync.write(png));
  return file;
}

/** Draws a state on the GPU and with the reference; returns the comparison, writing PNGs on failure. */
async function measure(name, state, size) {
  const { page, errors } = pages[size];
  await page.bringToFront(); // a page in the background gets no animation frames
  const scene = await page.evaluate(async (s) => {
    await window.demo.set(s);
    return window.demo.scene();
  }, state);
  assert.deepEqual(await page.evaluate(() => window.demo.get()), state, 'the page took the state as given');
  const gpu = await screenshotCanvas(page);
  const reference = renderReference(scene, { subpixelBits });
  const band = edgeBand(size, size, coverageOf(gpu.data, scene.background.map(to8bit)), reference);
  const interior = band.map((b) => 1 - b);
  const result = {
    interior: compareImages(gpu.data, reference.rgba, interior),
    band: compareImages(gpu.data, reference.rgba, band),
    errors: errors.splice(0),
  };
  result.ok = result.interior.max <= INTERIOR_MAX && result.band.over1 <= BAND_SHARE * result.band.pixels;
  if (!result.ok) {
    const base = path.join(OUTPUT_DIR, `accuracy-${name}`);
    result.files = [
      writeImage(`${base}.gpu.png`, size, size, gpu.data),
      writeImage(`${base}.reference.png`, size, size, reference.rgba),
      writeImage(`${base}.heatmap.png`, size, size, errorHeatmap(gpu.data, reference.rgba, band)),
    ];
  }
  return result;
}

function describe(result) {
  const { interior, band } = result;
  const worst = interior.worstPixel;
  return `interior max ${interior.max} (per channel ${interior.maxPerChannel}) at pixel ${worst}, ` +
    `${interior.over1} interior pixels over 1 level; band: ${band.over1} of ${band.pixels} pixels over 1 level` +
    (result.files ? `\n  ${result.files.join('\n  ')}` : '');
}

for (const name of Object.keys(PRESETS)) {
  test(`preset ${name}: the GPU matches the float64 reference`, async () => {
    const result = await measure(name, presetState(name), 512);
    assert.ok(result.ok, `${name}: ${describe(result)}`);
    assert.deepEqual(result.errors, []);
  });
}

test(`${RANDOM_STATES} seeded random scenes: the GPU matches the float64 reference`, async () => {
  const failures = [];
  const rows = [];
  for (let seed = FIRST_SEED; seed < FIRST_SEED + RANDOM_STATES; seed++) {
    const state = randomState(seed);
    const result = await measure(`seed-${seed}`, state, 256);
    rows.push([seed, result.interior.max, result.band.over1, result.band.pixels]);
    if (!result.ok) failures.push(`seed ${seed} (${state.mesh.kind}, ${state.shading}; replay: ACCURACY_SEED=${seed} ACCURACY_STATES=1): ${describe(result)}`);
  }
  if (process.env.ACCURACY_REPORT) console.log(`seed\tinterior max\tband over 1\tband pixels\n${rows.map((r) => r.join('\t')).join('\n')}`);
  assert.deepEqual(failures, []);
});

test('the 256-segment sphere, per-fragment, matches the analytic sphere within 2 levels inside', async () => {
  for (const [name, patch] of [['lecture', {}], ['non-uniform-scale', presetState('non-uniform-scale')], ['high-shininess', presetState('high-shininess')]]) {
    const { state } = validate({ ...patch, mesh: { kind: 'sphere', segments: 256 }, shading: 'fragment' });
    const { page } = pages[512];
    await page.bringToFront();
    const scene = await page.evaluate(async (s) => { await window.demo.set(s); return window.demo.scene(); }, state);
    const gpu = await screenshotCanvas(page);
    const exact = renderAnalyticSphere(scene);
    const band = edgeBand(512, 512, coverageOf(gpu.data, scene.background.map(to8bit)), exact);
    const stats = compareImages(gpu.data, exact.rgba, band.map((b) => 1 - b));
    let files = '';
    if (stats.max > 2) {
      const base = path.join(OUTPUT_DIR, `analytic-${name}`);
      files = ['gpu', 'analytic'].map((k, i) => writeImage(`${base}.${k}.png`, 512, 512, [gpu.data, exact.rgba][i])).join(', ');
      files += `, ${writeImage(`${base}.heatmap.png`, 512, 512, errorHeatmap(gpu.data, exact.rgba, band))}`;
    }
    assert.ok(stats.max <= 2, `${name}: interior max ${stats.max} levels, mean ${stats.mean.toFixed(3)} ${files}`);
  }
});
