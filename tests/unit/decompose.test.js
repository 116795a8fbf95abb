import { test } from 'node:test';
import assert from 'node:assert/strict';
import { mat3, mat4, vec3 } from 'gl-matrix';
import { alignedSvd, svd3, describeTransform } from '../../src/math/decompose.js';
import { normalMatrix } from '../../src/math/normal-matrix.js';
import { random } from '../support/random.js';

const f64 = (n) => new Float64Array(n);
const maxAbs = (a) => Math.max(...Array.from(a, Math.abs));
const diag = (d) => new Float64Array([d[0], 0, 0, 0, d[1], 0, 0, 0, d[2]]);
const product = (...ms) => ms.reduce((a, b) => mat3.multiply(f64(9), a, b));

function randomRotation(rand) {
  const axis = vec3.normalize([], [rand() - 0.5, rand() - 0.5, rand() - 0.5]);
  return mat3.fromMat4(f64(9), mat4.fromRotation(f64(16), rand() * 7, axis));
}

/** A mat4 whose upper-left 3×3 is m, with a translation that must not matter. */
function modelView(m) {
  const mv = mat4.fromTranslation(f64(16), [3, -1, 2]);
  for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) mv[4 * c + r] = m[3 * c + r];
  return mv;
}

function assertClose(a, b, tolerance, message = '') {
  for (let i = 0; i < a.length; i++) {
    assert.ok(Math.abs(a[i] - b[i]) <= tolerance, `${message} entry ${i}: ${a[i]} vs ${b[i]}`);
  }
}

/** R orthonormal (RᵀR = I) with det +1. */
function assertRotation(R, message = '') {
  assert.ok(R.every(Number.isFinite), `${message} finite`);
  const RtR = mat3.multiply(f64(9), mat3.transpose(f64(9), R), R);
  assertClose(RtR, mat3.identity(f64(9)), 1e-13, `${message} RᵀR = I`);
  assert.ok(Math.abs(mat3.determinant(R) - 1) < 1e-13, `${message} det ${mat3.determinant(R)}`);
}

/** Everything svd3 promises for m: proper rotations, sorted S, the sign rule, and M = R1·S·R2. */
function assertSvd(m, message = '') {
  const { R1, S, R2 } = svd3(m);
  assertRotation(R1, `${message} R1`);
  assertRotation(R2, `${message} R2`);
  assert.ok(S.every(Number.isFinite), `${message} S = ${S}`);
  assert.ok(S[0] >= Math.abs(S[1]) && S[1] >= Math.abs(S[2]) && S[1] >= 0, `${message} sorted ${S}`);
  assertClose(product(R1, diag(S), R2), m, 1e-12 * maxAbs(m), `${message} reconstruction`);
  return S;
}

/** M = Ra·diag(s)·Rb with known singular values |s|, log-uniform in [10^-decades, 10^decades]. */
function randomKnown(rand, { mirror = false, decades = 2 } = {}) {
  const s = [0, 1, 2].map(() => 10 ** (decades * (2 * rand() - 1)));
  if (mirror) s[Math.floor(rand() * 3)] *= -1;
  return { m: product(randomRotation(rand), diag(s), randomRotation(rand)), s };
}

for (const mirror of [false, true]) {
  test(`500 random${mirror ? ' mirrored' : ''} M = Ra·S·Rb: rotations, known sorted S, sign, M = R1·S·R2`, () => {
    const rand = random(mirror ? 2 : 1);
    for (let i = 0; i < 500; i++) {
      const { m, s } = randomKnown(rand, { mirror });
      assert.equal(mat3.determinant(m) < 0, mirror);
      const S = assertSvd(m, `#${i}`);
      const expected = s.map(Math.abs).sort((x, y) => y - x);
      assertClose(S.map(Math.abs), expected, 1e-12 * expected[0], `#${i} |S|`);
      assert.ok(S[1] > 0 && (mirror ? S[2] < 0 : S[2] > 0), `#${i}: S = ${S}`);
    }
  });
}

