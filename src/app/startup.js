// The page's start, staged so that the first paint and the first frame come before most of the
// page's DOM. The first frame waits one frame more (the title, the tour's box and the picture's square
// paint first, while the GPU compiles that frame's shaders). After it the controls (a section at a time)
// and the panels are built one per frame, each laid out in its own frame, before the first panel pass: a
// phone's main thread is never held for all of it at once, so a touch during loading waits for one
// piece, not the whole page. The page counts as filled once that is done, the next frame has laid the
// panels out (which asks for their fonts: KaTeX's arrive after the equation is built) and the fonts
// are in: then the panels appear at once, in their final fonts, and nothing a reader sees moves.

/**
 * A panel made on its first call, or when build() is called (the start builds each in a frame of its own).
 * @template {object} T
 * @param {() => T} make
 * @param {keyof T & string} method the one method the app calls
 * @returns {T & {build: () => T}}
 */
export function lazy(make, method) {
  /** @type {T|null} */
  let panel = null;
  const build = () => (panel ??= make());
  /** @param {unknown[]} args */
  const call = (...args) => {
    const made = build();
    return /** @type {(...args: unknown[]) => unknown} */ (made[method]).apply(made, args);
  };
  return /** @type {T & {build: () => T}} */ (/** @type {unknown} */ ({ [method]: call, build }));
}

/**
 * @typedef {object} StartupOptions
 * @property {(callback: () => void) => unknown} requestAnimationFrame
 * @property {(callback: () => void) => void} nextTask posts callback to a task of its own
 * @property {(() => (void|(() => void)[]))[]} builds the pieces built one per frame before the first panel
 *   pass; a build may return pieces of its own (a panel's sections), built next, each in a frame of its own
 */

/** @param {StartupOptions} options */
export function createStartup({ requestAnimationFrame, nextTask, builds }) {
  const steps = [...builds];
  let firstRequest = true;

  /** @returns {Promise<void>} resolves in a task after the next frame is rendered (its style and layout done) */
  const afterNextFrame = () => new Promise((resolve) => {
    requestAnimationFrame(() => nextTask(() => resolve(undefined)));
  });

  return {
    afterNextFrame,
    /**
     * The app's frames: the first waits one frame more, every later one is the next animation frame.
     * @param {() => void} callback
     */
    requestFrame(callback) {
      if (firstRequest) requestAnimationFrame(() => requestAnimationFrame(callback));
      else requestAnimationFrame(callback);
      firstRequest = false;
    },
    /**
     * The app's panel passes: the first after the builds, each in a frame of its own; every later one
     * in the task after its frame.
     * @param {() => void} callback
     */
    afterFrame(callback) {
      const now = steps.splice(0);
      if (!now.length) {
        nextTask(callback);
        return;
      }
      // A build that throws is built again by the panel pass, whose failure the page reports.
      /** @type {(done: Promise<void>, step: () => (void|(() => void)[])) => Promise<void>} */
      const build = (done, step) => done.then(() => {
        const pieces = step();
        return afterNextFrame().then(() => (Array.isArray(pieces) ? pieces : []).reduce(build, Promise.resolve()));
      });
      now.reduce(build, afterNextFrame()).catch(() => {}).then(callback);
    },
    /**
     * Resolves once the page is filled: `ready` settled (drawn, or the page knows it cannot draw), a
     * frame later, and the fonts in. Waiting for the frame rather than forcing a layout keeps that
     * layout out of the panels' task.
     * @param {Promise<unknown>} ready the app's first frame and panel pass
     * @param {() => Promise<unknown>|undefined} fonts the document's fonts (undefined: none to wait for)
     * @returns {Promise<void>}
     */
    filled: (ready, fonts) => ready.catch(() => {}).then(afterNextFrame).then(() => fonts()).catch(() => {})
      .then(() => undefined),
  };
}
