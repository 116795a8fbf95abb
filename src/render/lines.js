// Line overlays drawn after the shaded object, with its depth buffer: per-vertex normals transformed
// by the normal matrix N = (M⁻¹)ᵀ and by the naive M, in two colours, and x/y/z axes (the object's,
// the world's, dashed, and a fixed eye-space gizmo in the lower-left corner). Shaders: shaders/lines.vert/.frag.
// Every line is a quad a few CSS pixels wide (overlayLineWidth), one instance per segment of a shared
// 4-corner strip: one instanced draw per set, whatever its number of segments.
//
// Each kind of draw ("slot": correct, naive, object, world, eye) has its own linked copy of the
// program, so each keeps its own uniform values: a frame where nothing changed makes no uniform calls
// (with one object; several objects' normals share their slots). The axes use the AXES variant, with
// a per-segment colour in their 3-segment buffer and u_color as a tint. GL state goes through the
// GLState shared with the main renderer, so nothing is saved, read back or restored here.
// The lights' handles (src/scene/light-handles.js) are eye-space segments in the axes' layout, drawn
// over everything in each light's colour (lightColor); their buffer is rebuilt only when they move.
import { mat3 } from 'gl-matrix';
import { ProgramCache } from '../gl/program.js';
import { GLState } from '../gl/gl-state.js';
import { ATTRIBUTES } from '../gl/mesh-buffers.js';
import { deleteVertexArray } from '../gl/vertex-array.js';
import { createMesh } from '../scene/meshes.js';
import { MeshCache } from './mesh-cache.js';
import { handleSegments } from '../scene/light-handles.js';
import { DEFAULT_AXIS_LENGTH, eyeGizmo } from '../scene/axes.js';
import { AXIS_TINTS, AXIS_TINTS_ON_LIGHT, LINE_COLORS, LINE_COLORS_ON_LIGHT, isLight, lightColor } from '../core/colors.js';

/** Attribute locations of shaders/lines.vert: position and normal as for the meshes, then the line's own. */
export const LINE_ATTRIBUTES = { ...ATTRIBUTES, a_corner: 2, a_color: 3 };

/**
 * The overlays' line width: LINE_WIDTH_1080P CSS px on a picture of PRESENT_PICTURE_CSS (presentation
 * mode at 1920×1080), in proportion on other sizes, never under MIN_LINE_WIDTH.
 */
export const LINE_WIDTH_1080P = 3.2;
export const PRESENT_PICTURE_CSS = 1037;
export const MIN_LINE_WIDTH = 1.5;
/** The world axes' dash period, in line widths (60% drawn). */
const DASH_WIDTHS = 6;

/**
 * The overlays' line width in drawing-buffer pixels for a picture.
 * @param {[number, number]} viewport the picture's (or a split half's) drawing-buffer size
 * @param {number} pixelRatio drawing-buffer pixels per CSS pixel
 * @returns {number}
 */
export function overlayLineWidth([width, height], pixelRatio) {
  const ratio = pixelRatio > 0 && Number.isFinite(pixelRatio) ? pixelRatio : 1;
  // The larger side: a split half is as high as the whole picture, and its lines as wide.
  const css = Math.max(width, height) / ratio;
  return ratio * Math.max(MIN_LINE_WIDTH, (LINE_WIDTH_1080P * css) / PRESENT_PICTURE_CSS);
}

/** Normal length in eye space: 0.15 × the meshes' size (the sphere has radius 1). */
export const DEFAULT_NORMAL_LENGTH = 0.15;

