// Triangle meshes with analytic normals, as typed arrays ready for gl.bufferData. Built once per
// change of mesh kind or segment count; every triangle winds counter-clockwise seen from outside.
import { teapot, teapotExtent } from './teapot.js';

/**
 * @typedef {object} Mesh
 * @property {string} kind one of MESH_KINDS
 * @property {number} segments the segment count it was built with (the cube and the letter ignore it)
 * @property {Float32Array} positions xyz per vertex, object space
 * @property {Float32Array} normals unit xyz per vertex, object space
 * @property {Uint16Array|Uint32Array} indices three per triangle
 */

// 'letter-f' is a block letter F: unlike the others it has no mirror symmetry, so a mirror shows.
// 'teapot' is the Utah teapot (src/scene/teapot.js), the other asymmetric one.
export const MESH_KINDS = ['sphere', 'cube', 'torus', 'letter-f', 'teapot'];

/**
 * The kind of the mesh read from an opened OBJ file (src/scene/obj.js): not built from a kind and a
 * segment count but held below, one file at a time, and never in a link.
 */
export const FILE_KIND = 'file';

/** @type {{mesh: Mesh, extent: [number, number, number], id: number}|null} the opened file's mesh */
let opened = null;
let openedCount = 0;

/**
 * Makes `mesh` the opened file's mesh (kind FILE_KIND), replacing the one before.
 * @param {Mesh} mesh positions centred and within 1 of the origin
 * @param {[number, number, number]} extent half the size of its box
 */
export function openFileMesh(mesh, extent) {
  opened = { mesh, extent, id: ++openedCount };
}

/** The opened file's mesh, its extent and its id (each file opened gets a new one), or null. */
export const fileMesh = () => opened;

/** Whether a file's mesh is open (mesh kind FILE_KIND draws it). */
export const hasFileMesh = () => opened !== null;

/**
 * Which mesh a scene object draws: the kind and the segment count it is built with.
 * @typedef {object} MeshRef
 * @property {string} kind one of MESH_KINDS
 * @property {number} segments
 */

/**
 * A mesh's identity, for caches of what is built from it (GPU buffers, reference-renderer data).
 * @param {MeshRef} mesh
 * @returns {string}
 */
export const meshKey = ({ kind, segments }) => (kind === FILE_KIND ? `${kind}#${opened?.id ?? 0}` : `${kind}:${segments}`);

/** Sizes chosen so every mesh fits the default view (eye at z = 4, fovy 45°) at any rotation. */
export const SPHERE_RADIUS = 1;
export const CUBE_HALF_SIZE = 0.7;
export const TORUS_MAJOR_RADIUS = 0.7;
export const TORUS_MINOR_RADIUS = 0.3;
/** The letter F's grid unit and half depth: 3 × 5 units, centred, so every corner is within 1 of the origin. */
export const LETTER_UNIT = 0.32;
export const LETTER_HALF_DEPTH = 0.25;

/**
 * Half the size of each mesh's axis-aligned bounding box in object space (any segment count): every
 * vertex lies within ±extent on each axis.
 * @param {string} kind one of MESH_KINDS
 * @returns {[number, number, number]}
 */
export function meshExtent(kind) {
  switch (kind) {
    case 'sphere': return [SPHERE_RADIUS, SPHERE_RADIUS, SPHERE_RADIUS];
    case 'cube': return [CUBE_HALF_SIZE, CUBE_HALF_SIZE, CUBE_HALF_SIZE];
    case 'torus': {
      const r = TORUS_MAJOR_RADIUS + TORUS_MINOR_RADIUS;
      return [r, r, TORUS_MINOR_RADIUS];
    }
    case 'letter-f': return [1.5 * LETTER_UNIT, 2.5 * LETTER_UNIT, LETTER_HALF_DEPTH];
    case 'teapot': return teapotExtent();
    case FILE_KIND: return openedFile('meshExtent').extent;
    default: throw new Error(`meshExtent(): unknown mesh kind '${kind}'`);
  }
}

/**
 * @param {string} kind one of MESH_KINDS
 * @param {number} segments 3 or more; the sphere uses it around and half of it from pole to pole
 * @returns {Mesh}
 */
export function createMesh(kind, segments) {
  switch (kind) {
    case 'sphere': return sphere(segments);
    case 'cube': return cube(segments);
    case 'torus': return torus(segments);
    case 'letter-f': return letterF(segments);
    case 'teapot': return teapot(segments);
    case FILE_KIND: return openedFile('createMesh').mesh;
    default: throw new Error(`createMesh(): unknown mesh kind '${kind}'`);
  }
}

