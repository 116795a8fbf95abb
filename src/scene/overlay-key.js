// What the line overlays of one frame are, in words: the key on the picture (which colour is N·n,
// which M·n, the object's axes against the world's, each light, the inspector's arrows), listing only
// what that frame draws, and where each axis' letter goes (its tip, in the picture's own fractions, so
// the labels follow an orbit frame by frame and any resize of the picture). Pure and DOM-free: the
// page's key (src/ui/overlay-key.js) and node's tests read the same entries.
import { t } from '../i18n/i18n.js';
import {
  ARROW_COLORS, ARROW_COLORS_ON_LIGHT, AXIS_TINTS, AXIS_TINTS_ON_LIGHT, LINE_COLORS, LINE_COLORS_ON_LIGHT,
  TANGENT_COLORS, TANGENT_COLORS_ON_LIGHT, isLight, lightColor,
} from '../core/colors.js';
import { DEFAULT_AXIS_LENGTH, eyeGizmo } from './axes.js';
import { eyeToPixel } from './light-handles.js';

/**
 * One line of the key: its colours (one swatch each, followed by its name where `named`), then what
 * they are; dashed for the world's axes.
 * @typedef {object} KeyEntry
 * @property {string} id normals-correct, normals-naive, axes-object, axes-world, axes-eye, light-<i>, arrows,
 *   tangents
 * @property {{name: string, color: number[]}[]} swatches RGB in [0, 1]
 * @property {string} text after the swatches
 * @property {boolean} [named] each swatch is followed by its name (x, y, z; n̂, v̂, …)
 * @property {boolean} [dashed]
 *
 * One axis letter: x, y, z for the object's axes, X, Y, Z for the world's, and the eye gizmo's.
 * @typedef {object} AxisLabel
 * @property {string} text
 * @property {'object'|'world'|'eye'} set
 * @property {number} left from the picture's left edge, a fraction of its width
 * @property {number} top from its top edge, a fraction of its height
 * @property {number[]} color RGB, the axis' hue legible as text on the theme's label background (the
 *   world's letters too: their case tells them apart)
 */

/** @type {(c: readonly number[], t: readonly number[]) => number[]} */
const tint = (c, t) => c.map((x, k) => x * t[k]);
/** @type {(scene: import('./scene.js').Scene) => import('./scene.js').Scene[]} */
const views = (scene) => (scene.halves ? scene.halves.map((half) => half.scene) : [scene]);

/**
 * The key's entries for a frame: exactly the overlays it draws (frame-renderer.js drawView and the
 * inspector's arrows), in the colours it draws them in on the scene's background.
 * @param {import('./scene.js').Scene} scene
 * @param {{origin: number[], direction: number[]}[]|null} [arrows] the inspector's, if drawn
 * @param {'blinn'|'phong'} [specularModel] names ĥ or r̂
 * @returns {KeyEntry[]}
 */
