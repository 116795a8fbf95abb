// Practice, "Compute N": every expected value here is computed from the exercise's displayed data
// (parsed back with parseNumber) by gl-matrix, never by the generator's own helpers.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { mat3 } from 'gl-matrix';
import { normalMatrixKind } from '../../src/practice/normal-matrix.js';
import { parseNumber } from '../../src/practice/parse.js';
import { exact } from '../../src/practice/format.js';

const SEEDS = Array.from({ length: 50 }, (_, i) => i + 1);
const { generate, check } = normalMatrixKind;

/** A displayed matrix (rows of strings) as numbers. */
function parse(rows) {
  return rows.map((row) => row.map((text) => {
    const { value, error } = parseNumber(text);
    assert.equal(error, undefined, `displayed entry "${text}" does not parse`);
    return value;
  }));
}

/** Rows → gl-matrix's column-major mat3 (float64). */
const toMat3 = (rows) => Float64Array.from({ length: 9 }, (_, i) => rows[i % 3][Math.floor(i / 3)]);
/** gl-matrix's column-major mat3 → rows. */
const fromMat3 = (m) => [0, 1, 2].map((r) => [0, 1, 2].map((c) => m[c * 3 + r]));
const mul = (...ms) => fromMat3(ms.map(toMat3).reduce((a, b) => mat3.multiply(new Float64Array(9), a, b)));
const tr = (rows) => fromMat3(mat3.transpose(new Float64Array(9), toMat3(rows)));
const inv = (rows) => fromMat3(mat3.invert(new Float64Array(9), toMat3(rows)));
const times = (rows, k) => rows.map((row) => row.map((x) => k * x));

/** Whether a = k·b for some k > 0 (exact matrices, up to float rounding). */
function isPositiveMultiple(a, b) {
  const fa = a.flat();
  const fb = b.flat();
  const i = fb.findIndex((x) => Math.abs(x) > 1e-9);
  const k = fa[i] / fb[i];
  return k > 0 && fa.every((x, j) => Math.abs(x - k * fb[j]) < 1e-9);
}

const block = (blocks, label) => blocks.find((b) => b.type === 'matrix' && b.label === label);

/** What a student sees, read back: M from the prompt, the factors from the solution, N = (M⁻¹)ᵀ by gl-matrix. */
function read(exercise) {
  const M = parse(block(exercise.prompt, 'M').rows);
  const R1 = parse(block(exercise.solution, 'R₁').rows);
  const S = parse(block(exercise.solution, 'S').rows);
  const R2 = parse(block(exercise.solution, 'R₂').rows);
  const Minv = inv(M);
  const N = tr(Minv);
  const Sinv = inv(S);
  // A similarity: MᵀM a multiple of I (every direction scaled alike), where N is a positive multiple of M.
  const MtM = mul(tr(M), M);
  const similarity = isPositiveMultiple(MtM, [[1, 0, 0], [0, 1, 0], [0, 0, 1]]);
  return { M, R1, S, R2, Minv, N, Sinv, similarity };
}

const typed = (rows, format = String) => ({ type: 'matrix', cells: rows.map((row) => row.map(format)) });
const twoDecimals = (x) => x.toFixed(2);

/**
 * The common wrong answers, in words and as matrices. `applies` says when the answer really is wrong
 * (M is right for a similarity); `says` is what the checker's message must name.
 */
