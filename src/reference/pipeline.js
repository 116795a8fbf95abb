// The stages of the reference pipeline, shared by the whole-picture renderer (rasterizer.js) and the
// pixel lookup (locator.js), so that both compute every number the same way:
//   drawCalls      the scene's objects, each with its mesh and its first global triangle id
//   vertexShader   one vertex at a time: clip position, varyings; vertexStage runs it over a mesh
//   forEachTriangle  primitive assembly: near clipping, then setUp (culling, fill-rule owners, box)
//   covers / depthAt / interpolate   the fragment rules at one sample point
//   nearer         the LESS depth test
//   fragmentShader the colour of a fragment from its varyings: lighting, Gouraud, or normal error
import { createMesh, meshKey } from '../scene/meshes.js';
import { newTerms, shade } from '../lighting/equation.js';
import { angleDegrees, normalErrorColor } from '../lighting/normal-error.js';

/**
 * @typedef {import('../scene/scene.js').Scene} Scene
 * @typedef {import('../scene/scene.js').SceneObject} SceneObject
 * @typedef {import('../scene/meshes.js').Mesh} Mesh
 *
 * One draw call: a scene object with its built mesh, its place in scene.objects and the global id of
 * its first triangle.
 * @typedef {SceneObject & {index: number, mesh: Mesh, firstTriangle: number}} Draw
 *
 * The viewport and the rasterizer's rules for one pass (frameOf()).
 * @typedef {{width: number, height: number, snap: (x: number) => number, ox: number, oy: number}} Frame
 *
 * Writes a fragment's RGB colour to out and returns out (fragmentShader()).
 * @typedef {(out: number[]) => number[]} FragmentColor
 */

/**
 * GL's conversion of a colour in [0, 1] to an 8-bit normalized integer.
 * @param {number} c
 * @returns {number}
 */
export function to8bit(c) {
  return Math.round(Math.min(1, Math.max(0, c)) * 255);
}

// ---- The scene's draw calls ----------------------------------------------------------------------

/**
 * The objects to draw, in order: scene.objects, each with its built mesh (options.mesh replaces the
 * first one's) and the global id of its first triangle.
 * @param {Scene} scene
 * @param {Mesh} [meshOverride]
 * @returns {Draw[]}
 */
export function drawCalls(scene, meshOverride) {
  let firstTriangle = 0;
  return scene.objects.map((object, index) => {
    const mesh = index === 0 && meshOverride ? meshOverride : meshOf(object.mesh);
    const draw = { ...object, index, mesh, firstTriangle };
    firstTriangle += mesh.indices.length / 3;
    return draw;
  });
}

/**
 * Meshes are pure functions of kind and segments and are never modified here, so the last few built
 * are kept: a click on the inspector should not rebuild a 256-segment sphere.
 */
/** @type {Map<string, Mesh>} */
const meshCache = new Map();
const MESH_CACHE_SIZE = 4;

/**
 * The mesh of a kind and segment count, built once for the last few asked for.
 * @param {import('../scene/meshes.js').MeshRef} ref
 * @returns {Mesh}
 */
export function meshOf({ kind, segments }) {
  const key = meshKey({ kind, segments });
  let mesh = meshCache.get(key);
  if (mesh) {
    meshCache.delete(key); // re-inserted below as the most recently used
  } else {
    mesh = createMesh(kind, segments);
    // The oldest key: the cache is full, so there is one.
    if (meshCache.size >= MESH_CACHE_SIZE) meshCache.delete(/** @type {string} */ (meshCache.keys().next().value));
  }
  meshCache.set(key, mesh);
  return mesh;
}

// ---- Vertex stage --------------------------------------------------------------------------------

// Each vertex's varyings, interpolated perspective-correctly over a triangle.
export const POSITION = 0;       // p_eye = MV · p
export const NORMAL = 3;         // normalMatrix · n, the normal the lighting uses
export const CORRECT_NORMAL = 6; // correctNormalMatrix · n
export const GOURAUD = 9;        // the colour lit at the vertex (per-vertex shading only)
export const VARYINGS = 12;

/**
 * What the fragments of a scene show: 'normal-error', or the lighting 'vertex' or 'fragment' shaded.
 * @param {Scene} scene
 */
function outputOf(scene) {
  if (scene.view.output === 'normal-error') return 'normal-error';
  return scene.shading === 'vertex' ? 'vertex' : 'fragment';
}

