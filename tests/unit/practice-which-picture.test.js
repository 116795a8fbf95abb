import { test } from 'node:test';
import assert from 'node:assert/strict';
import { mat3, mat4 } from 'gl-matrix';
import { fallbackExercise, whichPictureKind } from '../../src/practice/which-picture.js';
import { pictureScene, renderPicture } from '../../src/practice/pictures.js';
import { parseNumber } from '../../src/practice/parse.js';
import { validate } from '../../src/scene/state.js';
import { normalErrorColor } from '../../src/lighting/normal-error.js';
import { to8bit } from '../../src/reference/rasterizer.js';

// 50 seeds: 1 to 40, and ten whose first draw the generator throws away (found once by hand), so that
// the tests see the draws its retries guard against: pictures too alike (153, 155, 160, 209, 319) and
// an object cut by the picture's border (96, 161, 236, 280, 321).
const SEEDS = [...Array.from({ length: 40 }, (_, i) => i + 1), 153, 155, 160, 209, 319, 96, 161, 236, 280, 321];

/**
 * "Visibly different", as this test defines it: at least SHARE of the object's pixels differ by more
 * than LEVELS (of 255) in some channel.
 */
const LEVELS = 32;
const SHARE = 0.1;
/** The object covers at least this share of the picture and none of its border pixels. */
const COVERAGE = 0.1;

/** The wrong pictures a student may pick, and the mistake the checker's message must name for each. */
const WRONG_PICTURES = {
  naive: /with M itself/, // normals transformed by M: tilted toward the stretch
  object: /object's normals as if they were eye-space ones/, // never transformed: the lighting turns with the object
  unsigned: /without the sign of det M/, // a mirror's N without its sign: the normals point inward
};

/** Answers that are not a choice of one of the pictures: each gets errors, never an exception. */
const MALFORMED = [
  ['no answer', undefined],
  ['null', null],
  ['a number', 2],
  ['a bare string', 'a'],
  ['a list', ['a']],
  ['an empty object', {}],
  ['a choice without an id', { type: 'choice' }],
  ['a choice with an empty id', { type: 'choice', id: '' }],
  ['a choice with a number for id', { type: 'choice', id: 1 }],
  ['a choice with null for id', { type: 'choice', id: null }],
  ['an unknown picture', { type: 'choice', id: 'd' }],
  ['a matrix answer', { type: 'matrix', cells: [['1', '0', '0'], ['0', '1', '0'], ['0', '0', '1']] }],
  ['a shortcut answer', { type: 'shortcut', id: 'M' }],
  ['an rgb answer', { type: 'rgb', channels: ['1', '1', '1'], scale: 1 }],
  ['a point answer', { type: 'point', x: 10, y: 10 }],
];

const rad = (degrees) => (degrees * Math.PI) / 180;

/**
 * M, the upper-left 3×3 of MV = V·T·Rx·Ry·Rz·S·R₂, computed here with gl-matrix from the state's
 * numbers (the camera does not turn: V adds no rotation).
 */
function modelMatrix({ transform: { rotate, scale, preRotate } }) {
  const m = mat4.create();
  mat4.rotateX(m, m, rad(rotate[0]));
  mat4.rotateY(m, m, rad(rotate[1]));
  mat4.rotateZ(m, m, rad(rotate[2]));
  mat4.scale(m, m, scale);
  mat4.rotateX(m, m, rad(preRotate[0]));
  mat4.rotateY(m, m, rad(preRotate[1]));
  mat4.rotateZ(m, m, rad(preRotate[2]));
  return mat3.fromMat4(mat3.create(), m);
}

/** The share of the object's pixels where two renderings differ by more than LEVELS in a channel. */
function differing(a, b) {
  let object = 0, differ = 0;
  for (let i = 0; i < a.width * a.height; i++) {
    if (!a.coverage[i] && !b.coverage[i]) continue;
    object++;
    if ([0, 1, 2].some((c) => Math.abs(a.rgba[4 * i + c] - b.rgba[4 * i + c]) > LEVELS)) differ++;
  }
  return differ / object;
}

/** Every generated exercise and its pictures, rendered once for all the tests below. */
const cache = new Map();
function seeded(seed) {
  if (!cache.has(seed)) {
    const exercise = whichPictureKind.generate(seed);
    const images = exercise.form.options.map((o) => renderPicture(o.picture));
    cache.set(seed, { exercise, images });
  }
  return cache.get(seed);
}

