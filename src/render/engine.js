// The renderer's engine: everything a frame does for one WebGL2 context, without the DOM, so it runs
// in the render worker (src/render/render-worker.js) or, as the fallback, on the page. One call a
// frame draws the scene with the inspector's arrows in it (the overlay is part of the picture, never a
// frame late), reads the GPU's pixel at the probe before the arrows cover it, and returns the float64
// inspection of that pixel as plain data, with the counters, for the page to show.
import { FrameRenderer } from './frame-renderer.js';
import { PixelInspector } from '../reference/inspection.js';

/**
 * @typedef {import('../scene/scene.js').Scene} Scene
 * @typedef {import('../reference/inspection.js').Lookup} Lookup
 * @typedef {import('./frame-renderer.js').FrameShaders} FrameShaders
 *
 * The engine's counters: the FrameRenderer's (frames, compiles, meshBuilds) and the inspector's lookups
 * and the triangles they examined.
 * @typedef {import('./renderer.js').RendererStats & {inspectorLookups: number, inspectorTriangles: number}} EngineStats
 *
 * What one frame gives back, structured-clonable.
 * @typedef {object} FrameResult
 * @property {EngineStats} stats the counters after the frame
 * @property {Lookup|null} lookup the probe's inspection (with `gpu`, the colour the GPU wrote), or null
 *
 * What a frame is asked to do besides drawing the scene.
 * @typedef {object} FrameRequest
 * @property {[number, number]|null} probe the inspected pixel [x, y] (y from the top, inside the
 *   viewport), or null
 * @property {number} pixelRatio drawing-buffer pixels per CSS pixel (the overlays' widths are CSS pixels)
 *
 * What the page draws with (src/app/frame-pass.js): the engine on the page, the render worker's end on the
 * page (src/render/worker-graphics.js), a fake in tests. What a frame gives back: what it found at the
 * probe (with the GPU's colour there), or null.
 * @typedef {{lookup: Lookup|null}} Drawn
 *
 * @typedef {object} Graphics
 * @property {(scene: Scene, probe: [number, number]|null) => (Drawn|void|Promise<Drawn>)} draw draws the
 *   scene with the probe's arrows; a promise resolves once the picture is on the canvas, and rejects with
 *   NoGraphics where there turned out to be no WebGL2
 * @property {() => boolean} isLost whether its WebGL context is lost (drawing would do nothing)
 * @property {(scene: Scene) => void} [prepare] starts compiling what drawing the scene needs, without waiting
 * @property {{frames: number, compiles: number, meshBuilds: number}} stats
 * @property {() => void} [restore] rebuilds its GL resources after a context restore, keeping the counters
 */

export class Engine {
  /**
   * @param {WebGL2RenderingContext} gl
   * @param {FrameShaders} shaders
   */
  constructor(gl, shaders) {
    this.gl = gl;
    this.shaders = shaders;
    this.ratio = 1;
    this.renderer = new FrameRenderer(gl, shaders, undefined, { pixelRatio: () => this.ratio });
    this.inspector = new PixelInspector();
  }

  /** The GPU snaps vertex positions to 2^-subpixelBits of a pixel; the inspector's lookups do too. */
  get subpixelBits() {
    return this.renderer.subpixelBits;
  }

  /** Whether the context is lost: drawing then does nothing until restore(). */
  isLost() {
    return this.gl.isContextLost();
  }

  /** A restored context: every GL object is gone, so the renderer is made again, keeping its counters. */
  restore() {
    this.renderer = new FrameRenderer(this.gl, this.shaders, this.renderer.stats, { pixelRatio: () => this.ratio });
  }

  /** @returns {EngineStats} */
  get stats() {
    const { lookups, visited } = this.inspector.stats;
    return { ...this.renderer.stats, inspectorLookups: lookups, inspectorTriangles: visited };
  }

  /**
   * Starts compiling what the first frame needs and clears to its background (FrameRenderer.prepare).
   * @param {Scene} scene
   */
  prepare(scene) {
    this.renderer.prepare(scene);
  }

  /**
   * Draws a frame and inspects its probe.
   * @param {Scene} scene
   * @param {FrameRequest} request
   * @returns {FrameResult}
   */
  frame(scene, { probe, pixelRatio }) {
    this.ratio = pixelRatio;
    const lookup = probe ? this.inspector.lookup(scene, probe, this.subpixelBits) : null;
    this.renderer.draw(scene, lookup?.arrows ? { probe: [lookup.x, lookup.y], arrows: lookup.arrows } : null);
    if (lookup) lookup.gpu = this.renderer.readPixel(lookup.x, lookup.y);
    return { stats: this.stats, lookup };
  }
}
