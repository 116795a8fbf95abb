// The lecture's derivation of N in stages: M = R1·S·R2 applied to the object one factor at a time
// (R2, then S·R2, then R1·S·R2 = M), the normals through N = R1·S⁻¹·R2 at the same stages (R2, S⁻¹·R2,
// R1·S⁻¹·R2). The factors are the sliders' own, the ones the matrices panel shows for the single-object
// scene (scene.js' sliderFactors: R2 = the preRotate sliders, S = the scale sliders, R1 = V·R with R the
// rotate sliders), so a stage is a state whose later factors are the identity: the whole page then draws
// it exactly as it draws any state (the picture, its normals overlay, the matrices panel, the reference
// renderer), with N derived from that stage's M as always. The translation and the camera stay as they are.
import { decimalSeparator, t } from '../i18n/i18n.js';
import { mat3 } from 'gl-matrix';
import { sliderFactors } from './scene.js';

/** @typedef {import('./state.js').State} State */

/** The stages, in the lecture's order: the object as modelled, then one more factor each. */
export const STAGE_COUNT = 4;
/** The last stage: the whole M, the state itself. */
export const FULL = STAGE_COUNT - 1;

/** @type {[number, number, number]} */
const NO_TURN = [0, 0, 0];
/** @type {[number, number, number]} */
const NO_SCALE = [1, 1, 1];
/** The camera left out: the model's own factors (sliderFactors' R1 is then R, the rotate sliders). */
const NO_VIEW = Object.freeze([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);

/**
 * A stage number as a whole stage: a non-integer or out-of-range k (a bad caller) is clamped, never NaN.
 * @param {number} k
 * @returns {number} 0 … FULL
 */
export function clampStage(k) {
  return Number.isFinite(k) ? Math.min(FULL, Math.max(0, Math.round(k))) : 0;
}

/**
 * The state drawn at stage k of M = R1·S·R2: 0 the object as modelled (no rotate, scale or preRotate),
 * 1 after R2 (preRotate only), 2 after S·R2, 3 the state itself. Everything else (translation,
 * camera, lights, views) is the state's.
 * @param {State} state a valid state
 * @param {number} k the stage, 0 … 3
 * @returns {State} a valid state (the state itself at the last stage)
 */
export function stagedState(state, k) {
  const stage = clampStage(k);
  if (stage === FULL) return state;
  const { transform } = state;
  return {
    ...state,
    transform: {
      ...transform,
      rotate: [...NO_TURN],
      scale: stage >= 2 ? [...transform.scale] : [...NO_SCALE],
      preRotate: stage >= 1 ? [...transform.preRotate] : [...NO_TURN],
    },
  };
}

/**
 * The model's 3×3 at stage k and the normals' matrix at the same stage, from the sliders' factors
 * (float64, without the camera's V, which the scene puts in front of both): M_k = R·S·R₂ with the
 * factors not yet applied the identity, and N_k the same product with S⁻¹ for S, or null when a scale
 * is 0 (S⁻¹ does not exist; the page lights with the cofactor form, normal-matrix.js).
 * @param {State['transform']} transform the state's transform
 * @param {number} k the stage, 0 … 3
 * @returns {{M: mat3, N: mat3|null}}
 */
export function stageMatrices(transform, k) {
  const { transform: staged } = stagedState(/** @type {State} */ ({ transform }), k);
  const { R1: R, S, R2 } = sliderFactors(NO_VIEW, staged);
  /** @param {ArrayLike<number>} d @returns {mat3} R·diag(d)·R2 */
  const sandwich = (d) => mat3.multiply(new Float64Array(9), R, mat3.multiply(new Float64Array(9), diagonal(d), R2));
  return { M: sandwich(S), N: S.every((v) => v !== 0) ? sandwich(S.map((v) => 1 / v)) : null };
}

/** @param {ArrayLike<number>} d @returns {mat3} diag(d) */
const diagonal = (d) => new Float64Array([d[0], 0, 0, 0, d[1], 0, 0, 0, d[2]]);

/**
 * A number as the stage's words show it: at most 2 decimals, the locale's decimal separator, a minus
 * sign, no −0.
 * @param {number} x
 */
const short = (x) => String(Math.round(x * 100) / 100 + 0).replace('-', '−').replace('.', decimalSeparator());

/**
 * A rotation of the sliders in words: Rx(a°)·Ry(b°)·Rz(c°) without the zero turns, or I.
 * @param {ArrayLike<number>} degrees
 */
export function rotationText(degrees) {
  const turns = ['x', 'y', 'z'].flatMap((axis, i) => (degrees[i] ? [`R${axis}(${short(degrees[i])}°)`] : []));
  return turns.length ? turns.join('·') : 'I';
}

/**
 * diag(…) of the numbers; where the decimal separator is a comma, the numbers are parted by semicolons
 * (diag(1,5; 0,6; 1)), as such a locale writes a list of decimals.
 * @param {ArrayLike<number>} s
 * @returns {string}
 */
const diagText = (s) => `diag(${Array.from(s, short).join(decimalSeparator() === ',' ? '; ' : ', ')})`;

/**
 * What a stage shows, in words, with the step's own numbers: the button's label and the factor it adds,
 * and the sentence the tour's box reads out: its head (the stage's M and N) and what the stage does.
 * @param {State} state the state (all its factors: the words name the ones still to come too)
 * @param {number} k the stage, 0 … 3
 * @returns {{label: string, factor: string, head: string, more: string, text: string}} text = head + more
 */
export function describeStage(state, k) {
  const stage = clampStage(k);
  const { rotate, scale, preRotate } = state.transform;
  const zero = scale.some((v) => v === 0);
  const inverse = zero ? 'cof(S)' : 'S⁻¹';
  // The matrices panel's R1 is V·R, with the camera's turn V in front: the words say so once it turned.
  const turned = state.camera.yaw !== 0 || state.camera.pitch !== 0;
  const camera = turned ? 'turned' : 'still';
  /** @type {[string, string, string, () => string][]} label, factor, M and N so far, what the stage does */
  const stages = [
    [t('controls-stage-object'), 'M = I', 'M = I, N = I', () => t('controls-stage-object-more', { camera })],
    ['R2', `R2 = ${rotationText(preRotate)}`, 'M = R2, N = R2', () => t('controls-stage-r2-more', { rotation: rotationText(preRotate) })],
    ['S·R2', `S = ${diagText(scale)}`, `M = S·R2, N = ${inverse}·R2`, () => (zero
      ? t('controls-stage-flat-more', { scale: diagText(scale), cofactor: diagText([scale[1] * scale[2], scale[2] * scale[0], scale[0] * scale[1]]) })
      : t('controls-stage-scale-more', {
        scale: diagText(scale), inverse: diagText(scale.map((v) => 1 / v)), mirrors: scale.filter((v) => v < 0).length % 2 ? 'yes' : 'no',
      }))],
    ['R1·S·R2', `R1 = ${rotationText(rotate)}`, `M = R1·S·R2, N = R1·${inverse}·R2`,
      () => t('controls-stage-r1-more', { rotation: rotationText(rotate), camera, normals: zero ? 'cofactor' : 'inverse' })],
  ];
  const [label, factor, so, words] = stages[stage];
  const more = words();
  const head = t('controls-stage-head', { n: stage + 1, count: STAGE_COUNT, matrices: so });
  return { label, factor, head, more, text: `${head} ${more}` };
}
