// Line overlays drawn after the shaded object, with its depth buffer: per-vertex normals transformed
// by the normal matrix N = (M⁻¹)ᵀ and by the naive M, in two colours, and x/y/z axes (the object's,
// the world's, and a fixed eye-space gizmo in the lower-left corner). Shaders: shaders/lines.vert/.frag.
//
// Each kind of draw ("slot": correct, naive, object, world, eye) has its own linked copy of the
// program, so each keeps its own uniform values: a frame where nothing changed makes no uniform calls
// (with one object; several objects' normals share their slots). The axes use the AXES variant, with
// a per-vertex colour in their 6-vertex buffer and u_color as a tint. GL state goes through the
// GLState shared with the main renderer, so nothing is saved, read back or restored here.
// The lights' handles (src/scene/light-handles.js) are eye-space segments in the axes' layout, drawn
// over everything in each light's diffuse colour; their buffer is rebuilt only when they move.
import { mat3, mat4 } from 'gl-matrix';
import { ProgramCache } from '../gl/program.js';
import { GLState } from '../gl/gl-state.js';
import { ATTRIBUTES } from '../gl/mesh-buffers.js';
import { createVertexArray, deleteVertexArray, drawVertexArray } from '../gl/vertex-array.js';
import { createMesh } from '../scene/meshes.js';
import { MeshCache } from './mesh-cache.js';
import { handleSegments } from '../scene/light-handles.js';
import { AXIS_TINTS, AXIS_TINTS_ON_LIGHT, HANDLE_TINT_ON_LIGHT, LINE_COLORS, LINE_COLORS_ON_LIGHT, isLight } from '../core/colors.js';

/** Attribute locations of shaders/lines.vert: position and normal as for the meshes, then the line's own. */
export const LINE_ATTRIBUTES = { ...ATTRIBUTES, a_end: 2, a_color: 3 };

/** Normal length in eye space: 0.15 × the meshes' size (the sphere has radius 1). */
export const DEFAULT_NORMAL_LENGTH = 0.15;
/** Axis length in the axes' own space (object or world units). */
export const DEFAULT_AXIS_LENGTH = 1.5;

