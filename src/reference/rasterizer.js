// The reference renderer: draws what the page draws, on the CPU in float64, from the same scene
// (the matrices as uploaded, float32-rounded) and the same meshes. Pixel-centre sampling, clipping at
// the near plane, back-face culling with each object's front face, perspective-correct interpolation of
// the eye-space position and normals (per-fragment) or of the vertex colours (per-vertex), and one
// depth test for all the scene's objects, drawn in order as the GPU draws them.
//
// One pipeline serves the whole picture (renderReference) and a single pixel (inspectPixel):
//   drawCalls      the scene's objects, each with its mesh and its first global triangle id
//   vertexStage    every vertex of one object at once: clip position, varyings, window position
//   forEachTriangle  primitive assembly: near clipping, then setUp (culling, fill-rule owners, box)
//   covers / depthAt / interpolate   the fragment rules at one sample point
//   nearer         the LESS depth test
//   fragmentShader the colour of a fragment from its varyings: lighting, Gouraud, or normal error
import { createMesh, meshKey } from '../scene/meshes.js';
import { newTerms, shade } from '../lighting/equation.js';
import { angleDegrees, normalErrorColor } from '../lighting/normal-error.js';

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

/**
 * What the inspector shows about one pixel: the fragment that won the depth test there.
 * @typedef {object} PixelInspection
 * @property {number} object its index in scene.objects
 * @property {string} name that object's name
 * @property {number} triangle its global triangle id, as in ReferenceImage.triangle
 * @property {number[]} positionEye interpolated p_eye
 * @property {number[]} normalEye the interpolated normal the lighting uses (normalMatrix · n), not normalized
 * @property {number[]} correctNormalEye the interpolated correctNormalMatrix · n, not normalized
 * @property {number[]} color RGB in [0, 1]: what the reference computes there (the lighting, the
 *   interpolated Gouraud colour, or the normal-error colour)
 * @property {number[]} rgba8 [r, g, b, 255], the pixel as renderReference draws it
 */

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
 * The fragment that renderReference keeps at one pixel, found by rasterizing only the triangles whose
 * pixel box (the range renderReference loops over) holds the pixel.
 * @param {Scene} scene
 * @param {number} x column, from the left
 * @param {number} y row, from the top (as in a screenshot or a click on the canvas)
 * @param {object} [options] the same as renderReference's
 * @param {number} [options.subpixelBits]
 * @param {import('../scene/meshes.js').Mesh} [options.mesh] replaces the mesh of scene.objects[0]
 * @param {number[]} [options.sampleOffset]
 * @returns {PixelInspection|null} null where the background shows
 */