test('each exercise shows two or three pictures of one scene, labelled A, B, C, exactly one lit with N', () => {
  for (const seed of SEEDS) {
    const { exercise } = seeded(seed);
    const { form, key } = exercise;
    assert.equal(form.type, 'choice');
    assert.ok(form.options.length === 2 || form.options.length === 3, `seed ${seed}: ${form.options.length} options`);
    assert.deepEqual(form.options.map((o) => o.label), ['A', 'B', 'C'].slice(0, form.options.length));
    assert.equal(new Set(form.options.map((o) => o.id)).size, form.options.length, `seed ${seed}: ids repeat`);
    const correct = form.options.filter((o) => o.picture.normals === 'correct');
    assert.equal(correct.length, 1, `seed ${seed}: ${correct.length} pictures use N`);
    assert.equal(key.right, correct[0].id);
    const normals = form.options.map((o) => o.picture.normals);
    assert.equal(new Set(normals).size, normals.length, `seed ${seed}: two pictures drawn the same way`);
    const { state } = form.options[0].picture;
    for (const { picture } of form.options) {
      assert.deepEqual(picture.state, state, `seed ${seed}: the pictures show different scenes`);
      assert.equal(picture.output, 'shaded');
      assert.ok(picture.size >= 120 && picture.size <= 240, `seed ${seed}: size ${picture.size}`);
    }
    // A valid state, as validate() leaves it; the camera does not turn (so M is the model transform's).
    const checked = validate(state, state);
    assert.deepEqual(checked.messages, [], `seed ${seed}`);
    assert.deepEqual(checked.state, state);
    assert.deepEqual([state.camera.yaw, state.camera.pitch], [0, 0]);
    assert.equal(state.lights.filter((l) => l.enabled).length, 1);
    assert.equal(state.view.split, 'none');
    // Each wrong picture is wrong for this M: M differs from N only under a non-uniform scale, the
    // unsigned N only for a mirror, and object-space normals only when M turns the object.
    const M = modelMatrix(state);
    const scales = state.transform.scale.map(Math.abs);
    if (normals.includes('naive')) assert.ok(Math.max(...scales) / Math.min(...scales) > 1.3, `seed ${seed}: M is nearly a similarity`);
    if (normals.includes('unsigned')) assert.ok(mat3.determinant(M) < 0, `seed ${seed}: a mirror's picture without a mirror`);
    if (normals.includes('object')) assert.ok(state.transform.rotate.some((a) => Math.abs(a) >= 20), `seed ${seed}: nothing turns`);
    // Nothing is NaN: the JSON holds no null, every matrix the pictures are drawn with is finite.
    assert.ok(!JSON.stringify(exercise).includes('null'), `seed ${seed}: a NaN or an undefined in the JSON`);
    for (const { picture } of form.options) {
      for (const object of pictureScene(picture).objects) {
        for (const x of [...object.modelView, ...object.normalMatrix]) assert.ok(Number.isFinite(x), `seed ${seed}: ${x}`);
      }
    }
  }
});

test('the pictures are visibly different from one another, and the object fills a good part of each', () => {
  for (const seed of SEEDS) {
    const { exercise, images } = seeded(seed);
    const { width, height, coverage } = images[0];
    let covered = 0;
    for (let y = 0; y < height; y++) {
      for (let x = 0; x < width; x++) {
        if (!coverage[y * width + x]) continue;
        covered++;
        assert.ok(x > 0 && y > 0 && x < width - 1 && y < height - 1, `seed ${seed}: the object is cut at (${x}, ${y})`);
      }
    }
    assert.ok(covered >= COVERAGE * width * height, `seed ${seed}: the object covers ${covered} pixels`);
    // A sphere is convex: its pixels make one run in every row and column, or a seam has cracked open.
    if (exercise.form.options[0].picture.state.mesh.kind === 'sphere') {
      for (let k = 0; k < width; k++) {
        const row = Array.from({ length: width }, (_, x) => coverage[k * width + x]).join('');
        const column = Array.from({ length: height }, (_, y) => coverage[y * width + k]).join('');
        for (const line of [row, column]) assert.doesNotMatch(line, /10+1/, `seed ${seed}: a crack in line ${k}`);
      }
    }
    const names = exercise.form.options.map((o) => `${o.label} (${o.picture.normals})`);
    for (let i = 0; i < images.length; i++) {
      for (let j = i + 1; j < images.length; j++) {
        const share = differing(images[i], images[j]);
        assert.ok(share >= SHARE, `seed ${seed}: ${names[i]} and ${names[j]} differ on ${(100 * share).toFixed(1)}% of the object`);
      }
    }
  }
});

