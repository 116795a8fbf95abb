// The tour's steps that ask a prediction before they show the picture (src/ui/predict.js asks, and
// src/practice/predict.js builds each question as a Practice exercise): what each asks, which Practice
// kind judges it, the picture drawn before the reveal (a look over the state, never an edit of it) and the
// split view's labels meanwhile. Light and DOM-free: the tour needs it the moment a step is entered.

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
    question: 'The picture is drawn without its specular term. With s = 1024, where will the highlight (ĥ·n̂)^s be brightest? Put the point there on the picture, then check it.',
    look: (state) => drawn(state, (s) => { s.terms.specular = false; }),
    labels: null,
  },
  'naive-normals': {
    kind: 'which-picture',
    ask: 'half',
    question: 'The same stretched sphere twice: one half transforms its normals with N = (M⁻¹)ᵀ, the other with M itself. Which half is lit wrongly?',
    look: null,
    labels: ['one half', 'the other half'],
  },
  mirrored: {
    kind: 'which-picture',
    ask: 'picture',
    question: 'The picture shows the letter F before the mirror. Scale x = −1 mirrors it: det M = −1. Which picture shows the mirrored F lit with N = (M⁻¹)ᵀ?',
    look: (state) => drawn(state, (s) => { s.transform.scale[0] = Math.abs(s.transform.scale[0]); }),
    labels: null,
  },
  'per-vertex': {
    kind: 'which-picture',
    ask: 'picture',
    question: 'The picture shows the 24-segment sphere shaded per fragment: the equation at every pixel. Per vertex (Gouraud) the equation runs only at the vertices and the colours are interpolated between them. Which picture is the sphere shaded per vertex?',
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
