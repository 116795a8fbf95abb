// From a validated state and a viewport to what the renderer draws: the objects and their matrices
// (built with the lecture's matrix stack, every operation recorded for the page's listing) and the
// enabled lights in eye coordinates. Pure and DOM-free, so node tests and the reference renderer use
// exactly what the GPU gets.
import { mat3, mat4, vec4 } from 'gl-matrix';
import { MatrixStack } from '../math/matrix-stack.js';
import { isSimilarity, normalMatrix, orientation, similarityNormalMatrix } from '../math/normal-matrix.js';
import { SIDES, halfStates, halfViewports, pairingOf } from './split.js';

/**
 * @typedef {import('./state.js').State} State
 * @typedef {import('./meshes.js').MeshRef} MeshRef
 * @typedef {import('../lighting/equation.js').EyeLight} EyeLight
 *
 * One object as the GPU draws it. Matrices are column-major and float32-rounded (what is uploaded).
 * @typedef {object} SceneObject
 * @property {string} name 'object', or 'base' and 'arm' in the arm scene
 * @property {MeshRef} mesh
 * @property {number[]} modelView MV, 4×4
 * @property {number[]} normalMatrix the 3×3 the lighting uses: N, M or the identity (view.normalMatrix)
 * @property {number[]} correctNormalMatrix N = (M⁻¹)ᵀ up to a positive factor (see normal-matrix.js)
 * @property {number[]} naiveNormalMatrix M, the upper-left 3×3 of MV
 * @property {number} frontFace +1: counter-clockwise triangles face the viewer; -1: M mirrors, clockwise ones do
 * @property {Factors|null} factors M = R1·S·R2 as the page built it from the sliders, or null where M is
 *   a longer product (the arm scene)
 *
 * The factors of M = R1·S·R2 in the single-object scene, from the sliders' own numbers (float64): MV =
 * V·T·Rx·Ry·Rz·S·R₂, and T does not touch the 3×3, so M = (V₃·Rx·Ry·Rz)·S·R₂.
 * @typedef {object} Factors
 * @property {number[]} R1 V₃·Rx·Ry·Rz, the camera's turn times the rotate sliders, 3×3 column-major
 * @property {number[]} S the scale sliders, signs as set (the diagonal of S)
 * @property {number[]} R2 R₂ = Rx·Ry·Rz of the preRotate sliders, 3×3 column-major
 *
 * One operation on the matrix stack, with the matrix it leaves on top.
 * @typedef {object} StackOperation
 * @property {string} text e.g. 'translate(0, -0.95, 0)'
 * @property {number} depth the stack depth after it
 * @property {number[]} matrix 4×4, float32-rounded
 *
 * Everything one frame draws, as plain numbers: what the renderer uploads and the reference renderer
 * checks. Built by SceneBuilder.build() from a valid state and a viewport.
 * @typedef {object} Scene
 * @property {[number, number]} viewport drawing-buffer size in pixels (a half's own size, in a half)
 * @property {[number, number]} viewportOrigin where the viewport starts in the drawing buffer, [x, y] from
 *   the lower left: [0, 0], or the right half's first column
 * @property {number[]} background the clear colour, RGBA in [0, 1]
 * @property {number[]} projection P, 4×4, float32-rounded
 * @property {number[]} viewMatrix V, 4×4, float32-rounded
 * @property {SceneObject[]} objects drawn in order, into one depth buffer
 * @property {StackOperation[]} operations the matrix-stack listing
 * @property {EyeLight[]} lights the enabled lights, packed first, in eye coordinates
 * @property {number[]} globalAmbient g_a
 * @property {import('./state.js').Material} material
 * @property {import('./state.js').Terms} terms
 * @property {'blinn'|'phong'} specularModel
 * @property {'fragment'|'vertex'} shading
 * @property {import('./state.js').View} view the teaching views: normal-matrix mode, output, overlays
 * @property {SceneHalf[]|null} halves the split view's two halves, left then right, which are drawn instead
 *   of this scene's objects; null when the view is not split (and in a half)
 *
 * One half of the split view: a single-view scene of the half's setting at the half's viewport.
 * @typedef {object} SceneHalf
 * @property {'left'|'right'} side
 * @property {string} label what the half shows, e.g. 'M (naive)'
 * @property {[number, number]} origin the half's viewportOrigin
 * @property {Scene} scene
 */

/**
 * The clear colour behind the object, RGBA in [0, 1]: a mid grey, so that a black side (diffuse-only,
 * specular-only), the error view's dark blue 0° and the blue material all stand out from it.
 */
