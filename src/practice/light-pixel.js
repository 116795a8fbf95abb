// Practice, "Light a pixel by hand": the pixel inspector's inputs at one surface point (n̂, v̂, l̂ per
// light, the colours, s), and the student computes I channel by channel. The right answer is the
// page's own float64 equation (lighting/equation.js, what the shaders compute), so the exercise checks
// against exactly what the page draws. The draws are hand-friendly: unit vectors in hundredths whose
// half-angle vectors ĥ = normalize(l̂ + v̂) come out in at most four decimals, colours of one decimal.
import { vec3 } from 'gl-matrix';
import { lightFactors, lightingTerms, newTerms, shade, surfaceVectors } from '../lighting/equation.js';
import { createRandom } from './random.js';
import { parseNumbers } from './parse.js';
import { decimal, numberList } from './format.js';
import { t } from '../i18n/i18n.js';
import { guardedCheck } from './check.js';

/**
 * @typedef {import('./exercise.js').Exercise} Exercise
 * @typedef {import('./exercise.js').Answer} Answer
 * @typedef {import('./exercise.js').Verdict} Verdict
 * @typedef {import('./exercise.js').Block} Block
 * @typedef {import('../lighting/equation.js').LightingInputs} LightingInputs
 * @typedef {[number, number, number]} RGB
 *
 * One light of a draw: l̂ toward it (eye space), in front of the surface (l̂·n̂ > 0) or behind it.
 * @typedef {object} DrawnLight
 * @property {number[]} l
 * @property {RGB} ambient l_a
 * @property {RGB} diffuse l_d
 * @property {RGB} specular l_s
 *
 * Everything an exercise is made of.
 * @typedef {object} Draw
 * @property {number[]} n n̂
 * @property {number[]} v v̂, the direction from the point to the eye
 * @property {number} distance |p_eye|: p_eye = −distance·v̂
 * @property {DrawnLight[]} lights one or two
 * @property {RGB} globalAmbient g_a
 * @property {{ambient: RGB, diffuse: RGB, specular: RGB, shininess: number}} material
 *
 * What the checker needs: I (float64, 0–1) and the answers of the common mistakes that apply.
 * @typedef {object} LightPixelKey
 * @property {number[]} rgb I, clamped
 * @property {Array<{id: string, rgb: number[], message: string}>} mistakes
 */

/**
 * How far a typed channel may be from I: a channel rounded to 2 decimals is off by 0.005 at most (a
 * whole number on 0–255 by 0.5), and hand arithmetic with intermediates rounded to 2–3 decimals adds
 * about as much again. 2.5 on 0–255 is the same allowance (0.01·255 = 2.55) on a half, so that a
 * whole number three away from 255·I is out.
 */
const TOLERANCE = Object.freeze({ 1: 0.01, 255: 2.5 });

/**
 * A common mistake's answer is at least this far from I (0–1) in some channel, twice the tolerance:
 * even typed rounded it stays out of the accepted band, so a checker never takes a mistake for I.
 */
const MARGIN = 2 * TOLERANCE[1];

/** The channels' names for the parser's messages ("Channel R (red) is empty"). */
const channelNames = () => [t('practice-light-channel-r'), t('practice-light-channel-g'), t('practice-light-channel-b')];
const SHORT = ['R', 'G', 'B'];
const SUB = ['₁', '₂'];
const SHININESS = [2, 4, 5, 8, 10, 16, 20];
const ATTEMPTS = 400;
const { dot } = vec3;

/** Unit vectors whose components are hundredths a hand can multiply: 0, .28, .36, .48, .6, .64, .8, .96, 1. */
const UNIT_VECTORS = (() => {
  const parts = [0, 28, 36, 48, 60, 64, 80, 96, 100];
  const out = [];
  for (const a of parts) for (const b of parts) for (const c of parts) {
    if (a * a + b * b + c * c !== 10000) continue;
    for (const sx of a ? [1, -1] : [1]) for (const sy of b ? [1, -1] : [1]) for (const sz of c ? [1, -1] : [1]) {
      out.push([sx * a / 100, sy * b / 100, sz * c / 100]);
    }
  }
  return out;
})();

