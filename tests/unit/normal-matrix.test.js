import { test } from 'node:test';
import assert from 'node:assert/strict';
import { mat3, mat4, vec3 } from 'gl-matrix';
import { normalMatrix, orientation } from '../../src/math/normal-matrix.js';
import { random } from '../support/random.js';

const f64 = (n) => new Float64Array(n);

/** (M⁻¹)ᵀ of the upper-left 3×3 of mv, by gl-matrix's inverse and transpose. */
function inverseTranspose(mv) {
  const m = mat3.fromMat4(f64(9), mv);
  const inv = mat3.invert(f64(9), m);
  return inv && mat3.transpose(f64(9), inv);
}

/** Asserts a = k·b for one k > 0 (entrywise, relative to the largest entry). */
function assertPositiveMultiple(a, b, tolerance = 1e-12) {
  let k = 0;
  let best = 0;
  for (let i = 0; i < 9; i++) if (Math.abs(b[i]) > best) { best = Math.abs(b[i]); k = a[i] / b[i]; }
  assert.ok(k > 0, `factor ${k} is not positive`);
  const scale = Math.max(...Array.from(a, Math.abs));
  for (let i = 0; i < 9; i++) {
    assert.ok(Math.abs(a[i] - k * b[i]) <= tolerance * scale, `entry ${i}: ${a[i]} vs ${k * b[i]}`);
  }
}

function randomModelView(rand, { mirror = false } = {}) {
  const mv = mat4.fromTranslation(f64(16), [rand() * 10 - 5, rand() * 10 - 5, rand() * 10 - 5]);
  const axis = vec3.normalize([], [rand() - 0.5, rand() - 0.5, rand() - 0.5]);
  mat4.rotate(mv, mv, rand() * 7, axis);
  const s = [0.1 + rand() * 3, 0.1 + rand() * 3, 0.1 + rand() * 3];
  if (mirror) s[Math.floor(rand() * 3)] *= -1;
  mat4.scale(mv, mv, s);
  const axis2 = vec3.normalize([], [rand() - 0.5, rand() - 0.5, rand() - 0.5]);
  return mat4.rotate(mv, mv, rand() * 7, axis2);
}

test('the normal matrix equals (M⁻¹)ᵀ up to a positive factor for random invertible M', () => {
  const rand = random(1);
  for (let i = 0; i < 500; i++) {
    const mv = randomModelView(rand);
    assertPositiveMultiple(normalMatrix(f64(9), mv), inverseTranspose(mv), 1e-10);
  }
});

test('for a mirrored M (det < 0) it is still a positive multiple of (M⁻¹)ᵀ, not of cof(M)', () => {
  const rand = random(2);
  for (let i = 0; i < 500; i++) {
    const mv = randomModelView(rand, { mirror: true });
    assert.equal(orientation(mv), -1);
    assertPositiveMultiple(normalMatrix(f64(9), mv), inverseTranspose(mv), 1e-10);
  }
});

test('translation leaves the normal matrix alone; rotation and scale do not', () => {
  const identity = normalMatrix(f64(9), mat4.create());
  const moved = normalMatrix(f64(9), mat4.fromTranslation(f64(16), [3, -7, 1e6]));
  assert.deepEqual(Array.from(moved), Array.from(identity));
  const rotated = normalMatrix(f64(9), mat4.fromZRotation(f64(16), 0.5));
  assert.notDeepEqual(Array.from(rotated), Array.from(identity));
});

test('the normal matrix undoes a non-uniform scale: N·n stays perpendicular to the surface', () => {
  // A plane with normal n, scaled by S: its tangents t go to S·t, and N·n must stay perpendicular to them.
  const mv = mat4.fromScaling(f64(16), [3, 0.5, 1]);
  mat4.rotate(mv, mv, 0.8, [1, 1, 0]);
  const n = vec3.normalize([], [1, 2, 3]);
  const tangents = [vec3.cross([], n, [0, 0, 1]), vec3.cross([], n, [1, 0, 0])];
  const N = normalMatrix(f64(9), mv);
  const M = mat3.fromMat4(f64(9), mv);
  const nEye = vec3.transformMat3([], n, N);
  const naive = vec3.transformMat3([], n, M);
  for (const t of tangents) {
    const tEye = vec3.transformMat3([], t, M);
    assert.ok(Math.abs(vec3.dot(nEye, tEye)) < 1e-12, 'N·n is perpendicular to the transformed tangent');
    assert.ok(Math.abs(vec3.dot(naive, tEye)) > 0.1, 'M·n is not (the naive choice is wrong)');
  }
});

