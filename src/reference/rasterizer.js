// The reference renderer: draws what the page draws, on the CPU in float64, from the same scene
// (the matrices as uploaded, float32-rounded) and the same mesh. Pixel-centre sampling, clipping at the
// near plane, back-face culling with the scene's front face, perspective-correct interpolation of the
// eye-space position and normal (per-fragment) or of the vertex colours (per-vertex), and a depth test.
import { createMesh } from '../scene/meshes.js';
import { newTerms, shade } from '../lighting/equation.js';

/**
 * @typedef {object} ReferenceImage
 * @property {number} width
 * @property {number} height
 * @property {Uint8ClampedArray} rgba 8-bit RGBA, rows from the top, like a PNG or a screenshot
 * @property {Uint8Array} coverage 1 where the object is drawn
 * @property {Int32Array} triangle the triangle drawn at each pixel, -1 for the background
 * @property {Uint32Array} corners per triangle, its three vertices welded by position and normal
 *   (see weldedVertices): two triangles that share one are continuous across their meeting point
 * @property {Uint8Array} tie 1 where two triangles cover the pixel at depths closer than DEPTH_TIE
 *   with colours more than a level apart (a flattened object's two sides): which one a depth buffer
 *   keeps is rounding
 */

/** Window-space depths closer than this are a tie: a 24-bit depth buffer resolves 2^-24 at best. */
export const DEPTH_TIE = 2 ** -20;

/**
 * @param {ReturnType<import('../scene/scene.js').buildScene>} scene
 * @param {object} [options]
 * @param {import('../scene/meshes.js').Mesh} [options.mesh] defaults to the scene's mesh
 * @param {number} [options.subpixelBits] snap window positions to 2^-bits of a pixel, as a GPU does
 *   (gl.SUBPIXEL_BITS); unsnapped if omitted
 * @param {number[]} [options.sampleOffset] [dx, dy] moves every sample point off the pixel centre, in
 *   pixels (window y up): for finding pixels whose value depends on sub-pixel rounding
 * @returns {ReferenceImage}
 */
