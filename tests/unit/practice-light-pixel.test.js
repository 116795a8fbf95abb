import { test } from 'node:test';
import assert from 'node:assert/strict';
import { lightPixelFallback, lightPixelKind } from '../../src/practice/light-pixel.js';
import { parseNumber } from '../../src/practice/parse.js';
import { shade } from '../../src/lighting/equation.js';

// Every expected value here is computed by hand from the exercise's displayed numbers (parsed back with
// parseNumber), never with the generator's helpers: the lecture's equation written out once more.

const SEEDS = Array.from({ length: 50 }, (_, i) => i + 1);
const TOLERANCE = { 1: 0.01, 255: 2.5 };

/** The VectorBlock whose label starts with the symbol, parsed. */
function shown(exercise, symbol) {
  const block = exercise.prompt.find((b) => b.type === 'vector' && b.label.split(' ')[0] === symbol);
  if (!block) return undefined;
  return block.values.map((text) => {
    const { value, error } = parseNumber(text);
    assert.equal(error, undefined, `${symbol}: ${text}`);
    return value;
  });
}

/** The inputs at the pixel, as the prompt shows them. */
function inputsOf(exercise) {
  const lights = [];
  for (const [i, sub] of [[1, '₁'], [2, '₂']]) {
    const l = shown(exercise, `l̂${sub}`);
    if (!l) break;
    lights.push({ l, la: shown(exercise, `l_a,${i}`), ld: shown(exercise, `l_d,${i}`), ls: shown(exercise, `l_s,${i}`) });
  }
  return {
    p: shown(exercise, 'p_eye'), n: shown(exercise, 'n̂'), v: shown(exercise, 'v̂'), lights,
    ga: shown(exercise, 'g_a'), ma: shown(exercise, 'm_a'), md: shown(exercise, 'm_d'), ms: shown(exercise, 'm_s'),
    s: shown(exercise, 's')[0],
  };
}

const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const plus = (a, b) => a.map((x, i) => x + b[i]);
const length = (a) => Math.sqrt(dot(a, a));

/**
 * I by hand, per channel: I = g_a + Σ l_a·m_a + Σ max(l̂·n̂, 0)·l_d·m_d + Σ [l̂·n̂ > 0]·max(ĥ·n̂, 0)^s·l_s·m_s,
 * clamped; or I as a student with one of the common mistakes computes it.
 */
function byHand(x, mistake = null) {
  return [0, 1, 2].map((c) => {
    let sum = mistake === 'no-global-ambient' ? 0 : x.ga[c];
    for (const { l, la, ld, ls } of x.lights) {
      const ln = dot(l, x.n);
      const lv = plus(l, x.v);
      const hn = dot(lv, x.n) / length(lv);
      const r = x.n.map((q, i) => 2 * ln * q - l[i]);
      if (mistake !== 'no-light-ambient') sum += la[c] * x.ma[c];
      sum += (mistake === 'no-diffuse-max' ? ln : Math.max(ln, 0)) * ld[c] * x.md[c];
      const specular = {
        'unnormalized-h': ln > 0 ? Math.max(dot(lv, x.n), 0) ** x.s : 0,
        'no-gate': Math.max(hn, 0) ** x.s,
        'pow-before-clamp': hn ** x.s,
        's-as-factor': ln > 0 ? x.s * Math.max(hn, 0) : 0,
        'phong-r': ln > 0 ? Math.max(dot(r, x.v), 0) ** x.s : 0,
      }[mistake] ?? (ln > 0 ? Math.max(hn, 0) ** x.s : 0);
      sum += specular * ls[c] * x.ms[c];
    }
    return mistake === 'no-clamp' ? sum : Math.min(1, Math.max(0, sum));
  });
}

const behind = (x) => x.lights.filter(({ l }) => dot(l, x.n) <= 0);
const half = (x, l) => dot(plus(l, x.v), x.n) / length(plus(l, x.v));

/**
 * The common mistakes, each with when it can make a difference at all (`applies`), why not when it
 * cannot, and what the checker's message must say. 'wrong-scale' is the 0–255 numbers typed with the
 * 0–1 scale chosen.
 */
