// The derivation's stages: M = R1·S·R2 one factor at a time, and N = R1·S⁻¹·R2 at the same stages. The
// expected matrices are multiplied here from gl-matrix's elementary rotations, not by the code under test.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { mat3, mat4 } from 'gl-matrix';
import { buildScene } from '../../src/scene/scene.js';
import { presetState } from '../../src/scene/presets.js';
import { validate } from '../../src/scene/state.js';
import { FULL, STAGE_COUNT, clampStage, describeStage, stageMatrices, stagedState } from '../../src/scene/stages.js';
import { random } from '../support/random.js';

const DEG = Math.PI / 180;
// float64 throughout: gl-matrix's create() makes float32 arrays.
const m3 = () => mat3.identity(new Float64Array(9));
const I3 = m3();

/** Rx·Ry·Rz for degrees, from gl-matrix's elementary rotations. */
function rotationXYZ([x, y, z]) {
  const r = (from, deg) => mat3.fromMat4(m3(), from(new Float64Array(16), deg * DEG));
  return mat3.multiply(m3(), mat3.multiply(m3(), r(mat4.fromXRotation, x), r(mat4.fromYRotation, y)), r(mat4.fromZRotation, z));
}
const diag = (d) => new Float64Array([d[0], 0, 0, 0, d[1], 0, 0, 0, d[2]]);
const product = (...ms) => ms.reduce((a, b) => mat3.multiply(m3(), a, b), I3);

/** The stage's M and N, multiplied here: stage 1 R2, stage 2 S·R2, stage 3 R·S·R2 (and S⁻¹ for N). */
function expected({ rotate, scale, preRotate }, k) {
  const R = k >= 3 ? rotationXYZ(rotate) : I3;
  const S = k >= 2 ? scale : [1, 1, 1];
  const R2 = k >= 1 ? rotationXYZ(preRotate) : I3;
  return { M: product(R, diag(S), R2), N: product(R, diag(S.map((s) => 1 / s)), R2) };
}

function assertNear(actual, wanted, eps, message) {
  const worst = Math.max(...Array.from(wanted, (w, i) => Math.abs(actual[i] - w)));
  assert.ok(worst <= eps, `${message}: off by ${worst}\n  ${Array.from(actual)}\n  ${Array.from(wanted)}`);
}
/** A 3×3 scaled to unit Frobenius norm: N is defined up to a positive factor. */
const unit = (m) => { const n = Math.hypot(...m); return Array.from(m, (x) => x / n); };

/** Random transforms: plain, mirrored (an odd number of negative scales) and nearly singular. */
function transforms(seed, count) {
  const next = random(seed);
  const angle = () => Math.round((next() * 720 - 360) * 10) / 10;
  const size = () => 0.2 + next() * 3.8;
  return Array.from({ length: count }, (_, i) => {
    const scale = [size(), size(), size()];
    if (i % 3 === 1) scale[i % 2] = -scale[i % 2];
    if (i % 3 === 2) scale[2] = 1e-4 * (next() < 0.5 ? 1 : -1);
    const translate = [next() - 0.5, next() - 0.5, next() - 0.5];
    return { translate, rotate: [angle(), angle(), angle()], scale, preRotate: [angle(), angle(), angle()] };
  });
}

test('stage k of M = R1·S·R2 is the product of the factors applied so far, multiplied independently', () => {
  for (const transform of transforms(11, 60)) {
    for (let k = 0; k < STAGE_COUNT; k++) {
      const { M, N } = stageMatrices(transform, k);
      const want = expected(transform, k);
      assertNear(M, want.M, 1e-12, `M at stage ${k} of ${JSON.stringify(transform)}`);
      // S⁻¹ of a scale of 1e-4 has entries of 1e4: the tolerance is relative to them.
      assertNear(N, want.N, 1e-12 * Math.max(...want.N.map(Math.abs)), `N at stage ${k}`);
    }
  }
});

