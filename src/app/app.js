// The page's behaviour without the page: every change of the scene (a control, window.demo.set, the
// URL, a preset, undo), each through validate(); the standing notices; and recovery from a lost WebGL
// context. DOM-free: main.js hands it the panels (anything with the methods in frame-pass.js' View)
// and a factory for the GPU side, so node tests drive it with fakes.
//
// It is made of small parts: the history (undo and redo), play (the turning object), the URL writer
// and the frame and panel pass. Every change goes through one verb, commit(): it records the undo
// step, makes the snapshot current, and asks for a frame and a URL write. change() is the door in
// front of it for untrusted patches (the page's window.demo.set and a host page's "set" call it).
import { LIGHT_SCHEMA, defaults, diffState, patchAt, validate } from '../scene/state.js';
import { PRESETS, presetState, stepStates } from '../scene/presets.js';
import { decodeHash } from '../scene/url.js';
import { nextTask } from '../render/schedule.js';
import { createHistory } from './history.js';
import { createPlay } from './play.js';
import { createUrlWriter } from './url-writer.js';
import { createFramePass } from './frame-pass.js';
import { t } from '../i18n/i18n.js';

/**
 * @typedef {import('../scene/state.js').State} State
 * @typedef {import('../scene/scene.js').Scene} Scene
 * @typedef {import('./history.js').Snapshot} Snapshot
 * @typedef {import('./frame-pass.js').Graphics} Graphics
 * @typedef {import('./frame-pass.js').View} View
 *
 * @typedef {object} AppOptions
 * @property {View} view
 * @property {((stats?: Graphics['stats']) => Graphics)|null} createGraphics null: no WebGL2
 * @property {() => [number, number]} viewport the drawing buffer's size now
 * @property {(hash: string) => void} writeHash replaces the URL's hash (with the '#')
 * @property {string} hash the URL's hash at start
 * @property {string[]} [startMessages] problems found before the app started (the ?size query)
 * @property {string[]} [notices] standing warnings about this browser
 * @property {(callback: () => void) => unknown} [requestFrame] requestAnimationFrame by default
 * @property {(callback: () => void) => unknown} [afterFrame] runs callback in a task after the frame (a
 *   MessageChannel message by default: no timer clamping, and after the browser has shown the frame)
 * @property {(callback: () => void, ms: number) => unknown} [setTimer] setTimeout by default
 * @property {(scene: Scene) => ([number, number]|null)} [probe] the pixel the frame inspects (and draws the
 *   pixel inspector's arrows of), or null
 * @property {(scene: Scene, lookup: import('../reference/inspection.js').Lookup|null) => void} [drawn] the
 *   frame of the scene is on the canvas, with what it found at the probe
 * @property {() => number} [now] the time in ms (performance.now by default): how far play turns the object
 * @property {() => 'dark'|'light'} [theme] the page's theme, for a state whose background follows it ('dark' by default)
 * @property {() => boolean} [autoplay] whether a step that plays by default may start on its own (false when
 *   the reader asked for reduced motion); true by default
 *
 * How a patch is changed into the state (change's options).
 * @typedef {object} ChangeOptions
 * @property {string|null} [from] the door's name that starts its messages ('control'); none by default
 *   (window.demo.set: the messages name the field only)
 * @property {(string|number)[]} [at] the state path the patch is the value of (a control's one value)
 * @property {string|null} [group] changes of one group join one undo step until endEdit() (a slider's
 *   path, 'canvas' for a drag on the picture); none by default
 * @property {import('../scene/state.js').Wording & {messages?: string[]}} [words] the control's words for
 *   the places it sets, and what it found before the state did (a typed intensity out of range)
 *
 * How commit() records a snapshot.
 * @typedef {object} CommitOptions
 * @property {string[]} [messages] the change's problems
 * @property {boolean} [record] whether the scene before it becomes an undo step (undo and redo move
 *   their own); true by default
 * @property {string|null} [group] see ChangeOptions
 */

export { URL_INTERVAL } from './url-writer.js';
export { HISTORY_LIMIT } from './history.js';
export { PLAY_MAX_STEP, PLAY_SPEED, turned } from './play.js';

/** The notice while the WebGL context is lost, in the page's language. */
export const contextLost = () => t('app-context-lost');
/** The fatal box's title and details where there is no WebGL2. @returns {[string, string]} */
export const noWebGL2 = () => [t('app-no-webgl2'), t('app-no-webgl2-help')];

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
  const own = ownStates.get(name) ?? /** @type {State[]} */ (stepStates(name));
  ownStates.set(name, own);
  return own.some((step) => Object.keys(diffState(step, state)).length === 0) ? name : null;
}

/**
 * A snapshot with its preset named when its state is one of its base's own (a link, a patch).
 * @param {Snapshot} snapshot @returns {Snapshot}
 */
