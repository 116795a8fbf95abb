// The page's behaviour without the page: every state transition (a control, window.demo.set, the URL,
// a preset), each through validate(); what a frame draws and which panels it refreshes; the standing
// notices; and recovery from a lost WebGL context. DOM-free: main.js hands it the panels (anything with
// the methods below) and a factory for the GPU side, so node tests drive it with fakes.
import { patchAt, validate } from '../scene/state.js';
import { PRESETS, presetState } from '../scene/presets.js';
import { decodeHash, encodeHash } from '../scene/url.js';
import { SceneBuilder } from '../scene/scene.js';
import { FrameScheduler } from '../render/schedule.js';
import { ShaderError } from '../gl/program.js';

/**
 * @typedef {import('../scene/state.js').State} State
 * @typedef {import('../scene/scene.js').Scene} Scene
 *
 * What draws a scene: a FrameRenderer on the page, a fake in tests.
 * @typedef {object} Graphics
 * @property {(scene: Scene) => void} draw
 * @property {() => boolean} isLost whether its WebGL context is lost (drawing would do nothing)
 * @property {{frames: number, compiles: number, meshBuilds: number}} stats
 *
 * The page around the app: every panel is only told what to show.
 * @typedef {object} View
 * @property {{sync(state: State, preset: string|null): void}} controls
 * @property {{update(state: State): void}} equation
 * @property {{update(scene: Scene): void}} matrices
 * @property {{update(scene: Scene): void}} stack
 * @property {{update(scene: Scene): void}} inspector
 * @property {(text: string) => void} caption
 * @property {(visible: boolean) => void} legend shows the normal-error legend
 * @property {() => void} openStack opens the matrix-stack listing
 * @property {(messages: string[]) => void} messages the notices and the latest change's problems
 * @property {(title: string, details?: string) => void} fatal replaces the picture with an error
 *
 * @typedef {object} AppOptions
 * @property {View} view
 * @property {((stats?: Graphics['stats']) => Graphics)|null} createGraphics null: no WebGL2
 * @property {() => [number, number]} viewport the drawing buffer's size now
 * @property {(hash: string) => void} writeHash replaces the URL's hash (with the '#')
 * @property {string} hash the URL's hash at start
 * @property {string[]} [startMessages] problems found before the app started (the ?size query)
 * @property {string[]} [notices] standing warnings about this browser
 * @property {(callback: () => void) => void} [requestFrame] requestAnimationFrame by default
 */

export const CUSTOM_CAPTION = 'A custom scene: copy the link to share it exactly.';
export const CONTEXT_LOST = 'The WebGL context was lost; the picture comes back when the browser restores it.';
/** @type {[string, string]} */
export const NO_WEBGL2 = [
  'This page needs WebGL2, and this browser did not provide it.',
  'Use a current Chrome, Edge, Firefox or Safari, and check that hardware acceleration (or WebGL) is not turned off in its settings.',
];

/** The source a message names, so the same problem reads the same from every door. */
const from = (source, messages) => messages.map((m) => `${source}: ${m}`);

/** @param {AppOptions} options */
export function createApp({ view, createGraphics, viewport, writeHash, hash, startMessages = [], notices = [], requestFrame }) {
  const start = decodeHash(hash);
  let { state, preset } = start;
  /** @type {Scene|null} */
  let scene = null;
  let shownScene = null; // state.scene when the panels were last refreshed
  let broken = false; // a fatal error is on screen: draw nothing more
  const builder = new SceneBuilder();
  let graphics = createGraphics ? createGraphics() : null;
  const scheduler = new FrameScheduler(drawFrame, requestFrame ?? ((callback) => requestAnimationFrame(callback)));

  function drawFrame() {
    if (broken || !graphics || graphics.isLost()) return;
    try {
      scene = builder.build(state, viewport());
      graphics.draw(scene);
      view.matrices.update(scene);
      view.stack.update(scene);
      view.inspector.update(scene);
    } catch (error) {
      broken = true;
      if (error instanceof ShaderError) view.fatal(error.summary, error.details);
      else view.fatal(`Drawing failed: ${error.message}`);
      throw error;
    }
  }

  /** The panels that follow the state (not the drawn scene), and the messages. */
  function refresh(messages) {
    view.controls.sync(state, preset);
    view.equation.update(state);
    // The arm scene is about the stack: open its listing when the scene appears.
    if (state.scene === 'arm' && shownScene !== 'arm') view.openStack();
    shownScene = state.scene;
    view.legend(state.view.output === 'normal-error');
    view.caption(preset ? PRESETS[preset].caption : CUSTOM_CAPTION);
    view.messages([...notices, ...messages]);
  }

  /**
   * Makes `next` (valid) the state, updates the page and the URL, and schedules one frame.
   * @param {State} next
   * @param {string|null} presetName
   * @param {string[]} messages
   */
  function apply(next, presetName, messages) {
    state = next;
    preset = presetName;
    writeHash(`#${presetName ? `preset=${presetName}` : encodeHash(state)}`);
    refresh(messages);
    return scheduler.request();
  }

  /**
   * Merges an untrusted patch over the state: the one door for every edit.
   * @param {unknown} patch
   * @param {string|null} source names the door in the messages ('control'), or null for none
   */
  function change(patch, source) {
    const result = validate(patch, state);
    const messages = source ? from(source, result.messages) : result.messages;
    return apply(result.state, null, messages).then(() => ({ messages: result.messages }));
  }

  if (!graphics) {
    broken = true;
    view.fatal(...NO_WEBGL2);
  }
  refresh([...startMessages, ...start.messages]);
  const ready = broken ? Promise.reject(new Error('no WebGL2')) : scheduler.request();
  ready.catch(() => {}); // the fatal box already says what went wrong

  return {
    ready,
    /** @returns {State} */
    get state() { return state; },
    /** @returns {Scene|null} the scene of the latest frame */
    get scene() { return scene; },
    /** @returns {Graphics|null} */
    get graphics() { return graphics; },
    /** Sets one value from a control, as the URL would: validated, clamped, named in a message. */
    edit: (path, value) => change(patchAt(state, path, value), 'control'),
    /** Merges a patch from a control (several values at once). */
    update: (patch) => change(patch, 'control'),
    /** window.demo.set: messages name the field only. */
    set: (patch) => change(patch, null),
    loadPreset: (name) => apply(presetState(name), name, []),
    /** The URL's hash changed (a pasted link, back and forward). */
    openHash(nextHash) {
      const decoded = decodeHash(nextHash);
      state = decoded.state;
      preset = decoded.preset;
      refresh(decoded.messages);
      return scheduler.request();
    },
    /** The canvas changed size: draw again at the new size. */
    resized: () => scheduler.request(),
    stats: () => ({ ...graphics?.stats, ...builder.stats }),
    contextLost() {
      if (!notices.includes(CONTEXT_LOST)) notices.push(CONTEXT_LOST);
      refresh([]);
    },
    /** Every GL resource is gone with the old context: build them again, keep the state and the counters. */
    contextRestored() {
      if (notices.includes(CONTEXT_LOST)) notices.splice(notices.indexOf(CONTEXT_LOST), 1);
      graphics = createGraphics(graphics.stats);
      refresh([]);
      return scheduler.request();
    },
  };
}
