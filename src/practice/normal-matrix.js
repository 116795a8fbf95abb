// Practice, "Compute N": the normal matrix of an M built as the lecture derives it, M = R₁·S·R₂ (two
// rotations by multiples of 90° and a scale), so N = (M⁻¹)ᵀ = R₁·S⁻¹·R₂ has small exact entries. The
// student types N (any positive multiple: the shader normalizes) or picks a formula; the checker names
// the usual mistakes (M, M⁻¹, Mᵀ, the factors in the wrong order, normals turned inward, one sign).
import { createRandom } from './random.js';
import { decimal, exact, numberList } from './format.js';
import { t } from '../i18n/i18n.js';
import { guardedCheck } from './check.js';
import { cellName, degreesName, diagonal, display, identity, multiply, readCells, rotation, scaled, transpose, unreadable } from './matrix.js';

/** @typedef {import('./inverse.js').Matrix} Matrix */
/** @typedef {{axis: import('./inverse.js').Axis, degrees: number}|null} Turn a rotation, or none (the identity) */

/** Scale factors: their reciprocals (1, 1/2, 1/3, 2) are as easy to type as they are. */
const SCALES = [1, 2, 3, 1 / 2];
const ANGLES = [90, 180, -90];
const AXES = /** @type {const} */ (['x', 'y', 'z']);

/**
 * How far a typed entry may be from k·(M⁻¹)ᵀ. Entries typed to 2 decimals are off by at most 0.005
 * (0.33 for 1/3); the factor k is estimated from those same rounded entries, which can add as much
 * again, so 0.01. The tolerance never exceeds 3% of the largest typed entry, so that a matrix of tiny
 * numbers is not "a multiple of N" by the absolute rule alone.
 */
const TOLERANCE = 0.01;
const RELATIVE_TOLERANCE = 0.03;
/** What the messages say about the tolerance, in parentheses. */
const accuracy = () => `(${t('practice-normal-accuracy')})`;

const SHORTCUTS = [
  { id: 'M', label: 'N = M' },
  { id: 'inverse', label: 'N = M⁻¹' },
  { id: 'transpose', label: 'N = Mᵀ' },
  { id: 'inverse-transpose', label: 'N = (M⁻¹)ᵀ' },
];

/**
 * @typedef {object} NormalMatrixKey
 * @property {Matrix} M
 * @property {Matrix} N (M⁻¹)ᵀ = R₁·S⁻¹·R₂
 * @property {Matrix} inverse M⁻¹
 * @property {Matrix} R1
 * @property {Matrix} R2
 * @property {number[]} S the scale's diagonal
 * @property {boolean} similarity |a| = |b| = |c|: M is a rotation (or a mirror) times a number, N a positive multiple of M
 */

/**
 * @param {Turn} turn
 * @returns {string}
 */
const turnName = (turn) => (turn ? t('practice-normal-turn', { angle: degreesName(turn.degrees), axis: turn.axis }) : t('practice-normal-no-turn'));
/** @param {boolean} yes @returns {string} a selector's value */
const yesNo = (yes) => (yes ? 'yes' : 'no');

/**
 * @param {number[]} d
 * @returns {string} 'diag(2, 1/2, 3)'
 */
const diagName = (d) => `diag(${numberList(d.map(exact))})`;

/**
 * @param {Turn} turn
 * @returns {Matrix}
 */
const turnMatrix = (turn) => (turn ? rotation(turn.axis, turn.degrees) : identity(3));

/**
 * Whether typed = k·target for one k > 0 (or k < 0 with sign -1), within the tolerance.
 * @param {Matrix} typed
 * @param {Matrix} target
 * @param {number} [sign] +1 for a positive multiple, -1 for a negative one
 * @param {number} [tolerance] the checker's, by default; 1e-9 to compare exact matrices
 * @returns {number|null} k, or null if it is not such a multiple
 */
export function multipleOf(typed, target, sign = 1, tolerance) {
  const a = typed.flat();
  const t = target.flat();
  const largest = Math.max(...a.map(Math.abs));
  const allowed = tolerance ?? Math.min(TOLERANCE, RELATIVE_TOLERANCE * largest);
  // The candidates: the ratio at each nonzero entry, and the least-squares factor; the best is the
  // one whose largest entry error is smallest.
  const ks = [];
  let at = 0;
  let tt = 0;
  t.forEach((x, i) => {
    if (Math.abs(x) < 1e-12) return;
    ks.push(a[i] / x);
    at += a[i] * x;
    tt += x * x;
  });
  if (tt === 0) return null;
  ks.push(at / tt);
  let best = null;
  let bestError = Infinity;
  for (const k of ks) {
    if (!(k * sign > 0)) continue;
    const error = Math.max(...a.map((x, i) => Math.abs(x - k * t[i])));
    if (error < bestError) { best = k; bestError = error; }
  }
  return best !== null && bestError <= allowed ? best : null;
}

