// Practice, "Inverses": invert a translation, a scale or a rotation, as the lecture's slides on
// matrix inverses do (T(x,y,z)⁻¹ = T(−x,−y,−z), S(x,y,z)⁻¹ = S(1/x,1/y,1/z), R(θ)⁻¹ = R(−θ) = Rᵀ).
// The answer is checked exactly: √3/2 typed as √3/2 is √3/2, and 3-decimal typing (0.866) is the
// coarsest that still passes.
import { createRandom } from './random.js';
import { exact } from './format.js';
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
const ACCURACY = 'Checked exactly: √3/2, 1/2 and −1 are exact, and a decimal needs 3 places: 0.866 for √3/2 is accepted, 0.87 is not.';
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
const triple = (v) => `(${v.map(exact).join(', ')})`;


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
    title: 'Inverses',
    practises: 'Matrix Inverses (a translation\'s inverse)',
    prompt: [
      { type: 'text', text: `M is the translation T${triple(offset)}. Type M⁻¹, the matrix that undoes it: M·M⁻¹ = I.` },
      { type: 'matrix', label: 'M', rows: display(M) },
    ],
    form: { type: 'matrix', size: 4, label: 'M⁻¹' },
    hints: [
      `If you move ${Math.abs(x)} to the ${x < 0 ? 'left' : 'right'} along x, how do you get back to where you started?`,
      'A translation by (−x, −y, −z) undoes a translation by (x, y, z): only the last column changes.',
      `M⁻¹ = T${triple(back)}: the identity with ${back.map(exact).join(', ')} in the last column.`,
    ],
    solution: [
      { type: 'text', text: `A translation by (−x, −y, −z) undoes a translation by (x, y, z), so M⁻¹ = T${triple(back)}: negate the last column, keep the rest.` },
      { type: 'matrix', label: 'M⁻¹', rows: display(inverse) },
      { type: 'text', text: 'Check: M·M⁻¹ = I, the identity.' },
      { type: 'matrix', label: 'M·M⁻¹', rows: display(multiply(M, inverse)) },
      { type: 'text', text: `Transpose? Who cares! Mᵀ is not the inverse of a translation: it moves ${offset.map(exact).join(', ')} into the bottom row, where a point's w would pick them up.` },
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
    title: 'Inverses',
    practises: 'Example: Scale Matrix Inverse',
    prompt: [
      { type: 'text', text: `M is the scale S${triple(factors)}. Type M⁻¹, the matrix that undoes it: M·M⁻¹ = I.` },
      { type: 'matrix', label: 'M', rows: display(M) },
    ],
    form: { type: 'matrix', size: 4, label: 'M⁻¹' },
    hints: [
      `Which number undoes multiplying by ${exact(example)}? It is the same for each axis of a scale.`,
      'A scale of (1/x, 1/y, 1/z) undoes a scale of (x, y, z); the 1 in the corner stays 1.',
      `M⁻¹ = S${triple(undo)}: the diagonal ${[...undo, 1].map(exact).join(', ')}.`,
    ],
    solution: [
      { type: 'text', text: `A scale of (1/x, 1/y, 1/z) undoes a scale of (x, y, z): each axis is scaled by x, then by 1/x, and x·(1/x) = 1. So M⁻¹ = S${triple(undo)}.` },
      { type: 'matrix', label: 'M⁻¹', rows: display(inverse) },
      { type: 'text', text: 'Check: M·M⁻¹ = I, the identity.' },
      { type: 'matrix', label: 'M·M⁻¹', rows: display(multiply(M, inverse)) },
      { type: 'text', text: 'Notice that Sᵀ = S: a diagonal matrix is its own transpose, so the transpose is no shortcut here. (The normal matrix uses this fact later.)' },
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
    title: 'Inverses',
    practises: 'Example: Rotation Matrix Inverse',
    prompt: [
      { type: 'text', text: `M is a rotation about the ${axis} axis. Type M⁻¹, the matrix that undoes it: M·M⁻¹ = I.` },
      { type: 'matrix', label: 'M', rows: display(M) },
    ],
    form: { type: 'matrix', size: /** @type {3|4} */ (size), label: 'M⁻¹' },
    hints: [
      `M turns space about the ${axis} axis by some angle θ (read it from the cosines and sines). What undoes a turn?`,
      'A rotation by −θ undoes a rotation by θ about the same axis: R(θ)⁻¹ = R(−θ). For a rotation that is also its transpose, Rᵀ.',
      `M = R(${degreesName(degrees)}) about ${axis}, so M⁻¹ = R(${degreesName(-degrees)}) = Mᵀ: M with its rows and columns exchanged${selfInverse ? ' (here that is M itself)' : ''}.`,
    ],
    solution: [
      { type: 'text', text: `M is the rotation by θ = ${degreesName(degrees)} about the ${axis} axis. A rotation by −θ about the same axis undoes it: M⁻¹ = R(${degreesName(-degrees)}).` },
      { type: 'matrix', label: 'M⁻¹', rows: display(inverse) },
      { type: 'text', text: 'Check: M·M⁻¹ = I, the identity.' },
      { type: 'matrix', label: 'M·M⁻¹', rows: display(multiply(M, inverse)) },
      {
        type: 'text',
        text: `And R⁻¹ = R(−θ) = Rᵀ: cos(−θ) = cos θ and sin(−θ) = −sin θ, so turning back only moves the sines across the diagonal${selfInverse ? '; at 180° the sines are 0 and R is its own inverse' : ''}. That is why (R⁻¹)ᵀ = R, which the normal matrix uses.`,
      },
    ],
    key: /** @type {InverseKey} */ ({ transform: 'rotation', size, M, inverse, axis, degrees }),
  };
}

