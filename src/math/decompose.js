// M = R1·S·R2 of the model-view 3×3 (the sliders' factors, or the singular value decomposition), and the
// matrices panel built on it.
//
// For a rotation R (det 1), (R⁻¹)ᵀ = (Rᵀ)ᵀ = R: rotations pass normals unchanged, N = R. For
// M = R1·S·R2 with R1, R2 rotations and S diagonal, (M⁻¹)ᵀ = (R2ᵀ·S⁻¹·R1ᵀ)ᵀ = R1·S⁻¹·R2: the normal
// matrix rotates like M but divides by the scale where M multiplies. A uniform scale s gives S⁻¹ = I/s,
// a multiple of M again, which is why similarities need no special normal matrix.
import { mat3, vec3 } from 'gl-matrix';

/** @typedef {import('gl-matrix').mat3} Mat3 */
import { isSimilarity, orientation } from './normal-matrix.js';

/** Jacobi stops rotating a pair of columns once their cosine is below this. */
const ORTHOGONAL = 1e-15;
/** Jacobi converges quadratically; a 3×3 needs 4-6 sweeps, this only bounds pathological input. */
const MAX_SWEEPS = 30;
/** A column of M·V shorter than this (relative to max|M|) is zero or underflow: no direction of its own. */
const NO_DIRECTION = 1e-150;
/** σ_min ≤ this·σ_max counts as singular: M⁻¹ would amplify rounding by more than 1e12. */
const SINGULAR_TOLERANCE = 1e-12;

const PAIRS = [[0, 1], [0, 2], [1, 2]];
const { dot } = vec3;
/**
 * a × b as a new array (gl-matrix's vec3.cross writes into an out argument).
 * @param {import('gl-matrix').ReadonlyVec3} a
 * @param {import('gl-matrix').ReadonlyVec3} b
 * @returns {number[]}
 */
const cross = (a, b) => /** @type {number[]} */ (vec3.cross([0, 0, 0], a, b));
/**
 * Math.hypot scales internally, so lengths of 1e-200 or 1e200 neither underflow nor overflow.
 * @param {ArrayLike<number>} a
 * @returns {number}
 */
const norm = (a) => Math.hypot(a[0], a[1], a[2]);

/**
 * One sweep of one-sided Jacobi: a plane rotation for each pair of columns of b that are not yet
 * orthogonal, applied to the same columns of v.
 * @param {number[][]} b columns of M·V
 * @param {number[][]} v columns of V
 * @returns {boolean} whether anything was rotated
 */
function jacobiSweep(b, v) {
  let rotated = false;
  for (const [p, q] of PAIRS) {
    const np = norm(b[p]), nq = norm(b[q]), g = dot(b[p], b[q]);
    if (!(Math.abs(g) > ORTHOGONAL * np * nq)) continue;
    // tan of the angle that makes the new columns orthogonal, the smaller root of t² + 2ζt - 1 = 0.
    const zeta = ((nq - np) * (nq + np)) / (2 * g);
    const t = (zeta >= 0 ? 1 : -1) / (Math.abs(zeta) + Math.hypot(1, zeta));
    const c = 1 / Math.hypot(1, t), s = c * t;
    for (const x of [b, v]) {
      for (let i = 0; i < 3; i++) {
        const xp = x[p][i], xq = x[q][i];
        x[p][i] = c * xp - s * xq;
        x[q][i] = s * xp + c * xq;
      }
    }
    rotated = true;
  }
  return rotated;
}

/**
 * Singular value decomposition M = R1·diag(S)·R2 with R1, R2 proper rotations (det +1) and
 * |s1| ≥ |s2| ≥ |s3|. A mirror (det M < 0) makes s3 negative; otherwise all of S are ≥ 0. Holds for
 * rank 2, 1 and 0 (R1 completed to a rotation), repeated values and entries of any size.
 * By one-sided Jacobi on M/max|M|: rotations V make the columns of B = M·V orthogonal, so S holds their
 * lengths, R1 their directions (completed by cross products where a column is zero) and R2 = Vᵀ.
 * @param {ArrayLike<number>} m 9 numbers, column-major mat3
 * @returns {{R1: Mat3, S: number[], R2: Mat3} | null} null if m is not finite, or if a
 *   singular value overflows (max|M| above about 1e308/3)
 */