test('each stage\'s state is what the scene draws: its MV\'s 3×3 is V·M_k and its N is V·N_k up to a positive factor', () => {
  for (const [i, transform] of transforms(5, 30).entries()) {
    const camera = { yaw: (i * 37) % 90 - 45, pitch: (i * 23) % 60 - 30, distance: 4 };
    const { state, messages } = validate({ transform, camera, mesh: { kind: 'cube' } });
    assert.deepEqual(messages, []);
    const V = mat3.fromMat4(m3(), buildScene(validate({ camera }).state, [64, 64]).viewMatrix);
    for (let k = 0; k < STAGE_COUNT; k++) {
      const [object] = buildScene(stagedState(state, k), [64, 64]).objects;
      const want = expected(transform, k);
      // The scene's matrices are float32 (what the GPU gets).
      assertNear(mat3.fromMat4(m3(), object.modelView), product(V, want.M), 4e-6 * Math.max(1, ...want.M.map(Math.abs)), `MV at stage ${k}`);
      assertNear(unit(object.correctNormalMatrix), unit(product(V, want.N)), 1e-5, `N at stage ${k} of ${JSON.stringify(transform)}`);
      assert.deepEqual(object.modelView.slice(12, 15), buildScene(state, [64, 64]).objects[0].modelView.slice(12, 15), 'the translation stays');
    }
  }
});

test('the last stage is the state itself, and an earlier one changes nothing but the factors still to come', () => {
  const state = presetState('derivation-stages');
  assert.equal(stagedState(state, FULL), state);
  for (let k = 0; k < FULL; k++) {
    const staged = stagedState(state, k);
    const { messages, state: checked } = validate(staged);
    assert.deepEqual(messages, [], `stage ${k} is a valid state`);
    assert.deepEqual(checked, staged);
    assert.deepEqual({ ...staged, transform: null }, { ...state, transform: null }, `stage ${k}: camera, lights, views as they are`);
    assert.deepEqual(staged.transform, {
      translate: state.transform.translate,
      rotate: [0, 0, 0],
      scale: k >= 2 ? state.transform.scale : [1, 1, 1],
      preRotate: k >= 1 ? state.transform.preRotate : [0, 0, 0],
    });
  }
  assert.deepEqual(presetState('derivation-stages'), state, 'the state itself is not touched');
});

test('a stage out of range or not a number is clamped to one of the four, never NaN', () => {
  assert.deepEqual([-1, 0, 1.4, 2, 3, 9, NaN, Infinity].map(clampStage), [0, 0, 1, 2, 3, 3, 0, 0]);
  const state = presetState('derivation-stages');
  assert.deepEqual(stagedState(state, NaN).transform.scale, [1, 1, 1]);
});

test('a stage\'s words carry the step\'s own factors, S⁻¹ where it exists and the cofactor form where it does not', () => {
  const state = presetState('derivation-stages');
  const words = [0, 1, 2, 3].map((k) => describeStage(state, k));
  assert.deepEqual(words.map((w) => w.label), ['Object', 'R2', 'S·R2', 'R1·S·R2']);
  words.forEach((w, k) => assert.match(w.text, new RegExp(`^Stage ${k + 1} of 4: `)));
  assert.deepEqual(words.map((w) => w.head), ['Stage 1 of 4: M = I, N = I.', 'Stage 2 of 4: M = R2, N = R2.',
    'Stage 3 of 4: M = S·R2, N = S⁻¹·R2.', 'Stage 4 of 4: M = R1·S·R2, N = R1·S⁻¹·R2.'], 'each stage\'s M and N, in the lecture\'s order');
  assert.equal(words[1].factor, 'R2 = Rz(40°)');
  assert.equal(words[2].factor, 'S = diag(1, 0.45, 0.7)');
  // 1/0.45 = 2.222…, 1/0.7 = 1.428…
  assert.match(words[2].text, /S⁻¹ = diag\(1, 2\.22, 1\.43\)/);
  assert.equal(words[3].factor, 'R1 = Rx(20°)·Ry(−30°)·Rz(−20°)');
  assert.doesNotMatch(words.map((w) => w.text).join(' '), /NaN|undefined|Infinity/);

  const flat = validate({ transform: { scale: [1, 1, 0] } }).state;
  assert.match(describeStage(flat, 2).text, /S⁻¹ does not exist.*cofactor form cof\(S\) = diag\(0, 0, 1\)/);
  assert.equal(describeStage(flat, 3).head, 'Stage 4 of 4: M = R1·S·R2, N = R1·cof(S)·R2.');
  assert.doesNotMatch(describeStage(flat, 2).text, /diag\(1, 1, Infinity\)/);
  assert.match(describeStage(flat, 3).text, /cofactor/);
  assert.match(describeStage(validate({ transform: { scale: [-1, 1, 1] } }).state, 2).text, /mirrors/);
  assert.match(describeStage(validate({ camera: { yaw: 30 } }).state, 3).text, /camera's turn V/);
  assert.equal(describeStage(validate({}).state, 1).factor, 'R2 = I', 'no turn at all is the identity');
});
