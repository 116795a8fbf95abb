// Named scenes an instructor can link to (#preset=name). Each is a patch over the default state
// with a one-sentence caption that says what it shows. What a caption asks the reader to do is one of
// its actions: a button beside the caption whose state is part of the step, not a change of it.
import { DEFAULT_STATE, validate } from './state.js';

/**
 * A caption's action: the button's label, its label once the action is shown (it goes back), and the
 * patch over the preset it applies.
 * @typedef {{label: string, back: string, patch: object}} StepAction
 *
 * @typedef {{caption: string, patch: object, actions?: StepAction[], play?: boolean}} Preset
 */

/** @type {(k: number) => import('./state.js').Vec3} */
const white = (k) => [k, k, k];

/** @type {Record<string, Preset>} */
export const PRESETS = {
  lecture: {
    caption: 'The lecture\'s equation on a sphere: ambient, diffuse and a Blinn-Phong highlight from one directional light.',
    patch: {},
  },
  'non-uniform-scale': {
    caption: 'Scale (1.5, 0.6, 1) turned 30° about z: N = (M⁻¹)ᵀ keeps the normals perpendicular to the stretched surface.',
    patch: { transform: { rotate: [0, 0, 30], scale: [1.5, 0.6, 1] } },
  },
  'high-shininess': {
    caption: 'Shininess s = 1024: the highlight (ĥ·n̂)^s shrinks to a small bright point.',
    patch: {
      material: { shininess: 1024, specular: white(1) },
      lights: [{ type: 'point', position: [2, 2, 3] }],
    },
  },
  'ambient-only': {
    caption: 'Only I_a = g_a + Σ l_a·m_a: without diffuse and specular terms the sphere is a flat disc of one colour.',
    patch: { terms: { diffuse: false, specular: false }, globalAmbient: white(0.1), lights: [{ ambient: white(0.5) }] },
  },
  mirrored: {
    caption: 'Scale x = −1 mirrors the letter F: it reads backwards. det M < 0, and N keeps that sign, so the lighting is still right (the faces toward the light, upper right, are lit); the mirror turns the triangles\' winding round, so the front faces are the clockwise ones.',
    patch: { mesh: { kind: 'letter-f' }, transform: { rotate: [-15, 30, 0], scale: [-1, 1, 1] } },
  },
  flattened: {
    caption: 'Scale z = 0 flattens the sphere to a disc: M has no inverse, yet N (the cofactor form) still gives the disc its one normal, lit here by a point light above it.',
    patch: { transform: { rotate: [-50, 0, 0], scale: [1, 1, 0] }, lights: [{ type: 'point', position: [0, 3, 0] }] },
  },
  'per-vertex': {
    caption: 'The same 24-segment sphere shaded per fragment (left) and per vertex, Gouraud (right): on the right the equation runs only at the vertices and the colours are interpolated, so the highlight takes the shape of the triangles.',
    patch: { shading: 'vertex', mesh: { segments: 24 }, view: { split: 'shading' } },
  },
  'two-lights': {
    caption: 'Two point lights on a torus, warm from the left and cool from the right: each adds its own diffuse and specular term.',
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
};

// The lecture's points, one preset each (docs/links.md lists them with their links).
const STRETCH = { rotate: [0, 0, 30], scale: [1.5, 0.6, 1] };
// The similarities are lit with the naive M, which is right for them; the error view is one toggle away.
const NAIVE = { normalMatrix: 'naive' };
const ONE_TOGGLE = ' Its normal error is 0° (dark blue) everywhere: show it with the button below.';
/** @type {StepAction[]} */
const SHOW_ERROR = [{ label: 'Show the normal error', back: 'Show the lit picture', patch: { view: { output: 'normal-error' } } }];
Object.assign(PRESETS, {
  'diffuse-only': {
    caption: 'Only I_d = Σ max(l̂·n̂, 0)·l_d·m_d: the diffuse term alone, brightest where the surface faces the light and black where it turns away.',
    patch: { terms: { ambient: false, specular: false } },
  },
  'specular-only': {
    caption: 'Only I_s = Σ [l̂·n̂ > 0]·max(ĥ·n̂, 0)^s·l_s·m_s: the highlight alone, where the half-angle vector ĥ lines up with the normal.',
    patch: { terms: { ambient: false, diffuse: false } },
  },
  'phong-specular': {
    caption: 'Blinn\'s (ĥ·n̂)^s (left) beside the Phong model (right), max(r̂·v̂, 0)^s with r̂ the reflection of l̂: for the same s, Phong\'s highlight is smaller.',
    patch: { specularModel: 'phong', view: { split: 'specular' } },
  },
  'normals-are-directions': {
    caption: 'A normal is a direction, not a point: transformed by M (orange) the normals lean with the stretch; transformed by N = (M⁻¹)ᵀ (cyan) they stay perpendicular to the surface.',
    patch: { transform: STRETCH, mesh: { segments: 16 }, view: { normals: true } },
  },
  'translation-only': {
    caption: `Translation does not affect normals: the model transform here only moves the sphere, so even lit with the naive M (normals transformed by M) it is lit correctly.${ONE_TOGGLE}`,
    patch: { transform: { translate: [0.6, 0.3, -0.5] }, view: NAIVE },
    actions: SHOW_ERROR,
  },
  'rotation-only': {
    caption: `Rotation turns normals with the surface: for a rotation R, (R⁻¹)ᵀ = R, so the torus lit with the naive M is lit correctly.${ONE_TOGGLE}`,
    patch: { mesh: { kind: 'torus' }, transform: { rotate: [-40, 30, 0] }, view: NAIVE },
    actions: SHOW_ERROR,
  },
  'uniform-scale': {
    caption: `A uniform scale (0.6) only changes the length of M·n, which normalize() removes: the small sphere lit with the naive M is lit correctly.${ONE_TOGGLE}`,
    patch: { transform: { scale: [0.6, 0.6, 0.6] }, view: NAIVE },
    actions: SHOW_ERROR,
  },
  'naive-normals': {
    caption: 'The same stretched sphere twice: on the left its normals are transformed by N = (M⁻¹)ᵀ, on the right by the naive M, where they tilt toward the stretch, so the shading and the highlight land in the wrong places.',
    patch: { transform: STRETCH, view: { normalMatrix: 'naive', split: 'normal-matrix' } },
  },
  'normal-error': {
    caption: 'The angle between M·n and the correct N·n under the scale (1.5, 0.6, 1): none where the surface faces an axis of the scale, the most in between.',
    patch: { transform: STRETCH, view: { normalMatrix: 'naive', output: 'normal-error' } },
  },
  'object-space-normals': {
    caption: 'Normals left in object space (right) beside N (left): as the torus turns, N keeps the highlight toward the light, while untransformed normals ignore every rotation, so on the right each point keeps its shade and the shading turns with the torus as if painted on.',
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
    caption: 'M = R1·S·R2 on a cube: turned 40° about z, scaled (1, 0.45, 0.7), then turned again. The matrices panel decomposes M and shows N = R1·S⁻¹·R2, the same rotations with the scale inverted.',
    patch: { mesh: { kind: 'cube' }, transform: { preRotate: [0, 0, 40], scale: [1, 0.45, 0.7], rotate: [20, -30, -20] }, view: { normals: true } },
  },
  'tangent-argument': {
    caption: 'Why N works: a normal n is perpendicular to every tangent t (nᵀt = 0). M carries the tangents onto the stretched surface (M·t); N·n stays perpendicular to them, since (N·n)ᵀ(M·t) = nᵀ·NᵀM·t = nᵀt = 0 when NᵀM = I, N = (M⁻¹)ᵀ. M·n leans off the surface\'s own perpendicular ⊥. Click, or use the arrow keys, to move the point; the pixel inspector shows the numbers.',
    patch: { transform: STRETCH, view: { tangents: true } },
  },
  'derivation-stages': {
    caption: 'M = R1·S·R2 one factor at a time (Next adds one), as the matrices panel shows it: S stretches the cube, and S⁻¹ in N = R1·S⁻¹·R2 keeps its normals perpendicular to the stretched faces.',
    patch: { mesh: { kind: 'cube' }, transform: { preRotate: [0, 0, 40], scale: [1, 0.45, 0.7], rotate: [20, -30, -20] }, view: { normals: true } },
  },
  'eye-coordinates': {
    caption: 'Lighting happens in eye coordinates: the camera has orbited 50°, the light stays put in the world (the dashed X, Y, Z axes are the world\'s, the solid x, y, z the torus\'s), and p_eye, n̂, l̂ and v̂ in the pixel inspector are eye-space vectors (the eye axes, lower left).',
    patch: { camera: { yaw: 50, pitch: 20 }, mesh: { kind: 'torus' }, transform: { rotate: [-30, 0, 20] }, view: { axes: true } },
  },
  'matrix-stack': {
    caption: 'A base and an arm placed with push and pop: the base\'s scale stays inside its push/pop pair, and the arm inherits only the turn and the joint. The stack listing shows each operation with its MV.',
    patch: { scene: 'arm', mesh: { segments: 32 }, view: { axes: true } },
  },
});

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