export const BACKGROUND = Object.freeze([0.4, 0.4, 0.4, 1]);
/**
 * The canvas' backgrounds, RGBA: the dark theme's grey (every dark-theme reference image has it) and the
 * light theme's, light enough to sit on a white slide and dark enough that the lit object, the ambient-only
 * disc and the error view's 0° colour keep their edges (the overlays use darker colours on it: core/colors.js).
 */
export const BACKGROUNDS = Object.freeze({ dark: BACKGROUND, light: Object.freeze([0.85, 0.85, 0.85, 1]) });

/**
 * The state with its background resolved: 'theme' becomes the page's theme.
 * @param {State} state
 * @param {'dark'|'light'} theme
 * @returns {State}
 */
export function themed(state, theme) {
  return state.background === 'theme' ? { ...state, background: theme } : state;
}

export const CAMERA = Object.freeze({
  fovy: Math.PI / 4,
  near: 0.1,
  far: 100,
  distance: 4, // from the target by default (state.camera.distance); state.camera turns the eye around it
  target: [0, 0, 0],
  up: [0, 1, 0],
});

/** Numbers as uploaded (float32-rounded), as a plain array; -0 becomes 0 so JSON round-trips exactly. */
/** @type {(values: ArrayLike<number>) => number[]} */
const asUploaded = (values) => Array.from(Float32Array.from(values), (v) => v + 0);

/** @type {(v: import('./state.js').Vec3) => import('./state.js').Vec3} */
const copy3 = (v) => [v[0], v[1], v[2]];

const X = [1, 0, 0];
const Y = [0, 1, 0];
const Z = [0, 0, 1];
const DEG = Math.PI / 180;
const IDENTITY3 = Object.freeze([1, 0, 0, 0, 1, 0, 0, 0, 1]);

/**
 * The eye position in world space: `distance` from the target, turned by yaw about +y and then
 * pitch up. Yaw 0, pitch 0 at the default distance is (0, 0, 4).
 * @param {{yaw: number, pitch: number, distance?: number}} camera degrees; distance CAMERA.distance if omitted
 */
export function cameraEye({ yaw, pitch, distance = CAMERA.distance }) {
  const d = distance;
  return [
    d * Math.sin(yaw * DEG) * Math.cos(pitch * DEG),
    d * Math.sin(pitch * DEG),
    d * Math.cos(yaw * DEG) * Math.cos(pitch * DEG),
  ];
}

/**
 * The view matrix V (world → eye).
 * @param {mat4} out
 * @param {{yaw: number, pitch: number, distance?: number}} [camera] state.camera
 * @returns {mat4} out
 */
export function viewMatrix(out, camera = { yaw: 0, pitch: 0 }) {
  return mat4.lookAt(out, cameraEye(camera), CAMERA.target, CAMERA.up);
}

/** @param {number} v */
const f = (v) => String(Math.round(v * 1000) / 1000);
/** @param {number[]} v */
const triple = (v) => v.map(f).join(', ');

/**
 * Rx·Ry·Rz for angles in degrees, the order the stack applies them in (float64).
 * @param {number[]} degrees [x, y, z]
 * @returns {number[]} 3×3, column-major
 */
function rotationXYZ(degrees) {
  const m = mat4.identity(new Float64Array(16));
  mat4.rotateX(m, m, degrees[0] * DEG);
  mat4.rotateY(m, m, degrees[1] * DEG);
  mat4.rotateZ(m, m, degrees[2] * DEG);
  return Array.from(mat3.fromMat4(new Float64Array(9), m));
}

/**
 * The single-object scene's M = R1·S·R2 from the sliders: R1 = V₃·Rx·Ry·Rz, S = scale, R2 = R₂.
 * @param {import('gl-matrix').ReadonlyMat4} view V
 * @param {State['transform']} transform
 * @returns {Factors}
 */
export function sliderFactors(view, transform) {
  const R1 = mat3.multiply(new Float64Array(9), mat3.fromMat4(new Float64Array(9), view), rotationXYZ(transform.rotate));
  return { R1: Array.from(R1, (v) => v + 0), S: copy3(transform.scale), R2: rotationXYZ(transform.preRotate).map((v) => v + 0) };
}

/**
 * Places the scene's objects on a matrix stack, as the lecture's render() does: load V, then the
 * scene's transform T · Rx · Ry · Rz · S · R₂, then for the arm scene a base and an arm drawn between
 * push() and pop(). Every operation is recorded with the matrix it leaves on top of the stack.
 * @param {MatrixStack} ms
 * @param {import('gl-matrix').mat4} view V
 * @param {State} state a valid state
 * @returns {{objects: {name: string, mesh: MeshRef, modelView: Float32Array, factors: Factors|null}[],
 *   operations: StackOperation[]}}
 */