test('random entries in [-1, 1]: the sign of s3 is the sign of det M', () => {
  const rand = random(3);
  for (let i = 0; i < 500; i++) {
    const m = Float64Array.from({ length: 9 }, () => rand() * 2 - 1);
    const S = assertSvd(m, `#${i}`);
    assert.equal(Math.sign(S[2]), Math.sign(mat3.determinant(m)), `#${i}: S = ${S}`);
  }
});

test('rank 2, 1 and 0: R1 is completed to a rotation and the missing values are 0', () => {
  const rand = random(4);
  const a = [0.3, -1.2, 0.5], b = [2, 0.1, -0.7], c = [-0.4, 0.9, 1.1];
  const outer = (x, y) => Float64Array.from({ length: 9 }, (_, i) => x[i % 3] * y[Math.floor(i / 3)]);
  const cases = [
    [diag([2, 0, 1]), 2], [diag([0, -3, 0]), 1], [diag([0, 0, 0]), 0],
    [product(randomRotation(rand), diag([1.5, 0.7, 0]), randomRotation(rand)), 2],
    [product(randomRotation(rand), diag([4, 0, 0]), randomRotation(rand)), 1],
    [outer(a, b).map((x, i) => x + outer(c, a)[i]), 2], [outer(a, b), 1], [outer(c, [0, 0, 0]), 0],
  ];
  for (const [m, rank] of cases) {
    const S = assertSvd(m, `rank ${rank}, ${m}`);
    for (let i = rank; i < 3; i++) assert.ok(Math.abs(S[i]) <= 1e-15 * maxAbs(m), `rank ${rank}: S = ${S}`);
    for (let i = 0; i < rank; i++) assert.ok(S[i] > 0.1 * maxAbs(m), `rank ${rank}: S = ${S}`);
  }
});

test('repeated singular values: identity, uniform scales, -I and a rotated diag(2, 2, 1)', () => {
  const R = randomRotation(random(5));
  const cases = [
    [mat3.identity(f64(9)), [1, 1, 1]], [diag([3, 3, 3]), [3, 3, 3]], [diag([-1, -1, -1]), [1, 1, -1]],
    [mat3.multiplyScalar(f64(9), R, 2.5), [2.5, 2.5, 2.5]], [product(R, diag([2, 1, 2]), R), [2, 2, 1]],
    [product(R, diag([-2, 2, 1]), mat3.transpose(f64(9), R)), [2, 2, -1]],
  ];
  for (const [m, expected] of cases) assertClose(assertSvd(m, `${m}`), expected, 1e-14, `${m}`);
});

test('an exact diagonal matrix: diag(1, 2, 4) has S = [4, 2, 1] and condition 4', () => {
  assert.deepEqual(svd3(diag([1, 2, 4])).S, [4, 2, 1]);
  assert.deepEqual(svd3(diag([1, -2, 4])).S, [4, 2, -1]);
  const panel = describeTransform(mat4.fromScaling(f64(16), [1, 2, 4]));
  assert.equal(panel.condition, 4);
  assert.equal(panel.det, 8);
  assertClose(panel.normalMatrix, diag([1, 0.5, 0.25]), 0);
});

test('tiny and huge scales (1e-200 to 1e200), uniform and mixed, stay accurate and finite', () => {
  const rand = random(6);
  for (const k of [1e-200, 1e-30, 1e-12, 1, 1e12, 1e30, 1e200]) {
    for (let i = 0; i < 20; i++) {
      const { m, s } = randomKnown(rand, { mirror: i % 2 === 1 });
      const S = assertSvd(m.map((x) => x * k), `scale ${k}`);
      const expected = s.map((x) => Math.abs(x) * k).sort((x, y) => y - x);
      assertClose(S.map(Math.abs), expected, 1e-12 * expected[0], `scale ${k}`);
    }
  }
  const R = randomRotation(rand);
  for (const d of [[1e30, 1, 1e-30], [1e-30, 1e30, -1], [1e200, 1e-100, 1]]) {
    const S = assertSvd(product(R, diag(d), mat3.transpose(f64(9), R)), `diag ${d}`);
    assert.ok(Math.abs(S[0] - maxAbs(d)) <= 1e-13 * maxAbs(d), `diag ${d}: S = ${S}`);
  }
});

