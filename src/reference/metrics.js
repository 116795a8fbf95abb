// Error metrics between two 8-bit RGBA images over a mask of pixels, and the edge band where
// rasterizers legitimately disagree: pixels within 1 px of a silhouette, of a crease (the cube's
// edges) or of an occlusion (the torus hiding part of itself), where the colour jumps, and pixels
// where two sides of a flattened object tie in depth.
import { continuous } from './rasterizer.js';

/**
 * Where an image differs from its background colour: the coverage of a GPU image, whose own
 * coverage cannot be read back. (A surface pixel that is exactly the background colour counts as
 * background; that only widens the band around it.)
 * @param {Uint8Array|Uint8ClampedArray} rgba (a node Buffer is a Uint8Array)
 * @param {number[]} background 8-bit RGB
 * @returns {Uint8Array} 1 where covered
 */
export function coverageOf(rgba, background) {
  const out = new Uint8Array(rgba.length / 4);
  for (let i = 0; i < out.length; i++) {
    out[i] = rgba[4 * i] !== background[0] || rgba[4 * i + 1] !== background[1] || rgba[4 * i + 2] !== background[2] ? 1 : 0;
  }
  return out;
}

/**
 * Pixels within 1 px of a discontinuity: a neighbour (of the 8 around them) whose coverage differs in
 * either image, or, in the reference, that shows a triangle sharing no welded vertex with theirs
 * (across a crease or an occlusion the shading jumps, and which side a pixel centre falls on is the
 * rasterizers' rounding), or is a depth tie (see ReferenceImage.tie). Triangles that share a vertex
 * meet continuously.
 * @param {number} width
 * @param {number} height
 * @param {ArrayLike<number>} coverage the other image's coverage (see coverageOf)
 * @param {import('./rasterizer.js').ReferenceImage} reference
 * @returns {Uint8Array} 1 in the band
 */
export function edgeBand(width, height, coverage, reference) {
  const { triangle, corners, tie } = reference;
  const band = new Uint8Array(width * height);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const i = y * width + x;
      for (let dy = -1; dy <= 1 && !band[i]; dy++) {
        for (let dx = -1; dx <= 1; dx++) {
          const xx = x + dx;
          const yy = y + dy;
          if (xx < 0 || yy < 0 || xx >= width || yy >= height) continue;
          const j = yy * width + xx;
          if (coverage[j] !== coverage[i] || tie[j] || !continuous(corners, triangle[i], triangle[j])) {
            band[i] = 1;
            break;
          }
        }
      }
    }
  }
  return band;
}

/**
 * @typedef {object} ErrorStats
 * @property {number} pixels pixels compared
 * @property {number[]} maxPerChannel max |a − b| per RGB channel, in 8-bit levels
 * @property {number} max the largest of maxPerChannel
 * @property {number} mean mean |a − b| over the compared pixels and RGB channels
 * @property {number} over1 pixels with some channel off by more than 1 level
 * @property {number} over1Share over1 / pixels
 * @property {number} psnr in dB, from the mean squared RGB error (Infinity when equal)
 * @property {number} worstPixel index of a pixel with the largest error, or -1
 */

/**
 * @param {ArrayLike<number>} a RGBA
 * @param {ArrayLike<number>} b RGBA, same size
 * @param {ArrayLike<number>} [mask] compare only where mask is truthy (default: every pixel)
 * @returns {ErrorStats}
 */
export function compareImages(a, b, mask) {
  if (a.length !== b.length) throw new Error(`compareImages(): sizes differ (${a.length} and ${b.length} bytes)`);
  const maxPerChannel = [0, 0, 0];
  let pixels = 0, sum = 0, sumSquares = 0, over1 = 0, worst = 0, worstPixel = -1;
  for (let i = 0; i < a.length / 4; i++) {
    if (mask && !mask[i]) continue;
    pixels++;
    let pixelMax = 0;
    for (let c = 0; c < 3; c++) {
      const e = Math.abs(a[4 * i + c] - b[4 * i + c]);
      sum += e;
      sumSquares += e * e;
      if (e > maxPerChannel[c]) maxPerChannel[c] = e;
      if (e > pixelMax) pixelMax = e;
    }
    if (pixelMax > 1) over1++;
    if (pixelMax > worst) { worst = pixelMax; worstPixel = i; }
  }
  const mse = pixels ? sumSquares / (3 * pixels) : 0;
  return {
    pixels,
    maxPerChannel,
    max: Math.max(...maxPerChannel),
    mean: pixels ? sum / (3 * pixels) : 0,
    over1,
    over1Share: pixels ? over1 / pixels : 0,
    psnr: mse === 0 ? Infinity : 10 * Math.log10((255 * 255) / mse),
    worstPixel,
  };
}

/**
 * An error heatmap: black where equal, blue at 1 level, red to yellow from 2 levels up; band pixels
 * that are within 1 level are dark grey, so the band's outline shows.
 * @param {ArrayLike<number>} a RGBA
 * @param {ArrayLike<number>} b RGBA, as long as a
 * @param {ArrayLike<number>|null} [band] per pixel, non-zero in the band
 * @returns {Uint8ClampedArray} RGBA
 */
export function errorHeatmap(a, b, band) {
  const out = new Uint8ClampedArray(a.length);
  for (let i = 0; i < a.length / 4; i++) {
    let e = 0;
    for (let c = 0; c < 3; c++) e = Math.max(e, Math.abs(a[4 * i + c] - b[4 * i + c]));
    const rgb = e === 0 ? [0, 0, 0] : e === 1 ? [0, 0, 170] : [255, Math.min(255, (e - 2) * 16), 0];
    if (e <= 1 && band && band[i]) rgb.splice(0, 3, 60, 60, 60);
    out.set([...rgb, 255], i * 4);
  }
  return out;
}
