// Draws one frame from a scene (see scene/scene.js) with the Phong program variant it needs.
// GL state lives here and only here; the renderer never reads the page state directly.
import { buildSource, createProgram } from '../gl/program.js';
import { Uniforms } from '../gl/uniforms.js';
import { ATTRIBUTES, MeshBuffers } from '../gl/mesh-buffers.js';
import { createMesh } from '../scene/meshes.js';
import { MAX_LIGHTS } from '../scene/state.js';
import { variantOf } from './variant.js';
import { MeshCache } from './mesh-cache.js';

export class Renderer {
  /**
   * @param {WebGL2RenderingContext} gl
   * @param {{vertex: string, fragment: string, chunks: Record<string, string>}} shaders GLSL sources
   * @param {{frames: number, compiles: number, meshBuilds: number}} [stats] counters to continue (after a context restore)
   */
  constructor(gl, shaders, stats = { frames: 0, compiles: 0, meshBuilds: 0 }) {
    this.gl = gl;
    this.shaders = shaders;
    this.programs = new Map(); // variant key -> {program, uniforms}
    // The vertex buffers of the meshes of the latest frame.
    this.meshes = new MeshCache(({ kind, segments }) => {
      this.stats.meshBuilds++;
      return new MeshBuffers(gl, createMesh(kind, segments));
    }, (buffers) => buffers.dispose());
    this.stats = stats;
    this.current = null; // the program in use
    this.lighting = lightingArrays(); // allocated once
    gl.disable(gl.DITHER);
    gl.enable(gl.DEPTH_TEST);
    gl.enable(gl.CULL_FACE); // every mesh is closed: back faces are never visible
  }

  /** The program for a variant (see variant.js), compiled on first use and cached. */
  variant({ key, defines }) {
    let entry = this.programs.get(key);
    if (!entry) {
      const { chunks } = this.shaders;
      const { program, uniforms } = createProgram(this.gl, {
        name: `phong (${key})`,
        vertexName: 'shaders/phong.vert',
        fragmentName: 'shaders/phong.frag',
        vertex: buildSource(this.shaders.vertex, defines, chunks),
        fragment: buildSource(this.shaders.fragment, defines, chunks),
      }, ATTRIBUTES);
      this.stats.compiles++;
      entry = { program, uniforms: new Uniforms(this.gl, uniforms) };
      this.programs.set(key, entry);
    }
    return entry;
  }

  /** @param {ReturnType<import('../scene/scene.js').buildScene>} scene */
  draw(scene) {
    const { gl } = this;
    const { program, uniforms } = this.variant(variantOf(scene));

    gl.viewport(0, 0, scene.viewport[0], scene.viewport[1]);
    gl.clearColor(...scene.background);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    if (this.current !== program) {
      gl.useProgram(program);
      this.current = program;
    }

    // Uniforms the variant compiled out are unknown to `uniforms` and cost nothing.
    uniforms.set('u_projection', scene.projection);
    for (const [name, value] of writeLightingUniforms(scene, this.lighting)) uniforms.set(name, value);
    for (const object of scene.objects) {
      gl.frontFace(object.frontFace > 0 ? gl.CCW : gl.CW);
      uniforms.set('u_modelView', object.modelView);
      uniforms.set('u_normalMatrix', object.normalMatrix);
      uniforms.set('u_correctNormalMatrix', object.correctNormalMatrix);
      this.meshes.get(object.mesh).draw();
    }
    this.meshes.keepOnly(scene.objects);
    this.stats.frames++;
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
 * @param {{lights: object[], globalAmbient: number[], material: object}} scene scene.lights are the enabled lights
 * @param {ReturnType<typeof lightingArrays>} [arrays] where to write (from lightingArrays(); reused each frame)
 * @returns {Array<[string, number|Float32Array]>} name and value of each uniform; arrays are views of `arrays`
 */
export function writeLightingUniforms({ lights, globalAmbient, material }, arrays = lightingArrays()) {
  const { ambient, positions, diffuse, specular } = arrays;
  for (let c = 0; c < 3; c++) {
    let lightAmbient = 0;
    for (const light of lights) lightAmbient += light.ambient[c];
    ambient[c] = globalAmbient[c] + lightAmbient * material.ambient[c];
  }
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
