// Uniform uploads for one linked program: locations come from its one-time introspection, and the
// last value sent to each uniform is kept, so a value that did not change costs no GL call.

export class Uniforms {
  /**
   * @param {WebGL2RenderingContext} gl
   * @param {Map<string, import('./program.js').UniformInfo>} info from createProgram
   */
  constructor(gl, info) {
    this.gl = gl;
    /** @type {Map<string, {location: WebGLUniformLocation|null, upload: Upload, last: number|Float32Array|null}>} */
    this.entries = new Map();
    for (const [name, { location, type }] of info) {
      const upload = uploader(gl, type);
      if (!upload) throw new Error(`uniform ${name}: type 0x${type.toString(16)} is not supported`);
      this.entries.set(name, { location, upload, last: null });
    }
  }

  /**
   * Sends a value if it differs from the last one sent. Unknown names are ignored: a uniform the
   * compiler removed (unused in this variant) has no location.
   * @param {string} name
   * @param {number|ArrayLike<number>} value
   */
  set(name, value) {
    const entry = this.entries.get(name);
    if (!entry) return;
    if (typeof value === 'number') {
      if (entry.last === value) return;
      entry.last = value;
    } else {
      let last = entry.last;
      if (last instanceof Float32Array && sameValues(last, value)) return;
      if (!(last instanceof Float32Array) || last.length !== value.length) entry.last = last = new Float32Array(value.length);
      last.set(value);
    }
    entry.upload(entry.location, value);
  }
}

/**
 * @param {Float32Array} a the last value sent
 * @param {ArrayLike<number>} b
 * @returns {boolean}
 */
function sameValues(a, b) {
  if (a.length !== b.length) return false;
  // Compare as float32, the precision the GPU receives.
  for (let i = 0; i < a.length; i++) if (a[i] !== Math.fround(b[i])) return false;
  return true;
}

/**
 * Sends one uniform's value. The caller passes a number to a scalar and a list to a vector or matrix
 * (the shaders' own types); WebGL takes any list of numbers, although its types name only two.
 * @typedef {(location: WebGLUniformLocation|null, value: number|ArrayLike<number>) => void} Upload
 */

/**
 * @param {WebGL2RenderingContext} gl
 * @param {number} type a uniform's type from getActiveUniform
 * @returns {Upload|null} null for a type this page does not send
 */
function uploader(gl, type) {
  switch (type) {
    case gl.FLOAT: return (l, v) => gl.uniform1f(l, /** @type {number} */ (v));
    case gl.INT:
    case gl.BOOL: return (l, v) => gl.uniform1i(l, /** @type {number} */ (v));
    case gl.FLOAT_VEC2: return (l, v) => gl.uniform2fv(l, /** @type {Float32List} */ (v));
    case gl.FLOAT_VEC3: return (l, v) => gl.uniform3fv(l, /** @type {Float32List} */ (v));
    case gl.FLOAT_VEC4: return (l, v) => gl.uniform4fv(l, /** @type {Float32List} */ (v));
    case gl.FLOAT_MAT3: return (l, v) => gl.uniformMatrix3fv(l, false, /** @type {Float32List} */ (v));
    case gl.FLOAT_MAT4: return (l, v) => gl.uniformMatrix4fv(l, false, /** @type {Float32List} */ (v));
    default: return null;
  }
}
