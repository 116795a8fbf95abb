// Why a picture is empty or black: from the built scene, the reasons nothing of the object can show,
// each with what to change, for the page's messages. Pure, so node tests check every case.
import { mat4 } from 'gl-matrix';
import { rankAtMostOne } from '../math/normal-matrix.js';
import { CUBE_HALF_SIZE, meshExtent, sphereInnerRadius } from './meshes.js';
import { CAMERA } from './scene.js';
import { decimalSeparator, t } from '../i18n/i18n.js';

/**
 * @typedef {import('./scene.js').Scene} Scene
 * @typedef {import('./scene.js').SceneObject} SceneObject
 */

/**
 * The messages for why the objects cover no pixels (src/locales/<language>/explain.ftl), each given the
 * subject: 'object' (one object) or 'arm' (the base and the arm), made when they are shown.
 * @type {Record<'point'|'line'|'behind'|'inside'|'outside'|'edge-on'|'tiny', (subject: string) => string>}
 */
const HIDDEN = {
  point: (subject) => t('explain-point', { subject }),
  line: (subject) => t('explain-line', { subject }),
  behind: (subject) => t('explain-behind', { subject, near: CAMERA.near, distance: CAMERA.distance }),
  inside: (subject) => t('explain-inside', { subject }),
  outside: (subject) => t('explain-outside', { subject, angle: Math.round(CAMERA.fovy * 180 / Math.PI) }),
  'edge-on': (subject) => t('explain-edge-on', { subject }),
  tiny: (subject) => t('explain-tiny', { subject }),
};

/**
 * The corners of an object's bounding box in clip coordinates, P · MV · corner.
 * @param {Scene} scene
 * @param {SceneObject} object
 * @returns {{eye: number[], clip: number[]}[]}
 */
function corners(scene, object) {
  const e = meshExtent(object.mesh.kind);
  const mv = object.modelView;
  const p = scene.projection;
  const out = [];
  for (let k = 0; k < 8; k++) {
    const c = [k & 1 ? e[0] : -e[0], k & 2 ? e[1] : -e[1], k & 4 ? e[2] : -e[2], 1];
    const eye = [0, 1, 2, 3].map((r) => mv[r] * c[0] + mv[4 + r] * c[1] + mv[8 + r] * c[2] + mv[12 + r]);
    const clip = [0, 1, 2, 3].map((r) => p[r] * eye[0] + p[4 + r] * eye[1] + p[8 + r] * eye[2] + p[12 + r] * eye[3]);
    out.push({ eye, clip });
  }
  return out;
}

/**
 * Why an object covers no pixels: squashed below a surface, its whole bounding box beyond one plane
 * of the view volume (the box holds the object, so then the object is beyond it too), or around the eye.
 * @param {Scene} scene
 * @param {SceneObject} object
 * @returns {keyof HIDDEN|null}
 */
function hidden(scene, object) {
  const mv = object.modelView;
  if (rankAtMostOne(mv)) return [0, 1, 2, 4, 5, 6, 8, 9, 10].every((i) => mv[i] === 0) ? 'point' : 'line';
  const box = corners(scene, object);
  if (box.every(({ eye }) => eye[2] > -CAMERA.near)) return 'behind';
  const beyond = (/** @type {(c: number[]) => number} */ plane) => box.every(({ clip }) => plane(clip) > 0);
  /** @type {((c: number[]) => number)[]} */
  const planes = [(c) => c[0] - c[3], (c) => -c[0] - c[3], (c) => c[1] - c[3], (c) => -c[1] - c[3], (c) => c[2] - c[3]];
  if (planes.some(beyond)) return 'outside';
  if (eyeInside(object)) return 'inside';
  if (edgeOn(mv)) return 'edge-on';
  return box.every(({ clip }) => clip[3] > 0) && pixelSpan(scene, box) < 1 ? 'tiny' : null;
}

/**
 * Whether one scale of 0 has flattened the object into a plane that holds the eye: every point of it
 * then projects onto one line of the picture, which covers no pixels. (A plane the eye is off, however
 * steeply seen, still shows as a thin shape.)
 * @param {ArrayLike<number>} mv
 */
function edgeOn(mv) {
  const c = [0, 4, 8].map((i) => [mv[i], mv[i + 1], mv[i + 2]]);
  /** @type {(a: number[], b: number[]) => number[]} */
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  /** @type {(a: number[], b: number[]) => number} */
  const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const lengths = c.map((v) => Math.hypot(...v));
  const det = dot(c[2], cross(c[0], c[1]));
  if (Math.abs(det) > 1e-6 * lengths[0] * lengths[1] * lengths[2]) return false; // M is invertible: a solid
  // The plane's normal: the longest cross product of two columns (rank 2, so one is not zero).
  const n = [cross(c[0], c[1]), cross(c[1], c[2]), cross(c[2], c[0])].reduce((a, b) => (Math.hypot(...b) > Math.hypot(...a) ? b : a));
  const t = [mv[12], mv[13], mv[14]]; // the object's origin in eye space, a point of the plane
  return Math.abs(dot(n, t)) <= 1e-5 * Math.hypot(...n) * Math.max(1, Math.hypot(...t));
}