const COMMON_MISTAKES = [
  { id: 'unnormalized-h', says: /forgotten normalize/, applies: (x) => x.lights.some(({ l }) => dot(l, x.n) > 0 && Math.abs(length(plus(l, x.v)) - 1) > 1e-9), why: '|l̂ + v̂| = 1' },
  { id: 'no-gate', says: /gate \[l̂·n̂ > 0\] drops its specular/, applies: (x) => behind(x).some(({ l }) => half(x, l) > 0), why: 'no light behind the surface with ĥ·n̂ > 0' },
  { id: 'pow-before-clamp', says: /before the clamp/, applies: (x) => behind(x).some(({ l }) => half(x, l) < 0), why: 'no light behind the surface with ĥ·n̂ < 0' },
  { id: 'no-global-ambient', says: /global ambient/, applies: (x) => x.ga.some((g) => g > 0), why: 'g_a = 0' },
  { id: 'no-light-ambient', says: /lights' ambient/, applies: () => true },
  { id: 'no-diffuse-max', says: /without its max/, applies: (x) => behind(x).some(({ l }) => dot(l, x.n) < 0), why: 'no light behind the surface' },
  { id: 's-as-factor', says: /s as a factor/, applies: () => true },
  { id: 'no-clamp', says: /before the final clamp/, applies: (x) => byHand(x, 'no-clamp').some((c) => c > 1), why: 'no channel sums above 1' },
  { id: 'phong-r', says: /reflection vector r̂/, applies: () => true },
  { id: 'wrong-scale', says: /right numbers on the 0–255 scale.*did you mean 0–255\?/, applies: () => true },
];

const rgb = (values, scale = 1) => ({ type: 'rgb', channels: values.map((x) => (scale === 1 ? x.toFixed(2) : String(Math.round(255 * x)))), scale });
const off = (a, b) => Math.max(...a.map((x, c) => Math.abs(x - b[c])));

/** Everything the tests ask of one exercise; returns the ids of the mistakes that apply. */
function assertWellPosed(exercise) {
  const x = inputsOf(exercise);
  const seed = exercise.seed;
  // Hand-friendly unit vectors, the point facing the eye, the first light in front.
  for (const u of [x.n, x.v, ...x.lights.map((l) => l.l)]) assert.ok(Math.abs(length(u) - 1) < 1e-12, `seed ${seed}: ${u} is not unit`);
  const p = Math.sqrt(dot(x.p, x.p));
  x.p.forEach((q, i) => assert.ok(Math.abs(-q / p - x.v[i]) < 1e-12, `seed ${seed}: v̂ = normalize(−p_eye)`));
  assert.ok(dot(x.v, x.n) > 0, `seed ${seed}: the point faces the eye`);
  assert.ok(dot(x.lights[0].l, x.n) > 0, `seed ${seed}: light 1 is in front of the surface`);
  for (const { l } of x.lights) {
    const lv = plus(l, x.v);
    lv.forEach((q) => assert.ok(Math.abs(q / length(lv) * 1e4 - Math.round(q / length(lv) * 1e4)) < 1e-6, `seed ${seed}: ĥ has four decimals`));
  }
  assert.ok([2, 4, 5, 8, 10, 16, 20].includes(x.s), `seed ${seed}: s = ${x.s}`);

  // The key is the page's float64 equation at an eye-space directional light, and the equation by hand.
  const right = byHand(x);
  const scene = {
    lights: x.lights.map(({ l, la, ld, ls }) => ({ type: 'directional', positionEye: [...l, 0], ambient: la, diffuse: ld, specular: ls })),
    globalAmbient: x.ga, material: { ambient: x.ma, diffuse: x.md, specular: x.ms, shininess: x.s },
    terms: { ambient: true, diffuse: true, specular: true },
  };
  assert.deepEqual(exercise.key.rgb, Array.from(shade([0, 0, 0], x.p, x.n, scene)), `seed ${seed}: the key is shade()`);
  assert.ok(off(exercise.key.rgb, right) < 1e-12, `seed ${seed}: the key is I by hand`);

  // Right: exact, rounded to 2 decimals, whole numbers on 0–255, and with hand-rounding slack.
  const accepted = [
    { type: 'rgb', channels: right.map(String), scale: 1 },
    rgb(right),
    rgb(right, 255),
    { type: 'rgb', channels: right.map((c) => String(c + (c > 0.5 ? -0.009 : 0.009))), scale: 1 },
    { type: 'rgb', channels: right.map((c) => String(Math.round(255 * c) + (c > 0.5 ? -2 : 2))), scale: 255 },
  ];
  for (const answer of accepted) {
    const verdict = lightPixelKind.check(exercise, answer);
    assert.equal(verdict.right, true, `seed ${seed}: ${answer.channels} on ${answer.scale} should be right: ${verdict.message}`);
    assert.match(verdict.message, /±0\.01.*±2\.5/);
  }
  // One channel just outside the tolerance is wrong.
  const outside = right.map((c, i) => (i === 0 ? c + (c > 0.5 ? -0.02 : 0.02) : c));
  assert.equal(lightPixelKind.check(exercise, { type: 'rgb', channels: outside.map(String), scale: 1 }).right, false, `seed ${seed}: R off by 0.02`);

  // Each common mistake that applies is rejected, on both scales, and named.
  const applied = [];
  const answers = Object.fromEntries(COMMON_MISTAKES.map(({ id }) => [id, id === 'wrong-scale' ? right : byHand(x, id)]));
  for (const mistake of COMMON_MISTAKES) {
    if (!mistake.applies(x)) continue;
    applied.push(mistake.id);
    const wrong = answers[mistake.id];
    const typings = mistake.id === 'wrong-scale'
      ? [{ type: 'rgb', channels: wrong.map((c) => String(Math.round(255 * c))), scale: 1 }]
      : [rgb(wrong), rgb(wrong, 255)];
    for (const answer of typings) {
      const verdict = lightPixelKind.check(exercise, answer);
      assert.equal(verdict.right, false, `seed ${seed}: ${mistake.id} (${answer.channels} on ${answer.scale}) must be rejected`);
      assert.equal(verdict.errors, undefined, `seed ${seed}: ${mistake.id} is an answer, not a malformed one`);
      // Two mistakes can give the same numbers; the message names one of those that match.
      const typed = answer.channels.map(Number).map((c) => c / answer.scale);
      const matching = COMMON_MISTAKES.filter((m) => m.id === mistake.id
        || (m.id !== 'wrong-scale' && m.applies(x) && off(typed, answers[m.id]) <= TOLERANCE[answer.scale] / answer.scale));
      assert.ok(matching.some((m) => m.says.test(verdict.message)), `seed ${seed}: ${mistake.id} named: ${verdict.message}`);
    }
  }
  return applied;
}

test('light a pixel: for 50 seeds the key is the float64 equation, the right answers pass and every common mistake that applies is named', (t) => {
  const counts = Object.fromEntries(COMMON_MISTAKES.map(({ id }) => [id, []]));
  for (const seed of SEEDS) {
    const exercise = lightPixelKind.generate(seed);
    for (const id of assertWellPosed(exercise)) counts[id].push(seed);
  }
  for (const mistake of COMMON_MISTAKES) {
    const missing = SEEDS.filter((s) => !counts[mistake.id].includes(s));
    if (missing.length > 0) t.diagnostic(`${mistake.id} does not apply to seeds ${missing.join(', ')} (${mistake.why})`);
    // The draws are designed so that every mistake shows in some seeds: a light behind the surface, a sum above 1.
    assert.ok(counts[mistake.id].length >= 3, `${mistake.id} applies to only ${counts[mistake.id].length} of 50 seeds`);
  }
});

test('light a pixel: the fallback exercise is well posed too, with a light behind the surface and a sum above 1', () => {
  const applied = assertWellPosed(lightPixelFallback(3));
  for (const id of ['no-gate', 'no-diffuse-max', 'no-clamp']) assert.ok(applied.includes(id), id);
});

test('light a pixel: the exercise is plain JSON, the same for the same seed, and checks the same after a round trip', () => {
  for (const seed of [1, 2, 77, 999999]) {
    const exercise = lightPixelKind.generate(seed);
    assert.equal(JSON.stringify(lightPixelKind.generate(seed)), JSON.stringify(exercise));
    const copy = JSON.parse(JSON.stringify(exercise));
    assert.deepEqual(copy, exercise);
    const x = inputsOf(exercise);
    for (const answer of [rgb(byHand(x)), rgb(byHand(x, 's-as-factor')), rgb(byHand(x), 255), { type: 'rgb', channels: ['', '', ''], scale: 1 }]) {
      assert.deepEqual(lightPixelKind.check(copy, answer), lightPixelKind.check(exercise, answer));
    }
  }
});

test('light a pixel: the exercise says what it practises, states the equation and the tolerance, and hints from gentle to almost the answer', () => {
  const exercise = lightPixelKind.generate(5);
  assert.equal(exercise.kind, 'light-pixel');
  assert.equal(exercise.title, 'Light a pixel by hand');
  assert.match(exercise.practises, /Phong Lighting Equation/);
  assert.deepEqual(exercise.form.type, 'rgb');
  const words = exercise.prompt.filter((b) => b.type === 'text').map((b) => b.text).join(' ');
  assert.match(words, /max\(l̂_i·n̂, 0\)/);
  assert.match(words, /\[l̂_i·n̂ > 0\]·max\(ĥ_i·n̂, 0\)\^s/);
  assert.match(words, /clamped to \[0, 1\]/);
  assert.match(words, /±0\.01 \(±2\.5 on 0–255\)/);
  assert.ok(exercise.hints.length >= 2 && exercise.hints.length <= 3);
  const solution = exercise.solution.map((b) => b.label ?? b.text).join(' ');
  for (const part of ['ĥ₁', 'I_a', 'I_d', 'I_s', 'The clamp', 'I (0–255)']) assert.ok(solution.includes(part), part);
});

test('light a pixel: malformed channels get errors that name the channel, never an exception', () => {
  const exercise = lightPixelKind.generate(11);
  const cases = [
    [['', '0.5', '0.5'], /Channel R \(red\) is empty/],
    [['0.5', 'abc', '0.5'], /Channel G \(green\): "abc" is not a number/],
    [['0.5', '0.5', '1//2'], /Channel B \(blue\): "1\/\/2" is not a number/],
    [['1e309', '0.5', '0.5'], /Channel R \(red\): "1e309" is too large/],
    [['0.5', '0.5'], /Channel B \(blue\) is empty/], // two channels of three
  ];
  for (const [channels, error] of cases) {
    const verdict = lightPixelKind.check(exercise, { type: 'rgb', channels, scale: 1 });
    assert.equal(verdict.right, false);
    assert.ok(verdict.errors?.some((e) => error.test(e)), `${JSON.stringify(channels)}: ${verdict.errors}`);
    assert.equal(verdict.errors.length, 1, `${JSON.stringify(channels)}: only that channel`);
  }
  const nonsense = [
    null, undefined, 'abc', 3, [], {}, { type: 'rgb' }, { type: 'point', x: 1, y: 2 },
    { type: 'rgb', channels: ['0.5', '0.5', '0.5'] }, { type: 'rgb', channels: ['0.5', '0.5', '0.5'], scale: 100 },
    { type: 'rgb', channels: ['0.5', '0.5', '0.5', '0.5'], scale: 1 }, { type: 'rgb', channels: 'abc', scale: 1 },
    { type: 'rgb', channels: [{}, null, []], scale: 1 }, { type: 'rgb', channels: [{ toString() { throw new Error('no'); } }, '1', '1'], scale: 1 },
  ];
  for (const answer of nonsense) {
    const verdict = lightPixelKind.check(exercise, answer);
    assert.equal(verdict.right, false);
    assert.ok(verdict.errors?.length > 0 && typeof verdict.message === 'string', JSON.stringify(answer));
  }
});

test('light a pixel: numbers above 1 on the 0–1 scale ask "did you mean 0–255?", and 0–1 numbers on 0–255 the reverse', () => {
  const exercise = lightPixelKind.generate(21);
  const right = byHand(inputsOf(exercise));
  assert.match(lightPixelKind.check(exercise, { type: 'rgb', channels: right.map((c) => String(Math.round(255 * c))), scale: 1 }).message, /right numbers on the 0–255 scale.*did you mean 0–255\?/);
  assert.match(lightPixelKind.check(exercise, { ...rgb(right), scale: 255 }).message, /right numbers on the 0–1 scale.*did you mean 0–1\?/);
});
