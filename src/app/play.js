// Play: the object turns (its rotate y angle) in every animation frame while playing, by the time
// since the last one. The turn is not a change: no undo step, no URL write and no "changed" step per
// frame. Play keeps the scene the turn began from, which the app makes one undo step (and the link)
// when play stops or another change comes.

/** Play turns the object about its y axis (the rotate y slider) at this many degrees a second: a turn in 12 s. */
export const PLAY_SPEED = 30;
/** The most one frame of play turns, in s of PLAY_SPEED: after a stall or a hidden tab the object does not jump. */
export const PLAY_MAX_STEP = 0.1;

/**
 * @typedef {import('../scene/state.js').State} State
 * @typedef {import('./history.js').Snapshot} Snapshot
 */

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

/**
 * @param {() => number} now the time in ms
 */
export function createPlay(now) {
  /** @type {{start: Snapshot, last: number|null}|null} the scene the turn began from, and the last frame's time */
  let turn = null;
  return {
    /** @returns {boolean} whether the object is turning */
    get on() { return turn !== null; },
    /** @returns {Snapshot|null} the scene the turn began from (its link while it turns), or null when still */
    get start() { return turn?.start ?? null; },
    /** @param {Snapshot} from the scene the turn begins from */
    begin(from) { turn = { start: from, last: null }; },
    /** The turn goes on from `from`: what turned before it is no longer this turn's. @param {Snapshot} from */
    rebase(from) { if (turn) turn.start = from; },
    stop() { turn = null; },
    /**
     * One frame of the turn: the first starts the clock; each later one turns by the time since the last,
     * PLAY_MAX_STEP at most.
     * @param {State} state
     * @returns {State} the turned state, or `state` itself when no time has passed
     */
    advance(state) {
      if (!turn) return state;
      const t = now();
      const seconds = turn.last === null ? 0 : Math.min(PLAY_MAX_STEP, Math.max(0, (t - turn.last) / 1000));
      turn.last = t;
      return seconds === 0 ? state : turned(state, PLAY_SPEED * seconds);
    },
  };
}
