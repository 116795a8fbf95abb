// Practice, "Inverses": invert a translation, a scale or a rotation, as the lecture's slides on
// matrix inverses do (T(x,y,z)⁻¹ = T(−x,−y,−z), S(x,y,z)⁻¹ = S(1/x,1/y,1/z), R(θ)⁻¹ = R(−θ) = Rᵀ).
// The answer is checked exactly: √3/2 typed as √3/2 is √3/2, and 3-decimal typing (0.866) is the
// coarsest that still passes.
import { createRandom } from './random.js';
import { exact, numberList } from './format.js';
import { t } from '../i18n/i18n.js';
import { guardedCheck } from './check.js';
import { cellName, clean, degreesName, diagonal, display, distance, identity, multiply, readCells, rotation, scaled, transpose, unreadable } from './matrix.js';

/** @typedef {import('./matrix.js').Matrix} Matrix */
/** @typedef {import('./matrix.js').Axis} Axis */

/**
 * How far a typed entry may be from the exact one: 3-decimal typing is off by at most 0.0005
 * (0.866 for √3/2 by 0.00003, 0.333 for 1/3 by 0.00033); 2 decimals (0.87, 0.33) are not enough.
 */
const TOLERANCE = 0.0006;
/** What the messages say about it. */
const accuracy = () => t('practice-inverse-accuracy');
/** How close a typed answer must be to a common mistake to be named as it: 2-decimal typing. */
const LOOSE_TOLERANCE = 0.006;

/** Angles a rotation is drawn from, in degrees: each one's sine and cosine is 0, ±1/2, ±√2/2, ±√3/2 or ±1. */
const ANGLES = [30, 45, 60, 90, 120, 135, 150, 180, -30, -45, -60, -90, -120];
/** Scale factors (never 0; never only ±1, which are their own inverses). */
const SCALES = [2, 1 / 2, 3, -1, 4, 1 / 3, 1 / 4, -2];
/** Translations: small integers, never 0, so every entry of the last column matters. */
const OFFSETS = [-5, -4, -3, -2, -1, 1, 2, 3, 4, 5];
const AXES = /** @type {const} */ (['x', 'y', 'z']);

// ---- the exercise ----

/**
 * @typedef {object} InverseKey
 * @property {'translation'|'scale'|'rotation'} transform
 * @property {number} size 3 or 4
 * @property {Matrix} M
 * @property {Matrix} inverse M⁻¹
 * @property {number[]} [offset] the translation (x, y, z)
 * @property {number[]} [factors] the scale (x, y, z)
 * @property {Axis} [axis] the rotation's axis
 * @property {number} [degrees] the rotation's angle
 */

/**
 * @param {number[]} v
 * @returns {string} '(2, −3, 1)'
 */
const triple = (v) => `(${numberList(v.map(exact))})`;
/** @param {number[]} v @returns {string} '2, −3, 1' */
const entries = (v) => numberList(v.map(exact));
/** @param {boolean} yes @returns {string} a selector's value */
const yesNo = (yes) => (yes ? 'yes' : 'no');


/**
 * @param {number} seed
 * @returns {import('./exercise.js').Exercise}
 */
function generate(seed) {
  const random = createRandom(seed);
  const transform = random.pick(/** @type {const} */ (['translation', 'scale', 'rotation']));
  if (transform === 'translation') {
    // Some entries negative: redraw (same stream, bounded) until one is; the fallback has one.
    let offset = [2, -3, 1];
    for (let attempt = 0; attempt < 20; attempt++) {
      const drawn = [random.pick(OFFSETS), random.pick(OFFSETS), random.pick(OFFSETS)];
      if (drawn.some((x) => x < 0)) { offset = drawn; break; }
    }
    return translationExercise(seed, offset);
  }
  if (transform === 'scale') {
    // A scale of only ±1 is its own inverse: nothing to practise, so redraw.
    let factors = [2, 1 / 2, -1];
    for (let attempt = 0; attempt < 20; attempt++) {
      const drawn = [random.pick(SCALES), random.pick(SCALES), random.pick(SCALES)];
      if (drawn.some((x) => Math.abs(x) !== 1)) { factors = drawn; break; }
    }
    return scaleExercise(seed, factors);
  }
  const axis = random.pick(AXES);
  const degrees = random.pick(ANGLES);
  const size = random.pick([3, 4]);
  return rotationExercise(seed, axis, degrees, size);
}

