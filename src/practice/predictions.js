// The tour's steps that ask a prediction before they show the picture (src/ui/predict.js asks, and
// src/practice/predict.js builds each question as a Practice exercise): what each asks, which Practice
// kind judges it, the picture drawn before the reveal (a look over the state, never an edit of it) and the
// split view's labels meanwhile. Light and DOM-free: the tour needs it the moment a step is entered.
// The words are the reader's language's, looked up when they are read (the table is built at import).
import { t } from '../i18n/i18n.js';

/**
 * @typedef {import('../scene/state.js').State} State
 *
 * One step's prediction.
 * @typedef {object} Prediction
 * @property {'highlight'|'which-picture'} kind the Practice kind that judges it ("Practise this")
 * @property {'point'|'half'|'picture'} ask a point on the picture, a half of the split view, or one of a few pictures
 * @property {string} question what the step asks, in the tour's box
 * @property {((state: State) => State)|null} look the picture before the reveal, or null: the step's own
 * @property {[string, string]|null} labels the split view's labels before the reveal (null: none shown)
 */

/** @param {State} state @param {(copy: State) => void} edit @returns {State} a changed copy */
const drawn = (state, edit) => {
  const copy = structuredClone(state);
  edit(copy);
  return copy;
};

/** @type {Readonly<Record<string, Prediction>>} the steps that predict, by preset */
export const PREDICTIONS = {
  'high-shininess': {
    kind: 'highlight',
    ask: 'point',
    get question() { return t('predict-high-shininess-question'); },
    look: (state) => drawn(state, (s) => { s.terms.specular = false; }),
    labels: null,
  },
  'naive-normals': {
    kind: 'which-picture',
    ask: 'half',
    get question() { return t('predict-naive-normals-question'); },
    look: null,
    get labels() { return /** @type {[string, string]} */ ([t('predict-label-one-half'), t('predict-label-other-half')]); },
  },
  mirrored: {
    kind: 'which-picture',
    ask: 'picture',
    get question() { return t('predict-mirrored-question'); },
    look: (state) => drawn(state, (s) => { s.transform.scale[0] = Math.abs(s.transform.scale[0]); }),
    labels: null,
  },
  'per-vertex': {
    kind: 'which-picture',
    ask: 'picture',
    get question() { return t('predict-per-vertex-question'); },
    look: (state) => drawn(state, (s) => { s.view.split = 'none'; s.shading = 'fragment'; }),
    labels: null,
  },
};

/**
 * The prediction a step asks, or null.
 * @param {string} preset
 * @returns {Prediction|null}
 */
export const predictionOf = (preset) => (Object.hasOwn(PREDICTIONS, preset) ? PREDICTIONS[preset] : null);