/** What a damaged exercise's verdict says: the answer is not the student's fault. */
const DAMAGED = { message: 'This exercise could not be checked: its data are damaged. Draw a new one.', error: 'The exercise\'s data are damaged.' };

/**
 * @param {InverseKey} key
 * @param {any} answer
 * @returns {import('./exercise.js').Verdict}
 */
function judge(key, answer) {
  const { size, M, inverse, transform } = key;
  if (!answer || answer.type !== 'matrix') {
    return unreadable([`This exercise takes a ${size}×${size} matrix: type its ${size * size} entries, row by row.`]);
  }
  const read = readCells(answer.cells, size);
  if (read.errors) return unreadable(read.errors);
  const typed = read.values;
  const shown = read.texts;
  const same = (/** @type {Matrix} */ m) => distance(typed, m) <= TOLERANCE;
  // A mistake is named even when typed to 2 decimals (0.71 for √2/2), unless it is too close to the
  // inverse to tell apart (M itself at 180°).
  const like = (/** @type {Matrix} */ m) => distance(typed, m) <= LOOSE_TOLERANCE && distance(m, inverse) > 4 * LOOSE_TOLERANCE;
  const rounding = (/** @type {Matrix} */ m) => (same(m) ? '' : ' (And a decimal needs 3 places: 0.866 for √3/2.)');
  const offset = key.offset ?? [];
  const factors = key.factors ?? [];
  const degrees = key.degrees ?? 0;

  if (same(inverse)) {
    const why = {
      translation: `T${triple(offset.map((x) => clean(-x)))} moves back what M moved`,
      scale: `S${triple(factors.map((x) => 1 / x))} scales each axis back by the reciprocal of M's factor`,
      rotation: `R(${degreesName(-degrees)}) = Mᵀ turns back what M turned${Math.abs(degrees) === 180 ? ' (at 180° that is M itself)' : ''}`,
    }[transform];
    return { right: true, message: `M⁻¹ = ${why}, and M·M⁻¹ = I. ${ACCURACY}` };
  }
  if (typed.every((row) => row.every((x) => Math.abs(x) <= TOLERANCE))) {
    return { right: false, message: 'That is the zero matrix: M·0 = 0, never I. The inverse undoes M.' };
  }
  const itself = {
    translation: `That is M itself: moving by ${triple(offset)} again doubles the move. The inverse moves back: T${triple(offset.map((x) => clean(-x)))}.`,
    scale: `That is M itself (and also Mᵀ: Sᵀ = S). It applies the scale ${triple(factors)} a second time; the inverse scales back by the reciprocals.`,
    rotation: `That is M itself, the rotation by the same angle ${degreesName(degrees)}: it turns further instead of back. The inverse is the rotation by ${degreesName(-degrees)}.`,
  }[transform];
  if (like(M)) return { right: false, message: itself + rounding(M) };
  // Before the mistakes below: one entry off by its sign is that, even where it also makes −M (a 90° turn's 3×3, its 1 negated).
  const flipped = signFlip(typed, inverse);
  if (flipped) {
    const [i, j] = flipped;
    return { right: false, message: `A sign error: ${cellName(i, j)} should be ${exact(inverse[i][j])}, you typed ${shown[i][j]}; ${signReason(key, i, j)}. The rest is right.` };
  }
  /** @type {Array<[Matrix, string]>} */
  const mistakes = [];
  if (transform === 'translation') {
    const reciprocal = identity(4);
    offset.forEach((x, i) => { reciprocal[i][3] = 1 / x; });
    mistakes.push(
      [transpose(M), 'That is Mᵀ, the transpose: x, y, z land in the bottom row. Transpose? Who cares! — not for a translation\'s inverse: negate the last column instead.'],
      [transpose(inverse), 'The right numbers in the wrong place: the translation part goes in the last column, not the bottom row (that is (M⁻¹)ᵀ).'],
      [reciprocal, 'That puts 1/x in the last column: reciprocals undo a scale. A translation by x is undone by −x.'],
    );
  }
  if (transform === 'scale') {
    mistakes.push([
      diagonal([...factors.map((x) => -x), 1]),
      'That is the negated scale, −x instead of 1/x: scaling by −2 flips and stretches, it does not undo a scale by 2. A scale of (1/x, 1/y, 1/z) does.',
    ]);
  }
  if (transform === 'rotation') {
    mistakes.push([scaled(M, -1), 'That is −M, every entry negated: turning back negates only the sines (R(−θ)), not the cosines or the 1.']);
  }
  for (const [matrix, message] of mistakes) {
    if (like(matrix)) return { right: false, message: message + rounding(matrix) };
  }
  if (distance(typed, inverse) < 0.01) {
    return { right: false, message: `Close, but rounded: ${offEntries(typed, shown, key).join('; ')}. Type the roots as roots (√2/2) or to 3 decimals (0.707). ${ACCURACY}` };
  }
  return { right: false, message: `Not M⁻¹: ${offEntries(typed, shown, key).join('; ')}. ${ACCURACY}` };
}

