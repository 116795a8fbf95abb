// The normal matrix N = (M⁻¹)ᵀ, M the upper-left 3×3 of the model-view matrix, in the cofactor form.
//
// With M = [a b c] (columns), (M⁻¹)ᵀ = [b×c, c×a, a×b] / det M. Dropping the division by det M
// (only a positive factor survives: sign(det M)) gives a matrix that is exact, needs no inverse and is
// still defined when det M = 0, where it is the limit of (M⁻¹)ᵀ up to scale: a flattened object keeps
// the normal of its flat side. The shader renormalizes, so any positive factor is free; we divide by
// the largest entry so the float32 upload neither overflows nor underflows for scales of 1e-30 or 1e30.

/** Columns whose largest cofactor is this small, relative to max|M|², count as rank ≤ 1 (no surface). */
const RANK_ONE_TOLERANCE = 1e-14;

/**
 * Orientation of the upper-left 3×3 of a model-view matrix: -1 if it mirrors space (det < 0), else +1.
 * The normal matrix and the front-face winding must use the same sign, so both come from here.
 * @param {ArrayLike<number>} mv 16 numbers, column-major
 * @returns {number} +1 or -1
 */
export function orientation(mv) {
  const det =
    mv[0] * (mv[5] * mv[10] - mv[6] * mv[9]) +
    mv[1] * (mv[6] * mv[8] - mv[4] * mv[10]) +
    mv[2] * (mv[4] * mv[9] - mv[5] * mv[8]);
  return det < 0 ? -1 : 1;
}

/**
 * The cofactor matrix of M, columns b×c, c×a, a×b, into out.
 * @param {Float32Array|Float64Array|number[]} out 9 numbers
 * @param {ArrayLike<number>} mv 16 numbers, column-major mat4
 * @returns {number} its largest entry's size, or 0 where M has rank ≤ 1 or is not finite
 */
function cofactors(out, mv) {
  const a0 = mv[0], a1 = mv[1], a2 = mv[2];
  const b0 = mv[4], b1 = mv[5], b2 = mv[6];
  const c0 = mv[8], c1 = mv[9], c2 = mv[10];

  out[0] = b1 * c2 - b2 * c1; out[1] = b2 * c0 - b0 * c2; out[2] = b0 * c1 - b1 * c0;
  out[3] = c1 * a2 - c2 * a1; out[4] = c2 * a0 - c0 * a2; out[5] = c0 * a1 - c1 * a0;
  out[6] = a1 * b2 - a2 * b1; out[7] = a2 * b0 - a0 * b2; out[8] = a0 * b1 - a1 * b0;

  const maxM = Math.max(
    Math.abs(a0), Math.abs(a1), Math.abs(a2),
    Math.abs(b0), Math.abs(b1), Math.abs(b2),
    Math.abs(c0), Math.abs(c1), Math.abs(c2),
  );
  let maxC = 0;
  for (let i = 0; i < 9; i++) maxC = Math.max(maxC, Math.abs(out[i]));
  // NaN fails every comparison, so a non-finite input lands here too.
  return maxC > RANK_ONE_TOLERANCE * maxM * maxM && Number.isFinite(maxC) ? maxC : 0;
}

const scratch = new Float64Array(9);

/**
 * Whether the upper-left 3×3 of a model-view matrix has rank ≤ 1 (or is not finite): the object is
 * squashed to a line or a point and covers no pixels. Exactly where normalMatrix() gives the identity.
 * @param {ArrayLike<number>} mv 16 numbers, column-major
 * @returns {boolean}
 */
export function rankAtMostOne(mv) {
  return cofactors(scratch, mv) === 0;
}

/**
 * Normal matrix of a model-view matrix: sign(det M)·cof(M), scaled so its largest entry is 1.
 * Never null, NaN or zero: where M has rank ≤ 1 (an object squashed to a line or a point, which
 * covers no pixels) or is not finite, the result is the identity.
 * @param {Float32Array|Float64Array|number[]} out 9 numbers, column-major mat3
 * @param {ArrayLike<number>} mv 16 numbers, column-major mat4
 * @returns out
 */
export function normalMatrix(out, mv) {
  const maxC = cofactors(out, mv);
  if (maxC === 0) {
    out.fill(0);
    out[0] = out[4] = out[8] = 1;
    return out;
  }
  const k = orientation(mv) / maxC;
  for (let i = 0; i < 9; i++) out[i] *= k;
  return out;
}

/** Relative tolerance for a similarity: float32 rotations are orthonormal to about 1e-7. */
const SIMILARITY_TOLERANCE = 1e-6;

/**
 * Whether the upper-left 3×3 of mv is a similarity, s·Q with Q orthogonal and s ≠ 0 (rotations,
 * uniform scales and mirrors): its columns are orthogonal and of one length.
 * @param {ArrayLike<number>} mv 16 numbers, column-major
 * @returns {boolean}
 */
export function isSimilarity(mv) {
  const aa = mv[0] * mv[0] + mv[1] * mv[1] + mv[2] * mv[2];
  const bb = mv[4] * mv[4] + mv[5] * mv[5] + mv[6] * mv[6];
  const cc = mv[8] * mv[8] + mv[9] * mv[9] + mv[10] * mv[10];
  const ab = mv[0] * mv[4] + mv[1] * mv[5] + mv[2] * mv[6];
  const ac = mv[0] * mv[8] + mv[1] * mv[9] + mv[2] * mv[10];
  const bc = mv[4] * mv[8] + mv[5] * mv[9] + mv[6] * mv[10];
  const t = SIMILARITY_TOLERANCE * aa;
  return aa > 0 && Number.isFinite(aa) && Math.abs(bb - aa) <= t && Math.abs(cc - aa) <= t &&
    Math.abs(ab) <= t && Math.abs(ac) <= t && Math.abs(bc) <= t;
}

/**
 * The fast path for a similarity M = s·Q: (M⁻¹)ᵀ = Q/s, a positive multiple of M itself whatever the
 * sign of s or det Q, so N is M scaled to a largest entry of 1. Only valid where isSimilarity(mv).
 * @param {Float32Array|Float64Array|number[]} out 9 numbers, column-major mat3
 * @param {ArrayLike<number>} mv
 * @returns out
 */
export function similarityNormalMatrix(out, mv) {
  out[0] = mv[0]; out[1] = mv[1]; out[2] = mv[2];
  out[3] = mv[4]; out[4] = mv[5]; out[5] = mv[6];
  out[6] = mv[8]; out[7] = mv[9]; out[8] = mv[10];
  let max = 0;
  for (let i = 0; i < 9; i++) max = Math.max(max, Math.abs(out[i]));
  for (let i = 0; i < 9; i++) out[i] /= max;
  return out;
}
