// Practice, "Inverses": the expected inverse is gl-matrix's invert of the displayed M (parsed back with
// parseNumber), never the generator's own formula.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { mat3, mat4 } from 'gl-matrix';
import { inverseKind } from '../../src/practice/inverse.js';
import { parseNumber } from '../../src/practice/parse.js';
import { exact } from '../../src/practice/format.js';

const SEEDS = Array.from({ length: 50 }, (_, i) => i + 1);
const { generate, check } = inverseKind;

function parse(rows) {
  return rows.map((row) => row.map((text) => {
    const { value, error } = parseNumber(text);
    assert.equal(error, undefined, `displayed entry "${text}" does not parse`);
    return value;
  }));
}

const gl = (n) => (n === 3 ? mat3 : mat4);
/** Rows → gl-matrix's column-major matrix (float64), and back. */
const toGl = (rows) => Float64Array.from({ length: rows.length ** 2 }, (_, i) => rows[i % rows.length][Math.floor(i / rows.length)]);
const fromGl = (m, n) => Array.from({ length: n }, (_, r) => Array.from({ length: n }, (_, c) => m[c * n + r]));
const inv = (rows) => fromGl(gl(rows.length).invert(new Float64Array(rows.length ** 2), toGl(rows)), rows.length);
const tr = (rows) => fromGl(gl(rows.length).transpose(new Float64Array(rows.length ** 2), toGl(rows)), rows.length);
const mul = (a, b) => fromGl(gl(a.length).multiply(new Float64Array(a.length ** 2), toGl(a), toGl(b)), a.length);
const det = (rows) => gl(rows.length).determinant(toGl(rows));
const near = (a, b, tolerance = 1e-12) => a.flat().every((x, i) => Math.abs(x - b.flat()[i]) <= tolerance);
const isIdentity = (a) => near(a, a.map((row, i) => row.map((_, j) => (i === j ? 1 : 0))));
const set = (a, i, j, x) => a.map((row, r) => row.map((y, c) => (r === i && c === j ? x : y)));

const block = (blocks, label) => blocks.find((b) => b.type === 'matrix' && b.label === label);

/** What a student sees, read back, and which transform it is, judged from the numbers alone. */
function read(exercise) {
  const M = parse(block(exercise.prompt, 'M').rows);
  const n = M.length;
  const diagonal = M.every((row, i) => row.every((x, j) => i === j || x === 0));
  const translation = n === 4 && !diagonal && M.every((row, i) => row.every((x, j) => (i === j ? x === 1 : (j === 3 && i < 3) || x === 0)));
  // Orthogonal with det 1; diag(−1, −1, 1) is the rotation by 180° about z, not a scale.
  const rotation = !translation && isIdentity(mul(tr(M), M)) && Math.abs(det(M) - 1) < 1e-12;
  const scale = diagonal && !rotation && (n === 3 || M[3][3] === 1);
  const transform = translation ? 'translation' : scale ? 'scale' : rotation ? 'rotation' : 'unknown';
  return { M, n, inverse: inv(M), transform };
}

const typed = (rows, format = String) => ({ type: 'matrix', cells: rows.map((row) => row.map(format)) });
const threeDecimals = (x) => x.toFixed(3);
const twoDecimals = (x) => x.toFixed(2);
/** Roots as a student might type them: sqrt(3)/2, 1/2, -1. */
const spelled = (x) => exact(x).replace('−', '-').replace(/√(\d)/, 'sqrt($1)');

/**
 * The common wrong answers: `applies` when they really are wrong for this exercise (M itself is right
 * for a rotation by 180°, the transpose for every rotation); `says` is what the message must name.
 */
