// Triangle meshes with analytic normals, as typed arrays ready for gl.bufferData. Built once per
// change of mesh kind or segment count; every triangle winds counter-clockwise seen from outside.

/**
 * @typedef {object} Mesh
 * @property {string} kind 'sphere' | 'cube' | 'torus'
 * @property {number} segments the segment count it was built with (the cube ignores it)
 * @property {Float32Array} positions xyz per vertex, object space
 * @property {Float32Array} normals unit xyz per vertex, object space
 * @property {Uint16Array|Uint32Array} indices three per triangle
 */

export const MESH_KINDS = ['sphere', 'cube', 'torus'];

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
export const meshKey = ({ kind, segments }) => `${kind}:${segments}`;

/** Sizes chosen so every mesh fits the default view (eye at z = 4, fovy 45°) at any rotation. */
export const SPHERE_RADIUS = 1;
export const CUBE_HALF_SIZE = 0.7;
export const TORUS_MAJOR_RADIUS = 0.7;
export const TORUS_MINOR_RADIUS = 0.3;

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
    default: throw new Error(`createMesh(): unknown mesh kind '${kind}'`);
  }
}

function indexArray(vertexCount, indices) {
  return vertexCount <= 65536 ? new Uint16Array(indices) : new Uint32Array(indices);
}

/** A grid of (rows + 1) × (cols + 1) vertices from a surface function, wound outward. */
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

/** UV sphere: φ around the y axis (φ = 0 faces +z), θ from the north pole (+y) to the south pole. */
function sphere(segments) {
  const cols = segments;
  const rows = Math.max(2, Math.round(segments / 2));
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

/** Torus around the z axis, so its hole faces the default camera. */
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

/** Cube with flat face normals: 4 vertices per face, so each face has its own normal. */
function cube(segments) {
  const positions = new Float32Array(24 * 3);
  const normals = new Float32Array(24 * 3);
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
