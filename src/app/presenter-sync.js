// The protocol that keeps the audience window and the presenter window in step, over a BroadcastChannel
// (injected: node tests pass fakes). DOM-free. What travels is what a window shows: the scene's link (the
// app's hash, without '#'), the step, whether the object turns, the clock's start, and which lecture is
// active (its source and a fingerprint of its JSON; the lecture itself only when the other window plays
// another). Each window applies what the other sends through its own doors, and a report of what it
// applied is not sent back. Every message is checked on arrival; one that is not ours is ignored.
//
// Only the two roles talk to each other: two ordinary tabs of the page never follow each other. A window
// that opens says hello and adopts the answer of the window already open; a window that goes says bye;
// one that vanished without a bye (a crash) is noticed when its heartbeats stop, counted in the ticks of
// an injected timer.
import { MAX_HASH_LENGTH } from '../scene/url.js';

/** The channel's name: every window of the page on this origin listens on it. */
export const CHANNEL_NAME = 'phong-presenter';

/** How often a window with a peer says it is alive, in ms. */
export const HEARTBEAT_MS = 1000;

/**
 * How often a hidden window promises to say so (a browser runs a hidden page's timers once a minute
 * at worst), in ms: its peer waits that long before it counts the window gone.
 */
export const HIDDEN_HEARTBEAT_MS = 65000;

/** The heartbeats a peer may miss beyond its promise before it counts as gone. */
export const MISSED_BEATS = 2;

/** @typedef {'audience'|'presenter'} Role */
/** The lecture sources a message may name (the lecture owner's). */
export const SOURCES = Object.freeze(['builtin', 'draft', 'file', 'link', 'url']);
const TYPES = new Set(['hello', 'state', 'press', 'alive', 'bye', 'want-lecture', 'lecture']);
const MAX_ID = 64;
const MAX_STEP = 100000;

/**
 * What a window shows, as far as the other window follows it.
 * @typedef {{hash: string, step: number, playing: boolean}} Shown
 * @typedef {{source: string, fingerprint: string}} LectureMark
 * @typedef {{type: string, id: string, role: Role, to?: string, seq?: number, hash?: string, step?: number,
 *   playing?: boolean, lecture?: LectureMark|null, started?: number|null, delta?: number, at?: number,
 *   every?: number, source?: string, data?: object}} Message a checked message
 *
 * @typedef {object} SyncDoors the window's side
 * @property {() => Shown} shown what the window shows now
 * @property {(shown: Shown) => boolean} apply show what the other window shows; true if that changed the
 *   scene (its report follows, and is not sent back)
 * @property {(delta: number) => void} press a clicker press that the step's activity took (a stage, a reveal)
 * @property {(connected: boolean) => void} [presence] a window of the other role came or went
 * @property {(started: number) => void} [clock] the lecture's clock started at this time (ms since 1970)
 * @property {() => number|null} [started] the clock's start, if this window keeps one
 * @property {{active(): ({source: string, lecture: object}|null), adopt(lecture: object, source: string): boolean}} [lecture]
 *   the active lecture, and playing the other window's (false if it could not be read)
 *
 * @typedef {{postMessage(data: unknown): void, onmessage: ((event: {data: unknown}) => void)|null, close(): void}} Channel
 * @typedef {(callback: () => void, ms: number) => (() => void)} Every starts a repeating timer; returns its stop
 */

/** @param {unknown} x */
const isObject = (x) => typeof x === 'object' && x !== null && !Array.isArray(x);
/** @param {unknown} x @param {number} max */
const isText = (x, max) => typeof x === 'string' && x.length > 0 && x.length <= max;
/** @param {unknown} x @param {number} max */
const isCount = (x, max) => Number.isSafeInteger(x) && /** @type {number} */ (x) >= 0 && /** @type {number} */ (x) <= max;

/**
 * @param {unknown} x
 * @returns {LectureMark|undefined} undefined when it is not a mark
 */
function readMark(x) {
  if (!isObject(x)) return undefined;
  const { source, fingerprint } = /** @type {Record<string, unknown>} */ (x);
  if (typeof source !== 'string' || !SOURCES.includes(source) || !isText(fingerprint, 32)) return undefined;
  return { source, fingerprint: /** @type {string} */ (fingerprint) };
}

