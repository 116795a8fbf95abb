// A mesh on the GPU: one vertex array with positions, normals and indices.
import { createVertexArray } from './vertex-array.js';

/** Attribute locations shared by every program variant (bound before linking). */
export const ATTRIBUTES = { a_position: 0, a_normal: 1 };

/**
 * @param {WebGL2RenderingContext} gl
 * @param {import('./gl-state.js').GLState} state
 * @param {{positions: Float32Array, normals: Float32Array, indices: Uint16Array|Uint32Array}} mesh
 * @returns {import('./vertex-array.js').VertexArray}
 */
export function meshVertexArray(gl, state, { positions, normals, indices }) {
  return createVertexArray(gl, state, [
    { data: positions, layout: [[ATTRIBUTES.a_position, 3]] },
    { data: normals, layout: [[ATTRIBUTES.a_normal, 3]] },
  ], indices);
}
