// The reference renderer: draws what the page draws, on the CPU in float64, from the same scene
// (the matrices as uploaded, float32-rounded) and the same meshes. Pixel-centre sampling, clipping at
// the near plane, back-face culling with each object's front face, perspective-correct interpolation of
// the eye-space position and normals (per-fragment) or of the vertex colours (per-vertex), and one
// depth test for all the scene's objects, drawn in order as the GPU draws them.
//
// One pipeline (pipeline.js) serves the whole picture (renderReference) and a single pixel (inspectPixel,
// through locator.js).
import {
  VARYINGS, covers, depthAt, drawCalls, forEachTriangle, fragmentShader, frameOf, interpolate, nearer, to8bit, vertexStage,
} from './pipeline.js';
import { PixelLocator } from './locator.js';

export { to8bit };

/**
 * @typedef {import('../scene/scene.js').Scene} Scene
 * @typedef {import('../scene/meshes.js').Mesh} Mesh
 */

/**
 * @typedef {object} ReferenceImage
 * @property {number} width
 * @property {number} height
 * @property {Uint8ClampedArray} rgba 8-bit RGBA, rows from the top, like a PNG or a screenshot
 * @property {Uint8Array} coverage 1 where an object is drawn
 * @property {Int32Array} triangle the triangle drawn at each pixel, -1 for the background. Ids are
 *   global: the triangles of scene.objects[k] follow those of the objects before it
 * @property {Uint32Array} corners per (global) triangle, its three vertices welded by position and
 *   normal (see weldedVertices), numbered apart for every object: two triangles that share one are
 *   continuous across their meeting point, and triangles of different objects never are
 * @property {Uint8Array} tie 1 where two triangles cover the pixel at depths closer than DEPTH_TIE
 *   with colours more than a level apart (a flattened object's two sides): which one a depth buffer
 *   keeps is rounding
 */

/** @typedef {import('./locator.js').PixelInspection} PixelInspection */

/** Window-space depths closer than this are a tie: a 24-bit depth buffer resolves 2^-24 at best. */
export const DEPTH_TIE = 2 ** -20;

/**
 * @param {Scene} scene
 * @param {object} [options]
 * @param {import('../scene/meshes.js').Mesh} [options.mesh] replaces the mesh of scene.objects[0] (the
 *   other objects keep theirs); by default every object's mesh is built from its {kind, segments}
 * @param {number} [options.subpixelBits] snap window positions to 2^-bits of a pixel, as a GPU does
 *   (gl.SUBPIXEL_BITS); unsnapped if omitted
 * @param {number[]} [options.sampleOffset] [dx, dy] moves every sample point off the pixel centre, in
 *   pixels (window y up): for finding pixels whose value depends on sub-pixel rounding
 * @returns {ReferenceImage}
 */
export function renderReference(scene, { mesh, subpixelBits, sampleOffset = [0, 0] } = {}) {
  if (scene.halves) return renderHalves(scene, { mesh, subpixelBits, sampleOffset });
  const frame = frameOf(scene, subpixelBits, sampleOffset);
  const { width, height, ox, oy } = frame;
  const rgba = new Uint8ClampedArray(width * height * 4);
  const bg = scene.background.map(to8bit);
  for (let i = 0; i < width * height; i++) rgba.set(bg, i * 4);
  const coverage = new Uint8Array(width * height);
  const triangle = new Int32Array(width * height).fill(-1);
  const tie = new Uint8Array(width * height);
  const depth = new Float64Array(width * height).fill(1); // cleared to 1 once for all objects; the test is LESS

  const attr = new Float64Array(VARYINGS);
  const shadeFragment = fragmentShader(scene, attr);
  const color = [0, 0, 0];
  const w = new Float64Array(3);
  const draws = drawCalls(scene, mesh);

  for (const draw of draws) {
    forEachTriangle(draw, vertexStage(scene, draw, frame), frame, (tri, id) => {
      for (let py = tri.minY; py <= tri.maxY; py++) {
        const cy = py + 0.5 + oy;
        for (let px = tri.minX; px <= tri.maxX; px++) {
          if (!covers(tri, px + 0.5 + ox, cy, w)) continue;
          const z = depthAt(tri, w);
          const pixel = (height - 1 - py) * width + px;
          const wins = nearer(z, depth[pixel]);
          const tied = z >= 0 && triangle[pixel] >= 0 && Math.abs(z - depth[pixel]) < DEPTH_TIE;
          if (!wins && !tied) continue;
          interpolate(attr, tri, w);
          shadeFragment(color);
          const k = pixel * 4;
          const r = to8bit(color[0]), g = to8bit(color[1]), b = to8bit(color[2]);
          if (tied && Math.max(Math.abs(r - rgba[k]), Math.abs(g - rgba[k + 1]), Math.abs(b - rgba[k + 2])) > 1) {
            tie[pixel] = 1;
          }
          if (!wins) continue;
          depth[pixel] = z;
          rgba[k] = r;
          rgba[k + 1] = g;
          rgba[k + 2] = b;
          coverage[pixel] = 1;
          triangle[pixel] = id;
        }
      }
    });
  }
  return { width, height, rgba, coverage, triangle, corners: globalCorners(draws), tie };
}