/**
 * The larger side, in pixels, of the picture's box around the projected corners (all in front of the eye).
 * @param {Scene} scene
 * @param {{clip: number[]}[]} box corners()
 * @returns {number}
 */
function pixelSpan(scene, box) {
  const [width, height] = scene.viewport;
  const xs = box.map(({ clip }) => (clip[0] / clip[3]) * width / 2);
  const ys = box.map(({ clip }) => (clip[1] / clip[3]) * height / 2);
  return Math.max(Math.max(...xs) - Math.min(...xs), Math.max(...ys) - Math.min(...ys));
}

const inverse = new Float64Array(16);

/**
 * Whether the eye is inside a convex object (the sphere or the cube), where every face turns away
 * from it. The non-convex ones are left out: from inside the torus the far side of the ring shows.
 * @param {SceneObject} object
 */
function eyeInside({ mesh, modelView }) {
  if (mesh.kind !== 'sphere' && mesh.kind !== 'cube') return false;
  if (!mat4.invert(inverse, modelView)) return false;
  const eye = [inverse[12], inverse[13], inverse[14]]; // MV⁻¹ · (0, 0, 0, 1), in object space
  return mesh.kind === 'sphere'
    ? Math.hypot(...eye) < sphereInnerRadius(mesh.segments)
    : eye.every((v) => Math.abs(v) < CUBE_HALF_SIZE);
}

/**
 * Below this in every channel (of 1, what the canvas shows: the equation's clamped I, written as it is) a
 * pixel looks black: 0.03 is 8 of 255.
 */
export const NEAR_BLACK = 0.03;

/** @param {number} v to 3 decimals, with the locale's decimal separator */
const round = (v) => String(Math.round(v * 1000) / 1000).replace('.', decimalSeparator());
/** @param {number[]} v one number for a grey, else (r, g, b) */
const rgb = (v) => (v.every((c) => c === v[0]) ? round(v[0]) : t('explain-color', { r: round(v[0]), g: round(v[1]), b: round(v[2]) }));

/**
 * The brightest colour any pixel of the lit object can have, per channel: each term at its largest
 * (every l̂·n̂ and ĥ·n̂ = 1), summed and clamped as the shader does. Geometry can only make pixels darker.
 * @param {Scene} scene
 * @returns {{total: number[], global: number[], lights: number[]}} global: g_a·m_a;
 *   lights: what the lights add through the terms that are on
 */
function brightest({ terms, lights, material, globalAmbient }) {
  const channel = (/** @type {number} */ c) => {
    const global = terms.ambient ? globalAmbient[c] * material.ambient[c] : 0;
    let fromLights = 0;
    for (const l of lights) {
      if (terms.ambient) fromLights += l.ambient[c] * material.ambient[c];
      if (terms.diffuse) fromLights += l.diffuse[c] * material.diffuse[c];
      if (terms.specular) fromLights += l.specular[c] * material.specular[c];
    }
    return [global, fromLights];
  };
  const parts = [0, 1, 2].map(channel);
  const global = parts.map(([g]) => g);
  const fromLights = parts.map(([, l]) => l);
  return { total: parts.map(([g, l]) => Math.min(1, g + l)), global, lights: fromLights };
}

/**
 * Why every lit pixel is black, or so dark it looks black: no term of I = I_a + I_d + I_s can add
 * more than NEAR_BLACK. Null where one can. Only colours count here; a light that happens to face
 * away is a picture worth seeing.
 * @param {Scene} scene
 * @returns {string|null}
 */
function black(scene) {
  const { terms, lights, globalAmbient, material } = scene;
  const { total, global, lights: fromLights } = brightest(scene);
  if (total.some((v) => v >= NEAR_BLACK)) return null;
  if (!terms.ambient && !terms.diffuse && !terms.specular) return t('explain-terms-off');
  const lightsOn = lights.length > 0;
  const ambient = terms.ambient ? 'on' : 'off';
  if (total.every((v) => v === 0)) return t('explain-black', { lights: lightsOn ? 'zero' : 'none', ambient });
  return t('explain-nearly-black', {
    total: rgb(total), lights: lightsOn ? 'some' : 'none', added: rgb(fromLights),
    ambient, global: rgb(global), ga: rgb(globalAmbient), ma: rgb(material.ambient),
  });
}

/**
 * Messages that say why the picture shows nothing, or only a black object, and what to change: every
 * object squashed to a line or a point, behind the camera, outside the view or around it; or, in the lit view,
 * no light term that can contribute. Empty for a picture with something to see.
 * @param {Scene} scene a built scene (SceneBuilder.build)
 * @returns {string[]}
 */
export function emptyPicture(scene) {
  const reasons = scene.objects.map((object) => hidden(scene, object));
  if (reasons.every((r) => r !== null)) {
    const subject = scene.objects.length === 1 ? 'object' : 'arm';
    return [...new Set(reasons)].map((r) => HIDDEN[r](subject));
  }
  // The error view colours the angle between two normals; the lights play no part in it.
  const dark = scene.view.output === 'shaded' ? black(scene) : null;
  return dark ? [dark] : [];
}