const WRONG_ANSWERS = [
  { name: 'M itself', matrix: (c) => c.M, applies: (c) => c.transform !== 'rotation', says: /That is M itself/ },
  { name: 'the rotation by the same angle (M itself)', matrix: (c) => c.M, applies: (c) => c.transform === 'rotation', says: /rotation by the same angle/ },
  { name: 'Mᵀ for a translation ("Transpose? Who cares!")', matrix: (c) => tr(c.M), applies: (c) => c.transform === 'translation', says: /Transpose\? Who cares!/ },
  { name: 'Mᵀ for a scale (Sᵀ = S: M itself)', matrix: (c) => tr(c.M), applies: (c) => c.transform === 'scale', says: /Sᵀ = S/ },
  { name: 'the translation part in the bottom row', matrix: (c) => tr(c.inverse), applies: (c) => c.transform === 'translation', says: /bottom row/ },
  {
    name: 'reciprocals in the translation column',
    matrix: (c) => c.M.map((row, i) => row.map((x, j) => (j === 3 && i < 3 ? 1 / x : x))),
    applies: (c) => c.transform === 'translation',
    says: /1\/x/,
  },
  { name: 'the negated scale (−x instead of 1/x)', matrix: (c) => c.M.map((row, i) => row.map((x, j) => (i === j && i < 3 ? -x : x))), applies: (c) => c.transform === 'scale', says: /negated scale/ },
  {
    name: '−M, every entry negated',
    matrix: (c) => c.M.map((row) => row.map((x) => -x)),
    // For a 90° turn's 3×3, −M is M⁻¹ with its 1 negated: the sign-error test covers that one.
    applies: (c) => c.transform === 'rotation' && c.M.flat().filter((x, i) => Math.abs(-x - c.inverse.flat()[i]) > 1e-9).length > 1,
    says: /−M, every entry negated/,
  },
  { name: 'the zero matrix', matrix: (c) => c.M.map((row) => row.map(() => 0)), applies: () => true, says: /zero matrix/ },
];

test('Inverses: for 50 seeds M is an invertible translation, scale or rotation with exact entries', () => {
  const seen = new Set();
  const angles = new Set(); // (cos θ, a sine) pairs
  for (const seed of SEEDS) {
    const exercise = generate(seed);
    const c = read(exercise);
    assert.notEqual(c.transform, 'unknown', `seed ${seed}: M is none of the three`);
    seen.add(c.transform === 'rotation' ? `rotation ${c.n}×${c.n}` : c.transform);
    assert.ok(Math.abs(det(c.M)) > 1e-3, `seed ${seed}: det M = ${det(c.M)}`);
    assert.equal(exercise.form.type, 'matrix');
    assert.equal(exercise.form.size, c.n);
    assert.equal(exercise.form.shortcuts, undefined);
    assert.match(exercise.prompt[0].text, /Type M⁻¹/);
    assert.match(exercise.prompt[0].text, new RegExp(c.transform));
    // Exact on the page: no decimals.
    for (const text of block(exercise.prompt, 'M').rows.flat()) assert.doesNotMatch(text, /\./, `seed ${seed}`);
    if (c.transform === 'translation') {
      const offset = c.M.slice(0, 3).map((row) => row[3]);
      assert.ok(offset.every((x) => Number.isInteger(x) && x !== 0 && Math.abs(x) <= 5), `seed ${seed}: T(${offset})`);
      assert.ok(offset.some((x) => x < 0), `seed ${seed}: some offset is negative`);
      assert.equal(exercise.practises, 'Matrix Inverses (a translation\'s inverse)');
    }
    if (c.transform === 'scale') {
      const factors = [0, 1, 2].map((i) => c.M[i][i]);
      assert.ok(factors.every((x) => [2, 1 / 2, 3, -1, 4, 1 / 3, 1 / 4, -2].includes(x)), `seed ${seed}: S(${factors})`);
      assert.ok(factors.some((x) => Math.abs(x) !== 1), 'not its own inverse');
      assert.equal(exercise.practises, 'Example: Scale Matrix Inverse');
    }
    if (c.transform === 'rotation') {
      // cos θ on the diagonal: θ is one of the lecture-friendly angles.
      const cos = c.M.flat().filter((x, i) => i % (c.n + 1) === 0).find((x) => x !== 1) ?? 1;
      const cosines = [1, Math.sqrt(3) / 2, Math.SQRT1_2, 1 / 2, 0, -1 / 2, -Math.SQRT1_2, -Math.sqrt(3) / 2, -1];
      assert.ok(cosines.some((v) => Math.abs(cos - v) < 1e-12), `seed ${seed}: cos θ = ${cos}`);
      angles.add(`${exact(cos)} ${exact(c.M.flat().find((x) => x !== 0 && x !== 1 && x !== cos) ?? 0)}`);
      assert.equal(exercise.practises, 'Example: Rotation Matrix Inverse');
    }
  }
  assert.deepEqual([...seen].sort(), ['rotation 3×3', 'rotation 4×4', 'scale', 'translation']);
  // Several angles, and some with roots (30°, 45°, 60°…), not only multiples of 90°.
  assert.ok(angles.size >= 4, `rotations: ${[...angles]}`);
  assert.ok([...angles].some((a) => a.includes('√')), `rotations: ${[...angles]}`);
});

