// Stress suite for the normal matrix. Builds M = R1·S·R2 with condition numbers from 1 to 1e8 (pancake,
// needle and mixed scales), singular, mirrored, tiny, huge, translated, subnormal and non-finite model-view
// matrices, and measures for each method the angle between the normal the shader would get (the method's
// matrix uploaded as float32, multiplied and normalized in float32) and an exact reference (the cofactor
// matrix of M in BigInt arithmetic, so the reference itself has no rounding at all).
//
// `npm run stress` prints the table; tests/unit/normal-matrix-stress.test.js asserts the bounds.
import { mat3, mat4, vec3 } from 'gl-matrix';
import { fileURLToPath } from 'node:url';
import { normalMatrix } from '../../src/math/normal-matrix.js';
import { random } from '../support/random.js';

const f = Math.fround;

/** The methods compared; each maps a 4×4 model-view (float32 values) to the mat3 that would be uploaded, or null. */
export const METHODS = {
  'cofactor (ours)': (mv) => Float32Array.from(normalMatrix(new Float64Array(9), mv)),
  'gl-matrix normalFromMat4': (mv) => mat3.normalFromMat4(new Float32Array(9), mv),
  'three.js invert+transpose': (mv) => Float32Array.from(threeNormalMatrix(mv)),
  'naive mat3(MV)': (mv) => mat3.fromMat4(new Float32Array(9), mv),
};

/** three.js' Matrix3.getNormalMatrix: setFromMatrix4(m).invert().transpose(), invert() zero when det = 0. */
function threeNormalMatrix(m) {
  const [n11, n21, n31, , n12, n22, n32, , n13, n23, n33] = m;
  const t11 = n33 * n22 - n32 * n23;
  const t12 = n32 * n13 - n33 * n12;
  const t13 = n23 * n12 - n22 * n13;
  const det = n11 * t11 + n21 * t12 + n31 * t13;
  if (det === 0) return [0, 0, 0, 0, 0, 0, 0, 0, 0];
  const d = 1 / det;
  const inv = [
    t11 * d, (n31 * n23 - n33 * n21) * d, (n32 * n21 - n31 * n22) * d,
    t12 * d, (n33 * n11 - n31 * n13) * d, (n31 * n12 - n32 * n11) * d,
    t13 * d, (n21 * n13 - n23 * n11) * d, (n22 * n11 - n21 * n12) * d,
  ];
  return mat3.transpose([], inv);
}

// ---- the exact reference --------------------------------------------------------------------------

/** A finite double as mantissa · 2^exponent, exactly. */
function exact(v) {
  const view = new DataView(new ArrayBuffer(8));
  view.setFloat64(0, v);
  const bits = view.getBigUint64(0);
  const negative = bits >> 63n === 1n;
  const e = Number((bits >> 52n) & 0x7ffn);
  const fraction = bits & ((1n << 52n) - 1n);
  const mantissa = e === 0 ? fraction : fraction | (1n << 52n);
  return { mantissa: negative ? -mantissa : mantissa, exponent: e === 0 ? -1074 : e - 1075 };
}

/**
 * sign(det M)·cof(M) of the upper-left 3×3 of mv, computed exactly, then rounded once to doubles.
 * Returns null where the cofactor matrix is exactly zero (rank ≤ 1).
 */
export function exactNormalMatrix(mv) {
  const entries = [0, 1, 2, 4, 5, 6, 8, 9, 10].map((i) => exact(mv[i]));
  const low = Math.min(...entries.map((x) => x.exponent));
  const [a0, a1, a2, b0, b1, b2, c0, c1, c2] = entries.map((x) => x.mantissa << BigInt(x.exponent - low));
  const cof = [
    b1 * c2 - b2 * c1, b2 * c0 - b0 * c2, b0 * c1 - b1 * c0,
    c1 * a2 - c2 * a1, c2 * a0 - c0 * a2, c0 * a1 - c1 * a0,
    a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0,
  ];
  const det = a0 * cof[0] + a1 * cof[1] + a2 * cof[2];
  const sign = det < 0n ? -1n : 1n;
  const abs = (x) => (x < 0n ? -x : x);
  const bits = Math.max(...cof.map((x) => abs(x).toString(2).length));
  if (cof.every((x) => x === 0n)) return null;
  const shift = BigInt(Math.max(0, bits - 62));
  return { matrix: cof.map((x) => Number((sign * x) >> shift)), singular: det === 0n };
}