/**
 * @param {number} seed
 * @param {number[]} offset
 * @returns {import('./exercise.js').Exercise}
 */
function translationExercise(seed, offset) {
  const M = identity(4);
  const inverse = identity(4);
  offset.forEach((x, i) => { M[i][3] = x; inverse[i][3] = clean(-x); });
  const back = offset.map((x) => clean(-x));
  const [x] = offset;
  return {
    kind: 'inverse',
    seed,
    title: t('practice-inverse-title'),
    practises: t('practice-inverse-practises-translation'),
    prompt: [
      { type: 'text', text: t('practice-inverse-prompt-translation', { offset: triple(offset) }) },
      { type: 'matrix', label: 'M', rows: display(M) },
    ],
    form: { type: 'matrix', size: 4, label: 'M⁻¹' },
    hints: [
      t('practice-inverse-hint-translation-1', { distance: exact(Math.abs(x)), side: x < 0 ? 'left' : 'right' }),
      t('practice-inverse-hint-translation-2'),
      t('practice-inverse-hint-translation-3', { inverse: triple(back), column: entries(back) }),
    ],
    solution: [
      { type: 'text', text: t('practice-inverse-solution-translation', { inverse: triple(back) }) },
      { type: 'matrix', label: 'M⁻¹', rows: display(inverse) },
      { type: 'text', text: t('practice-inverse-check') },
      { type: 'matrix', label: 'M·M⁻¹', rows: display(multiply(M, inverse)) },
      { type: 'text', text: t('practice-inverse-solution-translation-transpose', { offset: entries(offset) }) },
    ],
    key: /** @type {InverseKey} */ ({ transform: 'translation', size: 4, M, inverse, offset }),
  };
}

/**
 * @param {number} seed
 * @param {number[]} factors
 * @returns {import('./exercise.js').Exercise}
 */
function scaleExercise(seed, factors) {
  const M = diagonal([...factors, 1]);
  const undo = factors.map((x) => 1 / x);
  const inverse = diagonal([...undo, 1]);
  const example = factors.find((x) => Math.abs(x) !== 1) ?? 2;
  return {
    kind: 'inverse',
    seed,
    title: t('practice-inverse-title'),
    practises: t('practice-inverse-practises-scale'),
    prompt: [
      { type: 'text', text: t('practice-inverse-prompt-scale', { factors: triple(factors) }) },
      { type: 'matrix', label: 'M', rows: display(M) },
    ],
    form: { type: 'matrix', size: 4, label: 'M⁻¹' },
    hints: [
      t('practice-inverse-hint-scale-1', { factor: exact(example) }),
      t('practice-inverse-hint-scale-2'),
      t('practice-inverse-hint-scale-3', { inverse: triple(undo), diagonal: entries([...undo, 1]) }),
    ],
    solution: [
      { type: 'text', text: t('practice-inverse-solution-scale', { inverse: triple(undo) }) },
      { type: 'matrix', label: 'M⁻¹', rows: display(inverse) },
      { type: 'text', text: t('practice-inverse-check') },
      { type: 'matrix', label: 'M·M⁻¹', rows: display(multiply(M, inverse)) },
      { type: 'text', text: t('practice-inverse-solution-scale-transpose') },
    ],
    key: /** @type {InverseKey} */ ({ transform: 'scale', size: 4, M, inverse, factors }),
  };
}

/**
 * @param {number} seed
 * @param {Axis} axis
 * @param {number} degrees
 * @param {number} size
 * @returns {import('./exercise.js').Exercise}
 */
