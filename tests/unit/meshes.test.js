import { test } from 'node:test';
import assert from 'node:assert/strict';
import { createMesh, MESH_KINDS, meshExtent, sphereInnerRadius } from '../../src/scene/meshes.js';
import { teapotSteps } from '../../src/scene/teapot.js';

const CASES = MESH_KINDS.flatMap((kind) => [3, 8, 64, 300].map((segments) => ({ kind, segments })));
// The teapot is an open surface from Newell's patches (src/scene/teapot.js), with its own tests below.
const SOLIDS = CASES.filter(({ kind }) => kind !== 'teapot');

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
  for (const { kind, segments } of SOLIDS) {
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
  for (const { kind, segments } of SOLIDS) {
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

test('the segment count sets the tessellation; the cube keeps its 12 triangles, the letter F its 36', () => {
  assert.ok(createMesh('sphere', 128).indices.length > createMesh('sphere', 16).indices.length);
  assert.equal(createMesh('cube', 64).indices.length, 36);
  assert.deepEqual([3, 64].map((n) => createMesh('letter-f', n).indices.length), [108, 108], '8 + 8 cap triangles, 10 sides of 2');
  assert.throws(() => createMesh('dodecahedron', 8), /unknown mesh kind/);
});

test('every mesh fits its meshExtent box and touches each of its faces', () => {
  for (const { kind, segments } of CASES) {
    const { positions } = createMesh(kind, segments);
    const extent = meshExtent(kind);
    for (let axis = 0; axis < 3; axis++) {
      let max = 0;
      for (let i = axis; i < positions.length; i += 3) max = Math.max(max, Math.abs(positions[i]));
      assert.ok(max <= extent[axis] * (1 + 1e-6), `${kind}/${segments} axis ${axis}: ${max} > ${extent[axis]}`);
      // The sphere's coarsest grids miss its equator's extremes; the box is still a bound.
      if (kind !== 'sphere' && kind !== 'torus' && kind !== 'teapot') assert.ok(max >= extent[axis] * (1 - 1e-6), `${kind} axis ${axis}: ${max} < ${extent[axis]}`);
    }
  }
  assert.throws(() => meshExtent('dodecahedron'), /unknown mesh kind/);
});

test('the letter F has no mirror symmetry: mirrored in x or in y it is a different solid (a cube is not)', () => {
  const key = (p) => p.map((v) => Math.round(v * 1e5) + 0).join(',');
  const pointSet = (positions) => new Set(Array.from({ length: positions.length / 3 }, (_, i) => key(vertex(positions, i))));
  // Centred on its box, the letter's mirror images in x and in y land on points it does not have.
  const mirrors = (kind, axis) => {
    const { positions } = createMesh(kind, 8);
    const points = pointSet(positions);
    const flipped = positions.map((v, i) => (i % 3 === axis ? -v : v));
    return [...pointSet(flipped)].every((p) => points.has(p));
  };
  assert.deepEqual([0, 1].map((axis) => mirrors('letter-f', axis)), [false, false]);
  assert.deepEqual([0, 1, 2].map((axis) => mirrors('cube', axis)), [true, true, true]);
  // Its front face (+z) is the F's area: 5 + 2 + 1.5 grid squares of LETTER_UNIT².
  const { positions, normals, indices } = createMesh('letter-f', 8);
  let front = 0;
  for (let t = 0; t < indices.length; t += 3) {
    if (normals[3 * indices[t] + 2] !== 1) continue;
    const [a, b, c] = [indices[t], indices[t + 1], indices[t + 2]].map((i) => vertex(positions, i));
    front += cross(sub(b, a), sub(c, a))[2] / 2;
  }
  assert.ok(Math.abs(front - 8.5 * 0.32 ** 2) < 1e-6, `front area ${front}`);
});

test('every triangle of the sphere lies outside its sphereInnerRadius, and only just', () => {
  for (const segments of [3, 4, 5, 6, 7, 8, 12, 13, 16, 24, 64, 127, 300]) {
    const { positions, indices } = createMesh('sphere', segments);
    let nearest = Infinity;
    for (let t = 0; t < indices.length; t += 3) {
      const [a, b, c] = [indices[t], indices[t + 1], indices[t + 2]].map((i) => vertex(positions, i));
      const n = cross(sub(b, a), sub(c, a));
      nearest = Math.min(nearest, dot(n, a) / Math.hypot(...n)); // the plane's distance from the centre
    }
    const inner = sphereInnerRadius(segments);
    assert.ok(inner <= nearest && inner > nearest - 0.2, `${segments} segments: inner radius ${inner}, nearest plane ${nearest}`);
  }
});

// The Utah teapot. What holds: unit normals (above), bounds (above, and within 1 of the origin here),
// and outward winding. What does not: the classic patches are not a closed solid (the lid rests on the
// rim with a gap, the spout and the handle pass into the body untrimmed, the spout is open), so the
// edge-pairing test above cannot hold for it and is not run on it.
const face = (positions, indices, t) => {
  const [a, b, c] = [indices[t], indices[t + 1], indices[t + 2]].map((i) => vertex(positions, i));
  return { a, n: cross(sub(b, a), sub(c, a)) };
};

test('the teapot winds outward: each triangle agrees with all three vertex normals from the patch derivatives', () => {
  // From 6 grid steps per patch edge; coarser, the chords across the spout's lip and the lid's knob,
  // where the surface turns sharply, can face against a corner's normal.
  for (const segments of [48, 64, 128, 300]) {
    const { positions, normals, indices } = createMesh('teapot', segments);
    for (let t = 0; t < indices.length; t += 3) {
      const { n } = face(positions, indices, t);
      assert.ok(Math.hypot(...n) > 0, `${segments}: triangle ${t / 3} is degenerate`);
      for (let k = 0; k < 3; k++) {
        assert.ok(dot(n, vertex(normals, indices[t + k])) > 0, `${segments}: triangle ${t / 3} faces against vertex ${k}'s normal`);
      }
    }
  }
});

test('the teapot encloses a positive volume, and its lid\'s top and bottom\'s centre face up and down', () => {
  for (const segments of [3, 64]) {
    const { positions, normals, indices } = createMesh('teapot', segments);
    // Σ a·(b×c)/6 over an open surface is not its volume, but a surface wound inward gives a negative sum.
    let volume = 0;
    for (let t = 0; t < indices.length; t += 3) {
      const { a, n } = face(positions, indices, t);
      volume += dot(a, n) / 6;
    }
    assert.ok(volume > 0.5, `${segments}: volume ${volume}`);
    // The poles, where ∂P/∂v vanishes: the topmost and bottommost vertices on the axis.
    let top = 0, bottom = 0;
    for (let i = 0; i < positions.length / 3; i++) {
      if (positions[3 * i + 1] > positions[3 * top + 1]) top = i;
      if (positions[3 * i + 1] < positions[3 * bottom + 1]) bottom = i;
    }
    const near = (n, expected) => n.every((v, i) => Math.abs(v - expected[i]) < 1e-6);
    assert.ok(near(vertex(normals, top), [0, 1, 0]), `${segments}: the lid's top has normal ${vertex(normals, top)}`);
    assert.ok(near(vertex(normals, bottom), [0, -1, 0]), `${segments}: the bottom's centre has normal ${vertex(normals, bottom)}`);
  }
});

test('the teapot lies within 1 of the origin, centred on its box, and its tessellation follows the segments', () => {
  for (const segments of [3, 64, 512]) {
    const { positions, indices } = createMesh('teapot', segments);
    for (let i = 0; i < positions.length; i += 3) assert.ok(Math.hypot(positions[i], positions[i + 1], positions[i + 2]) <= 1);
    // 32 patches of n × n cells, 2 triangles each, less one at each of the 8 pole patches' n pole cells.
    const n = teapotSteps(segments);
    assert.equal(indices.length / 3, 32 * 2 * n * n - 8 * n, `${segments} segments`);
  }
  // Centred on its box: the spout's tip (+x) as far out as the handle's back (−x).
  const { positions } = createMesh('teapot', 64);
  let minX = 0, maxX = 0;
  for (let i = 0; i < positions.length; i += 3) { minX = Math.min(minX, positions[i]); maxX = Math.max(maxX, positions[i]); }
  assert.ok(Math.abs(maxX + minX) < 1e-3 && maxX > 0.9, 'centred in x');
  assert.ok(teapotSteps(64) === 8 && teapotSteps(3) === 2 && teapotSteps(512) === 64);
});
