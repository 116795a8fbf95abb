// The normal-error view: each pixel coloured by the angle between the normal the lighting used and the
// correct one, N·n with N = (M⁻¹)ᵀ. The same ramp is in shaders/normal-error.glsl; this is its float64
// twin (the reference renderer and the legend use it).

/** Angles at or above this many degrees get the last colour of the ramp. */
export const NORMAL_ERROR_MAX_DEGREES = 90;

/** The ramp's stops, evenly spaced from 0° to NORMAL_ERROR_MAX_DEGREES (dark blue: no error). */
export const NORMAL_ERROR_RAMP = Object.freeze([
  [0.05, 0.10, 0.35],
  [0.35, 0.15, 0.60],
  [0.80, 0.25, 0.45],
  [0.98, 0.60, 0.20],
  [1.00, 0.95, 0.65],
]);

/**
 * The angle in degrees between two directions of any length, computed as atan2(|a×b|, a·b), which
 * stays accurate near 0° where acos(a·b) does not. A zero vector has no direction: 90°.
 * @param {ArrayLike<number>} a
 * @param {ArrayLike<number>} b
 */
export function angleDegrees(a, b) {
  const cx = a[1] * b[2] - a[2] * b[1];
  const cy = a[2] * b[0] - a[0] * b[2];
  const cz = a[0] * b[1] - a[1] * b[0];
  const cross = Math.hypot(cx, cy, cz);
  const dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  if (cross === 0 && dot === 0) return 90;
  return (Math.atan2(cross, dot) * 180) / Math.PI;
}

/**
 * The ramp's colour for an angle, linear between stops.
 * @template {number[]|Float64Array} T
 * @param {T} out RGB
 * @param {number} degrees
 * @returns {T} out
 */
export function normalErrorColor(out, degrees) {
  const last = NORMAL_ERROR_RAMP.length - 1;
  const t = Math.min(Math.max(degrees / NORMAL_ERROR_MAX_DEGREES, 0), 1) * last;
  const i = Math.min(Math.floor(t), last - 1);
  const f = t - i;
  for (let c = 0; c < 3; c++) out[c] = NORMAL_ERROR_RAMP[i][c] * (1 - f) + NORMAL_ERROR_RAMP[i + 1][c] * f;
  return out;
}
