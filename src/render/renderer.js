// Draws one frame from a scene (see scene/scene.js) with the Phong program variant it needs. GL state
// is set through the GLState it shares with the line overlays; the renderer never reads the page state.
import { ProgramCache } from '../gl/program.js';
import { GLState } from '../gl/gl-state.js';
import { ATTRIBUTES, meshVertexArray } from '../gl/mesh-buffers.js';
import { deleteVertexArray, drawVertexArray } from '../gl/vertex-array.js';
import { createMesh } from '../scene/meshes.js';
import { MAX_LIGHTS } from '../core/limits.js';
import { ambientTerm } from '../lighting/equation.js';
import { variantOf } from './variant.js';
import { MeshCache } from './mesh-cache.js';

/**
 * @typedef {object} RendererStats
 * @property {number} frames drawn (counted by FrameRenderer: a split frame draws twice, and is one frame)
 * @property {number} compiles Phong variants compiled
 * @property {number} meshBuilds mesh vertex arrays built
 */

export class Renderer {
  /**
   * @param {WebGL2RenderingContext} gl
   * @param {{vertex: string, fragment: string, chunks: Record<string, string>}} shaders GLSL sources
   * @param {object} [options]
   * @param {GLState} [options.state] the context's state owner, shared with the other passes
   * @param {RendererStats} [options.stats] counters to continue (after a context restore)
   */
  constructor(gl, shaders, { state = new GLState(gl), stats = { frames: 0, compiles: 0, meshBuilds: 0 } } = {}) {
    this.gl = gl;
    this.state = state;
    this.stats = stats;
    this.programs = new ProgramCache(gl, {
      name: 'phong', vertexName: 'shaders/phong.vert', fragmentName: 'shaders/phong.frag', ...shaders,
    }, ATTRIBUTES, () => this.stats.compiles++);
    this.meshes = new MeshCache(({ kind, segments }) => {
      this.stats.meshBuilds++;
      return meshVertexArray(gl, state, createMesh(kind, segments));
    }, (vertexArray) => deleteVertexArray(gl, state, vertexArray));
    this.lighting = lightingArrays(); // allocated once
  }

  /**
   * Starts compiling the scene's Phong variant, without waiting for the compiler: draw() then finds it
   * compiled (or waits only for what is left). The first frame's variant compiles during the first paint.
   * @param {import('../scene/scene.js').Scene} scene
   */
  prepare(scene) {
    const { key, defines } = variantOf(scene);
    this.programs.prepare(key, defines);
  }

  /**
   * Clears the scene's viewport and draws its objects.
   * @param {import('../scene/scene.js').Scene} scene
   * @param {boolean} [scissor] the viewport is part of the drawing buffer (a half of the split view):
   *   the scissor test keeps the clear inside it
   */
  draw(scene, scissor = false) {
    const { gl, state } = this;
    const { key, defines } = variantOf(scene);
    const { program, uniforms } = this.programs.get(key, defines);

    state.set(gl.DITHER, false);
    state.set(gl.DEPTH_TEST, true);
    state.depthFunc(gl.LESS);
    state.set(gl.CULL_FACE, true); // every mesh is closed: back faces are never visible
    const [x, y] = scene.viewportOrigin;
    state.viewport(scene.viewport[0], scene.viewport[1], x, y);
    state.scissor(scissor ? [x, y, scene.viewport[0], scene.viewport[1]] : null);
    gl.clearColor(scene.background[0], scene.background[1], scene.background[2], scene.background[3]);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    state.useProgram(program);

    // Uniforms the variant compiled out are unknown to `uniforms` and cost nothing.
    uniforms.set('u_projection', scene.projection);
    for (const [name, value] of writeLightingUniforms(scene, this.lighting)) uniforms.set(name, value);
    for (const object of scene.objects) {
      state.frontFace(object.frontFace > 0 ? gl.CCW : gl.CW);
      uniforms.set('u_modelView', object.modelView);
      uniforms.set('u_normalMatrix', object.normalMatrix);
      uniforms.set('u_correctNormalMatrix', object.correctNormalMatrix);
      drawVertexArray(gl, state, this.meshes.get(object.mesh), gl.TRIANGLES);
    }
    this.meshes.sweep();
  }

  /** Deletes every program and vertex array. */
  dispose() {
    this.programs.dispose(this.state);
    this.meshes.clear();
  }
}

/**
 * A light's u_lightPosEye entry: xyz of positionEye (the type is compiled into the variant). A direction
 * is normalized here once instead of in every fragment; a zero direction stays zero, and the shader's
 * gate then closes.
 * @param {Float32Array|number[]} out
 * @param {number} offset where the three numbers go
 * @param {number[]} positionEye [x, y, z, w], w = 0 for a direction
 * @returns out
 */
export function writeLightPosition(out, offset, positionEye) {
  const [x, y, z, w] = positionEye;
  const k = w === 0 ? 1 / (Math.hypot(x, y, z) || 1) : 1;
  out[offset] = x * k;
  out[offset + 1] = y * k;
  out[offset + 2] = z * k;
  return out;
}

/**
 * The lighting uniforms of a scene, as lighting.glsl takes them: what is the same at every pixel is
 * computed here once, in float64, instead of in every fragment.
 *   u_ambient            I_a = g_a + Σ l_a,i · m_a (componentwise)
 *   u_lightPosEye[i]     see writeLightPosition()
 *   u_diffuseProduct[i]  l_d,i · m_d
 *   u_specularProduct[i] l_s,i · m_s
 *   u_shininess          s
 * @param {Pick<import('../lighting/equation.js').LightingInputs, 'lights'|'globalAmbient'|'material'>} scene
 *   scene.lights are the enabled lights
 * @param {ReturnType<typeof lightingArrays>} [arrays] where to write (from lightingArrays(); reused each frame)
 * @returns {Array<[string, number|Float32Array]>} name and value of each uniform; arrays are views of `arrays`
 */
export function writeLightingUniforms({ lights, globalAmbient, material }, arrays = lightingArrays()) {
  const { ambient, positions, diffuse, specular } = arrays;
  ambientTerm(ambient, { lights, globalAmbient, material });
  lights.forEach((light, i) => {
    writeLightPosition(positions[MAX_LIGHTS], 3 * i, light.positionEye);
    for (let c = 0; c < 3; c++) {
      diffuse[MAX_LIGHTS][3 * i + c] = light.diffuse[c] * material.diffuse[c];
      specular[MAX_LIGHTS][3 * i + c] = light.specular[c] * material.specular[c];
    }
  });
  const n = lights.length;
  return [
    ['u_ambient', ambient],
    ['u_lightPosEye', positions[n]],
    ['u_diffuseProduct', diffuse[n]],
    ['u_specularProduct', specular[n]],
    ['u_shininess', material.shininess],
  ];
}

/** The float32 arrays writeLightingUniforms() fills: each light array with a view of its first n vec3s for each n. */
export function lightingArrays() {
  return { ambient: new Float32Array(3), positions: lightArrays(), diffuse: lightArrays(), specular: lightArrays() };
}

/** One array for up to MAX_LIGHTS vec3s, and a view of its first n for each n (allocated once). */
function lightArrays() {
  const data = new Float32Array(MAX_LIGHTS * 3);
  return Array.from({ length: MAX_LIGHTS + 1 }, (_, n) => data.subarray(0, n * 3));
}
