// From a validated state and a viewport to what the renderer draws: the matrices (built with the
// lecture's matrix stack) and the enabled lights in eye coordinates. Pure and DOM-free, so node tests
// and the reference renderer use exactly what the GPU gets.
import { mat4, vec4 } from 'gl-matrix';
import { MatrixStack } from '../math/matrix-stack.js';
import { isSimilarity, normalMatrix, orientation, similarityNormalMatrix } from '../math/normal-matrix.js';

/** The clear colour behind the object, RGBA in [0, 1]. */
export const BACKGROUND = Object.freeze([0.1, 0.1, 0.1, 1]);

export const CAMERA = Object.freeze({
  fovy: Math.PI / 4,
  near: 0.1,
  far: 100,
  eye: [0, 0, 4],
  target: [0, 0, 0],
  up: [0, 1, 0],
});

/** Numbers as uploaded (float32-rounded), as a plain array; -0 becomes 0 so JSON round-trips exactly. */
const asUploaded = (values) => Array.from(Float32Array.from(values), (v) => v + 0);

const X = [1, 0, 0];
const Y = [0, 1, 0];
const Z = [0, 0, 1];
const DEG = Math.PI / 180;

/**
 * The view matrix V (world → eye).
 * @param {mat4} out
 * @returns {mat4} out
 */
export function viewMatrix(out) {
  return mat4.lookAt(out, CAMERA.eye, CAMERA.target, CAMERA.up);
}

/**
 * Builds MV = V · T · Rx · Ry · Rz · S on a matrix stack, as the lecture's render() does.
 * @param {MatrixStack} ms
 * @param {mat4} view
 * @param {object} transform state.transform
 * @returns {mat4} ms.current() (live: copy it to keep it)
 */
export function modelView(ms, view, transform) {
  ms.load(view);
  ms.translate(transform.translate);
  ms.rotate(transform.rotate[0] * DEG, X);
  ms.rotate(transform.rotate[1] * DEG, Y);
  ms.rotate(transform.rotate[2] * DEG, Z);
  ms.scale(transform.scale);
  return ms.current();
}

/**
 * Builds scenes frame after frame, recomputing the projection only when the viewport changed and MV and N
 * only when the transform changed. `stats` counts that work, so tests can prove it is skipped.
 */
export class SceneBuilder {
  constructor() {
    this.view = viewMatrix(new Float64Array(16));
    this.stack = new MatrixStack();
    this.viewport = null;
    this.transform = null;
    this.projection = null;
    this.matrices = null; // {modelView, normalMatrix, frontFace}
    this.stats = { projections: 0, modelViews: 0, similarities: 0 };
  }

  /**
   * Everything a frame needs, as plain numbers. Matrices are float32 (what is uploaded); lights are the
   * enabled ones only, in eye coordinates: `positionEye` has w = 1 for a point light and w = 0 for a
   * directional one (the direction toward the light).
   * @param {object} state a valid state
   * @param {[number, number]} viewport drawing-buffer size in pixels
   */
  build(state, viewport) {
    const [width, height] = viewport;
    if (!this.viewport || this.viewport[0] !== width || this.viewport[1] !== height) {
      this.viewport = [width, height];
      this.projection = asUploaded(mat4.perspective(new Float64Array(16), CAMERA.fovy, width / height, CAMERA.near, CAMERA.far));
      this.stats.projections++;
    }
    if (!this.transform || !sameTransform(this.transform, state.transform)) {
      this.transform = structuredClone(state.transform);
      this.matrices = this.transformMatrices(state.transform);
    }
    const lights = state.lights.filter((l) => l.enabled).map((l) => {
      const w = l.type === 'point' ? 1 : 0;
      const eye = vec4.transformMat4(new Float64Array(4), [...l.position, w], this.view);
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
      background: BACKGROUND.slice(),
      projection: this.projection,
      ...this.matrices,
      lights,
      globalAmbient: state.globalAmbient.slice(),
      material: { ...state.material, ambient: state.material.ambient.slice(), diffuse: state.material.diffuse.slice(), specular: state.material.specular.slice() },
      terms: { ...state.terms },
      shading: state.shading,
      mesh: { kind: state.mesh.kind, segments: state.mesh.segments },
    };
  }

  transformMatrices(transform) {
    this.stats.modelViews++;
    // The GPU draws with the float32 MV, so N is derived from exactly those numbers.
    const mv = Float32Array.from(modelView(this.stack, this.view, transform));
    // A similarity (rotation, translation, uniform scale, mirror) has N = M up to a positive factor.
    const similar = isSimilarity(mv);
    if (similar) this.stats.similarities++;
    const normal = similar ? similarityNormalMatrix(new Float64Array(9), mv) : normalMatrix(new Float64Array(9), mv);
    return {
      modelView: asUploaded(mv),
      normalMatrix: asUploaded(normal),
      // +1: counter-clockwise triangles face the viewer; -1: M mirrors space, so clockwise ones do.
      frontFace: orientation(mv),
    };
  }
}

function sameTransform(a, b) {
  for (const key of ['translate', 'rotate', 'scale']) {
    for (let i = 0; i < 3; i++) if (!Object.is(a[key][i], b[key][i])) return false;
  }
  return true;
}

/** A one-off scene (tests, the reference renderer): see SceneBuilder.build. */
export function buildScene(state, viewport) {
  return new SceneBuilder().build(state, viewport);
}