/** Vertices as flat arrays: clip position (4), window position x, y, z, 1/w (4) and varyings per vertex. */
export class Vertices {
  /** @param {number} count */
  constructor(count) {
    this.clip = new Float64Array(4 * count);
    this.window = new Float64Array(4 * count);
    this.varyings = new Float64Array(VARYINGS * count);
  }
}

/**
 * The viewport size, the sub-pixel snapping and the sample point's offset from the pixel centre.
 * @param {Scene} scene
 * @param {number|undefined} subpixelBits
 * @param {number[]} sampleOffset
 * @returns {Frame}
 */
export function frameOf(scene, subpixelBits, [ox, oy]) {
  const [width, height] = scene.viewport;
  /** @type {(k: number) => (x: number) => number} */
  const snapTo = (k) => (x) => Math.round(x * k) / k;
  /** @type {(x: number) => number} */
  const snap = subpixelBits === undefined ? (x) => x : snapTo(2 ** subpixelBits);
  return { width, height, snap, ox, oy };
}

/**
 * The vertex shader of one object, a vertex at a time. position(clip, at, i) writes vertex i's clip
 * position to clip[at … at + 3]; varyings(out, at, i) writes its varyings to out[at … at + VARYINGS − 1]:
 * p_eye, the two normals and, for per-vertex shading, its colour lit with the scene's lights. Both
 * compute p_eye the same way, so a caller may run either alone.
 * @param {Scene} scene the projection, and the lighting for per-vertex shading
 * @param {Pick<SceneObject, 'modelView'|'normalMatrix'|'correctNormalMatrix'>} object
 * @param {Mesh} mesh
 */
export function vertexShader(scene, { modelView: MV, normalMatrix: N, correctNormalMatrix: C }, { positions, normals }) {
  const P = scene.projection;
  const gouraud = outputOf(scene) === 'vertex';
  const terms = newTerms();
  const eye = [0, 0, 0, 0], point = [0, 0, 0], normal = [0, 0, 0], color = [0, 0, 0];
  /** eye = MV · p of vertex i. @param {number} i */
  const toEye = (i) => {
    const x = positions[3 * i], y = positions[3 * i + 1], z = positions[3 * i + 2];
    eye[0] = MV[0] * x + MV[4] * y + MV[8] * z + MV[12];
    eye[1] = MV[1] * x + MV[5] * y + MV[9] * z + MV[13];
    eye[2] = MV[2] * x + MV[6] * y + MV[10] * z + MV[14];
    eye[3] = MV[3] * x + MV[7] * y + MV[11] * z + MV[15];
  };
  return {
    /** @param {Float64Array} clip @param {number} at @param {number} i */
    position(clip, at, i) {
      toEye(i);
      const ex = eye[0], ey = eye[1], ez = eye[2], ew = eye[3];
      clip[at] = P[0] * ex + P[4] * ey + P[8] * ez + P[12] * ew;
      clip[at + 1] = P[1] * ex + P[5] * ey + P[9] * ez + P[13] * ew;
      clip[at + 2] = P[2] * ex + P[6] * ey + P[10] * ez + P[14] * ew;
      clip[at + 3] = P[3] * ex + P[7] * ey + P[11] * ez + P[15] * ew;
    },
    /** @param {Float64Array} a @param {number} v @param {number} i */
    varyings(a, v, i) {
      toEye(i);
      const nx = normals[3 * i], ny = normals[3 * i + 1], nz = normals[3 * i + 2];
      a[v + POSITION] = eye[0]; a[v + POSITION + 1] = eye[1]; a[v + POSITION + 2] = eye[2];
      a[v + NORMAL] = N[0] * nx + N[3] * ny + N[6] * nz;
      a[v + NORMAL + 1] = N[1] * nx + N[4] * ny + N[7] * nz;
      a[v + NORMAL + 2] = N[2] * nx + N[5] * ny + N[8] * nz;
      a[v + CORRECT_NORMAL] = C[0] * nx + C[3] * ny + C[6] * nz;
      a[v + CORRECT_NORMAL + 1] = C[1] * nx + C[4] * ny + C[7] * nz;
      a[v + CORRECT_NORMAL + 2] = C[2] * nx + C[5] * ny + C[8] * nz;
      if (gouraud) {
        for (let k = 0; k < 3; k++) { point[k] = eye[k]; normal[k] = a[v + NORMAL + k]; }
        shade(color, point, normal, scene, terms);
        a[v + GOURAUD] = color[0]; a[v + GOURAUD + 1] = color[1]; a[v + GOURAUD + 2] = color[2];
      }
    },
  };
}

/**
 * Vertex shader and viewport transform, for every vertex of one draw's mesh.
 * @param {Scene} scene
 * @param {Draw} draw
 * @param {Frame} frame
 * @returns {Vertices}
 */