const WRONG_ANSWERS = [
  { name: 'M itself', matrix: (c) => c.M, applies: (c) => !c.similarity, says: /M itself/ },
  { name: 'S not inverted: R₁·S·R₂', matrix: (c) => mul(c.R1, c.S, c.R2), applies: (c) => !c.similarity, says: /S not inverted/ },
  { name: 'M⁻¹ (the inverse without the transpose)', matrix: (c) => c.Minv, says: /That is M⁻¹ — N is its transpose/ },
  { name: 'Mᵀ (the transpose alone)', matrix: (c) => tr(c.M), says: /transpose alone/ },
  { name: 'the factors in the wrong order: R₂·S⁻¹·R₁', matrix: (c) => mul(c.R2, c.Sinv, c.R1), says: /wrong order/ },
  { name: 'the rotations inverted too: R₁ᵀ·S⁻¹·R₂ᵀ', matrix: (c) => mul(tr(c.R1), c.Sinv, tr(c.R2)), says: /rotations were inverted/ },
  { name: 'a negative multiple: −(M⁻¹)ᵀ', matrix: (c) => times(c.N, -1), says: /negative multiple/ },
  { name: 'a negative multiple: −2·(M⁻¹)ᵀ', matrix: (c) => times(c.N, -2), says: /−2·\(M⁻¹\)ᵀ, a negative multiple/ },
  { name: 'all zeros', matrix: () => [[0, 0, 0], [0, 0, 0], [0, 0, 0]], says: /all zeros/ },
];

test('Compute N: for 50 seeds M = R₁·S·R₂ is invertible, the prompt says N exists, and M⁻¹ and Mᵀ differ from N', () => {
  let uniform = 0;
  let mirrored = 0;
  let oneRotation = 0;
  for (const seed of SEEDS) {
    const exercise = generate(seed);
    const c = read(exercise);
    const det = mat3.determinant(toMat3(c.M));
    assert.ok(Math.abs(det) > 0.1, `seed ${seed}: det M = ${det}`);
    assert.match(exercise.prompt[0].text, /N exists/);
    assert.match(exercise.prompt[0].text, new RegExp(`det M = ${exact(det)} `));
    // The factors multiply to M; the rotations are rotations by multiples of 90°; S is a diagonal of friendly numbers.
    assert.ok(mul(c.R1, c.S, c.R2).flat().every((x, i) => Math.abs(x - c.M.flat()[i]) < 1e-12), `seed ${seed}: R₁·S·R₂ ≠ M`);
    for (const R of [c.R1, c.R2]) {
      assert.ok(R.flat().every((x) => [0, 1, -1].includes(x)), `seed ${seed}: a rotation by a multiple of 90° has entries 0, ±1`);
      assert.equal(mat3.determinant(toMat3(R)), 1);
      assert.ok(isPositiveMultiple(mul(tr(R), R), [[1, 0, 0], [0, 1, 0], [0, 0, 1]]));
    }
    const s = [c.S[0][0], c.S[1][1], c.S[2][2]];
    assert.ok(s.every((x) => [1, 2, 3, 1 / 2].includes(Math.abs(x))), `seed ${seed}: S = diag(${s})`);
    assert.ok(s.filter((x) => x < 0).length <= 1, 'at most one mirror');
    assert.ok(c.S.flat().filter((x) => x !== 0).length === 3, 'S is diagonal');
    if (c.similarity) uniform++;
    if (det < 0) mirrored++;
    if ([c.R1, c.R2].some((R) => isPositiveMultiple(R, [[1, 0, 0], [0, 1, 0], [0, 0, 1]]))) oneRotation++;
    // Exact small fractions on the page: no decimals in M or N.
    for (const text of block(exercise.prompt, 'M').rows.flat()) assert.doesNotMatch(text, /\./);
    assert.ok(c.N.flat().every((x) => !exact(x).includes('.')), `seed ${seed}: N has an entry that is not a small fraction`);
    // The exercise tells the formulas apart.
    assert.ok(!isPositiveMultiple(c.Minv, c.N), `seed ${seed}: M⁻¹ is a multiple of N`);
    assert.ok(!isPositiveMultiple(tr(c.M), c.N), `seed ${seed}: Mᵀ is a multiple of N`);
  }
  // Mostly non-uniform, sometimes uniform, sometimes a mirror, sometimes one rotation only.
  assert.ok(uniform >= 2 && uniform <= 20, `uniform scales: ${uniform} of 50`);
  assert.ok(mirrored >= 2, `mirrors: ${mirrored} of 50`);
  assert.ok(oneRotation >= 2 && oneRotation < 50, `one rotation only: ${oneRotation} of 50`);
});

