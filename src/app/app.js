// The page's behaviour without the page: every state transition (a control, window.demo.set, the URL,
// a preset), each through validate(); what a frame draws and which panels it refreshes; the standing
// notices; and recovery from a lost WebGL context. DOM-free: main.js hands it the panels (anything with
// the methods below) and a factory for the GPU side, so node tests drive it with fakes.
//
// Pixels first: an input only records the new state and asks for a frame. The frame draws, and only
// then, in a task after it (so the picture is on screen first), the panels catch up with the latest
// state and scene, once however many inputs came. The URL is written off that path too: at most
// every URL_INTERVAL ms, and at once when a link is asked for or the page is hidden.
import { LIGHT_SCHEMA, defaults, diffState, patchAt, validate } from '../scene/state.js';
import { PRESETS, presetState, stepStates } from '../scene/presets.js';
import { decodeHash, encodeHash } from '../scene/url.js';
import { SceneBuilder, themed } from '../scene/scene.js';
import { emptyPicture } from '../scene/explain.js';
import { splitLabels } from '../scene/split.js';
import { FrameScheduler, nextTask } from '../render/schedule.js';
import { ShaderError } from '../gl/program.js';

/**
 * @typedef {import('../scene/state.js').State} State
 * @typedef {import('../scene/scene.js').Scene} Scene
 *
 * What draws a scene: a FrameRenderer on the page, a fake in tests.
 * @typedef {object} Graphics
 * @property {(scene: Scene, overlay?: import('../render/frame-renderer.js').InspectorOverlay|null) => void} draw
 * @property {() => boolean} isLost whether its WebGL context is lost (drawing would do nothing)
 * @property {(scene: Scene) => void} [prepare] starts compiling what drawing the scene needs, without waiting
 * @property {{frames: number, compiles: number, meshBuilds: number}} stats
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
 * @typedef {object} AppOptions
 * @property {View} view
 * @property {((stats?: Graphics['stats']) => Graphics)|null} createGraphics null: no WebGL2
 * @property {() => [number, number]} viewport the drawing buffer's size now
 * @property {(hash: string) => void} writeHash replaces the URL's hash (with the '#')
 * @property {string} hash the URL's hash at start
 * @property {string[]} [startMessages] problems found before the app started (the ?size query)
 * @property {string[]} [notices] standing warnings about this browser
 * @property {(callback: () => void) => void} [requestFrame] requestAnimationFrame by default
 * @property {(callback: () => void) => void} [afterFrame] runs callback in a task after the frame (a
 *   MessageChannel message by default: no timer clamping, and after the browser has shown the frame)
 * @property {(callback: () => void, ms: number) => unknown} [setTimer] setTimeout by default
 * @property {(scene: Scene) => (import('../render/frame-renderer.js').InspectorOverlay|null)} [overlay] what the
 *   frame draws over the scene for the pixel inspector (its arrows), or null
 * @property {() => number} [now] the time in ms (performance.now by default): how far play turns the object
 * @property {() => 'dark'|'light'} [theme] the page's theme, for a state whose background follows it ('dark' by default)
 * @property {() => boolean} [autoplay] whether a step that plays by default may start on its own (false when
 *   the reader asked for reduced motion); true by default
 */

/** The shortest time between two URL writes, in ms: a few a second while sliders move. */
export const URL_INTERVAL = 300;

/** The most undo steps kept; the oldest go first. */
export const HISTORY_LIMIT = 100;

/** Play turns the object about its y axis (the rotate y slider) at this many degrees a second: a turn in 12 s. */
export const PLAY_SPEED = 30;
/** The most one frame of play turns, in s of PLAY_SPEED: after a stall or a hidden tab the object does not jump. */
export const PLAY_MAX_STEP = 0.1;

/**
 * The state with the rotate y angle moved by `degrees`, kept in [-180, 180).
 * @param {State} state
 * @param {number} degrees
 * @returns {State} a new state (states are never mutated)
 */
