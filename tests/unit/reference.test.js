import { test } from 'node:test';
import assert from 'node:assert/strict';
import { buildScene } from '../../src/scene/scene.js';
import { presetState } from '../../src/scene/presets.js';
import { validate } from '../../src/scene/state.js';
import { renderReference, to8bit, weldedVertices } from '../../src/reference/rasterizer.js';
import { renderAnalyticSphere } from '../../src/reference/analytic-sphere.js';
import { compareImages, edgeBand } from '../../src/reference/metrics.js';
import { createMesh } from '../../src/scene/meshes.js';

const SIZE = 256;
const sceneOf = (patch, size = SIZE) => buildScene(validate(patch).state, [size, size]);
const at = (image, x, y) => Array.from(image.rgba.subarray((y * image.width + x) * 4, (y * image.width + x) * 4 + 3));

test('the brightest diffuse point of a sphere lit head-on is g_a + l_a·m_a + l_d·m_d, by hand', () => {
  // Light toward the viewer, specular off. At the centre n̂ = l̂ = (0, 0, 1), so l̂·n̂ = 1:
  // R = 0.05 + 0.2·0.2 + 0.8·0.2 = 0.25, G = 0.05 + 0.2·0.35 + 0.8·0.35 = 0.40, B = 0.05 + 0.2·0.7 + 0.8·0.7 = 0.75.
  const image = renderReference(sceneOf({ lights: [{ position: [0, 0, 1] }], terms: { specular: false } }));
  const expected = [to8bit(0.25), to8bit(0.4), to8bit(0.75)];
  assert.deepEqual(expected, [64, 102, 191]);
  assert.deepEqual(at(image, SIZE / 2, SIZE / 2), expected);
  let brightest = 0;
  for (let i = 0; i < SIZE * SIZE; i++) brightest = Math.max(brightest, image.rgba[4 * i + 2]);
  assert.equal(brightest, 191, 'no pixel is brighter than the centre');
});

test('a pixel where l̂·n̂ < 0 shows only the ambient term, g_a + l_a·m_a', () => {
  // Light from +x: the left half of the sphere faces away. (0.09, 0.12, 0.19) in 8 bits is (23, 31, 48).
  const image = renderReference(sceneOf({ lights: [{ position: [1, 0, 0] }] }));
  assert.deepEqual(at(image, SIZE / 2 - 50, SIZE / 2), [23, 31, 48]);
  assert.notDeepEqual(at(image, SIZE / 2 + 50, SIZE / 2), [23, 31, 48], 'the lit side is brighter');
});

test('the background is the clear colour, 0.1 → 26, and is not covered', () => {
  const image = renderReference(sceneOf({}));
  assert.deepEqual(at(image, 0, 0), [26, 26, 26]);
  assert.equal(image.coverage[0], 0);
  assert.ok(image.coverage[(SIZE / 2) * SIZE + SIZE / 2] > 0);
});

test('the 256-segment sphere matches the analytic sphere within 2 levels inside the silhouette', () => {
  for (const patch of [{}, presetState('non-uniform-scale'), presetState('two-lights')]) {
    const scene = sceneOf({ ...patch, mesh: { kind: 'sphere', segments: 256 } });
    const mesh = renderReference(scene);
    const exact = renderAnalyticSphere(scene);
    const interior = edgeBand(SIZE, SIZE, exact.coverage, mesh).map((b) => 1 - b);
    const stats = compareImages(mesh.rgba, exact.rgba, interior);
    assert.ok(stats.pixels > 5000);
    assert.ok(stats.max <= 2, `max ${stats.max}`);
  }
});

test('a coarse sphere is visibly less accurate than a fine one against the analytic sphere', () => {
  const errorAt = (segments) => {
    const scene = sceneOf({ mesh: { segments } });
    const mesh = renderReference(scene);
    const exact = renderAnalyticSphere(scene);
    return compareImages(mesh.rgba, exact.rgba, edgeBand(SIZE, SIZE, exact.coverage, mesh).map((b) => 1 - b)).mean;
  };
  assert.ok(errorAt(8) > 4 * errorAt(128));
});

test('a mirrored sphere (scale x = −1) looks like the sphere: culling and N keep the outside out', () => {
  const light = { lights: [{ position: [0, 0.5, 1] }] };
  const plain = renderReference(sceneOf(light));
  const mirrored = renderReference(sceneOf({ ...light, transform: { scale: [-1, 1, 1] } }));
  assert.ok(compareImages(plain.rgba, mirrored.rgba).max <= 1);
});

