// Holds what the GPU drew to the float64 reference renderer (src/reference/): the shared procedure of
// the accuracy, guard and fuzz tests. On a failure it writes the GPU image, the reference and an error
// heatmap to test-output/ and names them.
import assert from 'node:assert/strict';
import { mkdirSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { PNG } from 'pngjs';
import { renderReference, to8bit } from '../../src/reference/rasterizer.js';
import { compareImages, coverageOf, edgeBand, errorHeatmap } from '../../src/reference/metrics.js';
import { OUTPUT_DIR, inRenderer, openPage, readCanvasPixels } from './harness.js';

/** Interior tolerance, in 8-bit levels per channel: one rounding step of the 8-bit output. */
export const INTERIOR_MAX = 1;
/**
 * Band pixels off by more than a level, as a share of the band. The band is about 3 px wide along
 * every silhouette, crease and occlusion, so this bounds them by the edges' length: at most 0.15 per
 * pixel of edge. A band pixel differs when the two rasterizers disagree about which side of an edge
 * its centre lies on (the reference snaps vertices to the GPU's sub-pixel grid, but the GPU evaluates
 * edges in fixed point, the reference in float64), which happens only for centres within rounding
 * distance of an edge. Measured over 300 seeds: at most 3.1% of a band, median 0.
 */
export const BAND_SHARE = 0.05;

/**
 * Opens the page at size×size for comparisons.
 * @returns {Promise<{page, errors: string[], size: number, subpixelBits: number}>}
 */
export async function openTarget(browser, url, size) {
  const { page, errors } = await openPage(browser, `${url}?size=${size}`);
  // The GPU snaps vertex positions to 2^-SUBPIXEL_BITS of a pixel (4 in SwiftShader); so does the reference.
  const subpixelBits = await inRenderer(page, (gl) => gl.getParameter(gl.SUBPIXEL_BITS));
  return { page, errors, size, subpixelBits };
}

export function writeImage(file, width, height, rgba) {
  const png = new PNG({ width, height });
  png.data.set(rgba);
  mkdirSync(path.dirname(file), { recursive: true });
  writeFileSync(file, PNG.sync.write(png));
  return file;
}

/**
 * Compares what the target's canvas shows now with the reference for the scene it drew.
 * @returns {Promise<{ok: boolean, interior, band, glError: number, files?: string[]}>}
 */
/**
 * Lets go of the inspected pixel, as a person would (Escape on the focused canvas), and waits for the
 * frame without its arrows: a whole-picture comparison after an inspection needs it.
 * @param {import('puppeteer').Page} page
 */
export async function letGoOfPixel(page) {
  const frames = await page.evaluate(() => (window.demo.inspected() ? window.demo.stats().frames : null));
  if (frames === null) return; // nothing inspected, nothing drawn over the picture
  await page.focus('#view');
  await page.keyboard.press('Escape');
  await page.waitForFunction((n) => window.demo.inspected() === null && window.demo.stats().frames > n, {}, frames);
  await page.evaluate(() => window.demo.settled());
}

export async function compareCanvas(target, name) {
  const { page, subpixelBits } = target;
  const scene = await page.evaluate(() => window.demo.scene());
  const glError = await inRenderer(page, (gl) => gl.getError());
  // The drawing buffer itself (byte for byte the screenshot, see page.test.js), without the DOM on top
  // of the canvas, such as the pixel inspector's marker.
  const gpu = await readCanvasPixels(page);
  return compareImage(gpu.data, scene, { glError, subpixelBits, name });
}

/**
 * Compares an image (8-bit RGBA, rows from the top, the scene's viewport size) with the reference for the scene.
 * @returns {{ok: boolean, interior, band, glError: number, files?: string[]}}
 */
export function compareImage(pixels, scene, { glError = 0, subpixelBits, name }) {
  const [width, height] = scene.viewport;
  const reference = renderReference(scene, { subpixelBits });
  const band = edgeBand(width, height, coverageOf(pixels, scene.background.map(to8bit)), reference);
  let interior = band.map((b) => 1 - b);
  const result = {
    interior: compareImages(pixels, reference.rgba, interior),
    band: compareImages(pixels, reference.rgba, band),
    glError,
    finite: scene.objects[0].modelView.concat(scene.objects[0].normalMatrix, scene.projection).every(Number.isFinite),
    unstable: 0,
  };
  if (result.interior.over1 > 0 || result.band.over1 > BAND_SHARE * result.band.pixels) {
    // Forgive only pixels the reference itself cannot pin down at the GPU's precision: those whose
    // value moves by more than a level when the sample point moves by one sub-pixel step. (The GPU
    // transforms vertices in float32, the reference in float64; a vertex near a rounding boundary of
    // the sub-pixel grid snaps one whole step either way.)
    const unstable = unstablePixels(scene, reference, subpixelBits);
    result.unstable = unstable.reduce((n, u) => n + u, 0);
    interior = interior.map((v, i) => v && !unstable[i]);
    result.interior = compareImages(pixels, reference.rgba, interior);
    result.band = compareImages(pixels, reference.rgba, band.map((v, i) => v && !unstable[i]));
  }
  result.ok = result.interior.max <= INTERIOR_MAX && result.band.over1 <= BAND_SHARE * result.band.pixels &&
    glError === 0 && result.finite;
  if (!result.ok) {
    const base = path.join(OUTPUT_DIR, `${name}`);
    result.files = [
      writeImage(`${base}.gpu.png`, width, height, pixels),
      writeImage(`${base}.reference.png`, width, height, reference.rgba),
      writeImage(`${base}.heatmap.png`, width, height, errorHeatmap(pixels, reference.rgba, band)),
    ];
  }
  return result;
}

/** Pixels whose reference colour changes by more than a level under a shift of ±2^-bits px in x or y. */
function unstablePixels(scene, reference, subpixelBits) {
  const h = 2 ** -subpixelBits;
  const unstable = new Uint8Array(reference.rgba.length / 4);
  for (const offset of [[h, 0], [-h, 0], [0, h], [0, -h]]) {
    const moved = renderReference(scene, { subpixelBits, sampleOffset: offset }).rgba;
    for (let i = 0; i < unstable.length; i++) {
      for (let c = 0; c < 3; c++) if (Math.abs(moved[4 * i + c] - reference.rgba[4 * i + c]) > 1) unstable[i] = 1;
    }
  }
  return unstable;
}

/** Sets a whole state through window.demo.set and compares the frame it drew. */
export async function measureState(target, name, state) {
  await target.page.bringToFront(); // a page in the background gets no animation frames
  await target.page.evaluate((s) => window.demo.set(s), state);
  assert.deepEqual(await target.page.evaluate(() => window.demo.get()), state, 'the page took the state as given');
  return compareCanvas(target, name);
}

/** One line for a failure message. */
export function describeResult(result) {
  const { interior, band } = result;
  return `interior max ${interior.max} (per channel ${interior.maxPerChannel}) at pixel ${interior.worstPixel}, ` +
    `${interior.over1} interior pixels over 1 level; band: ${band.over1} of ${band.pixels} pixels over 1 level; ` +
    `${result.unstable} pixels unstable at sub-pixel precision left out; ` +
    `gl.getError() ${result.glError}${result.finite ? '' : '; non-finite matrices'}` +
    (result.files ? `\n  ${result.files.join('\n  ')}` : '');
}