export function turned(state, degrees) {
  const [x, y, z] = state.transform.rotate;
  const turnedY = ((((y + degrees + 180) % 360) + 360) % 360) - 180;
  return { ...state, transform: { ...state.transform, rotate: [x, turnedY, z] } };
}

export const CONTEXT_LOST = 'The WebGL context was lost; the picture comes back when the browser restores it.';
/** @type {[string, string]} */
export const NO_WEBGL2 = [
  'This page needs WebGL2, and this browser did not provide it.',
  'Use a current Chrome, Edge, Firefox or Safari, and check that hardware acceleration (or WebGL) is not turned off in its settings.',
];

/** @type {Map<string, State[]>} each step's own states (stepStates), built once */
const ownStates = new Map();

/**
 * The step a state shows as it is (its preset's state, or one its caption's actions lead to), or null.
 * An edit that comes back to one (a view reset after an orbit) shows the step unchanged again.
 * @param {State} state
 * @param {string} name the preset the state was made from
 * @returns {string|null}
 */
function named(state, name) {
  if (!ownStates.has(name)) ownStates.set(name, stepStates(name));
  return ownStates.get(name).some((own) => Object.keys(diffState(own, state)).length === 0) ? name : null;
}

/** The source a message names, so the same problem reads the same from every door. */
const from = (source, messages) => messages.map((m) => `${source}: ${m}`);

