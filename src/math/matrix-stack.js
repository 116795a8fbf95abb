// The lecture's matrix stack (ms.current(), push, pop, load, mult, translate, rotate, scale) on
// gl-matrix's mat4. Unlike the lecture's MatrixStack.js, push() stores a *copy*: gl-matrix operates
// in place, so a stored reference would be changed by the very next translate().
import { mat4 } from 'gl-matrix';

/** @typedef {import('gl-matrix').mat4} Mat4 */

export class MatrixStack {
  constructor() {
    /** @type {Mat4[]} saved matrices; the current matrix is not among them */
    this.saved = [];
    /** @type {Mat4} */
    this.top = mat4.identity(new Float64Array(16));
    /** @type {Mat4[]} */
    // Scratch matrices for push(): reused so a frame's push/pop pairs allocate nothing once warm.
    this.pool = [];
  }

  /** @returns {Mat4} the current matrix (live: copy it if you keep it) */
  current() {
    return this.top;
  }

  /** Number of matrices saved by push() and not yet popped. */
  get depth() {
    return this.saved.length;
  }

  /** Saves a copy of the current matrix. */
  push() {
    const copy = this.pool.pop() ?? new Float64Array(16);
    this.saved.push(mat4.copy(copy, this.top));
    return this;
  }

  /** Restores the matrix saved by the matching push(). Throws on an empty stack. */
  pop() {
    const m = this.saved.pop();
    if (!m) throw new Error('MatrixStack.pop(): the stack is empty (more pop() calls than push())');
    mat4.copy(this.top, m);
    this.pool.push(m);
    return this;
  }

  /** Replaces the current matrix with m (copied). @param {import('gl-matrix').ReadonlyMat4} m 16 numbers, column-major */
  load(m) {
    mat4.copy(this.top, m);
    return this;
  }

  /** Resets the current matrix to the identity. */
  loadIdentity() {
    mat4.identity(this.top);
    return this;
  }

  /** current = current · m @param {import('gl-matrix').ReadonlyMat4} m */
  mult(m) {
    mat4.multiply(this.top, this.top, m);
    return this;
  }

  /** current = current · T(v) @param {import('gl-matrix').ReadonlyVec3} v [x, y, z] */
  translate(v) {
    mat4.translate(this.top, this.top, v);
    return this;
  }

  /** current = current · R(angle, axis) @param {number} angle radians @param {import('gl-matrix').ReadonlyVec3} axis */
  rotate(angle, axis) {
    // gl-matrix's mat4.rotate returns null (and leaves out untouched) for a zero axis; say so instead.
    if (Math.hypot(axis[0], axis[1], axis[2]) === 0) {
      throw new Error('MatrixStack.rotate(): the rotation axis is the zero vector');
    }
    mat4.rotate(this.top, this.top, angle, axis);
    return this;
  }

  /** current = current · S(v) @param {import('gl-matrix').ReadonlyVec3} v [sx, sy, sz] */
  scale(v) {
    mat4.scale(this.top, this.top, v);
    return this;
  }
}
