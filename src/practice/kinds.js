// The kinds of practice exercise, in the order of the Practice view's tabs: the normal matrix, its
// pictures, the lighting equation by hand, the highlight, the inverses. Each kind's check() is its
// judge behind the one guard of check.js.
import { normalMatrixKind } from './normal-matrix.js';
import { whichPictureKind } from './which-picture.js';
import { lightPixelKind } from './light-pixel.js';
import { highlightKind } from './highlight.js';
import { inverseKind } from './inverse.js';

/** @type {import('./exercise.js').ExerciseKind[]} */
export const KINDS = [normalMatrixKind, whichPictureKind, lightPixelKind, highlightKind, inverseKind];

/**
 * @param {string} id
 * @returns {import('./exercise.js').ExerciseKind}
 */
export function kindById(id) {
  const kind = KINDS.find((k) => k.id === id);
  if (!kind) throw new Error(`no exercise kind "${id}" (kinds: ${KINDS.map((k) => k.id).join(', ')})`);
  return kind;
}
