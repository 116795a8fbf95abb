// A small seeded generator (mulberry32), so that every random test can be replayed from its seed.

/**
 * @param {number} seed a 32-bit integer
 * @returns {() => number} uniform in [0, 1)
 */
export function random(seed) {
  let s = seed | 0;
  return () => {
    s = (s + 0x6d2b79f5) | 0;
    let t = Math.imul(s ^ (s >>> 15), 1 | s);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