function rotationExercise(seed, axis, degrees, size) {
  const M = rotation(axis, degrees, size);
  const inverse = rotation(axis, -degrees, size);
  const selfInverse = Math.abs(degrees) === 180;
  return {
    kind: 'inverse',
    seed,
    title: t('practice-inverse-title'),
    practises: t('practice-inverse-practises-rotation'),
    prompt: [
      { type: 'text', text: t('practice-inverse-prompt-rotation', { axis }) },
      { type: 'matrix', label: 'M', rows: display(M) },
    ],
    form: { type: 'matrix', size: /** @type {3|4} */ (size), label: 'M⁻¹' },
    hints: [
      t('practice-inverse-hint-rotation-1', { axis }),
      t('practice-inverse-hint-rotation-2'),
      t('practice-inverse-hint-rotation-3', { angle: degreesName(degrees), back: degreesName(-degrees), axis, self: yesNo(selfInverse) }),
    ],
    solution: [
      { type: 'text', text: t('practice-inverse-solution-rotation', { angle: degreesName(degrees), back: degreesName(-degrees), axis }) },
      { type: 'matrix', label: 'M⁻¹', rows: display(inverse) },
      { type: 'text', text: t('practice-inverse-check') },
      { type: 'matrix', label: 'M·M⁻¹', rows: display(multiply(M, inverse)) },
      { type: 'text', text: t('practice-inverse-solution-rotation-transpose', { self: yesNo(selfInverse) }) },
    ],
    key: /** @type {InverseKey} */ ({ transform: 'rotation', size, M, inverse, axis, degrees }),
  };
}

/** What a damaged exercise's verdict says: the answer is not the student's fault. */
const DAMAGED = { get message() { return t('practice-damaged'); }, get error() { return t('practice-damaged-error'); } };

/**
 * @param {InverseKey} key
 * @param {any} answer
 * @returns {import('./exercise.js').Verdict}
 */
function judge(key, answer) {
  const { size, M, inverse, transform } = key;
  if (!answer || answer.type !== 'matrix') {
    return unreadable([t('practice-inverse-takes', { size, count: size * size })]);
  }
  const read = readCells(answer.cells, size);
  if (read.errors) return unreadable(read.errors);
  const typed = read.values;
  const shown = read.texts;
  const same = (/** @type {Matrix} */ m) => distance(typed, m) <= TOLERANCE;
  // A mistake is named even when typed to 2 decimals (0.71 for √2/2), unless it is too close to the
  // inverse to tell apart (M itself at 180°).
  const like = (/** @type {Matrix} */ m) => distance(typed, m) <= LOOSE_TOLERANCE && distance(m, inverse) > 4 * LOOSE_TOLERANCE;
  const rounding = (/** @type {Matrix} */ m) => (same(m) ? '' : ` ${t('practice-inverse-rounding')}`);
  const offset = key.offset ?? [];
  const factors = key.factors ?? [];
  const degrees = key.degrees ?? 0;

  if (same(inverse)) {
    const why = {
      translation: () => t('practice-inverse-right-translation', { inverse: triple(offset.map((x) => clean(-x))) }),
      scale: () => t('practice-inverse-right-scale', { inverse: triple(factors.map((x) => 1 / x)) }),
      rotation: () => t('practice-inverse-right-rotation', { back: degreesName(-degrees), self: yesNo(Math.abs(degrees) === 180) }),
    }[transform]();
    return { right: true, message: `${why} ${accuracy()}` };
  }
  if (typed.every((row) => row.every((x) => Math.abs(x) <= TOLERANCE))) {
    return { right: false, message: t('practice-inverse-zero') };
  }
  const itself = {
    translation: () => t('practice-inverse-itself-translation', { offset: triple(offset), inverse: triple(offset.map((x) => clean(-x))) }),
    scale: () => t('practice-inverse-itself-scale', { factors: triple(factors) }),
    rotation: () => t('practice-inverse-itself-rotation', { angle: degreesName(degrees), back: degreesName(-degrees) }),
  }[transform]();
  if (like(M)) return { right: false, message: itself + rounding(M) };
  // Before the mistakes below: one entry off by its sign is that, even where it also makes −M (a 90° turn's 3×3, its 1 negated).
  const flipped = signFlip(typed, inverse);
  if (flipped) {
    const [i, j] = flipped;
    return { right: false, message: t('practice-inverse-sign', { cell: cellName(i, j), value: exact(inverse[i][j]), typed: shown[i][j], reason: signReason(key, i, j) }) };
  }
  /** @type {Array<[Matrix, string]>} */
  const mistakes = [];
  if (transform === 'translation') {
    const reciprocal = identity(4);
    offset.forEach((x, i) => { reciprocal[i][3] = 1 / x; });
    mistakes.push(
      [transpose(M), t('practice-inverse-mistake-transpose')],
      [transpose(inverse), t('practice-inverse-mistake-bottom-row')],
      [reciprocal, t('practice-inverse-mistake-reciprocal')],
    );
  }
  if (transform === 'scale') {
    mistakes.push([
      diagonal([...factors.map((x) => -x), 1]),
      t('practice-inverse-mistake-negated-scale'),
    ]);
  }
  if (transform === 'rotation') {
    mistakes.push([scaled(M, -1), t('practice-inverse-mistake-negated-rotation')]);
  }
  for (const [matrix, message] of mistakes) {
    if (like(matrix)) return { right: false, message: message + rounding(matrix) };
  }
  if (distance(typed, inverse) < 0.01) {
    return { right: false, message: `${t('practice-inverse-close', { entries: offEntries(typed, shown, key).join('; ') })} ${accuracy()}` };
  }
  return { right: false, message: `${t('practice-inverse-not', { entries: offEntries(typed, shown, key).join('; ') })} ${accuracy()}` };
}

