// Why a picture is empty or black: from the built scene, the reasons nothing of the object can show,
// each with what to change, for the page's messages. Pure, so node tests check every case.
import { mat4 } from 'gl-matrix';
import { rankAtMostOne } from '../math/normal-matrix.js';
import { CUBE_HALF_SIZE, meshExtent, sphereInnerRadius } from './meshes.js';
import { CAMERA } from './scene.js';

/**
 * @typedef {import('./scene.js').Scene} Scene
 * @typedef {import('./scene.js').SceneObject} SceneObject
 */

/** The messages for why the objects cover no pixels, each given the subject ('the object', 'the object is'). */
const HIDDEN = {
  point: ({ what }) => `Nothing to see: a scale of 0 on every axis squashes ${what} to a point (M = 0), which covers no pixels. Make at least two of scale S's x, y, z non-zero.`,
  line: ({ what }) => `Nothing to see: a scale of 0 on two axes squashes ${what} to a line (M has rank 1), which covers no pixels. Make at least two of scale S's x, y, z non-zero (one 0 is fine: a flat disc).`,
  behind: ({ is }) => `Nothing to see: ${is} behind the camera (or nearer than its near plane, ${CAMERA.near} in front of the eye). Move it back in front with translate T toward 0: the camera looks at the origin from ${CAMERA.distance} away.`,
  inside: ({ is }) => `Nothing to see: ${is} around the camera. Only a surface's outside is drawn (its inside faces turn away from the eye and are culled). Move it away with translate T, or shrink it with scale S.`,
  outside: ({ is }) => `Nothing to see: ${is} outside the view (the camera sees ${Math.round(CAMERA.fovy * 180 / Math.PI)}° around the origin). Bring it back toward the centre with translate T, or turn the camera.`,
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
  const beyond = (plane) => box.every(({ clip }) => plane(clip) > 0);
  const planes = [(c) => c[0] - c[3], (c) => -c[0] - c[3], (c) => c[1] - c[3], (c) => -c[1] - c[3], (c) => c[2] - c[3]];
  if (planes.some(beyond)) return 'outside';
  return eyeInside(object) ? 'inside' : null;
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

const lit = (a, b) => a.some((v, i) => v * b[i] > 0);

/**
 * Why every lit pixel is black: no term of I = I_a + I_d + I_s can add light. Null where one can.
 * Only colours count here; a light that happens to face away is a picture worth seeing.
 * @param {Scene} scene
 * @returns {string|null}
 */
function black({ terms, lights, material, globalAmbient }) {
  const ambient = terms.ambient && (globalAmbient.some((v) => v > 0) || lights.some((l) => lit(l.ambient, material.ambient)));
  const diffuse = terms.diffuse && lights.some((l) => lit(l.diffuse, material.diffuse));
  const specular = terms.specular && lights.some((l) => lit(l.specular, material.specular));
  if (ambient || diffuse || specular) return null;
  if (!terms.ambient && !terms.diffuse && !terms.specular) {
    return 'The object is black: all three terms of I = I_a + I_d + I_s are switched off. Switch a term on (the I_a, I_d, I_s boxes).';
  }
  const why = [
    lights.length === 0 ? 'no light is on' : 'each light\'s colours times the material\'s are 0 for the terms that are on',
    terms.ambient ? 'the global ambient g_a is 0' : 'the ambient term is off',
  ];
  return `The object is black: no term of I = I_a + I_d + I_s adds any light (${why.join(', and ')}). Turn a light on (or raise its colours and the material's), or raise g_a with the ambient term on.`;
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
    const subject = scene.objects.length === 1
      ? { what: 'the object', is: 'the object is' }
      : { what: 'the base and the arm', is: 'the base and the arm are' };
    return [...new Set(reasons)].map((r) => HIDDEN[r](subject));
  }
  // The error view colours the angle between two normals; the lights play no part in it.
  const dark = scene.view.output === 'shaded' ? black(scene) : null;
  return dark ? [dark] : [];
}