/** Whether x has at most `digits` decimals (up to float64 noise). @type {(x: number, digits: number) => boolean} */
const terminates = (x, digits) => Math.abs(x * 10 ** digits - Math.round(x * 10 ** digits)) < 1e-7;
/** @type {(a: number[], b: number[]) => boolean} */
const same = (a, b) => a.every((x, i) => x === b[i]);
/** @type {(a: number[], b: number[]) => number[]} */
const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];

/**
 * ĥ = normalize(l̂ + v̂) for the pairs of UNIT_VECTORS where it comes out in a few decimals (|l̂ + v̂| in
 * two, ĥ in four), by index l·count + v. In whole hundredths, so the test is exact: |l̂ + v̂| = k/100
 * with k² = Σ (a_i + b_i)², and ĥ_i = (a_i + b_i)/k has four decimals when k divides 10000·(a_i + b_i).
 * @returns {Map<number, number[]>}
 */
function halfVectors() {
  const count = UNIT_VECTORS.length;
  const hundredths = UNIT_VECTORS.map((u) => u.map((x) => Math.round(100 * x)));
  const halves = new Map();
  for (let i = 0; i < count; i++) {
    for (let j = 0; j < count; j++) {
      const a = hundredths[i], b = hundredths[j];
      const sum = [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
      const k = Math.round(Math.sqrt(sum[0] ** 2 + sum[1] ** 2 + sum[2] ** 2));
      if (k < 50 || k * k !== sum[0] ** 2 + sum[1] ** 2 + sum[2] ** 2) continue;
      if (sum.every((x) => (10000 * x) % k === 0)) halves.set(i * count + j, sum.map((x) => x / k));
    }
  }
  return halves;
}

/**
 * A surface point's n̂ and v̂ (v̂·n̂ ≥ 0.36: the point faces the eye) with the hand-friendly lights for
 * them: in front (l̂·n̂ ≥ 0.28) and behind (−0.8 ≤ l̂·n̂ ≤ −0.1), each with its ĥ·n̂.
 * @typedef {{n: number[], v: number[], front: number[][], behind: Array<{l: number[], hn: number}>}} Setting
 */

/** @type {Setting[]|null} built on the first draw (a few milliseconds), then kept */
let settings = null;

/** @returns {Setting[]} every n̂ (n_z ≥ 0.6) and v̂ that has at least one hand-friendly light in front */
function allSettings() {
  if (settings) return settings;
  settings = [];
  const count = UNIT_VECTORS.length;
  const halves = halfVectors();
  // Asked only for pairs that halves.has(), so never undefined.
  const halfOf = (/** @type {number} */ pair) => /** @type {number[]} */ (halves.get(pair));
  const indices = UNIT_VECTORS.map((_, i) => i);
  for (const n of UNIT_VECTORS.filter((u) => u[2] >= 0.6)) {
    for (const j of indices.filter((k) => UNIT_VECTORS[k][2] >= 0.36 && dot(UNIT_VECTORS[k], n) >= 0.36)) {
      const v = UNIT_VECTORS[j];
      // Hand-friendly: ĥ in four decimals (halves), and ĥ·n̂ too.
      const friendly = indices.filter((i) => i !== j && halves.has(i * count + j) && terminates(dot(halfOf(i * count + j), n), 4));
      const front = friendly.filter((i) => dot(UNIT_VECTORS[i], n) >= 0.28).map((i) => UNIT_VECTORS[i]);
      if (front.length === 0) continue;
      const behind = friendly.filter((i) => dot(UNIT_VECTORS[i], n) <= -0.1 && dot(UNIT_VECTORS[i], n) >= -0.8)
        .map((i) => ({ l: UNIT_VECTORS[i], hn: dot(halfOf(i * count + j), n) }));
      settings.push({ n, v, front, behind });
    }
  }
  return settings;
}

/** Which second light a draw has. */
const SECOND = ['none', 'front', 'behind', 'behind-gate', 'behind-gate', 'behind-pow'];

/**
 * One draw from the random stream (not yet checked for being well posed). A light behind the surface
 * (l̂·n̂ < 0) is where max(l̂·n̂, 0) and the gate matter, so most second lights are behind: with ĥ·n̂ > 0
 * (a forgotten gate shows), or with ĥ·n̂ < 0 and s even (so does the pow before the clamp).
 * @param {import('./random.js').Random} random
 * @returns {Draw|null} null when the drawn kind of second light has no setting
 */
function drawInputs(random) {
  /** @type {(min: number, max: number) => RGB} */
  const tenth = (min, max) => /** @type {RGB} */ ([0, 1, 2].map(() => random.int(min, max) / 10));
  const second = random.pick(SECOND);
  const shininess = random.pick(second === 'behind-pow' ? [2, 4] : SHININESS);
  /** @type {Record<string, (b: {hn: number}) => boolean>} */
  const wanted = {
    behind: () => true,
    'behind-gate': ({ hn }) => hn > 0 && hn ** shininess >= 0.1,
    'behind-pow': ({ hn }) => hn < 0 && (-hn) ** shininess >= 0.1,
  };
  const choices = allSettings().filter((c) => (second === 'front' ? c.front.length >= 2 : second === 'none' || c.behind.some(wanted[second])));
  if (choices.length === 0) return null;
  const { n, v, front, behind } = random.pick(choices);
  const light = (/** @type {number[]} */ l) => ({ l, ambient: tenth(1, 3), diffuse: tenth(4, 10), specular: tenth(4, 10) });
  const l1 = random.pick(front);
  const lights = [light(l1)];
  if (second === 'front') lights.push(light(random.pick(front.filter((u) => !same(u, l1)))));
  else if (second !== 'none') lights.push(light(random.pick(behind.filter(wanted[second])).l));
  return {
    n,
    v,
    distance: random.int(2, 5),
    lights,
    globalAmbient: tenth(1, 2),
    material: { ambient: tenth(1, 9), diffuse: tenth(1, 9), specular: tenth(2, 10), shininess },
  };
}

/**
 * The draw as the equation's inputs: directional lights in eye space, positionEye = [l̂, 0].
 * @param {Draw} draw
 * @returns {LightingInputs}
 */
function lightingInputs(draw) {
  return {
    lights: draw.lights.map(({ l, ambient, diffuse, specular }) => ({
      type: /** @type {const} */ ('directional'), positionEye: [...l, 0], ambient, diffuse, specular,
    })),
    globalAmbient: draw.globalAmbient,
    material: draw.material,
    terms: { ambient: true, diffuse: true, specular: true },
    specularModel: 'blinn',
  };
}

/** p_eye, the surface point: v̂ = normalize(−p_eye). @param {Draw} draw */
const pointOf = (draw) => draw.v.map((x) => -draw.distance * x + 0);

/**
 * The per-light numbers the equation works with (lightFactors), in Blinn's and in Phong's model.
 * @param {Draw} draw
 */
function factorsOf(draw) {
  const inputs = lightingInputs(draw);
  const { p, n, v } = surfaceVectors(pointOf(draw), draw.n);
  const s = draw.material.shininess;
  return inputs.lights.map((light) => ({
    blinn: lightFactors(light, p, n, v, s, 'blinn'),
    phong: lightFactors(light, p, n, v, s, 'phong'),
    // (l̂ + v̂)·n̂ with the sum left unnormalized
    unnormalized: dot(add(light.positionEye, v), n),
  }));
}

/**
 * A way to compute I: the right one by default, or with one common mistake.
 * @typedef {object} Way
 * @property {boolean} [noGlobalAmbient] g_a left out
 * @property {boolean} [noLightAmbient] Σ l_a·m_a left out
 * @property {boolean} [noDiffuseMax] l̂·n̂ instead of max(l̂·n̂, 0)
 * @property {(k: ReturnType<typeof factorsOf>[number], s: number) => number} [specular] the specular factor
 * @property {boolean} [noClamp]
 */

/**
 * I computed one way, term by term from lightFactors' numbers.
 * @param {Draw} draw
 * @param {Way} way
 * @returns {number[]}
 */
function computeWith(draw, way) {
  const factors = factorsOf(draw);
  const { material, globalAmbient } = draw;
  const s = material.shininess;
  return [0, 1, 2].map((c) => {
    let sum = way.noGlobalAmbient ? 0 : globalAmbient[c];
    draw.lights.forEach((light, i) => {
      const k = factors[i];
      if (!way.noLightAmbient) sum += light.ambient[c] * material.ambient[c];
      sum += (way.noDiffuseMax ? k.blinn.ln : k.blinn.diffuse) * light.diffuse[c] * material.diffuse[c];
      sum += (way.specular ? way.specular(k, s) : k.blinn.specular) * light.specular[c] * material.specular[c];
    });
    return way.noClamp ? sum : Math.min(1, Math.max(0, sum));
  });
}

/**
 * The common mistakes: the way each computes I, whether it can differ from I for a draw at all (a
 * light behind the surface for the gate, a sum above 1 for the clamp), and what the message says.
 * @type {Array<{id: string, way: Way, applies: (d: Draw, f: ReturnType<typeof factorsOf>) => boolean,
 *   message: (d: Draw, f: ReturnType<typeof factorsOf>) => string}>}
 */
const MISTAKES = [
  {
    id: 'unnormalized-h',
    way: { specular: (k, s) => (k.blinn.ln > 0 ? Math.max(k.unnormalized, 0) ** s : 0) },
    applies: (d, f) => f.some((k, i) => k.blinn.ln > 0 && Math.abs(Math.hypot(...add(d.lights[i].l, d.v)) - 1) > 1e-9),
    message: (d, f) => {
      const i = f.findIndex((k) => k.blinn.ln > 0);
      const sum = add(d.lights[i].l, d.v);
      return t('practice-light-mistake-unnormalized-h', {
        sub: SUB[i], length: decimal(Math.hypot(...sum), 4), unnormalized: decimal(f[i].unnormalized, 4),
        hn: decimal(f[i].blinn.specularDot, 4),
      });
    },
  },
  {
    id: 'no-gate',
    way: { specular: (k, s) => Math.max(k.blinn.specularDot, 0) ** s },
    applies: (_d, f) => f.some((k) => k.blinn.ln <= 0 && k.blinn.specularDot > 0),
    message: (_d, f) => {
      const i = f.findIndex((k) => k.blinn.ln <= 0 && k.blinn.specularDot > 0);
      return t('practice-light-mistake-no-gate', { light: i + 1, sub: SUB[i], ln: decimal(f[i].blinn.ln, 4), hn: decimal(f[i].blinn.specularDot, 4) });
    },
  },
  {
    id: 'pow-before-clamp',
    way: { specular: (k, s) => k.blinn.specularDot ** s },
    applies: (_d, f) => f.some((k) => k.blinn.ln <= 0 && k.blinn.specularDot < 0),
    message: (d, f) => {
      const i = f.findIndex((k) => k.blinn.ln <= 0 && k.blinn.specularDot < 0);
      const s = d.material.shininess;
      return t('practice-light-mistake-pow-before-clamp', {
        sub: SUB[i], hn: decimal(f[i].blinn.specularDot, 4), s: String(s), power: decimal(f[i].blinn.specularDot ** s, 4),
        light: i + 1, ln: decimal(f[i].blinn.ln, 4),
      });
    },
  },
  {
    id: 'no-global-ambient',
    way: { noGlobalAmbient: true },
    applies: (d) => d.globalAmbient.some((x) => x > 0),
    message: (d) => t('practice-light-mistake-no-global-ambient', { ambient: list(d.globalAmbient, 3) }),
  },
  {
    id: 'no-light-ambient',
    way: { noLightAmbient: true },
    applies: () => true,
    message: () => t('practice-light-mistake-no-light-ambient'),
  },
  {
    id: 'no-diffuse-max',
    way: { noDiffuseMax: true },
    applies: (_d, f) => f.some((k) => k.blinn.ln < 0),
    message: (_d, f) => {
      const i = f.findIndex((k) => k.blinn.ln < 0);
      return t('practice-light-mistake-no-diffuse-max', { sub: SUB[i], ln: decimal(f[i].blinn.ln, 4) });
    },
  },
  {
    id: 's-as-factor',
    way: { specular: (k, s) => (k.blinn.ln > 0 ? s * Math.max(k.blinn.specularDot, 0) : 0) },
    applies: () => true,
    message: (d) => t('practice-light-mistake-s-as-factor', { s: String(d.material.shininess) }),
  },
  {
    id: 'no-clamp',
    way: { noClamp: true },
    applies: (d) => computeWith(d, { noClamp: true }).some((x) => x > 1),
    message: (d) => {
      const sum = computeWith(d, { noClamp: true });
      const over = sum.map((x, c) => (x > 1 ? t('practice-light-sums', { channel: SHORT[c], sum: decimal(x, 4) }) : '')).filter(Boolean);
      return t('practice-light-mistake-no-clamp', { over: over.join(', '), count: over.length });
    },
  },
  {
    id: 'phong-r',
    way: { specular: (k) => k.phong.specular },
    applies: () => true,
    message: (_d, f) => t('practice-light-mistake-phong-r', { rv: decimal(f[0].phong.specularDot, 4), hn: decimal(f[0].blinn.specularDot, 4) }),
  },
];

/**
 * I and the common mistakes that apply, or null if the draw is not well posed: a mistake that applies
 * must be more than MARGIN from I in some channel (so no channel's sum sits just above 1, where the
 * clamp would be invisible), and each front light's highlight must be worth computing.
 * @param {Draw} draw
 * @returns {{key: LightPixelKey, sum: number[]}|null}
 */
function keyOf(draw) {
  const inputs = lightingInputs(draw);
  const p = pointOf(draw);
  const rgb = shade([0, 0, 0], p, draw.n, inputs);
  const factors = factorsOf(draw);
  const sum = computeWith(draw, { noClamp: true });
  if (factors.some((k) => k.blinn.ln > 0 && k.blinn.specular < 0.05)) return null;
  const mistakes = [];
  for (const mistake of MISTAKES) {
    if (!mistake.applies(draw, factors)) continue;
    const wrong = computeWith(draw, mistake.way);
    if (!wrong.some((x, c) => Math.abs(x - rgb[c]) > MARGIN)) return null;
    mistakes.push({ id: mistake.id, rgb: wrong, message: mistake.message(draw, factors) });
  }
  return { key: { rgb: Array.from(rgb), mistakes }, sum };
}

/**
 * The draw used if no random one is well posed within ATTEMPTS (none of seeds 1..999999 needs it in
 * practice; the tests check it is well posed): one light in front and one behind with ĥ·n̂ > 0, and a channel whose sum is above 1.
 * @type {Draw}
 */
const FALLBACK = {
  n: [-0.48, 0.36, 0.8],
  v: [-0.48, 0.6, 0.64],
  distance: 3,
  lights: [
    { l: [-0.48, -0.6, 0.64], ambient: [0.2, 0.3, 0.3], diffuse: [1, 0.6, 0.9], specular: [0.7, 0.7, 1] },
    { l: [0.48, 0.6, -0.64], ambient: [0.3, 0.2, 0.3], diffuse: [0.6, 0.5, 0.4], specular: [0.8, 0.8, 1] },
  ],
  globalAmbient: [0.1, 0.1, 0.2],
  material: { ambient: [0.6, 0.6, 0.8], diffuse: [0.6, 0.1, 0.5], specular: [0.3, 0.3, 0.6], shininess: 2 },
};

/** @type {(label: string, values: number[], digits?: number) => import('./exercise.js').VectorBlock} */
const vector = (label, values, digits = 2) => ({ type: /** @type {const} */ ('vector'), label, values: values.map((x) => decimal(x, digits)) });
/** @param {string} t */
const text = (t) => ({ type: /** @type {const} */ ('text'), text: t });
/** @type {(values: number[], digits?: number) => string} */
const list = (values, digits = 4) => `(${numberList(values.map((x) => decimal(x, digits)))})`;

/**
 * The exercise for a well-posed draw.
 * @param {number} seed
 * @param {Draw} draw
 * @param {{key: LightPixelKey, sum: number[]}} keyed keyOf(draw)
 * @returns {Exercise}
 */
function exerciseOf(seed, draw, { key, sum }) {
  const count = draw.lights.length;
  const s = draw.material.shininess;
  const factors = factorsOf(draw);
  /** @type {Block[]} */
  const prompt = [
    text(t('practice-light-prompt', { count })),
    vector(t('practice-light-label-point'), pointOf(draw)),
    vector(t('practice-light-label-normal'), draw.n),
    vector(t('practice-light-label-view'), draw.v),
  ];
  draw.lights.forEach((light, i) => {
    prompt.push(vector(t('practice-light-label-light', { sub: SUB[i], light: i + 1 }), light.l));
    prompt.push(vector(t('practice-light-label-ambient', { light: i + 1 }), light.ambient, 1));
    prompt.push(vector(t('practice-light-label-diffuse', { light: i + 1 }), light.diffuse, 1));
    prompt.push(vector(t('practice-light-label-specular', { light: i + 1 }), light.specular, 1));
  });
  prompt.push(
    vector(t('practice-light-label-global-ambient'), draw.globalAmbient, 1),
    vector(t('practice-light-label-material-ambient'), draw.material.ambient, 1),
    vector(t('practice-light-label-material-diffuse'), draw.material.diffuse, 1),
    vector(t('practice-light-label-material-specular'), draw.material.specular, 1),
    vector(t('practice-light-label-shininess'), [s], 0),
    text(t('practice-light-equation')),
    text(t('practice-light-typing', { tolerance: decimal(TOLERANCE[1]), tolerance255: decimal(TOLERANCE[255]) })),
  );

  const first = factors[0].blinn;
  const hints = [
    t('practice-light-hint-1'),
    t('practice-light-hint-2', { length: decimal(Math.hypot(...add(draw.lights[0].l, draw.v)), 4) }),
    t('practice-light-hint-3', { ln: decimal(first.ln, 4), h: list(first.specularVector), hn: decimal(first.specularDot, 4), s: String(s), power: decimal(first.specular, 4) }),
  ];

  const terms = lightingTerms(newTerms(), pointOf(draw), draw.n, lightingInputs(draw));
  /** @type {Block[]} */
  const solution = [];
  draw.lights.forEach((light, i) => {
    const k = factors[i].blinn;
    const length = Math.hypot(...add(light.l, draw.v));
    solution.push(vector(`ĥ${SUB[i]} = normalize(l̂${SUB[i]} + v̂)`, k.specularVector, 4));
    const ambient = list(light.ambient.map((x, c) => x * draw.material.ambient[c]));
    solution.push(text(k.ln > 0
      ? t('practice-light-solution-front', {
        light: i + 1, sub: SUB[i], ln: decimal(k.ln, 4), length: decimal(length, 4), hn: decimal(k.specularDot, 4), s: String(s),
        power: decimal(k.specular, 4), ambient, diffuse: list(light.diffuse.map((x, c) => k.ln * x * draw.material.diffuse[c])),
        specular: list(light.specular.map((x, c) => k.specular * x * draw.material.specular[c])),
      })
      : t('practice-light-solution-behind', { light: i + 1, sub: SUB[i], ln: decimal(k.ln, 4), hn: decimal(k.specularDot, 4), ambient })));
  });
  const over = sum.map((x, c) => (x > 1 ? `${SHORT[c]} = ${decimal(x, 4)}` : '')).filter(Boolean);
  solution.push(
    vector('I_a = g_a + Σ l_a,i·m_a', terms.ambient, 4),
    vector('I_d = Σ max(l̂_i·n̂, 0)·l_d,i·m_d', terms.diffuse, 4),
    vector('I_s = Σ [l̂_i·n̂ > 0]·max(ĥ_i·n̂, 0)^s·l_s,i·m_s', terms.specular, 4),
    vector('I_a + I_d + I_s', sum, 4),
    text(over.length > 0
      ? t('practice-light-solution-clamp', { over: over.join(', '), count: over.length })
      : t('practice-light-solution-no-clamp')),
    vector('I (0–1)', key.rgb, 4),
    vector('I (0–255)', key.rgb.map((x) => Math.round(255 * x)), 0),
  );

  return {
    kind: 'light-pixel',
    seed,
    title: t('practice-light-title'),
    practises: t('practice-light-practises'),
    prompt,
    form: { type: 'rgb', label: 'I = (R, G, B)' },
    hints,
    solution,
    key,
  };
}

/**
 * @param {number} seed
 * @returns {Exercise}
 */
function generate(seed) {
  const random = createRandom(seed);
  for (let attempt = 0; attempt < ATTEMPTS; attempt++) {
    const draw = drawInputs(random);
    const keyed = draw && keyOf(draw);
    if (keyed) return exerciseOf(seed, draw, keyed);
  }
  return lightPixelFallback(seed);
}

/**
 * The fixed exercise generate() falls back on (exported for the tests).
 * @param {number} seed
 * @returns {Exercise}
 */
export function lightPixelFallback(seed) {
  const keyed = keyOf(FALLBACK);
  if (!keyed) throw new Error('light-pixel: the fallback draw is not well posed');
  return exerciseOf(seed, FALLBACK, keyed);
}

/**
 * Whether every typed channel is within the tolerance of `target` (0–1) on the answer's scale.
 * @param {number[]} typed
 * @param {1|255} scale
 * @param {number[]} target
 */
const within = (typed, scale, target) => typed.every((x, c) => Math.abs(x - scale * target[c]) <= TOLERANCE[scale]);

/** I as the messages show it, on both scales. @param {number[]} rgb */
const shown = (rgb) => t('practice-light-shown', { one: list(rgb, 2), full: list(rgb.map((x) => Math.round(255 * x)), 0) });

/** The tolerance's numbers, for the messages. */
const tolerances = () => ({ tolerance: decimal(TOLERANCE[1]), tolerance255: decimal(TOLERANCE[255]) });

/** What a damaged exercise's verdict says (never reached with an exercise from generate()). */
const DAMAGED = { get message() { return t('practice-light-damaged'); }, get error() { return t('practice-damaged-open-again'); } };

/**
 * @param {LightPixelKey} key
 * @param {any} answer
 * @returns {Verdict}
 */
function checkRgb(key, answer) {
  if (answer === null || typeof answer !== 'object' || answer.type !== 'rgb' || !Array.isArray(answer.channels)) {
    const error = t('practice-light-three-channels');
    return { right: false, message: error, errors: [error] };
  }
  const errors = [];
  if (answer.channels.length > 3) errors.push(t('practice-light-too-many', { count: answer.channels.length }));
  const parsed = parseNumbers([0, 1, 2].map((c) => answer.channels[c]), channelNames());
  if (parsed.errors) errors.push(...parsed.errors);
  /** @type {1|255} checked on the next line */
  const scale = answer.scale;
  if (scale !== 1 && scale !== 255) errors.push(t('practice-light-choose-scale'));
  if (errors.length > 0 || !parsed.values) return { right: false, message: t('practice-light-fix-first', { error: errors[0] }), errors };
  const typed = parsed.values;
  const { rgb, mistakes } = key;

  if (within(typed, scale, rgb)) {
    return { right: true, message: `${shown(rgb)} ${t('practice-light-accepted', tolerances())}` };
  }
  if (scale === 1 && typed.some((x) => x > 1)) {
    if (within(typed, 255, rgb)) {
      return { right: false, message: t('practice-light-meant-255') };
    }
    const mistake = mistakes.find((m) => m.id !== 'no-clamp' && within(typed, 255, m.rgb));
    if (mistake) return { right: false, message: `${t('practice-light-meant-255-wrong')} ${mistake.message}` };
  }
  if (scale === 255 && typed.every((x) => x <= 1) && within(typed, 1, rgb)) {
    return { right: false, message: t('practice-light-meant-1') };
  }
  const mistake = mistakes.find((m) => within(typed, scale, m.rgb));
  if (mistake) return { right: false, message: `${t('practice-light-not-i')} ${mistake.message}` };

  const off = typed.map((x, c) => Math.abs(x - scale * rgb[c]) > TOLERANCE[scale]);
  const offNames = SHORT.filter((_, c) => off[c]);
  const rightNames = SHORT.filter((_, c) => !off[c]);
  const names = (/** @type {string[]} */ list) => t('practice-light-channels', { count: list.length, first: list[0] ?? '', second: list[1] ?? '', third: list[2] ?? '' });
  let message = t('practice-light-off', { off: names(offNames), offCount: offNames.length, right: rightNames.length > 0 ? names(rightNames) : 'none', rightCount: rightNames.length, ...tolerances() });
  if (scale === 1 && typed.some((x) => x > 1)) {
    message += ` ${t('practice-light-above-1')}`;
  } else if (typed.some((x) => x < 0)) {
    message += ` ${t('practice-light-negative')}`;
  } else if (scale === 255 && typed.some((x) => x > 255)) {
    message += ` ${t('practice-light-above-255')}`;
  } else {
    message += ` ${t('practice-light-check-each')}`;
  }
  return { right: false, message };
}

/** @type {import('./exercise.js').ExerciseKind} */
export const lightPixelKind = {
  id: 'light-pixel',
  get title() { return t('practice-light-title'); },
  generate,
  check: guardedCheck(checkRgb, DAMAGED),
};
