// The one vertex-array builder: a VAO over float buffers (each interleaved or not) and an optional
// index buffer, with draw and delete. The mesh buffers and the line overlays both use it.

/**
 * One float buffer and the attributes it holds, interleaved in `layout` order.
 * @typedef {object} BufferSpec
 * @property {Float32Array} data
 * @property {[number, number][]} layout [attribute location, component count] per attribute
 *
 * @typedef {object} VertexArray
 * @property {WebGLVertexArrayObject} vao
 * @property {WebGLBuffer[]} buffers every buffer it owns, the index buffer last
 * @property {number} count the indices to draw, or the vertices if there are no indices
 * @property {number|null} indexType gl.UNSIGNED_SHORT or gl.UNSIGNED_INT; null to draw arrays
 */

/**
 * @param {WebGL2RenderingContext} gl
 * @param {import('./gl-state.js').GLState} state
 * @param {BufferSpec[]} specs
 * @param {Uint16Array|Uint32Array} [indices]
 * @returns {VertexArray}
 */
export function createVertexArray(gl, state, specs, indices) {
  const vao = gl.createVertexArray();
  state.bindVertexArray(vao);
  let vertices = 0;
  const buffers = specs.map(({ data, layout }) => {
    const floats = layout.reduce((sum, [, size]) => sum + size, 0);
    const buffer = gl.createBuffer();
    gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
    gl.bufferData(gl.ARRAY_BUFFER, data, gl.STATIC_DRAW);
    let offset = 0;
    for (const [location, size] of layout) {
      gl.enableVertexAttribArray(location);
      gl.vertexAttribPointer(location, size, gl.FLOAT, false, layout.length > 1 ? floats * 4 : 0, offset * 4);
      offset += size;
    }
    vertices = data.length / floats;
    return buffer;
  });
  let indexType = null;
  if (indices) {
    const buffer = gl.createBuffer();
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, buffer); // recorded in the VAO
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, indices, gl.STATIC_DRAW);
    buffers.push(buffer);
    indexType = indices instanceof Uint32Array ? gl.UNSIGNED_INT : gl.UNSIGNED_SHORT;
  }
  // Unbound, so no later ELEMENT_ARRAY_BUFFER binding can land in this VAO by accident.
  state.bindVertexArray(null);
  return { vao, buffers, count: indices ? indices.length : vertices, indexType };
}

/**
 * @param {WebGL2RenderingContext} gl
 * @param {import('./gl-state.js').GLState} state
 * @param {VertexArray} vertexArray
 * @param {number} mode gl.TRIANGLES, gl.LINES, …
 */
export function drawVertexArray(gl, state, { vao, count, indexType }, mode) {
  state.bindVertexArray(vao);
  if (indexType === null) gl.drawArrays(mode, 0, count);
  else gl.drawElements(mode, count, indexType, 0);
}

/**
 * @param {WebGL2RenderingContext} gl
 * @param {import('./gl-state.js').GLState} state
 * @param {VertexArray} vertexArray
 */
export function deleteVertexArray(gl, state, { vao, buffers }) {
  state.forget(vao);
  gl.deleteVertexArray(vao);
  for (const buffer of buffers) gl.deleteBuffer(buffer);
}
