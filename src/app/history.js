// Undo and redo: snapshots of the scene ({state, preset, base}) before each change. States are never
// mutated, so a snapshot is a reference. Changes of one group (a slider's drag, a drag on the canvas)
// join one undo step until the group is ended; a change of another group, or of none, ends it too.
import { createUndo } from '../core/undo.js';

/** The most undo steps kept; the oldest go first. */
export const HISTORY_LIMIT = 100;

/**
 * @typedef {import('../scene/state.js').State} State
 * @typedef {{state: State, preset: string|null, base: string}} Snapshot the scene as one value: the state,
 *   the preset shown unchanged (or null), and the preset the state was made from
 */

/**
 * The scene's undo and redo (src/core/undo.js).
 * @param {number} [limit] the most undo steps kept
 */
export const createHistory = (limit = HISTORY_LIMIT) => /** @type {ReturnType<typeof createUndo<Snapshot>>} */ (createUndo(limit));