test('the solution shows M⁻¹ and M·M⁻¹ = I, and for a rotation R⁻¹ = R(−θ) = Rᵀ', () => {
  for (const seed of SEEDS) {
    const exercise = generate(seed);
    const c = read(exercise);
    assert.ok(near(parse(block(exercise.solution, 'M⁻¹').rows), c.inverse), `seed ${seed}: the solution's M⁻¹`);
    assert.ok(isIdentity(parse(block(exercise.solution, 'M·M⁻¹').rows)), `seed ${seed}: M·M⁻¹ is not I`);
    const text = exercise.solution.filter((b) => b.type === 'text').map((b) => b.text).join(' ');
    if (c.transform === 'rotation') assert.match(text, /R⁻¹ = R\(−θ\) = Rᵀ/);
    if (c.transform === 'translation') assert.match(text, /Transpose\? Who cares!/);
    if (c.transform === 'scale') assert.match(text, /Sᵀ = S/);
    assert.ok(exercise.hints.length >= 2 && exercise.hints.length <= 3);
  }
});

test('the checker accepts M⁻¹ exactly, as roots and fractions, to 3 decimals, and Mᵀ for a rotation', () => {
  for (const seed of SEEDS) {
    const exercise = generate(seed);
    const c = read(exercise);
    const right = [
      ['M⁻¹ exactly', typed(c.inverse)],
      ['M⁻¹ as the page prints it (√3/2, 1/2, −1)', typed(c.inverse, exact)],
      ['M⁻¹ spelled sqrt(3)/2 and -1', typed(c.inverse, spelled)],
      ['M⁻¹ to 3 decimals (0.866 for √3/2)', typed(c.inverse, threeDecimals)],
    ];
    if (c.transform === 'rotation') right.push(['Mᵀ (a rotation\'s transpose is its inverse)', typed(tr(c.M), exact)]);
    for (const [name, answer] of right) {
      const verdict = check(exercise, answer);
      assert.equal(verdict.right, true, `seed ${seed}, ${name}: ${verdict.message}`);
      assert.equal(verdict.errors, undefined);
      assert.match(verdict.message, /Checked exactly/);
    }
    // The right message names the inverse: T(−x, −y, −z), S(1/x, 1/y, 1/z), R(−θ).
    const message = check(exercise, typed(c.inverse)).message;
    if (c.transform === 'translation') assert.match(message, new RegExp(`T\\(${c.inverse.slice(0, 3).map((row) => exact(row[3])).join(', ')}\\)`));
    if (c.transform === 'scale') assert.ok(message.includes(`S(${[0, 1, 2].map((i) => exact(c.inverse[i][i])).join(', ')})`), message);
    if (c.transform === 'rotation') assert.match(message, /R\(−?\d+°\) = Mᵀ/);
  }
});

