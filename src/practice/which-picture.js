// Practice, "Which picture is right?": one scene drawn two or three ways — its normals transformed by
// N = (M⁻¹)ᵀ, by M itself, not at all, or (for a mirror) by N without the sign of det M — and the student
// picks the one lit correctly. The generator draws the pictures with the float64 reference renderer, as
// the page does, and draws the scene again when two of them look alike: the right one must be the only
// right one, and visibly so.
import { mat3 } from 'gl-matrix';
import { createRandom } from './random.js';
import { decimal, exact, numberList } from './format.js';
import { t } from '../i18n/i18n.js';
import { guardedCheck } from './check.js';
import { pictureScene, renderPicture } from './pictures.js';
import { presetState } from '../scene/presets.js';
import { validate } from '../scene/state.js';

/**
 * @typedef {import('./exercise.js').Exercise} Exercise
 * @typedef {import('./exercise.js').Answer} Answer
 * @typedef {import('./exercise.js').Verdict} Verdict
 * @typedef {import('./exercise.js').Block} Block
 * @typedef {import('./exercise.js').PictureSpec} PictureSpec
 * @typedef {PictureSpec['normals']} Normals
 * @typedef {import('../scene/state.js').State} State
 * @typedef {[number, number, number]} Vec3
 *
 * What the checker needs: the right option, and each option's normals and explanation.
 * @typedef {{right: string, normals: Record<string, Normals>, explanations: Record<string, string>}} WhichPictureKey
 *
 * One drawn scene, before it is checked.
 * @typedef {object} Draw
 * @property {'stretch'|'turn'|'mirror'} point what the scene shows: a non-uniform scale, a turn, a mirror
 * @property {string} mesh
 * @property {Vec3} scale
 * @property {Vec3} rotate
 * @property {Vec3} light the direction toward the directional light (world = eye: the camera does not turn)
 * @property {number} distance the camera's
 * @property {Exclude<Normals, 'correct'>[]} wrong the wrong pictures' normals, one or two
 */

/** The picture's width and height: big enough to see a highlight, small enough for three side by side. */
export const PICTURE_SIZE = 160;

/**
 * Two pictures are visibly different when at least this share of the object's pixels differ by more
 * than this many levels (of 255) in some channel. The generator asks for GENERATOR_SHARE, a little
 * more, so that no last-digit difference between JavaScript engines can bring a pair below the line.
 */
const VISIBLE = Object.freeze({ levels: 32, share: 0.1 });
const GENERATOR_SHARE = 0.12;

/** The object covers at least this share of the picture, and never its border (it is seen whole). */
const MIN_COVERAGE = 0.12;

const LABELS = ['A', 'B', 'C'];
const MAX_ATTEMPTS = 12;


/** A draw that is well posed (the tests check it): the lecture's stretched sphere, lit from the upper left. */
const FALLBACK = /** @type {Draw} */ ({
  point: 'stretch', mesh: 'sphere', scale: [1.5, 0.6, 1], rotate: [0, 0, 30],
  light: [-2, 1, 2], distance: 4, wrong: ['naive', 'object'],
});

/**
 * One scene, drawn from the random stream. The camera's distance is chosen for each mesh and scale
 * so that the object fills a good part of the picture and stays whole at any of the turns drawn.
 * @param {import('./random.js').Random} random
 * @returns {Draw}
 */