export function inspectPixel(scene, x, y, { subpixelBits, mesh, sampleOffset = [0, 0] } = {}) {
  const frame = frameOf(scene, subpixelBits, sampleOffset);
  const { width, height } = frame;
  if (!Number.isInteger(x) || !Number.isInteger(y) || x < 0 || y < 0 || x >= width || y >= height) {
    throw new RangeError(`inspectPixel(): (${x}, ${y}) is not a pixel of the ${width}×${height} canvas`);
  }
  const px = x, py = height - 1 - y; // window rows go up
  const cx = px + 0.5 + frame.ox, cy = py + 0.5 + frame.oy;
  const w = new Float64Array(3);
  const attr = new Float64Array(VARYINGS);
  let nearest = 1; // the cleared depth
  /** @type {{draw: any, id: number, varyings: Float64Array}|null} */
  let winner = null;
  for (const draw of drawCalls(scene, mesh)) {
    forEachTriangle(draw, vertexStage(scene, draw, frame), frame, (tri, id) => {
      if (px < tri.minX || px > tri.maxX || py < tri.minY || py > tri.maxY) return;
      if (!covers(tri, cx, cy, w)) return;
      const z = depthAt(tri, w);
      if (!nearer(z, nearest)) return;
      nearest = z;
      interpolate(attr, tri, w);
      winner = { draw, id, varyings: attr.slice() };
    });
  }
  if (!winner) return null;
  attr.set(winner.varyings);
  const color = fragmentShader(scene, attr)([0, 0, 0]);
  const slot = (at) => Array.from(attr.subarray(at, at + 3));
  return {
    object: winner.draw.index,
    name: winner.draw.name,
    triangle: winner.id,
    positionEye: slot(POSITION),
    normalEye: slot(NORMAL),
    correctNormalEye: slot(CORRECT_NORMAL),
    color,
    rgba8: [to8bit(color[0]), to8bit(color[1]), to8bit(color[2]), 255],
  };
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

/** GL's conversion of a colour in [0, 1] to an 8-bit normalized integer. */
export function to8bit(c) {
  return Math.round(Math.min(1, Math.max(0, c)) * 255);
}

/**
 * Vertices numbered so that copies with the same position and the same normal (a UV seam, a pole)
 * get the same number, while the cube's corners, one copy per face normal, stay apart.
 * @param {import('../scene/meshes.js').Mesh} mesh
 * @returns {Uint32Array} a number per vertex, from 0 up without gaps
 */
export function weldedVertices(mesh) {
  const { positions, normals } = mesh;
  const ids = new Map();
  return Uint32Array.from({ length: positions.length / 3 }, (_, i) => {
    let key = '';
    for (let k = 0; k < 3; k++) key += `${Math.round(positions[3 * i + k] * 1e5)},${Math.round(normals[3 * i + k] * 1e5)};`;
    if (!ids.has(key)) ids.set(key, ids.size);
    return ids.get(key);
  });
}

// ---- The scene's draw calls ----------------------------------------------------------------------

/**
 * The objects to draw, in order: scene.objects, each with its built mesh (options.mesh replaces the
 * first one's) and the global id of its first triangle.
 * @param {Scene} scene
 * @param {Mesh} [meshOverride]
 */
function drawCalls(scene, meshOverride) {
  let firstTriangle = 0;
  return scene.objects.map((object, index) => {
    const mesh = index === 0 && meshOverride ? meshOverride : meshOf(object.mesh);
    const draw = { ...object, index, mesh, firstTriangle };
    firstTriangle += mesh.indices.length / 3;
    return draw;
  });
}

/** ReferenceImage.corners for all the draws: each object's welded ids, offset past the previous objects'. */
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

/**
 * Meshes are pure functions of kind and segments and are never modified here, so the last few built
 * are kept: a click on the inspector should not rebuild a 256-segment sphere.
 */
const meshCache = new Map();
const MESH_CACHE_SIZE = 4;

function meshOf({ kind, segments }) {
  const key = meshKey({ kind, segments });
  let mesh = meshCache.get(key);
  if (mesh) {
    meshCache.delete(key); // re-inserted below as the most recently used
  } else {
    mesh = createMesh(kind, segments);
    if (meshCache.size >= MESH_CACHE_SIZE) meshCache.delete(meshCache.keys().next().value);
  }
  meshCache.set(key, mesh);
  return mesh;
}

// ---- Vertex stage --------------------------------------------------------------------------------

// Each vertex's varyings, interpolated perspective-correctly over a triangle.
const POSITION = 0;       // p_eye = MV · p
const NORMAL = 3;         // normalMatrix · n, the normal the lighting uses
const CORRECT_NORMAL = 6; // correctNormalMatrix · n
const GOURAUD = 9;        // the colour lit at the vertex (per-vertex shading only)
const VARYINGS = 12;

/**
 * What the fragments of a scene show: 'normal-error', or the lighting 'vertex' or 'fragment' shaded.
 * @param {Scene} scene
 */
function outputOf(scene) {
  if (scene.view.output === 'normal-error') return 'normal-error';
  return scene.shading === 'vertex' ? 'vertex' : 'fragment';
}

/** Vertices as flat arrays: clip position (4), window position x, y, z, 1/w (4) and varyings per vertex. */
class Vertices {
  constructor(count) {
    this.clip = new Float64Array(4 * count);
    this.window = new Float64Array(4 * count);
    this.varyings = new Float64Array(VARYINGS * count);
  }
}

/** The viewport size, the sub-pixel snapping and the sample point's offset from the pixel centre. */
/**
 * @param {Scene} scene
 * @param {number|undefined} subpixelBits
 * @param {number[]} sampleOffset
 */
function frameOf(scene, subpixelBits, [ox, oy]) {
  const [width, height] = scene.viewport;
  const snap = subpixelBits === undefined ? (x) => x : ((k) => (x) => Math.round(x * k) / k)(2 ** subpixelBits);
  return { width, height, snap, ox, oy };
}

/**
 * Vertex shader and viewport transform, for every vertex of one draw's mesh.
 * @param {Scene} scene
 */
function vertexStage(scene, draw, frame) {
  const { modelView: MV, normalMatrix: N, correctNormalMatrix: C } = draw;
  const P = scene.projection;
  const { positions, normals } = draw.mesh;
  const count = positions.length / 3;
  const out = new Vertices(count);
  const { clip, varyings: a } = out;
  const gouraud = outputOf(scene) === 'vertex';
  const terms = newTerms();
  const eye = [0, 0, 0], normal = [0, 0, 0], color = [0, 0, 0];
  for (let i = 0; i < count; i++) {
    const x = positions[3 * i], y = positions[3 * i + 1], z = positions[3 * i + 2];
    const ex = MV[0] * x + MV[4] * y + MV[8] * z + MV[12];
    const ey = MV[1] * x + MV[5] * y + MV[9] * z + MV[13];
    const ez = MV[2] * x + MV[6] * y + MV[10] * z + MV[14];
    const ew = MV[3] * x + MV[7] * y + MV[11] * z + MV[15];
    clip[4 * i] = P[0] * ex + P[4] * ey + P[8] * ez + P[12] * ew;
    clip[4 * i + 1] = P[1] * ex + P[5] * ey + P[9] * ez + P[13] * ew;
    clip[4 * i + 2] = P[2] * ex + P[6] * ey + P[10] * ez + P[14] * ew;
    clip[4 * i + 3] = P[3] * ex + P[7] * ey + P[11] * ez + P[15] * ew;
    toWindow(out, i, frame);

    const nx = normals[3 * i], ny = normals[3 * i + 1], nz = normals[3 * i + 2];
    const v = VARYINGS * i;
    a[v + POSITION] = ex; a[v + POSITION + 1] = ey; a[v + POSITION + 2] = ez;
    a[v + NORMAL] = N[0] * nx + N[3] * ny + N[6] * nz;
    a[v + NORMAL + 1] = N[1] * nx + N[4] * ny + N[7] * nz;
    a[v + NORMAL + 2] = N[2] * nx + N[5] * ny + N[8] * nz;
    a[v + CORRECT_NORMAL] = C[0] * nx + C[3] * ny + C[6] * nz;
    a[v + CORRECT_NORMAL + 1] = C[1] * nx + C[4] * ny + C[7] * nz;
    a[v + CORRECT_NORMAL + 2] = C[2] * nx + C[5] * ny + C[8] * nz;
    if (gouraud) {
      eye[0] = ex; eye[1] = ey; eye[2] = ez;
      for (let k = 0; k < 3; k++) normal[k] = a[v + NORMAL + k];
      shade(color, eye, normal, scene, terms);
      a[v + GOURAUD] = color[0]; a[v + GOURAUD + 1] = color[1]; a[v + GOURAUD + 2] = color[2];
    }
  }
  return out;
}

/** Perspective division and viewport transform of vertex i, snapped to the sub-pixel grid. */
function toWindow(vertices, i, { width, height, snap }) {
  const { clip, window } = vertices;
  const w = clip[4 * i + 3];
  window[4 * i] = snap((clip[4 * i] / w + 1) * 0.5 * width);
  window[4 * i + 1] = snap((clip[4 * i + 1] / w + 1) * 0.5 * height);
  window[4 * i + 2] = (clip[4 * i + 2] / w + 1) * 0.5;
  window[4 * i + 3] = 1 / w;
}

// ---- Primitive assembly and triangle set-up ------------------------------------------------------

/** Whether vertex i is on the kept side of the near plane z = -w (GL clip space). */
function inFront(vertices, i) {
  return vertices.clip[4 * i + 2] + vertices.clip[4 * i + 3] >= 0;
}

/**
 * Calls visit(tri, id) for every window-space triangle of the draw that is not culled: a mesh
 * triangle, or a piece of one cut by the near plane. `tri` is reused from call to call.
 */
function forEachTriangle(draw, vertices, frame, visit) {
  const { indices } = draw.mesh;
  const tri = new Triangle();
  const clipped = new Vertices(4); // a triangle cut by one plane has at most 4 corners
  for (let t = 0; t < indices.length; t += 3) {
    const id = draw.firstTriangle + t / 3;
    const i0 = indices[t], i1 = indices[t + 1], i2 = indices[t + 2];
    if (inFront(vertices, i0) && inFront(vertices, i1) && inFront(vertices, i2)) {
      if (setUp(tri, vertices, i0, i1, i2, draw.frontFace, frame)) visit(tri, id);
      continue;
    }
    const n = clipNear(vertices, [i0, i1, i2], clipped, frame);
    for (let k = 1; k + 1 < n; k++) {
      if (setUp(tri, clipped, 0, k, k + 1, draw.frontFace, frame)) visit(tri, id);
    }
  }
}

/** Sutherland-Hodgman against the near plane: keeps z + w >= 0. Writes the polygon to out; returns its size. */
function clipNear(vertices, polygon, out, frame) {
  const d = polygon.map((i) => vertices.clip[4 * i + 2] + vertices.clip[4 * i + 3]);
  let n = 0;
  for (let i = 0; i < polygon.length; i++) {
    const j = (i + 1) % polygon.length;
    if (d[i] >= 0) copyVertex(out, n++, vertices, polygon[i]);
    if ((d[i] >= 0) !== (d[j] >= 0)) lerpVertex(out, n++, vertices, polygon[i], polygon[j], d[i] / (d[i] - d[j]));
  }
  for (let k = 0; k < n; k++) toWindow(out, k, frame);
  return n;
}

/** out[k] = from[a]: clip position and varyings. */
function copyVertex(out, k, from, a) {
  out.clip.set(from.clip.subarray(4 * a, 4 * a + 4), 4 * k);
  out.varyings.set(from.varyings.subarray(VARYINGS * a, VARYINGS * (a + 1)), VARYINGS * k);
}

/** out[k] = from[a] + s·(from[b] − from[a]): clip position and varyings. */
function lerpVertex(out, k, from, a, b, s) {
  const lerp = (x, y) => x + s * (y - x);
  for (let c = 0; c < 4; c++) out.clip[4 * k + c] = lerp(from.clip[4 * a + c], from.clip[4 * b + c]);
  for (let c = 0; c < VARYINGS; c++) {
    out.varyings[VARYINGS * k + c] = lerp(from.varyings[VARYINGS * a + c], from.varyings[VARYINGS * b + c]);
  }
}

/** A window-space triangle ready to sample: its corners, signed area, fill-rule owners and pixel box. */
class Triangle {
  constructor() {
    this.x0 = 0; this.y0 = 0; this.z0 = 0; this.q0 = 0; this.a0 = 0;
    this.x1 = 0; this.y1 = 0; this.z1 = 0; this.q1 = 0; this.a1 = 0;
    this.x2 = 0; this.y2 = 0; this.z2 = 0; this.q2 = 0; this.a2 = 0;
    this.varyings = null; // the Float64Array that a0, a1, a2 index (the corners' first varying)
    this.area = 0;
    this.own0 = false; this.own1 = false; this.own2 = false;
    this.minX = 0; this.maxX = 0; this.minY = 0; this.maxY = 0;
  }
}

/**
 * Sets tri up from vertices i0, i1, i2. Returns false if it is culled (its winding is not frontFace's:
 * +1 counter-clockwise, -1 clockwise, window y up) or has no area.
 */
function setUp(tri, vertices, i0, i1, i2, frontFace, { width, height }) {
  const win = vertices.window;
  const x0 = win[4 * i0], y0 = win[4 * i0 + 1];
  const x1 = win[4 * i1], y1 = win[4 * i1 + 1];
  const x2 = win[4 * i2], y2 = win[4 * i2 + 1];
  const area = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
  if (!(area > 0 && frontFace > 0) && !(area < 0 && frontFace < 0)) return false;

  tri.x0 = x0; tri.y0 = y0; tri.z0 = win[4 * i0 + 2]; tri.q0 = win[4 * i0 + 3]; tri.a0 = VARYINGS * i0;
  tri.x1 = x1; tri.y1 = y1; tri.z1 = win[4 * i1 + 2]; tri.q1 = win[4 * i1 + 3]; tri.a1 = VARYINGS * i1;
  tri.x2 = x2; tri.y2 = y2; tri.z2 = win[4 * i2 + 2]; tri.q2 = win[4 * i2 + 3]; tri.a2 = VARYINGS * i2;
  tri.varyings = vertices.varyings;
  tri.area = area;
  // A pixel centre exactly on an edge belongs to one triangle only: the fill rule's owner edges.
  const s = Math.sign(area);
  tri.own0 = owns(s * (x2 - x1), s * (y2 - y1));
  tri.own1 = owns(s * (x0 - x2), s * (y0 - y2));
  tri.own2 = owns(s * (x1 - x0), s * (y1 - y0));
  tri.minX = Math.max(0, Math.floor(Math.min(x0, x1, x2)));
  tri.maxX = Math.min(width - 1, Math.ceil(Math.max(x0, x1, x2)));
  tri.minY = Math.max(0, Math.floor(Math.min(y0, y1, y2)));
  tri.maxY = Math.min(height - 1, Math.ceil(Math.max(y0, y1, y2)));
  return true;
}

/**
 * The fill rule for a pixel centre exactly on an edge (dx, dy: the edge's direction with the triangle
 * counter-clockwise, window y up). It is the top-left rule of a y-down framebuffer (Vulkan's and
 * Direct3D's, and SwiftShader's, which the tests measured: a horizontal silhouette lying exactly on a
 * row of pixel centres went the other way with the y-up variant): left edges (going down) own their
 * centres, and of horizontal edges the ones at the bottom in window coordinates (going right).
 */
function owns(dx, dy) {
  return dy < 0 || (dy === 0 && dx > 0);
}

// ---- Fragment rules ------------------------------------------------------------------------------

/**
 * Whether the triangle covers the sample point (cx, cy) (window y up) under the fill rule. Writes its
 * barycentric weights to w: each edge function is twice the area of the sub-triangle opposite a corner.
 */
function covers(tri, cx, cy, w) {
  const { x0, y0, x1, y1, x2, y2, area } = tri;
  const w0 = ((x2 - x1) * (cy - y1) - (y2 - y1) * (cx - x1)) / area;
  const w1 = ((x0 - x2) * (cy - y2) - (y0 - y2) * (cx - x2)) / area;
  const w2 = ((x1 - x0) * (cy - y0) - (y1 - y0) * (cx - x0)) / area;
  if (w0 < 0 || w1 < 0 || w2 < 0) return false;
  if ((w0 === 0 && !tri.own0) || (w1 === 0 && !tri.own1) || (w2 === 0 && !tri.own2)) return false;
  w[0] = w0; w[1] = w1; w[2] = w2;
  return true;
}

/** Window depth at the sample: linear in window space. */
function depthAt(tri, w) {
  return w[0] * tri.z0 + w[1] * tri.z1 + w[2] * tri.z2;
}

/** The depth test, LESS against a buffer cleared to 1; depths below the near plane's 0 fail. */
function nearer(z, stored) {
  return z >= 0 && z < stored;
}

/** Perspective-correct varyings at the sample: weights divided by w, renormalized. */
function interpolate(out, tri, w) {
  const q0 = w[0] * tri.q0, q1 = w[1] * tri.q1, q2 = w[2] * tri.q2;
  const sum = q0 + q1 + q2;
  const { varyings: a, a0, a1, a2 } = tri;
  for (let k = 0; k < VARYINGS; k++) {
    out[k] = (q0 * a[a0 + k] + q1 * a[a1 + k] + q2 * a[a2 + k]) / sum;
  }
}

/**
 * The fragment shader for a scene: a function that writes the RGB colour of the fragment whose
 * varyings are in attr (interpolated there) to out and returns out.
 * @param {Scene} scene
 * @param {Float64Array} attr
 */
function fragmentShader(scene, attr) {
  const position = attr.subarray(POSITION, POSITION + 3);
  const normal = attr.subarray(NORMAL, NORMAL + 3);
  const correct = attr.subarray(CORRECT_NORMAL, CORRECT_NORMAL + 3);
  switch (outputOf(scene)) {
    case 'normal-error':
      return (out) => normalErrorColor(out, angleDegrees(normal, correct));
    case 'vertex':
      return (out) => {
        out[0] = attr[GOURAUD]; out[1] = attr[GOURAUD + 1]; out[2] = attr[GOURAUD + 2];
        return out;
      };
    default: {
      const terms = newTerms();
      return (out) => shade(out, position, normal, scene, terms);
    }
  }
}
