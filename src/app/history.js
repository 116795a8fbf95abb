// Undo and redo: snapshots of the scene ({state, preset, base}) before each change. States are never
// mutated, so a snapshot is a reference. Changes of one group (a slider's drag, a drag on the canvas)
// join one undo step until the group is ended; a change of another group, or of none, ends it too.

/** The most undo steps kept; the oldest go first. */
export const HISTORY_LIMIT = 100;

/**
 * @typedef {import('../scene/state.js').State} State
 * @typedef {{state: State, preset: string|null, base: string}} Snapshot the scene as one value: the state,
 *   the preset shown unchanged (or null), and the preset the state was made from
 */

/**
 * @param {number} [limit] the most undo steps kept
 */
export function createHistory(limit = HISTORY_LIMIT) {
  /** @type {Snapshot[]} */
  const past = [];
  /** @type {Snapshot[]} */
  const future = [];
  /** @type {string|null} the group whose changes still join the latest undo step */
  let openGroup = null;

  /** @param {Snapshot} snapshot */
  const pushPast = (snapshot) => {
    past.push(snapshot);
    if (past.length > limit) past.shift();
  };

  /**
   * Moves one step from `from` to `to`, leaving `current` on the other side.
   * @param {Snapshot[]} from @param {Snapshot[]} to @param {Snapshot} current
   * @returns {Snapshot|null} the snapshot to show, or null when there is none
   */
  const travel = (from, to, current) => {
    const snapshot = from.pop();
    if (!snapshot) return null;
    to.push(current);
    openGroup = null;
    return snapshot;
  };

  return {
    /**
     * Records the scene before a change: an undo step, unless the change joins the open group. A new
     * change drops the redo steps.
     * @param {Snapshot} before
     * @param {string|null} [group] changes of one group join one step until endGroup()
     */
    record(before, group = null) {
      if (group === null || group !== openGroup) pushPast(before);
      openGroup = group;
      future.length = 0;
    },
    /** The open group's gesture ended: its next change starts a new step. */
    endGroup() { openGroup = null; },
    /** @param {Snapshot} current @returns {Snapshot|null} the step before, or null when there is none */
    undo: (current) => travel(past, future, current),
    /** @param {Snapshot} current @returns {Snapshot|null} the step undone last, or null when there is none */
    redo: (current) => travel(future, past, current),
    /** @returns {{undo: number, redo: number}} how many steps each way */
    get counts() { return { undo: past.length, redo: future.length }; },
  };
}