// ---- what the shader sees ---------------------------------------------------------------------------

/** N·n and normalize, in float32 as a GPU evaluates them (no fused multiply-add). */
function shaderNormal(N, n) {
  const x = f(f(f(N[0] * n[0]) + f(N[3] * n[1])) + f(N[6] * n[2]));
  const y = f(f(f(N[1] * n[0]) + f(N[4] * n[1])) + f(N[7] * n[2]));
  const z = f(f(f(N[2] * n[0]) + f(N[5] * n[1])) + f(N[8] * n[2]));
  const inv = f(1 / f(Math.sqrt(f(f(f(x * x) + f(y * y)) + f(z * z)))));
  return [f(x * inv), f(y * inv), f(z * inv)];
}

function angleDegrees(a, b) {
  const c = vec3.cross([], a, b);
  return (Math.atan2(Math.hypot(c[0], c[1], c[2]), vec3.dot(a, b)) * 180) / Math.PI;
}

/** Whether a method's output can be uploaded at all: not null, finite, not zero. */
function usable(N) {
  return N !== null && Array.from(N).every(Number.isFinite) && Array.from(N).some((v) => v !== 0);
}

// ---- the cases --------------------------------------------------------------------------------------

function randomRotation(rand) {
  const axis = vec3.normalize([], [rand() - 0.5, rand() - 0.5, rand() - 0.5]);
  return mat4.fromRotation(new Float64Array(16), rand() * 2 * Math.PI, axis);
}

/** M = T · R1 · S · R2 in float64. */
function compose(rand, scale, { translate = [0, 0, 0], rotate = true } = {}) {
  const m = mat4.fromTranslation(new Float64Array(16), translate);
  if (rotate) mat4.multiply(m, m, randomRotation(rand));
  mat4.scale(m, m, scale);
  if (rotate) mat4.multiply(m, m, randomRotation(rand));
  return m;
}

const SHAPES = {
  pancake: (k) => [1, 1, 1 / k],
  needle: (k) => [1, 1 / k, 1 / k],
  mixed: (k) => [Math.sqrt(k), 1, 1 / Math.sqrt(k)],
};

/**
 * The stress cases, grouped into the table's rows.
 * @param {number} [perGroup] matrices per row
 * @returns {{name: string, kappa: number, kind: 'regular'|'singular'|'non-finite', matrices: Float64Array[]}[]}
 */
export function stressGroups(perGroup = 24, seed = 2026) {
  const rand = random(seed);
  const groups = [];
  const many = (make) => Array.from({ length: perGroup }, (_, i) => make(i));
  for (let e = 0; e <= 8; e++) {
    const k = 10 ** e;
    const shapes = Object.values(SHAPES);
    groups.push({ name: `κ = 1e${e}`, kappa: k, kind: 'regular', matrices: many((i) => compose(rand, shapes[i % 3](k))) });
  }
  for (const e of [0, 4, 8]) {
    const k = 10 ** e;
    const shapes = Object.values(SHAPES);
    groups.push({
      name: `mirrored, κ = 1e${e}`, kappa: k, kind: 'regular',
      matrices: many((i) => { const s = shapes[i % 3](k); s[i % 3] *= -1; return compose(rand, s); }),
    });
  }
  groups.push({ name: 'singular, axis-aligned', kappa: Infinity, kind: 'singular',
    matrices: many((i) => compose(rand, [[1, 1, 0], [1, 0, 1], [0, 1, 1], [2, 0.5, 0]][i % 4], { rotate: false })) });
  groups.push({ name: 'singular, rotated', kappa: Infinity, kind: 'singular',
    matrices: many((i) => compose(rand, [[1, 1, 0], [1, 0, 1], [0, 1, 1], [-2, 0.5, 0]][i % 4])) });
  for (const s of [1e-30, 1e-10, 1e10, 1e30]) {
    groups.push({ name: `uniform scale ${s.toExponential(0)}`, kappa: 1, kind: 'regular', matrices: many(() => compose(rand, [s, s, s])) });
  }
  for (const s of [1e-40, 1e-44]) {
    groups.push({ name: `subnormal scale ${s.toExponential(0)}`, kappa: 1, kind: 'regular', matrices: many(() => compose(rand, [s, s, s])) });
  }
  for (const t of [1e3, 1e6, 1e9]) {
    groups.push({ name: `translation ${t.toExponential(0)}, κ = 10`, kappa: 10, kind: 'regular',
      matrices: many((i) => compose(rand, SHAPES[Object.keys(SHAPES)[i % 3]](10), { translate: [t, -t, t / 2] })) });
  }
  groups.push({ name: 'NaN, ±Infinity entries', kappa: NaN, kind: 'non-finite',
    matrices: many((i) => {
      const m = compose(rand, [1, 2, 3]);
      m[[0, 5, 10, 4][i % 4]] = [NaN, Infinity, -Infinity][i % 3];
      return m;
    }) });
  return groups;
}

