// Starts the render worker (src/render/render-worker.js) as soon as the page's script runs: main.js
// imports this module first, so the worker makes its WebGL2 context and compiles beside the page's
// own start. A browser without OffscreenCanvas or ImageBitmapRenderingContext on the page gets no
// worker (it could not show the worker's frames): the page draws itself.
import RenderWorker from './render-worker.js?worker';

/** The worker's name, its own (`self.name`): which page or frame a worker draws for, for tests. */
export const workerName = `render-${Math.random().toString(36).slice(2, 10)}`;

/** @returns {Worker|Error} the worker, or why there is none */
const start = () => {
  if (typeof OffscreenCanvas !== 'function' || typeof ImageBitmapRenderingContext !== 'function') {
    return new Error('no OffscreenCanvas on this page');
  }
  try {
    return new RenderWorker({ name: workerName });
  } catch (error) {
    return /** @type {Error} */ (error);
  }
};

/** The render worker, started, or why there is none. */
export const started = start();