/**
 * k as a student would write it: '2', '1/4', or 2 decimals.
 * @param {number} k
 */
function factorName(k) {
  for (let q = 1; q <= 12; q++) {
    const p = Math.round(k * q);
    if (p !== 0 && Math.abs(k - p / q) <= 0.01 * Math.abs(k)) return exact(p / q);
  }
  return decimal(k, 2);
}

/**
 * k·what as a sentence writes it: '2·(M⁻¹)ᵀ', '−(M⁻¹)ᵀ', 'M' for k = 1.
 * @param {number} k
 * @param {string} what
 */
const multipleName = (k, what) => (isOne(k) ? what : isOne(-k) ? `−${what}` : `${factorName(k)}·${what}`);

/**
 * @param {number} k
 * @returns {boolean} whether k is 1, up to the rounding of typed entries
 */
const isOne = (k) => Math.abs(k - 1) <= 0.02;

/**
 * @param {number} seed
 * @returns {import('./exercise.js').Exercise}
 */
function generate(seed) {
  const random = createRandom(seed);
  const drawTurn = () => /** @type {Turn} */ ({ axis: random.pick(AXES), degrees: random.pick(ANGLES) });
  for (let attempt = 0; attempt < 50; attempt++) {
    const uniform = random.next() < 0.2;
    const S = uniform ? Array(3).fill(random.pick(SCALES)) : [random.pick(SCALES), random.pick(SCALES), random.pick(SCALES)];
    if (!uniform && S[0] === S[1] && S[1] === S[2]) continue;
    if (random.next() < 0.2) S[random.int(0, 2)] *= -1; // a mirror
    /** @type {Turn} */
    let r1 = drawTurn();
    /** @type {Turn} */
    let r2 = drawTurn();
    if (random.next() < 0.4) {
      if (random.next() < 0.5) r1 = null;
      else r2 = null;
    }
    const exercise = build(seed, r1, S, r2);
    // Well posed also means the exercise tells the formulas apart: M⁻¹ and Mᵀ must be wrong (they are
    // right when M is symmetric, e.g. a 180° turn with a scale, or when M² is a multiple of I).
    const { N, inverse, M } = exercise.key;
    if (multipleOf(inverse, N, 1, 1e-9) !== null || multipleOf(transpose(M), N, 1, 1e-9) !== null) continue;
    return exercise;
  }
  return build(seed, { axis: 'z', degrees: 90 }, [2, 1, 1 / 2], { axis: 'x', degrees: 90 });
}

/**
 * @param {number} seed
 * @param {Turn} r1
 * @param {number[]} S
 * @param {Turn} r2
 * @returns {import('./exercise.js').Exercise}
 */
