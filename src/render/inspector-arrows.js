// The pixel inspector's vectors drawn on the canvas: n̂, v̂ and each light's l̂ and ĥ (or r̂) as short
// arrows from the inspected surface point, in eye space (the float64 equation's own vectors), through
// the line overlays' AXES program with an identity model-view, as wide as the other overlays. Drawn last and over everything, so an
// arrow that points into the surface (a light behind it) still shows. One buffer, sized for the most
// lights, rewritten only when the arrows change.
import { mat4 } from 'gl-matrix';
import { MAX_LIGHTS } from '../core/limits.js';
import { deleteVertexArray } from '../gl/vertex-array.js';
import { SEGMENT_LAYOUT } from './lines.js';

/**
 * @typedef {object} Arrow
 * @property {number[]} origin eye space
 * @property {number[]} direction eye space, unit length (a zero vector draws nothing)
 * @property {readonly number[]} color RGB in [0, 1]
 * @property {number} [length] eye-space length, instead of the call's
 * @property {boolean} [line] a headless line through the origin, `length` each way: a tangent, which
 *   has no side to point to
 */

/** Arrow length in eye space (the sphere has radius 1). */
export const ARROW_LENGTH = 0.6;
/** The head's two strokes: their length and half-width as fractions of the arrow's length. */
const HEAD_LENGTH = 0.25;
const HEAD_WIDTH = 0.1;

/** As the axes: base xyz, tip − base xyz, colour rgb. */
const FLOATS_PER_SEGMENT = 9;
const MAX_ARROWS = 2 + 2 * MAX_LIGHTS;
const IDENTITY = mat4.create();

/**
 * Writes the arrows as line segments (a shaft and two head strokes each) into `out`.
 * @param {Float32Array} out FLOATS_PER_SEGMENT floats per segment
 * @param {Arrow[]} arrows
 * @param {number} [length] eye-space length
 * @returns {number} the segments written
 */
export function arrowVertices(out, arrows, length = ARROW_LENGTH) {
  let k = 0;
  /** @type {(p: ArrayLike<number>, q: ArrayLike<number>, color: ArrayLike<number>) => void} */
  const segment = (p, q, color) => {
    out.set(p, k);
    out[k + 3] = q[0] - p[0]; out[k + 4] = q[1] - p[1]; out[k + 5] = q[2] - p[2];
    out.set(color, k + 6);
    k += FLOATS_PER_SEGMENT;
  };
  for (const { origin: o, direction: d, color, length: own = length, line = false } of arrows) {
    if (d[0] === 0 && d[1] === 0 && d[2] === 0) continue;
    const tip = [o[0] + own * d[0], o[1] + own * d[1], o[2] + own * d[2]];
    if (line) {
      segment([o[0] - own * d[0], o[1] - own * d[1], o[2] - own * d[2]], tip, color);
      continue;
    }
    // The head opens across the line of sight, so it reads as an arrow from the eye.
    let w = cross(d, tip);
    if (Math.hypot(...w) < 1e-6 * Math.hypot(...tip)) w = cross(d, [0, 1, 0]);
    if (Math.hypot(...w) < 1e-9) w = cross(d, [1, 0, 0]);
    const wl = Math.hypot(...w);
    segment(o, tip, color);
    for (const side of [1, -1]) {
      segment(tip, [0, 1, 2].map((c) => tip[c] - HEAD_LENGTH * own * d[c] + side * HEAD_WIDTH * own * w[c] / wl), color);
    }
  }
  return k / FLOATS_PER_SEGMENT;
}

/** @type {(a: ArrayLike<number>, b: ArrayLike<number>) => number[]} */
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];

export class InspectorArrows {
  /** @param {import('./lines.js').LineRenderer} lines the overlay pass, whose corner strip and program draw them */
  constructor(lines) {
    this.gl = lines.gl;
    this.state = lines.state;
    this.data = new Float32Array(MAX_ARROWS * 3 * FLOATS_PER_SEGMENT);
    this.lines = lines.segmentArray(this.data, SEGMENT_LAYOUT, this.gl.DYNAMIC_DRAW);
    /** @type {Arrow[]|null} the arrows in the buffer */
    this.shown = null;
    this.count = 0;
  }

  /**
   * Draws the arrows over the frame.
   * @param {import('./lines.js').LineRenderer} lines the overlay pass, whose program draws them
   * @param {import('../scene/scene.js').Scene} scene projection and viewport
   * @param {Arrow[]} arrows at most 2 + 2·MAX_LIGHTS
   */
  draw(lines, scene, arrows) {
    const { gl, state } = this;
    if (arrows !== this.shown) {
      this.shown = arrows;
      this.count = arrowVertices(this.data, arrows.slice(0, MAX_ARROWS));
      gl.bindBuffer(gl.ARRAY_BUFFER, this.lines.buffers[0]);
      gl.bufferSubData(gl.ARRAY_BUFFER, 0, this.data, 0, this.count * FLOATS_PER_SEGMENT);
    }
    if (!this.count) return;
    lines.begin(scene);
    state.set(gl.DEPTH_TEST, false);
    lines.draw('arrows', { ...this.lines, count: this.count }, {
      u_projection: scene.projection, u_modelView: IDENTITY, u_length: 1, u_color: [1, 1, 1],
    });
  }

  dispose() {
    deleteVertexArray(this.gl, this.state, this.lines);
  }
}