test('normalFromFactors = R1·S⁻¹·R2 (of the SVD) equals gl-matrix\'s (M⁻¹)ᵀ for well-conditioned M', () => {
  const rand = random(7);
  for (let i = 0; i < 500; i++) {
    const { m } = randomKnown(rand, { mirror: i % 2 === 1, decades: 1 }); // condition ≤ 100
    const panel = describeTransform(modelView(m));
    const expected = mat3.transpose(f64(9), mat3.invert(f64(9), m));
    assert.equal(panel.singular, false);
    assertClose(panel.normalFromFactors, expected, 1e-12 * maxAbs(expected), `#${i} normalFromFactors`);
    assertClose(panel.normalMatrix, expected, 1e-12 * maxAbs(expected), `#${i} normalMatrix`);
    assertClose(panel.inverse, mat3.invert(f64(9), m), 1e-12 * maxAbs(expected), `#${i} inverse`);
  }
});

test('a rotation is its own normal matrix: N = M, det 1, condition 1, a similarity', () => {
  const R = randomRotation(random(8));
  const panel = describeTransform(modelView(R));
  assertClose(panel.M, R, 0);
  assertClose(panel.normalMatrix, R, 1e-15);
  assertClose(panel.normalFromFactors, R, 1e-15);
  assertClose(panel.svd.S, [1, 1, 1], 1e-15);
  assert.ok(Math.abs(panel.det - 1) < 1e-15 && Math.abs(panel.condition - 1) < 1e-14);
  assert.deepEqual([panel.similarity, panel.mirrored, panel.singular], [true, false, false]);
});

test('describeTransform flags similarity, mirror and singular', () => {
  const R = randomRotation(random(9));
  const flags = (m) => {
    const p = describeTransform(modelView(m));
    return [p.similarity, p.mirrored, p.singular];
  };
  assert.deepEqual(flags(mat3.multiplyScalar(f64(9), R, 0.01)), [true, false, false]);
  assert.deepEqual(flags(product(R, diag([-2, 2, 2]))), [true, true, false]);
  assert.deepEqual(flags(product(R, diag([1, 2, 3]))), [false, false, false]);
  assert.deepEqual(flags(product(R, diag([1, -2, 3]))), [false, true, false]);
  assert.deepEqual(flags(product(R, diag([1, 1, 1e-11]))), [false, false, false]);
  assert.deepEqual(flags(product(R, diag([1, 1, 1e-13]))), [false, false, true]);
  assert.deepEqual(flags(diag([1, 1, 0])), [false, false, true]);
  assert.deepEqual(flags(diag([0, 0, 0])), [false, false, true]);

  assert.equal(describeTransform(modelView(diag([1, 1, 1e-11]))).condition, 1e11);
  const flat = describeTransform(modelView(product(R, diag([1.5, 0.7, 0]))));
  const { inverse, normalMatrix: N, normalFromFactors, condition } = flat;
  assert.deepEqual([inverse, N, normalFromFactors, condition], [null, null, null, Infinity]);
  // What normalMatrix() gives up on as rank ≤ 1 (the identity) is singular here too.
  for (const d of [[1, 0, 0], [1, 1e-15, 0], [1, 1e-15, 1e-15]]) {
    const mv = modelView(product(R, diag(d)));
    assertClose(normalMatrix(f64(9), mv), mat3.identity(f64(9)), 0, `${d}`);
    assert.equal(describeTransform(mv).singular, true, `${d}`);
  }
});

test('non-finite input gives null without throwing; so does a singular value beyond 1.8e308', () => {
  for (const bad of [NaN, Infinity, -Infinity]) {
    const m = diag([1, 2, 3]);
    m[4] = bad;
    assert.equal(svd3(m), null);
    assert.equal(describeTransform(modelView(m)), null);
  }
  assert.equal(svd3(f64(9).fill(1e308)), null);
  assert.ok(describeTransform(mat4.fromTranslation(f64(16), [NaN, 0, 0])), 'translation is not part of M');
});