export function keyEntries(scene, arrows = null, specularModel = scene.specularModel) {
  const light = isLight(scene.background);
  const lines = light ? LINE_COLORS_ON_LIGHT : LINE_COLORS;
  const tints = light ? AXIS_TINTS_ON_LIGHT : AXIS_TINTS;
  const shown = (/** @type {'normals'|'axes'} */ flag) => views(scene).some((view) => view.view[flag] && view.objects.length > 0);
  /** @type {KeyEntry[]} */
  const entries = [];
  if (shown('normals')) {
    entries.push({ id: 'normals-correct', swatches: [{ name: 'N·n', color: lines.correct }], text: t('controls-overlay-normals-correct') });
    entries.push({ id: 'normals-naive', swatches: [{ name: 'M·n', color: lines.naive }], text: t('controls-overlay-normals-naive') });
  }
  if (shown('axes')) {
    /** @type {(names: string, t: readonly number[]) => {name: string, color: number[]}[]} */
    const axes = (names, t) => LINE_COLORS.axes.map((c, i) => ({ name: names[i], color: tint(c, t) }));
    entries.push({ id: 'axes-object', swatches: axes('xyz', tints.object), named: true, text: t('controls-overlay-axes-object') });
    entries.push({ id: 'axes-world', swatches: axes('XYZ', tints.world), named: true, dashed: true, text: t('controls-overlay-axes-world') });
    entries.push({ id: 'axes-eye', swatches: axes('xyz', tints.eye), named: true, text: t('controls-overlay-axes-eye') });
  }
  const handles = views(scene).find((view) => view.view.lights && view.lights.length > 0);
  if (handles) {
    handles.lights.forEach((l, i) => entries.push({
      id: `light-${i + 1}`,
      swatches: [{ name: t('controls-overlay-light-name', { n: i + 1 }), color: lightColor(l.diffuse, scene.background) }],
      text: t('controls-overlay-light', { n: i + 1, type: l.type }),
    }));
  }
  if (arrows && arrows.length && scene.view.tangents) {
    // With the tangent argument on, the inspector draws its lines in the arrows' place.
    const colors = light ? TANGENT_COLORS_ON_LIGHT : TANGENT_COLORS;
    entries.push({
      id: 'tangents',
      swatches: [{ name: 'M·t', color: colors.tangent }, { name: 'M·n', color: colors.naive },
        { name: 'N·n', color: colors.correct }, { name: '⊥', color: colors.perpendicular }],
      named: true,
      text: t('controls-overlay-tangents'),
    });
  } else if (arrows && arrows.length) {
    const colors = light ? ARROW_COLORS_ON_LIGHT : ARROW_COLORS;
    const a = specularModel === 'phong' ? 'r̂' : 'ĥ';
    entries.push({
      id: 'arrows',
      swatches: [{ name: 'n̂', color: colors.n }, { name: 'v̂', color: colors.v },
        ...scene.lights.map((l, i) => ({ name: `l̂${subscript(i + 1)}`, color: lightColor(l.diffuse, scene.background) })),
        { name: a, color: colors.h }],
      named: true,
      text: t('controls-overlay-arrows'),
    });
  }
  return entries;
}

/** @param {number} n */
const subscript = (n) => String(n).replace(/\d/g, (d) => '₀₁₂₃₄₅₆₇₈₉'[Number(d)]);

const gizmo = new Float32Array(16);
const [EDGE_MIN, EDGE_MAX] = [0.02, 0.98];

/**
 * The axes' letters for a frame, at each axis' tip (a little beyond it), as fractions of the whole
 * picture: the object's x, y, z (of each object), the world's X, Y, Z and the eye gizmo's x, y, z.
 * A tip behind the eye gets no letter.
 * @param {import('./scene.js').Scene} scene
 * @returns {AxisLabel[]}
 */
export function axisLabels(scene) {
  const [width, height] = scene.viewport;
  const textTint = isLight(scene.background) ? AXIS_TINTS_ON_LIGHT.object : AXIS_TINTS.object;
  /** @type {AxisLabel[]} */
  const labels = [];
  for (const view of views(scene)) {
    if (!view.view.axes || view.objects.length === 0) continue;
    const [x0] = view.viewportOrigin;
    /** @type {(set: AxisLabel['set'], names: string, modelView: ArrayLike<number>, length: number) => void} */
    const place = (set, names, modelView, length) => {
      for (let axis = 0; axis < 3; axis++) {
        const end = /** @type {[number, number, number]} */ ([0, 0, 0]);
        end[axis] = length * 1.12; // just past the tip, so the letter does not sit on the line
        const pixel = eyeToPixel(view, eyeAt(modelView, end));
        if (!pixel || !pixel.every(Number.isFinite)) continue;
        // Kept inside the picture: a tip beyond its edge keeps its letter at the edge, toward the tip.
        const inside = (/** @type {number} */ v) => Math.min(EDGE_MAX, Math.max(EDGE_MIN, v));
        labels.push({
          text: names[axis],
          set,
          left: inside((x0 + pixel[0]) / width),
          top: inside(pixel[1] / height),
          color: tint(LINE_COLORS.axes[axis], textTint),
        });
      }
    };
    place('world', 'XYZ', view.viewMatrix, DEFAULT_AXIS_LENGTH);
    for (const object of view.objects) place('object', 'xyz', object.modelView, DEFAULT_AXIS_LENGTH);
    const gizmoLength = eyeGizmo(gizmo, view.projection, view.viewport);
    place('eye', 'xyz', gizmo, gizmoLength * 1.15);
  }
  return labels;
}

/**
 * A point under a 4×4 column-major matrix, in eye space.
 * @param {ArrayLike<number>} m
 * @param {[number, number, number]} point
 * @returns {[number, number, number]}
 */
function eyeAt(m, [x, y, z]) {
  const at = (/** @type {number} */ r) => m[r] * x + m[4 + r] * y + m[8 + r] * z + m[12 + r];
  return [at(0), at(1), at(2)];
}

