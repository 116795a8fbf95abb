// Undo and redo over values that are never mutated (a scene's snapshot, a lecture's document), so a step is
// a reference. Changes of one group (a slider's drag, the typing in one field) join one undo step until the
// group is ended; a change of another group, or of none, ends it too. The scene's history
// (src/app/history.js) and the lecture editor's (src/lecture/edit.js) are both this one.

/**
 * @template T
 * @param {number} limit the most undo steps kept; the oldest go first
 */
export function createUndo(limit) {
  /** @type {T[]} */
  const past = [];
  /** @type {T[]} */
  const future = [];
  /** @type {string|null} the group whose changes still join the latest undo step */
  let openGroup = null;

  /**
   * Moves one step from `from` to `to`, leaving `current` on the other side.
   * @param {T[]} from @param {T[]} to @param {T} current
   * @returns {T|null} the value to show, or null when there is none
   */
  const travel = (from, to, current) => {
    const value = from.pop();
    if (value === undefined) return null;
    to.push(current);
    openGroup = null;
    return value;
  };

  return {
    /**
     * Records the value before a change: an undo step, unless the change joins the open group. A new
     * change drops the redo steps.
     * @param {T} before
     * @param {string|null} [group] changes of one group join one step until endGroup()
     */
    record(before, group = null) {
      if (group === null || group !== openGroup) {
        past.push(before);
        if (past.length > limit) past.shift();
      }
      openGroup = group;
      future.length = 0;
    },
    /** The open group's gesture ended: its next change starts a new step. */
    endGroup() { openGroup = null; },
    /** @param {T} current @returns {T|null} the step before, or null when there is none */
    undo: (current) => travel(past, future, current),
    /** @param {T} current @returns {T|null} the step undone last, or null when there is none */
    redo: (current) => travel(future, past, current),
    /** @returns {{undo: number, redo: number}} how many steps each way */
    get counts() { return { undo: past.length, redo: future.length }; },
  };
}
