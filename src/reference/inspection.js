// The pixel inspector's float64 part, without the DOM: what the lecture's equation computes at a pixel
// of a scene, next to what the GPU wrote there. The surface point comes from the reference rasterizer
// (the same snapping, fill rule and depth test as the GPU, src/reference/locator.js), the numbers from
// the shared equation (src/lighting/equation.js), and the arrows the frame draws from them. One
// PixelLocator serves every lookup, so a frame that changes only the lighting reuses the geometry.
// The renderer's engine runs it beside the frame that shows it (src/render/engine.js), in a worker or
// on the page; src/ui/inspector.js only shows its results.
import { ARROW_COLORS, ARROW_COLORS_ON_LIGHT, TANGENT_COLORS, TANGENT_COLORS_ON_LIGHT, isLight, lightColor } from '../core/colors.js';
import { halfAt } from '../scene/split.js';
import { eyeToPixel } from '../scene/light-handles.js';
import { explainShading } from '../lighting/equation.js';
import { angleDegrees } from '../lighting/normal-error.js';
import { tangentArgument } from '../math/tangent-argument.js';
import { PixelLocator } from './locator.js';
import { drawCalls } from './pipeline.js';

/**
 * @typedef {import('../scene/scene.js').Scene} Scene
 * @typedef {import('./locator.js').PixelInspection} PixelInspection
 * @typedef {ReturnType<typeof explainShading>} Explained
 * @typedef {{origin: number[], direction: number[], color: readonly number[], length?: number, line?: boolean}} Arrow
 * @typedef {{side: 'left'|'right', label: string, pixel: number[]}} Half
 *
 * The tangent argument at the inspected point: the numbers the panel shows, with the M they come from.
 * @typedef {import('../math/tangent-argument.js').TangentArgument & {M: number[], point: number[]}} TangentInspection
 *   M: the upper-left 3×3 of the object's MV, column-major; point: p_eye, where the lines start
 *
 * One lookup of a pixel, as plain data (it crosses from a worker to the page): the pixel, the surface
 * point under it and, in a lit view, the equation there and the arrows the frame draws; the GPU's colour
 * is added by the frame that read it.
 * @typedef {object} Lookup
 * @property {number} x
 * @property {number} y
 * @property {PixelInspection|null} hit null on the background
 * @property {Explained|null} explained the equation's numbers (lit views)
 * @property {Arrow[]|null} arrows what the frame draws over the pixel, or null (the background, the
 *   error view, a half of the split view)
 * @property {TangentInspection|null} tangent the tangent argument at the point (view.tangents)
 * @property {Half|null} half the split view's half the pixel is in, its label and the pixel within it
 * @property {number[]} [gpu] RGBA the GPU wrote there, before the arrows
 *
 * @typedef {{builds: number, grids: number, lookups: number, visited: number}} LocatorStats
 */

/**
 * The pixel kept inside the viewport.
 * @param {Scene} scene
 * @param {readonly number[]} pixel
 * @returns {[number, number]}
 */
export function clampPixel(scene, pixel) {
  const [width, height] = scene.viewport;
  return [Math.min(Math.max(pixel[0], 0), width - 1), Math.min(Math.max(pixel[1], 0), height - 1)];
}

/**
 * In the split view, the half under a pixel: a single view of its own, inspected there.
 * @param {Scene} scene
 * @param {number} x
 * @param {number} y
 * @returns {{view: Scene, half: Half|null}}
 */
export function viewAt(scene, x, y) {
  const inHalf = scene.halves ? halfAt(scene.halves, x) : null;
  if (!inHalf) return { view: scene, half: null };
  return { view: inHalf.half.scene, half: { side: inHalf.half.side, label: inHalf.half.label, pixel: [inHalf.x, y] } };
}