test('seeds across 1..999999 draw an invertible M whose N tells the formulas apart', () => {
  for (let seed = 1; seed <= 999999; seed += 4999) {
    const exercise = generate(seed);
    const c = read(exercise);
    assert.ok(Math.abs(mat3.determinant(toMat3(c.M))) > 0.1, `seed ${seed}`);
    assert.ok(!isPositiveMultiple(c.Minv, c.N) && !isPositiveMultiple(tr(c.M), c.N), `seed ${seed}`);
    assert.equal(check(exercise, typed(c.N, twoDecimals)).right, true, `seed ${seed}`);
    assert.equal(check(exercise, typed(c.M)).right, c.similarity, `seed ${seed}`);
  }
});

test('the solution shows R₁, S, R₂, S⁻¹ and N = R₁·S⁻¹·R₂, which equals (M⁻¹)ᵀ', () => {
  for (const seed of SEEDS) {
    const exercise = generate(seed);
    const c = read(exercise);
    const Sinv = parse(block(exercise.solution, 'S⁻¹').rows);
    const N = parse(block(exercise.solution, 'N = R₁·S⁻¹·R₂').rows);
    assert.ok(Sinv.flat().every((x, i) => Math.abs(x - c.Sinv.flat()[i]) < 1e-12), `seed ${seed}: S⁻¹`);
    assert.ok(N.flat().every((x, i) => Math.abs(x - c.N.flat()[i]) < 1e-12), `seed ${seed}: the solution's N is not (M⁻¹)ᵀ`);
    assert.ok(mul(c.R1, c.Sinv, c.R2).flat().every((x, i) => Math.abs(x - N.flat()[i]) < 1e-12));
    assert.ok(exercise.solution.some((b) => b.type === 'text' && /\(M⁻¹\)ᵀ/.test(b.text)));
    assert.ok(exercise.hints.length >= 2 && exercise.hints.length <= 3);
    if (c.similarity) assert.ok(exercise.hints.some((h) => /uniform/.test(h)), `seed ${seed}: a hint says S is uniform`);
  }
});

test('the checker accepts N = (M⁻¹)ᵀ exactly, to 2 decimals, as fractions, and every positive multiple', () => {
  for (const seed of SEEDS) {
    const exercise = generate(seed);
    const c = read(exercise);
    const right = [
      ['N exactly', typed(c.N)],
      ['N as fractions (1/3)', typed(c.N, exact)],
      ['N to 2 decimals (0.33 for 1/3)', typed(c.N, twoDecimals)],
      ['2·N', typed(times(c.N, 2))],
      ['N/2 to 2 decimals', typed(times(c.N, 1 / 2), twoDecimals)],
      ['6·N (the fractions cleared)', typed(times(c.N, 6), twoDecimals)],
      ['the shortcut N = (M⁻¹)ᵀ', { type: 'shortcut', id: 'inverse-transpose' }],
    ];
    if (c.similarity) {
      right.push(['M itself (S is uniform)', typed(c.M)], ['the shortcut N = M (S is uniform)', { type: 'shortcut', id: 'M' }]);
    }
    for (const [name, answer] of right) {
      const verdict = check(exercise, answer);
      assert.equal(verdict.right, true, `seed ${seed}, ${name}: ${verdict.message}`);
      assert.equal(verdict.errors, undefined);
    }
    assert.match(check(exercise, typed(times(c.N, 2))).message, /^Your N is 2·\(M⁻¹\)ᵀ: the shader normalizes, so any positive multiple works/);
    assert.match(check(exercise, typed(times(c.N, 1 / 2))).message, /1\/2·\(M⁻¹\)ᵀ/);
    assert.match(check(exercise, typed(c.N, twoDecimals)).message, /0\.33 for 1\/3 is accepted/);
  }
});

