import { test } from 'node:test';
import assert from 'node:assert/strict';
import { mat3, quat, vec3 } from 'gl-matrix';
import { tangentArgument, tangentsOf } from '../../src/math/tangent-argument.js';
import { random } from '../support/random.js';

// Every expected value here comes from gl-matrix on the same M, n and t (mat3.invert, mat3.transpose,
// vec3.transformMat3, vec3.dot, vec3.cross, vec3.angle), never from the module under test.

const f64 = (n) => new Float64Array(n);
const degrees = (radians) => (radians * 180) / Math.PI;
/** diag(s): gl-matrix's mat3.fromScaling is a 2D homogeneous scale (its last entry stays 1). */
const diagonal = ([x, y, z]) => Float64Array.from([x, 0, 0, 0, y, 0, 0, 0, z]);

/** M = R1·S·R2 with random turns and the given scale. */
function randomM(rand, scale) {
  const turn = () => {
    const q = quat.setAxisAngle(f64(4), vec3.normalize(f64(3), [rand() - 0.5, rand() - 0.5, rand() - 0.5]), rand() * 2 * Math.PI);
    return mat3.fromQuat(f64(9), q);
  };
  const S = diagonal(scale);
  return mat3.multiply(f64(9), turn(), mat3.multiply(f64(9), S, turn()));
}

const randomUnit = (rand) => vec3.normalize(f64(3), [rand() - 0.5, rand() - 0.5, rand() - 0.5]);