function drawScene(random) {
  const point = random.pick(/** @type {const} */ (['stretch', 'stretch', 'turn', 'mirror']));
  // From a side and in front: the lit side is in sight, and off the line of sight, so it is clear where it is.
  const light = /** @type {Vec3} */ ([random.sign() * random.int(1, 2), random.pick([-1, 0, 1, 1, 2]), random.pick([2, 2, 3])]);
  const three = random.next() < 0.7;
  if (point === 'stretch') {
    const mesh = random.pick(['sphere', 'sphere', 'torus', 'teapot']);
    // One axis of the picture stretched, the other squashed: M and N lean the normals apart the most.
    const long = random.pick([1.5, 1.6]), short = random.pick([0.5, 0.6, 0.7]);
    // The teapot, wide and low, is always stretched upright: stretched sideways it would leave the picture.
    const scale = /** @type {Vec3} */ (mesh !== 'teapot' && random.next() < 0.5 ? [long, short, 1] : [short, long, 1]);
    // Never 45° about z: the sphere's seam would lie on a diagonal of pixel centres and show as a crack.
    const turn = random.sign() * random.pick([20, 30, 40]);
    const rotate = /** @type {Vec3} */ ([random.pick([0, -20, 20, -30]), random.pick([0, -20, 20]), turn]);
    if (mesh === 'torus') rotate[0] = random.pick([-50, -40, 40]); // seen from above or below, not flat on
    return { point, mesh, scale, rotate, light, distance: mesh === 'teapot' ? 3 : 4, wrong: three ? ['naive', 'object'] : ['naive'] };
  }
  if (point === 'turn') {
    const mesh = random.pick(['torus', 'teapot', 'sphere']);
    // A big turn, so that normals left in object space point far from where they should; the teapot
    // turns about its upright axis and the torus never shows its edge, so each is easy to recognise.
    /** @type {Vec3} */ let rotate;
    if (mesh === 'teapot') rotate = [random.pick([-20, 0, 20]), random.sign() * random.pick([50, 70, 90]), 0];
    else if (mesh === 'torus') rotate = [random.sign() * random.pick([40, 50]), random.sign() * random.pick([0, 20, 30]), random.pick([0, 30, -30])];
    else rotate = [random.sign() * random.pick([30, 50]), random.sign() * random.pick([30, 50]), random.pick([0, 20, -20])];
    // A sphere is always stretched too (turned alone it would look the same); the others sometimes.
    const stretched = mesh === 'sphere' || random.next() < 0.5;
    const stretches = mesh === 'teapot' ? [[0.7, 1.5, 1], [1, 1.5, 0.6]] : [[1.5, 0.7, 1], [0.7, 1.5, 1], [1.4, 1, 0.6]];
    const scale = /** @type {Vec3} */ (stretched ? random.pick(stretches) : [1, 1, 1]);
    const distance = mesh === 'teapot' ? 3 : mesh === 'sphere' || stretched ? 4 : 3.5;
    return { point, mesh, scale, rotate, light, distance, wrong: three && stretched ? ['object', 'naive'] : ['object'] };
  }
  const mesh = random.pick(['letter-f', 'letter-f', 'teapot']);
  // A mirror in x (the letter reads backwards) or in y (upside down), seen a little from the side. A
  // mirror alone is a similarity, N = M: M is no wrong answer here, object-space normals are.
  const scale = /** @type {Vec3} */ (random.next() < 0.6 ? [-1, 1, 1] : [1, -1, 1]);
  const rotate = /** @type {Vec3} */ ([random.pick([-25, -15, 15]), random.sign() * random.pick([20, 30, 40]), 0]);
  return { point, mesh, scale, rotate, light, distance: 3, wrong: three ? ['unsigned', 'object'] : ['unsigned'] };
}

/**
 * The draw's state: the lecture's scene with this mesh, transform, camera and light.
 * @param {Draw} draw
 * @returns {State}
 */
function stateOf(draw) {
  const patch = {
    mesh: { kind: draw.mesh, segments: 48 },
    transform: { scale: draw.scale, rotate: draw.rotate },
    camera: { distance: draw.distance },
    lights: [{ type: 'directional', position: draw.light }],
  };
  return /** @type {State} */ (validate(patch, presetState('lecture')).state);
}

/**
 * @param {State} state
 * @param {Normals} normals
 * @param {'shaded'|'normal-error'} [output]
 * @returns {PictureSpec}
 */
const spec = (state, normals, output = 'shaded') => ({ state, size: PICTURE_SIZE, normals, output });

/**
 * The share of the object's pixels where two pictures of the same scene differ by more than
 * VISIBLE.levels in some channel.
 * @param {import('../reference/rasterizer.js').ReferenceImage} a
 * @param {import('../reference/rasterizer.js').ReferenceImage} b
 */
