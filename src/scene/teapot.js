// The Utah teapot as a triangle mesh: each of its 32 bicubic Bézier patches (src/scene/teapot-data.js)
// evaluated on a grid, with normals from the patch derivatives, ∂P/∂u × ∂P/∂v. Turned y up (the data
// is z up) and scaled about the centre of its box so every point is within 1 of the origin.
//
// The classic data is not a closed solid: the lid floats on the rim, the spout and the handle pierce
// the body without being trimmed, and the spout is open. So every triangle winds outward and every
// normal is a unit vector, but edges are not shared in pairs (tests/unit/meshes.test.js says which
// checks hold).
import { TEAPOT_PATCHES, TEAPOT_POINTS } from './teapot-data.js';

/** Patches whose first row of control points is one point: the lid's top (20-23) and the bottom's centre (28-31). */
const POLE_PATCHES = new Set([20, 21, 22, 23, 28, 29, 30, 31]);

/**
 * Grid steps along each patch edge for the page's segment count: 8 patches around the body, so
 * segments / 8 keeps the teapot about as fine as the sphere at the same count (4096 triangles at 64).
 * @param {number} segments
 */
export const teapotSteps = (segments) => Math.max(2, Math.ceil(segments / 8));

/**
 * The cubic Bernstein basis at t into b, its derivative into d.
 * @param {number} t
 * @param {number[]} b
 * @param {number[]} d
 */
function bernstein(t, b, d) {
  const s = 1 - t;
  b[0] = s * s * s; b[1] = 3 * t * s * s; b[2] = 3 * t * t * s; b[3] = t * t * t;
  d[0] = -3 * s * s; d[1] = 3 * s * (s - 2 * t); d[2] = 3 * t * (2 * s - t); d[3] = 3 * t * t;
}

/**
 * A control point of `patch`, turned y up: (x, y, z) of the data is (x, z, −y) here, a rotation.
 * @param {number} patch
 * @param {number} r its row, 0 to 3
 * @param {number} c its column, 0 to 3
 * @param {number[]} out
 * @returns {number[]} out
 */
function controlPoint(patch, r, c, out) {
  const k = 3 * TEAPOT_PATCHES[16 * patch + 4 * r + c];
  out[0] = TEAPOT_POINTS[k]; out[1] = TEAPOT_POINTS[k + 2]; out[2] = -TEAPOT_POINTS[k + 1];
  return out;
}

const bu = [0, 0, 0, 0], du = [0, 0, 0, 0], bv = [0, 0, 0, 0], dv = [0, 0, 0, 0], q = [0, 0, 0];

/**
 * The patch at (u, v): its point into p and ∂P/∂u, ∂P/∂v into pu, pv (u runs down the rows, v along them).
 * @param {number} patch
 * @param {number} u
 * @param {number} v
 * @param {number[]} p
 * @param {number[]} pu
 * @param {number[]} pv
 */
function evaluate(patch, u, v, p, pu, pv) {
  bernstein(u, bu, du);
  bernstein(v, bv, dv);
  p.fill(0); pu.fill(0); pv.fill(0);
  for (let r = 0; r < 4; r++) {
    for (let c = 0; c < 4; c++) {
      controlPoint(patch, r, c, q);
      const w = bu[r] * bv[c], wu = du[r] * bv[c], wv = bu[r] * dv[c];
      for (let i = 0; i < 3; i++) { p[i] += w * q[i]; pu[i] += wu * q[i]; pv[i] += wv * q[i]; }
    }
  }
}

const pu = [0, 0, 0], pv = [0, 0, 0], scratch = [0, 0, 0];

/**
 * The mixed derivative ∂²P/∂u∂v of the patch at (u, v) into out.
 * @param {number} patch
 * @param {number} u
 * @param {number} v
 * @param {number[]} out
 * @returns {number[]} out
 */
function mixed(patch, u, v, out) {
  bernstein(u, bu, du);
  bernstein(v, bv, dv);
  out.fill(0);
  for (let r = 0; r < 4; r++) {
    for (let c = 0; c < 4; c++) {
      controlPoint(patch, r, c, q);
      for (let i = 0; i < 3; i++) out[i] += du[r] * dv[c] * q[i];
    }
  }
  return out;
}