const { a_position, a_normal, a_corner, a_color } = LINE_ATTRIBUTES;
/** @type {[number, number][]} Per-segment float layouts, [location, components]: normal lines, and segments with their colour. */
const NORMAL_LAYOUT = [[a_position, 3], [a_normal, 3]];
/** @type {[number, number][]} [base xyz, tip − base (or an axis' direction) xyz, colour rgb] */
export const SEGMENT_LAYOUT = [...NORMAL_LAYOUT, [a_color, 3]];
/** The strip's corners: [end, side], base then tip, counter-clockwise on screen (so CULL_FACE keeps them). */
const CORNERS = new Float32Array([0, 1, 0, -1, 1, 1, 1, -1]);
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
      return this.segmentArray(normalLineVertices(createMesh(kind, segments)), NORMAL_LAYOUT);
    }, (lines) => deleteVertexArray(gl, state, lines));
    /** @type {WebGLBuffer|null} the strip's corners, shared by every set's vertex array */
    this.corners = null;
    /** Drawing-buffer pixels per CSS pixel, for the lines' width (setPixelRatio). */
    this.pixelRatio = 1;
    this.lineWidth = 1;
    this.viewportSize = new Float32Array(2);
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
   * The canvas' drawing-buffer pixels per CSS pixel (devicePixelRatio), so the lines keep their CSS width.
   * @param {number} ratio
   */
  setPixelRatio(ratio) {
    this.pixelRatio = ratio;
  }

  /**
   * A vertex array of segments, one instance each, over the shared corner strip.
   * @param {Float32Array} data the segments, interleaved in `layout`
   * @param {[number, number][]} layout NORMAL_LAYOUT or SEGMENT_LAYOUT
   * @param {number} [usage] gl.STATIC_DRAW, or gl.DYNAMIC_DRAW for data rewritten in place
   * @returns {import('../gl/vertex-array.js').VertexArray} count: the segments; buffers: the segments'
   *   only (the corners stay, for the other sets)
   */
  segmentArray(data, layout, usage = this.gl.STATIC_DRAW) {
    const { gl, state } = this;
    const vao = gl.createVertexArray();
    state.bindVertexArray(vao);
    if (!this.corners) {
      this.corners = gl.createBuffer();
      gl.bindBuffer(gl.ARRAY_BUFFER, this.corners);
      gl.bufferData(gl.ARRAY_BUFFER, CORNERS, gl.STATIC_DRAW);
    } else {
      gl.bindBuffer(gl.ARRAY_BUFFER, this.corners);
    }
    gl.enableVertexAttribArray(a_corner);
    gl.vertexAttribPointer(a_corner, 2, gl.FLOAT, false, 0, 0);
    const buffer = gl.createBuffer();
    gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
    gl.bufferData(gl.ARRAY_BUFFER, data, usage);
    const floats = layout.reduce((sum, [, size]) => sum + size, 0);
    let offset = 0;
    for (const [location, size] of layout) {
      gl.enableVertexAttribArray(location);
      gl.vertexAttribPointer(location, size, gl.FLOAT, false, floats * 4, offset * 4);
      gl.vertexAttribDivisor(location, 1);
      offset += size;
    }
    state.bindVertexArray(null);
    return { vao, buffers: [buffer], count: data.length / floats, indexType: null };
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
      /** @type {(slot: 'correct'|'naive', object: LineObject, normalMatrix: ArrayLike<number>) => void} */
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
    const axes = (this.axes ??= this.segmentArray(axisVertices(), SEGMENT_LAYOUT));
    this.begin(scene);
    /** @type {(slot: 'object'|'world'|'eye', modelView: ArrayLike<number>, axisLength: number) => void} */
    const draw = (slot, modelView, axisLength) => this.draw(slot, axes, {
      u_projection: scene.projection, u_modelView: modelView, u_length: axisLength,
      u_color: (isLight(scene.background) ? AXIS_TINTS_ON_LIGHT : AXIS_TINTS)[slot],
      u_dash: slot === 'world' ? DASH_WIDTHS * this.lineWidth : 0,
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
   * its light's colour on the scene's background (lightColor).
   * @param {import('../scene/scene.js').Scene} scene
   * @param {import('../scene/light-handles.js').Handle[]} handles
   */
  drawLights(scene, handles) {
    const { gl, state } = this;
    const data = segmentVertices(handleSegments(scene, handles), scene.background);
    if (data.length === 0) return;
    if (!this.handles || !sameNumbers(data, this.handleData)) {
      if (this.handles) deleteVertexArray(gl, state, this.handles);
      this.handles = this.segmentArray(data, SEGMENT_LAYOUT);
      this.handleData = data;
    }
    this.begin(scene);
    state.set(gl.DEPTH_TEST, false);
    this.draw('lights', this.handles, { u_projection: scene.projection, u_modelView: IDENTITY4, u_length: 1, u_color: WHITE });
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
    uniforms.set('u_viewport', this.viewportSize);
    uniforms.set('u_lineWidth', this.lineWidth);
    state.bindVertexArray(lines.vao);
    gl.drawArraysInstanced(gl.TRIANGLE_STRIP, 0, 4, lines.count);
  }

  /**
   * The lines' own state: the scene's depth buffer, tested with LEQUAL, so a set drawn exactly over
   * another (M a similarity) wins and a normal's base on the surface shows; the quads' own winding
   * (counter-clockwise) in front, which a mirrored object left clockwise.
   * @param {import('../scene/scene.js').Scene} scene
   */
  begin(scene) {
    const { gl, state } = this;
    state.viewport(scene.viewport[0], scene.viewport[1], ...scene.viewportOrigin);
    this.viewportSize[0] = scene.viewport[0];
    this.viewportSize[1] = scene.viewport[1];
    this.lineWidth = overlayLineWidth(scene.viewport, this.pixelRatio);
    state.set(gl.DEPTH_TEST, true);
    state.depthFunc(gl.LEQUAL);
    state.frontFace(gl.CCW);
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
    if (this.corners) this.gl.deleteBuffer(this.corners);
    this.axes = this.handles = this.corners = null;
  }
}

/**
 * The instance data of a mesh's normal lines: [position xyz, normal xyz] per mesh vertex, one segment each.
 * @param {{positions: Float32Array, normals: Float32Array}} mesh
 * @returns {Float32Array} 6 numbers per mesh vertex
 */
export function normalLineVertices({ positions, normals }) {
  const count = positions.length / 3;
  const data = new Float32Array(count * 6);
  for (let i = 0; i < count; i++) {
    data.set(positions.subarray(3 * i, 3 * i + 3), 6 * i);
    data.set(normals.subarray(3 * i, 3 * i + 3), 6 * i + 3);
  }
  return data;
}

/**
 * The handles' segments in SEGMENT_LAYOUT: [from xyz, to − from, colour rgb], drawn with u_length 1,
 * each in its light's colour on the background.
 * @param {{from: number[], to: number[], color: number[]}[]} segments
 * @param {ArrayLike<number>} background
 * @returns {Float32Array<ArrayBuffer>}
 */
function segmentVertices(segments, background) {
  /** @type {number[]} */
  const data = [];
  for (const { from, to, color } of segments) {
    data.push(...from, to[0] - from[0], to[1] - from[1], to[2] - from[2], ...lightColor(color, background));
  }
  return new Float32Array(data);
}

/** @type {(a: Float32Array, b: Float32Array) => boolean} */
const sameNumbers = (a, b) => a.length === b.length && a.every((v, i) => v === b[i]);

/** Three axes from the origin, as [origin xyz, direction xyz, colour rgb] per segment. */
function axisVertices() {
  /** @type {number[]} */
  const data = [];
  LINE_COLORS.axes.forEach((color, axis) => {
    const direction = [0, 0, 0];
    direction[axis] = 1;
    data.push(0, 0, 0, ...direction, ...color);
  });
  return new Float32Array(data);
}
