// The practice view's shared parts: the seeded random source, the typed-answer parser, exact numbers,
// the #practice link and the session's score. The kinds have a test file each (practice-*.test.js).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { SEED_MAX, createRandom, freshSeed } from '../../src/practice/random.js';
import { parseNumber, parseNumbers } from '../../src/practice/parse.js';
import { decimal, exact } from '../../src/practice/format.js';
import { isPracticeHash, practiceHash, readPracticeHash } from '../../src/practice/link.js';
import { readScore, recordCheck, recordShown, scoreText, summary } from '../../src/practice/score.js';

test('one seed draws one sequence; another seed another', () => {
  const draw = (seed) => { const r = createRandom(seed); return Array.from({ length: 20 }, () => r.next()); };
  assert.deepEqual(draw(1234), draw(1234));
  assert.notDeepEqual(draw(1234), draw(1235));
});

test('the source is mulberry32 as published: a change of generator would change every handed-out exercise', () => {
  // Tommy Ettinger's mulberry32, as it is usually quoted in JavaScript.
  function mulberry32(a) {
    return function () {
      let t = a += 0x6D2B79F5;
      t = Math.imul(t ^ t >>> 15, t | 1);
      t ^= t + Math.imul(t ^ t >>> 7, t | 61);
      return ((t ^ t >>> 14) >>> 0) / 4294967296;
    };
  }
  for (const seed of [1, 2, 42, 999999]) {
    const ours = createRandom(seed);
    const published = mulberry32(seed);
    for (let i = 0; i < 100; i++) assert.equal(ours.next(), published(), `seed ${seed}, draw ${i}`);
  }
});

test('the random source stays in its ranges', () => {
  const r = createRandom(7);
  for (let i = 0; i < 2000; i++) {
    const x = r.next();
    assert.ok(x >= 0 && x < 1);
    const n = r.int(-3, 3);
    assert.ok(Number.isInteger(n) && n >= -3 && n <= 3);
    assert.ok([-1, 1].includes(r.sign()));
    assert.ok(['a', 'b'].includes(r.pick(['a', 'b'])));
  }
  assert.equal(freshSeed(() => 0), 1);
  assert.equal(freshSeed(() => 0.9999999999), SEED_MAX);
});

test('typed numbers are read as a student writes them', () => {
  const cases = {
    '2': 2, '-3': -3, '+4': 4, '0.25': 0.25, '.5': 0.5, '5.': 5, '1e-3': 0.001, '2.5E+1': 25,
    '1/2': 0.5, '-3/4': -0.75, '0.5/2': 0.25, ' 1 / 3 ': 1 / 3, '−1/2': -0.5, '–2': -2, '0,25': 0.25,
    '√2': Math.SQRT2, 'sqrt(2)/2': Math.SQRT2 / 2, 'SQRT 3': Math.sqrt(3), '√3/2': Math.sqrt(3) / 2,
    '1/√2': 1 / Math.SQRT2, '-√2/2': -Math.SQRT2 / 2, '2√3': 2 * Math.sqrt(3), '0/5': 0, '-0': 0,
  };
  for (const [text, value] of Object.entries(cases)) {
    const result = parseNumber(text);
    assert.equal(result.error, undefined, text);
    assert.ok(Math.abs(result.value - value) < 1e-15, `${text} → ${result.value}`);
  }
  assert.ok(Object.is(parseNumber('-0').value, 0), 'no −0 reaches a checker');
});

test('a malformed number gets a message that names it, never an exception or a number', () => {
  const malformed = ['', '   ', 'abc', '1//2', '1/', '/2', '√', 'sqrt()', '1e309', '-1e309', '1/0', '2 3', '1.2.3',
    '--1', '0x10', 'Infinity', 'NaN', '½', '1/2/3', '3,5,1', 'e', '1e', '(1/2)', '1/(2', null, undefined, 12];
  for (const text of malformed) {
    const result = parseNumber(/** @type {any} */ (text), 'row 2, column 3');
    if (text === 12) { assert.equal(result.value, 12); continue; } // a number passed as one reads as itself
    assert.equal(result.value, undefined, `${text} read as ${result.value}`);
    assert.match(result.error, /^Row 2, column 3/, String(text));
  }
  assert.match(parseNumber('').error, /is empty/);
  assert.match(parseNumber('1e309').error, /too large/);
  assert.match(parseNumber('1/0').error, /divides by zero/);
  assert.match(parseNumber('abc').error, /"abc" is not a number; type a decimal such as 0\.25, a fraction such as 1\/4/);
  assert.match(parseNumber('x'.repeat(100)).error, /"x{24}…"/, 'a long answer is cut in the message');
});

test('several numbers: every malformed one is named, or all the values', () => {
  assert.deepEqual(parseNumbers(['1', '1/2', '-√2'], ['a', 'b', 'c']).values, [1, 0.5, -Math.SQRT2]);
  const bad = parseNumbers(['1', '', 'x'], ['row 1, column 1', 'row 1, column 2', 'row 1, column 3']);
  assert.equal(bad.values, undefined);
  assert.equal(bad.errors.length, 2);
  assert.match(bad.errors[0], /^Row 1, column 2 is empty/);
  assert.match(bad.errors[1], /^Row 1, column 3: "x"/);
});

