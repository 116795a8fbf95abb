// Reading the state at a path, the form every control, the tour and the step's status name a value by.

/** @typedef {(string|number)[]} StatePath keys and indices into the state, e.g. ['lights', 0, 'position', 2] */

/**
 * The value at a path of keys and indices; undefined where the path leaves the object.
 * @param {unknown} object the state, or any part of it
 * @param {readonly (string|number)[]} path
 * @returns {unknown}
 */
export const valueAt = (object, path) => path.reduce(
  (v, k) => (v == null ? undefined : /** @type {Record<string|number, unknown>} */ (v)[k]), object);