/** @param {unknown} x @returns {number|null} a time in ms since 1970, or null */
const readTime = (x) => (typeof x === 'number' && Number.isFinite(x) && x > 0 ? x : null);

/**
 * A message off the channel, checked: its type, sender and fields, or null for anything else (not an
 * object, an unknown type, a field of the wrong kind or size). Never throws.
 * @param {unknown} data
 * @returns {Message|null}
 */
export function readMessage(data) {
  try {
    if (!isObject(data)) return null;
    const m = /** @type {Record<string, unknown>} */ (data);
    if (typeof m.type !== 'string' || !TYPES.has(m.type) || !isText(m.id, MAX_ID)) return null;
    if (m.role !== 'audience' && m.role !== 'presenter') return null;
    if (m.to !== undefined && !isText(m.to, MAX_ID)) return null;
    const to = /** @type {string|undefined} */ (m.to);
    const base = { type: m.type, id: /** @type {string} */ (m.id), role: /** @type {Role} */ (m.role), ...(to ? { to } : {}) };
    switch (m.type) {
      case 'state': {
        if (typeof m.hash !== 'string' || m.hash.length > MAX_HASH_LENGTH || !isCount(m.step, MAX_STEP)) return null;
        if (typeof m.playing !== 'boolean' || !isCount(m.seq, Number.MAX_SAFE_INTEGER)) return null;
        const lecture = m.lecture === undefined || m.lecture === null ? null : readMark(m.lecture);
        if (lecture === undefined) return null;
        const [step, seq] = /** @type {number[]} */ ([m.step, m.seq]);
        return { ...base, seq, hash: m.hash, step, playing: m.playing, lecture, started: readTime(m.started) };
      }
      case 'press':
        if ((m.delta !== 1 && m.delta !== -1) || !isCount(m.at, MAX_STEP)) return null;
        return { ...base, delta: m.delta, at: /** @type {number} */ (m.at) };
      case 'alive': {
        const promised = isCount(m.every, HIDDEN_HEARTBEAT_MS) ? /** @type {number} */ (m.every) : 0;
        return { ...base, every: Math.max(HEARTBEAT_MS, promised), started: readTime(m.started) };
      }
      case 'want-lecture':
        return base.to ? base : null;
      case 'lecture':
        if (!base.to || typeof m.source !== 'string' || !SOURCES.includes(m.source) || !isObject(m.data)) return null;
        return { ...base, source: m.source, data: /** @type {object} */ (m.data) };
      default:
        return base;
    }
  } catch {
    return null; // a getter that throws, a revoked proxy: not ours
  }
}

/**
 * A short fingerprint of a text (FNV-1a, 32 bits, in hex): enough to tell two lectures apart, not a
 * secret.
 * @param {string} text
 */
export function fingerprint(text) {
  let h = 0x811c9dc5;
  for (let i = 0; i < text.length; i++) {
    h ^= text.charCodeAt(i);
    h = Math.imul(h, 0x01000193) >>> 0;
  }
  return h.toString(16).padStart(8, '0');
}

/** @type {WeakMap<object, string>} each lecture's fingerprint, once: a report must stay cheap */
const prints = new WeakMap();
/** @param {{source: string, lecture: object}|null|undefined} active @returns {LectureMark|null} */
function markOf(active) {
  if (!active || !isObject(active.lecture)) return null;
  let print = prints.get(active.lecture);
  if (!print) {
    print = fingerprint(JSON.stringify(active.lecture));
    prints.set(active.lecture, print);
  }
  return { source: active.source, fingerprint: print };
}


/**
 * One window's end of the protocol.
 * @param {{role: Role, id: string, channel: Channel, doors: SyncDoors, every: Every}} options
 *   id: this window's, unique among the open windows (a random one)
 */
