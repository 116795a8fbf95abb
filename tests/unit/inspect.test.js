import { test } from 'node:test';
import assert from 'node:assert/strict';
import { mat3 } from 'gl-matrix';
import { buildScene } from '../../src/scene/scene.js';
import { validate } from '../../src/scene/state.js';
import { createMesh } from '../../src/scene/meshes.js';
import { inspectPixel, renderReference } from '../../src/reference/rasterizer.js';
import { randomState } from '../support/random-state.js';
import { inErrorView, objectOf, withObjects } from '../support/objects.js';

const SIZE = 48;
const sceneOf = (patch, size = SIZE) => buildScene(validate(patch).state, [size, size]);

const naiveNormalMatrix = (modelView) => Array.from(Float32Array.from(mat3.fromMat4(new Float64Array(9), Float64Array.from(modelView))));
/** A random state with at most `segments` segments, so that 48×48 inspections stay quick. */
const smallRandom = (seed, segments = 24, edit = () => {}) => {
  const state = randomState(seed);
  state.mesh.segments = Math.min(state.mesh.segments, segments);
  edit(state);
  return buildScene(state, [SIZE, SIZE]);
};

/** Inspects every pixel and holds each result to the rendered image. */
function assertInspectorAgrees(scene, options = {}) {
  const image = renderReference(scene, options);
  const [width, height] = scene.viewport;
  const firstTriangles = [];
  let count = 0;
  for (const object of scene.objects) {
    firstTriangles.push(count);
    count += createMesh(object.mesh.kind, object.mesh.segments).indices.length / 3;
  }
  let covered = 0;
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const i = y * width + x; // image rows from the top, like the inspector's y
      const hit = inspectPixel(scene, x, y, options);
      if (!image.coverage[i]) {
        assert.equal(hit, null, `(${x}, ${y}) is background`);
        continue;
      }
      covered++;
      assert.ok(hit, `(${x}, ${y}) is covered`);
      assert.equal(hit.triangle, image.triangle[i], `(${x}, ${y}): the same triangle wins`);
      assert.deepEqual(hit.rgba8, [...image.rgba.subarray(4 * i, 4 * i + 3)].concat(255), `(${x}, ${y}): the same colour`);
      assert.deepEqual(hit.rgba8.slice(0, 3), hit.color.map((c) => Math.round(Math.min(1, Math.max(0, c)) * 255)));
      // The object is the one whose triangles the id falls among.
      const end = firstTriangles[hit.object + 1] ?? count;
      assert.ok(hit.triangle >= firstTriangles[hit.object] && hit.triangle < end, `(${x}, ${y}): triangle ${hit.triangle} of object ${hit.object}`);
      assert.equal(hit.name, (scene.objects ?? [{ name: 'object' }])[hit.object].name);
      for (const key of ['positionEye', 'normalEye', 'correctNormalEye']) {
        assert.ok(hit[key].length === 3 && hit[key].every(Number.isFinite), `${key} at (${x}, ${y})`);
      }
    }
  }
  return { covered, image };
}

/** Scenes that exercise every rule: both shading modes, mirrors, the error view, several objects, clipping. */
function scenes() {
  const out = [];
  for (const seed of [3, 11, 42]) out.push({ name: `random ${seed}`, scene: smallRandom(seed) });
  out.push({ name: 'per-vertex, random 7', scene: smallRandom(7, 24, (s) => { s.shading = 'vertex'; }) });
  out.push({
    name: 'mirrored torus, random 5',
    scene: smallRandom(5, 24, (s) => {
      s.mesh.kind = 'torus';
      const [x, y, z] = s.transform.scale.map(Math.abs);
      s.transform.scale = [-x || -1, y || 0.8, z || 1.2];
    }),
    frontFace: -1,
  });
  const stretched = smallRandom(19, 24, (s) => {
    s.mesh.kind = 'sphere';
    s.transform.scale = [1.7, 0.5, 1];
    s.shading = 'vertex';
  });
  const naive = naiveNormalMatrix(stretched.objects[0].modelView);
  out.push({ name: 'error view, naive N', scene: inErrorView(withObjects(stretched, [objectOf(stretched, 'object', naive)])) });
  const sphere = sceneOf({ mesh: { segments: 16 }, lights: [{ position: [1, 2, 3] }] });
  const cube = sceneOf({ mesh: { kind: 'cube' }, transform: { translate: [0.55, 0.35, 0.5], rotate: [25, 35, 0], scale: [-1, 1, 1] } });
  out.push({ name: 'sphere and a mirrored cube through it', scene: withObjects(sphere, [objectOf(sphere, 'sphere'), objectOf(cube, 'cube')]) });
  out.push({ name: 'the same, cube first', scene: withObjects(sphere, [objectOf(cube, 'cube'), objectOf(sphere, 'sphere')]) });
  out.push({
    name: 'the arm scene in the error view of N = M',
    scene: sceneOf({ scene: 'arm', view: { normalMatrix: 'naive', output: 'normal-error' }, mesh: { segments: 12 } }),
  });
  out.push({
    name: 'a cube through the near plane',
    scene: sceneOf({ mesh: { kind: 'cube' }, transform: { translate: [0.9, 0, 3.1], rotate: [0, 30, 0] } }),
  });
  out.push({
    name: 'a flattened torus, its two sides tie',
    scene: sceneOf({ mesh: { kind: 'torus', segments: 8 }, transform: { rotate: [80, 0, 20], scale: [1, 0, 1] }, lights: [{ position: [1, 2, 3] }] }),
    ties: true,
  });
  return out;
}