test('the checker accepts the right picture and names the mistake of each wrong one', () => {
  for (const seed of SEEDS) {
    const { exercise } = seeded(seed);
    for (const option of exercise.form.options) {
      const verdict = whichPictureKind.check(exercise, { type: 'choice', id: option.id });
      assert.equal(verdict.errors, undefined, `seed ${seed}: ${verdict.errors}`);
      if (option.picture.normals === 'correct') {
        assert.equal(verdict.right, true, `seed ${seed}: the right picture ${option.label} was rejected`);
        assert.match(verdict.message, new RegExp(`^${option.label} transforms the normals with N`));
        assert.match(verdict.message, /\(M⁻¹\)ᵀ/);
      } else {
        assert.equal(verdict.right, false, `seed ${seed}: the wrong picture ${option.label} (${option.picture.normals}) was accepted`);
        assert.match(verdict.message, WRONG_PICTURES[option.picture.normals], `seed ${seed}: ${verdict.message}`);
        assert.ok(verdict.message.includes(option.label), `seed ${seed}: the message does not say which picture`);
        for (const [other, pattern] of Object.entries(WRONG_PICTURES)) {
          if (other !== option.picture.normals) assert.doesNotMatch(verdict.message, pattern, `seed ${seed}: ${option.picture.normals} explained as ${other}`);
        }
      }
    }
  }
});

test('every kind of wrong picture is drawn, the mirrors on an asymmetric mesh, and the right one moves around', () => {
  const wrong = new Set(), places = new Set();
  for (const seed of SEEDS) {
    const { exercise } = seeded(seed);
    const { options } = exercise.form;
    for (const o of options) if (o.picture.normals !== 'correct') wrong.add(o.picture.normals);
    if (options.length === 3) places.add(options.findIndex((o) => o.picture.normals === 'correct'));
    if (options.some((o) => o.picture.normals === 'unsigned')) {
      assert.ok(['letter-f', 'teapot'].includes(options[0].picture.state.mesh.kind), `seed ${seed}: a mirror on a symmetric mesh`);
    }
  }
  assert.deepEqual([...wrong].sort(), Object.keys(WRONG_PICTURES).sort());
  assert.deepEqual([...places].sort(), [0, 1, 2]);
});

test('malformed answers get a message and errors, never an exception', () => {
  for (const seed of SEEDS.slice(0, 10)) {
    const { exercise } = seeded(seed);
    for (const [name, answer] of MALFORMED) {
      const verdict = whichPictureKind.check(exercise, answer);
      assert.equal(verdict.right, false, `${name} was accepted`);
      assert.ok(Array.isArray(verdict.errors) && verdict.errors.length > 0, `${name}: no errors`);
      assert.ok(verdict.errors.every((e) => typeof e === 'string' && e.length > 0));
      assert.match(verdict.message, /Pick one of the pictures: A(, B)? or [BC]\./, name);
    }
  }
});

test('the solution shows each picture\'s normal-error view and M beside N = (M⁻¹)ᵀ with this scene\'s numbers', () => {
  for (const seed of SEEDS) {
    const { exercise } = seeded(seed);
    const pictures = exercise.solution.filter((b) => b.type === 'picture');
    assert.deepEqual(pictures.map((b) => b.picture.normals), exercise.form.options.map((o) => o.picture.normals));
    for (const block of pictures) {
      assert.equal(block.picture.output, 'normal-error');
      assert.deepEqual(block.picture.state, exercise.form.options[0].picture.state);
    }
    const texts = exercise.solution.filter((b) => b.type === 'text').map((b) => b.text).join(' ');
    assert.match(texts, /dark blue is 0°/);
    const matrices = exercise.solution.filter((b) => b.type === 'matrix');
    assert.deepEqual(matrices.map((b) => b.label), ['M', 'N = (M⁻¹)ᵀ']);
    const M = modelMatrix(exercise.form.options[0].picture.state);
    const N = mat3.transpose(mat3.create(), mat3.invert(mat3.create(), M));
    for (const [block, expected] of [[matrices[0], M], [matrices[1], N]]) {
      block.rows.forEach((row, r) => row.forEach((cell, c) => {
        const { value, error } = parseNumber(cell);
        assert.equal(error, undefined, `seed ${seed}: ${block.label} shows '${cell}'`);
        assert.ok(Math.abs(value - expected[3 * c + r]) < 6e-4, `seed ${seed}: ${block.label}[${r}][${c}] is ${cell}, not ${expected[3 * c + r]}`);
      }));
    }
    assert.ok(exercise.hints.length >= 2 && exercise.hints.length <= 3);
    assert.ok(exercise.hints.every((h) => typeof h === 'string' && h.length > 20));
  }
});