/** A rotation by less than maxRadians about a random axis: close to the identity. */
function smallRotation(rand, maxRadians) {
  const axis = vec3.normalize([], [rand() - 0.5, rand() - 0.5, rand() - 0.5]);
  return mat3.fromMat4(f64(9), mat4.fromRotation(f64(16), maxRadians * rand(), axis));
}

test('the SVD for a product the page did not build: ordered and signed to follow the object\'s own axes', () => {
  const rand = random(10);
  for (let i = 0; i < 200; i++) {
    // Unsorted, distinct singular values; a mirror puts the minus on the smallest, as svd3 does.
    const s = [[0.5, 2, 1], [3, 0.25, 1.5], [1, 1.8, 0.6]][i % 3].slice();
    if (i % 2) s[s.indexOf(Math.min(...s))] *= -1;
    const Ra = randomRotation(rand), Rb = smallRotation(rand, 0.6);
    const m = product(Ra, diag(s), Rb);
    const { R1, S, R2 } = alignedSvd(m, svd3(m));
    assertClose(S, s, 1e-12, `#${i} S in the object's axis order, signed`);
    assertClose(R2, Rb, 1e-12, `#${i} R2`);
    assertClose(R1, Ra, 1e-12, `#${i} R1`);
  }
});

test('a turn times a scale along the object\'s axes (the arm scene\'s stack) gives R2 = I and S in axis order', () => {
  const rand = random(11);
  for (const d of [[0.25, 0.8, 0.25], [0.9, 0.2, 0.9], [1, 1, 1], [0.25, 0.8, -0.25], [-2, 0.5, 0.5]]) {
    const R = randomRotation(rand);
    const m = product(R, diag(d));
    const { R1, S, R2 } = alignedSvd(m, svd3(m));
    // A mirror's minus lands on the smallest length, the last of equal ones.
    const expected = d.map(Math.abs);
    if (d.some((x) => x < 0)) expected[expected.lastIndexOf(Math.min(...expected))] *= -1;
    assertClose(S, expected, 1e-12, `${d}: S`);
    assertClose(R2, mat3.identity(f64(9)), 0, `${d}: R2`);
    assertRotation(Float64Array.from(R1), `${d}: R1`);
    assertClose(product(Float64Array.from(R1), diag(S)), m, 1e-12, `${d}: R1·S = M`);
  }
});

test('describeTransform takes the sliders\' factors as given, and derives N = R1·S⁻¹·R2 and cof(S) from them', () => {
  const rand = random(12);
  const R1 = randomRotation(rand), R2 = randomRotation(rand);
  const panel = describeTransform(modelView(product(R1, diag([2, -0.5, 1]), R2)), { R1, S: [2, -0.5, 1], R2 });
  assert.equal(panel.factors.source, 'sliders');
  assert.deepEqual(panel.factors.S, [2, -0.5, 1], 'the negative scale stays where it was set');
  assertClose(panel.normalFromFactors, panel.normalMatrix, 1e-12, 'R1·S⁻¹·R2 = (M⁻¹)ᵀ');
  assert.deepEqual(panel.cofactorS, [-0.5, 2, -1]);
  const flat = describeTransform(modelView(product(R1, diag([1, 1, 0]), R2)), { R1, S: [1, 1, 0], R2 });
  assert.deepEqual([flat.singular, flat.normalFromFactors, flat.cofactorS], [true, null, [0, 0, 1]]);
  // cof(M) = R1·cof(S)·R2: the page's N is a multiple of it (sign(det M) of a rounded 0 may be either).
  const N = normalMatrix(f64(9), modelView(product(R1, diag([1, 1, 0]), R2)));
  const cof = product(R1, diag(flat.cofactorS), R2);
  const k = (maxAbs(N) / maxAbs(cof)) * Math.sign(N[8] * cof[8]);
  assertClose(N, cof.map((x) => x * k), 1e-12, 'N ∝ R1·cof(S)·R2');
  assert.equal(describeTransform(modelView(R1)).factors.source, 'svd');
});