function build(seed, r1, S, r2) {
  const R1 = turnMatrix(r1);
  const R2 = turnMatrix(r2);
  const undo = S.map((x) => 1 / x);
  const M = multiply(multiply(R1, diagonal(S)), R2);
  const N = multiply(multiply(R1, diagonal(undo)), R2);
  // M⁻¹ = R₂⁻¹·S⁻¹·R₁⁻¹ and a rotation's inverse is its transpose: exact, no division.
  const inverse = multiply(multiply(transpose(R2), diagonal(undo)), transpose(R1));
  const det = S[0] * S[1] * S[2];
  const similarity = Math.abs(S[0]) === Math.abs(S[1]) && Math.abs(S[1]) === Math.abs(S[2]);
  const k = 1 / (S[0] * S[0]); // N = k·M when similar
  const mirror = det < 0;

  const length = exact(Math.abs(S[0]));
  const hints = [
    t('practice-normal-hint-1'),
    t('practice-normal-hint-2', { r1: turnName(r1), s: diagName(S), r2: turnName(r2), inverse: diagName(undo) })
      + (similarity ? ` ${t('practice-normal-hint-2-uniform', { mirror: yesNo(mirror), length })}` : ''),
    similarity
      ? t('practice-normal-hint-3-uniform', { length, mirror: yesNo(mirror), multiple: multipleName(k, 'M') })
      : t('practice-normal-hint-3'),
  ];

  /** @type {import('./exercise.js').Block[]} */
  const solution = [
    { type: 'text', text: t('practice-normal-solution-factors', { r1: turnName(r1), s: diagName(S), r2: turnName(r2) }) },
    { type: 'matrix', label: 'R₁', rows: display(R1) },
    { type: 'matrix', label: 'S', rows: display(diagonal(S)) },
    { type: 'matrix', label: 'R₂', rows: display(R2) },
    {
      type: 'text',
      text: t('practice-normal-solution-order'),
    },
    { type: 'matrix', label: 'S⁻¹', rows: display(diagonal(undo)) },
    { type: 'text', text: t('practice-normal-solution-n') },
    { type: 'matrix', label: 'N = R₁·S⁻¹·R₂', rows: display(N) },
    { type: 'text', text: t('practice-normal-solution-check') },
    { type: 'matrix', label: 'M⁻¹ = R₂ᵀ·S⁻¹·R₁ᵀ', rows: display(inverse) },
    { type: 'matrix', label: 'M·M⁻¹', rows: display(multiply(M, inverse)) },
  ];
  if (similarity) {
    solution.push({ type: 'text', text: t('practice-normal-solution-uniform', { length, multiple: multipleName(k, 'M') }) });
  }
  if (mirror) {
    solution.push({ type: 'text', text: t('practice-normal-solution-mirror', { det: exact(det) }) });
  }

  return {
    kind: 'normal-matrix',
    seed,
    title: t('practice-normal-title'),
    practises: t('practice-normal-practises'),
    prompt: [
      { type: 'text', text: t('practice-normal-prompt', { det: exact(det), half: decimal(0.5) }) },
      { type: 'matrix', label: 'M', rows: display(M) },
    ],
    form: { type: 'matrix', size: 3, label: 'N', shortcuts: SHORTCUTS.map((s) => ({ ...s })) },
    hints,
    solution,
    key: /** @type {NormalMatrixKey} */ ({ M, N, inverse, R1, R2, S, similarity }),
  };
}

/** What a damaged exercise's verdict says: the answer is not the student's fault. */
const DAMAGED = { get message() { return t('practice-damaged'); }, get error() { return t('practice-damaged-error'); } };

/**
 * @param {NormalMatrixKey} key
 * @param {any} answer
 * @returns {import('./exercise.js').Verdict}
 */
function judge(key, answer) {
  const shortcuts = SHORTCUTS.map((s) => s.label).join(', ');
  if (!answer || (answer.type !== 'matrix' && answer.type !== 'shortcut')) return unreadable([t('practice-normal-takes', { shortcuts })]);
  if (answer.type === 'shortcut') {
    /** @type {Record<string, Matrix|undefined>} */
    const matrices = { M: key.M, inverse: key.inverse, transpose: transpose(key.M), 'inverse-transpose': key.N };
    const named = matrices[answer.id];
    if (!named) return unreadable([t('practice-normal-no-choice', { choice: String(answer.id).slice(0, 40), shortcuts })]);
    return judgeShortcut(key, answer.id, named);
  }
  const read = readCells(answer.cells, 3);
  if (read.errors) return unreadable(read.errors);
  return judgeMatrix(key, read.values, read.texts);
}

/**
 * @param {NormalMatrixKey} key
 * @param {string} id
 * @param {Matrix} named the matrix the shortcut names
 * @returns {import('./exercise.js').Verdict}
 */
function judgeShortcut(key, id, named) {
  const k = multipleOf(named, key.N, 1, 1e-9);
  if (id === 'inverse-transpose') return { right: true, message: t('practice-normal-shortcut-right') };
  if (k !== null) {
    return { right: true, message: t('practice-normal-shortcut-uniform', { mirror: yesNo(key.S.some((x) => x < 0)), multiple: multipleName(1 / k, 'M') }) };
  }
  const message = ['M', 'inverse', 'transpose'].includes(id) ? t(`practice-normal-shortcut-${id.toLowerCase()}`) : t('practice-normal-not-n');
  return { right: false, message };
}

/**
 * @param {NormalMatrixKey} key
 * @param {Matrix} typed
 * @param {string[][]} shown the cells as typed
 * @returns {import('./exercise.js').Verdict}
 */