export function placeObjects(ms, view, state) {
  /** @type {StackOperation[]} */
  const operations = [];
  /** @type {{name: string, mesh: MeshRef, modelView: Float32Array, factors: Factors|null}[]} */
  const objects = [];
  const note = (/** @type {string} */ text) => operations.push({ text, depth: ms.depth, matrix: asUploaded(ms.current()) });
  // Each operation and its label from the same numbers.
  /** @type {(degrees: number, axis: import('gl-matrix').ReadonlyVec3, name: string) => void} */
  const rotate = (degrees, axis, name) => {
    if (degrees !== 0) { ms.rotate(degrees * DEG, axis); note(`rotate(${f(degrees)}°, ${name})`); }
  };
  const translate = (/** @type {number[]} */ v) => { ms.translate(v); note(`translate(${triple(v)})`); };
  const scale = (/** @type {number[]} */ v) => { ms.scale(v); note(`scale(${triple(v)})`); };
  const push = () => { ms.push(); note('push'); };
  const pop = () => { ms.pop(); note('pop'); };
  /** @type {(name: string, mesh: MeshRef) => void} */
  const draw = (name, mesh) => {
    // The GPU draws with the float32 MV, so N is derived from exactly those numbers.
    objects.push({ name, mesh: { kind: mesh.kind, segments: mesh.segments }, modelView: Float32Array.from(ms.current()), factors: null });
    note(`draw ${name} (${mesh.kind})`);
  };
  const { translate: t, rotate: r, scale: s, preRotate: r2 } = state.transform;

  ms.load(view); note('load V');
  if (t.some((v) => v !== 0)) translate(t);
  rotate(r[0], X, 'x'); rotate(r[1], Y, 'y'); rotate(r[2], Z, 'z');
  if (s.some((v) => v !== 1)) scale(s);
  rotate(r2[0], X, 'x'); rotate(r2[1], Y, 'y'); rotate(r2[2], Z, 'z');

  if (state.scene === 'single') {
    draw('object', state.mesh);
    objects[0].factors = sliderFactors(view, state.transform);
    return { objects, operations };
  }
  // The arm: a flat base, and on top of it a joint that turns an arm (the scene's mesh, stretched).
  rotate(state.arm.base, Y, 'y');
  push();
  translate([0, -0.95, 0]);
  scale([0.9, 0.2, 0.9]);
  draw('base', { kind: 'cube', segments: 1 });
  pop();
  translate([0, -0.75, 0]);
  rotate(state.arm.elbow, Z, 'z');
  translate([0, 0.8, 0]);
  push();
  scale([0.25, 0.8, 0.25]);
  draw('arm', state.mesh);
  pop();
  return { objects, operations };
}

/**
 * Builds scenes frame after frame, recomputing the projection only when the viewport changed and the
 * objects' MV and N only when the placement (transform, scene, arm, camera, normal-matrix mode)
 * changed. `stats` counts that work, so tests can prove it is skipped.
 */
export class SceneBuilder {
  /** @param {{projections: number, modelViews: number, similarities: number}} [stats] counters to share */
  constructor(stats = { projections: 0, modelViews: 0, similarities: 0 }) {
    this.stack = new MatrixStack();
    /** @type {[number, number]|null} the viewport the projection was made for */
    this.viewport = null;
    /** @type {string|null} what the placement was made from */
    this.placementKey = null;
    /** @type {number[]} P for this.viewport, float32-rounded (made on the first build) */
    this.projection = [];
    /** @type {ReturnType<SceneBuilder['place']>|null} */
    this.placement = null;
    this.stats = stats;
    /** @type {SceneBuilder[]|null} the split view's halves' builders, made when first split */
    this.halfBuilders = null;
  }