/**
 * Runs every method on every group.
 * @returns {{name, kappa, kind, results: Record<string, {median: number, max: number, failures: number, samples: number}>}[]}
 */
export function runStress({ perGroup = 24, normalsPerMatrix = 64, seed = 2026 } = {}) {
  const rand = random(seed + 1);
  const normals = Array.from({ length: normalsPerMatrix }, () =>
    Array.from(vec3.normalize([], [rand() - 0.5, rand() - 0.5, rand() - 0.5]), f));
  return stressGroups(perGroup, seed).map((group) => {
    const results = {};
    for (const [method, run] of Object.entries(METHODS)) {
      const errors = [];
      let failures = 0;
      for (const m of group.matrices) {
        const m32 = Float32Array.from(m); // what a page has: the float32 model-view
        const N = run(m32);
        if (!usable(N)) { failures++; continue; }
        if (group.kind === 'non-finite') continue; // a finite fallback is all that can be asked
        // Regular: the reference is built from the float32 M. Singular: the limit, from the exact M.
        const reference = exactNormalMatrix(group.kind === 'singular' ? m : m32);
        if (!reference) continue;
        const scale = Math.max(...reference.matrix.map(Math.abs));
        const angles = [];
        let broken = false;
        for (const n of normals) {
          const r = vec3.transformMat3([], n, reference.matrix);
          // A normal the singular M sends to (almost) zero has no limit direction: it is edge-on.
          if (Math.hypot(r[0], r[1], r[2]) < 1e-3 * scale) continue;
          const s = shaderNormal(N, n);
          // float32 overflow or underflow in the shader's normalize leaves a zero or NaN normal.
          if (!s.every(Number.isFinite) || s.every((v) => v === 0)) { broken = true; break; }
          const angle = angleDegrees(s, r);
          angles.push(group.kind === 'singular' ? Math.min(angle, 180 - angle) : angle); // either side of a flat object
        }
        if (broken) failures++;
        else errors.push(...angles);
      }
      errors.sort((a, b) => a - b);
      results[method] = {
        median: errors.length ? errors[Math.floor(errors.length / 2)] : NaN,
        max: errors.length ? errors[errors.length - 1] : NaN,
        failures,
        samples: group.matrices.length,
      };
    }
    return { name: group.name, kappa: group.kappa, kind: group.kind, results };
  });
}

/** The table as markdown: one row per group, median / max angle in degrees and failures per method. */
export function formatTable(rows) {
  const methods = Object.keys(METHODS);
  const fmt = (x) => (Number.isNaN(x) ? '–' : x === 0 ? '0' : x.toExponential(1));
  const lines = [
    `| case | ${methods.join(' | ')} |`,
    `| --- | ${methods.map(() => '---').join(' | ')} |`,
  ];
  for (const row of rows) {
    const cells = methods.map((m) => {
      const r = row.results[m];
      return `${fmt(r.median)} / ${fmt(r.max)} / ${r.failures}`;
    });
    lines.push(`| ${row.name} | ${cells.join(' | ')} |`);
  }
  return lines.join('\n');
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const rows = runStress();
  console.log('Angle between the normal the shader gets and the exact one, in degrees: median / max / failures');
  console.log('(failures: matrices out of 24 per row whose uploaded N is null, NaN, Infinity or zero, or gives the');
  console.log(' shader a zero or NaN normal through float32 overflow or underflow; 64 random normals per matrix)\n');
  console.log(formatTable(rows));
}
