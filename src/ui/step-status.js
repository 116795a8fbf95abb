// What the tour's box says about the scene against its step: unchanged, at one of the states the step's
// caption offers (its actions, e.g. "Show the normal error"), or changed, and how ("camera moved",
// "shininess 64 → 12"). The step is changed by comparing the state with those states, not by a flag, so
// an edit undone by hand (a view reset after an orbit) leaves the step unchanged. DOM-free, so node tests
// read it as the page does.
import { CONTROLS, LIGHT_CONTROLS } from './control-table.js';
import { PRESETS, stepStates } from '../scene/presets.js';
import { diffState, validate } from '../scene/state.js';
import { BUILTIN_STEPS } from '../lecture/builtin.js';
import { findStep } from '../lecture/play.js';
import { valueAt } from './state-path.js';
import { decimalSeparator, t } from '../i18n/i18n.js';

/**
 * @typedef {import('../scene/state.js').State} State
 * @typedef {import('../scene/presets.js').StepAction} StepAction
 *
 * One of the caption's buttons: its label now (the action's, or its way back once it is shown), and
 * the patch a press applies.
 * @typedef {{label: string, patch: object, on: boolean}} ShownAction
 *
 * @typedef {object} StepStatus
 * @property {number} at the step (0-based)
 * @property {string} caption the step's caption, whatever was changed
 * @property {boolean} changed
 * @property {string[]} changes how, in words; empty when unchanged
 * @property {ShownAction[]} actions the caption's buttons
 *
 * @typedef {import('./control-table.js').ControlEntry} ControlEntry
 * @typedef {(string|number)[]} Path
 */

/** The most changes listed; the rest are counted. */
export const MAX_CHANGES = 3;

/** A number as the sliders show it: at most 2 decimals, no trailing zeros, the locale's decimal separator. */
export const short = (/** @type {number} */ x) => String(Math.round(x * 100) / 100).replace('.', decimalSeparator());

/**
 * A vector as the controls show it: (x, y, z), in the locale's way of listing decimals.
 * @param {readonly number[]} v
 */
export const vectorText = (v) => {
  const [x, y, z] = v.map(short);
  return t('tour-vector', { x, y, z });
};

/** A control's words, without the explanation in parentheses or a trailing colon. */
const words = (/** @type {ControlEntry|undefined} */ entry, /** @type {string} */ fallback) => (entry?.label ?? fallback).replace(/\s*\(.*\)$/, '').replace(/:$/, '');

/**
 * A value as the controls show it: an option's label, (x, y, z) for a vector, on/off for a switch.
 * @param {ControlEntry|undefined} entry
 * @param {unknown} value
 * @returns {string}
 */
function shown(entry, value) {
  if (Array.isArray(value)) return vectorText(value);
  if (typeof value === 'number') return short(value);
  if (typeof value === 'boolean') return value ? t('tour-value-on') : t('tour-value-off');
  return entry?.options?.find(([v]) => v === value)?.[1].replace(/\s*\(.*\)$/, '') ?? String(value);
}

/**
 * The leaves of a diffState patch: [path, value] with vectors whole.
 * @param {unknown} patch
 * @param {Path} [path]
 * @returns {[Path, unknown][]}
 */
function leaves(patch, path = []) {
  if (Array.isArray(patch) && !patch.every((v) => typeof v === 'number')) {
    return patch.flatMap((entry, i) => leaves(entry, [...path, i]));
  }
  if (patch && typeof patch === 'object' && !Array.isArray(patch)) {
    return Object.entries(patch).flatMap(([key, value]) => leaves(value, [...path, key]));
  }
  return [[path, patch]];
}

/**
 * How `state` differs from `from`, in words: the camera as one change ("camera moved", "camera
 * zoomed"), a light added or removed, and every other value as "shininess 64 → 12".
 * @param {State} from the step's state
 * @param {State} state
 * @returns {string[]}
 */
export function describeChanges(from, state) {
  const out = [];
  const patch = diffState(from, state);
  const { camera, lights, ...rest } = patch;
  if (camera) out.push('yaw' in camera || 'pitch' in camera ? t('tour-change-camera-moved') : t('tour-change-camera-zoomed'));
  for (const [path, value] of leaves(rest)) {
    const entry = CONTROLS.find((e) => e.path?.join('.') === path.join('.'));
    const control = words(entry, String(path.at(-1)));
    out.push(t('tour-change-value', { control, from: shown(entry, valueAt(from, path)), to: shown(entry, value) }));
  }
  if (lights) {
    state.lights.forEach((light, i) => {
      if (i >= from.lights.length) { out.push(t('tour-change-light-added', { light: i + 1 })); return; }
      for (const [path, value] of leaves(lights[i] ?? {})) {
        const entry = LIGHT_CONTROLS.find((e) => e.path?.join('.') === path.join('.'));
        const control = words(entry, String(path.at(-1)));
        out.push(t('tour-change-light-value', { light: i + 1, control, from: shown(entry, valueAt(from.lights[i], path)), to: shown(entry, value) }));
      }
    });
    for (let i = state.lights.length; i < from.lights.length; i++) out.push(t('tour-change-light-removed', { light: i + 1 }));
  }
  if (out.length <= MAX_CHANGES) return out;
  return [...out.slice(0, MAX_CHANGES - 1), t('tour-change-more', { count: out.length - MAX_CHANGES + 1 })];
}

/** The changes' count that decides which of a step's states a scene is closest to. */
const distance = (/** @type {State} */ from, /** @type {State} */ state) => leaves(diffState(from, state)).length;

/** @type {Map<string, {preset: State, alternatives: State[]}>} */
const shownStates = new Map();

/**
 * The step's preset and the states its actions lead to, built once a preset.
 * @param {string} name
 * @returns {{preset: State, alternatives: State[]}}
 */
function statesOf(name) {
  let states = shownStates.get(name);
  if (!states) {
    const [preset, ...alternatives] = /** @type {State[]} */ (stepStates(name));
    states = { preset, alternatives };
    shownStates.set(name, states);
  }
  return states;
}

/**
 * What the tour's box shows for the scene.
 * @param {State} state
 * @param {string|null} preset the preset shown unchanged (the app's), or null
 * @param {string} base the preset the state was made from
 * @param {import('../lecture/play.js').PlayStep[]} [steps] the lecture played (the built-in tour if omitted)
 * @param {number} [current] the step shown so far (0-based), or -1
 * @returns {StepStatus}
 */
export function stepStatus(state, preset, base, steps = BUILTIN_STEPS, current = -1) {
  const index = findStep(steps, { state, preset, base }, current);
  const step = steps[index];
  // A step that is its preset as it is has the preset's caption buttons and their states; another is its scene.
  const name = step.preset;
  const { preset: start, alternatives } = name !== null ? statesOf(name) : { preset: step.state, alternatives: [] };
  const actions = (name !== null ? PRESETS[name].actions ?? [] : []).map((action, i) => {
    // Shown already: the press goes back to the preset's values of what the action set.
    const on = distance(validate(action.patch, state).state, state) === 0;
    return on
      ? { label: action.back, patch: diffState(alternatives[i], start), on }
      : { label: action.label, patch: action.patch, on };
  });
  // A named preset is unchanged, whatever its play has turned; otherwise the nearest of the step's states.
  const unchanged = name !== null ? preset === name : distance(start, state) === 0;
  const nearest = unchanged ? null
    : [start, ...alternatives].reduce((best, s) => (distance(s, state) < distance(best, state) ? s : best));
  const changes = nearest ? describeChanges(nearest, state) : [];
  return { at: index, caption: step.caption, changed: changes.length > 0, changes, actions };
}
