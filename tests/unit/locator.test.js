// The pixel locator behind the inspector (src/reference/locator.js): the fragment renderReference keeps,
// at every pixel, both from the first lookup of a new geometry (a scan) and from its grid; a bounded
// number of triangles examined per lookup; and a geometry kept across changes of the lighting but not
// across changes of the transform, the mesh, the camera, the viewport or the snapping.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { PixelLocator } from '../../src/reference/locator.js';
import { renderReference } from '../../src/reference/rasterizer.js';
import { createMesh } from '../../src/scene/meshes.js';
import { buildScene } from '../../src/scene/scene.js';
import { validate } from '../../src/scene/state.js';
import { assertLookupAgrees, sceneOf, scenes } from '../support/inspection.js';

/** A lookup through one locator kept from call to call. */
const through = (locator) => (scene, x, y, options) => locator.locate(scene, x, y, options);

/** A lookup by a new locator every time: always the first lookup of its geometry, so never the grid. */
const scanning = (scene, x, y, options) => {
  const locator = new PixelLocator();
  const hit = locator.locate(scene, x, y, options);
  assert.equal(locator.stats.grids, 0);
  return hit;
};

test('one locator agrees with renderReference at every pixel of every scene, from its grid', () => {
  for (const { name, scene } of scenes()) {
    for (const subpixelBits of [4, undefined]) {
      const locator = new PixelLocator();
      assertLookupAgrees(through(locator), scene, { subpixelBits });
      const { builds, grids, lookups } = locator.stats;
      assert.deepEqual({ builds, grids, lookups }, { builds: 1, grids: 1, lookups: scene.viewport[0] * scene.viewport[1] }, name);
    }
  }
});

test('the first lookup of a geometry, made before there is a grid, agrees at every pixel too', () => {
  for (const { scene } of scenes()) assertLookupAgrees(scanning, scene, { subpixelBits: 4 });
});

test('the mesh option and the sample offset mean what they mean to renderReference, with and without the grid', () => {
  const scene = sceneOf({ mesh: { segments: 64 }, transform: { rotate: [10, 20, 0] } });
  for (const options of [{ mesh: createMesh('sphere', 5), subpixelBits: 4 }, { subpixelBits: 4, sampleOffset: [1 / 16, -1 / 16] }]) {
    assertLookupAgrees(through(new PixelLocator()), scene, options);
    assertLookupAgrees(scanning, scene, options);
  }
});

test('at 256 segments on 512×512, a lookup examines at most 1% of the triangles, and still agrees at every pixel', () => {
  // The bound: before the locator, every lookup set up all 65k triangles; now one examines only those
  // its cell lists (the boxes that meet the cell). The worst pixel is a pole seen end on, where the
  // boxes of the cap's 256 triangles all hold the pixel and the next ring's share its cell: 537 (0.8%)
  // for the tilted ellipsoid below, 176 for the sphere, 163 for the torus. On average over the pixels
  // drawn a cell lists 33 to 55 (under 0.1%). A scan, or cells of 64 px, examines thousands.
  for (const patch of [{}, { mesh: { kind: 'torus' } }, { transform: { rotate: [30, 40, 0], scale: [1.6, 0.6, 1] } }]) {
    const state = validate({ ...patch, mesh: { ...patch.mesh, segments: 256 } }).state;
    const scene = buildScene(state, [512, 512]);
    const triangles = createMesh(state.mesh.kind, 256).indices.length / 3;
    const image = renderReference(scene, { subpixelBits: 4 });
    const locator = new PixelLocator();
    locator.locate(scene, 0, 0, { subpixelBits: 4 }); // the first lookup of a geometry scans
    let worst = 0, sum = 0, drawn = 0;
    for (let y = 0; y < 512; y++) {
      for (let x = 0; x < 512; x++) {
        const before = locator.stats.visited;
        const hit = locator.locate(scene, x, y, { subpixelBits: 4 });
        const visited = locator.stats.visited - before;
        worst = Math.max(worst, visited);
        const i = y * 512 + x;
        assert.equal(hit ? hit.triangle : -1, image.triangle[i], `${state.mesh.kind} (${x}, ${y})`);
        if (!hit) continue;
        assert.deepEqual(hit.rgba8.slice(0, 3), [...image.rgba.subarray(4 * i, 4 * i + 3)], `${state.mesh.kind} (${x}, ${y})`);
        sum += visited;
        drawn++;
      }
    }
    assert.ok(worst > 0 && worst <= 0.01 * triangles, `${state.mesh.kind}: at most ${worst} of ${triangles} triangles in one lookup`);
    assert.ok(sum / drawn <= 0.001 * triangles, `${state.mesh.kind}: ${sum / drawn} triangles a lookup on average`);
    assert.equal(locator.stats.grids, 1);
  }
});

