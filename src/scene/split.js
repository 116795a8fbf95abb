// The split view: one canvas, two viewports side by side, the same camera, the same scene with one
// setting changed. Each pairing names the setting each half draws with and the label it wears. Pure and
// DOM-free: the scene builder makes each half's scene from halfStates(), the renderer, the reference
// renderer and the inspector find a half with halfAt().

/**
 * @typedef {import('./state.js').State} State
 *
 * One half of a pairing: its label, and the patch over the state it draws.
 * @typedef {object} HalfSetting
 * @property {string} label what the half's overlay label says, e.g. 'N = (M⁻¹)ᵀ'
 * @property {(state: State) => void} apply sets the half's setting on a copy of the state
 */

/**
 * view.split's values: 'none' and the pairings, in the split menu's order. Listed here rather than read
 * off SPLITS, because State (through SCHEMA) is typed from this list and SPLITS' halves take a State;
 * SPLITS' type then makes tsc hold the two to the same pairings.
 */
export const SPLIT_KINDS = /** @type {const} */ (['none', 'normal-matrix', 'shading', 'specular', 'output', 'object-space']);

/** @typedef {Exclude<typeof SPLIT_KINDS[number], 'none'>} Pairing a split that is on */

/**
 * The words of a worded label, by its message's id: the page's t(), which state.js hands in. This module
 * does not import the messages itself: the render worker imports it (halfAt) and reads no label, and
 * would otherwise carry every language's messages.
 * @type {(id: string) => string}
 */
let words = (id) => id;
/** @param {(id: string) => string} say the page's t() */
export const useWords = (say) => { words = say; };

/**
 * view.split -> [left, right]. A label in words is a getter: it is read in the page's language when shown
 * (the language is set after this module has run); a formula's label is the same in every language.
 * @type {Readonly<Record<Pairing, [HalfSetting, HalfSetting]>>}
 */
export const SPLITS = {
  'normal-matrix': [
    { label: 'N = (M⁻¹)ᵀ', apply: (s) => { s.view.normalMatrix = 'correct'; } },
    { get label() { return words('app-split-naive'); }, apply: (s) => { s.view.normalMatrix = 'naive'; } },
  ],
  shading: [
    { get label() { return words('app-split-fragment'); }, apply: (s) => { s.shading = 'fragment'; } },
    { get label() { return words('app-split-vertex'); }, apply: (s) => { s.shading = 'vertex'; } },
  ],
  specular: [
    { label: 'Blinn (ĥ·n̂)^s', apply: (s) => { s.specularModel = 'blinn'; } },
    { label: 'Phong (r̂·v̂)^s', apply: (s) => { s.specularModel = 'phong'; } },
  ],
  output: [
    { get label() { return words('app-split-lit'); }, apply: (s) => { s.view.output = 'shaded'; } },
    { get label() { return words('app-split-normal-error'); }, apply: (s) => { s.view.output = 'normal-error'; } },
  ],
  // Normals that turn with the object against normals that do not: as it turns, the highlight stays
  // toward the light on the left and rides with the surface on the right.
  'object-space': [
    { label: 'N = (M⁻¹)ᵀ', apply: (s) => { s.view.normalMatrix = 'correct'; } },
    { get label() { return words('app-split-object-space'); }, apply: (s) => { s.view.normalMatrix = 'object'; } },
  ],
};

/** The halves' sides, left to right. */
export const SIDES = /** @type {const} */ (['left', 'right']);

/**
 * The halves of a view.split value, left then right, or null for 'none'.
 * @param {State['view']['split']} split
 * @returns {[HalfSetting, HalfSetting]|null}
 */
export function pairingOf(split) {
  return split === 'none' ? null : SPLITS[split];
}

/**
 * The two labels of the state's split, left then right, or null when the view is not split.
 * @param {State} state
 * @returns {[string, string]|null}
 */
export function splitLabels(state) {
  const pairing = pairingOf(state.view.split);
  return pairing ? [pairing[0].label, pairing[1].label] : null;
}

/**
 * The single-view states the two halves draw: the state with the half's setting and no split.
 * @param {State} state a valid state with view.split not 'none'
 * @returns {[State, State]} left, right
 */
export function halfStates(state) {
  return /** @type {[State, State]} */ (SPLITS[/** @type {Pairing} */ (state.view.split)].map(({ apply }) => {
    const half = structuredClone(state);
    half.view.split = 'none';
    apply(half);
    return half;
  }));
}

/**
 * The two halves' viewports in a drawing buffer: the left gets floor(width / 2) columns, the right the
 * rest, both the full height.
 * @param {[number, number]} viewport the drawing buffer's width and height
 * @returns {[{origin: [number, number], size: [number, number]}, {origin: [number, number], size: [number, number]}]}
 */
export function halfViewports([width, height]) {
  const left = Math.floor(width / 2);
  return [
    { origin: [0, 0], size: [left, height] },
    { origin: [left, 0], size: [width - left, height] },
  ];
}

/**
 * The half that a drawing-buffer column belongs to, and the column within it.
 * @param {import('./scene.js').SceneHalf[]} halves a split scene's halves
 * @param {number} x column from the left of the drawing buffer
 * @returns {{half: import('./scene.js').SceneHalf, x: number}|null} null when x is outside every half
 */
export function halfAt(halves, x) {
  for (const half of halves) {
    const local = x - half.origin[0];
    if (local >= 0 && local < half.scene.viewport[0]) return { half, x: local };
  }
  return null;
}
