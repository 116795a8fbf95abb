// Where the axes overlay goes: its length, and the eye gizmo's place in the lower-left corner. Shared by
// the renderer's axes (src/render/lines.js) and their letters on the picture (overlay-key.js), so a
// letter sits at the tip the GPU drew.
import { mat4 } from 'gl-matrix';

/** Axis length in the axes' own space (object or world units). */
export const DEFAULT_AXIS_LENGTH = 1.5;

/**
 * The eye-space gizmo: a translation to a point a fixed number of pixels from the lower-left corner,
 * 1 unit in front of the eye, so its axes are screen-aligned. Assumes a symmetric perspective
 * projection (mat4.perspective), where x_ndc = P[0]·x / depth and y_ndc = P[5]·y / depth.
 * @param {mat4} out the gizmo's model-view matrix
 * @param {ArrayLike<number>} projection
 * @param {[number, number]} viewport in pixels
 * @returns {number} the axis length in eye units that gives 8% of the smaller side (16 to 40 pixels)
 */
export function eyeGizmo(out, projection, [width, height]) {
  const lengthPixels = Math.min(40, Math.max(16, 0.08 * Math.min(width, height)));
  const marginPixels = 1.75 * lengthPixels;
  const depth = 1;
  mat4.fromTranslation(out, [
    (-1 + (2 * marginPixels) / width) * depth / projection[0],
    (-1 + (2 * marginPixels) / height) * depth / projection[5],
    -depth,
  ]);
  return ((2 * lengthPixels) / height) * depth / projection[5];
}