test('a change of the lighting keeps the geometry and its grid, and the lookup follows the change exactly', () => {
  const base = {
    mesh: { segments: 24 }, transform: { rotate: [20, 30, 0], scale: [1.2, 0.8, 1] },
    lights: [{ type: 'point', position: [1, 2, 3] }, { type: 'directional', position: [-1, 0, 1] }],
  };
  /** @type {[string, object][]} */
  const changes = [
    ['the material', { material: { diffuse: [0.1, 0.9, 0.3], specular: [0.2, 0.2, 0.9], shininess: 7 } }],
    ['a light', { lights: [{ type: 'point', position: [-2, 1, 1], diffuse: [1, 0.2, 0.2] }, base.lights[1]] }],
    ['a light off', { lights: [{ type: 'point', position: [-2, 1, 1], diffuse: [1, 0.2, 0.2] }, { ...base.lights[1], enabled: false }] }],
    ['the terms', { terms: { specular: false, ambient: false } }],
    ['the specular model', { specularModel: 'phong' }],
    ['per-vertex shading', { shading: 'vertex' }],
    ['a light, per-vertex', { shading: 'vertex', lights: [{ position: [3, -1, 2] }] }],
    ['the material, per-vertex', { shading: 'vertex', material: { diffuse: [0.9, 0.9, 0.1] } }],
    ['the naive normal matrix', { view: { normalMatrix: 'naive' } }],
    ['the error view', { view: { normalMatrix: 'naive', output: 'normal-error' } }],
  ];
  const pixels = [];
  for (let y = 3; y < 48; y += 6) for (let x = 2; x < 48; x += 5) pixels.push([x, y]);
  const locator = new PixelLocator();
  let state = validate(base).state;
  const first = buildScene(state, [48, 48]);
  for (const [x, y] of pixels) locator.locate(first, x, y, { subpixelBits: 4 });
  assert.deepEqual([locator.stats.builds, locator.stats.grids], [1, 1]);
  let changed = 0;
  for (const [what, patch] of changes) {
    state = validate(patch, state).state;
    const scene = buildScene(state, [48, 48]);
    const image = renderReference(scene, { subpixelBits: 4 });
    let hits = 0;
    for (const [x, y] of pixels) {
      const before = locator.locate(first, x, y, { subpixelBits: 4 });
      const hit = locator.locate(scene, x, y, { subpixelBits: 4 });
      assert.deepEqual(hit, new PixelLocator().locate(scene, x, y, { subpixelBits: 4 }), `${what}: (${x}, ${y}) as a fresh lookup`);
      if (!hit) continue;
      hits++;
      const i = 4 * (y * 48 + x);
      assert.deepEqual(hit.rgba8.slice(0, 3), [...image.rgba.subarray(i, i + 3)], `${what}: (${x}, ${y}) as renderReference`);
      if (hit.rgba8.some((c, k) => c !== before.rgba8[k])) changed++;
    }
    assert.ok(hits > 10, `${what}: ${hits} pixels hit`);
    assert.deepEqual([locator.stats.builds, locator.stats.grids], [1, 1], `${what} keeps the geometry`);
  }
  assert.ok(changed > changes.length * 5, `the colours changed at ${changed} lookups`);
});

test('a change of the transform, the mesh, the camera, the viewport, a front face or the snapping makes a new geometry', () => {
  const locator = new PixelLocator();
  let state = validate({ mesh: { segments: 16 } }).state;
  let viewport = [48, 48];
  let subpixelBits = 4;
  let edit = (scene) => scene;
  /** Two rounds of lookups: the first of a geometry scans, the second bins it; both as renderReference draws. */
  const look = (what) => {
    const scene = edit(buildScene(state, viewport));
    const image = renderReference(scene, { subpixelBits });
    const [width, height] = viewport;
    for (let round = 0; round < 2; round++) {
      for (const [x, y] of [[width / 2, height / 2], [width / 2 - 4, height / 2 + 6], [width / 2 + 6, Math.floor(height / 3)]]) {
        const hit = locator.locate(scene, x, y, { subpixelBits });
        const i = y * width + x;
        assert.equal(hit ? hit.triangle : -1, image.triangle[i], `${what}: (${x}, ${y})`);
        if (hit) assert.deepEqual(hit.rgba8.slice(0, 3), [...image.rgba.subarray(4 * i, 4 * i + 3)], `${what}: (${x}, ${y})`);
      }
    }
  };
  look('the first scene');
  /** @type {[string, () => void][]} */
  const changes = [
    ['a rotation', () => { state = validate({ transform: { rotate: [0, 25, 0] } }, state).state; }],
    ['a translation', () => { state = validate({ transform: { translate: [0.3, 0, 0] } }, state).state; }],
    ['the segment count', () => { state = validate({ mesh: { segments: 17 } }, state).state; }],
    ['the mesh kind', () => { state = validate({ mesh: { kind: 'torus' } }, state).state; }],
    ['the camera', () => { state = validate({ camera: { yaw: 20 } }, state).state; }],
    ['a mirror', () => { state = validate({ transform: { scale: [-1, 1, 1] } }, state).state; }],
    ['the viewport, the same projection', () => { viewport = [64, 64]; }],
    ['the viewport and the projection', () => { viewport = [40, 56]; }],
    ['the front face alone (the inside shows)', () => {
      edit = (scene) => ({ ...scene, objects: scene.objects.map((object) => ({ ...object, frontFace: -object.frontFace })) });
    }],
    ['the snapping', () => { subpixelBits = 8; }],
  ];
  changes.forEach(([what, change], k) => {
    change();
    look(what);
    assert.deepEqual([locator.stats.builds, locator.stats.grids], [k + 2, k + 2], `${what}: a new geometry, binned once`);
  });
});