test('a scale of 0 gives the limit of the normal matrix, not null, NaN or zero', () => {
  const rotate = (mv) => mat4.rotate(mv, mv, 0.9, vec3.normalize([], [1, 2, -1]));
  const flat = rotate(mat4.create());
  mat4.scale(flat, flat, [1.5, 0.7, 0]);
  const N0 = normalMatrix(f64(9), flat);
  assert.ok(N0.every(Number.isFinite));
  assert.ok(N0.some((v) => v !== 0));
  assert.equal(mat3.invert(f64(9), mat3.fromMat4(f64(9), flat)), null, 'M is singular: there is no (M⁻¹)ᵀ');

  const rand = random(3);
  for (const eps of [1e-2, 1e-4, 1e-6]) {
    const mv = rotate(mat4.create());
    mat4.scale(mv, mv, [1.5, 0.7, eps]);
    const N = inverseTranspose(mv);
    for (let i = 0; i < 50; i++) {
      const n = vec3.normalize([], [rand() - 0.5, rand() - 0.5, rand() - 0.5]);
      const limit = vec3.normalize([], vec3.transformMat3([], n, N0));
      const near = vec3.normalize([], vec3.transformMat3([], n, N));
      // The exact normal of the nearly flat object tends to the flat object's normal as eps -> 0:
      // N(eps)·n ∝ R·(n_x/1.5, n_y/0.7, n_z/eps), so the angle to R·(0, 0, n_z) is below 1.43·eps/|n_z|.
      const angle = Math.acos(Math.min(1, vec3.dot(limit, near)));
      assert.ok(angle < 1.5 * eps / Math.abs(n[2]), `eps ${eps}: angle ${angle}, n_z ${n[2]}`);
    }
  }
});

test('with scale z = 0 every normal of the front half maps to the flat side\'s normal', () => {
  const N = normalMatrix(f64(9), mat4.fromScaling(f64(16), [1, 1, 0]));
  const n = vec3.transformMat3([], vec3.normalize([], [0.3, -0.5, 0.2]), N);
  assert.ok(n[2] > 0);
  assert.ok(Math.abs(n[0]) < 1e-15 && Math.abs(n[1]) < 1e-15);
});

test('rank ≤ 1 and non-finite matrices give the identity, never NaN or zero', () => {
  for (const mv of [
    mat4.fromScaling(f64(16), [1, 0, 0]),
    mat4.fromScaling(f64(16), [0, 0, 0]),
    mat4.fromScaling(f64(16), [NaN, 1, 1]),
    mat4.fromScaling(f64(16), [Infinity, 1, 1]),
  ]) {
    assert.deepEqual(Array.from(normalMatrix(f64(9), mv)), [1, 0, 0, 0, 1, 0, 0, 0, 1]);
  }
});

test('tiny and huge uniform scales stay finite and well scaled in float32', () => {
  for (const s of [1e-30, 1e-12, 1, 1e12, 1e30]) {
    const mv = mat4.fromScaling(f64(16), [s, s, s]);
    mat4.rotate(mv, mv, 0.3, [0, 1, 0]);
    const N = Float32Array.from(normalMatrix(f64(9), mv));
    assert.ok(N.every(Number.isFinite), `scale ${s}`);
    assert.equal(Math.max(...Array.from(N, Math.abs)), 1, `scale ${s}: largest entry is 1`);
    assertPositiveMultiple(N, mat3.fromMat4(f64(9), mat4.fromYRotation(f64(16), 0.3)), 1e-6);
  }
});

test('orientation is -1 exactly when M mirrors space', () => {
  assert.equal(orientation(mat4.create()), 1);
  assert.equal(orientation(mat4.fromScaling(f64(16), [-1, 1, 1])), -1);
  assert.equal(orientation(mat4.fromScaling(f64(16), [-1, -1, 1])), 1);
  assert.equal(orientation(mat4.fromScaling(f64(16), [1, 1, 0])), 1);
});
