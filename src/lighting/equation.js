// The lecture's lighting equation in float64: the single CPU copy of what shaders/lighting.glsl
// computes, term for term (eye space, l̂, v̂, ĥ, the [l̂·n̂ > 0] gate, the same guards, clamp to [0, 1]).
// The reference renderer uses it, and so can anything that explains a pixel.

/**
 * @typedef {object} LightingInputs the lighting part of a scene (see scene/scene.js)
 * @property {{positionEye: number[], ambient: number[], diffuse: number[], specular: number[]}[]} lights enabled, in eye space
 * @property {number[]} globalAmbient g_a
 * @property {{ambient: number[], diffuse: number[], specular: number[], shininess: number}} material
 * @property {{ambient: boolean, diffuse: boolean, specular: boolean}} terms
 */

/**
 * Each term of the equation at one surface point, before the clamp.
 * @param {{ambient: number[], diffuse: number[], specular: number[]}} out three RGB arrays, overwritten
 * @param {ArrayLike<number>} positionEye p_eye
 * @param {ArrayLike<number>} normalEye the normal in eye space, any length (it is normalized here)
 * @param {LightingInputs} scene
 * @returns out
 */
export function lightingTerms(out, positionEye, normalEye, scene) {
  const [px, py, pz] = positionEye;
  const nLen = Math.hypot(normalEye[0], normalEye[1], normalEye[2]);
  const nx = nLen > 0 ? normalEye[0] / nLen : 0;
  const ny = nLen > 0 ? normalEye[1] / nLen : 0;
  const nz = nLen > 0 ? normalEye[2] / nLen : 0;
  const pLen = Math.hypot(px, py, pz);
  const vx = pLen > 0 ? -px / pLen : 0;
  const vy = pLen > 0 ? -py / pLen : 0;
  const vz = pLen > 0 ? -pz / pLen : 1;

  const { material } = scene;
  const a = out.ambient;
  const d = out.diffuse;
  const s = out.specular;
  for (let c = 0; c < 3; c++) { a[c] = scene.globalAmbient[c]; d[c] = 0; s[c] = 0; }

  for (const light of scene.lights) {
    for (let c = 0; c < 3; c++) a[c] += light.ambient[c] * material.ambient[c];
    const [lx0, ly0, lz0, w] = light.positionEye;
    const tx = w === 0 ? lx0 : lx0 - px;
    const ty = w === 0 ? ly0 : ly0 - py;
    const tz = w === 0 ? lz0 : lz0 - pz;
    const lLen = Math.hypot(tx, ty, tz);
    if (lLen === 0) continue; // no direction: a point light at the surface, or a zero direction
    const lx = tx / lLen;
    const ly = ty / lLen;
    const lz = tz / lLen;
    const ln = lx * nx + ly * ny + lz * nz;
    if (ln <= 0) continue; // the [l̂·n̂ > 0] gate
    for (let c = 0; c < 3; c++) d[c] += ln * light.diffuse[c] * material.diffuse[c];
    const hx = lx + vx;
    const hy = ly + vy;
    const hz = lz + vz;
    const hLen = Math.hypot(hx, hy, hz);
    if (hLen === 0) continue; // l̂ = -v̂ leaves ĥ undefined
    const hn = Math.max((hx * nx + hy * ny + hz * nz) / hLen, 0);
    const k = hn ** material.shininess;
    for (let c = 0; c < 3; c++) s[c] += k * light.specular[c] * material.specular[c];
  }
  return out;
}

/**
 * I = clamp(I_a + I_d + I_s, 0, 1), with the terms that are switched off left out.
 * @param {number[]|Float64Array} out RGB
 * @param {ArrayLike<number>} positionEye
 * @param {ArrayLike<number>} normalEye
 * @param {LightingInputs} scene
 * @param {{ambient: number[], diffuse: number[], specular: number[]}} [scratch] reused term arrays
 * @returns out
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
