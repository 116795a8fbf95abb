// The guided tour's box above the equation: which step of the lecture this is, its title and caption,
// Previous/Next, and in presentation mode the values that matter for the step in large type. An edit
// never replaces the caption: the box says how the step was changed beside it, with "Reset this step".
// The steps themselves are data (src/scene/tour.js); moving between them loads their presets. A step
// with work of its own (src/ui/step-activity.js) holds it in the box, under the caption's buttons, and
// takes Next and Previous first.
import { h, setHidden, setText, symbol } from './dom.js';
import { CONTROLS } from './control-table.js';
import { PRESETS } from '../scene/presets.js';
import { STEPS, TOUCH_MEDIA, TOUR_SECTIONS, hintFor } from '../scene/tour.js';
import { stepStatus } from './step-status.js';
import { createStepActivities } from './step-activity.js';
import { valueAt } from './state-path.js';

/** @typedef {import('../scene/state.js').State} State */

/** The section title of each step. */
const SECTION_OF = TOUR_SECTIONS.flatMap((section) => section.steps.map(() => section.title));

/** A number as the sliders show it: at most 2 decimals, no trailing zeros. */
const short = (/** @type {number} */ x) => String(Math.round(x * 100) / 100);

/**
 * What presentation mode shows for one state path: the control's symbol and words, and its value as
 * the controls show it (an option's label for a choice, (x, y, z) for a vector).
 * @param {State} state
 * @param {string} path e.g. 'material.shininess'
 * @returns {{label: (string|DocumentFragment)[], value: string}}
 */
export function describeValue(state, path) {
  const keys = path.split('.');
  const value = valueAt(state, keys);
  const entry = CONTROLS.find((e) => e.path?.join('.') === path);
  const words = (entry?.label ?? keys.at(-1) ?? '').replace(/\s*\(.*\)$/, '');
  const label = entry?.symbol ? [symbol(entry.symbol), ` ${words}`] : [words];
  let text;
  if (Array.isArray(value)) text = `(${value.map((v) => short(v)).join(', ')})`;
  else if (typeof value === 'number') text = short(value);
  else text = entry?.options?.find(([v]) => v === value)?.[1] ?? String(value);
  return { label, value: text };
}

/**
 * @param {HTMLElement} root the <nav id="tour">
 * @param {{loadPreset(name: string): void, update(patch: object): void, present(): void,
 *   playButton: HTMLButtonElement, playing(): boolean,
 *   activities?: Parameters<typeof createStepActivities>[1]}} actions update: an edit through the app (a
 *   caption's action); playButton: Play's button for the box (src/ui/play-button.js); activities: the
 *   steps' activities by name
 * @returns {{update(state: State, preset: string|null, base: string): void, go(delta: number): void,
 *   reset(): void, playing(on: boolean): void, readonly at: number, goTo(i: number): void,
 *   steps(): (import('../scene/tour.js').TourStep & {caption: string, notes: string, section: string})[]}}
 */
