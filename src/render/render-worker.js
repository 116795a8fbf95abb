// The render worker: the renderer's engine (src/render/engine.js) on a WebGL2 context of its own, an
// OffscreenCanvas, so that making the context, compiling the shaders, drawing and the inspector's
// float64 lookups run beside the page's main thread. Each frame goes back to the page as an
// ImageBitmap, which the page's canvas shows (src/render/worker-graphics.js has the page's end and
// the messages). The context is made at once, before the page has built its first scene.
//
// For tests, the worker's context is `self.renderContext` (tests/browser/harness.js' inRenderer).
import { Engine } from './engine.js';
import { LINE_SHADERS, PHONG_SHADERS } from './shaders.js';
import { openFileMesh } from '../scene/meshes.js';

/**
 * @typedef {import('./worker-graphics.js').ToWorker} ToWorker
 * @typedef {import('./worker-graphics.js').FromWorker} FromWorker
 */

const scope = /** @type {{postMessage(message: FromWorker, transfer?: Transferable[]): void,
  onmessage: ((event: MessageEvent<ToWorker>) => void)|null, renderContext?: WebGL2RenderingContext}} */ (
  /** @type {unknown} */ (self));
/** @param {FromWorker} message @param {Transferable[]} [transfer] */
const post = (message, transfer) => scope.postMessage(message, transfer ?? []);

// The page's canvas options (a screenshot is deterministic; the buffer is kept for readPixels).
const OPTIONS = { antialias: false, preserveDrawingBuffer: true, alpha: false, premultipliedAlpha: false };
const canvas = typeof OffscreenCanvas === 'function' ? new OffscreenCanvas(1, 1) : null;
const gl = /** @type {WebGL2RenderingContext|null} */ (canvas?.getContext('webgl2', OPTIONS) ?? null);
/** @type {Engine|null} */
let engine = null;
/** The opened OBJ file's id the page last sent (its mesh is sent once). */
let fileId = 0;

if (!canvas || !gl) {
  post({ type: 'noWebGL2' });
} else {
  scope.renderContext = gl;
  engine = new Engine(gl, { phong: PHONG_SHADERS, lines: LINE_SHADERS });
  const highp = gl.getShaderPrecisionFormat(gl.FRAGMENT_SHADER, gl.HIGH_FLOAT);
  post({ type: 'ready', subpixelBits: engine.subpixelBits, highp: highp ? highp.precision : 0 });
  // Context loss: keep the page's state, and rebuild every GL resource on restore.
  canvas.addEventListener('webglcontextlost', (event) => {
    event.preventDefault(); // without this the browser never restores the context
    post({ type: 'lost' });
  });
  canvas.addEventListener('webglcontextrestored', () => {
    engine?.restore();
    post({ type: 'restored' });
  });
}

/** The drawing buffer at the page canvas' size. @param {[number, number]} size */
const resize = ([width, height]) => {
  const offscreen = /** @type {OffscreenCanvas} */ (canvas);
  if (offscreen.width !== width) offscreen.width = width;
  if (offscreen.height !== height) offscreen.height = height;
};

scope.onmessage = (/** @type {MessageEvent<ToWorker>} */ { data }) => {
  if (!engine) return;
  if (data.type === 'prepare') {
    resize(data.size);
    try {
      engine.prepare(data.scene);
    } catch { /* the frame reports it */ }
    return;
  }
  const { id } = data;
  try {
    if (data.file && data.file.id !== fileId) {
      fileId = data.file.id;
      openFileMesh(data.file.mesh, data.file.extent);
    }
    if (engine.isLost()) {
      post({ type: 'frame', id, result: { stats: engine.stats, lookup: null }, bitmap: null });
      return;
    }
    resize(data.size);
    const result = engine.frame(data.scene, { probe: data.probe, pixelRatio: data.pixelRatio });
    const bitmap = /** @type {OffscreenCanvas} */ (canvas).transferToImageBitmap();
    post({ type: 'frame', id, result, bitmap }, [bitmap]);
  } catch (error) {
    /** @typedef {{summary?: string, details?: string, failed?: {kind: 'compile'|'link', name: string}|null}} Shader */
    const { name, message, summary, details, failed } = /** @type {Error & Shader} */ (error);
    post({ type: 'failed', id, error: { name, message, summary, details, failed } });
  }
};