test('the checker rejects the common wrong answers and names each one', () => {
  let applied = 0;
  for (const seed of SEEDS) {
    const exercise = generate(seed);
    const c = read(exercise);
    for (const wrong of WRONG_ANSWERS) {
      const matrix = wrong.matrix(c);
      // A wrong answer applies unless, for this M, it happens to be a positive multiple of N (the wrong order
      // with one rotation and a uniform scale, M for a similarity).
      if ((wrong.applies && !wrong.applies(c)) || isPositiveMultiple(matrix, c.N)) continue;
      applied++;
      for (const format of [String, twoDecimals]) {
        const verdict = check(exercise, typed(matrix, format));
        assert.equal(verdict.right, false, `seed ${seed}: ${wrong.name} was accepted`);
        assert.equal(verdict.errors, undefined);
        // The message names this mistake, or another one that here is the same matrix.
        const same = WRONG_ANSWERS.filter((w) => w === wrong || (!(w.applies && !w.applies(c)) && isPositiveMultiple(w.matrix(c), matrix)));
        assert.ok(same.some((w) => w.says.test(verdict.message)), `seed ${seed}, ${wrong.name}: "${verdict.message}"`);
      }
    }
  }
  assert.ok(applied > 50 * 6, `only ${applied} wrong answers applied`);
});

test('a sign error in one entry of N is rejected and the entry named', () => {
  for (const seed of SEEDS) {
    const exercise = generate(seed);
    const { N } = read(exercise);
    N.forEach((row, i) => row.forEach((x, j) => {
      if (x === 0) return;
      const flipped = N.map((r, a) => r.map((y, b) => (a === i && b === j ? -y : y)));
      const verdict = check(exercise, typed(flipped, exact));
      assert.equal(verdict.right, false, `seed ${seed}: sign of row ${i + 1}, column ${j + 1} flipped was accepted`);
      assert.match(verdict.message, new RegExp(`One sign is wrong: row ${i + 1}, column ${j + 1}`));
    }));
  }
});

test('an entry that is off is named, and so is 1 decimal where 2 are needed', () => {
  for (const seed of SEEDS) {
    const exercise = generate(seed);
    const { N } = read(exercise);
    const i = N.findIndex((row) => row[0] === 0);
    const off = N.map((row, r) => row.map((x, col) => (r === i && col === 0 ? 5 : x)));
    const verdict = check(exercise, typed(off));
    assert.equal(verdict.right, false);
    assert.match(verdict.message, new RegExp(`row ${i + 1}, column 1 should be 0, you typed 5`));
    assert.equal(verdict.message.match(/should be/g).length, 1, verdict.message);
    // 0.3 for 1/3 is too coarse, unless every nonzero entry is ±1/3 (then 0.3 is 0.9·N, a positive multiple).
    const sizes = new Set(N.flat().filter((x) => x !== 0).map(Math.abs));
    if (sizes.has(1 / 3) && sizes.size > 1) {
      const coarse = check(exercise, typed(N, (x) => x.toFixed(1)));
      assert.equal(coarse.right, false, `seed ${seed}: 0.3 for 1/3 was accepted`);
      assert.match(coarse.message, /should be −?1\/3, you typed [-−]?0\.3/);
    }
  }
});

test('the shortcuts are judged by the matrix they name', () => {
  for (const seed of SEEDS) {
    const exercise = generate(seed);
    const c = read(exercise);
    const verdict = (id) => check(exercise, { type: 'shortcut', id });
    assert.equal(verdict('inverse-transpose').right, true);
    assert.equal(verdict('M').right, c.similarity, `seed ${seed}: N = M is right exactly when M is a similarity`);
    assert.equal(verdict('inverse').right, false);
    assert.match(verdict('inverse').message, /N is its transpose/);
    assert.equal(verdict('transpose').right, false);
    assert.match(verdict('transpose').message, /transpose alone/);
  }
});

