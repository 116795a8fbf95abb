// Seeded fuzzing patches: a random valid scene (random-state.js) with some of its values replaced by
// degenerate ones (0, -0, tiny, subnormal: valid, and hard to draw) or invalid ones (NaN, ±Infinity,
// null, strings, objects, out of every range, wrong lengths, unknown keys). Each invalid replacement
// is recorded with the path that the page's message must name.
import { random } from './random.js';
import { randomState } from './random-state.js';

const INVALID_NUMBERS = [NaN, Infinity, -Infinity, null, 'x', true, [], {}, 1e9, -1e9];
const DEGENERATE_NUMBERS = [0, -0, 1e-7, -1e-7, 5e-324];
const INVALID_OTHERS = [42, 'dodecahedron', null, [], {}];

/**
 * @param {number} seed
 * @returns {{patch: object, invalid: string[]}} `invalid`: message fragments that must appear
 */
export function fuzzPatch(seed) {
  const r = random(seed * 7919 + 17);
  const pick = (values) => values[Math.floor(r() * values.length)];
  const patch = randomState(seed);
  const invalid = [];

  const corruptNumber = (path) => {
    if (r() < 0.5) return pick(DEGENERATE_NUMBERS);
    invalid.push(`${path}:`);
    return pick(INVALID_NUMBERS);
  };
  const walk = (node, path) => {
    for (const key of Object.keys(node)) {
      const value = node[key];
      const here = Array.isArray(node) ? `${path}[${key}]` : `${path}.${key}`;
      if (typeof value === 'number') {
        if (r() < 0.06) node[key] = corruptNumber(here);
      } else if (typeof value === 'string' || typeof value === 'boolean') {
        if (r() < 0.04) { node[key] = pick(INVALID_OTHERS); invalid.push(`${here}:`); }
      } else if (Array.isArray(value) && value.every((v) => typeof v === 'number') && r() < 0.02) {
        node[key] = value.slice(0, 2); // a vector of the wrong length
        invalid.push(`${here}: expected 3 numbers`);
      } else if (value && typeof value === 'object') {
        walk(value, here);
      }
    }
  };
  walk(patch, 'state');
  if (r() < 0.15) { patch[`bogus${seed}`] = 1; invalid.push(`unknown field 'bogus${seed}'`); }
  if (r() < 0.1) { patch.material.colour = 'red'; invalid.push("state.material: unknown field 'colour'"); }
  if (r() < 0.05) {
    while (patch.lights.length < 10) patch.lights.push({});
    invalid.push('state.lights: at most 8 entries, got 10');
  }
  return { patch, invalid };
}

/** JSON that keeps NaN, ±Infinity and -0, for window.demo.set through page.evaluate (see revive). */
export function encodeSpecial(value) {
  return JSON.stringify(value, (key, v) => {
    if (typeof v !== 'number') return v;
    if (Number.isNaN(v)) return '__NaN__';
    if (v === Infinity) return '__Infinity__';
    if (v === -Infinity) return '__-Infinity__';
    if (Object.is(v, -0)) return '__-0__';
    return v;
  });
}
