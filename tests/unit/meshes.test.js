import { test } from 'node:test';
import assert from 'node:assert/strict';
import { createMesh, MESH_KINDS } from '../../src/scene/meshes.js';

const CASES = MESH_KINDS.flatMap((kind) => [3, 8, 64, 300].map((segments) => ({ kind, segments })));

function vertex(array, i) {
  return [array[3 * i], array[3 * i + 1], array[3 * i + 2]];
}
const sub = (a, b) => a.map((v, i) => v - b[i]);
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

test('every mesh has unit normals, in typed arrays', () => {
  for (const { kind, segments } of CASES) {
    const mesh = createMesh(kind, segments);
    assert.ok(mesh.positions instanceof Float32Array && mesh.normals instanceof Float32Array);
    for (let i = 0; i < mesh.normals.length / 3; i++) {
      const len = Math.hypot(...vertex(mesh.normals, i));
      assert.ok(Math.abs(len - 1) < 1e-6, `${kind}/${segments} vertex ${i}: |n| = ${len}`);
    }
  }
});

test('every triangle winds counter-clockwise seen from outside (agrees with its vertex normals)', () => {
  for (const { kind, segments } of CASES) {
    const { positions, normals, indices } = createMesh(kind, segments);
    for (let t = 0; t < indices.length; t += 3) {
      const [a, b, c] = [indices[t], indices[t + 1], indices[t + 2]].map((i) => vertex(positions, i));
      const face = cross(sub(b, a), sub(c, a));
      assert.ok(Math.hypot(...face) > 0, `${kind}/${segments}: triangle ${t / 3} is degenerate`);
      const n = vertex(normals, indices[t]);
      assert.ok(dot(face, n) > 0, `${kind}/${segments}: triangle ${t / 3} faces inward`);
    }
  }
});

test('every mesh is closed: each edge, welded by position, is used once in each direction', () => {
  for (const { kind, segments } of CASES) {
    const { positions, indices } = createMesh(kind, segments);
    const key = (i) => vertex(positions, i).map((v) => Math.round(v * 1e5)).join(',');
    const edges = new Map();
    for (let t = 0; t < indices.length; t += 3) {
      for (let e = 0; e < 3; e++) {
        const from = key(indices[t + e]);
        const to = key(indices[t + ((e + 1) % 3)]);
        edges.set(`${from}>${to}`, (edges.get(`${from}>${to}`) ?? 0) + 1);
      }
    }
    for (const [edge, count] of edges) {
      const [from, to] = edge.split('>');
      assert.equal(count, 1, `${kind}/${segments}: edge ${edge} used ${count} times`);
      assert.equal(edges.get(`${to}>${from}`), 1, `${kind}/${segments}: edge ${edge} has no twin`);
    }
  }
});

test('the sphere\'s normals are its positions (radius 1) and indices fit their type', () => {
  const mesh = createMesh('sphere', 64);
  for (let i = 0; i < mesh.positions.length; i++) assert.equal(mesh.positions[i], mesh.normals[i]);
  assert.ok(mesh.indices instanceof Uint16Array);
  const big = createMesh('sphere', 512);
  assert.ok(big.indices instanceof Uint32Array, '512 segments need 32-bit indices');
  assert.ok(big.indices.reduce((a, b) => Math.max(a, b)) < big.positions.length / 3);
});

test('the segment count sets the tessellation; the cube keeps its 12 triangles', () => {
  assert.ok(createMesh('sphere', 128).indices.length > createMesh('sphere', 16).indices.length);
  assert.equal(createMesh('cube', 64).indices.length, 36);
  assert.throws(() => createMesh('teapot', 8), /unknown mesh kind/);
});