function judgeMatrix(key, typed, shown) {
  const { M, N, R1, R2, S } = key;
  const undo = diagonal(S.map((x) => 1 / x));
  if (typed.flat().every((x) => Math.abs(x) < 1e-9)) {
    return { right: false, message: t('practice-normal-zero') };
  }
  const k = multipleOf(typed, N);
  if (k !== null) {
    const uniform = yesNo(key.similarity && multipleOf(typed, M) !== null);
    const which = isOne(k)
      ? t('practice-normal-right', { uniform })
      : t('practice-normal-right-multiple', { multiple: multipleName(k, '(M⁻¹)ᵀ'), uniform });
    return { right: true, message: `${which} ${accuracy()}` };
  }

  /** @type {Array<[Matrix, string]>} */
  const mistakes = [
    [M, t('practice-normal-mistake-m')],
    [key.inverse, t('practice-normal-mistake-inverse')],
    [transpose(M), t('practice-normal-mistake-transpose')],
    [multiply(multiply(R2, undo), R1), t('practice-normal-mistake-order')],
    [multiply(multiply(transpose(R1), undo), transpose(R2)), t('practice-normal-mistake-rotations')],
  ];
  for (const [matrix, message] of mistakes) {
    if (multipleOf(typed, matrix) !== null) return { right: false, message };
  }
  const negative = multipleOf(typed, N, -1);
  if (negative !== null) {
    return {
      right: false,
      message: t('practice-normal-negative', { multiple: multipleName(negative, '(M⁻¹)ᵀ'), mirror: yesNo(S.some((x) => x < 0)) }),
    };
  }
  const flipped = signFlip(typed, N);
  if (flipped) {
    const [i, j] = flipped.cell;
    return { right: false, message: t('practice-normal-sign', { cell: cellName(i, j), value: exact(flipped.k * N[i][j]), multiple: isOne(flipped.k) ? 'none' : multipleName(flipped.k, 'N'), typed: shown[i][j] }) };
  }
  return { right: false, message: offEntries(typed, shown, key) };
}

/**
 * The one entry of N whose sign the typed matrix flips, every other entry a positive multiple of N.
 * @param {Matrix} typed
 * @param {Matrix} N
 * @returns {{cell: [number, number], k: number}|null}
 */
function signFlip(typed, N) {
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      if (N[i][j] === 0) continue;
      const flipped = N.map((row, r) => row.map((x, c) => (r === i && c === j ? -x : x)));
      const k = multipleOf(typed, flipped);
      if (k !== null) return { cell: [i, j], k };
    }
  }
  return null;
}

/**
 * Which entries are off, against the positive multiple of N that most of the typed entries fit: N
 * itself, or a simple multiple (2·N, N/3, 3/2·N: what clearing fractions gives), never 0.9·N because
 * two entries were rounded alike.
 * @param {Matrix} typed
 * @param {string[][]} shown the cells as typed
 * @param {NormalMatrixKey} key
 * @returns {string}
 */
function offEntries(typed, shown, key) {
  const { N, M } = key;
  const a = typed.flat();
  const n = N.flat();
  const tolerance = Math.min(TOLERANCE, RELATIVE_TOLERANCE * Math.max(...a.map(Math.abs)));
  let best = 1;
  let fits = -1;
  const simple = (/** @type {number} */ k) => [1, 2, 3, 4].some((q) => Math.abs(k * q - Math.round(k * q)) <= 0.01 * k * q);
  for (const k of [1, ...n.map((x, i) => (x === 0 ? 0 : a[i] / x)).filter((x) => x > 0 && simple(x))]) {
    const count = a.filter((x, i) => Math.abs(x - k * n[i]) <= tolerance).length;
    if (count > fits || (count === fits && Math.abs(Math.log(k)) < Math.abs(Math.log(best)))) { best = k; fits = count; }
  }
  const target = scaled(N, best);
  /** @type {string[]} */
  const notes = [];
  target.forEach((row, i) => row.forEach((x, j) => {
    if (Math.abs(typed[i][j] - x) > tolerance) notes.push(t('practice-entry-off', { cell: cellName(i, j), value: exact(x), typed: shown[i][j], why: 'none' }));
  }));
  const pattern = typed.some((row, i) => row.some((x, j) => (Math.abs(x) > tolerance) !== (M[i][j] !== 0)));
  const against = isOne(best) ? 'none' : multipleName(best, 'N');
  return t('practice-normal-off', { against, entries: notes.join('; ') })
    + (pattern ? ` ${t('practice-normal-pattern')}` : '')
    + ` ${accuracy()}`;
}

/** @type {import('./exercise.js').ExerciseKind} */
export const normalMatrixKind = { id: 'normal-matrix', get title() { return t('practice-normal-title'); }, generate, check: guardedCheck(judge, DAMAGED) };