/**
 * Why an entry of M⁻¹ has the sign it has.
 * @param {InverseKey} key
 * @param {number} i
 * @param {number} j
 */
function signReason(key, i, j) {
  if (key.transform === 'translation') {
    return j === 3 && i < 3 ? t('practice-inverse-reason-offset') : t('practice-inverse-reason-identity');
  }
  if (key.transform === 'scale') return i === 3 ? t('practice-inverse-reason-corner') : t('practice-inverse-reason-reciprocal');
  if (i === j) return t('practice-inverse-reason-cosine');
  return t('practice-inverse-reason-sine');
}

/**
 * The one entry whose sign is wrong, if every other entry is right.
 * @param {Matrix} typed
 * @param {Matrix} target
 * @returns {[number, number]|null}
 */
function signFlip(typed, target) {
  /** @type {[number, number][]} */
  const off = [];
  target.forEach((row, i) => row.forEach((x, j) => { if (Math.abs(typed[i][j] - x) > TOLERANCE) off.push([i, j]); }));
  if (off.length !== 1) return null;
  const [i, j] = off[0];
  return Math.abs(target[i][j]) > TOLERANCE && Math.abs(typed[i][j] + target[i][j]) <= TOLERANCE ? [i, j] : null;
}

/**
 * Which entries are off and, where it is a known slip, which one.
 * @param {Matrix} typed
 * @param {string[][]} shown the cells as typed
 * @param {InverseKey} key
 * @returns {string[]}
 */
function offEntries(typed, shown, key) {
  const target = key.inverse;
  /** @type {string[]} */
  const notes = [];
  target.forEach((row, i) => row.forEach((x, j) => {
    const typedValue = typed[i][j];
    if (Math.abs(typedValue - x) <= TOLERANCE) return;
    const m = key.M[i][j];
    let why = 'none';
    if (Math.abs(typedValue - x) < 0.01) why = 'close';
    else if (key.transform === 'scale' && i === j && i < 3 && Math.abs(typedValue + m) <= TOLERANCE) why = 'negated';
    else if (Math.abs(typedValue - m) <= TOLERANCE && Math.abs(m - x) > TOLERANCE) why = 'entry-of-m';
    notes.push(t('practice-entry-off', { cell: cellName(i, j), value: exact(x), typed: shown[i][j], why }));
  }));
  return notes;
}

/** @type {import('./exercise.js').ExerciseKind} */
export const inverseKind = { id: 'inverse', get title() { return t('practice-inverse-title'); }, generate, check: guardedCheck(judge, DAMAGED) };