export function renderReference(scene, { mesh = createMesh(scene.mesh.kind, scene.mesh.segments), subpixelBits, sampleOffset = [0, 0] } = {}) {
  const [width, height] = scene.viewport;
  const rgba = new Uint8ClampedArray(width * height * 4);
  const bg = scene.background.map(to8bit);
  for (let i = 0; i < width * height; i++) rgba.set(bg, i * 4);
  const coverage = new Uint8Array(width * height);
  const triangle = new Int32Array(width * height).fill(-1);
  const tie = new Uint8Array(width * height);
  const depth = new Float64Array(width * height).fill(1); // cleared to 1; the test is LESS
  const welded = weldedVertices(mesh);
  const corners = Uint32Array.from(mesh.indices, (i) => welded[i]);

  const perVertex = scene.shading === 'vertex';
  const vertices = vertexStage(scene, mesh, perVertex);
  const terms = newTerms();
  const color = [0, 0, 0];
  const attr = new Float64Array(6);

  const snap = subpixelBits === undefined ? (x) => x : ((k) => (x) => Math.round(x * k) / k)(2 ** subpixelBits);
  let current = 0; // the triangle being drawn
  /** @returns {boolean} whether the fragment at depth z is shaded (it wins, or ties) */
  const depthTest = (pixel, z) => z >= 0 && (z < depth[pixel] || (triangle[pixel] >= 0 && Math.abs(z - depth[pixel]) < DEPTH_TIE));
  const fragment = (a, pixel, z) => {
    if (perVertex) {
      color[0] = a[0]; color[1] = a[1]; color[2] = a[2];
    } else {
      shade(color, a.subarray(0, 3), a.subarray(3, 6), scene, terms);
    }
    const k = pixel * 4;
    const r = to8bit(color[0]), g = to8bit(color[1]), b = to8bit(color[2]);
    if (triangle[pixel] >= 0 && Math.abs(z - depth[pixel]) < DEPTH_TIE &&
        Math.max(Math.abs(r - rgba[k]), Math.abs(g - rgba[k + 1]), Math.abs(b - rgba[k + 2])) > 1) {
      tie[pixel] = 1;
    }
    if (!(z < depth[pixel])) return;
    depth[pixel] = z;
    rgba[k] = r;
    rgba[k + 1] = g;
    rgba[k + 2] = b;
    coverage[pixel] = 1;
    triangle[pixel] = current;
  };

  const target = { width, height, snap, depthTest, fragment, sampleOffset };
  const { indices } = mesh;
  for (let t = 0; t < indices.length; t += 3) {
    current = t / 3;
    const polygon = clipNear([vertices[indices[t]], vertices[indices[t + 1]], vertices[indices[t + 2]]]);
    for (let k = 1; k + 1 < polygon.length; k++) {
      rasterize(target, scene.frontFace, polygon[0], polygon[k], polygon[k + 1], attr);
    }
  }
  return { width, height, rgba, coverage, triangle, corners, tie };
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

/** Vertex shader: clip position and the varyings (eye position + normal, or the Gouraud colour). */
function vertexStage(scene, mesh, perVertex) {
  const MV = scene.modelView;
  const P = scene.projection;
  const N = scene.normalMatrix;
  const { positions, normals } = mesh;
  const count = positions.length / 3;
  const out = new Array(count);
  const terms = newTerms();
  for (let i = 0; i < count; i++) {
    const x = positions[3 * i], y = positions[3 * i + 1], z = positions[3 * i + 2];
    const ex = MV[0] * x + MV[4] * y + MV[8] * z + MV[12];
    const ey = MV[1] * x + MV[5] * y + MV[9] * z + MV[13];
    const ez = MV[2] * x + MV[6] * y + MV[10] * z + MV[14];
    const ew = MV[3] * x + MV[7] * y + MV[11] * z + MV[15];
    const clip = [
      P[0] * ex + P[4] * ey + P[8] * ez + P[12] * ew,
      P[1] * ex + P[5] * ey + P[9] * ez + P[13] * ew,
      P[2] * ex + P[6] * ey + P[10] * ez + P[14] * ew,
      P[3] * ex + P[7] * ey + P[11] * ez + P[15] * ew,
    ];
    const nx = normals[3 * i], ny = normals[3 * i + 1], nz = normals[3 * i + 2];
    const normal = [
      N[0] * nx + N[3] * ny + N[6] * nz,
      N[1] * nx + N[4] * ny + N[7] * nz,
      N[2] * nx + N[5] * ny + N[8] * nz,
    ];
    const attributes = perVertex
      ? shade([0, 0, 0], [ex, ey, ez], normal, scene, terms)
      : [ex, ey, ez, normal[0], normal[1], normal[2]];
    out[i] = { clip, attributes };
  }
  return out;
}

/** Sutherland-Hodgman against the near plane z = -w (GL clip space): keeps z + w >= 0. */
function clipNear(polygon) {
  const d = polygon.map((v) => v.clip[2] + v.clip[3]);
  if (d.every((x) => x >= 0)) return polygon;
  if (d.every((x) => x < 0)) return [];
  const out = [];
  for (let i = 0; i < polygon.length; i++) {
    const j = (i + 1) % polygon.length;
    if (d[i] >= 0) out.push(polygon[i]);
    if ((d[i] >= 0) !== (d[j] >= 0)) {
      const s = d[i] / (d[i] - d[j]);
      const lerp = (a, b) => a.map((v, k) => v + s * (b[k] - v));
      out.push({ clip: lerp(polygon[i].clip, polygon[j].clip), attributes: lerp(polygon[i].attributes, polygon[j].attributes) });
    }
  }
  return out;
}

function toWindow(v, width, height, snap) {
  const w = v.clip[3];
  return {
    x: snap((v.clip[0] / w + 1) * 0.5 * width),
    y: snap((v.clip[1] / w + 1) * 0.5 * height),
    z: (v.clip[2] / w + 1) * 0.5,
    invW: 1 / w,
    attributes: v.attributes,
  };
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

/** Draws one triangle at pixel centres; window y points up, image rows go down. */
function rasterize(target, frontFace, c0, c1, c2, attr) {
  const { width, height, snap, depthTest, fragment, sampleOffset: [ox, oy] } = target;
  const v0 = toWindow(c0, width, height, snap);
  const v1 = toWindow(c1, width, height, snap);
  const v2 = toWindow(c2, width, height, snap);
  const area = (v1.x - v0.x) * (v2.y - v0.y) - (v2.x - v0.x) * (v1.y - v0.y);
  if (!(area > 0 && frontFace > 0) && !(area < 0 && frontFace < 0)) return; // culled, or no area

  const minX = Math.max(0, Math.floor(Math.min(v0.x, v1.x, v2.x)));
  const maxX = Math.min(width - 1, Math.ceil(Math.max(v0.x, v1.x, v2.x)));
  const minY = Math.max(0, Math.floor(Math.min(v0.y, v1.y, v2.y)));
  const maxY = Math.min(height - 1, Math.ceil(Math.max(v0.y, v1.y, v2.y)));
  const n = v0.attributes.length;
  // A pixel centre exactly on an edge belongs to one triangle only: the fill rule's owner edges.
  const s = Math.sign(area);
  const own0 = owns(s * (v2.x - v1.x), s * (v2.y - v1.y));
  const own1 = owns(s * (v0.x - v2.x), s * (v0.y - v2.y));
  const own2 = owns(s * (v1.x - v0.x), s * (v1.y - v0.y));
  for (let py = minY; py <= maxY; py++) {
    const cy = py + 0.5 + oy;
    for (let px = minX; px <= maxX; px++) {
      const cx = px + 0.5 + ox;
      // Edge functions: each is twice the area of the sub-triangle opposite a vertex.
      const w0 = ((v2.x - v1.x) * (cy - v1.y) - (v2.y - v1.y) * (cx - v1.x)) / area;
      const w1 = ((v0.x - v2.x) * (cy - v2.y) - (v0.y - v2.y) * (cx - v2.x)) / area;
      const w2 = ((v1.x - v0.x) * (cy - v0.y) - (v1.y - v0.y) * (cx - v0.x)) / area;
      if (w0 < 0 || w1 < 0 || w2 < 0) continue;
      if ((w0 === 0 && !own0) || (w1 === 0 && !own1) || (w2 === 0 && !own2)) continue;
      const z = w0 * v0.z + w1 * v1.z + w2 * v2.z;
      const pixel = (height - 1 - py) * width + px;
      if (!depthTest(pixel, z)) continue;
      const q0 = w0 * v0.invW, q1 = w1 * v1.invW, q2 = w2 * v2.invW;
      const sum = q0 + q1 + q2;
      for (let k = 0; k < n; k++) {
        attr[k] = (q0 * v0.attributes[k] + q1 * v1.attributes[k] + q2 * v2.attributes[k]) / sum;
      }
      fragment(attr, pixel, z);
    }
  }
}

/**
 * Vertices numbered so that copies with the same position and the same normal (a UV seam, a pole)
 * get the same number, while the cube's corners, one copy per face normal, stay apart.
 * @param {import('../scene/meshes.js').Mesh} mesh
 * @returns {Uint32Array} a number per vertex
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