/**
 * @param {string} caller named in the error
 * @returns {NonNullable<typeof opened>}
 */
function openedFile(caller) {
  if (!opened) throw new Error(`${caller}(): no OBJ file is open`);
  return opened;
}

/**
 * @param {number} vertexCount
 * @param {number[]} indices
 * @returns {Uint16Array|Uint32Array} 16-bit while every index fits
 */
function indexArray(vertexCount, indices) {
  return vertexCount <= 65536 ? new Uint16Array(indices) : new Uint32Array(indices);
}

/**
 * A grid of (rows + 1) × (cols + 1) vertices from a surface function, wound outward.
 * @param {string} kind
 * @param {number} segments
 * @param {number} rows
 * @param {number} cols
 * @param {(u: number, v: number, p: number[], n: number[]) => void} surface writes the point and unit
 *   normal at (u, v) in [0, 1]²
 * @param {(row: number, half: 0|1) => boolean} skipTriangle true for a grid cell's degenerate half
 * @returns {Mesh}
 */
function grid(kind, segments, rows, cols, surface, skipTriangle) {
  const count = (rows + 1) * (cols + 1);
  const positions = new Float32Array(count * 3);
  const normals = new Float32Array(count * 3);
  const p = [0, 0, 0];
  const n = [0, 0, 0];
  for (let i = 0; i <= rows; i++) {
    for (let j = 0; j <= cols; j++) {
      surface(i / rows, j / cols, p, n);
      const k = (i * (cols + 1) + j) * 3;
      positions.set(p, k);
      normals.set(n, k);
    }
  }
  /** @type {number[]} */
  const indices = [];
  for (let i = 0; i < rows; i++) {
    for (let j = 0; j < cols; j++) {
      const v00 = i * (cols + 1) + j;
      const v01 = v00 + 1;
      const v10 = v00 + cols + 1;
      const v11 = v10 + 1;
      if (!skipTriangle(i, 0)) indices.push(v00, v10, v11);
      if (!skipTriangle(i, 1)) indices.push(v00, v11, v01);
    }
  }
  return { kind, segments, positions, normals, indices: indexArray(count, indices) };
}

/**
 * A radius the UV sphere's triangles all lie outside of: each is within half its cell's diagonal
 * (π/rows by 2π/segments of arc) of its vertices on the unit sphere. (tests/unit/meshes.test.js checks it.)
 * @param {number} segments
 */
export function sphereInnerRadius(segments) {
  const rows = sphereRows(segments);
  // Less 1e-6 for the float32 positions.
  return SPHERE_RADIUS * Math.cos(Math.hypot(Math.PI / rows, (2 * Math.PI) / segments) / 2) - 1e-6;
}

/** @param {number} segments */
const sphereRows = (segments) => Math.max(2, Math.round(segments / 2));

/**
 * UV sphere: φ around the y axis (φ = 0 faces +z), θ from the north pole (+y) to the south pole.
 * @param {number} segments
 * @returns {Mesh}
 */
function sphere(segments) {
  const cols = segments;
  const rows = sphereRows(segments);
  return grid('sphere', segments, rows, cols, (u, v, p, n) => {
    const theta = u * Math.PI;
    const phi = v * 2 * Math.PI;
    // sin(π) is 1.2e-16, not 0: make the south pole one point so the sphere stays closed.
    const sinTheta = u === 1 ? 0 : Math.sin(theta);
    n[0] = sinTheta * Math.sin(phi);
    n[1] = Math.cos(theta);
    n[2] = sinTheta * Math.cos(phi);
    p[0] = SPHERE_RADIUS * n[0]; p[1] = SPHERE_RADIUS * n[1]; p[2] = SPHERE_RADIUS * n[2];
  }, (row, half) => (row === 0 && half === 1) || (row === rows - 1 && half === 0));
}

/**
 * Torus around the z axis, so its hole faces the default camera.
 * @param {number} segments
 * @returns {Mesh}
 */
function torus(segments) {
  const rows = segments;
  const cols = Math.max(3, Math.round(segments / 2));
  return grid('torus', segments, rows, cols, (u, v, p, n) => {
    const a = u * 2 * Math.PI; // around the z axis
    const b = v * 2 * Math.PI; // around the tube
    n[0] = Math.cos(b) * Math.cos(a);
    n[1] = Math.cos(b) * Math.sin(a);
    n[2] = Math.sin(b);
    p[0] = TORUS_MAJOR_RADIUS * Math.cos(a) + TORUS_MINOR_RADIUS * n[0];
    p[1] = TORUS_MAJOR_RADIUS * Math.sin(a) + TORUS_MINOR_RADIUS * n[1];
    p[2] = TORUS_MINOR_RADIUS * n[2];
  }, () => false);
}

