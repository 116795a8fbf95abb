// The guided tour's box above the equation: which step of the lecture this is, its title and caption,
// Previous/Next, and in presentation mode the values that matter for the step in large type. An edit
// never replaces the caption: the box says how the step was changed beside it, with "Reset this step".
// The steps are a lecture's (src/lecture/format.js): the built-in tour, or an instructor's, played the same
// way; moving between them opens their scenes. A step with work of its own (src/ui/step-activity.js) holds
// it in the box, under the caption's buttons, and takes Next and Previous first.
import { h, setHidden, setText, symbol } from './dom.js';
import { CONTROLS } from './control-table.js';
import { BUILTIN_STEPS } from '../lecture/builtin.js';
import { PRESETS } from '../scene/presets.js';
import { TOUCH_MEDIA, hintFor } from '../scene/tour.js';
import { short, stepStatus, vectorText } from './step-status.js';
import { t } from '../i18n/i18n.js';
import { createStepActivities } from './step-activity.js';
import { valueAt } from './state-path.js';

/** @typedef {import('../scene/state.js').State} State */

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
  if (Array.isArray(value)) text = vectorText(value);
  else if (typeof value === 'number') text = short(value);
  else text = entry?.options?.find(([v]) => v === value)?.[1] ?? String(value);
  return { label, value: text };
}

/** @typedef {import('../lecture/play.js').PlayStep} PlayStep */

/**
 * @param {HTMLElement} root the <nav id="tour">
 * @param {{loadPreset(name: string): void, openScene(scene: string): void, update(patch: object): void, present(): void,
 *   playButton: HTMLButtonElement, playing(): boolean,
 *   activities?: Parameters<typeof createStepActivities>[1]}} actions update: an edit through the app (a
 *   caption's action); openScene: opens a step's scene (a link's hash, without '#'); playButton: Play's
 *   button for the box (src/ui/play-button.js); activities: the steps' activities by name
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
  /** @type {PlayStep[]} the lecture played */
  let steps = BUILTIN_STEPS;
  const activities = createStepActivities(activityBox, actions.activities ?? {}, () => steps);
  // The hint fits the device: keys on a desktop, taps on a phone; it follows a change (a tablet's keyboard).
  const touch = window.matchMedia(TOUCH_MEDIA);
  const hint = h('p', { id: 'tour-hint', class: 'hint' }, hintFor(touch.matches));
  touch.addEventListener('change', () => setText(hint, hintFor(touch.matches)));
  const values = h('dl', { id: 'step-values', class: 'step-values' });
  // A screen reader is told the new step's number and title when the step changes (not as the page opens):
  // its caption is the next thing to read, and the picture's change is announced beside it.
  const announcement = h('p', { id: 'step-announcement', class: 'sr-only', role: 'status' });
  const previous = h('button', { type: 'button', id: 'tour-previous', 'aria-keyshortcuts': 'ArrowLeft PageUp', onclick: () => go(-1) }, t('tour-previous'));
  const next = h('button', { type: 'button', id: 'tour-next', 'aria-keyshortcuts': 'ArrowRight PageDown', onclick: () => go(1) }, t('tour-next'));
  const reset = h('button', { type: 'button', id: 'tour-reset', 'aria-keyshortcuts': 'R', onclick: () => resetStep() }, t('tour-reset'));
  const present = h('button', { type: 'button', id: 'present', 'aria-keyshortcuts': 'P', onclick: () => actions.present() }, t('tour-present'));
  // Play's button, in the box of a step that plays on its own or while the object turns.
  const play = actions.playButton;
  root.replaceChildren(
    h('p', { class: 'tour-head' }, counter, ' · ', section),
    title, caption, captionActions, activityBox, changes, hint, values, announcement,
    h('div', { class: 'tour-buttons' }, previous, next, reset, present, play));

  let current = -1; // none shown yet
  let shownAt = -1; // the step the box shows: a new one is announced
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
    const at = Math.max(0, current);
    const target = Math.min(steps.length - 1, Math.max(0, at + delta));
    if (target !== at || delta === 0) open(target);
  }

  /** Opens a step from its start. @param {number} target 0-based, within the lecture */
  function open(target) {
    const step = steps[target];
    if (!step) return;
    current = target;
    if (step.preset !== null) actions.loadPreset(step.preset);
    else actions.openScene(step.scene);
    // Entered now, with the step's state current and before its frame: a look the activity sets (a
    // stage, the picture before a prediction) is that frame's, with no frame of the whole step first.
    activities.step(target, true);
  }

  const resetStep = () => {
    const step = steps[Math.max(0, current)];
    if (step.preset !== null) actions.loadPreset(step.preset);
    else actions.openScene(step.scene);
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
    const moved = shownAt !== -1 && shownAt !== at; // (open() has set current already)
    shownAt = at;
    current = at;
    const step = steps[at];
    if (moved) setText(announcement, t('tour-step-announcement', { at: at + 1, count: steps.length, title: step.title }));
    setText(counter, t(changed ? 'tour-step-counter-changed' : 'tour-step-counter', { at: at + 1, count: steps.length }));
    setText(section, step.section ?? '');
    setText(title, step.title);
    setText(caption, step.caption);
    setHidden(hint, at !== 0 || steps !== BUILTIN_STEPS);
    setHidden(play, !actions.playing() && !plays(step));
    setHidden(reset, !changed);
    if (previous.disabled !== (at === 0)) previous.disabled = at === 0;
    if (next.disabled !== (at === steps.length - 1)) next.disabled = at === steps.length - 1;
  }

  /** Whether a step plays on its own: its preset does, as it is. @param {PlayStep} step */
  const plays = (step) => step.preset !== null && Boolean(PRESETS[step.preset].play);

  /**
   * How the step was changed, and the caption's buttons: rebuilt only when their words change.
   * @param {import('./step-status.js').StepStatus} status
   */
  function showChanges(status) {
    const key = JSON.stringify([status.at, status.changes, status.actions.map((a) => a.label)]);
    shownActions = status.actions;
    if (key === shownChanges) return;
    shownChanges = key;
    setText(changes, status.changed ? t('tour-changed', { changes: status.changes.join('; ') }) : '');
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

  return {
    go,
    /** Opens step `at` (0-based) from its start. @param {number} at */
    goTo: (at) => open(Math.min(steps.length - 1, Math.max(0, at))),
    /** @returns {number} the step shown (0-based) */
    get at() { return Math.max(0, current); },
    /** @returns {PlayStep[]} the lecture played */
    steps: () => steps,
    /**
     * Plays another lecture's steps from now on (its first step is opened by the caller, or the scene on the
     * page is found among them at the next update).
     * @param {PlayStep[]} next at least one step
     */
    play(next) {
      steps = next;
      current = -1;
      shownAt = -1;
      shownStep = '';
      shownChanges = '';
      activities.reset();
    },
    /** The current step again, whole. */
    reset: resetStep,
    /** Play started or stopped: the box shows its button while the object turns, or if the step plays. */
    playing(/** @type {boolean} */ on) {
      setHidden(play, !on && !plays(steps[Math.max(0, current)]));
    },
    /**
     * @param {State} state
     * @param {string|null} preset
     * @param {string} base
     * @returns {number} the step shown (0-based)
     */
    update(state, preset, base) {
      const status = stepStatus(state, preset, base, steps, current);
      showStep(status.at, status.changed);
      activities.step(status.at);
      showChanges(status);
      showValues(state, steps[status.at].values ?? []);
      return status.at;
    },
  };
}
