// Named scenes an instructor can link to (#preset=name). Each is a patch over the default state
// with a one-sentence caption that says what it shows, a message in the reader's language
// (src/locales/<language>/presets.ftl: preset-<name>-caption), read each time it is shown. What a
// caption asks the reader to do is one of its actions: a button beside the caption whose state is
// part of the step, not a change of it.
import { DEFAULT_STATE, validate } from './state.js';
import { t } from '../i18n/i18n.js';

/**
 * A caption's action: the button's label, its label once the action is shown (it goes back), and the
 * patch over the preset it applies.
 * @typedef {{label: string, back: string, patch: object}} StepAction
 *
 * @typedef {{caption: string, patch: object, actions?: StepAction[], play?: boolean}} Preset
 */

/**
 * A caption's action whose label and way back are messages, read when the button is made.
 * @param {{patch: object}} action
 * @param {string} label the label's message id
 * @param {string} back the way back's message id
 * @returns {StepAction}
 */
function spoken(action, label, back) {
  return /** @type {StepAction} */ (Object.defineProperties(action, {
    label: { get: () => t(label), enumerable: true },
    back: { get: () => t(back), enumerable: true },
  }));
}

/** @type {(k: number) => import('./state.js').Vec3} */
const white = (k) => [k, k, k];

/** @type {Record<string, Preset>} each caption is added below, as a getter of its message */
export const PRESETS = /** @type {Record<string, Preset>} */ (/** @type {unknown} */ ({
  lecture: {
    patch: {},
  },
  'non-uniform-scale': {
    patch: { transform: { rotate: [0, 0, 30], scale: [1.5, 0.6, 1] } },
  },
  'high-shininess': {
    patch: {
      material: { shininess: 1024, specular: white(1) },
      lights: [{ type: 'point', position: [2, 2, 3] }],
    },
  },
  'ambient-only': {
    patch: { terms: { diffuse: false, specular: false }, globalAmbient: white(0.1), lights: [{ ambient: white(0.5) }] },
  },
  mirrored: {
    patch: { mesh: { kind: 'letter-f' }, transform: { rotate: [-15, 30, 0], scale: [-1, 1, 1] } },
  },
  flattened: {
    patch: { transform: { rotate: [-50, 0, 0], scale: [1, 1, 0] }, lights: [{ type: 'point', position: [0, 3, 0] }] },
  },
  'per-vertex': {
    patch: { shading: 'vertex', mesh: { segments: 24 }, view: { split: 'shading' } },
  },
  'two-lights': {
    patch: {
      mesh: { kind: 'torus' },
      transform: { rotate: [-35, 0, 0] },
      globalAmbient: white(0.02),
      material: { ambient: white(0.3), diffuse: white(0.75), specular: white(0.9), shininess: 48 },
      lights: [
        { type: 'point', position: [-3, 1.5, 2.5], ambient: white(0.05), diffuse: [0.9, 0.45, 0.2], specular: [1, 0.7, 0.5] },
        { type: 'point', position: [3, -0.5, 2.5], ambient: white(0.05), diffuse: [0.2, 0.45, 0.9], specular: [0.5, 0.7, 1] },
      ],
    },
  },
}));

// The lecture's points, one preset each (docs/links.md lists them with their links).
const STRETCH = { rotate: [0, 0, 30], scale: [1.5, 0.6, 1] };
// The similarities are lit with the naive M, which is right for them; the error view is one toggle away.
const NAIVE = { normalMatrix: 'naive' };
/** @type {StepAction[]} */
const SHOW_ERROR = [spoken({ patch: { view: { output: 'normal-error' } } }, 'preset-show-error', 'preset-show-lit')];
Object.assign(PRESETS, {
  'diffuse-only': {
    patch: { terms: { ambient: false, specular: false } },
  },
  'specular-only': {
    patch: { terms: { ambient: false, diffuse: false } },
  },
  'phong-specular': {
    patch: { specularModel: 'phong', view: { split: 'specular' } },
  },
  'normals-are-directions': {
    patch: { transform: STRETCH, mesh: { segments: 16 }, view: { normals: true } },
  },
  'translation-only': {
    patch: { transform: { translate: [0.6, 0.3, -0.5] }, view: NAIVE },
    actions: SHOW_ERROR,
  },
  'rotation-only': {
    patch: { mesh: { kind: 'torus' }, transform: { rotate: [-40, 30, 0] }, view: NAIVE },
    actions: SHOW_ERROR,
  },
  'uniform-scale': {
    patch: { transform: { scale: [0.6, 0.6, 0.6] }, view: NAIVE },
    actions: SHOW_ERROR,
  },
  'naive-normals': {
    patch: { transform: STRETCH, view: { normalMatrix: 'naive', split: 'normal-matrix' } },
  },
  'normal-error': {
    patch: { transform: STRETCH, view: { normalMatrix: 'naive', output: 'normal-error' } },
  },
  'object-space-normals': {
    patch: {
      mesh: { kind: 'torus' },
      transform: { rotate: [-60, 0, 40] },
      camera: { distance: 3.2 },
      // A light material, lit from the upper left: the highlight and the shading show how they move.
      material: { ambient: [0.25, 0.22, 0.15], diffuse: [0.85, 0.7, 0.4], specular: white(1), shininess: 32 },
      lights: [{ position: [-1, 2, 1.5] }],
      view: { normalMatrix: 'object', split: 'object-space' },
    },
    // The caption is about motion: the step turns the torus on its own (Play), unless the reader asked
    // for reduced motion.
    play: true,
  },
  'rotate-scale-rotate': {
    patch: { mesh: { kind: 'cube' }, transform: { preRotate: [0, 0, 40], scale: [1, 0.45, 0.7], rotate: [20, -30, -20] }, view: { normals: true } },
  },
  'tangent-argument': {
    patch: { transform: STRETCH, view: { tangents: true } },
  },
  'derivation-stages': {
    patch: { mesh: { kind: 'cube' }, transform: { preRotate: [0, 0, 40], scale: [1, 0.45, 0.7], rotate: [20, -30, -20] }, view: { normals: true } },
  },
  'eye-coordinates': {
    patch: { camera: { yaw: 50, pitch: 20 }, mesh: { kind: 'torus' }, transform: { rotate: [-30, 0, 20] }, view: { axes: true } },
  },
  'matrix-stack': {
    patch: { scene: 'arm', mesh: { segments: 32 }, view: { axes: true } },
  },
});

// Each preset's caption in the reader's language, read when it is shown (never when this module is imported).
for (const name of Object.keys(PRESETS)) {
  Object.defineProperty(PRESETS[name], 'caption', { get: () => t(`preset-${name}-caption`), enumerable: true });
}

export const DEFAULT_PRESET = 'lecture';

/**
 * The full state of a preset.
 * @param {string} name a key of PRESETS
 * @returns {import('./state.js').State} a fresh, valid state
 */
export function presetState(name) {
  const preset = PRESETS[name];
  if (!preset) throw new Error(`unknown preset '${name}'`);
  const { state, messages } = validate(preset.patch, DEFAULT_STATE);
  if (messages.length) throw new Error(`preset '${name}' is invalid: ${messages.join('; ')}`);
  return state;
}

/**
 * The states that show a step as it is: its preset's, and the one each of its caption's actions leads to.
 * @param {string} name a key of PRESETS
 * @returns {import('./state.js').State[]} fresh, valid states, the preset's first
 */
export function stepStates(name) {
  const state = presetState(name);
  return [state, ...(PRESETS[name].actions ?? []).map((action) => validate(action.patch, state).state)];
}