const withName = (snapshot) => (snapshot.preset !== null ? snapshot : { ...snapshot, preset: named(snapshot.state, snapshot.base) });

/** @param {Snapshot} a @param {Snapshot} b @returns {boolean} whether they show the same scene */
const sameScene = (a, b) => a.preset === b.preset && a.base === b.base && Object.keys(diffState(a.state, b.state)).length === 0;

/** @param {AppOptions} options */
export function createApp(options) {
  const { view, writeHash, startMessages = [], notices = [] } = options;
  const autoplay = options.autoplay ?? (() => true);
  const start = decodeHash(options.hash);
  // preset: the preset shown unchanged (its caption shows), or null; base: the preset the state was
  // made from, which the link names. A link to one of the step's own states shows the step.
  /** @type {Snapshot} the scene shown: replaced whole by every change, never mutated */
  let current = withName({ state: start.state, preset: start.preset, base: start.base });
  const history = createHistory();
  /** @type {((state: State) => State)|null} a step's view of the state (setLook), or none */
  let look = null;
  // A step sets its look from the panel pass (its tour box is filled there), after the frame that pass
  // follows: settled and ready wait for the frame that draws it too, so "drawn" means the look's picture.
  /** @type {Promise<void>} the latest setLook's frame and the panels after it */
  let lookDrawn = Promise.resolve();
  const play = createPlay(options.now ?? (() => performance.now()));
  // While the object turns the link is the turn's start: the turn is written when it is committed.
  const url = createUrlWriter({
    writeHash,
    shown: () => play.start ?? current,
    setTimer: options.setTimer ?? ((callback, ms) => setTimeout(callback, ms)),
  });
  const pass = createFramePass({
    view,
    createGraphics: options.createGraphics,
    viewport: options.viewport,
    shown: () => current,
    history: () => history.counts,
    beforeDraw: () => {
      if (!play.on) return false;
      const state = play.advance(current.state);
      if (state !== current.state) {
        current = { ...current, state };
        pass.due();
      }
      return true;
    },
    requestFrame: options.requestFrame ?? ((callback) => requestAnimationFrame(callback)),
    afterFrame: options.afterFrame ?? nextTask(),
    messages: [...startMessages, ...start.messages],
    notices,
    probe: options.probe,
    drawn: options.drawn,
    theme: options.theme ?? (() => 'dark'),
    look: (state) => (look ? look(state) : state),
  });

  /** The turn so far becomes one undo step and the scene a changed one; playing goes on from here. */
  const commitTurn = () => {
    const from = play.start;
    if (!from || current.state === from.state) return;
    history.record(from);
    current = { ...current, preset: null };
    pass.due();
    url.later();
    play.rebase(current);
  };

  const startPlay = () => {
    if (play.on || pass.broken) return;
    // A link still due (the step just loaded) is written now, before the first turn: none while it turns.
    url.flush();
    play.begin(current);
    view.playing(true);
    pass.redraw();
  };

  const stopPlay = () => {
    if (!play.on) return;
    commitTurn();
    play.stop();
    view.playing(false);
    pass.redraw();
  };

  /** After a step is loaded: it plays if its preset says so and the reader has not asked for reduced motion. */
  const playIfStep = (/** @type {string|null} */ name) => {
    if (name && PRESETS[name]?.play && autoplay()) startPlay();
  };

  /**
   * The one verb for a change of the scene: `next` (valid) becomes the current snapshot, the scene
   * before it an undo step (unless nothing changes or it joins the open group); one frame is asked
   * for, and the panels and the URL follow after it.
   * @param {Snapshot} next its preset null: named if its state is one of its base's own
   * @param {CommitOptions} [how]
   * @returns {Promise<void>} resolves once it is drawn and the panels show it
   */
  const commit = (next, { messages = [], record = true, group = null } = {}) => {
    const snapshot = withName(next);
    if (record) {
      commitTurn(); // a change while the object turns: the turn so far is the step before it
      if (!sameScene(current, snapshot)) history.record(current, group);
    }
    current = snapshot;
    play.rebase(current);
    pass.due(messages);
    url.later();
    return pass.redraw();
  };

  /**
   * Merges an untrusted patch over the state, through validate(): the door for every edit.
   * @param {unknown} patch
   * @param {ChangeOptions} [how]
   * @returns {Promise<{messages: string[]}>} once drawn: validate()'s messages, without the door's name
   */
  const change = (patch, { from = null, at, group = null, words = {} } = {}) => {
    const result = validate(at ? patchAt(current.state, at, patch) : patch, current.state, words);
    // A control's own words need no door's name; a message that names a state path keeps it.
    const worded = from ? result.messages.map((message) => (!words.name || message.startsWith('state') ? t('app-from', { from, message }) : message)) : result.messages;
    const messages = [...(words.messages ?? []), ...worded];
    return commit({ state: result.state, preset: null, base: current.base }, { messages, group })
      .then(() => ({ messages: result.messages }));
  };

  /** A step's preset, whole (and its play, if it plays). @param {string} name */
  const loadPreset = (name) => {
    stopPlay();
    const drawn = commit({ state: /** @type {State} */ (presetState(name)), preset: name, base: name });
    playIfStep(name);
    return drawn;
  };

  /** Moves one step through the history; false when there is none. @param {'undo'|'redo'} way */
  const travel = (way) => {
    stopPlay();
    const snapshot = history[way](current);
    if (!snapshot) return false;
    commit(snapshot, { record: false });
    return true;
  };

  /** The current step's preset value at `path`, for a reset. @param {(string|number)[]} path */
  const resetValue = (path) => {
    const step = /** @type {State} */ (presetState(current.base));
    const lights = current.state.lights.map((_, i) => step.lights[i] ?? defaults(LIGHT_SCHEMA));
    return path.reduce((/** @type {any} */ o, k) => o[k], { ...step, lights });
  };

  const firstFrame = pass.start(noWebGL2());
  const ready = firstFrame.then(() => pass.panelsAfterFrame).then(() => lookDrawn);
  firstFrame.catch(() => {});
  ready.catch(() => {}); // the fatal box already says what went wrong
  // A step that plays starts after its first frame, which is its preset exactly.
  ready.then(() => playIfStep(current.preset), () => {});

  return {
    ready,
    /** Resolves once the first frame is drawn, before the panels show it. */
    firstFrame,
    /** @returns {State} */
    get state() { return current.state; },
    /** @returns {Scene|null} the scene of the latest frame */
    get scene() { return pass.scene; },
    /** @returns {Graphics|null} */
    get graphics() { return pass.graphics; },
    /** @returns {string} the preset the state was made from (the tour's step) */
    get base() { return current.base; },
    change,
    /** A control's gesture ended (a slider let go, a key pressed): its next change starts a new undo step. */
    endEdit: () => history.endGroup(),
    /** Undoes the latest change (any door: a control, set(), a preset, a link); false if there is none. */
    undo: () => travel('undo'),
    /** Redoes the latest undone change; false if there is none. */
    redo: () => travel('redo'),
    /** @returns {{undo: number, redo: number}} how many steps each way */
    get history() { return history.counts; },
    /**
     * Sets the value at `path` back to the current step's preset (the preset the state was made from;
     * a light the preset does not have gets the schema's defaults).
     * @param {(string|number)[]} path
     */
    reset: (path) => change(resetValue(path), { from: 'control', at: path }),
    loadPreset,
    /** Reset all: the current step's preset, whole (and its play, if it plays). */
    resetAll: () => loadPreset(current.base),
    /** Starts or stops turning the object; toggles without an argument. */
    play(on = !play.on) {
      if (on) startPlay();
      else stopPlay();
    },
    /** @returns {boolean} whether the object is turning */
    get playing() { return play.on; },
    /** Messages from a door that changes no state (a file that could not be opened), until the next change. */
    notify: (/** @type {string[]} */ messages) => pass.notify(messages),
    /** The URL's hash changed (a pasted link, back and forward). @param {string} hash */
    openHash(hash) {
      stopPlay();
      const { state, preset, base, messages } = decodeHash(hash);
      // A write of the previous state may be due, or may just have replaced the new link: the URL
      // follows the state just loaded (commit asks for a write).
      const drawn = commit({ state, preset, base }, { messages });
      playIfStep(current.preset);
      return drawn;
    },
    /** Resolves once every change so far is drawn and shown in the panels. */
    settled: () => pass.settled().then(() => lookDrawn),
    /** Writes the URL now if a change is not in it yet (a link is asked for, the page is hidden). */
    flushUrl: () => url.flush(),
    /** Shows messages about an input that changed nothing (a dropped picture without a link). */
    report: (/** @type {string[]} */ messages) => pass.refresh(messages),
    /** Draws again with the same state (the canvas changed size, the inspected pixel moved). */
    redraw: () => pass.redraw(),
    /**
     * What the picture draws of the state from now on: a step's own view of it (a stage of the derivation,
     * the picture before a prediction is revealed). Not an edit: no undo step, no link, the step unchanged.
     * @param {((state: State) => State)|null} next a pure function of the state, or null for the state itself
     * @returns {Promise<void>} resolves once it is drawn
     */
    setLook(next) {
      look = next;
      lookDrawn = pass.redraw();
      return lookDrawn;
    },
    stats: () => pass.stats(),
    contextLost() {
      const lost = contextLost();
      if (!notices.includes(lost)) notices.push(lost);
      pass.refresh([]);
    },
    /** Every GL resource is gone with the old context: build them again, keep the state and the counters. */
    contextRestored() {
      const lost = contextLost();
      if (notices.includes(lost)) notices.splice(notices.indexOf(lost), 1);
      pass.rebuildGraphics();
      pass.refresh([]);
      return pass.redraw();
    },
  };
}