test('the checker rejects the common wrong answers and names each one', () => {
  let applied = 0;
  for (const seed of SEEDS) {
    const exercise = generate(seed);
    const c = read(exercise);
    for (const wrong of WRONG_ANSWERS) {
      const matrix = wrong.matrix(c);
      // M itself is right for a rotation by 180°: not a wrong answer there.
      if (!wrong.applies(c) || near(matrix, c.inverse, 1e-9)) continue;
      applied++;
      const verdict = check(exercise, typed(matrix, exact));
      assert.equal(verdict.right, false, `seed ${seed}: ${wrong.name} was accepted`);
      assert.equal(verdict.errors, undefined);
      // The message names this mistake, or another one that here is the same matrix (1/x = x for an offset of ±1).
      const same = WRONG_ANSWERS.filter((w) => w === wrong || (w.applies(c) && near(w.matrix(c), matrix, 1e-9)));
      assert.ok(same.some((w) => w.says.test(verdict.message)), `seed ${seed}, ${wrong.name}: "${verdict.message}"`);
      // Typed to 2 decimals (0.71 for √2/2), the mistake is still recognised, with a word on the rounding.
      const rounded = check(exercise, typed(matrix, twoDecimals));
      assert.equal(rounded.right, false);
      assert.ok(same.some((w) => w.says.test(rounded.message)), `seed ${seed}, ${wrong.name} to 2 decimals: "${rounded.message}"`);
    }
  }
  assert.ok(applied >= 50 * 2, `only ${applied} wrong answers applied`);
});

test('a sign error in one entry of M⁻¹ is rejected and the entry named', () => {
  for (const seed of SEEDS) {
    const exercise = generate(seed);
    const { inverse } = read(exercise);
    inverse.forEach((row, i) => row.forEach((x, j) => {
      if (Math.abs(x) < 1e-12) return;
      const verdict = check(exercise, typed(set(inverse, i, j, -x), exact));
      assert.equal(verdict.right, false, `seed ${seed}: row ${i + 1}, column ${j + 1} negated was accepted`);
      assert.match(verdict.message, new RegExp(`A sign error: row ${i + 1}, column ${j + 1} should be ${exact(x)}`));
    }));
  }
});

test('2 decimals are not exact enough where M⁻¹ has a root or a third; a wrong entry is named', () => {
  let coarse = 0;
  for (const seed of SEEDS) {
    const exercise = generate(seed);
    const { inverse } = read(exercise);
    if (inverse.flat().some((x) => Math.abs(x - Number(x.toFixed(2))) > 0.001)) {
      coarse++;
      const verdict = check(exercise, typed(inverse, twoDecimals));
      assert.equal(verdict.right, false, `seed ${seed}: 2 decimals were accepted`);
      assert.match(verdict.message, /Close, but rounded: .*not to 3 decimals/);
      assert.match(verdict.message, /0\.866 for √3\/2 is accepted/);
    }
    const off = set(inverse, 0, 1, inverse[0][1] + 5);
    const verdict = check(exercise, typed(off));
    assert.equal(verdict.right, false);
    assert.match(verdict.message, new RegExp(`row 1, column 2 should be ${exact(inverse[0][1])}`));
  }
  assert.ok(coarse >= 5, `only ${coarse} seeds have roots or thirds`);
});

test('seeds across 1..999999 draw an invertible M whose solution multiplies to I', () => {
  for (let seed = 1; seed <= 999999; seed += 4999) {
    const exercise = generate(seed);
    const c = read(exercise);
    assert.notEqual(c.transform, 'unknown', `seed ${seed}`);
    assert.ok(Math.abs(det(c.M)) > 1e-3, `seed ${seed}: det M = ${det(c.M)}`);
    assert.ok(isIdentity(mul(c.M, parse(block(exercise.solution, 'M⁻¹').rows))), `seed ${seed}`);
    assert.equal(check(exercise, typed(c.inverse, exact)).right, true, `seed ${seed}`);
  }
});

