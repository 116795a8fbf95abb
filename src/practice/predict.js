// The tour's predictions' questions (src/practice/predictions.js lists the steps that ask; src/ui/predict.js
// asks them): each is a Practice exercise built from the step's own scene and judged by that kind's own
// check(), so the tour and Practice say the same things about the same mistakes. DOM-free.
import { SceneBuilder } from '../scene/scene.js';
import { presetState } from '../scene/presets.js';
import { halfStates } from '../scene/split.js';
import { decimal } from './format.js';
import { highlightKeyOf, highlightKind } from './highlight.js';
import { PICTURE_SIZE, explain, whichPictureKind } from './which-picture.js';
import { PREDICTIONS, predictionOf } from './predictions.js';
import { t } from '../i18n/i18n.js';

/**
 * @typedef {import('./exercise.js').Exercise} Exercise
 * @typedef {import('./exercise.js').Answer} Answer
 * @typedef {import('./exercise.js').Verdict} Verdict
 * @typedef {import('./exercise.js').PictureSpec} PictureSpec
 * @typedef {import('../scene/state.js').State} State
 * @typedef {import('./predictions.js').Prediction} Prediction
 */

/** A click this close to the highlight's maximum, as a share of the sphere's radius on screen, is right:
 * Practice's 8% of its picture, about a quarter of the sphere's radius there. */
const HIGHLIGHT_SHARE = 0.256;

/** @param {State} state @param {(copy: State) => void} edit @returns {State} a changed copy */
const drawn = (state, edit) => {
  const copy = structuredClone(state);
  edit(copy);
  return copy;
};

/**
 * @param {State} state
 * @returns {{scale: [number, number, number], light: [number, number, number]}} the scale of M and the
 *   direction toward the light in eye space, for the kind's words
 */
function drawOf(state) {
  const light = new SceneBuilder().build(state, [PICTURE_SIZE, PICTURE_SIZE]).lights[0]?.positionEye ?? [0, 0, 1];
  const [x, y, z] = state.transform.scale;
  return { scale: [x, y, z], light: [light[0], light[1], light[2]] };
}

/**
 * @param {State} state
 * @returns {PictureSpec}
 */
const picture = (state) => ({ state, size: PICTURE_SIZE, normals: state.view.normalMatrix, output: 'shaded' });

/**
 * A choice exercise of the which-picture kind: options in order, the right one's id, each one's words.
 * @param {string} preset
 * @param {string} label the form's label
 * @param {Array<{id: string, label: string, picture: PictureSpec, why: string}>} options
 * @param {string} right
 * @returns {Exercise}
 */
function choiceExercise(preset, label, options, right) {
  return {
    kind: 'which-picture',
    seed: 0,
    title: t('predict-title'),
    practises: t('predict-practises', { preset }),
    prompt: [{ type: 'text', text: /** @type {Prediction} */ (predictionOf(preset)).question }],
    form: { type: 'choice', label, options: options.map(({ id, label: name, picture: spec }) => ({ id, label: name, picture: spec })) },
    hints: [],
    solution: [],
    key: {
      right,
      normals: Object.fromEntries(options.map((o) => [o.id, o.picture.normals])),
      explanations: Object.fromEntries(options.map((o) => [o.id, o.why])),
    },
  };
}

/**
 * naive-normals: which half of the split view is lit wrongly. The halves are the split's own states.
 * @param {State} state the step's state (view.split 'normal-matrix')
 */
function halfExercise(state) {
  const draw = drawOf(state);
  const halves = halfStates(state);
  const options = ['left', 'right'].map((side, i) => ({
    id: side, label: t(`predict-half-${side}`), picture: picture(halves[i]),
    why: explain(halves[i].view.normalMatrix, t(`predict-half-${side}-start`), draw),
  }));
  // The question asks for the wrong one: the half whose normals are not transformed by N.
  const wrong = options.find((o) => o.picture.normals !== 'correct') ?? options[1];
  return choiceExercise('naive-normals', t('predict-half-form'), options, wrong.id);
}

/**
 * mirrored: the mirrored F lit three ways, as Practice's mirror exercises draw it.
 * @param {State} state the step's state (scale x = −1)
 */
function mirrorExercise(state) {
  const draw = drawOf(state);
  const order = /** @type {const} */ (['unsigned', 'correct', 'object']);
  const options = order.map((normals, i) => {
    const label = 'ABC'[i];
    const spec = { ...picture(state), normals };
    return { id: label.toLowerCase(), label, picture: spec, why: explain(normals, label, draw) };
  });
  return choiceExercise('mirrored', t('predict-mirrored-form'), options, 'b');
}

