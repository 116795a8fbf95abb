// One frame on one WebGL2 context: the shaded objects (Renderer), then the teaching overlays the
// scene's view asks for (LineRenderer), both through one GLState. Also what the page reads back from
// the drawing buffer. A restored context gets a new FrameRenderer (its GL objects are gone).
import { GLState } from '../gl/gl-state.js';
import { Renderer } from './renderer.js';
import { LineRenderer } from './lines.js';
import { lightHandles } from '../scene/light-handles.js';
import { InspectorArrows } from './inspector-arrows.js';

/**
 * @typedef {object} FrameShaders
 * @property {{vertex: string, fragment: string, chunks: Record<string, string>}} phong
 * @property {{vertex: string, fragment: string}} lines
 *
 * @typedef {import('./renderer.js').RendererStats} RendererStats
 *
 * The pixel inspector's part of a frame: its pixel, read before anything covers it, and its arrows.
 * @typedef {object} InspectorOverlay
 * @property {[number, number]} probe [x, y], y from the top
 * @property {import('./inspector-arrows.js').Arrow[]} arrows
 */

export class FrameRenderer {
  /**
   * @param {WebGL2RenderingContext} gl
   * @param {FrameShaders} shaders
   * @param {RendererStats} [stats] counters to continue (after a context restore)
   * @param {{pixelRatio?: () => number}} [options] pixelRatio: drawing-buffer pixels per CSS pixel
   */
  constructor(gl, shaders, stats, { pixelRatio = () => 1 } = {}) {
    this.gl = gl;
    this.state = new GLState(gl);
    this.renderer = new Renderer(gl, shaders.phong, { state: this.state, stats });
    this.lines = new LineRenderer(gl, shaders.lines, { state: this.state });
    /** The canvas' drawing-buffer pixels per CSS pixel now: the overlays' widths are CSS pixels. */
    this.pixelRatio = pixelRatio;
    /** The GPU snaps vertex positions to 2^-subpixelBits of a pixel; the reference renderer does too. */
    this.subpixelBits = gl.getParameter(gl.SUBPIXEL_BITS);
    this.pixel = new Uint8Array(4);
    /** @type {InspectorArrows|null} made when a pixel is first inspected */
    this.arrows = null;
    /** @type {{x: number, y: number, rgba: number[]}|null} the inspected pixel of the last frame, before its arrows */
    this.probe = null;
  }

  /** Whether the context is lost: drawing then does nothing, and a restore needs a new FrameRenderer. */
  isLost() {
    return this.gl.isContextLost();
  }

  /**
   * Before the first frame: starts compiling the Phong variants a scene's views need (renderer.js
   * prepare), without waiting, and clears the canvas to the scene's background, so the paint before the
   * first frame shows that colour (a new WebGL canvas is black) where the picture will be.
   * @param {import('../scene/scene.js').Scene} scene
   */
  prepare(scene) {
    for (const view of scene.halves ? scene.halves.map((half) => half.scene) : [scene]) this.renderer.prepare(view);
    const { gl } = this;
    gl.clearColor(scene.background[0], scene.background[1], scene.background[2], scene.background[3]);
    gl.clear(gl.COLOR_BUFFER_BIT);
  }

  /** @returns {RendererStats} */
  get stats() {
    return this.renderer.stats;
  }

  /**
   * Draws the scene, or each half of a split one in its own viewport, and then the line overlays.
   * @param {import('../scene/scene.js').Scene} scene
   * @param {InspectorOverlay|null} [inspector] a selected pixel's arrows, drawn last
   */
  draw(scene, inspector = null) {
    this.lines.setPixelRatio(this.pixelRatio());
    if (scene.halves) for (const half of scene.halves) this.drawView(half.scene, true);
    else this.drawView(scene);
    this.probe = null;
    if (inspector) {
      const [x, y] = inspector.probe;
      this.probe = { x, y, rgba: this.readPixel(x, y) };
      this.arrows ??= new InspectorArrows(this.lines);
      this.arrows.draw(this.lines, scene, inspector.arrows);
    }
    this.lines.endFrame();
    this.renderer.stats.frames++;
  }

  /**
   * Draws one view and its overlays: the normals by N and by M, the axes (the world's and the eye's
   * once, with the first object's) and the lights' handles.
   * @param {import('../scene/scene.js').Scene} scene
   * @param {boolean} [half] a half of the split view, drawn inside its own scissor box
   */
  drawView(scene, half = false) {
    this.renderer.draw(scene, half);
    if (scene.view.normals) this.lines.drawNormals(scene, scene.objects);
    if (scene.view.axes) {
      scene.objects.forEach((object, i) => this.lines.drawAxes(scene, {
        object: object.modelView, world: i === 0 ? scene.viewMatrix : null, eye: i === 0,
      }));
    }
    if (scene.view.lights) this.lines.drawLights(scene, lightHandles(scene));
  }

  /**
   * The RGBA the last frame left at one pixel (the context keeps its drawing buffer); at the inspected
   * pixel, what it held before the inspector's arrows were drawn over it.
   * @param {number} x column, from the left
   * @param {number} y row, from the top
   * @returns {number[]}
   */
  readPixel(x, y) {
    const { gl, probe } = this;
    if (probe && probe.x === x && probe.y === y) return probe.rgba.slice();
    gl.readPixels(x, gl.canvas.height - 1 - y, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, this.pixel);
    return Array.from(this.pixel);
  }
}