test('exact() prints what the lecture would write', () => {
  const cases = [[2, '2'], [-1, '−1'], [0.5, '1/2'], [-1 / 3, '−1/3'], [Math.SQRT1_2, '√2/2'], [-Math.sqrt(3) / 2, '−√3/2'],
    [2 / Math.sqrt(3), '2√3/3'], [Math.SQRT2, '√2'], [-0, '0'], [1e-12, '0'], [-0.0004, '0'], [0.1234, '0.123'], [1.5, '3/2']];
  for (const [x, text] of cases) assert.equal(exact(x), text, String(x));
  // Whatever exact() prints, parseNumber reads back as the same number (to display precision).
  for (const x of [0.5, -1 / 3, Math.SQRT1_2, -Math.sqrt(3) / 2, 2 / Math.sqrt(3), 7, -2.25]) {
    assert.ok(Math.abs(parseNumber(exact(x)).value - x) < 1e-12, exact(x));
  }
  assert.equal(decimal(-0.12345), '−0.123');
  assert.equal(decimal(-0.0001), '0');
});

const KINDS = ['normal-matrix', 'which-picture', 'inverse'];

test('a practice link names one exercise: its kind and seed', () => {
  assert.equal(practiceHash('inverse', 42), '#practice=inverse&seed=42');
  assert.deepEqual(readPracticeHash('#practice=inverse&seed=42', KINDS), { kind: 'inverse', seed: 42, messages: [] });
  assert.deepEqual(readPracticeHash('#practice', KINDS), { kind: 'normal-matrix', seed: null, messages: [] });
  assert.deepEqual(readPracticeHash('practice=which-picture', KINDS), { kind: 'which-picture', seed: null, messages: [] });
  for (const hash of ['#practice', '#practice=x', 'practice&seed=1', '#practice=']) assert.ok(isPracticeHash(hash), hash);
  for (const hash of ['', '#', '#preset=lecture', '#practices', '#state={}&practice=1']) assert.ok(!isPracticeHash(hash), hash);
});

test('a bad practice link gets a message and a sane exercise', () => {
  const read = (hash) => readPracticeHash(hash, KINDS);
  const cases = {
    '#practice=nope&seed=3': [/no exercise kind "nope"; opened 'normal-matrix'/, 'normal-matrix', 3],
    '#practice=inverse&seed=abc': [/seed "abc" is not a whole number from 1 to 999999/, 'inverse', null],
    '#practice=inverse&seed=0': [/seed "0"/, 'inverse', null],
    '#practice=inverse&seed=1000000': [/seed "1000000"/, 'inverse', null],
    '#practice=inverse&seed=-1': [/seed "-1"/, 'inverse', null],
    '#practice=inverse&seed=1.5': [/seed "1.5"/, 'inverse', null],
    '#practice=inverse&seed=': [/seed ""/, 'inverse', null],
    '#practice=inverse&seed=2&seed=3': [/'seed' is given twice; used the first/, 'inverse', 2],
    '#practice=inverse&colour=red&seed=2': [/unknown parameter 'colour' ignored/, 'inverse', 2],
    '#practice=%E0%A4%A&seed=2': [/could not be read/, 'normal-matrix', 2],
  };
  for (const [hash, [message, kind, seed]] of Object.entries(cases)) {
    const result = read(hash);
    assert.equal(result.messages.length, 1, `${hash}: ${result.messages}`);
    assert.match(result.messages[0], message, hash);
    assert.equal(result.kind, kind, hash);
    assert.equal(result.seed, seed, hash);
  }
});

test('the score counts an exercise once: right, on which try, or shown', () => {
  let score = {};
  score = recordCheck(score, 'inverse&1', true); // right at once
  score = recordCheck(score, 'inverse&2', false);
  score = recordCheck(score, 'inverse&2', true); // right on the second try
  score = recordCheck(score, 'inverse&2', false); // after right: not counted
  score = recordCheck(score, 'inverse&3', false);
  score = recordShown(score, 'inverse&3'); // gave up
  score = recordCheck(score, 'inverse&3', true); // after the answer was shown: not counted
  score = recordShown(score, 'inverse&4'); // shown without a try
  score = recordShown(score, 'inverse&1'); // shown after a right answer: still right
  assert.deepEqual(score['inverse&1'], { tries: 1, right: true, shown: false });
  assert.deepEqual(score['inverse&2'], { tries: 2, right: true, shown: false });
  assert.deepEqual(score['inverse&3'], { tries: 1, right: false, shown: true });
  assert.deepEqual(score['inverse&4'], { tries: 0, right: false, shown: true });
  assert.deepEqual(summary(score), { tried: 4, right: 2, firstTry: 1 });
  assert.equal(scoreText(summary(score)), 'This session: 2 of 4 exercises right, 1 on the first try.');
  assert.equal(scoreText(summary({})), 'No exercise tried yet in this session.');
  assert.deepEqual(readScore(JSON.stringify(score)), score, 'the stored score reads back');
});

test('a stored score that is not a score is dropped, never trusted', () => {
  for (const text of [null, '', 'x', '[]', '1', 'null', '{"a": 1}']) assert.deepEqual(readScore(text), {}, String(text));
  const mixed = readScore(JSON.stringify({
    'inverse&1': { tries: 1, right: true, shown: false },
    'inverse&2': { tries: -1, right: true, shown: false },
    'inverse&3': { tries: 1, right: 'yes', shown: false },
    '<img>&4': { tries: 1, right: true, shown: false },
    'inverse&5': { tries: 1.5, right: true, shown: false },
  }));
  assert.deepEqual(Object.keys(mixed), ['inverse&1']);
});
