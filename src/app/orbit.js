// The camera gestures on the canvas as pure functions: a drag orbits (yaw, pitch), the wheel and a
// pinch move the eye in and out (distance), keys do both. Each returns a camera patch within the
// schema's ranges, so bad input (NaN, a huge wheel delta) clamps instead of reaching the state.
import { schemaAt } from '../scene/state.js';

/** Degrees of yaw or pitch per CSS pixel of drag: across a 360 px canvas is half a turn. */
export const DEGREES_PER_PIXEL = 0.5;
/** A pointer that moves less than this (CSS px) between down and up is a click: it inspects a pixel. */
export const DRAG_THRESHOLD = 4;
/** One wheel "pixel" of deltaY multiplies the distance by 2^(1/WHEEL_PIXELS_PER_DOUBLING). */
export const WHEEL_PIXELS_PER_DOUBLING = 500;
/** The most one wheel event may move, in wheel pixels (a huge delta is a few notches, not a jump to a bound). */
export const MAX_WHEEL_PIXELS = 500;
/** Keys: degrees per press (Shift: ×3), and the distance's factor per + or −. */
export const KEY_DEGREES = 5;
export const KEY_ZOOM = 1.25;

const range = (/** @type {string} */ key) => /** @type {{min: number, max: number}} */ (schemaAt(['camera', key]));
/** @param {number} v @param {{min: number, max: number}} range */
const clamp = (v, { min, max }) => Math.min(max, Math.max(min, v));
const finite = (/** @type {number} */ v) => (Number.isFinite(v) ? v : 0);

/** Wraps degrees into [-180, 180]. @param {number} degrees @returns {number} */
function wrapDegrees(degrees) {
  const wrapped = ((((degrees + 180) % 360) + 360) % 360) - 180;
  return wrapped === -180 && degrees > 0 ? 180 : wrapped;
}

/**
 * The camera after a drag of (dx, dy) CSS pixels: dragging right turns the object right (the eye
 * goes left, yaw falls), dragging down shows more of its top (the eye goes up, pitch rises). Yaw
 * wraps around; pitch stops at its bounds.
 * @param {{yaw: number, pitch: number}} camera the camera when the drag started
 * @param {number} dx
 * @param {number} dy
 * @returns {{yaw: number, pitch: number}}
 */
export function orbit(camera, dx, dy) {
  return {
    yaw: wrapDegrees(camera.yaw - DEGREES_PER_PIXEL * finite(dx)),
    pitch: clamp(camera.pitch + DEGREES_PER_PIXEL * finite(dy), range('pitch')),
  };
}

/**
 * The distance after `factor` (above 1: further away), within the schema's bounds.
 * @param {number} distance
 * @param {number} factor
 * @returns {number}
 */
export function zoom(distance, factor) {
  return clamp(distance * (Number.isFinite(factor) && factor > 0 ? factor : 1), range('distance'));
}

/**
 * The distance after a wheel event: deltaY in pixels (deltaMode 0), lines (1, ×16) or pages (2, ×400),
 * capped at MAX_WHEEL_PIXELS; positive (the wheel pulled toward you) moves the eye away.
 * @param {number} distance
 * @param {{deltaY: number, deltaMode?: number}} wheel
 * @returns {number}
 */
export function wheelZoom(distance, { deltaY, deltaMode = 0 }) {
  const pixels = finite(deltaY) * ([1, 16, 400][deltaMode] ?? 1);
  const capped = Math.max(-MAX_WHEEL_PIXELS, Math.min(MAX_WHEEL_PIXELS, pixels));
  return zoom(distance, 2 ** (capped / WHEEL_PIXELS_PER_DOUBLING));
}

/**
 * The distance during a pinch: fingers twice as far apart halve it.
 * @param {number} distance the distance when the pinch started
 * @param {number} startSpan the fingers' distance apart then, px
 * @param {number} span their distance apart now, px
 * @returns {number}
 */
export function pinchZoom(distance, startSpan, span) {
  return zoom(distance, startSpan > 0 && span > 0 ? startSpan / span : 1);
}

/**
 * A camera key on the focused canvas: W/S pitch, A/D yaw (Shift: ×3), + and − zoom, 0 or Home reset.
 * The arrows are the inspector's, and keys with Ctrl, Alt or Meta the browser's.
 * @param {{key: string, shiftKey?: boolean, ctrlKey?: boolean, altKey?: boolean, metaKey?: boolean}} event
 * @returns {{orbit: [number, number]}|{zoom: number}|{reset: true}|null} orbit: [dx, dy] in drag pixels
 */
export function cameraKey({ key, shiftKey, ctrlKey, altKey, metaKey }) {
  if (ctrlKey || altKey || metaKey) return null;
  const pixels = (KEY_DEGREES * (shiftKey ? 3 : 1)) / DEGREES_PER_PIXEL;
  switch (key.toLowerCase()) {
    case 'a': return { orbit: [-pixels, 0] };
    case 'd': return { orbit: [pixels, 0] };
    case 'w': return { orbit: [0, -pixels] };
    case 's': return { orbit: [0, pixels] };
    case '+':
    case '=': return { zoom: 1 / KEY_ZOOM };
    case '-':
    case '_': return { zoom: KEY_ZOOM };
    case '0':
    case 'home': return { reset: true };
    default: return null;
  }
}
