// Draws one frame from a scene (see scene/scene.js) with the Phong program variant it needs.
// GL state lives here and only here; the renderer never reads the page state directly.
import { buildSource, createProgram } from '../gl/program.js';
import { Uniforms } from '../gl/uniforms.js';
import { ATTRIBUTES, MeshBuffers } from '../gl/mesh-buffers.js';
import { createMesh } from '../scene/meshes.js';
import { MAX_LIGHTS } from '../scene/state.js';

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
    // Packed light arrays, allocated once.
    this.lightPos = new Float32Array(MAX_LIGHTS * 4);
    this.lightAmbient = new Float32Array(MAX_LIGHTS * 3);
    this.lightDiffuse = new Float32Array(MAX_LIGHTS * 3);
    this.lightSpecular = new Float32Array(MAX_LIGHTS * 3);
    this.terms = new Float32Array(3);
    gl.disable(gl.DITHER);
    gl.enable(gl.DEPTH_TEST);
    gl.enable(gl.CULL_FACE); // every mesh is closed: back faces are never visible
  }

  /** The program for a shading mode, compiled on first use and cached. */
  variant(shading) {
    let entry = this.programs.get(shading);
    if (!entry) {
      const defines = shading === 'vertex' ? ['PER_VERTEX'] : [];
      const { chunks } = this.shaders;
      const { program, uniforms } = createProgram(this.gl, {
        name: `phong (${shading === 'vertex' ? 'per-vertex' : 'per-fragment'})`,
        vertexName: 'shaders/phong.vert',
        fragmentName: 'shaders/phong.frag',
        vertex: buildSource(this.shaders.vertex, defines, chunks),
        fragment: buildSource(this.shaders.fragment, defines, chunks),
      }, ATTRIBUTES);
      this.stats.compiles++;
      entry = { program, uniforms: new Uniforms(this.gl, uniforms) };
      this.programs.set(shading, entry);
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
    const { program, uniforms } = this.variant(scene.shading);
    const mesh = this.useMesh(scene.mesh);

    gl.viewport(0, 0, scene.viewport[0], scene.viewport[1]);
    gl.clearColor(...scene.background);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    gl.frontFace(scene.frontFace > 0 ? gl.CCW : gl.CW);
    gl.useProgram(program);

    uniforms.set('u_projection', scene.projection);
    uniforms.set('u_modelView', scene.modelView);
    uniforms.set('u_normalMatrix', scene.normalMatrix);
    this.packLights(scene.lights);
    uniforms.set('u_lightCount', scene.lights.length);
    uniforms.set('u_lightPosEye', this.lightPos);
    uniforms.set('u_lightAmbient', this.lightAmbient);
    uniforms.set('u_lightDiffuse', this.lightDiffuse);
    uniforms.set('u_lightSpecular', this.lightSpecular);
    uniforms.set('u_globalAmbient', scene.globalAmbient);
    uniforms.set('u_materialAmbient', scene.material.ambient);
    uniforms.set('u_materialDiffuse', scene.material.diffuse);
    uniforms.set('u_materialSpecular', scene.material.specular);
    uniforms.set('u_shininess', scene.material.shininess);
    this.terms[0] = scene.terms.ambient ? 1 : 0;
    this.terms[1] = scene.terms.diffuse ? 1 : 0;
    this.terms[2] = scene.terms.specular ? 1 : 0;
    uniforms.set('u_terms', this.terms);

    mesh.draw();
    this.stats.frames++;
  }

  packLights(lights) {
    this.lightPos.fill(0);
    this.lightAmbient.fill(0);
    this.lightDiffuse.fill(0);
    this.lightSpecular.fill(0);
    lights.forEach((light, i) => {
      this.lightPos.set(light.positionEye, i * 4);
      this.lightAmbient.set(light.ambient, i * 3);
      this.lightDiffuse.set(light.diffuse, i * 3);
      this.lightSpecular.set(light.specular, i * 3);
    });
  }
}
