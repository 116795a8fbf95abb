// The lecture's lighting equation in float64: the single CPU copy of what shaders/lighting.glsl
// computes, term for term (eye space, l̂, v̂, ĥ, the [l̂·n̂ > 0] gate, the same guards, clamp to [0, 1]).
// The reference renderer uses it, and so can anything that explains a pixel.

import { vec3 } from 'gl-matrix';

/**
 * An enabled light in eye coordinates, as the shaders get it.
 * @typedef {object} EyeLight
 * @property {'directional'|'point'} type
 * @property {number[]} positionEye [x, y, z, w]: w = 1 for a point light's position, w = 0 for the
 *   direction toward a directional light (float32-rounded, as uploaded)
 * @property {number[]} ambient l_a,i, RGB
 * @property {number[]} diffuse l_d,i
 * @property {number[]} specular l_s,i
 *
 * @typedef {object} MaterialInputs
 * @property {number[]} ambient m_a
 * @property {number[]} diffuse m_d
 * @property {number[]} specular m_s
 * @property {number} shininess s
 *
 * The lighting part of a scene (scene/scene.js builds the whole Scene).
 * @typedef {object} LightingInputs
 * @property {EyeLight[]} lights the enabled lights, in eye space
 * @property {number[]} globalAmbient g_a
 * @property {MaterialInputs} material
 * @property {{ambient: boolean, diffuse: boolean, specular: boolean}} terms
 * @property {'blinn'|'phong'} [specularModel] 'blinn' if omitted
 *
 * @typedef {{ambient: number[], diffuse: number[], specular: number[]}} TermArrays RGB of I_a, I_d and I_s
 */

/**
 * One light's vectors and factors at a surface point: l̂, l̂·n̂, the specular model's vector (ĥ for
 * Blinn, r̂ for Phong), its dot product before the exponent (ĥ·n̂ or r̂·v̂: specularDot) and
 * max(ĥ·n̂, 0)^s or max(r̂·v̂, 0)^s. Factors are 0 where the light adds nothing.
 * @param {{positionEye: number[]}} light
 * @param {number[]} p p_eye
 * @param {number[]} n n̂ (unit, or zero)
 * @param {number[]} v v̂ (unit)
 * @param {number} shininess s
 * @param {'blinn'|'phong'} model
 * @returns {{l: number[], ln: number, diffuse: number, specularVector: number[], specularDot: number, specular: number}}
 */
export function lightFactors(light, p, n, v, shininess, model = 'blinn') {
  const [lx0, ly0, lz0, w] = light.positionEye;
  const t = w === 0 ? [lx0, ly0, lz0] : [lx0 - p[0], ly0 - p[1], lz0 - p[2]];
  const lLen = Math.hypot(t[0], t[1], t[2]);
  const none = { l: [0, 0, 0], ln: 0, diffuse: 0, specularVector: [0, 0, 0], specularDot: 0, specular: 0 };
  if (lLen === 0) return none; // no direction: a point light at the surface, or a zero direction
  const l = [t[0] / lLen, t[1] / lLen, t[2] / lLen];
  const ln = dot(l, n);
  let specularVector;
  let base;
  if (model === 'phong') {
    // r̂ = 2(n̂·l̂)n̂ − l̂, the reflection of l̂ about n̂ (already unit length).
    specularVector = [2 * ln * n[0] - l[0], 2 * ln * n[1] - l[1], 2 * ln * n[2] - l[2]];
    base = dot(specularVector, v);
  } else {
    const h = [l[0] + v[0], l[1] + v[1], l[2] + v[2]];
    const hLen = Math.hypot(h[0], h[1], h[2]);
    // l̂ = -v̂ leaves ĥ undefined: ĥ = 0, no highlight.
    specularVector = hLen > 0 ? [h[0] / hLen, h[1] / hLen, h[2] / hLen] : [0, 0, 0];
    base = dot(specularVector, n);
  }
  if (ln <= 0) return { l, ln, diffuse: 0, specularVector, specularDot: base, specular: 0 }; // the [l̂·n̂ > 0] gate
  return { l, ln, diffuse: ln, specularVector, specularDot: base, specular: Math.max(base, 0) ** shininess };
}

const { dot } = vec3;

/**
 * n̂ and v̂ at a surface point, with the shader's guards: a zero normal stays zero (it faces no
 * light), and a point at the eye looks along +z.
 * @param {ArrayLike<number>} positionEye
 * @param {ArrayLike<number>} normalEye any length
 */