export function createPresenterSync({ role, id, channel, doors, every }) {
  const other = role === 'presenter' ? 'audience' : 'presenter';
  /** @type {Map<string, {missed: number, limit: number}>} the windows of the other role, by id */
  const peers = new Map();
  /** @type {Record<'sent'|'received', Record<string, number>>} */
  const counts = { sent: {}, received: {} };
  // The logical clock of the scene's changes: the latest change wins in both windows, even two made at
  // once (the sender's id breaks a tie), so the windows cannot end up swapped.
  let seq = 0;
  let lastFrom = '';
  /** @type {string|null} the key of what the other window knows this one shows; null: the next report is a start or an apply */
  let known = null;
  let adopted = false; // this window took the open window's state when it opened
  /** @type {Message|null} a state waiting for its lecture */
  let waiting = null;
  /** @type {(() => void)|null} */
  let stopBeat = null;
  let beatEvery = HEARTBEAT_MS;
  let closed = false;

  /** @param {Record<string, unknown>} message */
  const post = (message) => {
    if (closed) return;
    counts.sent[/** @type {string} */ (message.type)] = (counts.sent[/** @type {string} */ (message.type)] ?? 0) + 1;
    try { channel.postMessage({ ...message, id, role }); } catch { /* a closed channel: the other window is told by its heartbeat */ }
  };

  /** @param {string} [to] the window that said hello */
  const stateMessage = (to) => {
    const shown = doors.shown();
    return { type: 'state', ...(to ? { to } : {}), seq, ...shown, lecture: markOf(doors.lecture?.active()), started: doors.started?.() ?? null };
  };

  /** What the other window follows of this one, as one text: the lecture, the step, Play and the scene. */
  const currentKey = () => {
    const s = doors.shown();
    return `${markOf(doors.lecture?.active())?.fingerprint ?? ''} ${s.step} ${s.playing ? 1 : 0} ${s.hash}`;
  };
  const connected = () => peers.size > 0;
  const presence = (/** @type {boolean} */ was) => { if (connected() !== was) doors.presence?.(connected()); };

  const stopBeating = () => { stopBeat?.(); stopBeat = null; };
  /** A heartbeat: this window is alive, and a peer silent for too long is gone. */
  const tick = () => {
    post({ type: 'alive', every: beatEvery, started: doors.started?.() ?? null });
    const was = connected();
    for (const [peer, p] of peers) if (++p.missed > p.limit) peers.delete(peer);
    presence(was);
    if (!connected()) stopBeating();
  };
  /** The heartbeat runs while a peer is there. */
  const beat = () => {
    if (connected() && !stopBeat && !closed) stopBeat = every(tick, HEARTBEAT_MS);
    else if (!connected()) stopBeating();
  };

  /** @param {Message} m @param {number} [promised] */
  const heard = (m, promised = HEARTBEAT_MS) => {
    const was = connected();
    // Alone, a window does not follow what it shows (a report costs nothing): from now on it does.
    if (!was && known !== null) known = currentKey();
    peers.set(m.id, { missed: 0, limit: Math.ceil(promised / HEARTBEAT_MS) + MISSED_BEATS });
    presence(was);
    beat();
  };

  /** Shows a state the other window sent. @param {Message} m */
  const apply = (m) => {
    seq = Math.max(seq, /** @type {number} */ (m.seq));
    lastFrom = m.id;
    // The clock is the presenter's: an audience window keeps it for a presenter that reopens.
    if (m.started && (role === 'audience' || m.to)) doors.clock?.(m.started);
    const shown = /** @type {Shown} */ ({ hash: m.hash, step: m.step, playing: m.playing });
    if (doors.apply(shown)) known = null; // the report of the applied scene is this window's to absorb
    else known = currentKey();
    // A presenter with two audience windows passes an audience's change on to the other.
    if (peers.size > 1 && role === 'presenter') {
      const state = { ...m };
      delete state.to;
      post(state);
    }
  };

  /** Whether a state is newer than the latest this window knows. @param {Message} m */
  const newer = (m) => /** @type {number} */ (m.seq) > seq || (m.seq === seq && m.id > lastFrom);

  /** @param {Message} m */
  const onState = (m) => {
    const own = markOf(doors.lecture?.active());
    if (own && m.lecture && own.fingerprint !== m.lecture.fingerprint) {
      waiting = m;
      post({ type: 'want-lecture', to: m.id });
      return;
    }
    apply(m);
  };

  channel.onmessage = (event) => {
    const m = readMessage(event?.data);
    if (!m || closed || m.id === id || m.role !== other || (m.to && m.to !== id)) return;
    counts.received[m.type] = (counts.received[m.type] ?? 0) + 1;
    switch (m.type) {
      case 'hello':
        heard(m);
        post(stateMessage(m.id));
        break;
      case 'bye': {
        const was = connected();
        peers.delete(m.id);
        presence(was);
        beat();
        break;
      }
      case 'alive':
        heard(m, m.every);
        if (m.started && role === 'audience') doors.clock?.(m.started);
        break;
      case 'state':
        heard(m);
        // The answer to this window's hello is taken whatever its clock says: the open window leads.
        if (m.to && !adopted) { adopted = true; onState(m); } else if (!m.to && newer(m)) onState(m);
        break;
      case 'press':
        heard(m);
        if (doors.shown().step === m.at) doors.press(/** @type {number} */ (m.delta));
        break;
      case 'want-lecture': {
        heard(m);
        const active = doors.lecture?.active();
        if (active) post({ type: 'lecture', to: m.id, source: active.source, data: active.lecture });
        break;
      }
      case 'lecture': {
        heard(m);
        const pending = waiting;
        waiting = null;
        if (!pending || !doors.lecture?.adopt(/** @type {object} */ (m.data), /** @type {string} */ (m.source))) break;
        if (pending) apply(pending);
        break;
      }
      default:
        break;
    }
  };

  post({ type: 'hello' });

  return {
    /**
     * What the window shows may have changed (called once its panels show a change): sent if the other
     * window does not show it already. The first report after the start or after an apply is the
     * window's own starting point or the other window's state, and is not sent; a window alone only
     * takes its first.
     */
    report() {
      if (!connected() && known !== null) return;
      const key = currentKey();
      if (known === null || key === known) { known = key; return; }
      known = key;
      seq += 1;
      lastFrom = id;
      post(stateMessage());
    },
    /**
     * A clicker press that the step's activity took (the scene did not change): the other window's
     * activity takes it too, if it is at the same step.
     * @param {number} delta +1 or -1
     * @param {number} at the step it was pressed at
     */
    pressed(delta, at) {
      if (connected()) post({ type: 'press', delta, at });
    },
    /** The clock was restarted here: the other window keeps the new start. */
    clockStarted() {
      if (connected()) post({ type: 'alive', every: beatEvery, started: doors.started?.() ?? null });
    },
    /**
     * The window was hidden or shown: a hidden window's timers may run once a minute, so its peer is
     * told to wait that long.
     * @param {boolean} visible
     */
    visible(visible) {
      beatEvery = visible ? HEARTBEAT_MS : HIDDEN_HEARTBEAT_MS;
      if (connected()) post({ type: 'alive', every: beatEvery, started: doors.started?.() ?? null });
    },
    /** Whether a window of the other role is open. */
    get connected() { return connected(); },
    /** The messages sent and received, by type (for tests). */
    counts: () => structuredClone(counts),
    /** The window goes (pagehide): says bye and stops. */
    close() {
      if (closed) return;
      post({ type: 'bye' });
      closed = true;
      stopBeating();
      peers.clear();
      try { channel.close(); } catch { /* already closed */ }
    },
  };
}

/**
 * This window's end on the page's channel, with the browser's own timer and a random id.
 * @param {Role} role
 * @param {SyncDoors} doors
 * @param {{BroadcastChannel?: typeof BroadcastChannel, crypto?: Crypto, setInterval: typeof setInterval,
 *   clearInterval: typeof clearInterval}} [view] the window (globalThis)
 * @returns {ReturnType<typeof createPresenterSync>|null} null where the browser has no BroadcastChannel
 */
export function connectPresenter(role, doors, view = globalThis) {
  if (typeof view.BroadcastChannel !== 'function') return null;
  const id = view.crypto?.randomUUID?.() ?? `${Date.now()}-${Math.random()}`;
  return createPresenterSync({
    role, id, doors, channel: /** @type {Channel} */ (/** @type {unknown} */ (new view.BroadcastChannel(CHANNEL_NAME))),
    every: (callback, ms) => { const timer = view.setInterval(callback, ms); return () => view.clearInterval(timer); },
  });
}