test('malformed answers get messages naming the cell, never an exception', () => {
  const exercise = generate(7);
  const N = read(exercise).N.map((row) => row.map(exact));
  const withCell = (text) => N.map((row, i) => row.map((x, j) => (i === 1 && j === 2 ? text : x)));
  const malformed = [
    ['an empty cell ("")', { type: 'matrix', cells: withCell('') }, /row 2, column 3 is empty/i],
    ['"abc"', { type: 'matrix', cells: withCell('abc') }, /row 2, column 3: "abc" is not a number/i],
    ['"1//2"', { type: 'matrix', cells: withCell('1//2') }, /row 2, column 3: "1\/\/2" is not a number/i],
    ['"1e309"', { type: 'matrix', cells: withCell('1e309') }, /row 2, column 3: "1e309" is too large/i],
    ['nine numbers with one missing (8 of 9 typed)', { type: 'matrix', cells: [N[0], N[1], N[2].slice(0, 2)] }, /row 3, column 3 is empty/i],
    ['a row too short', { type: 'matrix', cells: [N[0], N[1].slice(0, 1), N[2]] }, /row 2, column 2 is empty/i],
    ['a row missing', { type: 'matrix', cells: [N[0], N[1]] }, /row 3, column 1 is empty/i],
    ['a row too long', { type: 'matrix', cells: [N[0], [...N[1], '1'], N[2]] }, /row 2 has 4 entries/i],
    ['four rows', { type: 'matrix', cells: [...N, ['1', '2', '3']] }, /4 rows/],
    ['a row that is not a list', { type: 'matrix', cells: [N[0], '1 2 3', N[2]] }, /row 2 is not a list/i],
    ['no cells', { type: 'matrix' }, /no entries/i],
    ['no answer', null, /3×3 matrix/],
    ['an answer of another kind', { type: 'rgb', channels: ['1', '2', '3'], scale: 1 }, /3×3 matrix/],
    ['an unknown shortcut', { type: 'shortcut', id: 'cofactor' }, /no choice "cofactor"/],
  ];
  for (const [name, answer, says] of malformed) {
    let verdict;
    assert.doesNotThrow(() => { verdict = check(exercise, answer); }, name);
    assert.equal(verdict.right, false, name);
    assert.ok(Array.isArray(verdict.errors) && verdict.errors.length > 0, `${name}: no errors`);
    assert.ok(verdict.errors.some((e) => says.test(e)), `${name}: ${JSON.stringify(verdict.errors)}`);
    assert.match(verdict.message, /not checked/);
  }
  // Every malformed cell is named, not only the first.
  const many = check(exercise, { type: 'matrix', cells: [['', 'abc', '1'], ['1//2', '1e309', '0'], ['0', '0', '']] });
  assert.equal(many.errors.length, 5);
  // A damaged exercise (rebuilt from bad JSON) is reported, not thrown.
  assert.doesNotThrow(() => check({ ...exercise, key: {} }, typed(read(exercise).N)));
  assert.equal(check({ ...exercise, key: null }, typed(read(exercise).N)).right, false);
});

test('an exercise is plain JSON: the same seed gives the same JSON, and a rebuilt exercise gets the same verdicts', () => {
  for (const seed of [...SEEDS, 999999, 123456]) {
    const json = JSON.stringify(generate(seed));
    assert.equal(JSON.stringify(generate(seed)), json);
    const rebuilt = JSON.parse(json);
    const original = generate(seed);
    assert.equal(rebuilt.kind, 'normal-matrix');
    assert.equal(rebuilt.seed, seed);
    const c = read(original);
    for (const answer of [typed(c.N, twoDecimals), typed(c.M), typed(c.Minv), typed(times(c.N, -1)), { type: 'shortcut', id: 'M' }, { type: 'matrix', cells: [['x']] }]) {
      assert.deepEqual(check(rebuilt, answer), check(original, answer));
    }
  }
  assert.notEqual(JSON.stringify(generate(1)), JSON.stringify(generate(2)));
});