/** The inspector's lookups, with the locators (and their caches) they share. */
export class PixelInspector {
  constructor() {
    this.locator = new PixelLocator();
    // One more for each half of the split view, so that moving between the halves rebuilds no geometry.
    this.halfLocators = { left: new PixelLocator(), right: new PixelLocator() };
  }

  /**
   * The surface point under a pixel of `scene` (kept inside the viewport) and, in a lit view, the
   * equation there and the arrows to draw.
   * @param {Scene} scene
   * @param {readonly number[]} selected [x, y], y from the top
   * @param {number} subpixelBits the GPU's gl.SUBPIXEL_BITS
   * @returns {Lookup}
   */
  lookup(scene, selected, subpixelBits) {
    const [x, y] = clampPixel(scene, selected);
    // A half's arrows are not drawn: the overlay pass draws in the whole canvas' view.
    const { view, half } = viewAt(scene, x, y);
    const hit = (half ? this.halfLocators[half.side] : this.locator).locate(view, half ? half.pixel[0] : x, y, { subpixelBits });
    const explained = hit && view.view.output !== 'normal-error' ? explainShading(hit.positionEye, hit.normalEye, view) : null;
    const tangent = hit && view.view.tangents ? tangentAt(view, hit) : null;
    // The tangent argument's lines take the arrows' place: n̂, v̂, l̂ and ĥ would hide the three normals.
    const arrows = half ? null : tangent ? tangentArrows(tangent, scene) : explained ? arrowsOf(explained, scene) : null;
    return { x, y, hit, explained, arrows, tangent, half };
  }

  /** @returns {LocatorStats} the locators' counters summed: geometries built, grids, lookups, triangles visited */
  get stats() {
    const all = [this.locator, this.halfLocators.left, this.halfLocators.right].map((l) => l.stats);
    const keys = /** @type {(keyof LocatorStats)[]} */ (Object.keys(this.locator.stats));
    return /** @type {LocatorStats} */ (Object.fromEntries(keys.map((k) => [k, all.reduce((n, s) => n + s[k], 0)])));
  }
}

/** Eye-space lengths of the tangent argument's lines (the sphere has radius 1): the perpendicular
 * reaches past N·n, which lies along it, so both show; the tangents run both ways from the point. */
const NORMAL_LENGTH = 0.5;
const PERPENDICULAR_LENGTH = 0.7;
const TANGENT_LENGTH = 0.45;
/** Where the default point may be: its normal at least this cosine toward the eye, off the silhouette. */
const MIN_FACING = 0.5;

/**
 * The tangent argument at a hit: M from its object's MV, n the mesh's interpolated normal there.
 * The tangent plane is the plane perpendicular to that interpolated n, not the triangle's own plane:
 * n is the normal the lighting transforms, and only for tangents of its own plane is nᵀt = 0, the
 * premise of the proof. On a smooth mesh the two planes differ by a fraction of a degree.
 * @param {Scene} view the scene or the split view's half the hit is in
 * @param {PixelInspection} hit
 * @returns {TangentInspection}
 */
export function tangentAt(view, hit) {
  const mv = view.objects[hit.object].modelView;
  const M = [mv[0], mv[1], mv[2], mv[4], mv[5], mv[6], mv[8], mv[9], mv[10]];
  return { ...tangentArgument(M, hit.normalObject), M, point: hit.positionEye.slice() };
}

/** @type {(v: ArrayLike<number>) => number[]} */
const unitOf = (v) => {
  const l = Math.hypot(v[0], v[1], v[2]);
  return l > 0 && Number.isFinite(l) ? [v[0] / l, v[1] / l, v[2] / l] : [0, 0, 0];
};

/**
 * The tangent argument's lines from p_eye: the perpendicular first (N·n is drawn over it), N·n, M·n,
 * and the two tangents M·t₁, M·t₂ as lines through the point.
 * @param {TangentInspection} tangent
 * @param {Scene} scene
 * @returns {Arrow[]}
 */
