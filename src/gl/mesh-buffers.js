// A mesh on the GPU: one vertex array object with positions, normals and indices.

/** Attribute locations shared by every program variant (bound before linking). */
export const ATTRIBUTES = { a_position: 0, a_normal: 1 };

export class MeshBuffers {
  /**
   * @param {WebGL2RenderingContext} gl
   * @param {import('../scene/meshes.js').Mesh} mesh
   */
  constructor(gl, mesh) {
    this.gl = gl;
    this.kind = mesh.kind;
    this.segments = mesh.segments;
    this.count = mesh.indices.length;
    this.indexType = mesh.indices instanceof Uint32Array ? gl.UNSIGNED_INT : gl.UNSIGNED_SHORT;
    this.vao = gl.createVertexArray();
    gl.bindVertexArray(this.vao);
    this.buffers = [
      this.attribute(ATTRIBUTES.a_position, mesh.positions),
      this.attribute(ATTRIBUTES.a_normal, mesh.normals),
    ];
    const indices = gl.createBuffer();
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, indices); // recorded in the VAO
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, mesh.indices, gl.STATIC_DRAW);
    this.buffers.push(indices);
    gl.bindVertexArray(null);
  }

  attribute(location, data) {
    const { gl } = this;
    const buffer = gl.createBuffer();
    gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
    gl.bufferData(gl.ARRAY_BUFFER, data, gl.STATIC_DRAW);
    gl.enableVertexAttribArray(location);
    gl.vertexAttribPointer(location, 3, gl.FLOAT, false, 0, 0);
    return buffer;
  }

  draw() {
    const { gl } = this;
    gl.bindVertexArray(this.vao);
    gl.drawElements(gl.TRIANGLES, this.count, this.indexType, 0);
    gl.bindVertexArray(null);
  }

  dispose() {
    this.gl.deleteVertexArray(this.vao);
    for (const b of this.buffers) this.gl.deleteBuffer(b);
  }
}
