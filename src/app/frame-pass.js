// The frame and the panel pass. Pixels first: a change only asks for a frame. The frame draws, and
// only then, in a task after it (so the picture is on screen first), the panels catch up with the
// latest scene, once however many changes came. A frame may be drawn elsewhere (the render worker):
// it counts as drawn when its picture is on the canvas, and the panels follow it then, with what it
// found at the inspected pixel. A failure while drawing or filling a panel replaces the picture with
// what went wrong, and nothing more is drawn.
import { SceneBuilder, themed } from '../scene/scene.js';
import { emptyPicture } from '../scene/explain.js';
import { splitLabels } from '../scene/split.js';
import { FrameScheduler } from '../render/schedule.js';
import { ShaderError } from '../gl/program.js';
import { NoGraphics } from '../render/worker-graphics.js';
import { t } from '../i18n/i18n.js';

/**
 * @typedef {import('../scene/state.js').State} State
 * @typedef {import('../scene/scene.js').Scene} Scene
 * @typedef {import('./history.js').Snapshot} Snapshot
 * @typedef {import('../reference/inspection.js').Lookup} Lookup
 * @typedef {import('../render/engine.js').Drawn} Drawn
 * @typedef {import('../render/engine.js').Graphics} Graphics
 *
 * The page around the app: every panel is only told what to show.
 * @typedef {object} View
 * @property {{sync(state: State, preset: string|null, history: {undo: number, redo: number}): void}} controls the
 *   state, the preset shown unchanged, and how many undo and redo steps there are
 * @property {{update(state: State): void}} equation
 * @property {{update(scene: Scene): void}} matrices
 * @property {{update(scene: Scene): void}} stack
 * @property {{update(scene: Scene): void}} inspector
 * @property {{update(state: State, preset: string|null, base: string): void}} tour the tour's step, title
 *   and caption: the step of `base`, changed unless `preset` names it
 * @property {(visible: boolean) => void} legend shows the normal-error legend
 * @property {(labels: [string, string]|null) => void} splitLabels labels the split view's halves, or hides the labels
 * @property {() => void} openStack opens the matrix-stack listing
 * @property {(messages: string[]) => void} messages the notices and the latest change's problems
 * @property {(on: boolean) => void} playing shows whether the object is turning (the Play button)
 * @property {(title: string, details?: string) => void} fatal replaces the picture with an error
 *
 * @typedef {object} FramePassOptions
 * @property {View} view
 * @property {((stats?: Graphics['stats']) => Graphics)|null} createGraphics null: no WebGL2
 * @property {() => [number, number]} viewport the drawing buffer's size now
 * @property {() => Snapshot} shown the scene to draw and show now
 * @property {() => {undo: number, redo: number}} history how many undo and redo steps there are
 * @property {() => boolean} beforeDraw runs first in each frame (play turns the object); true asks for the next frame
 * @property {(callback: () => void) => unknown} requestFrame
 * @property {(callback: () => void) => unknown} afterFrame runs callback in a task after the frame
 * @property {string[]} messages the first frame's problems
 * @property {string[]} notices standing warnings about this browser (the list is the pass's to change)
 * @property {(scene: Scene) => ([number, number]|null)} [probe] the pixel the frame inspects (and draws the
 *   arrows of), or null
 * @property {(scene: Scene, lookup: Lookup|null) => void} [drawn] the frame of the scene is on the canvas,
 *   and this is what it found at the probe
 * @property {() => 'dark'|'light'} theme the page's theme, for a state whose background follows it
 * @property {(state: State) => State} [look] what the picture draws of the state: a step's view of it (a
 *   stage of a derivation), never an edit; the state itself by default
 */