/** The angle a pixel of the normal-error view shows: the nearest colour of the ramp, to the half degree. */
const RAMP = Array.from({ length: 181 }, (_, i) => [i / 2, normalErrorColor([0, 0, 0], i / 2).map(to8bit)]);
function angleAt(image, i) {
  let best = Infinity, angle = NaN;
  for (const [degrees, color] of RAMP) {
    const d = Math.hypot(...color.map((c, k) => c - image.rgba[4 * i + k]));
    if (d < best) { best = d; angle = degrees; }
  }
  return angle;
}

test('the error view: 0° everywhere on the right picture, large angles on each wrong one', () => {
  // One seed for each kind of wrong picture (the first among the 50).
  const seeds = Object.keys(WRONG_PICTURES).map((normals) =>
    SEEDS.find((s) => seeded(s).exercise.form.options.some((o) => o.picture.normals === normals)));
  const zero = RAMP[0][1];
  for (const seed of seeds) {
    for (const block of seeded(seed).exercise.solution.filter((b) => b.type === 'picture')) {
      const image = renderPicture(block.picture);
      const angles = [];
      for (let i = 0; i < image.width * image.height; i++) {
        if (!image.coverage[i]) continue;
        if (block.picture.normals === 'correct') {
          assert.deepEqual(Array.from(image.rgba.subarray(4 * i, 4 * i + 3)), zero, `seed ${seed}: the right picture is not 0° at pixel ${i}`);
        } else {
          angles.push(angleAt(image, i));
        }
      }
      if (block.picture.normals === 'correct') continue;
      const largest = Math.max(...angles);
      assert.ok(largest >= 30, `seed ${seed}, ${block.picture.normals}: at most ${largest}°`);
      // A normal turned inward is 180° off: the whole mirror is the ramp's last colour.
      if (block.picture.normals === 'unsigned') assert.ok(angles.every((a) => a === 90), `seed ${seed}: unsigned below 90° somewhere`);
    }
  }
});

test('the same seed gives the same exercise, and the exercise survives JSON with the same verdicts', () => {
  for (const seed of [1, 2, 3, 17, 999999]) {
    const exercise = whichPictureKind.generate(seed);
    assert.equal(JSON.stringify(whichPictureKind.generate(seed)), JSON.stringify(exercise));
    const copy = JSON.parse(JSON.stringify(exercise));
    const answers = [...exercise.form.options.map((o) => ({ type: 'choice', id: o.id })), ...MALFORMED.map(([, a]) => a)];
    for (const answer of answers) assert.deepEqual(whichPictureKind.check(copy, answer), whichPictureKind.check(exercise, answer));
  }
});

test('the fixed fallback scene, for a seed whose draws are all rejected, is well posed too', () => {
  const exercise = fallbackExercise(7);
  const images = exercise.form.options.map((o) => renderPicture(o.picture));
  assert.equal(exercise.form.options.filter((o) => o.picture.normals === 'correct').length, 1);
  for (let i = 0; i < images.length; i++) {
    for (let j = i + 1; j < images.length; j++) assert.ok(differing(images[i], images[j]) >= SHARE);
  }
  const right = exercise.form.options.find((o) => o.picture.normals === 'correct');
  assert.equal(whichPictureKind.check(exercise, { type: 'choice', id: right.id }).right, true);
});

test('a label typed by hand names the same picture', () => {
  const { exercise } = seeded(1);
  for (const option of exercise.form.options) {
    assert.deepEqual(whichPictureKind.check(exercise, { type: 'choice', id: option.label }), whichPictureKind.check(exercise, { type: 'choice', id: option.id }));
  }
});

test('it practises the lecture\'s slides on transforming normals and the normal matrix', () => {
  const { exercise } = seeded(1);
  for (const title of ['Transforming Normals', 'Introducing the Normal Matrix, N']) assert.ok(exercise.practises.includes(title), title);
  assert.equal(whichPictureKind.id, 'which-picture');
  assert.equal(whichPictureKind.title, 'Which picture is right?');
});
