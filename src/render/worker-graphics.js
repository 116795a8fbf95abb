// Where the renderer's engine lives, seen from the page: the render worker (src/render/render-worker.js)
// when it has WebGL2, else the page's own canvas. The worker is started first, so its context and
// shaders are made beside the page's start; until it answers, frames wait. A frame sent to the worker
// comes back as an ImageBitmap, which the page's canvas shows through a `bitmaprenderer` context: the
// canvas stays a normal element (its size, toDataURL and toBlob are the page's), and the page takes that
// context only once the worker said it draws, so the fallback can still make a webgl2 context on it.
// At most one frame is in flight (src/render/schedule.js); the counters are mirrored as each comes back.
import { ShaderError } from '../gl/program.js';
import { t } from '../i18n/i18n.js';

/**
 * @typedef {import('../scene/scene.js').Scene} Scene
 * @typedef {import('./engine.js').Graphics} Graphics
 * @typedef {import('./engine.js').FrameResult} FrameResult
 * @typedef {import('./engine.js').EngineStats} EngineStats
 * @typedef {{mesh: import('../scene/meshes.js').Mesh, extent: [number, number, number], id: number}} FileMesh
 *
 * The page's messages to the worker.
 * @typedef {{type: 'prepare', scene: Scene, size: [number, number]}
 *   | {type: 'frame', id: number, scene: Scene, size: [number, number], probe: [number, number]|null,
 *      pixelRatio: number, file: FileMesh|null}} ToWorker
 *
 * The worker's messages to the page.
 * @typedef {{type: 'ready', subpixelBits: number, highp: number}
 *   | {type: 'noWebGL2'}
 *   | {type: 'frame', id: number, result: FrameResult, bitmap: ImageBitmap|null}
 *   | {type: 'failed', id: number, error: {name: string, message: string, summary?: string, details?: string,
 *       failed?: {kind: 'compile'|'link', name: string}|null}}
 *   | {type: 'lost'} | {type: 'restored'}} FromWorker
 */

/** Where there turned out to be no WebGL2 (the worker and the page both lack it): the fatal box's words. */
export class NoGraphics extends Error {
  /** @param {[string, string]} words the fatal box's title and details */
  constructor(words) {
    super('no WebGL2');
    this.words = words;
  }
}

/**
 * @param {object} options
 * @param {() => Worker} options.startWorker makes the render worker (may throw: then the page draws)
 * @param {HTMLCanvasElement} options.canvas the page's canvas
 * @param {() => (Graphics|null|Promise<Graphics|null>)} options.pageGraphics the engine on the page's own
 *   webgl2 context, or null without WebGL2 (a promise: the page loads the engine only when it needs it)
 * @param {() => number} options.pixelRatio drawing-buffer pixels per CSS pixel
 * @param {() => FileMesh|null} options.fileMesh the opened OBJ file's mesh (sent to the worker once)
 * @param {[string, string]} options.noWebGL2 the fatal box's words where neither has WebGL2
 * @param {{ready?(info: {highp: number}): void, lost(): void, restored(): void}} options.events the
 *   worker's context was made (its highp precision), lost, restored
 * @returns {Graphics & {readonly renderer: 'worker'|'main'|null, home: Promise<'worker'|'main'|null>}}
 *   renderer: where the engine is (null before that is known, or without WebGL2)
 */