export function vertexStage(scene, draw, frame) {
  const count = draw.mesh.positions.length / 3;
  const out = new Vertices(count);
  const shader = vertexShader(scene, draw, draw.mesh);
  for (let i = 0; i < count; i++) {
    shader.position(out.clip, 4 * i, i);
    toWindow(out, i, frame);
    shader.varyings(out.varyings, VARYINGS * i, i);
  }
  return out;
}

/**
 * Perspective division and viewport transform of vertex i, snapped to the sub-pixel grid.
 * @param {Vertices} vertices
 * @param {number} i
 * @param {Pick<Frame, 'width'|'height'|'snap'>} frame
 */
export function toWindow(vertices, i, { width, height, snap }) {
  const { clip, window } = vertices;
  const w = clip[4 * i + 3];
  window[4 * i] = snap((clip[4 * i] / w + 1) * 0.5 * width);
  window[4 * i + 1] = snap((clip[4 * i + 1] / w + 1) * 0.5 * height);
  window[4 * i + 2] = (clip[4 * i + 2] / w + 1) * 0.5;
  window[4 * i + 3] = 1 / w;
}

// ---- Primitive assembly and triangle set-up ------------------------------------------------------

/**
 * Whether vertex i is on the kept side of the near plane z = -w (GL clip space).
 * @param {Vertices} vertices
 * @param {number} i
 * @returns {boolean}
 */
export function inFront(vertices, i) {
  return vertices.clip[4 * i + 2] + vertices.clip[4 * i + 3] >= 0;
}

/**
 * Calls visit(tri, id) for every window-space triangle of the draw that is not culled: a mesh
 * triangle, or a piece of one cut by the near plane. `tri` is reused from call to call.
 * @param {Pick<Draw, 'mesh'|'firstTriangle'|'frontFace'>} draw
 * @param {Vertices} vertices vertexStage()'s for the draw
 * @param {Frame} frame
 * @param {(tri: Triangle, id: number) => void} visit
 */
export function forEachTriangle(draw, vertices, frame, visit) {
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
    const n = clipNear(vertices.clip, i0, i1, i2, (k, a, b, s) => {
      if (b < 0) copyVertex(clipped, k, vertices, a);
      else lerpVertex(clipped, k, vertices, a, b, s);
      toWindow(clipped, k, frame);
    });
    for (let k = 1; k + 1 < n; k++) {
      if (setUp(tri, clipped, 0, k, k + 1, draw.frontFace, frame)) visit(tri, id);
    }
  }
}

/**
 * Sutherland-Hodgman against the near plane (keeps z + w >= 0) for the triangle of vertices i0, i1, i2,
 * from their clip positions. Calls corner(k, a, b, s) for each corner k of the clipped polygon, in
 * order: vertex a itself (b = -1), or the point s of the way from vertex a to vertex b. Returns the
 * number of corners (0, 3 or 4), which make the fan (0, k, k + 1).
 * @param {Float64Array} clip
 * @param {number} i0
 * @param {number} i1
 * @param {number} i2
 * @param {(k: number, a: number, b: number, s: number) => void} corner
 */
export function clipNear(clip, i0, i1, i2, corner) {
  const polygon = [i0, i1, i2];
  const d = polygon.map((i) => clip[4 * i + 2] + clip[4 * i + 3]);
  let n = 0;
  for (let i = 0; i < polygon.length; i++) {
    const j = (i + 1) % polygon.length;
    if (d[i] >= 0) corner(n++, polygon[i], -1, 0);
    if ((d[i] >= 0) !== (d[j] >= 0)) corner(n++, polygon[i], polygon[j], d[i] / (d[i] - d[j]));
  }
  return n;
}

/**
 * out[k] = from[a]: clip position and varyings.
 * @param {Vertices} out
 * @param {number} k
 * @param {Vertices} from
 * @param {number} a
 */
function copyVertex(out, k, from, a) {
  out.clip.set(from.clip.subarray(4 * a, 4 * a + 4), 4 * k);
  out.varyings.set(from.varyings.subarray(VARYINGS * a, VARYINGS * (a + 1)), VARYINGS * k);
}

/**
 * out[k] = from[a] + s·(from[b] − from[a]): clip position and varyings.
 * @param {Vertices} out
 * @param {number} k
 * @param {Vertices} from
 * @param {number} a
 * @param {number} b
 * @param {number} s
 */