test('per-vertex equals per-fragment where the colour is constant over each face: a cube without specular', () => {
  // A directional light and a flat face give every vertex of the face the same colour, which is
  // also the equation's value at every pixel of the face.
  const patch = { mesh: { kind: 'cube' }, transform: { rotate: [30, 40, 0] }, terms: { specular: false } };
  const vertex = renderReference(sceneOf({ ...patch, shading: 'vertex' }));
  const fragment = renderReference(sceneOf(patch));
  assert.ok(compareImages(vertex.rgba, fragment.rgba).max <= 1);
});

test('per-vertex shading converges to per-fragment as the sphere is refined', () => {
  const meanError = (segments) => {
    const patch = { mesh: { segments }, material: { shininess: 16 } };
    const vertex = renderReference(sceneOf({ ...patch, shading: 'vertex' }));
    const fragment = renderReference(sceneOf(patch));
    return compareImages(vertex.rgba, fragment.rgba, edgeBand(SIZE, SIZE, fragment.coverage, vertex).map((b) => 1 - b)).mean;
  };
  const [coarse, medium, fine] = [8, 32, 128].map(meanError);
  assert.ok(coarse > 2 * medium && medium > 2 * fine && fine < 0.1, `${coarse}, ${medium}, ${fine}`);
});

test('an object crossing the near plane is clipped, not drawn inside out or as NaN', () => {
  // The cube's centre is 0.9 in front of the eye and its nearest corner 0.956 nearer: behind the eye.
  const image = renderReference(sceneOf({ mesh: { kind: 'cube' }, transform: { translate: [0.9, 0, 3.1], rotate: [0, 30, 0] } }));
  let covered = 0;
  for (let i = 0; i < image.coverage.length; i++) covered += image.coverage[i] > 0;
  assert.ok(covered > 0 && covered < SIZE * SIZE);
  assert.ok(image.rgba.every(Number.isFinite));
});

test('welded vertices join the sphere\'s seam and poles but keep the cube\'s faces apart', () => {
  const count = (kind) => new Set(weldedVertices(createMesh(kind, 32))).size;
  assert.equal(count('sphere'), 32 * 15 + 2);
  assert.equal(count('torus'), 32 * 16);
  assert.equal(count('cube'), 24);
});

test('the edge band follows silhouettes and creases, not the smooth interior', () => {
  const cube = renderReference(sceneOf({ mesh: { kind: 'cube' }, transform: { rotate: [30, 40, 0] } }));
  const band = edgeBand(SIZE, SIZE, cube.coverage, cube);
  const centre = (SIZE / 2) * SIZE + SIZE / 2;
  // Across the cube's middle row: background, silhouette, face, crease, face, silhouette, background.
  const row = Array.from(band.subarray(centre - SIZE / 2, centre + SIZE / 2));
  const runs = row.reduce((n, b, i) => n + (i > 0 && b !== row[i - 1]), 0);
  assert.ok(runs >= 6, `${runs} changes along the row`);
  const sphere = renderReference(sceneOf({}));
  const sphereBand = edgeBand(SIZE, SIZE, sphere.coverage, sphere);
  assert.equal(sphereBand[centre], 0);
  // The sphere's outline is a circle of radius 256 · tan(asin(1/4)) / tan(22.5°) / 2 ≈ 79.8 px about the
  // centre. Band pixels lie within 4 px of it: 1 px each side, diagonally a little more, and near the
  // pole, where the foreshortened rings of triangles are narrower than a pixel, neighbouring pixels can
  // show triangles that share no vertex.
  const radius = (SIZE / 2) * Math.tan(Math.asin(1 / 4)) / Math.tan(Math.PI / 8);
  let inBand = 0;
  for (let i = 0; i < sphereBand.length; i++) {
    if (!sphereBand[i]) continue;
    inBand++;
    const r = Math.hypot((i % SIZE) + 0.5 - SIZE / 2, Math.floor(i / SIZE) + 0.5 - SIZE / 2);
    assert.ok(Math.abs(r - radius) < 4, `band pixel ${i} is ${r - radius} px from the outline`);
  }
  assert.ok(inBand > 2 * 2 * Math.PI * radius, 'the band surrounds the outline');
  assert.ok(inBand < 4 * 2 * Math.PI * radius, `${inBand} band pixels: a thin ring`);
});