export function tangentArrows({ point, perpendicular, Nn, Mn, Mt }, scene) {
  const colors = isLight(scene.background) ? TANGENT_COLORS_ON_LIGHT : TANGENT_COLORS;
  /** @type {Arrow[]} */
  const arrows = [];
  if (perpendicular) arrows.push({ origin: point, direction: perpendicular, color: colors.perpendicular, length: PERPENDICULAR_LENGTH });
  arrows.push({ origin: point, direction: unitOf(Nn), color: colors.correct, length: NORMAL_LENGTH });
  arrows.push({ origin: point, direction: unitOf(Mn), color: colors.naive, length: NORMAL_LENGTH });
  for (const t of Mt) arrows.push({ origin: point, direction: unitOf(t), color: colors.tangent, length: TANGENT_LENGTH, line: true });
  return arrows;
}

/**
 * The pixel of the mesh vertex where M·n is furthest from N·n, the angle weighted by how squarely the
 * surface faces the eye there (a point near the silhouette would send its lines out of the picture and
 * show its tangents end-on), or null (a split view, nothing facing the eye, a point off the canvas).
 * @param {Scene} scene
 * @returns {[number, number]|null}
 */
export function worstPixel(scene) {
  if (scene.halves || scene.objects.length === 0) return null;
  const [width, height] = scene.viewport;
  let best = -Infinity;
  /** @type {[number, number]|null} */
  let chosen = null;
  for (const { mesh: { positions, normals }, modelView: T, naiveNormalMatrix: M, correctNormalMatrix: C } of drawCalls(scene)) {
    for (let i = 0; i < positions.length / 3; i++) {
      const [x, y, z] = [positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]];
      const [nx, ny, nz] = [normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]];
      const p = [0, 1, 2].map((r) => T[r] * x + T[4 + r] * y + T[8 + r] * z + T[12 + r]);
      const Mn = [0, 1, 2].map((r) => M[r] * nx + M[3 + r] * ny + M[6 + r] * nz);
      const Cn = unitOf([0, 1, 2].map((r) => C[r] * nx + C[3 + r] * ny + C[6 + r] * nz));
      const facing = -(Cn[0] * p[0] + Cn[1] * p[1] + Cn[2] * p[2]) / Math.hypot(p[0], p[1], p[2]);
      if (!(facing >= MIN_FACING)) continue;
      const score = angleDegrees(Mn, Cn) * facing;
      if (!(score > best)) continue;
      const at = eyeToPixel(scene, /** @type {[number, number, number]} */ (p));
      if (!at || !(at[0] >= 0 && at[0] < width && at[1] >= 0 && at[1] < height)) continue;
      best = score;
      chosen = [Math.floor(at[0]), Math.floor(at[1])];
    }
  }
  return chosen;
}

/** The arrows' colours on a scene's background: darker ones on the light theme's. */
export const arrowColors = (/** @type {Scene} */ scene) => (isLight(scene.background) ? ARROW_COLORS_ON_LIGHT : ARROW_COLORS);

/** Each light's l̂ colour: its own (its handle's), as the scene's lights are packed. */
export const lightArrowColors = (/** @type {Scene} */ scene) => scene.lights.map((light) => lightColor(light.diffuse, scene.background));

/**
 * The arrows for explained vectors: n̂ and v̂, then each light's l̂ (in the light's colour) and ĥ (or r̂), from p_eye.
 * @param {Explained} explained
 * @param {Scene} scene
 * @returns {Arrow[]}
 */
export function arrowsOf({ p, n, v, lights }, scene) {
  const colors = arrowColors(scene);
  const own = lightArrowColors(scene);
  /** @type {(direction: number[], color: readonly number[]) => Arrow} */
  const arrow = (direction, color) => ({ origin: p, direction, color });
  return [arrow(n, colors.n), arrow(v, colors.v),
    ...lights.flatMap((l, i) => [arrow(l.l, own[i] ?? colors.l), arrow(l.specularVector, colors.h)])];
}