function differingShare(a, b) {
  let object = 0, differ = 0;
  for (let i = 0; i < a.coverage.length; i++) {
    if (!a.coverage[i] && !b.coverage[i]) continue;
    object++;
    for (let c = 0; c < 3; c++) {
      if (Math.abs(a.rgba[4 * i + c] - b.rgba[4 * i + c]) > VISIBLE.levels) { differ++; break; }
    }
  }
  return object ? differ / object : 0;
}

/**
 * Whether the draw makes a good exercise: its matrices are finite, the object is whole and big enough,
 * and every two of its pictures are visibly different.
 * @param {State} state
 * @param {Normals[]} normals the pictures', the right one first
 */
function wellPosed(state, normals) {
  const scene = pictureScene(spec(state, 'correct'));
  const numbers = scene.objects.flatMap((o) => [...o.modelView, ...o.normalMatrix, ...o.naiveNormalMatrix]);
  if (!numbers.every(Number.isFinite)) return false;
  const images = normals.map((n) => renderPicture(spec(state, n)));
  const { coverage, width, height } = images[0];
  const at = (/** @type {number} */ x, /** @type {number} */ y) => coverage[y * width + x];
  // A crack between two triangles (the sphere's seam along a line of pixel centres) is not the scene.
  // The sphere is convex: it covers one run of pixels in each row and column, so a pixel left out
  // between two covered ones is a crack. (The other meshes have notches in their outlines, and the
  // teapot its own gaps, at the lid.)
  const convex = state.mesh.kind === 'sphere';
  let covered = 0;
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      if (!at(x, y)) {
        const inside = x > 0 && y > 0 && x < width - 1 && y < height - 1;
        if (convex && inside && ((at(x - 1, y) && at(x + 1, y)) || (at(x, y - 1) && at(x, y + 1)))) return false;
        continue;
      }
      if (x === 0 || y === 0 || x === width - 1 || y === height - 1) return false;
      covered++;
    }
  }
  if (covered < MIN_COVERAGE * width * height) return false;
  for (let i = 0; i < images.length; i++) {
    for (let j = i + 1; j < images.length; j++) {
      if (differingShare(images[i], images[j]) < GENERATOR_SHARE) return false;
    }
  }
  return true;
}

/**
 * M, the upper-left 3×3 of MV, and N = (M⁻¹)ᵀ, from the factors the page builds (float64).
 * @param {State} state
 * @returns {{M: mat3, N: mat3, det: number}}
 */
function matricesOf(state) {
  // A single-object scene, so its object carries the sliders' factors.
  const factors = /** @type {import('../scene/scene.js').Factors} */ (pictureScene(spec(state, 'correct')).objects[0].factors);
  const S = mat3.fromValues(factors.S[0], 0, 0, 0, factors.S[1], 0, 0, 0, factors.S[2]);
  const R1S = mat3.multiply(mat3.create(), /** @type {mat3} */ (factors.R1), S);
  const M = mat3.multiply(mat3.create(), R1S, /** @type {mat3} */ (factors.R2));
  // Every draw scales by non-zero factors, so M is invertible.
  const N = mat3.transpose(mat3.create(), /** @type {mat3} */ (mat3.invert(mat3.create(), M)));
  return { M, N, det: mat3.determinant(M) };
}

/**
 * A 3×3 column-major matrix as display rows.
 * @param {ArrayLike<number>} m
 * @returns {string[][]}
 */
const rowsOf = (m) => [0, 1, 2].map((r) => [0, 1, 2].map((c) => exact(m[3 * c + r])));

/** @param {readonly number[]} v */
const tuple = (v) => `(${numberList(v.map((x) => decimal(x)))})`;

/**
 * Where a directional light is, in the words of the picture: "upper left" (the lights drawn are all
 * in front of the object, z > 0).
 * @param {readonly number[]} light the direction toward it, eye space
 */
function lightWords([x, y]) {
  return t('practice-which-light', { vertical: y > 0 ? 'upper' : y < 0 ? 'lower' : 'none', side: x < 0 ? 'left' : 'right' });
}

/**
 * The model transform in words, in the order it acts on a point: S, then Rz, Ry, Rx.
 * @param {Draw} draw
 */
