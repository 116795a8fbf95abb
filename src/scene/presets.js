// Named scenes an instructor can link to (#preset=name). Each is a patch over the default state
// with a one-sentence caption that says what it shows.
import { DEFAULT_STATE, validate } from './state.js';

const white = (k) => [k, k, k];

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
    caption: 'Scale x = −1 mirrors the cube: det M < 0, so N keeps its sign and the front faces are flipped.',
    patch: { mesh: { kind: 'cube' }, transform: { rotate: [25, 35, 0], scale: [-1, 1, 1] } },
  },
  flattened: {
    caption: 'Scale z = 0 flattens the sphere to a disc: M has no inverse, yet N (the cofactor form) still gives the disc its one normal, lit here by a point light above it.',
    patch: { transform: { rotate: [-50, 0, 0], scale: [1, 1, 0] }, lights: [{ type: 'point', position: [0, 3, 0] }] },
  },
  'per-vertex': {
    caption: 'Per-vertex (Gouraud) shading on a 24-segment sphere: the equation runs only at the vertices and the colours are interpolated, so the highlight takes the shape of the triangles.',
    patch: { shading: 'vertex', mesh: { segments: 24 } },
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

export const DEFAULT_PRESET = 'lecture';

/**
 * The full state of a preset.
 * @param {string} name a key of PRESETS
 * @returns {object} a fresh, valid state
 */
export function presetState(name) {
  const preset = PRESETS[name];
  if (!preset) throw new Error(`unknown preset '${name}'`);
  const { state, messages } = validate(preset.patch, DEFAULT_STATE);
  if (messages.length) throw new Error(`preset '${name}' is invalid: ${messages.join('; ')}`);
  return state;
}