  /**
   * Everything a frame needs, as plain numbers. Matrices are float32 (what is uploaded); lights are the
   * enabled ones only, in eye coordinates: `positionEye` has w = 1 for a point light and w = 0 for a
   * directional one (the direction toward the light). `objects` are drawn in order.
   * @param {State} state a valid state
   * @param {[number, number]} viewport drawing-buffer size in pixels
   * @param {[number, number]} [origin] where it starts in the drawing buffer (a half's)
   * @returns {Scene}
   */
  build(state, viewport, origin = [0, 0]) {
    const [width, height] = viewport;
    if (!this.viewport || this.viewport[0] !== width || this.viewport[1] !== height) {
      this.viewport = [width, height];
      this.projection = asUploaded(perspective(new Float64Array(16), width, height));
      this.stats.projections++;
    }
    const key = JSON.stringify([state.transform, state.scene, state.arm, state.camera, state.view.normalMatrix, state.mesh]);
    if (key !== this.placementKey) {
      this.placementKey = key;
      this.placement = this.place(state);
    }
    // Made above on the first build, and kept while the key stays the same.
    const { view, objects, operations } = /** @type {ReturnType<SceneBuilder['place']>} */ (this.placement);
    const lights = state.lights.filter((l) => l.enabled).map((l) => {
      const w = l.type === 'point' ? 1 : 0;
      const eye = vec4.transformMat4(new Float64Array(4), [...l.position, w], view);
      return {
        type: l.type,
        positionEye: asUploaded(eye),
        ambient: l.ambient.slice(),
        diffuse: l.diffuse.slice(),
        specular: l.specular.slice(),
      };
    });
    return {
      viewport: [width, height],
      viewportOrigin: [origin[0], origin[1]],
      // 'theme' left unresolved (node, the reference renderer's own tests) is the dark theme's.
      background: (/** @type {Record<string, readonly number[]|undefined>} */ (BACKGROUNDS)[state.background] ?? BACKGROUND).slice(),
      projection: this.projection,
      viewMatrix: asUploaded(view),
      objects,
      operations,
      lights,
      globalAmbient: state.globalAmbient.slice(),
      material: {
        ...state.material,
        ambient: copy3(state.material.ambient),
        diffuse: copy3(state.material.diffuse),
        specular: copy3(state.material.specular),
      },
      terms: { ...state.terms },
      specularModel: state.specularModel,
      shading: state.shading,
      view: { ...state.view },
      halves: this.halves(state, viewport),
    };
  }

  /**
   * The split view's halves: each half's setting drawn as a single view in its half of the viewport,
   * by a builder of its own (so each keeps its own cached projection and placement).
   * @param {State} state
   * @param {[number, number]} viewport
   * @returns {SceneHalf[]|null}
   */
  halves(state, viewport) {
    const pairing = pairingOf(state.view.split);
    if (!pairing) return null;
    const builders = (this.halfBuilders ??= SIDES.map(() => new SceneBuilder(this.stats)));
    const states = halfStates(state);
    return halfViewports(viewport).map(({ origin, size }, i) => ({
      side: SIDES[i],
      label: pairing[i].label,
      origin,
      scene: builders[i].build(states[i], size, origin),
    }));
  }

  /**
   * The view matrix and every object with its MV, N (correct, naive, and the one used) and front face.
   * @param {State} state
   * @returns {{view: import('gl-matrix').mat4, operations: StackOperation[], objects: SceneObject[]}}
   */
  place(state) {
    this.stats.modelViews++;
    const view = viewMatrix(new Float64Array(16), state.camera);
    const { objects, operations } = placeObjects(this.stack, view, state);
    return {
      view,
      operations,
      objects: objects.map(({ name, mesh, modelView: mv, factors }) => {
        // A similarity (rotation, translation, uniform scale, mirror) has N = M up to a positive factor.
        const similar = isSimilarity(mv);
        if (similar) this.stats.similarities++;
        const correct = asUploaded(similar ? similarityNormalMatrix(new Float64Array(9), mv) : normalMatrix(new Float64Array(9), mv));
        const naive = asUploaded(mat3.fromMat4(new Float64Array(9), mv));
        const used = { correct, naive, object: IDENTITY3.slice() }[state.view.normalMatrix];
        return {
          name,
          mesh,
          modelView: asUploaded(mv),
          normalMatrix: used,
          correctNormalMatrix: correct,
          naiveNormalMatrix: naive,
          // +1: counter-clockwise triangles face the viewer; -1: M mirrors space, so clockwise ones do.
          frontFace: orientation(mv),
          factors,
        };
      }),
    };
  }
}

/**
 * The projection P: perspective with CAMERA.fovy across the viewport's shorter side, so a viewport
 * taller than wide (a half of the split view) keeps the whole object's width in sight.
 * @param {mat4} out
 * @param {number} width
 * @param {number} height
 * @returns {mat4} out
 */
export function perspective(out, width, height) {
  const aspect = width / height;
  const fovy = aspect < 1 ? 2 * Math.atan(Math.tan(CAMERA.fovy / 2) / aspect) : CAMERA.fovy;
  return mat4.perspective(out, fovy, aspect, CAMERA.near, CAMERA.far);
}

/**
 * A one-off scene (tests, the reference renderer): see SceneBuilder.build.
 * @param {State} state a valid state
 * @param {[number, number]} viewport
 * @returns {Scene}
 */
export function buildScene(state, viewport) {
  return new SceneBuilder().build(state, viewport);
}