function transformWords(draw) {
  const turns = ['x', 'y', 'z'].map((axis, i) => /** @type {[string, number]} */ ([axis, draw.rotate[i]])).filter(([, a]) => a !== 0)
    .reverse().map(([axis, a]) => t('practice-which-turn', { angle: `${decimal(a)}°`, axis }));
  const scaled = draw.scale.some((s) => s !== 1);
  return t('practice-which-transform', {
    scale: scaled ? tuple(draw.scale) : 'none',
    turns: turns.length === 0 ? 'none' : t('practice-which-turns', { count: turns.length, first: turns[0], second: turns[1] ?? '', third: turns[2] ?? '' }),
  });
}

/**
 * What each way of transforming the normals does to this scene, and why it is wrong (or right): the
 * words a choice of picture is judged with (the tour's predictions, src/practice/predict.js, use them too).
 * @param {Normals} normals
 * @param {string} label the picture's name, as the sentence starts with it
 * @param {Pick<Draw, 'scale'|'light'>} draw the scale of M and the direction toward the light (eye space)
 */
export function explain(normals, label, draw) {
  const light = lightWords(draw.light);
  switch (normals) {
    case 'correct':
      return t('practice-which-explain-correct', { label, light });
    case 'naive':
      return t('practice-which-explain-naive', { label, scale: tuple(draw.scale), inverse: tuple(draw.scale.map((s) => 1 / s)) });
    case 'object':
      return t('practice-which-explain-object', { label, light });
    default:
      return t('practice-which-explain-unsigned', { label, light, det: decimal(draw.scale[0] * draw.scale[1] * draw.scale[2]) });
  }
}

/**
 * @param {number} seed
 * @returns {Exercise}
 */
function generate(seed) {
  const random = createRandom(seed);
  for (let attempt = 0; attempt < MAX_ATTEMPTS; attempt++) {
    const draw = drawScene(random);
    const state = stateOf(draw);
    if (wellPosed(state, ['correct', ...draw.wrong])) return exerciseOf(seed, random, draw, state);
  }
  return exerciseOf(seed, random, FALLBACK, stateOf(FALLBACK));
}

/**
 * The exercise of the fixed fallback scene, which generate() gives when no draw is well posed (for
 * the tests: no seed up to SEED_MAX is known to reach it).
 * @param {number} seed
 * @returns {Exercise}
 */
export function fallbackExercise(seed) {
  return exerciseOf(seed, createRandom(seed), FALLBACK, stateOf(FALLBACK));
}

/**
 * The exercise of a well-posed draw: its options in an order from the random stream, and the texts.
 * @param {number} seed
 * @param {import('./random.js').Random} random
 * @param {Draw} draw
 * @param {State} state
 * @returns {Exercise}
 */
function exerciseOf(seed, random, draw, state) {
  // The right picture's place among the options, from the same stream: A, B or C alike.
  const order = /** @type {Normals[]} */ (['correct', ...draw.wrong]);
  for (let i = order.length - 1; i > 0; i--) {
    const j = random.int(0, i);
    [order[i], order[j]] = [order[j], order[i]];
  }
  const options = order.map((normals, i) => ({ id: LABELS[i].toLowerCase(), label: LABELS[i], picture: spec(state, normals) }));
  // 'correct' is always one of the options (order starts from it).
  const right = /** @type {typeof options[number]} */ (options.find((o) => o.picture.normals === 'correct'));
  const { M, N, det } = matricesOf(state);
  const light = lightWords(draw.light);

  /** @type {Block[]} */
  const prompt = [
    { type: 'text', text: t('practice-which-prompt', { mesh: draw.mesh, transform: transformWords(draw), count: options.length, light, direction: tuple(draw.light) }) },
    { type: 'text', text: t('practice-which-prompt-question') },
  ];
  const hints = [
    t('practice-which-hint-light', { light }),
    t(`practice-which-hint-${draw.point}`),
    t('practice-which-hint-rule-out', { giveaways: draw.wrong.map((n) => t(`practice-which-giveaway-${n}`)).join(' ') }),
  ];

  /** @type {Block[]} */
  const solution = [
    { type: 'text', text: `${t('practice-which-right-is', { label: right.label })} ${explain('correct', right.label, draw)}` },
    ...options.filter((o) => o !== right).map((o) => /** @type {Block} */ ({ type: 'text', text: explain(o.picture.normals, o.label, draw) })),
    { type: 'text', text: t('practice-which-error-views', { inward: draw.wrong.includes('unsigned') ? 'yes' : 'no' }) },
    ...options.map((o) => /** @type {Block} */ ({
      type: 'picture',
      label: o === right ? t('practice-which-error-right', { label: o.label }) : t('practice-which-error-wrong', { label: o.label, normals: o.picture.normals }),
      picture: spec(state, o.picture.normals, 'normal-error'),
    })),
    { type: 'text', text: t('practice-which-matrices') },
    { type: 'matrix', label: 'M', rows: rowsOf(M) },
    { type: 'matrix', label: 'N = (M⁻¹)ᵀ', rows: rowsOf(N) },
    { type: 'text', text: matricesPoint(draw, det) },
  ];

  return {
    kind: 'which-picture',
    seed,
    title: t('practice-which-title'),
    practises: t('practice-which-practises'),
    prompt,
    form: { type: 'choice', label: t('practice-which-form'), options },
    hints,
    solution,
    key: /** @type {WhichPictureKey} */ ({
      right: right.id,
      normals: Object.fromEntries(options.map((o) => [o.id, o.picture.normals])),
      explanations: Object.fromEntries(options.map((o) => [o.id, explain(o.picture.normals, o.label, draw)])),
    }),
  };
}

