// Why N = (M⁻¹)ᵀ works, in numbers at one surface point: a normal n is perpendicular to every tangent t
// (nᵀt = 0); M carries the tangents onto the transformed surface (M·t), and (N·n)ᵀ(M·t) = nᵀ·NᵀM·t,
// which is 0 for every t exactly when NᵀM is a multiple of I. The page's N (normal-matrix.js) is
// sign(det M)·cof M scaled to a largest entry of 1, and cof(M)ᵀ·M = det M·I, so NᵀM = k·I with
// k = |det M| / max|cof M| ≥ 0: still 0 for a singular M, where M⁻¹ does not exist but the cofactor form
// does. M·n gets no such identity: (M·t)·(M·n) = tᵀ·MᵀM·n, zero only when MᵀM keeps n's direction.
// Float64 throughout; pure and DOM-free, so node's tests and the inspector share it.
import { normalMatrix, rankAtMostOne } from './normal-matrix.js';

/**
 * What M does to a normal and its tangents at one point, for the inspector's section and its arrows.
 * @typedef {object} TangentArgument
 * @property {number[]} n the object-space normal, unit length
 * @property {number[][]} t the two object-space tangents t₁, t₂ (unit, t₁ × t₂ = n)
 * @property {number[][]} Mt M·t₁ and M·t₂, the transformed surface's tangents (eye space)
 * @property {number[]} Mn M·n, the naive normal
 * @property {number[]} Nn N·n with the page's N (a positive multiple of (M⁻¹)ᵀ, or the cofactor form)
 * @property {number[]|null} perpendicular the transformed surface's unit normal, (M·t₁)×(M·t₂)
 *   normalised and turned to N·n's side; null where M·t₁ and M·t₂ are parallel (M flattens the tangent plane)
 * @property {number[]} normalDots nᵀt₁, nᵀt₂ (0 to rounding: the tangents are tangents)
 * @property {number[]} naiveDots (M·t₁)·(M·n), (M·t₂)·(M·n)
 * @property {number[]} correctDots (M·t₁)·(N·n), (M·t₂)·(N·n)
 * @property {number[]} NtM NᵀM, 3×3 column-major: k·I
 * @property {number} k NᵀM = k·I, k = |det M| / max|cof M|
 * @property {number} det det M
 * @property {number|null} angleToSurface degrees between M·n and the transformed surface (90 when M·n is a
 *   normal); null without a perpendicular
 * @property {number|null} angleToPerpendicular degrees between M·n and the perpendicular (0 when it is one)
 * @property {number|null} correctAngleToPerpendicular the same for N·n
 * @property {'rotation'|'mirrored'|'singular'|'degenerate'} kind det M > 0, det M < 0, det M = 0 with
 *   rank 2 (the cofactor form), rank ≤ 1 (no surface: the page's N is then the identity)
 */

/** A det M this small, relative to max|M|³, counts as 0: M flattens space. */
const SINGULAR_TOLERANCE = 1e-12;

/** @type {(a: ArrayLike<number>, b: ArrayLike<number>) => number} */
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
/** @type {(a: ArrayLike<number>, b: ArrayLike<number>) => number[]} */
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
/** @type {(m: ArrayLike<number>, v: ArrayLike<number>) => number[]} */
const times = (m, v) => [0, 1, 2].map((r) => m[r] * v[0] + m[3 + r] * v[1] + m[6 + r] * v[2]);
const length = (/** @type {ArrayLike<number>} */ v) => Math.hypot(v[0], v[1], v[2]);
const unit = (/** @type {ArrayLike<number>} */ v) => {
  const l = length(v);
  return l > 0 && Number.isFinite(l) ? [v[0] / l, v[1] / l, v[2] / l] : null;
};
/** Degrees between two vectors, 0 to 180: atan2 of |a×b| and a·b, exact near 0 and 180 (acos is not). */
const angle = (/** @type {number[]} */ a, /** @type {number[]} */ b) => (Math.atan2(length(cross(a, b)), dot(a, b)) * 180) / Math.PI;

/**
 * Two tangents of the plane perpendicular to n: t₁ the one M·n leans toward (the tangent part of MᵀM·n,
 * which maximises |(M·t)·(M·n)| over unit tangents), t₂ = n × t₁, along which M·n does not lean. Where
 * MᵀM·n is along n (a rotation, a uniform scale, n on a principal axis), t₁ is n × the axis least like n.
 * @param {ArrayLike<number>} M 3×3 column-major
 * @param {ArrayLike<number>} normal object space, any length
 * @returns {number[][]} [t₁, t₂], unit, t₁ × t₂ = n̂; two zero vectors for a zero or non-finite n
 */