export function createTour(root, actions) {
  const counter = h('span', { id: 'step-counter' });
  const section = h('span', { class: 'tour-section' });
  const title = h('h2', { id: 'step-title' });
  const caption = h('p', { id: 'caption', class: 'caption' });
  // What the caption asks the reader to do, as buttons; what was changed, beside the caption.
  const captionActions = h('p', { id: 'caption-actions', class: 'caption-actions' });
  const changes = h('p', { id: 'step-changes', class: 'step-changes', role: 'status' });
  const activityBox = h('div', { id: 'step-activity', class: 'step-activity', hidden: true });
  const activities = createStepActivities(activityBox, actions.activities ?? {});
  // The hint fits the device: keys on a desktop, taps on a phone; it follows a change (a tablet's keyboard).
  const touch = window.matchMedia(TOUCH_MEDIA);
  const hint = h('p', { id: 'tour-hint', class: 'hint' }, hintFor(touch.matches));
  touch.addEventListener('change', () => setText(hint, hintFor(touch.matches)));
  const values = h('dl', { id: 'step-values', class: 'step-values' });
  const previous = h('button', { type: 'button', id: 'tour-previous', 'aria-keyshortcuts': 'ArrowLeft PageUp', onclick: () => go(-1) }, '← Previous');
  const next = h('button', { type: 'button', id: 'tour-next', 'aria-keyshortcuts': 'ArrowRight PageDown', onclick: () => go(1) }, 'Next →');
  const reset = h('button', { type: 'button', id: 'tour-reset', 'aria-keyshortcuts': 'R', onclick: () => resetStep() }, 'Reset this step (R)');
  const present = h('button', { type: 'button', id: 'present', 'aria-keyshortcuts': 'P', onclick: () => actions.present() }, 'Present (P)');
  // Play's button, in the box of a step that plays on its own or while the object turns.
  const play = actions.playButton;
  root.replaceChildren(
    h('p', { class: 'tour-head' }, counter, ' · ', section),
    title, caption, captionActions, activityBox, changes, hint, values,
    h('div', { class: 'tour-buttons' }, previous, next, reset, present, play));

  let current = 0;
  let shownStep = ''; // the step and whether it was changed, as last shown
  let shownChanges = ''; // the changes' text and the actions' labels, as last shown
  /** @type {import('./step-status.js').ShownAction[]} the caption's actions as last shown */
  let shownActions = [];
  /** @type {string[]|null} the values' texts as last shown, null when the list must be built */
  let shownValues = null;

  /**
   * Moves `delta` steps from the current one (the step the scene was made from), within the tour; a
   * step's activity takes a press of Next or Previous first.
   * @param {number} delta
   */
  function go(delta) {
    if (delta !== 0 && activities.beat(delta)) return;
    const target = Math.min(STEPS.length - 1, Math.max(0, current + delta));
    if (target !== current || delta === 0) {
      actions.loadPreset(STEPS[target].preset);
      // Entered now, with the step's state current and before its frame: a look the activity sets (a
      // stage, the picture before a prediction) is that frame's, with no frame of the whole step first.
      activities.step(target, true);
    }
  }

  const resetStep = () => {
    actions.loadPreset(STEPS[current].preset);
    activities.restart();
  };

  /**
   * The step's texts and buttons: written only when the step, or whether it was changed, changes.
   * @param {number} at the step (0-based)
   * @param {boolean} changed
   */
  function showStep(at, changed) {
    const key = `${at} ${changed}`;
    if (key === shownStep) return;
    shownStep = key;
    shownValues = null;
    current = at;
    const step = STEPS[at];
    setText(counter, `Step ${at + 1} of ${STEPS.length}${changed ? ' (changed)' : ''}`);
    setText(section, SECTION_OF[at]);
    setText(title, step.title);
    setText(caption, PRESETS[step.preset].caption);
    setHidden(hint, at !== 0);
    setHidden(play, !actions.playing() && !PRESETS[step.preset].play);
    setHidden(reset, !changed);
    if (previous.disabled !== (at === 0)) previous.disabled = at === 0;
    if (next.disabled !== (at === STEPS.length - 1)) next.disabled = at === STEPS.length - 1;
  }

  /**
   * How the step was changed, and the caption's buttons: rebuilt only when their words change.
   * @param {import('./step-status.js').StepStatus} status
   */
  function showChanges(status) {
    const key = JSON.stringify([status.at, status.changes, status.actions.map((a) => a.label)]);
    shownActions = status.actions;
    if (key === shownChanges) return;
    shownChanges = key;
    setText(changes, status.changed ? `Changed: ${status.changes.join('; ')}.` : '');
    setHidden(changes, !status.changed);
    captionActions.replaceChildren(...status.actions.map((action, i) => h('button', {
      type: 'button', class: 'caption-action', 'aria-pressed': String(action.on),
      onclick: () => actions.update(shownActions[i].patch),
    }, action.label)));
    setHidden(captionActions, status.actions.length === 0);
  }

  /**
   * The step's values (shown in presentation mode): the list built once per step, then only changed values written.
   * @param {State} state
   * @param {string[]} paths
   */
  function showValues(state, paths) {
    const described = paths.map((path) => describeValue(state, path));
    if (!shownValues) {
      values.replaceChildren(...described.flatMap(({ label, value }) => [h('dt', {}, ...label), h('dd', {}, value)]));
    } else {
      const dds = values.querySelectorAll('dd');
      const was = shownValues;
      described.forEach(({ value }, i) => { if (was[i] !== value) dds[i].textContent = value; });
    }
    shownValues = described.map(({ value }) => value);
  }

  /** The steps as a lecture's play steps: the built-in tour's, with its presets' captions and no notes. */
  const playSteps = STEPS.map((s, i) => ({ ...s, caption: PRESETS[s.preset].caption, notes: '', section: SECTION_OF[i] }));

  return {
    go,
    /** The current step (0-based). */
    get at() { return current; },
    /** Goes to step `i` (0-based), past any activity of the current step. @param {number} i */
    goTo(i) {
      const target = Math.min(STEPS.length - 1, Math.max(0, Math.trunc(i) || 0));
      actions.loadPreset(STEPS[target].preset);
      activities.step(target, true);
    },
    steps: () => playSteps,
    /** The current step's preset again, whole. */
    reset: resetStep,
    /** Play started or stopped: the box shows its button while the object turns, or if the step plays. */
    playing(on) {
      setHidden(play, !on && !PRESETS[STEPS[current].preset].play);
    },
    update(state, preset, base) {
      const status = stepStatus(state, preset, base);
      showStep(status.at, status.changed);
      activities.step(status.at);
      showChanges(status);
      showValues(state, STEPS[status.at].values);
    },
  };
}