test('inspectPixel agrees with renderReference at every pixel, and is null exactly where nothing is drawn', () => {
  const list = scenes();
  assert.ok(list.some(({ frontFace }) => frontFace === -1));
  for (const { name, scene, frontFace, ties } of list) {
    if (frontFace !== undefined) assert.equal(scene.objects[0].frontFace, frontFace, `${name}: the case it is meant to be`);
    for (const subpixelBits of [4, undefined]) {
      const { covered, image } = assertInspectorAgrees(scene, { subpixelBits });
      assert.ok(covered > 30 && covered < SIZE * SIZE, `${name}: ${covered} pixels covered`);
      if (ties) assert.ok(image.tie.some((t) => t), `${name}: some pixels are depth ties`);
    }
  }
});

test('the mesh option and the sample offset mean what they mean to renderReference', () => {
  const scene = sceneOf({ mesh: { segments: 64 }, transform: { rotate: [10, 20, 0] } });
  assertInspectorAgrees(scene, { mesh: createMesh('sphere', 5), subpixelBits: 4 });
  assertInspectorAgrees(scene, { subpixelBits: 4, sampleOffset: [1 / 16, -1 / 16] });
});

test('y counts rows from the top: a sphere moved up is hit in the top rows, and its points project back into the pixel', () => {
  const scene = sceneOf({ transform: { translate: [0.5, 1.2, 0], scale: [0.5, 0.5, 0.5] } });
  const image = renderReference(scene);
  let top = 0, bottom = 0;
  for (let y = 0; y < SIZE; y++) {
    for (let x = 0; x < SIZE; x++) {
      const hit = inspectPixel(scene, x, y);
      if (!hit) continue;
      (y < SIZE / 2 ? top++ : bottom++);
      assert.equal(image.coverage[y * SIZE + x], 1);
      // Independently of the rasterizer: project the interpolated eye position with P. It lies on the
      // triangle, and perspective-correct interpolation puts it on the ray through the pixel centre.
      const P = scene.projection;
      const [ex, ey, ez] = hit.positionEye;
      const w = -ez; // P's last row is (0, 0, -1, 0)
      const column = ((P[0] * ex + P[8] * ez) / w + 1) * 0.5 * SIZE;
      const rowFromTop = SIZE - ((P[5] * ey + P[9] * ez) / w + 1) * 0.5 * SIZE;
      assert.ok(Math.abs(column - (x + 0.5)) < 1e-6 && Math.abs(rowFromTop - (y + 0.5)) < 1e-6,
        `(${x}, ${y}) projects to (${column}, ${rowFromTop})`);
      assert.ok(ey > 0, 'the sphere is above the eye');
      assert.deepEqual(hit.normalEye, hit.correctNormalEye, 'N used is the correct N');
    }
  }
  assert.ok(top > 50 && bottom === 0, `${top} pixels hit in the top half, ${bottom} in the bottom half`);
});

test('inspectPixel reports the object and its normals: the used and the correct normal differ under N = M', () => {
  const sphere = sceneOf({ mesh: { segments: 24 }, transform: { translate: [-0.6, 0, 0], scale: [1.8, 0.5, 0.5] } });
  const cube = sceneOf({ mesh: { kind: 'cube' }, transform: { translate: [0.8, 0, 0], scale: [0.5, 0.5, 0.5] } });
  const naive = naiveNormalMatrix(sphere.objects[0].modelView);
  const scene = inErrorView(withObjects(sphere, [objectOf(sphere, 'ellipsoid', naive), objectOf(cube, 'cube')]));
  const ellipsoid = inspectPixel(scene, 8, SIZE / 2 - 3);
  assert.equal(ellipsoid.object, 0);
  assert.equal(ellipsoid.name, 'ellipsoid');
  assert.notDeepEqual(ellipsoid.normalEye, ellipsoid.correctNormalEye);
  // Linear interpolation commutes with a matrix: the interpolated normals are N_used·n and N·n of one
  // interpolated object-space n, so (N_used⁻¹)·normalEye = (N⁻¹)·correctNormalEye.
  const times = (m, v) => [0, 1, 2].map((i) => m[i] * v[0] + m[3 + i] * v[1] + m[6 + i] * v[2]);
  const inverse = (m) => mat3.invert(new Float64Array(9), Float64Array.from(m));
  const a = times(inverse(naive), ellipsoid.normalEye);
  const b = times(inverse(sphere.objects[0].normalMatrix), ellipsoid.correctNormalEye);
  for (let i = 0; i < 3; i++) assert.ok(Math.abs(a[i] - b[i]) < 1e-9, `${a} and ${b}`);
  const box = inspectPixel(scene, SIZE - 12, SIZE / 2);
  assert.equal(box.object, 1);
  assert.equal(box.name, 'cube');
  assert.ok(box.triangle >= createMesh('sphere', 24).indices.length / 3, 'the cube\'s triangles come after the sphere\'s');
  assert.deepEqual(box.normalEye, box.correctNormalEye);
});

test('inspectPixel rejects coordinates outside the canvas', () => {
  const scene = sceneOf({});
  for (const [x, y] of [[-1, 0], [0, SIZE], [SIZE, 0], [1.5, 2], [NaN, 0]]) {
    assert.throws(() => inspectPixel(scene, x, y), RangeError, `(${x}, ${y})`);
  }
});