/**
 * The matrices' point for this scene.
 * @param {Draw} draw
 * @param {number} det
 */
function matricesPoint(draw, det) {
  const stretched = new Set(draw.scale.map(Math.abs)).size > 1;
  const parts = [];
  if (stretched) parts.push(t('practice-which-point-stretched', { scale: tuple(draw.scale), inverse: tuple(draw.scale.map((s) => 1 / s)) }));
  else parts.push(t('practice-which-point-rotation'));
  if (draw.wrong.includes('object')) parts.push(t('practice-which-point-object'));
  if (det < 0) parts.push(t('practice-which-point-mirror', { det: decimal(det) }));
  return parts.join(' ');
}

/** What a damaged exercise's verdict says: the answer is not the student's fault. */
const DAMAGED = { get message() { return t('practice-damaged'); }, get error() { return t('practice-damaged-error'); } };

/**
 * @param {WhichPictureKey} key
 * @param {any} answer
 * @param {Exercise} exercise its form holds the pictures to choose from
 * @returns {Verdict}
 */
function judge(key, answer, exercise) {
  const form = /** @type {import('./exercise.js').ChoiceForm|undefined} */ (exercise?.form);
  const options = Array.isArray(form?.options) ? form.options : [];
  const names = options.map((o) => o.label);
  const labels = names.length === 0 ? 'none'
    : t('practice-which-labels', { count: names.length, list: names.slice(0, -1).join(', '), last: names[names.length - 1] });
  const malformed = (/** @type {string} */ error) => ({ right: false, message: t('practice-which-pick', { labels }), errors: [error] });
  if (answer === null || typeof answer !== 'object' || Array.isArray(answer)) return malformed(t('practice-which-not-a-choice'));
  if (answer.type !== 'choice') return malformed(t('practice-which-not-typed', { type: typeof answer.type === 'string' ? answer.type : 'typed' }));
  const id = /** @type {{id?: unknown}} */ (answer).id;
  if (typeof id !== 'string' || id.trim() === '') return malformed(t('practice-which-none-chosen'));
  // The page sends an option's id; a label typed by hand ("B") names the same picture.
  const option = options.find((o) => o.id === id.trim().toLowerCase());
  if (!option) return malformed(t('practice-which-no-picture', { id: id.length > 12 ? `${id.slice(0, 12)}…` : id }));
  const why = key?.explanations?.[option.id] ?? '';
  if (option.id === key?.right) return { right: true, message: why };
  return { right: false, message: t('practice-which-not', { label: option.label, why }) };
}

/** @type {import('./exercise.js').ExerciseKind} */
export const whichPictureKind = { id: 'which-picture', get title() { return t('practice-which-title'); }, generate, check: guardedCheck(judge, DAMAGED) };
