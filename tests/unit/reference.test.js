import { test } from 'node:test';
import assert from 'node:assert/strict';
import { BACKGROUND, buildScene } from '../../src/scene/scene.js';
import { presetState } from '../../src/scene/presets.js';
import { validate } from '../../src/scene/state.js';
import { mat3, mat4 } from 'gl-matrix';
import { continuous, renderReference, to8bit, weldedVertices } from '../../src/reference/rasterizer.js';
import { renderAnalyticSphere } from '../../src/reference/analytic-sphere.js';
import { compareImages, edgeBand } from '../../src/reference/metrics.js';
import { CUBE_HALF_SIZE, createMesh } from '../../src/scene/meshes.js';
import { NORMAL_ERROR_RAMP, normalErrorColor } from '../../src/lighting/normal-error.js';
import { inErrorView, objectOf, withObjects } from '../support/objects.js';

const BACKGROUND_8BIT = BACKGROUND.slice(0, 3).map(to8bit);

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

test('the background is the clear colour, 0.4 → 102, and is not covered', () => {
  assert.deepEqual(BACKGROUND_8BIT, [102, 102, 102]);
  const image = renderReference(sceneOf({}));
  assert.deepEqual(at(image, 0, 0), BACKGROUND_8BIT);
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

// ---- Several objects, one depth buffer ----------------------------------------------------------

/** A scene reduced to its top-level object, as before scenes had `objects`. */
const triangleCount = ({ kind, segments }) => createMesh(kind, segments).indices.length / 3;

/**
 * Ray casting, independent of the rasterizer: the ray from the eye through the centre of pixel (x, y)
 * (row y from the top) in eye space is t·d with d.z = -1, so t is the eye-space depth. Returns the
 * nearest t > 0 at which it meets the object (a unit sphere or the cube) placed by modelView, or null,
 * and for the sphere |cos| of the angle between the ray and the object-space normal.
 */
function castRay(scene, modelView, kind, x, y) {
  const [width, height] = scene.viewport;
  const P = scene.projection; // a perspective projection: ndc.x = P[0]·x / -z, ndc.y = P[5]·y / -z
  const d = [((2 * (x + 0.5)) / width - 1) / P[0], (1 - (2 * (y + 0.5)) / height) / P[5], -1];
  const inverse = mat4.invert(new Float64Array(16), Float64Array.from(modelView));
  const o = [inverse[12], inverse[13], inverse[14]];
  const dir = [0, 1, 2].map((i) => inverse[i] * d[0] + inverse[4 + i] * d[1] + inverse[8 + i] * d[2]);
  const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  if (kind === 'sphere') {
    const a = dot(dir, dir), b = 2 * dot(o, dir), c = dot(o, o) - 1;
    const disc = b * b - 4 * a * c;
    if (disc < 0) return null;
    const t = (-b - Math.sqrt(disc)) / (2 * a);
    if (!(t > 0)) return null;
    const p = o.map((v, i) => v + t * dir[i]);
    return { t, cos: Math.abs(dot(p, dir)) / Math.sqrt(a), p };
  }
  let near = -Infinity, far = Infinity; // slabs of the cube |x|, |y|, |z| <= CUBE_HALF_SIZE
  for (let i = 0; i < 3; i++) {
    const t0 = (-CUBE_HALF_SIZE - o[i]) / dir[i], t1 = (CUBE_HALF_SIZE - o[i]) / dir[i];
    near = Math.max(near, Math.min(t0, t1));
    far = Math.min(far, Math.max(t0, t1));
  }
  return near <= far && near > 0 ? { t: near, cos: 1 } : null;
}

const SMALL = 96;
const sphereScene = sceneOf({ mesh: { kind: 'sphere', segments: 64 }, lights: [{ position: [1, 2, 3] }] }, SMALL);
const cubeScene = sceneOf({
  mesh: { kind: 'cube' },
  transform: { translate: [0.55, 0.35, 0.5], rotate: [25, 35, 0], scale: [-1, 1, 1] }, // mirrored: frontFace -1
  lights: [{ position: [1, 2, 3] }],
}, SMALL);

test('two objects share one depth buffer: each pixel shows the object a ray meets first, in either draw order', () => {
  const sphere = renderReference(sphereScene);
  const cube = renderReference(cubeScene);
  const nSphere = triangleCount(sphereScene.objects[0].mesh), nCube = triangleCount(cubeScene.objects[0].mesh);
  assert.deepEqual([sphereScene.objects[0].frontFace, cubeScene.objects[0].frontFace], [1, -1], 'each object is culled by its own front face');
  const orders = [
    { objects: [objectOf(sphereScene, 'sphere'), objectOf(cubeScene, 'cube')], first: { sphere: 0, cube: nSphere } },
    { objects: [objectOf(cubeScene, 'cube'), objectOf(sphereScene, 'sphere')], first: { cube: 0, sphere: nCube } },
  ];
  for (const { objects, first } of orders) {
    const both = renderReference(withObjects(sphereScene, objects));
    const won = { sphere: 0, cube: 0 };
    const expectAt = (i, name, alone) => {
      const rgba = (image) => Array.from(image.rgba.subarray(4 * i, 4 * i + 4));
      assert.deepEqual(rgba(both), rgba(alone), `pixel ${i} shows the ${name}`);
      assert.equal(both.triangle[i], alone.triangle[i] + first[name], `pixel ${i}: the ${name}'s triangle, numbered globally`);
      assert.equal(both.coverage[i], 1);
    };
    for (let i = 0; i < SMALL * SMALL; i++) {
      const [x, y] = [i % SMALL, Math.floor(i / SMALL)];
      if (!sphere.coverage[i] && !cube.coverage[i]) {
        assert.equal(both.coverage[i], 0);
        assert.equal(both.triangle[i], -1);
        assert.deepEqual(Array.from(both.rgba.subarray(4 * i, 4 * i + 3)), BACKGROUND_8BIT);
      } else if (!cube.coverage[i]) {
        expectAt(i, 'sphere', sphere);
      } else if (!sphere.coverage[i]) {
        expectAt(i, 'cube', cube);
      } else {
        const s = castRay(sphereScene, sphereScene.objects[0].modelView, 'sphere', x, y);
        const c = castRay(cubeScene, cubeScene.objects[0].modelView, 'cube', x, y);
        // The mesh sphere lies within 0.0013 of the true one; along a ray at cos ≥ 0.3 to the normal,
        // that moves its depth by less than 0.005, a tenth of the margin.
        if (!s || !c || s.cos < 0.3 || Math.abs(s.t - c.t) < 0.05) continue;
        const name = s.t < c.t ? 'sphere' : 'cube';
        won[name]++;
        expectAt(i, name, name === 'sphere' ? sphere : cube);
      }
    }
    assert.ok(won.sphere > 100 && won.cube > 100, `both objects are in front somewhere: ${JSON.stringify(won)}`);
  }
});

test('triangle ids are global and corners of different objects are never continuous', () => {
  // Two copies of the same cube: per object, their triangle and welded-vertex numbers would coincide.
  const left = sceneOf({ mesh: { kind: 'cube' }, transform: { translate: [-0.8, 0, 0], rotate: [30, 40, 0], scale: [0.6, 0.6, 0.6] } }, SMALL);
  const right = sceneOf({ mesh: { kind: 'cube' }, transform: { translate: [0.8, 0, 0], rotate: [30, 40, 0], scale: [0.6, 0.6, 0.6] } }, SMALL);
  const scene = withObjects(left, [objectOf(left, 'left'), objectOf(right, 'right')]);
  const image = renderReference(scene);
  const alone = renderReference(left);
  assert.equal(image.corners.length, 3 * 24);
  const seen = { left: new Set(), right: new Set() };
  for (let i = 0; i < SMALL * SMALL; i++) {
    if (image.triangle[i] < 0) continue;
    seen[i % SMALL < SMALL / 2 ? 'left' : 'right'].add(image.triangle[i]);
  }
  assert.ok([...seen.left].every((t) => t >= 0 && t < 12), `left cube: ${[...seen.left]}`);
  assert.ok([...seen.right].every((t) => t >= 12 && t < 24), `right cube: ${[...seen.right]}`);
  assert.ok(seen.left.size >= 4 && seen.right.size >= 4, 'both cubes show several triangles');
  for (let s = 0; s < 12; s++) {
    for (let t = 0; t < 12; t++) {
      assert.equal(continuous(image.corners, s, 12 + t), false, `left ${s} and right ${t}`);
      // Within an object, continuity is the object's own.
      assert.equal(continuous(image.corners, s, t), continuous(alone.corners, s, t));
      assert.equal(continuous(image.corners, 12 + s, 12 + t), continuous(alone.corners, s, t));
    }
  }
  // A sphere and a cube: no triangle of one meets a triangle of the other.
  const mixed = renderReference(withObjects(sphereScene, [objectOf(sphereScene, 'sphere'), objectOf(cubeScene, 'cube')]));
  const n = triangleCount(sphereScene.objects[0].mesh);
  assert.equal(mixed.corners.length, 3 * (n + 12));
  for (let s = 0; s < n; s++) {
    for (let t = n; t < n + 12; t++) assert.equal(continuous(mixed.corners, s, t), false, `sphere ${s} and cube ${t}`);
  }
});

test('where two objects meet, the edge band marks the occlusion', () => {
  const scene = withObjects(sphereScene, [objectOf(sphereScene, 'sphere'), objectOf(cubeScene, 'cube')]);
  const image = renderReference(scene);
  const band = edgeBand(SMALL, SMALL, image.coverage, image);
  const n = triangleCount(sphereScene.objects[0].mesh);
  let meetings = 0;
  for (let y = 0; y < SMALL; y++) {
    for (let x = 0; x + 1 < SMALL; x++) {
      const i = y * SMALL + x;
      const a = image.triangle[i], b = image.triangle[i + 1];
      if (a < 0 || b < 0 || (a < n) === (b < n)) continue;
      meetings++;
      assert.ok(band[i] && band[i + 1], `pixels ${i} and ${i + 1} show different objects`);
    }
  }
  assert.ok(meetings > 20, `${meetings} meetings`);
});

test('the mesh option replaces the first object\'s mesh only', () => {
  const coarse = createMesh('sphere', 6);
  const both = renderReference(withObjects(sphereScene, [objectOf(sphereScene, 'sphere'), objectOf(cubeScene, 'cube')]), { mesh: coarse });
  const sphere = renderReference(sphereScene, { mesh: coarse });
  const fine = renderReference(sphereScene);
  const cube = renderReference(cubeScene);
  assert.ok(compareImages(sphere.rgba, fine.rgba).max > 20, 'the coarse sphere looks different');
  let checked = 0;
  for (let i = 0; i < SMALL * SMALL; i++) {
    const expected = sphere.coverage[i] && !cube.coverage[i] ? sphere : !sphere.coverage[i] && cube.coverage[i] ? cube : null;
    if (!expected) continue;
    checked++;
    assert.deepEqual(Array.from(both.rgba.subarray(4 * i, 4 * i + 3)), Array.from(expected.rgba.subarray(4 * i, 4 * i + 3)), `pixel ${i}`);
    assert.equal(both.triangle[i], expected.triangle[i] + (expected === cube ? coarse.indices.length / 3 : 0));
  }
  assert.ok(checked > 1000);
});

// ---- The normal-error view ----------------------------------------------------------------------

/** The upper-left 3×3 of MV: the naive normal matrix, as uploaded. */
const naiveNormalMatrix = (modelView) => Array.from(Float32Array.from(mat3.fromMat4(new Float64Array(9), Float64Array.from(modelView))));
const errorView = (scene, normalMatrix) => inErrorView(withObjects(scene, [objectOf(scene, 'object', normalMatrix)]));

test('the error view is the 0° colour everywhere when the normal matrix used is the correct one', () => {
  const zero = NORMAL_ERROR_RAMP[0].map((c) => Math.round(c * 255)); // [13, 26, 89] today
  for (const patch of [
    { mesh: { kind: 'torus', segments: 32 }, transform: { rotate: [40, 10, 30], scale: [1.6, 0.5, 1] } },
    { mesh: { kind: 'sphere', segments: 24 }, transform: { scale: [2, 0.5, -1] }, shading: 'vertex' },
  ]) {
    const scene = sceneOf(patch, 64);
    const lit = renderReference(scene);
    const image = renderReference(errorView(scene, scene.objects[0].normalMatrix));
    assert.deepEqual(image.coverage, lit.coverage, 'the error view covers what the lit view covers');
    let covered = 0;
    for (let i = 0; i < 64 * 64; i++) {
      const rgb = Array.from(image.rgba.subarray(4 * i, 4 * i + 3));
      if (image.coverage[i]) covered++;
      assert.deepEqual(rgb, image.coverage[i] ? zero : BACKGROUND_8BIT, `pixel ${i}`);
    }
    assert.ok(covered > 300);
  }
});

test('the error view under a non-uniform scale with N = M shows the angle between M·n and (M⁻¹)ᵀ·n', () => {
  const scene = sceneOf({ mesh: { kind: 'sphere', segments: 128 }, transform: { rotate: [0, 0, 30], scale: [2, 0.5, 1] } }, 128);
  const naive = naiveNormalMatrix(scene.objects[0].modelView);
  const image = renderReference(errorView(scene, naive));
  // Independently: where the ray meets the exact ellipsoid, the object-space normal is the hit point p,
  // and the two eye-space normals are M·p and (M⁻¹)ᵀ·p.
  const M = mat3.fromMat4(new Float64Array(9), Float64Array.from(scene.objects[0].modelView));
  const normalM = mat3.transpose(new Float64Array(9), mat3.invert(new Float64Array(9), M));
  const times = (m, v) => [0, 1, 2].map((i) => m[i] * v[0] + m[3 + i] * v[1] + m[6 + i] * v[2]);
  const angle = (a, b) => {
    const cos = (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / (Math.hypot(...a) * Math.hypot(...b));
    return (Math.acos(Math.min(1, cos)) * 180) / Math.PI;
  };
  let checked = 0, largest = 0;
  for (let y = 0; y < 128; y += 3) {
    for (let x = 0; x < 128; x += 3) {
      const i = y * 128 + x;
      const hit = castRay(scene, scene.objects[0].modelView, 'sphere', x, y);
      if (!hit || !image.coverage[i]) continue;
      // Away from the outline, where the mesh and the ellipsoid are close along the ray.
      if (hit.cos < 0.5) continue;
      const degrees = angle(times(M, hit.p), times(normalM, hit.p));
      // By hand: M = V·Rz·S with V a translation, so the angle is that between S·p and S⁻¹·p, whose
      // dot product is |p|² = 1.
      const byHand = (Math.acos(1 / (Math.hypot(2 * hit.p[0], 0.5 * hit.p[1], hit.p[2]) *
        Math.hypot(hit.p[0] / 2, hit.p[1] / 0.5, hit.p[2]))) * 180) / Math.PI;
      assert.ok(Math.abs(byHand - degrees) < 1e-4, `${byHand}° by hand, ${degrees}° with gl-matrix`);
      const expected = normalErrorColor([0, 0, 0], degrees).map((c) => Math.round(c * 255));
      const got = Array.from(image.rgba.subarray(4 * i, 4 * i + 3));
      const error = Math.max(...got.map((v, c) => Math.abs(v - expected[c])));
      assert.ok(error <= 2, `pixel (${x}, ${y}): ${got}, expected ${expected} for ${degrees.toFixed(2)}°`);
      largest = Math.max(largest, degrees);
      checked++;
    }
  }
  assert.ok(checked > 300, `${checked} pixels checked`);
  assert.ok(largest > 30, `the largest angle is ${largest}°`);
});

test('the error view interpolates the normals per fragment whatever the shading mode', () => {
  const patch = { mesh: { kind: 'sphere', segments: 8 }, transform: { rotate: [20, 30, 0], scale: [1.8, 0.6, 1] } };
  const fragment = sceneOf(patch, 64);
  const vertex = sceneOf({ ...patch, shading: 'vertex' }, 64);
  const naive = naiveNormalMatrix(fragment.objects[0].modelView);
  const a = renderReference(errorView(fragment, naive));
  const b = renderReference(errorView(vertex, naive));
  assert.deepEqual(b.rgba, a.rgba);
  // On a coarse sphere, per-vertex colours would be visibly flatter: the views are not trivially equal.
  const lit = [renderReference(fragment), renderReference(vertex)];
  assert.ok(compareImages(lit[0].rgba, lit[1].rgba).max > 5);
});
