// Draws one frame from a scene (see scene/scene.js) with the Phong program variant it needs.
// GL state lives here and only here; the renderer never reads the page state directly.
import { buildSource, createProgram } from '../gl/program.js';
import { Uniforms } from '../gl/uniforms.js';
import { ATTRIBUTES, MeshBuffers } from '../gl/mesh-buffers.js';
import { createMesh } from '../scene/meshes.js';
import { MAX_LIGHTS } from '../scene/state.js';
import { variantOf } from './variant.js';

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
    this.mesh = null;
    this.stats = stats;
    this.current = null; // the program in use
    // Packed light arrays, allocated once.
    this.lightPos = lightArrays();
    this.lightAmbient = lightArrays();
    this.lightDiffuse = lightArrays();
    this.lightSpecular = lightArrays();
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

  /** Rebuilds the mesh buffers only when the mesh kind or segment count changed. */
  useMesh({ kind, segments }) {
    if (this.mesh && this.mesh.kind === kind && this.mesh.segments === segments) return this.mesh;
    this.mesh?.dispose();
    this.mesh = new MeshBuffers(this.gl, createMesh(kind, segments));
    this.stats.meshBuilds++;
    return this.mesh;
  }

  /** @param {ReturnType<import('../scene/scene.js').buildScene>} scene */
  draw(scene) {
    const { gl } = this;
    const { program, uniforms } = this.variant(variantOf(scene));
    const mesh = this.useMesh(scene.mesh);

    gl.viewport(0, 0, scene.viewport[0], scene.viewport[1]);
    gl.clearColor(...scene.background);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    gl.frontFace(scene.frontFace > 0 ? gl.CCW : gl.CW);
    if (this.current !== program) {
      gl.useProgram(program);
      this.current = program;
    }

    // Uniforms the variant compiled out are unknown to `uniforms` and cost nothing.
    uniforms.set('u_projection', scene.projection);
    uniforms.set('u_modelView', scene.modelView);
    uniforms.set('u_normalMatrix', scene.normalMatrix);
    const n = this.packLights(scene.lights);
    uniforms.set('u_lightPosEye', this.lightPos[n]);
    uniforms.set('u_lightAmbient', this.lightAmbient[n]);
    uniforms.set('u_lightDiffuse', this.lightDiffuse[n]);
    uniforms.set('u_lightSpecular', this.lightSpecular[n]);
    uniforms.set('u_globalAmbient', scene.globalAmbient);
    uniforms.set('u_materialAmbient', scene.material.ambient);
    uniforms.set('u_materialDiffuse', scene.material.diffuse);
    uniforms.set('u_materialSpecular', scene.material.specular);
    uniforms.set('u_shininess', scene.material.shininess);

    mesh.draw();
    this.stats.frames++;
  }

  /** Packs the enabled lights into the shared arrays; returns their count (the views to upload). */
  packLights(lights) {
    lights.forEach((light, i) => {
      writeLightPosition(this.lightPos[8], i * 3, light.positionEye);
      this.lightAmbient[8].set(light.ambient, i * 3);
      this.lightDiffuse[8].set(light.diffuse, i * 3);
      this.lightSpecular[8].set(light.specular, i * 3);
    });
    return lights.length;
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

/** One array for up to MAX_LIGHTS vec3s, and a view of its first n for each n (allocated once). */
function lightArrays() {
  const data = new Float32Array(MAX_LIGHTS * 3);
  return Array.from({ length: MAX_LIGHTS + 1 }, (_, n) => data.subarray(0, n * 3));
}