export function svd3(m) {
  let k = 0;
  for (let i = 0; i < 9; i++) {
    if (!Number.isFinite(m[i])) return null;
    k = Math.max(k, Math.abs(m[i]));
  }
  const R1 = mat3.identity(new Float64Array(9));
  const R2 = mat3.identity(new Float64Array(9));
  if (k === 0) return { R1, S: [0, 0, 0], R2 };

  // Pre-scale to max|entry| = 1, so that products of entries neither overflow nor underflow.
  const b = [0, 1, 2].map((c) => [m[3 * c] / k, m[3 * c + 1] / k, m[3 * c + 2] / k]);
  const v = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
  for (let sweep = 0; sweep < MAX_SWEEPS && jacobiSweep(b, v); sweep++);

  // Longest column first; then make V proper (a permutation or the sort may have flipped it).
  const lengths = b.map(norm);
  const order = [0, 1, 2].sort((i, j) => lengths[j] - lengths[i]);
  const [b1, b2, b3] = order.map((i) => b[i]);
  const [v1, v2, v3] = order.map((i) => v[i]);
  const [s1, s2, n3] = order.map((i) => lengths[i]);
  if (dot(cross(v1, v2), v3) < 0) for (let i = 0; i < 3; i++) { v3[i] = -v3[i]; b3[i] = -b3[i]; }

  // s1 ≥ max|A| = 1, so u1 is safe. u2: b2 made orthogonal to u1 (Gram-Schmidt) or, at rank 1, any unit
  // vector orthogonal to u1. u3 = u1 × u2 makes R1 proper; s3 takes the sign of b3 along u3, which
  // is the sign of det M since det M = det R1 · s1·s2·s3 · det R2.
  const u1 = b1.map((x) => x / s1);
  const along = dot(u1, b2);
  let u2 = b2.map((x, i) => x - along * u1[i]);
  if (!(norm(u2) > NO_DIRECTION)) {
    const axis = [0, 0, 0];
    axis[[1, 2].reduce((best, i) => (Math.abs(u1[i]) < Math.abs(u1[best]) ? i : best), 0)] = 1;
    u2 = cross(u1, axis);
  }
  const n2 = norm(u2);
  u2 = u2.map((x) => x / n2);
  const u3 = cross(u1, u2);
  const S = [k * s1, k * s2, k * (dot(u3, b3) < 0 ? -n3 : n3)];
  if (!S.every(Number.isFinite)) return null;

  /** @type {Float64Array} */ (R1).set([...u1, ...u2, ...u3]);
  mat3.transpose(R2, new Float64Array([...v1, ...v2, ...v3]));
  return { R1, S, R2 };
}

/**
 * The 24 rotations that permute and sign the axes (signed permutation matrices with det +1), column-major.
 * @type {{matrix: number[], from: number[]}[]} from[j]: the axis whose scale lands on axis j
 */
const AXIS_ROTATIONS = [[0, 1, 2], [1, 2, 0], [2, 0, 1], [0, 2, 1], [2, 1, 0], [1, 0, 2]].flatMap((p, k) =>
  [[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]].map((signs) => {
    const matrix = new Array(9).fill(0);
    // Column j of Q is ±e_{p[j]}; an odd permutation (k ≥ 3) takes one more sign flip to stay proper.
    p.forEach((row, j) => { matrix[3 * j + row] = signs[j] * (k >= 3 && j === 0 ? -1 : 1); });
    return { matrix, from: p };
  }));

/** Columns of M this close to orthogonal (cosine) are taken as M = R1·S with R2 = I. */
const AXIS_ALIGNED = 1e-6;

/**
 * M = R1·S·R2 for a matrix the page did not build from one R·S·R₂: the SVD, with its factors ordered
 * and signed to follow the object's own axes. Where the columns of M are already orthogonal (a turn
 * times a scale along the object's axes, as the arm scene's stack makes), R2 = I and S holds their
 * lengths in the object's axis order, the smallest one negative if M mirrors; otherwise svd3's
 * R1·S·R2 turned by the axis rotation Q that brings R2 closest to I: (R1·Q)·(Qᵀ·S·Q)·(Qᵀ·R2).
 * @param {ArrayLike<number>} M 9 numbers, column-major
 * @param {{R1: Mat3, S: number[], R2: Mat3}} svd svd3(M)
 * @returns {{R1: number[], S: number[], R2: number[]}}
 */
export function alignedSvd(M, svd) {
  const columns = [0, 1, 2].map((c) => [M[3 * c], M[3 * c + 1], M[3 * c + 2]]);
  const lengths = columns.map(norm);
  const orthogonal = PAIRS.every(([p, q]) => Math.abs(dot(columns[p], columns[q])) <= AXIS_ALIGNED * lengths[p] * lengths[q]);
  if (orthogonal && lengths.every((l) => l > 0)) {
    const S = lengths.slice();
    if (mat3.determinant(/** @type {Mat3} */ (/** @type {unknown} */ (M))) < 0) {
      // The smallest length; of lengths equal but for rounding, the last one.
      const min = Math.min(...lengths);
      // Never undefined: the minimum itself passes the filter.
      const smallest = /** @type {number} */ ([0, 1, 2].filter((i) => lengths[i] <= min * (1 + 1e-9)).at(-1));
      S[smallest] = -S[smallest];
    }
    return { R1: columns.flatMap((col, c) => col.map((x) => x / S[c])), S, R2: [1, 0, 0, 0, 1, 0, 0, 0, 1] };
  }
  const { R1, S, R2 } = svd;
  /** @type {(Q: number[]) => number} */
  const closeness = (Q) => Q.reduce((sum, q, i) => sum + q * R2[i], 0); // trace(Qᵀ·R2)
  const best = AXIS_ROTATIONS.reduce((a, b) => (closeness(b.matrix) > closeness(a.matrix) + 1e-12 ? b : a));
  const Q = best.matrix;
  return {
    R1: Array.from(mat3.multiply(new Float64Array(9), R1, Q)),
    S: best.from.map((i) => S[i]),
    R2: Array.from(mat3.multiply(new Float64Array(9), mat3.transpose(new Float64Array(9), Q), R2)),
  };
}

