// A seeded random source for the practice exercises: the same seed draws the same exercise in node and
// in every browser (mulberry32 on 32-bit integers; Math.random is never used to build an exercise).

/** Seeds a link may carry: 1 to 999999, short enough to read aloud in a lecture. */
export const SEED_MAX = 999999;

/**
 * @typedef {object} Random
 * @property {() => number} next a number in [0, 1)
 * @property {(min: number, max: number) => number} int an integer in [min, max], both included
 * @property {<T>(items: readonly T[]) => T} pick one of items
 * @property {() => number} sign -1 or +1
 */

/**
 * @param {number} seed any integer (only its low 32 bits count)
 * @returns {Random}
 */
export function createRandom(seed) {
  let a = seed >>> 0;
  const next = () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  /** @type {(min: number, max: number) => number} */
  const int = (min, max) => min + Math.floor(next() * (max - min + 1));
  return {
    next,
    int,
    pick: (items) => items[int(0, items.length - 1)],
    sign: () => (next() < 0.5 ? -1 : 1),
  };
}

/**
 * A fresh seed for "New exercise" (the only place practice uses Math.random: which exercise comes
 * next is free, what a seed draws is not).
 * @param {() => number} [random] Math.random by default
 * @returns {number} in [1, SEED_MAX]
 */
export function freshSeed(random = Math.random) {
  return 1 + Math.floor(random() * SEED_MAX);
}