export function surfaceVectors(positionEye, normalEye) {
  const nLen = Math.hypot(normalEye[0], normalEye[1], normalEye[2]);
  const n = nLen > 0 ? [normalEye[0] / nLen, normalEye[1] / nLen, normalEye[2] / nLen] : [0, 0, 0];
  const pLen = Math.hypot(positionEye[0], positionEye[1], positionEye[2]);
  const v = pLen > 0 ? [-positionEye[0] / pLen, -positionEye[1] / pLen, -positionEye[2] / pLen] : [0, 0, 1];
  return { p: [positionEye[0], positionEye[1], positionEye[2]], n, v };
}

/**
 * I_a = g_a + Σ l_a,i · m_a (componentwise): the same at every surface point, so the renderer
 * uploads it whole (writeLightingUniforms) and lightingTerms() starts from it.
 * @param {number[]|Float32Array} out RGB
 * @param {Pick<LightingInputs, 'lights'|'globalAmbient'|'material'>} scene
 * @returns out
 */
export function ambientTerm(out, { lights, globalAmbient, material }) {
  for (let c = 0; c < 3; c++) {
    let sum = globalAmbient[c];
    for (const light of lights) sum += light.ambient[c] * material.ambient[c];
    out[c] = sum;
  }
  return out;
}

/**
 * Each term of the equation at one surface point, before the clamp.
 * @param {{ambient: number[], diffuse: number[], specular: number[]}} out three RGB arrays, overwritten
 * @param {ArrayLike<number>} positionEye p_eye
 * @param {ArrayLike<number>} normalEye the normal in eye space, any length (it is normalized here)
 * @param {LightingInputs} scene
 * @returns out
 */
export function lightingTerms(out, positionEye, normalEye, scene) {
  const { p, n, v } = surfaceVectors(positionEye, normalEye);
  const { material } = scene;
  const d = out.diffuse;
  const s = out.specular;
  ambientTerm(out.ambient, scene);
  for (let c = 0; c < 3; c++) { d[c] = 0; s[c] = 0; }
  for (const light of scene.lights) {
    const k = lightFactors(light, p, n, v, material.shininess, scene.specularModel);
    for (let c = 0; c < 3; c++) {
      d[c] += k.diffuse * light.diffuse[c] * material.diffuse[c];
      s[c] += k.specular * light.specular[c] * material.specular[c];
    }
  }
  return out;
}

/**
 * Everything behind one pixel's colour, for the pixel inspector: the vectors, each light's terms, the
 * sums and the clamped result (the same numbers shade() computes).
 * @param {ArrayLike<number>} positionEye
 * @param {ArrayLike<number>} normalEye
 * @param {LightingInputs} scene
 */
export function explainShading(positionEye, normalEye, scene) {
  const { p, n, v } = surfaceVectors(positionEye, normalEye);
  const { material } = scene;
  /** @type {(k: number, a: ArrayLike<number>, b: ArrayLike<number>) => number[]} */
  const times = (k, a, b) => [0, 1, 2].map((c) => k * a[c] * b[c]);
  const lights = scene.lights.map((light) => {
    const k = lightFactors(light, p, n, v, material.shininess, scene.specularModel);
    return {
      ...k,
      ambient: times(1, light.ambient, material.ambient),
      diffuseTerm: times(k.diffuse, light.diffuse, material.diffuse),
      specularTerm: times(k.specular, light.specular, material.specular),
    };
  });
  const terms = lightingTerms(newTerms(), positionEye, normalEye, scene);
  return { p, n, v, lights, terms, color: shade([0, 0, 0], positionEye, normalEye, scene) };
}

/**
 * I = clamp(I_a + I_d + I_s, 0, 1), with the terms that are switched off left out.
 * @template {number[]|Float64Array} T
 * @param {T} out RGB
 * @param {ArrayLike<number>} positionEye
 * @param {ArrayLike<number>} normalEye
 * @param {LightingInputs} scene
 * @param {{ambient: number[], diffuse: number[], specular: number[]}} [scratch] reused term arrays
 * @returns {T} out
 */
export function shade(out, positionEye, normalEye, scene, scratch = newTerms()) {
  const t = lightingTerms(scratch, positionEye, normalEye, scene);
  const { ambient, diffuse, specular } = scene.terms;
  for (let c = 0; c < 3; c++) {
    const sum = (ambient ? t.ambient[c] : 0) + (diffuse ? t.diffuse[c] : 0) + (specular ? t.specular[c] : 0);
    out[c] = Math.min(1, Math.max(0, sum));
  }
  return out;
}

/** Scratch arrays for lightingTerms(). */
export function newTerms() {
  return { ambient: [0, 0, 0], diffuse: [0, 0, 0], specular: [0, 0, 0] };
}