/**
 * The unit outward normal of the patch at (u, v). At a pole (u = 0 on a lid or bottom patch) ∂P/∂v
 * vanishes; near it ∂P/∂v ≈ u·∂²P/∂u∂v, so the normal there is the limit ∂P/∂u × ∂²P/∂u∂v.
 * @param {number} patch
 * @param {number} u
 * @param {number} v
 * @param {number[]} n
 * @returns {number[]} n
 */
function normalAt(patch, u, v, n) {
  evaluate(patch, u, v, scratch, pu, pv);
  if (u === 0 && POLE_PATCHES.has(patch)) mixed(patch, u, v, pv);
  cross(n, pu, pv);
  const len = Math.hypot(n[0], n[1], n[2]);
  // The table's patches all run so that ∂P/∂u × ∂P/∂v points inward: turn it out.
  n[0] /= -len; n[1] /= -len; n[2] /= -len;
  return n;
}

/**
 * @param {number[]} out a × b
 * @param {number[]} a
 * @param {number[]} b
 * @returns {number[]} out
 */
function cross(out, a, b) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
  return out;
}

/**
 * The fit: the centre of the surface's box (from a fine grid) and the scale that puts it within 1.
 * @typedef {{centre: number[], scale: number, extent: [number, number, number]}} TeapotFit
 */
/** @type {TeapotFit|null} computed once, on the first teapot */
let fit = null;
/** @returns {TeapotFit} */
function teapotFit() {
  if (fit) return fit;
  const steps = 48;
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  /** @type {number[]} */
  const points = [];
  const p = [0, 0, 0];
  for (let patch = 0; patch < 32; patch++) {
    for (let i = 0; i <= steps; i++) {
      for (let j = 0; j <= steps; j++) {
        evaluate(patch, i / steps, j / steps, p, pu, pv);
        points.push(p[0], p[1], p[2]);
        for (let a = 0; a < 3; a++) { lo[a] = Math.min(lo[a], p[a]); hi[a] = Math.max(hi[a], p[a]); }
      }
    }
  }
  const centre = lo.map((l, a) => (l + hi[a]) / 2);
  let radius = 0;
  for (let k = 0; k < points.length; k += 3) {
    radius = Math.max(radius, Math.hypot(points[k] - centre[0], points[k + 1] - centre[1], points[k + 2] - centre[2]));
  }
  // A sampled maximum can fall a hair short of the surface's own: keep a margin.
  const scale = 0.995 / radius;
  const extent = /** @type {[number, number, number]} */ (hi.map((h, a) => (h - lo[a]) / 2 * scale * 1.001));
  fit = { centre, scale, extent };
  return fit;
}

/** Half the size of the teapot's box in object space, at any segment count. */
export const teapotExtent = () => teapotFit().extent;

/**
 * @param {number} segments the page's segment count (teapotSteps() of it along each patch edge)
 * @returns {import('./meshes.js').Mesh}
 */
export function teapot(segments) {
  const { centre, scale } = teapotFit();
  const n = teapotSteps(segments);
  const perPatch = (n + 1) * (n + 1);
  const count = 32 * perPatch;
  const positions = new Float32Array(count * 3);
  const normals = new Float32Array(count * 3);
  const indices = [];
  const p = [0, 0, 0], normal = [0, 0, 0];
  for (let patch = 0; patch < 32; patch++) {
    const first = patch * perPatch;
    for (let i = 0; i <= n; i++) {
      for (let j = 0; j <= n; j++) {
        evaluate(patch, i / n, j / n, p, pu, pv);
        normalAt(patch, i / n, j / n, normal);
        const k = 3 * (first + i * (n + 1) + j);
        for (let a = 0; a < 3; a++) {
          positions[k + a] = (p[a] - centre[a]) * scale;
          normals[k + a] = normal[a];
        }
      }
    }
    for (let i = 0; i < n; i++) {
      for (let j = 0; j < n; j++) {
        const v00 = first + i * (n + 1) + j, v01 = v00 + 1, v10 = v00 + n + 1, v11 = v10 + 1;
        // Wound against ∂u × ∂v, which points inward; at a pole the row-0 triangle with two corners
        // on the pole is a point and is left out.
        indices.push(v00, v11, v10);
        if (!(i === 0 && POLE_PATCHES.has(patch))) indices.push(v00, v01, v11);
      }
    }
  }
  return {
    kind: 'teapot',
    segments,
    positions,
    normals,
    indices: count <= 65536 ? new Uint16Array(indices) : new Uint32Array(indices),
  };
}