export function tangentsOf(M, normal) {
  const n = unit(normal);
  if (!n) return [[0, 0, 0], [0, 0, 0]];
  const Mn = times(M, n);
  // MᵀM·n: column c of Mᵀ(M·n) is (column c of M)·(M·n).
  const lean = [0, 1, 2].map((c) => M[3 * c] * Mn[0] + M[3 * c + 1] * Mn[1] + M[3 * c + 2] * Mn[2]);
  const along = dot(lean, n);
  const tangentPart = lean.map((x, i) => x - along * n[i]);
  let t1 = unit(tangentPart);
  if (!t1 || length(tangentPart) <= 1e-9 * length(lean)) {
    const axis = [0, 1, 2].reduce((best, i) => (Math.abs(n[i]) < Math.abs(n[best]) ? i : best), 0);
    t1 = /** @type {number[]} */ (unit(cross(n, [0, 1, 2].map((i) => (i === axis ? 1 : 0)))));
  }
  return [t1, cross(n, t1)];
}

/**
 * The tangent argument at one point.
 * @param {ArrayLike<number>} M the upper-left 3×3 of the model-view matrix, column-major
 * @param {ArrayLike<number>} normal the object-space normal n at the point (any length)
 * @param {number[][]} [tangents] object-space tangents t₁, t₂ of the surface there; tangentsOf(M, n) if omitted
 * @returns {TangentArgument}
 */
export function tangentArgument(M, normal, tangents = tangentsOf(M, normal)) {
  const n = unit(normal) ?? [0, 0, 0];
  const mv = [M[0], M[1], M[2], 0, M[3], M[4], M[5], 0, M[6], M[7], M[8], 0, 0, 0, 0, 1];
  const N = normalMatrix(new Float64Array(9), mv);
  const t = tangents.map((v) => Array.from(v));
  const Mt = t.map((v) => times(M, v));
  const Mn = times(M, n);
  const Nn = times(N, n);
  const det = dot([M[0], M[1], M[2]], cross([M[3], M[4], M[5]], [M[6], M[7], M[8]]));
  // (NᵀM)[r][c] = (column r of N)·(column c of M).
  /** Column i of a 3×3. @type {(m: ArrayLike<number>, i: number) => number[]} */
  const column = (m, i) => [m[3 * i], m[3 * i + 1], m[3 * i + 2]];
  const NtM = [0, 1, 2].flatMap((c) => [0, 1, 2].map((r) => dot(column(N, r), column(M, c))));
  let maxM = 0;
  for (let i = 0; i < 9; i++) maxM = Math.max(maxM, Math.abs(M[i]));
  const flat = !(Math.abs(det) > SINGULAR_TOLERANCE * maxM ** 3);
  const rankOne = rankAtMostOne(mv);
  /** @type {TangentArgument['kind']} */
  const kind = rankOne ? 'degenerate' : flat ? 'singular' : det < 0 ? 'mirrored' : 'rotation';
  const k = kind === 'degenerate' ? 0 : (NtM[0] + NtM[4] + NtM[8]) / 3;
  let perpendicular = unit(cross(Mt[0], Mt[1]));
  const scale = length(Mt[0]) * length(Mt[1]);
  if (perpendicular && length(cross(Mt[0], Mt[1])) <= 1e-12 * scale) perpendicular = null;
  if (perpendicular && dot(perpendicular, Nn) < 0) perpendicular = perpendicular.map((x) => -x);
  const toPerpendicular = (/** @type {number[]} */ v) => (perpendicular && length(v) > 0 ? angle(v, perpendicular) : null);
  const angleToPerpendicular = toPerpendicular(Mn);
  return {
    n, t, Mt, Mn, Nn, perpendicular,
    normalDots: t.map((v) => dot(n, v)),
    naiveDots: Mt.map((v) => dot(v, Mn)),
    correctDots: Mt.map((v) => dot(v, Nn)),
    NtM, k, det,
    angleToSurface: angleToPerpendicular === null ? null : Math.abs(90 - angleToPerpendicular),
    angleToPerpendicular,
    correctAngleToPerpendicular: toPerpendicular(Nn),
    kind,
  };
}