/** @param {FramePassOptions} options */
export function createFramePass(options) {
  const { view, createGraphics, viewport, shown, notices, theme } = options;
  const look = options.look ?? ((state) => state);
  const builder = new SceneBuilder();
  let graphics = createGraphics ? createGraphics() : null;
  /** @type {Scene|null} the scene of the latest frame */
  let scene = null;
  /** @type {Scene|null} the scene of the latest frame on the canvas (a frame in flight is not yet) */
  let onScreen = null;
  /** @type {Scene|null} the scene the scene panels (matrices, stack, inspector) show */
  let panelScene = null;
  /** @type {string|null} state.scene when the panels were last refreshed */
  let shownScene = null;
  let broken = false; // a fatal error is on screen: draw nothing more
  /** The latest change's messages, and whether the state panels have yet to show that change. */
  let pending = { messages: options.messages, due: true };
  /** @type {Promise<void>} the panel pass the latest frame scheduled */
  let panelsAfterFrame = Promise.resolve();

  /** Runs one step of a frame; a failure replaces the picture with what went wrong. @param {() => void} step @returns {void} */
  const guarded = (step) => {
    try {
      step();
    } catch (error) {
      broken = true;
      const { message } = /** @type {Error} */ (error);
      if (error instanceof ShaderError) view.fatal(error.failed ? t(`app-fatal-shader-${error.failed.kind}`, { name: error.failed.name }) : error.summary, error.details);
      else view.fatal(t('app-fatal-drawing', { message }));
      throw error;
    }
  };

  /** The notices, the latest change's problems, and why the drawn picture shows nothing, if it does not. */
  const showMessages = () => {
    view.messages([...notices, ...pending.messages, ...(scene ? emptyPicture(scene) : [])]);
  };

  /** The panels that follow the state (not the drawn scene), and the messages. @param {string[]} messages */
  const refresh = (messages) => {
    pending = { messages, due: false };
    const { state, preset, base } = shown();
    view.controls.sync(state, preset, options.history());
    view.equation.update(state);
    // The arm scene is about the stack: open its listing when the scene appears.
    if (state.scene === 'arm' && shownScene !== 'arm') view.openStack();
    shownScene = state.scene;
    view.legend(state.view.output === 'normal-error');
    view.splitLabels(splitLabels(state));
    view.tour.update(state, preset, base);
    showMessages();
  };

  /** After the frame: the panels catch up with the latest state and the latest drawn scene. */
  const updatePanels = () => {
    if (pending.due) refresh(pending.messages);
    if (broken || onScreen === panelScene) return;
    const drawn = /** @type {Scene} */ (onScreen);
    panelScene = drawn;
    showMessages();
    guarded(() => {
      view.matrices.update(drawn);
      view.stack.update(drawn);
      view.inspector.update(drawn);
    });
  };
  const panels = new FrameScheduler(updatePanels, options.afterFrame);

  /** A failure the frame's draw reported, shown as guarded() does. @param {unknown} error @returns {never} */
  const failed = (error) => {
    if (error instanceof NoGraphics) {
      broken = true;
      view.fatal(...error.words);
      refresh(pending.messages);
    } else {
      guarded(() => { throw error; });
    }
    throw error;
  };

  // A frame: play's turn first, then the picture; the panel pass follows it once it is on the canvas.
  const frames = new FrameScheduler(() => {
    if (options.beforeDraw()) frames.request(); // playing draws at the display's rate
    const gpu = graphics;
    if (broken || !gpu || gpu.isLost()) { panelsAfterFrame = panels.request(); return undefined; }
    /** @type {Scene} */
    let drawing = /** @type {any} */ (null);
    let result = /** @type {Drawn|void|Promise<Drawn>} */ (/** @type {unknown} */ (undefined));
    guarded(() => {
      drawing = builder.build(themed(look(shown().state), theme()), viewport());
      scene = drawing;
      result = gpu.draw(drawing, options.probe?.(drawing) ?? null);
    });
    const onCanvas = (/** @type {Drawn|void} */ drawn) => {
      onScreen = drawing;
      guarded(() => options.drawn?.(drawing, drawn?.lookup ?? null));
      panelsAfterFrame = panels.request();
    };
    if (result instanceof Promise) return result.then(onCanvas, failed);
    onCanvas(/** @type {Drawn|void} */ (result));
    return undefined;
  }, options.requestFrame);

  /** Schedules the frame for a change and resolves once it is drawn and the panels show it. */
  const redraw = () => frames.request().then(() => panelsAfterFrame);

  return {
    redraw,
    /**
     * The scene changed: its panels follow after the next frame.
     * @param {string[]} [messages] the change's problems (the latest change's stay if omitted)
     */
    due(messages = pending.messages) { pending = { messages, due: true }; },
    /** Messages about no change of the scene, shown now and until the next change. @param {string[]} messages */
    notify(messages) {
      pending = { messages, due: pending.due };
      showMessages();
    },
    /** The state panels and the messages, now. @param {string[]} messages */
    refresh,
    /**
     * The first frame: asked for now, with its shaders compiling on the GPU meanwhile. Without WebGL2
     * there is no frame: the fatal box says so and the panels show the state now, under it.
     * @param {[string, string]} noGraphics the fatal box's title and details
     * @returns {Promise<void>} resolves once the first frame is drawn; rejects when it cannot be
     */
    start(noGraphics) {
      if (!graphics) {
        broken = true;
        view.fatal(...noGraphics);
        refresh(pending.messages);
        return Promise.reject(new Error('no WebGL2'));
      }
      if (graphics.prepare) {
        // A builder of its own: the counted work (builder.stats) stays the frames' own.
        // A failure shows when the frame draws: that is where the fatal box is shown.
        try {
          graphics.prepare(new SceneBuilder().build(themed(look(shown().state), theme()), viewport()));
        } catch { /* the frame reports it */ }
      }
      return frames.request();
    },
    /** @returns {Promise<void>} resolves once every change so far is drawn and shown in the panels */
    settled: () => {
      const next = frames.pending?.promise ?? frames.inFlight;
      return next ? next.then(() => panelsAfterFrame) : panelsAfterFrame;
    },
    /** @returns {Promise<void>} the panel pass the latest frame scheduled */
    get panelsAfterFrame() { return panelsAfterFrame; },
    /** @returns {boolean} whether a fatal error is on screen (nothing more is drawn) */
    get broken() { return broken; },
    /** @returns {Scene|null} */
    get scene() { return scene; },
    /** @returns {Graphics|null} */
    get graphics() { return graphics; },
    stats: () => ({ ...graphics?.stats, ...builder.stats }),
    /** Every GL resource is gone with the old context: build them again, keeping the counters. */
    rebuildGraphics() {
      if (graphics?.restore) graphics.restore();
      else if (createGraphics) graphics = createGraphics(graphics?.stats);
    },
  };
}
