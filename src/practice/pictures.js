// The practice exercises' pictures, drawn by the float64 reference renderer (src/reference/): the same
// pixels in node (where the tests check that an exercise is well posed) and on the page, with no WebGL
// context besides the page's own. A picture is a PictureSpec (exercise.js): a state and how its normals
// are transformed, including the one way the page never draws them (N without the sign of det M).
import { SceneBuilder } from '../scene/scene.js';
import { renderReference } from '../reference/rasterizer.js';

const builder = new SceneBuilder();

/**
 * The scene a picture shows (its objects' normal matrices replaced for 'unsigned').
 * @param {import('./exercise.js').PictureSpec} spec
 * @returns {import('../scene/scene.js').Scene}
 */
export function pictureScene({ state, size, normals, output }) {
  const view = { ...state.view, normalMatrix: normals === 'unsigned' ? 'correct' : normals, output, split: /** @type {const} */ ('none') };
  const scene = structuredClone(builder.build({ ...state, view }, [size, size]));
  if (normals === 'unsigned') {
    // N = sign(det M)·cof(M): dropping the sign turns a mirror's normals inward.
    for (const object of scene.objects) {
      if (object.frontFace < 0) object.normalMatrix = object.normalMatrix.map((x) => -x);
    }
  }
  return scene;
}

/**
 * @param {import('./exercise.js').PictureSpec} spec
 * @returns {import('../reference/rasterizer.js').ReferenceImage}
 */
export function renderPicture(spec) {
  return renderReference(pictureScene(spec));
}