function lerpVertex(out, k, from, a, b, s) {
  lerp(out.clip, 4 * k, from.clip, 4 * a, 4 * b, s, 4);
  lerp(out.varyings, VARYINGS * k, from.varyings, VARYINGS * a, VARYINGS * b, s, VARYINGS);
}

/**
 * out[at + c] = from[a + c] + s·(from[b + c] − from[a + c]) for c < n: the point s of the way along an edge.
 * @param {Float64Array} out
 * @param {number} at
 * @param {Float64Array} from
 * @param {number} a
 * @param {number} b
 * @param {number} s
 * @param {number} n
 */
export function lerp(out, at, from, a, b, s, n) {
  for (let c = 0; c < n; c++) out[at + c] = from[a + c] + s * (from[b + c] - from[a + c]);
}

/** What a Triangle indexes until setUp() gives it its vertices' varyings. */
const NO_VARYINGS = new Float64Array(0);

/** A window-space triangle ready to sample: its corners, signed area, fill-rule owners and pixel box. */
export class Triangle {
  constructor() {
    this.x0 = 0; this.y0 = 0; this.z0 = 0; this.q0 = 0; this.a0 = 0;
    this.x1 = 0; this.y1 = 0; this.z1 = 0; this.q1 = 0; this.a1 = 0;
    this.x2 = 0; this.y2 = 0; this.z2 = 0; this.q2 = 0; this.a2 = 0;
    this.varyings = NO_VARYINGS; // the Float64Array that a0, a1, a2 index (the corners' first varying)
    this.area = 0;
    this.own0 = false; this.own1 = false; this.own2 = false;
    this.minX = 0; this.maxX = 0; this.minY = 0; this.maxY = 0;
  }
}

/**
 * Sets tri up from vertices i0, i1, i2. Returns false if it is culled (its winding is not frontFace's:
 * +1 counter-clockwise, -1 clockwise, window y up) or has no area.
 * @param {Triangle} tri overwritten
 * @param {Vertices} vertices
 * @param {number} i0
 * @param {number} i1
 * @param {number} i2
 * @param {number} frontFace +1 or -1
 * @param {Pick<Frame, 'width'|'height'>} frame
 * @returns {boolean}
 */
export function setUp(tri, vertices, i0, i1, i2, frontFace, { width, height }) {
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
 * @param {number} dx
 * @param {number} dy
 * @returns {boolean}
 */
function owns(dx, dy) {
  return dy < 0 || (dy === 0 && dx > 0);
}

// ---- Fragment rules ------------------------------------------------------------------------------

/**
 * Whether the triangle covers the sample point (cx, cy) (window y up) under the fill rule. Writes its
 * barycentric weights to w: each edge function is twice the area of the sub-triangle opposite a corner.
 * @param {Triangle} tri
 * @param {number} cx
 * @param {number} cy
 * @param {number[]|Float64Array} w three weights, overwritten
 * @returns {boolean}
 */
export function covers(tri, cx, cy, w) {
  const { x0, y0, x1, y1, x2, y2, area } = tri;
  const w0 = ((x2 - x1) * (cy - y1) - (y2 - y1) * (cx - x1)) / area;
  const w1 = ((x0 - x2) * (cy - y2) - (y0 - y2) * (cx - x2)) / area;
  const w2 = ((x1 - x0) * (cy - y0) - (y1 - y0) * (cx - x0)) / area;
  if (w0 < 0 || w1 < 0 || w2 < 0) return false;
  if ((w0 === 0 && !tri.own0) || (w1 === 0 && !tri.own1) || (w2 === 0 && !tri.own2)) return false;
  w[0] = w0; w[1] = w1; w[2] = w2;
  return true;
}

/**
 * Window depth at the sample: linear in window space.
 * @param {Triangle} tri
 * @param {ArrayLike<number>} w covers()' weights
 * @returns {number}
 */
export function depthAt(tri, w) {
  return w[0] * tri.z0 + w[1] * tri.z1 + w[2] * tri.z2;
}

/**
 * The depth test, LESS against a buffer cleared to 1; depths below the near plane's 0 fail.
 * @param {number} z
 * @param {number} stored
 * @returns {boolean}
 */
export function nearer(z, stored) {
  return z >= 0 && z < stored;
}

/**
 * Perspective-correct varyings at the sample: weights divided by w, renormalized.
 * @param {Float64Array} out VARYINGS numbers
 * @param {Triangle} tri
 * @param {ArrayLike<number>} w covers()' weights
 */
export function interpolate(out, tri, w) {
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
 * @returns {FragmentColor}
 */
export function fragmentShader(scene, attr) {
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