/**
 * Why an entry of M⁻¹ has the sign it has.
 * @param {InverseKey} key
 * @param {number} i
 * @param {number} j
 */
function signReason(key, i, j) {
  if (key.transform === 'translation') {
    return j === 3 && i < 3 ? 'each entry of the last column is the offset negated' : 'the rest of a translation stays the identity';
  }
  if (key.transform === 'scale') return i === 3 ? 'the 1 in the corner stays 1' : 'a scale by x is undone by 1/x, with the same sign';
  if (i === j) return 'cosines and the axis\' 1 keep their sign: cos(−θ) = cos θ';
  return 'sin(−θ) = −sin θ, so each sine changes sign once and the two stay opposite';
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
    const t = typed[i][j];
    if (Math.abs(t - x) <= TOLERANCE) return;
    let note = `${cellName(i, j)} should be ${exact(x)}, you typed ${shown[i][j]}`;
    const m = key.M[i][j];
    if (Math.abs(t - x) < 0.01) note += ' (close, but not to 3 decimals)';
    else if (key.transform === 'scale' && i === j && i < 3 && Math.abs(t + m) <= TOLERANCE) note += ' (the negated scale: undo x with 1/x)';
    else if (Math.abs(t - m) <= TOLERANCE && Math.abs(m - x) > TOLERANCE) note += ' (M\'s entry)';
    notes.push(note);
  }));
  return notes;
}

/** @type {import('./exercise.js').ExerciseKind} */
export const inverseKind = { id: 'inverse', title: 'Inverses', generate, check: guardedCheck(judge, DAMAGED) };
