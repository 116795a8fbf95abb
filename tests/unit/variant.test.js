import { test } from 'node:test';
import assert from 'node:assert/strict';
import { mat4 } from 'gl-matrix';
import { variantOf } from '../../src/render/variant.js';
import { buildScene, SceneBuilder } from '../../src/scene/scene.js';
import { validate } from '../../src/scene/state.js';
import { isSimilarity, normalMatrix, similarityNormalMatrix } from '../../src/math/normal-matrix.js';

const sceneOf = (patch) => buildScene(validate(patch).state, [64, 64]);
const defines = (patch) => variantOf(sceneOf(patch)).defines;

test('the variant compiles in the enabled lights, their types and the terms that can contribute', () => {
  assert.deepEqual(defines({}), ['NUM_LIGHTS 1', 'LIGHT_POINT_MASK 0', 'USE_AMBIENT', 'USE_DIFFUSE', 'USE_SPECULAR']);
  assert.deepEqual(defines({ shading: 'vertex', lights: [{ type: 'point' }, { enabled: false }, {}] }),
    ['PER_VERTEX', 'NUM_LIGHTS 2', 'LIGHT_POINT_MASK 1', 'USE_AMBIENT', 'USE_DIFFUSE', 'USE_SPECULAR']);
});

test('a term that is off, or black in the material or in every light, is compiled out', () => {
  const without = (patch, name) => assert.ok(!defines(patch).includes(name), JSON.stringify(patch));
  without({ terms: { specular: false } }, 'USE_SPECULAR');
  without({ material: { specular: [0, 0, 0] } }, 'USE_SPECULAR');
  without({ lights: [{ specular: [0, 0, 0] }, { specular: [0, 0, 0] }] }, 'USE_SPECULAR');
  without({ terms: { diffuse: false } }, 'USE_DIFFUSE');
  without({ material: { diffuse: [0, 0, 0] } }, 'USE_DIFFUSE');
  without({ globalAmbient: [0, 0, 0], material: { ambient: [0, 0, 0] } }, 'USE_AMBIENT');
  without({ terms: { ambient: false } }, 'USE_AMBIENT');
  // g_a alone keeps the ambient term even with no light.
  assert.ok(defines({ lights: [] }).includes('USE_AMBIENT'));
  assert.ok(!defines({ lights: [] }).includes('USE_DIFFUSE'));
});

test('values that do not change what can contribute keep the variant', () => {
  const key = (patch) => variantOf(sceneOf(patch)).key;
  const base = key({});
  for (const patch of [{ material: { shininess: 7 } }, { material: { diffuse: [0.9, 0.1, 0.3] } },
    { lights: [{ position: [3, -2, 1] }] }, { transform: { scale: [2, 0, -1] } }, { mesh: { kind: 'torus' } }]) {
    assert.equal(key(patch), base, JSON.stringify(patch));
  }
  // Eight lights of which seven are off need the same program as one light.
  assert.equal(key({ lights: [{}, ...Array.from({ length: 7 }, () => ({ enabled: false }))] }), base);
});

test('similarities take the fast path N = M, which is a positive multiple of (M⁻¹)ᵀ', () => {
  const similar = [
    mat4.fromRotation(new Float64Array(16), 0.7, [1, 2, 3]),
    mat4.scale(new Float64Array(16), mat4.fromZRotation(new Float64Array(16), 1), [-2, -2, -2]),
    mat4.scale(new Float64Array(16), mat4.fromTranslation(new Float64Array(16), [5, 6, 7]), [-1, 1, 1]),
  ];
  for (const m of similar) {
    const mv = Float32Array.from(m);
    assert.ok(isSimilarity(mv));
    const fast = similarityNormalMatrix(new Float64Array(9), mv);
    const robust = normalMatrix(new Float64Array(9), mv);
    fast.forEach((v, i) => assert.ok(Math.abs(v - robust[i]) < 1e-6, `${v} vs ${robust[i]}`));
  }
  for (const s of [[1, 2, 1], [1, 1, 0], [0, 0, 0], [1, 1, 1.0001]]) {
    assert.ok(!isSimilarity(Float32Array.from(mat4.fromScaling(new Float64Array(16), s))), `scale ${s}`);
  }
});

test('the scene builder recomputes MV and N only when the transform changes, the projection only on resize', () => {
  const builder = new SceneBuilder();
  const state = validate({}).state;
  builder.build(state, [64, 64]);
  builder.build(validate({ material: { shininess: 3 }, lights: [{ position: [0, 1, 0] }] }).state, [64, 64]);
  assert.deepEqual(builder.stats, { projections: 1, modelViews: 1, similarities: 1 });
  builder.build(validate({ transform: { rotate: [10, 0, 0] } }).state, [64, 64]);
  assert.deepEqual(builder.stats, { projections: 1, modelViews: 2, similarities: 2 });
  const stretched = builder.build(validate({ transform: { scale: [1, 2, 1] } }).state, [32, 64]);
  assert.deepEqual(builder.stats, { projections: 2, modelViews: 3, similarities: 2 }, 'a non-uniform scale takes the robust path');
  assert.deepEqual(stretched, buildScene(validate({ transform: { scale: [1, 2, 1] } }).state, [32, 64]));
});

test('the Phong model compiles PHONG_SPECULAR only with a specular term; the error view needs no lighting at all', () => {
  assert.ok(defines({ specularModel: 'phong' }).includes('PHONG_SPECULAR'));
  assert.ok(!defines({ specularModel: 'phong', terms: { specular: false } }).includes('PHONG_SPECULAR'));
  assert.ok(!defines({}).includes('PHONG_SPECULAR'));
  assert.deepEqual(defines({ view: { output: 'normal-error' }, shading: 'vertex', lights: [{}, {}] }), ['NORMAL_ERROR']);
});
