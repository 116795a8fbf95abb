// Seeded random scenes for the accuracy tests: every mesh and shading mode, 1 to 8 lights of both
// types, shininess from 1 to 2048, non-uniform, zero and negative scales, both specular models, every
// normal-matrix mode, the error view, the arm scene and camera orbits. Valid by construction.
import { MESH_KINDS } from '../../src/scene/meshes.js';

// The kinds before the teapot, so each seed keeps its scene (tests/browser/meshes.test.js covers the teapot).
const SEEDED_KINDS = MESH_KINDS.filter((kind) => kind !== 'teapot');
import { MAX_LIGHTS, validate } from '../../src/scene/state.js';
import { random } from './random.js';

/**
 * @param {number} seed
 * @returns {object} a valid state
 */
export function randomState(seed) {
  const r = random(seed);
  const range = (a, b) => a + (b - a) * r();
  const pick = (values) => values[Math.floor(r() * values.length)];
  const round = (v, digits = 3) => Number(v.toFixed(digits));
  const color = (max = 1) => [0, 1, 2].map(() => round(range(0, max)));
  const scale = () => (r() < 0.08 ? 0 : round((r() < 0.25 ? -1 : 1) * range(0.3, 1.5)));

  const lights = Array.from({ length: 1 + Math.floor(r() * MAX_LIGHTS) }, () => {
    const type = pick(['directional', 'point']);
    return {
      enabled: r() < 0.85,
      type,
      position: type === 'point'
        ? [round(range(-4, 4)), round(range(-4, 4)), round(range(-2, 5))]
        : [round(range(-1, 1)), round(range(-1, 1)), round(range(-1, 1))],
      ambient: color(0.3),
      diffuse: color(0.9),
      specular: color(1),
    };
  });
  const patch = {
    mesh: { kind: pick(SEEDED_KINDS), segments: pick([3, 4, 6, 8, 12, 16, 24, 32, 48, 64, 96, 128]) },
    transform: {
      translate: [round(range(-0.8, 0.8)), round(range(-0.8, 0.8)), round(range(-1.5, 1.5))],
      rotate: [round(range(-180, 180), 1), round(range(-180, 180), 1), round(range(-180, 180), 1)],
      scale: [scale(), scale(), scale()],
    },
    globalAmbient: color(0.15),
    material: { ambient: color(), diffuse: color(), specular: color(), shininess: round(2 ** range(0, 11), 2) },
    lights,
    terms: { ambient: r() < 0.85, diffuse: r() < 0.85, specular: r() < 0.85 },
    shading: pick(['fragment', 'vertex']),
  };
  // The teaching modes, drawn after everything above so the earlier fields of a seed never change.
  const angles = (p, max) => [0, 1, 2].map(() => (r() < p ? round(range(-max, max), 1) : 0));
  Object.assign(patch, {
    specularModel: pick(['blinn', 'phong']),
    view: { normalMatrix: pick(['correct', 'correct', 'naive', 'object']), output: r() < 0.15 ? 'normal-error' : 'shaded' },
    scene: r() < 0.2 ? 'arm' : 'single',
    arm: { base: round(range(-180, 180), 1), elbow: round(range(-150, 150), 1) },
    camera: r() < 0.3 ? { yaw: round(range(-180, 180), 1), pitch: round(range(-85, 85), 1) } : { yaw: 0, pitch: 0 },
  });
  patch.transform.preRotate = angles(0.3, 180);
  const { state, messages } = validate(patch);
  if (messages.length) throw new Error(`randomState(${seed}) made an invalid state: ${messages.join('; ')}`);
  return state;
}