/**
 * per-vertex: the sphere per fragment, with no highlight, and per vertex.
 * @param {State} state the step's state (the shading split)
 */
function shadingExercise(state) {
  const single = drawn(state, (s) => { s.view.split = 'none'; });
  const fragment = drawn(single, (s) => { s.shading = 'fragment'; });
  const vertex = drawn(single, (s) => { s.shading = 'vertex'; });
  const none = drawn(vertex, (s) => { s.terms.specular = false; });
  const segments = state.mesh.segments;
  const options = [
    { id: 'a', label: 'A', picture: picture(fragment), why: t('predict-per-vertex-a') },
    { id: 'b', label: 'B', picture: picture(none), why: t('predict-per-vertex-b', { segments }) },
    { id: 'c', label: 'C', picture: picture(vertex), why: t('predict-per-vertex-c') },
  ];
  return choiceExercise('per-vertex', t('predict-per-vertex-form'), options, 'c');
}

/**
 * The choice exercise of a step that asks for a half or a picture, built from the step's own scene.
 * @param {string} preset
 * @param {State} [state] the step's state (its preset's, by default)
 * @returns {Exercise|null} null for a step that asks for a point, or none
 */
export function choiceQuestion(preset, state = /** @type {State} */ (presetState(preset))) {
  if (preset === 'naive-normals') return halfExercise(state);
  if (preset === 'mirrored') return mirrorExercise(state);
  if (preset === 'per-vertex') return shadingExercise(state);
  return null;
}

/**
 * Why a scene cannot take the highlight question: the maximum is found on one uniformly scaled sphere
 * centred on the view axis, lit by a light.
 * @param {State} state
 * @returns {string|null}
 */
function notASphere(state) {
  const { transform } = state;
  const uniform = transform.scale.every((s) => s === transform.scale[0] && s > 0);
  const centred = transform.translate.every((t) => t === 0); // the camera looks at the origin
  if (state.scene === 'arm' || state.mesh.kind !== 'sphere' || !uniform || !centred || state.view.split !== 'none') {
    return t('predict-not-the-sphere');
  }
  if (!state.lights.some((l) => l.enabled)) return t('predict-no-light');
  return null;
}

/**
 * high-shininess: the highlight's place on the picture as drawn now (the inspector's pixels, y from the
 * top), as Practice's highlight kind finds it: the maximum of ĥ·n̂ over the visible sphere, with v̂ and
 * (for a point light) l̂ taken at every point.
 * @param {State} state what the picture shows (the step's state, perhaps orbited or with the light moved)
 * @param {[number, number]} viewport the picture's pixels
 * @returns {Exercise|{errors: string[]}} errors: the scene is not the step's sphere
 */
export function highlightQuestion(state, viewport) {
  const problem = notASphere(state);
  if (problem) return { errors: [problem] };
  // The first enabled light is the one the kind's maximum is found for: the scene's lights[0].
  const scene = new SceneBuilder().build(state, viewport);
  const { key: { disc } } = highlightKeyOf(scene, 0);
  const { key, top } = highlightKeyOf(scene, HIGHLIGHT_SHARE * disc.r);
  const at = (/** @type {{x: number, y: number}} */ p) => `(${Math.round(p.x)}, ${Math.round(p.y)})`;
  return {
    kind: 'highlight',
    seed: 0,
    title: t('predict-title'),
    practises: t('predict-practises', { preset: 'high-shininess' }),
    prompt: [{ type: 'text', text: PREDICTIONS['high-shininess'].question }],
    form: { type: 'point', label: t('practice-highlight-form'), picture: { state, size: viewport[1], normals: 'correct', output: 'shaded' } },
    hints: [],
    solution: [{ type: 'text', text: t('predict-highlight-answer', { max: at(key.max), value: decimal(top.value, 6), diffuse: at(key.diffuse), centre: at(key.disc) }) }],
    key: { ...key, radiusWords: t('predict-highlight-share') },
  };
}

/**
 * Judges an answer with the kind's own check(), as Practice does.
 * @param {Exercise} exercise
 * @param {Answer} answer
 * @returns {Verdict}
 */
export function judge(exercise, answer) {
  return (exercise.kind === 'highlight' ? highlightKind : whichPictureKind).check(exercise, answer);
}

/**
 * What the reveal says about the answer: the right choice's words, or where the highlight is.
 * @param {Exercise} exercise
 */
export function answerText(exercise) {
  if (exercise.kind === 'highlight') return exercise.solution[0]?.type === 'text' ? exercise.solution[0].text : '';
  return exercise.key.explanations[exercise.key.right] ?? '';
}