test('malformed answers get messages naming the cell, never an exception', () => {
  // One of each size: a 4×4 (translation or scale) and a 3×3 rotation.
  const four = SEEDS.map(generate).find((e) => e.form.size === 4);
  const three = SEEDS.map(generate).find((e) => e.form.size === 3);
  for (const exercise of [four, three]) {
    const n = exercise.form.size;
    const right = read(exercise).inverse.map((row) => row.map(exact));
    const withCell = (text) => right.map((row, i) => row.map((x, j) => (i === 1 && j === 2 ? text : x)));
    const half = right.map((row, i) => row.map((x, j) => ((i * n + j) % 2 === 0 ? x : '')));
    const malformed = [
      ['an empty cell ("")', { type: 'matrix', cells: withCell('') }, /row 2, column 3 is empty/i],
      ['"abc"', { type: 'matrix', cells: withCell('abc') }, /row 2, column 3: "abc" is not a number/i],
      ['"1//2"', { type: 'matrix', cells: withCell('1//2') }, /row 2, column 3: "1\/\/2" is not a number/i],
      ['"1e309"', { type: 'matrix', cells: withCell('1e309') }, /row 2, column 3: "1e309" is too large/i],
      [`${n * n / 2 | 0} of ${n * n} typed`, { type: 'matrix', cells: half }, /row 1, column 2 is empty/i],
      ['a row too short', { type: 'matrix', cells: right.map((row, i) => (i === 1 ? row.slice(0, 2) : row)) }, /row 2, column 3 is empty/i],
      ['a row missing', { type: 'matrix', cells: right.slice(0, n - 1) }, new RegExp(`row ${n}, column 1 is empty`, 'i')],
      ['a row too long', { type: 'matrix', cells: right.map((row, i) => (i === 0 ? [...row, '0'] : row)) }, new RegExp(`row 1 has ${n + 1} entries`, 'i')],
      ['no cells', { type: 'matrix', cells: 'identity' }, /no entries/i],
      ['no answer', undefined, new RegExp(`${n}×${n} matrix`)],
      ['a shortcut (this form has none)', { type: 'shortcut', id: 'inverse' }, new RegExp(`${n}×${n} matrix`)],
    ];
    for (const [name, answer, says] of malformed) {
      let verdict;
      assert.doesNotThrow(() => { verdict = check(exercise, answer); }, name);
      assert.equal(verdict.right, false, name);
      assert.ok(Array.isArray(verdict.errors) && verdict.errors.length > 0, `${name}: no errors`);
      assert.ok(verdict.errors.some((e) => says.test(e)), `${name}: ${JSON.stringify(verdict.errors)}`);
      assert.match(verdict.message, /not checked/);
    }
    assert.equal(check(exercise, { type: 'matrix', cells: half }).errors.length, Math.floor(n * n / 2));
    assert.doesNotThrow(() => check({ ...exercise, key: {} }, typed(read(exercise).inverse)));
    assert.equal(check({ ...exercise, key: null }, typed(read(exercise).inverse)).right, false);
  }
});

test('an exercise is plain JSON: the same seed gives the same JSON, and a rebuilt exercise gets the same verdicts', () => {
  for (const seed of [...SEEDS, 999999, 123456]) {
    const json = JSON.stringify(generate(seed));
    assert.equal(JSON.stringify(generate(seed)), json);
    const rebuilt = JSON.parse(json);
    const original = generate(seed);
    const c = read(original);
    for (const answer of [typed(c.inverse, threeDecimals), typed(c.M), typed(tr(c.M)), typed(c.inverse, twoDecimals), { type: 'matrix', cells: [['1']] }]) {
      assert.deepEqual(check(rebuilt, answer), check(original, answer));
    }
  }
  assert.notEqual(JSON.stringify(generate(1)), JSON.stringify(generate(2)));
});