/** @param {AppOptions} options */
export function createApp(options) {
  const { view, createGraphics, viewport, writeHash, hash, startMessages = [], notices = [] } = options;
  const requestFrame = options.requestFrame ?? ((callback) => requestAnimationFrame(callback));
  const now = options.now ?? (() => performance.now());
  const autoplay = options.autoplay ?? (() => true);
  const theme = options.theme ?? (() => 'dark');
  const setTimer = options.setTimer ?? ((callback, ms) => setTimeout(callback, ms));
  const start = decodeHash(hash);
  // preset: the preset shown unchanged (its caption shows), or null; base: the preset the state was
  // made from, which the link names.
  let { state, preset, base } = start;
  preset ??= named(state, base); // a link to one of the step's own states shows the step
  /** @type {Scene|null} */
  let scene = null;
  let shownScene = null; // state.scene when the panels were last refreshed
  let broken = false; // a fatal error is on screen: draw nothing more
  /** The latest change's messages, and whether the state panels have yet to show that change. */
  let pending = { messages: [...startMessages, ...start.messages], due: true };
  /** @type {Scene|null} the scene the scene panels (matrices, stack, inspector) show */
  let panelScene = null;
  let urlDue = false;
  let urlTimer = null;
  const builder = new SceneBuilder();
  let graphics = createGraphics ? createGraphics() : null;
  const frames = new FrameScheduler(drawFrame, requestFrame);
  const panels = new FrameScheduler(updatePanels, options.afterFrame ?? nextTask());

  /** Runs one step of a frame; a failure replaces the picture with what went wrong. */
  function guarded(step) {
    try {
      step();
    } catch (error) {
      broken = true;
      if (error instanceof ShaderError) view.fatal(error.summary, error.details);
      else view.fatal(`Drawing failed: ${error.message}`);
      throw error;
    }
  }

  /** @type {Promise<void>} the panel pass the latest frame scheduled */
  let panelsAfterFrame = Promise.resolve();

  function drawFrame() {
    if (play) {
      advancePlay();
      frames.request(); // the next frame: playing draws at the display's rate
    }
    panelsAfterFrame = panels.request();
    if (broken || !graphics || graphics.isLost()) return;
    guarded(() => {
      scene = builder.build(themed(state, theme()), viewport());
      graphics.draw(scene, options.overlay?.(scene) ?? null);
    });
  }

  /** After the frame: the panels catch up with the latest state and the latest drawn scene. */
  function updatePanels() {
    if (pending.due) refresh(pending.messages);
    if (broken || scene === panelScene) return;
    panelScene = scene;
    showMessages();
    guarded(() => {
      view.matrices.update(scene);
      view.stack.update(scene);
      view.inspector.update(scene);
    });
  }

  /** Schedules the frame for a change and resolves once it is drawn and the panels show it. */
  function redraw() {
    return frames.request().then(() => panelsAfterFrame);
  }

  /** The URL follows the state: written within URL_INTERVAL (or at once when a link is asked for). */
  function urlLater() {
    urlDue = true;
    urlTimer ??= setTimer(writeUrl, URL_INTERVAL);
  }

  function writeUrl() {
    urlTimer = null;
    if (!urlDue) return;
    urlDue = false;
    // While the object turns the link is the turn's start: the turn is written when it is committed.
    const shown = play ? play.start : { state, base };
    writeHash(`#${encodeHash(shown.state, shown.base)}`);
  }

  /** The panels that follow the state (not the drawn scene), and the messages. */
  function refresh(messages) {
    pending = { messages, due: false };
    view.controls.sync(state, preset, { undo: past.length, redo: future.length });
    view.equation.update(state);
    // The arm scene is about the stack: open its listing when the scene appears.
    if (state.scene === 'arm' && shownScene !== 'arm') view.openStack();
    shownScene = state.scene;
    view.legend(state.view.output === 'normal-error');
    view.splitLabels(splitLabels(state));
    view.tour.update(state, preset, base);
    showMessages();
  }

  /** The notices, the latest change's problems, and why the drawn picture shows nothing, if it does not. */
  function showMessages() {
    view.messages([...notices, ...pending.messages, ...(scene ? emptyPicture(scene) : [])]);
  }

  // Play: the object turns (its rotate y angle) in every animation frame while playing, by the time
  // since the last one. The turn is not an edit: no undo step, no URL write and no "changed" step per
  // frame; the step stays named while it turns. The turn so far becomes one undo step, and the scene a
  // changed one with its link written, when play stops or another change comes.
  /** @type {{start: Snapshot, last: number|null}|null} the scene when the turn began, and the last frame's time */
  let play = null;

  function advancePlay() {
    const t = now();
    const seconds = play.last === null ? 0 : Math.min(PLAY_MAX_STEP, Math.max(0, (t - play.last) / 1000));
    play.last = t;
    if (seconds === 0) return;
    state = turned(state, PLAY_SPEED * seconds);
    pending = { messages: pending.messages, due: true };
  }

  /** The turn so far becomes one undo step and the scene a changed one; playing goes on from here. */
  function commitTurn() {
    if (!play || state === play.start.state) return;
    pushPast(play.start);
    future.length = 0;
    openGroup = null;
    preset = null;
    pending = { messages: pending.messages, due: true };
    urlLater();
    play.start = { state, preset, base };
  }

  function startPlay() {
    if (play || broken) return;
    // A link still due (the step just loaded) is written now, before the first turn: none while it turns.
    writeUrl();
    play = { start: { state, preset, base }, last: null };
    view.playing(true);
    redraw();
  }

  function stopPlay() {
    if (!play) return;
    commitTurn();
    play = null;
    view.playing(false);
    redraw();
  }

  /** After a step is loaded: it plays if its preset says so and the reader has not asked for reduced motion. */
  function playIfStep(name) {
    if (name && PRESETS[name]?.play && autoplay()) startPlay();
  }

  /**
   * Makes `next` (valid) the state and schedules one frame; the panels and the URL follow after it.
   * @param {State} next
   * @param {string|null} presetName the preset shown unchanged, or null for a changed scene
   * @param {string[]} messages
   */
  function apply(next, presetName, messages, group = null) {
    presetName ??= named(next, base);
    remember(next, presetName ?? null, presetName ?? base, group);
    state = next;
    preset = presetName;
    if (presetName) base = presetName;
    if (play) play.start = { state, preset, base };
    pending = { messages, due: true };
    urlLater();
    return redraw();
  }

  /**
   * Merges an untrusted patch over the state: the one door for every edit.
   * @param {unknown} patch
   * @param {string|null} source names the door in the messages ('control'), or null for none
   * @param {string|null} [group] edits of one group join one undo step
   * @param {import('../scene/state.js').Wording & {messages?: string[]}} [words] the control's words for
   *   the places it sets, and what it found before the state did (a typed intensity out of range)
   */
  function change(patch, source, group = null, words = {}) {
    const result = validate(patch, state, words);
    // A control's own words need no door's name; a message that names a state path keeps it.
    const worded = source && words.name ? result.messages.map((m) => (m.startsWith('state') ? `${source}: ${m}` : m)) : null;
    const messages = [...(words.messages ?? []), ...(worded ?? (source ? from(source, result.messages) : result.messages))];
    return apply(result.state, null, messages, group).then(() => ({ messages: result.messages }));
  }

  // Undo and redo: snapshots of {state, preset, base} before each change (states are never mutated,
  // so a snapshot is a reference). A control's edits of one path coalesce into one step until the
  // control says the gesture ended (endEdit: a slider's change event); any other change ends it too.
  /** @typedef {{state: State, preset: string|null, base: string}} Snapshot */
  /** @type {Snapshot[]} */
  const past = [];
  /** @type {Snapshot[]} */
  const future = [];
  /** @type {string|null} the path whose edits still join the latest undo step */
  let openGroup = null;

  /** One undo step more; past HISTORY_LIMIT the oldest goes. */
  function pushPast(snapshot) {
    past.push(snapshot);
    if (past.length > HISTORY_LIMIT) past.shift();
  }

  /** Records the scene before a change to `next`, unless nothing changes or the change joins the open group. */
  function remember(next, nextPreset, nextBase, group) {
    commitTurn(); // a change while the object turns: the turn so far is the step before it
    const same = nextPreset === preset && nextBase === base && Object.keys(diffState(state, next)).length === 0;
    if (same) return;
    if (group === null || group !== openGroup) pushPast({ state, preset, base });
    openGroup = group;
    future.length = 0;
  }

  /** Moves one step from `from` to `to` (undo or redo); false when there is none. */
  function travel(from, to) {
    stopPlay();
    const snapshot = from.pop();
    if (!snapshot) return false;
    to.push({ state, preset, base });
    openGroup = null;
    ({ state, preset, base } = snapshot);
    pending = { messages: [], due: true };
    urlLater();
    redraw();
    return true;
  }

  /** The current step's preset value at `path`, for a reset. */
  function resetValue(path) {
    const step = presetState(base);
    const lights = state.lights.map((_, i) => step.lights[i] ?? defaults(LIGHT_SCHEMA));
    return path.reduce((o, k) => o[k], { ...step, lights });
  }

  if (!graphics) {
    broken = true;
    view.fatal(...NO_WEBGL2);
  }
  // Pixels first from the start: the first frame draws before any panel is shown (or built: main.js
  // builds the controls and most panels on their first call), and the panel pass after it shows them.
  // Without WebGL2 there is no frame: the panels show the state now, under the fatal box.
  if (broken) refresh(pending.messages);
  // The first frame's shaders compile on the GPU from now, while the page goes on to its first paint.
  // (A failure shows when the frame draws: that is where the fatal box is shown.)
  if (!broken && graphics.prepare) {
    // A builder of its own: the counted work (builder.stats) stays the frames' own.
    try { graphics.prepare(new SceneBuilder().build(themed(state, theme()), viewport())); } catch { /* the frame reports it */ }
  }
  const firstFrame = broken ? Promise.reject(new Error('no WebGL2')) : frames.request();
  const ready = firstFrame.then(() => panelsAfterFrame);
  firstFrame.catch(() => {});
  ready.catch(() => {}); // the fatal box already says what went wrong
  // A step that plays starts after its first frame, which is its preset exactly.
  ready.then(() => playIfStep(preset), () => {});

  return {
    ready,
    /** Resolves once the first frame is drawn, before the panels show it. */
    firstFrame,
    /** @returns {State} */
    get state() { return state; },
    /** @returns {Scene|null} the scene of the latest frame */
    get scene() { return scene; },
    /** @returns {Graphics|null} */
    get graphics() { return graphics; },
    /** @returns {string} the preset the state was made from (the tour's step) */
    get base() { return base; },
    /**
     * Sets one value from a control, as the URL would: validated, clamped, named in a message. Edits of
     * one path join one undo step until endEdit().
     */
    edit: (path, value, words = {}) => change(patchAt(state, path, value), 'control', JSON.stringify(path), words),
    /** A control's gesture ended (a slider let go, a key pressed): its next edit starts a new undo step. */
    endEdit: () => { openGroup = null; },
    /** Undoes the latest change (any door: a control, set(), a preset, a link); false if there is none. */
    undo: () => travel(past, future),
    /** Redoes the latest undone change; false if there is none. */
    redo: () => travel(future, past),
    /** @returns {{undo: number, redo: number}} how many steps each way */
    get history() { return { undo: past.length, redo: future.length }; },
    /**
     * Sets the value at `path` back to the current step's preset (the preset the state was made from;
     * a light the preset does not have gets the schema's defaults).
     */
    reset: (path) => change(patchAt(state, path, resetValue(path)), 'control'),
    /** Merges a patch from a control (several values at once). */
    /**
     * Merges a patch from a control (several values at once). Patches with the same `group` join one undo
     * step until endEdit(): a drag on the canvas is one step, not one per pointer move.
     */
    update: (patch, group = null) => change(patch, 'control', group),
    /** window.demo.set: messages name the field only. */
    set: (patch) => change(patch, null),
    loadPreset(name) {
      stopPlay();
      const drawn = apply(presetState(name), name, []);
      playIfStep(name);
      return drawn;
    },
    /** Reset all: the current step's preset, whole (and its play, if it plays). */
    resetAll() {
      stopPlay();
      const drawn = apply(presetState(base), base, []);
      playIfStep(base);
      return drawn;
    },
    /** Starts or stops turning the object; toggles without an argument. */
    play(on = !play) {
      if (on) startPlay();
      else stopPlay();
    },
    /** @returns {boolean} whether the object is turning */
    get playing() { return play !== null; },
    /** Messages from a door that changes no state (a file that could not be opened), until the next change. */
    notify(messages) {
      pending = { messages, due: pending.due };
      showMessages();
    },
    /** The URL's hash changed (a pasted link, back and forward). */
    openHash(nextHash) {
      stopPlay();
      const decoded = decodeHash(nextHash);
      remember(decoded.state, decoded.preset, decoded.base, null);
      ({ state, preset, base } = decoded);
      preset ??= named(state, base);
      pending = { messages: decoded.messages, due: true };
      // A write of the previous state may be due, or may just have replaced the new link: the URL
      // follows the state just loaded.
      urlLater();
      const drawn = redraw();
      playIfStep(preset);
      return drawn;
    },
    /** Resolves once every change so far is drawn and shown in the panels. */
    settled: () => (frames.pending ? frames.pending.promise.then(() => panelsAfterFrame) : panelsAfterFrame),
    /** Writes the URL now if a change is not in it yet (a link is asked for, the page is hidden). */
    flushUrl: writeUrl,
    /** The canvas changed size: draw again at the new size. */
    resized: () => redraw(),
    /** Shows messages about an input that changed nothing (a dropped picture without a link). */
    report: (messages) => refresh(messages),
    /** Draws again with the same state (the inspected pixel moved, so its arrows do). */
    redraw: () => redraw(),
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
      return redraw();
    },
  };
}
