// Analytic ground truth for the sphere: ray-cast the exact transformed unit sphere through every
// pixel centre and shade it with its exact normal, (M⁻¹)ᵀ·p_object in float64. Compared with the
// tessellated mesh it measures the error that the triangles and the shading mode add.
import { mat3, mat4, vec3 } from 'gl-matrix';
import { newTerms, shade } from '../lighting/equation.js';
import { to8bit } from './rasterizer.js';

/**
 * @param {import('../scene/scene.js').Scene} scene a scene whose first object is a sphere with an invertible M
 * @returns {import('./rasterizer.js').ReferenceImage} coverage is 1 where the sphere is hit; the
 *   sphere is one smooth surface, so `triangle` is 0 there (-1 elsewhere) and there are no corners
 */
export function renderAnalyticSphere(scene) {
  const [width, height] = scene.viewport;
  const mv = Float64Array.from(scene.objects[0].modelView);
  const P = scene.projection;
  const inverse = mat4.invert(new Float64Array(16), mv);
  const normalMatrix = inverse && mat3.transpose(new Float64Array(9), mat3.fromMat4(new Float64Array(9), inverse));
  if (!inverse || !normalMatrix) throw new Error('renderAnalyticSphere(): the model-view matrix is singular');
  const inverseProjection = mat4.invert(new Float64Array(16), Float64Array.from(scene.projection));
  if (!inverseProjection) throw new Error('renderAnalyticSphere(): the projection matrix is singular');

  const rgba = new Uint8ClampedArray(width * height * 4);
  const bg = scene.background.map(to8bit);
  const coverage = new Uint8Array(width * height);
  const triangle = new Int32Array(width * height).fill(-1);
  const terms = newTerms();
  const color = [0, 0, 0];
  const o = [inverse[12], inverse[13], inverse[14]]; // the eye (origin) in object space
  for (let row = 0; row < height; row++) {
    for (let px = 0; px < width; px++) {
      const pixel = row * width + px;
      rgba.set(bg, pixel * 4);
      // The pixel centre on the near plane, in eye space: the ray's direction from the eye.
      const nx = (2 * (px + 0.5)) / width - 1;
      const ny = 1 - (2 * (row + 0.5)) / height;
      const d = unproject(inverseProjection, nx, ny);
      const dObject = [
        inverse[0] * d[0] + inverse[4] * d[1] + inverse[8] * d[2],
        inverse[1] * d[0] + inverse[5] * d[1] + inverse[9] * d[2],
        inverse[2] * d[0] + inverse[6] * d[1] + inverse[10] * d[2],
      ];
      const a = dot(dObject, dObject);
      const b = 2 * dot(o, dObject);
      const c = dot(o, o) - 1;
      const disc = b * b - 4 * a * c;
      if (disc < 0) continue;
      // The nearer root, computed without cancellation. d reaches the near plane at t = 1.
      const q = -0.5 * (b + Math.sign(b || 1) * Math.sqrt(disc));
      const t = Math.min(q / a, c / q);
      if (!(t >= 1)) continue; // behind the near plane: the GPU clips it, and the inside is culled
      const pEye = [t * d[0], t * d[1], t * d[2]];
      // Beyond the far plane: clip z > clip w (the projection's third and fourth rows).
      if (P[2] * pEye[0] + P[6] * pEye[1] + P[10] * pEye[2] + P[14] > P[3] * pEye[0] + P[7] * pEye[1] + P[11] * pEye[2] + P[15]) continue;
      const pObject = [o[0] + t * dObject[0], o[1] + t * dObject[1], o[2] + t * dObject[2]];
      const nEye = [
        normalMatrix[0] * pObject[0] + normalMatrix[3] * pObject[1] + normalMatrix[6] * pObject[2],
        normalMatrix[1] * pObject[0] + normalMatrix[4] * pObject[1] + normalMatrix[7] * pObject[2],
        normalMatrix[2] * pObject[0] + normalMatrix[5] * pObject[1] + normalMatrix[8] * pObject[2],
      ];
      shade(color, pEye, nEye, scene, terms);
      rgba[pixel * 4] = to8bit(color[0]);
      rgba[pixel * 4 + 1] = to8bit(color[1]);
      rgba[pixel * 4 + 2] = to8bit(color[2]);
      coverage[pixel] = 1;
      triangle[pixel] = 0;
    }
  }
  return { width, height, rgba, coverage, triangle, corners: new Uint32Array(3), tie: new Uint8Array(width * height) };
}

const { dot } = vec3;

/**
 * The point of the near plane at NDC (x, y), in eye space.
 * @param {ArrayLike<number>} inverseProjection P⁻¹, 4×4 column-major
 * @param {number} x
 * @param {number} y
 * @returns {number[]}
 */
function unproject(inverseProjection, x, y) {
  const m = inverseProjection;
  const z = -1; // the near plane in NDC
  const w = m[3] * x + m[7] * y + m[11] * z + m[15];
  return [
    (m[0] * x + m[4] * y + m[8] * z + m[12]) / w,
    (m[1] * x + m[5] * y + m[9] * z + m[13]) / w,
    (m[2] * x + m[6] * y + m[10] * z + m[14]) / w,
  ];
}