const { a_position, a_normal, a_end, a_color } = LINE_ATTRIBUTES;
/** @type {[number, number][]} Interleaved float layouts, [location, components]: normal lines, and axes with their colour. */
const NORMAL_LAYOUT = [[a_position, 3], [a_normal, 3], [a_end, 1]];
/** @type {[number, number][]} */
const AXIS_LAYOUT = [...NORMAL_LAYOUT, [a_color, 3]];
const SLOT_DEFINES = { correct: [], naive: [], object: ['AXES'], world: ['AXES'], eye: ['AXES'], lights: ['AXES'], arrows: ['AXES'] };
const IDENTITY4 = Object.freeze([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
const WHITE = Object.freeze([1, 1, 1]);

export class LineRenderer {
  /**
   * @param {WebGL2RenderingContext} gl
   * @param {{vertex: string, fragment: string}} sources GLSL of shaders/lines.vert and shaders/lines.frag
   * @param {object} [options]
   * @param {GLState} [options.state] the context's state owner, shared with the main renderer
   * @param {{compiles: number, lineBuilds: number}} [options.stats] counters to continue (after a context restore)
   */
  constructor(gl, sources, { state = new GLState(gl), stats = { compiles: 0, lineBuilds: 0 } } = {}) {
    this.gl = gl;
    this.state = state;
    this.stats = stats;
    this.programs = new ProgramCache(gl, {
      name: 'lines', vertexName: 'shaders/lines.vert', fragmentName: 'shaders/lines.frag', ...sources,
    }, LINE_ATTRIBUTES, () => this.stats.compiles++);
    // The normal lines of the meshes drawn since the last endFrame().
    this.normals = new MeshCache(({ kind, segments }) => {
      this.stats.lineBuilds++;
      return createVertexArray(gl, state, [{ data: normalLineVertices(createMesh(kind, segments)), layout: NORMAL_LAYOUT }]);
    }, (lines) => deleteVertexArray(gl, state, lines));
    /** @type {import('../gl/vertex-array.js').VertexArray|null} */
    this.axes = null;
    /** @type {import('../gl/vertex-array.js').VertexArray|null} the lights' handles, and the data they were made from */
    this.handles = null;
    /** @type {Float32Array} */
    this.handleData = new Float32Array(0);
    this.naiveMatrix = new Float32Array(9);
    this.gizmo = new Float32Array(16);
  }

  /**
   * Draws the normals of objects as segments from p_eye to p_eye + length·normalize(X·n), with
   * X = N (LINE_COLORS.correct) and X = M (LINE_COLORS.naive). Every naive set is drawn first, so
   * where the two agree (M a similarity) the correct colour is the one on top. Line buffers of meshes
   * not drawn in a frame are freed by endFrame().
   * @param {import('../scene/scene.js').Scene} scene projection and viewport
   * @param {LineObject|LineObject[]} objects the scene's objects, or one (a scene itself is one)
   * @param {{length?: number, naive?: boolean, correct?: boolean}} [options] length in eye space
   *
   * @typedef {object} LineObject
   * @property {{kind: string, segments: number}} mesh
   * @property {ArrayLike<number>} modelView MV, 4×4
   * @property {ArrayLike<number>} normalMatrix N, 3×3; correctNormalMatrix is used instead if present
   *   (scene objects carry both: normalMatrix is the one the teaching mode lights with)
   * @property {ArrayLike<number>} [correctNormalMatrix]
   * @property {ArrayLike<number>} [naiveNormalMatrix] M; the upper-left 3×3 of modelView if missing
   */
  drawNormals(scene, objects, { length = DEFAULT_NORMAL_LENGTH, naive = true, correct = true } = {}) {
    const list = Array.isArray(objects) ? objects : [objects];
    if (naive || correct) {
      this.begin(scene);
      const draw = (slot, object, normalMatrix) => this.draw(slot, this.normals.get(object.mesh), {
        u_projection: scene.projection, u_modelView: object.modelView, u_normalMatrix: normalMatrix,
        u_length: length, u_color: (isLight(scene.background) ? LINE_COLORS_ON_LIGHT : LINE_COLORS)[slot],
      });
      if (naive) {
        for (const o of list) draw('naive', o, o.naiveNormalMatrix ?? mat3.fromMat4(this.naiveMatrix, /** @type {import('gl-matrix').ReadonlyMat4} */ (o.modelView)));
      }
      if (correct) for (const o of list) draw('correct', o, o.correctNormalMatrix ?? o.normalMatrix);
    }
  }

  /**
   * Draws x/y/z axes (LINE_COLORS.axes) from the origin of each given space, `length` units of that
   * space long: the object's axes under its MV, the world's under the view matrix V. `eye` adds a
   * small screen-aligned gizmo in the lower-left corner (x right, y up, z toward the viewer), drawn
   * over everything.
   * @param {import('../scene/scene.js').Scene} scene projection and viewport
   * @param {{object?: ArrayLike<number>|null, world?: ArrayLike<number>|null, eye?: boolean, length?: number}} [options]
   *   object, world: 4×4 model-view matrices, or null for none
   */
  drawAxes(scene, { object = null, world = null, eye = false, length = DEFAULT_AXIS_LENGTH } = {}) {
    if (!object && !world && !eye) return;
    const { gl, state } = this;
    this.axes ??= createVertexArray(gl, state, [{ data: axisVertices(), layout: AXIS_LAYOUT }]);
    this.begin(scene);
    const draw = (slot, modelView, axisLength) => this.draw(slot, this.axes, {
      u_projection: scene.projection, u_modelView: modelView, u_length: axisLength,
      u_color: (isLight(scene.background) ? AXIS_TINTS_ON_LIGHT : AXIS_TINTS)[slot],
    });
    if (world) draw('world', world, length);
    if (object) draw('object', object, length);
    if (eye) {
      const gizmoLength = eyeGizmo(this.gizmo, scene.projection, scene.viewport);
      state.set(gl.DEPTH_TEST, false);
      draw('eye', this.gizmo, gizmoLength);
    }
  }

  /**
   * Draws the lights' handles (lightHandles() of src/scene/light-handles.js) over the picture, each in
   * its light's diffuse colour.
   * @param {import('../scene/scene.js').Scene} scene
   * @param {import('../scene/light-handles.js').Handle[]} handles
   */
  drawLights(scene, handles) {
    const { gl, state } = this;
    const data = handleVertices(handleSegments(scene, handles));
    if (data.length === 0) return;
    if (!this.handles || !sameNumbers(data, this.handleData)) {
      if (this.handles) deleteVertexArray(gl, state, this.handles);
      this.handles = createVertexArray(gl, state, [{ data, layout: AXIS_LAYOUT }]);
      this.handleData = data;
    }
    this.begin(scene);
    state.set(gl.DEPTH_TEST, false);
    const tint = isLight(scene.background) ? HANDLE_TINT_ON_LIGHT : WHITE;
    this.draw('lights', this.handles, { u_projection: scene.projection, u_modelView: IDENTITY4, u_length: 1, u_color: tint });
  }

  /**
   * @param {keyof SLOT_DEFINES} slot
   * @param {import('../gl/vertex-array.js').VertexArray} lines
   * @param {Record<string, number|ArrayLike<number>>} values uniforms
   */
  draw(slot, lines, values) {
    const { gl, state } = this;
    const { program, uniforms } = this.programs.get(slot, SLOT_DEFINES[slot]);
    state.useProgram(program);
    for (const name in values) uniforms.set(name, values[name]);
    drawVertexArray(gl, state, lines, gl.LINES);
  }

  /**
   * The lines' own state: the scene's depth buffer, tested with LEQUAL, so a set drawn exactly over
   * another (M a similarity) wins and a normal's base on the surface shows.
   * @param {import('../scene/scene.js').Scene} scene
   */
  begin(scene) {
    const { gl, state } = this;
    state.viewport(scene.viewport[0], scene.viewport[1], ...scene.viewportOrigin);
    state.set(gl.DEPTH_TEST, true);
    state.depthFunc(gl.LEQUAL);
  }

  /** Ends a frame: frees the normal lines of meshes whose normals it did not draw. */
  endFrame() {
    this.normals.sweep();
  }

  /** Deletes every program, vertex array and buffer. */
  dispose() {
    this.programs.dispose(this.state);
    this.normals.clear();
    if (this.axes) deleteVertexArray(this.gl, this.state, this.axes);
    if (this.handles) deleteVertexArray(this.gl, this.state, this.handles);
    this.axes = this.handles = null;
  }
}

/**
 * The vertex data of a mesh's normal lines: each vertex twice, as [position xyz, normal xyz, end],
 * end 0 then 1, for one gl.LINES draw.
 * @param {{positions: Float32Array, normals: Float32Array}} mesh
 * @returns {Float32Array} 14 numbers per mesh vertex
 */
export function normalLineVertices({ positions, normals }) {
  const count = positions.length / 3;
  const data = new Float32Array(count * 14);
  for (let i = 0; i < count; i++) {
    for (let end = 0; end < 2; end++) {
      const k = (2 * i + end) * 7;
      data.set(positions.subarray(3 * i, 3 * i + 3), k);
      data.set(normals.subarray(3 * i, 3 * i + 3), k + 3);
      data[k + 6] = end;
    }
  }
  return data;
}

/**
 * Segments as AXIS_LAYOUT vertices: [from xyz, to − from, end, colour rgb], drawn with u_length 1.
 * @param {{from: number[], to: number[], color: number[]}[]} segments
 * @returns {Float32Array<ArrayBuffer>}
 */
function handleVertices(segments) {
  const data = [];
  for (const { from, to, color } of segments) {
    const along = [to[0] - from[0], to[1] - from[1], to[2] - from[2]];
    for (const end of [0, 1]) data.push(...from, ...along, end, ...color);
  }
  return new Float32Array(data);
}

const sameNumbers = (a, b) => a.length === b.length && a.every((v, i) => v === b[i]);

/** Three axes from the origin, as [origin xyz, direction xyz, end, colour rgb] per vertex. */
function axisVertices() {
  const data = [];
  LINE_COLORS.axes.forEach((color, axis) => {
    const direction = [0, 0, 0];
    direction[axis] = 1;
    for (const end of [0, 1]) data.push(0, 0, 0, ...direction, end, ...color);
  });
  return new Float32Array(data);
}

/**
 * The eye-space gizmo: a translation to a point a fixed number of pixels from the lower-left corner,
 * 1 unit in front of the eye, so its axes are screen-aligned. Assumes a symmetric perspective
 * projection (mat4.perspective), where x_ndc = P[0]·x / depth and y_ndc = P[5]·y / depth.
 * @param {mat4} out the gizmo's model-view matrix
 * @param {ArrayLike<number>} projection
 * @param {[number, number]} viewport in pixels
 * @returns {number} the axis length in eye units that gives 8% of the smaller side (16 to 40 pixels)
 */
export function eyeGizmo(out, projection, [width, height]) {
  const lengthPixels = Math.min(40, Math.max(16, 0.08 * Math.min(width, height)));
  const marginPixels = 1.75 * lengthPixels;
  const depth = 1;
  mat4.fromTranslation(out, [
    (-1 + (2 * marginPixels) / width) * depth / projection[0],
    (-1 + (2 * marginPixels) / height) * depth / projection[5],
    -depth,
  ]);
  return ((2 * lengthPixels) / height) * depth / projection[5];
}