/**
 * A split scene: each half drawn as the single view it is, at its own viewport, and put in its place
 * side by side. The right half's triangle and corner numbers follow the left's, so the halves never
 * count as continuous across the seam.
 * @param {Scene} scene with halves
 * @param {Parameters<typeof renderReference>[1]} options
 * @returns {ReferenceImage}
 */
function renderHalves(scene, options) {
  const [width, height] = scene.viewport;
  const out = {
    width, height,
    rgba: new Uint8ClampedArray(width * height * 4),
    coverage: new Uint8Array(width * height),
    triangle: new Int32Array(width * height).fill(-1),
    corners: new Uint32Array(0),
    tie: new Uint8Array(width * height),
  };
  let firstTriangle = 0, firstCorner = 0;
  const corners = [];
  for (const { origin, scene: view } of scene.halves ?? []) {
    const half = renderReference(view, options);
    for (let row = 0; row < height; row++) {
      // Rows from the top in both images; the halves are the full height.
      const from = row * half.width, to = row * width + origin[0];
      out.rgba.set(half.rgba.subarray(4 * from, 4 * (from + half.width)), 4 * to);
      out.coverage.set(half.coverage.subarray(from, from + half.width), to);
      out.tie.set(half.tie.subarray(from, from + half.width), to);
      for (let i = 0; i < half.width; i++) {
        const t = half.triangle[from + i];
        out.triangle[to + i] = t < 0 ? -1 : t + firstTriangle;
      }
    }
    corners.push(half.corners.map((c) => c + firstCorner));
    firstTriangle += half.corners.length / 3;
    firstCorner += half.corners.reduce((m, c) => Math.max(m, c + 1), 0);
  }
  out.corners = Uint32Array.from(corners.flatMap((c) => Array.from(c)));
  return out;
}

/** The locator behind inspectPixel: it keeps the geometry of the last scene asked about. */
const locator = new PixelLocator();

/**
 * The fragment that renderReference keeps at one pixel, found by a PixelLocator (locator.js): only
 * the triangles whose pixel box holds the pixel are rasterized, and the grid of them is kept from one
 * call to the next while the scene's geometry stays the same.
 * @param {Scene} scene
 * @param {number} x column, from the left
 * @param {number} y row, from the top (as in a screenshot or a click on the canvas)
 * @param {import('./locator.js').LocateOptions} [options] the same as renderReference's
 * @returns {PixelInspection|null} null where the background shows
 */
export function inspectPixel(scene, x, y, options = {}) {
  return locator.locate(scene, x, y, options);
}

/**
 * Whether triangles s and t meet continuously: the same triangle, or sharing a welded vertex.
 * @param {Uint32Array} corners from a ReferenceImage
 * @param {number} s a triangle, or -1 for none
 * @param {number} t a triangle, or -1 for none
 */
export function continuous(corners, s, t) {
  if (s === t) return true;
  if (s < 0 || t < 0) return false;
  for (let i = 0; i < 3; i++) {
    const c = corners[3 * s + i];
    if (c === corners[3 * t] || c === corners[3 * t + 1] || c === corners[3 * t + 2]) return true;
  }
  return false;
}

/**
 * Vertices numbered so that copies with the same position and the same normal (a UV seam, a pole)
 * get the same number, while the cube's corners, one copy per face normal, stay apart.
 * @param {import('../scene/meshes.js').Mesh} mesh
 * @returns {Uint32Array} a number per vertex, from 0 up without gaps
 */
export function weldedVertices(mesh) {
  const { positions, normals } = mesh;
  /** @type {Map<string, number>} */
  const ids = new Map();
  return Uint32Array.from({ length: positions.length / 3 }, (_, i) => {
    let key = '';
    for (let k = 0; k < 3; k++) key += `${Math.round(positions[3 * i + k] * 1e5)},${Math.round(normals[3 * i + k] * 1e5)};`;
    let id = ids.get(key);
    if (id === undefined) ids.set(key, id = ids.size);
    return id;
  });
}

/**
 * ReferenceImage.corners for all the draws: each object's welded ids, offset past the previous objects'.
 * @param {import('./pipeline.js').Draw[]} draws
 * @returns {Uint32Array}
 */
function globalCorners(draws) {
  const corners = new Uint32Array(draws.reduce((n, d) => n + d.mesh.indices.length, 0));
  let at = 0, firstCorner = 0;
  for (const { mesh } of draws) {
    const welded = weldedVertices(mesh);
    let count = 0;
    for (const i of mesh.indices) {
      corners[at++] = welded[i] + firstCorner;
      count = Math.max(count, welded[i] + 1);
    }
    firstCorner += count;
  }
  return corners;
}
