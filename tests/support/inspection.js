// What the pixel lookups are held to: scenes that exercise every rule of the reference pipeline, and a
// check that a lookup agrees with renderReference at every pixel of a scene.
import assert from 'node:assert/strict';
import { mat3 } from 'gl-matrix';
import { buildScene } from '../../src/scene/scene.js';
import { validate } from '../../src/scene/state.js';
import { createMesh } from '../../src/scene/meshes.js';
import { renderReference } from '../../src/reference/rasterizer.js';
import { randomState } from './random-state.js';
import { inErrorView, objectOf, withObjects } from './objects.js';

export const SIZE = 48;
export const sceneOf = (patch, size = SIZE) => buildScene(validate(patch).state, [size, size]);

/** M, the upper-left 3×3 of MV, float32-rounded: the naive normal matrix. */
export const naiveNormalMatrix = (modelView) => Array.from(Float32Array.from(
  mat3.fromMat4(new Float64Array(9), Float64Array.from(modelView))));
/** A random state with at most `segments` segments, so that 48×48 inspections stay quick. */
const smallRandom = (seed, segments = 24, edit = () => {}) => {
  const state = randomState(seed);
  state.mesh.segments = Math.min(state.mesh.segments, segments);
  edit(state);
  return buildScene(state, [SIZE, SIZE]);
};

/**
 * Looks up every pixel and holds each result to the rendered image.
 * @param {(scene: object, x: number, y: number, options: object) => object|null} lookup inspectPixel, or a locator's
 */
export function assertLookupAgrees(lookup, scene, options = {}) {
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
      const hit = lookup(scene, x, y, options);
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
export function scenes() {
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