/** Two tangents of n by gl-matrix: n × a fixed axis, and n × that. */
function glTangents(n) {
  const axis = Math.abs(n[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0];
  const t1 = vec3.normalize(f64(3), vec3.cross(f64(3), n, axis));
  return [t1, vec3.cross(f64(3), n, t1)];
}

/** The expected numbers, by gl-matrix: (M⁻¹)ᵀ·n is the transformed surface's normal. */
function expected(M, n, t) {
  const inverse = mat3.invert(f64(9), M);
  const N = inverse && mat3.transpose(f64(9), inverse);
  const Mn = vec3.transformMat3(f64(3), n, M);
  const Mt = t.map((v) => vec3.transformMat3(f64(3), v, M));
  const Nn = N && vec3.transformMat3(f64(3), n, N);
  return { N, Mn, Mt, Nn, det: mat3.determinant(M) };
}

const close = (actual, wanted, tolerance, what) =>
  assert.ok(Math.abs(actual - wanted) <= tolerance, `${what}: ${actual} vs ${wanted}`);
const sameDirection = (a, b, tolerance, what) => {
  const cos = vec3.dot(a, b) / (vec3.length(a) * vec3.length(b));
  assert.ok(cos >= 1 - tolerance, `${what}: [${Array.from(a)}] and [${Array.from(b)}] differ (cos ${cos})`);
};
const finite = (result) => {
  const walk = (v) => (Array.isArray(v) ? v.every(walk) : v === null || typeof v === 'string' || Number.isFinite(v));
  assert.ok(Object.values(result).every(walk), `non-finite number in ${JSON.stringify(result)}`);
};

for (const [name, scaleOf] of [
  ['a non-uniform scale', (rand) => [0.3 + 2 * rand(), 0.3 + 2 * rand(), 0.3 + 2 * rand()]],
  ['a mirrored non-uniform scale', (rand) => [-(0.3 + 2 * rand()), 0.3 + 2 * rand(), 0.3 + 2 * rand()]],
  ['a nearly singular scale', (rand) => [0.5 + rand(), 1 + rand(), 1e-7]],
]) {
  test(`under ${name}, N·n stays perpendicular to every M·t and M·n does not`, () => {
    const rand = random(name.length * 7919);
    for (let trial = 0; trial < 200; trial++) {
      const M = randomM(rand, scaleOf(rand));
      const n = randomUnit(rand);
      const t = glTangents(n);
      const got = tangentArgument(M, n, t);
      const want = expected(M, n, t);
      finite(got);
      assert.equal(got.kind, want.det < 0 ? 'mirrored' : 'rotation');
      close(got.det, want.det, 1e-12, 'det M');
      for (let i = 0; i < 2; i++) {
        for (let c = 0; c < 3; c++) close(got.Mt[i][c], want.Mt[i][c], 1e-12, `M·t${i + 1}[${c}]`);
        close(got.naiveDots[i], vec3.dot(want.Mt[i], want.Mn), 1e-12, `(M·t${i + 1})·(M·n)`);
        // Zero to rounding, relative to the lengths multiplied.
        const size = vec3.length(got.Mt[i]) * vec3.length(got.Nn);
        assert.ok(Math.abs(got.correctDots[i]) <= 1e-12 * size, `(M·t${i + 1})·(N·n) = ${got.correctDots[i]} is not 0`);
        close(got.correctDots[i] / size, vec3.dot(want.Mt[i], want.Nn) / (vec3.length(want.Mt[i]) * vec3.length(want.Nn)), 1e-9,
          `(M·t${i + 1})·(N·n), as a cosine`);
      }
      for (let c = 0; c < 3; c++) close(got.Mn[c], want.Mn[c], 1e-12, `M·n[${c}]`);
      // The page's N is a positive multiple of (M⁻¹)ᵀ, whatever the sign of det M.
      sameDirection(got.Nn, want.Nn, 1e-12, 'N·n against (M⁻¹)ᵀ·n');
      sameDirection(got.perpendicular, want.Nn, 1e-9, 'the perpendicular against (M⁻¹)ᵀ·n');
      close(got.angleToPerpendicular, degrees(vec3.angle(want.Mn, want.Nn)), 1e-6, 'angle between M·n and the perpendicular');
      close(got.angleToSurface, Math.abs(90 - degrees(vec3.angle(want.Mn, want.Nn))), 1e-6, 'angle between M·n and the surface');
      // N is a positive multiple of (M⁻¹)ᵀ, so NᵀM = k·I with k > 0.
      const k = got.k;
      assert.ok(k > 0, `k = ${k}`);
      for (let i = 0; i < 9; i++) close(got.NtM[i], i % 4 === 0 ? k : 0, 1e-12 * Math.max(1, k), `NᵀM[${i}]`);
    }
  });
}

test('a non-uniform scale tilts M·n off the surface, measurably', () => {
  const M = diagonal([1.5, 0.6, 1]);
  const n = vec3.normalize(f64(3), [1, 1, 0]);
  const got = tangentArgument(M, n);
  const Mn = vec3.transformMat3(f64(3), n, M);
  const Nn = vec3.transformMat3(f64(3), n, mat3.transpose(f64(9), mat3.invert(f64(9), M)));
  assert.ok(Math.abs(got.naiveDots[0]) > 0.5, `(M·t₁)·(M·n) = ${got.naiveDots[0]}`);
  close(got.angleToPerpendicular, degrees(vec3.angle(Mn, Nn)), 1e-9, 'M·n against the perpendicular');
  assert.ok(got.angleToPerpendicular > 20, `${got.angleToPerpendicular}°`);
});

test('a rotation and a uniform scale keep M·n a normal', () => {
  const rand = random(5);
  for (let trial = 0; trial < 50; trial++) {
    const s = 0.2 + 3 * rand();
    const got = tangentArgument(randomM(rand, [s, s, s]), randomUnit(rand));
    for (const d of got.naiveDots) assert.ok(Math.abs(d) < 1e-12 * s * s, `(M·t)·(M·n) = ${d}`);
    assert.ok(got.angleToPerpendicular < 1e-6);
  }
});

test('the tangents are unit, perpendicular to n, t₁ × t₂ = n, and M·n leans along t₁ only', () => {
  const rand = random(11);
  for (let trial = 0; trial < 200; trial++) {
    const M = randomM(rand, [0.3 + 2 * rand(), 0.3 + 2 * rand(), (rand() < 0.5 ? -1 : 1) * (0.3 + 2 * rand())]);
    const n = randomUnit(rand);
    const [t1, t2] = tangentsOf(M, vec3.scale(f64(3), n, 3)); // any length
    close(vec3.length(t1), 1, 1e-12, '|t₁|');
    close(vec3.length(t2), 1, 1e-12, '|t₂|');
    close(vec3.dot(t1, n), 0, 1e-12, 'n·t₁');
    close(vec3.dot(t2, n), 0, 1e-12, 'n·t₂');
    sameDirection(vec3.cross(f64(3), t1, t2), n, 1e-12, 't₁ × t₂');
    const Mn = vec3.transformMat3(f64(3), n, M);
    close(vec3.dot(vec3.transformMat3(f64(3), t2, M), Mn), 0, 1e-12 * vec3.squaredLength(Mn) * 10, '(M·t₂)·(M·n)');
  }
  assert.deepEqual(tangentsOf(mat3.create(), [0, 0, 0]), [[0, 0, 0], [0, 0, 0]]);
  assert.deepEqual(tangentsOf(mat3.create(), [NaN, 0, 1]), [[0, 0, 0], [0, 0, 0]]);
});

test('a singular M: no inverse, the cofactor form still gives the perpendicular, and no NaN', () => {
  const rand = random(23);
  for (let trial = 0; trial < 100; trial++) {
    const M = randomM(rand, [0.5 + rand(), 0.5 + rand(), 0]);
    assert.ok(Math.abs(mat3.determinant(M)) < 1e-12, 'det M is 0 to rounding: no inverse');
    const n = randomUnit(rand);
    const t = glTangents(n);
    const got = tangentArgument(M, n, t);
    finite(got);
    assert.equal(got.kind, 'singular');
    // The cofactor matrix, columns b×c, c×a, a×b of M's columns a, b, c.
    const [a, b, c] = [0, 1, 2].map((i) => M.subarray(3 * i, 3 * i + 3));
    const cof = Float64Array.from([...vec3.cross(f64(3), b, c), ...vec3.cross(f64(3), c, a), ...vec3.cross(f64(3), a, b)]);
    const cofN = vec3.transformMat3(f64(3), n, cof);
    // The page takes sign(det M) even of a det that is rounding: here ±1e-17, so N·n is ±cof(M)·n.
    const side = mat3.determinant(M) < 0 ? -1 : 1;
    sameDirection(got.Nn, vec3.scale(f64(3), cofN, side), 1e-9, 'N·n against sign(det M)·cof(M)·n');
    // cof(M)ᵀ·M = det M·I = 0: every (M·t)·(N·n) is 0.
    const product = mat3.multiply(f64(9), mat3.transpose(f64(9), cof), M);
    for (let i = 0; i < 9; i++) close(product[i], 0, 1e-12, 'cof(M)ᵀ·M');
    close(got.k, 0, 1e-12, 'NᵀM = k·I with k = 0');
    for (const d of got.correctDots) assert.ok(Math.abs(d) < 1e-12, `(M·t)·(N·n) = ${d}`);
    if (got.perpendicular) sameDirection(got.perpendicular, vec3.scale(f64(3), cofN, side), 1e-9, 'the perpendicular against ±cof(M)·n');
  }
});

test('a rank-one M has no surface: the words say so and no number is NaN', () => {
  const M = diagonal([2, 0, 0]);
  const got = tangentArgument(M, [0, 0, 1]);
  finite(got);
  assert.equal(got.kind, 'degenerate');
  assert.equal(got.perpendicular, null);
  assert.equal(got.angleToSurface, null);
  const junk = tangentArgument([NaN, 0, 0, 0, 1, 0, 0, 0, 1], [0, 0, 1]);
  assert.equal(junk.kind, 'degenerate');
});