export function createRenderHome({ startWorker, canvas, pageGraphics, pixelRatio, fileMesh, noWebGL2, events }) {
  /** @type {'starting'|'worker'|'main'|'none'} */
  let mode = 'starting';
  let fallingBack = false;
  /** @type {Graphics|null} */
  let page = null;
  /** @type {Scene|null} the scene prepared before the home was known */
  let prepared = null;
  /** @type {ImageBitmapRenderingContext|null} */
  let bitmaps = null;
  /** @type {EngineStats} the worker's counters, as of its latest frame */
  const stats = { frames: 0, compiles: 0, meshBuilds: 0, inspectorLookups: 0, inspectorTriangles: 0 };
  let lost = false;
  /** @type {Map<number, {resolve(result: {lookup: FrameResult['lookup']}): void, reject(error: Error): void}>} */
  const calls = new Map();
  let nextId = 1;
  let sentFile = 0;
  /** @type {(where: 'worker'|'main'|null) => void} */
  let settle = () => {};
  /** @type {Promise<'worker'|'main'|null>} */
  const home = new Promise((resolve) => { settle = resolve; });
  /** @type {Worker|null} */
  let worker = null;
  let backdrop = '';
  /**
   * The canvas' own background, the scene's: what it shows until the worker's first frame comes (a canvas
   * without a frame is transparent) and while a resize has emptied it.
   * @param {Scene} scene
   */
  const paintBackdrop = (scene) => {
    const css = `rgb(${scene.background.slice(0, 3).map((c) => Math.round(Math.min(Math.max(c, 0), 1) * 255)).join(' ')})`;
    if (css !== backdrop) canvas.style.backgroundColor = backdrop = css;
  };

  /** The page draws: the worker cannot (no WebGL2 there, no worker, or it failed to start). */
  const fallBack = () => {
    if (mode !== 'starting' || fallingBack) return;
    fallingBack = true;
    worker?.terminate();
    worker = null;
    const chosen = (/** @type {Graphics|null} */ graphics) => {
      page = graphics;
      mode = page ? 'main' : 'none';
      if (page && prepared) {
        try { page.prepare?.(prepared); } catch { /* the frame reports it */ }
      }
      settle(page ? 'main' : null);
    };
    Promise.resolve().then(pageGraphics).then(chosen, () => chosen(null));
  };

  /** @param {FromWorker} data */
  const receive = (data) => {
    switch (data.type) {
      case 'ready':
        bitmaps = canvas.getContext('bitmaprenderer');
        if (!bitmaps) { fallBack(); return; }
        mode = 'worker';
        events.ready?.({ highp: data.highp });
        settle('worker');
        return;
      case 'noWebGL2':
        fallBack();
        return;
      case 'lost':
        lost = true;
        events.lost();
        return;
      case 'restored':
        lost = false;
        events.restored();
        return;
      default: {
        const call = calls.get(data.id);
        calls.delete(data.id);
        if (!call) return;
        if (data.type === 'failed') {
          const { name, message, summary, details, failed } = data.error;
          call.reject(name === 'ShaderError' ? new ShaderError(summary ?? message, details ?? '', failed) : new Error(message));
          return;
        }
        Object.assign(stats, data.result.stats);
        if (data.bitmap) /** @type {ImageBitmapRenderingContext} */ (bitmaps).transferFromImageBitmap(data.bitmap);
        call.resolve({ lookup: data.result.lookup });
      }
    }
  };

  try {
    worker = startWorker();
    worker.onmessage = (event) => receive(event.data);
    worker.onerror = (event) => {
      event.preventDefault();
      if (mode === 'starting') { fallBack(); return; }
      for (const call of calls.values()) call.reject(new Error(t('app-worker-stopped', { error: event.message || t('app-worker-error') })));
      calls.clear();
    };
  } catch {
    fallBack();
  }

  /** @param {ToWorker} message */
  const send = (message) => /** @type {Worker} */ (worker).postMessage(message);

  /** @type {Graphics & {readonly renderer: 'worker'|'main'|null, home: Promise<'worker'|'main'|null>}} */
  const graphics = {
    home,
    get renderer() { return mode === 'worker' || mode === 'main' ? mode : null; },
    draw(scene, probe) {
      if (mode === 'main') return /** @type {Graphics} */ (page).draw(scene, probe);
      if (mode === 'none') return Promise.reject(new NoGraphics(noWebGL2));
      if (mode === 'starting') return home.then(() => /** @type {Promise<import('./engine.js').Drawn>} */ (graphics.draw(scene, probe)));
      paintBackdrop(scene);
      return new Promise((resolve, reject) => {
        const id = nextId++;
        calls.set(id, { resolve, reject });
        const file = fileMesh();
        const fresh = file && file.id !== sentFile ? file : null;
        if (fresh) sentFile = fresh.id;
        send({ type: 'frame', id, scene, size: scene.viewport, probe, pixelRatio: pixelRatio(), file: fresh });
      });
    },
    isLost: () => (mode === 'main' ? /** @type {Graphics} */ (page).isLost() : lost),
    prepare(scene) {
      if (mode === 'main') { page?.prepare?.(scene); return; }
      if (mode === 'none') return;
      if (mode === 'starting') prepared = scene;
      paintBackdrop(scene);
      if (worker) send({ type: 'prepare', scene, size: scene.viewport }); // none while falling back
    },
    get stats() { return mode === 'main' ? /** @type {Graphics} */ (page).stats : stats; },
    restore() {
      if (mode === 'main') page?.restore?.();
      // The worker rebuilds its engine itself when its context is restored.
    },
  };
  return graphics;
}