// Each face: its normal and two tangents u, v with u × v = normal, so the corners -u-v, +u-v, +u+v,
// -u+v run counter-clockwise seen from outside.
const CUBE_FACES = [
  [[1, 0, 0], [0, 1, 0], [0, 0, 1]],
  [[-1, 0, 0], [0, 0, 1], [0, 1, 0]],
  [[0, 1, 0], [0, 0, 1], [1, 0, 0]],
  [[0, -1, 0], [1, 0, 0], [0, 0, 1]],
  [[0, 0, 1], [1, 0, 0], [0, 1, 0]],
  [[0, 0, -1], [0, 1, 0], [1, 0, 0]],
];

/**
 * Cube with flat face normals: 4 vertices per face, so each face has its own normal.
 * @param {number} segments kept in the mesh, not used
 * @returns {Mesh}
 */
function cube(segments) {
  const positions = new Float32Array(24 * 3);
  const normals = new Float32Array(24 * 3);
  /** @type {number[]} */
  const indices = [];
  const h = CUBE_HALF_SIZE;
  CUBE_FACES.forEach(([n, u, v], f) => {
    [[-1, -1], [1, -1], [1, 1], [-1, 1]].forEach(([su, sv], c) => {
      const k = (f * 4 + c) * 3;
      for (let i = 0; i < 3; i++) {
        positions[k + i] = h * (n[i] + su * u[i] + sv * v[i]);
        normals[k + i] = n[i];
      }
    });
    const b = f * 4;
    indices.push(b, b + 1, b + 2, b, b + 2, b + 3);
  });
  return { kind: 'cube', segments, positions, normals, indices: indexArray(24, indices) };
}

// The letter F on a 3 × 5 grid, counter-clockwise seen from +z, and its front triangles: only outline
// vertices (no T-junctions), so the extruded solid is closed edge for edge.
const LETTER_F_OUTLINE = [[0, 0], [1, 0], [1, 2], [2.5, 2], [2.5, 3], [1, 3], [1, 4], [3, 4], [3, 5], [0, 5]];
const LETTER_F_TRIANGLES = [[0, 1, 2], [0, 2, 5], [0, 5, 6], [0, 6, 9], [2, 3, 4], [2, 4, 5], [6, 7, 8], [6, 8, 9]];

/**
 * A block letter F extruded along z, with flat normals: its front (+z) and back faces, and one
 * rectangle per outline edge, each with its own four vertices and outward normal.
 * @param {number} segments kept in the mesh, not used
 * @returns {Mesh}
 */
function letterF(segments) {
  /** @type {number[]} */
  const positions = [];
  /** @type {number[]} */
  const normals = [];
  /** @type {number[]} */
  const indices = [];
  const u = LETTER_UNIT;
  const d = LETTER_HALF_DEPTH;
  /** @type {(q: number[], z: number) => number[]} */
  const at = (q, z) => [(q[0] - 1.5) * u, (q[1] - 2.5) * u, z];
  /** @type {(p: number[], n: number[]) => number} */
  const vertex = (p, n) => { positions.push(...p); normals.push(...n); return positions.length / 3 - 1; };
  for (const [z, sign] of [[d, 1], [-d, -1]]) {
    const first = positions.length / 3;
    for (const q of LETTER_F_OUTLINE) vertex(at(q, z), [0, 0, sign]);
    // The back face is the front seen from behind: the same triangles wound the other way.
    for (const [a, b, c] of LETTER_F_TRIANGLES) indices.push(first + a, first + (sign > 0 ? b : c), first + (sign > 0 ? c : b));
  }
  LETTER_F_OUTLINE.forEach((a, i) => {
    const b = LETTER_F_OUTLINE[(i + 1) % LETTER_F_OUTLINE.length];
    // Outward is to the right of a counter-clockwise edge: (dy, -dx), a unit vector on this grid.
    const dx = Math.sign(b[0] - a[0]);
    const dy = Math.sign(b[1] - a[1]);
    const n = [dy, -dx, 0];
    const k = vertex(at(a, -d), n);
    vertex(at(b, -d), n); vertex(at(b, d), n); vertex(at(a, d), n);
    indices.push(k, k + 1, k + 2, k, k + 2, k + 3);
  });
  return {
    kind: 'letter-f',
    segments,
    positions: new Float32Array(positions),
    normals: new Float32Array(normals),
    indices: indexArray(positions.length / 3, indices),
  };
}