/**
 * R1·diag(d)·R2 as a new matrix.
 * @param {import('gl-matrix').ReadonlyMat3} R1
 * @param {number[]} d
 * @param {import('gl-matrix').ReadonlyMat3} R2
 * @returns {Mat3}
 */
const sandwich = (R1, d, R2) => mat3.multiply(new Float64Array(9),
  mat3.multiply(new Float64Array(9), R1, new Float64Array([d[0], 0, 0, 0, d[1], 0, 0, 0, d[2]])), R2);

/**
 * Everything the matrices panel shows for a model-view matrix. M is its upper-left 3×3.
 *
 * "Singular" means σ_min ≤ 1e-12·σ_max, or det M exactly 0 in double precision (only for a degenerate
 * M or max|M| below about 1e-100), so that det, inverse and singular never disagree. A singular M has
 * no (M⁻¹)ᵀ, although normalMatrix() of normal-matrix.js is still defined at rank 2, as
 * cof(M) = R1·cof(S)·R2; its own rank-≤-1 cut (largest cofactor ≤ 1e-14·max|M|², so σ2 ≤ 3e-14·σ1)
 * lies inside this one: whatever it replaces by the identity is singular here too.
 * @param {import('gl-matrix').ReadonlyMat4} mv 16 numbers, column-major mat4
 * @param {{R1: import('gl-matrix').ReadonlyMat3, S: number[], R2: import('gl-matrix').ReadonlyMat3}|null} [built] M = R1·S·R2 as the
 *   page built it (the sliders' factors), or null: then the factors are alignedSvd()'s
 * @returns {{M: Float64Array, det: number, inverse: Mat3|null, normalMatrix: Mat3|null,
 *   condition: number, svd: {R1: Mat3, S: number[], R2: Mat3},
 *   factors: {R1: ArrayLike<number>, S: number[], R2: ArrayLike<number>, source: 'sliders'|'svd'},
 *   normalFromFactors: Mat3|null, cofactorS: number[],
 *   similarity: boolean, mirrored: boolean, singular: boolean} | null}
 *   inverse = M⁻¹, normalMatrix = (M⁻¹)ᵀ and normalFromFactors = R1·S⁻¹·R2 (equal to (M⁻¹)ᵀ) are null
 *   when M is singular; cofactorS = the diagonal of cof(S), so cof(M) = R1·cof(S)·R2; condition =
 *   σ_max/σ_min, Infinity when singular; mirrored = det M < 0 by the very formula of orientation(),
 *   which sets the front-face winding. null if M is not finite.
 */
export function describeTransform(mv, built = null) {
  const M = new Float64Array(9);
  mat3.fromMat4(M, mv);
  const svd = svd3(M);
  if (!svd) return null;
  const det = mat3.determinant(M);
  const sMax = Math.abs(svd.S[0]), sMin = Math.abs(svd.S[2]);
  const singular = sMin <= SINGULAR_TOLERANCE * sMax || det === 0;
  const factors = built ? { ...built, source: /** @type {const} */ ('sliders') } : { ...alignedSvd(M, svd), source: /** @type {const} */ ('svd') };
  const [s1, s2, s3] = factors.S;

  let inverse = null, normal = null, normalFromFactors = null;
  if (!singular) {
    // M⁻¹ = (M/k)⁻¹/k: gl-matrix's 1/det would overflow or underflow long before M⁻¹ does.
    const k = Math.max(...Array.from(M, Math.abs));
    // invert() is null only at det 0, which `singular` has already ruled out.
    inverse = /** @type {Mat3} */ (mat3.invert(new Float64Array(9), M.map((x) => x / k)));
    mat3.multiplyScalar(inverse, inverse, 1 / k);
    normal = mat3.transpose(new Float64Array(9), inverse);
    normalFromFactors = sandwich(factors.R1, [1 / s1, 1 / s2, 1 / s3], factors.R2);
  }
  return {
    M, det, inverse, normalMatrix: normal,
    condition: singular ? Infinity : sMax / sMin,
    svd, factors, normalFromFactors,
    cofactorS: [s2 * s3 + 0, s3 * s1 + 0, s1 * s2 + 0],
    similarity: isSimilarity(mv),
    mirrored: orientation(mv) < 0,
    singular,
  };
}
