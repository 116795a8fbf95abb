import { test } from 'node:test';
import assert from 'node:assert/strict';
import { mat3 } from 'gl-matrix';
import { createMesh } from '../../src/scene/meshes.js';
import { inspectPixel, renderReference } from '../../src/reference/rasterizer.js';
import { inErrorView, objectOf, withObjects } from '../support/objects.js';
import { SIZE, assertLookupAgrees, naiveNormalMatrix, sceneOf, scenes } from '../support/inspection.js';

/** Inspects every pixel and holds each result to the rendered image. */
const assertInspectorAgrees = (scene, options = {}) => assertLookupAgrees(inspectPixel, scene, options);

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
