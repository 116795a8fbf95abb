// The guided tour's box above the equation: which step of the lecture this is, its title and caption,
// Previous/Next, and in presentation mode the values that matter for the step in large type.
// The steps themselves are data (src/scene/tour.js); moving between them loads their presets.
import { h, symbol } from './dom.js';
import { CONTROLS } from './control-table.js';
import { PRESETS } from '../scene/presets.js';
import { HINT, SECTIONS, STEPS, stepOf } from '../scene/tour.js';

/** The section title of each step. */
const SECTION_OF = SECTIONS.flatMap((section) => section.steps.map(() => section.title));

/** A number as the sliders show it: at most 2 decimals, no trailing zeros. */
const short = (x) => String(Math.round(x * 100) / 100);

/**
 * What presentation mode shows for one state path: the control's symbol and words, and its value as
 * the controls show it (an option's label for a choice, (x, y, z) for a vector).
 * @param {object} state
 * @param {string} path e.g. 'material.shininess'
 * @returns {{label: (string|DocumentFragment)[], value: string}}
 */
export function describeValue(state, path) {
  const keys = path.split('.');
  const value = keys.reduce((v, k) => v?.[k], state);
  const entry = CONTROLS.find((e) => e.path?.join('.') === path);
  const words = (entry?.label ?? keys.at(-1)).replace(/\s*\(.*\)$/, '');
  const label = entry?.symbol ? [symbol(entry.symbol), ` ${words}`] : [words];
  let text;
  if (Array.isArray(value)) text = `(${value.map(short).join(', ')})`;
  else if (typeof value === 'number') text = short(value);
  else text = entry?.options?.find(([v]) => v === value)?.[1] ?? String(value);
  return { label, value: text };
}

/**
 * @param {HTMLElement} root the <nav id="tour">
 * @param {{loadPreset(name: string): void, present(): void}} actions
 * @returns {{update(state: object, preset: string|null, base: string): void, go(delta: number): void}}
 */
export function createTour(root, actions) {
  const counter = h('span', { id: 'step-counter' });
  const section = h('span', { class: 'tour-section' });
  const title = h('h2', { id: 'step-title' });
  const caption = h('p', { id: 'caption', class: 'caption' });
  const hint = h('p', { id: 'tour-hint', class: 'hint' }, HINT);
  const values = h('dl', { id: 'step-values', class: 'step-values' });
  const previous = h('button', { type: 'button', id: 'tour-previous', 'aria-keyshortcuts': 'ArrowLeft PageUp', onclick: () => go(-1) }, '← Previous');
  const next = h('button', { type: 'button', id: 'tour-next', 'aria-keyshortcuts': 'ArrowRight PageDown', onclick: () => go(1) }, 'Next →');
  const reset = h('button', { type: 'button', id: 'tour-reset', onclick: () => actions.loadPreset(STEPS[current].preset) }, 'Reset this step');
  const present = h('button', { type: 'button', id: 'present', 'aria-keyshortcuts': 'P', onclick: () => actions.present() }, 'Present (P)');
  root.replaceChildren(
    h('p', { class: 'tour-head' }, counter, ' · ', section),
    title, caption, hint, values,
    h('div', { class: 'tour-buttons' }, previous, next, reset, present));

  let current = 0;
  let shown = '';

  /** Moves `delta` steps from the current one (the step the scene was made from), within the tour. */
  function go(delta) {
    const target = Math.min(STEPS.length - 1, Math.max(0, current + delta));
    if (target !== current || delta === 0) actions.loadPreset(STEPS[target].preset);
  }

  return {
    go,
    update(state, preset, base) {
      const at = Math.max(0, stepOf(base));
      const step = STEPS[at];
      const changed = preset === null;
      const key = JSON.stringify([at, changed, step.values.map((p) => describeValue(state, p).value)]);
      if (key === shown) return;
      shown = key;
      current = at;
      counter.textContent = `Step ${at + 1} of ${STEPS.length}${changed ? ' (changed)' : ''}`;
      section.textContent = SECTION_OF[at];
      title.textContent = step.title;
      caption.textContent = changed
        ? 'You changed this step\'s scene. Copy the link to share it exactly, or reset the step to see what it shows.'
        : PRESETS[step.preset].caption;
      hint.hidden = at !== 0;
      reset.hidden = !changed;
      previous.disabled = at === 0;
      next.disabled = at === STEPS.length - 1;
      values.replaceChildren(...step.values.flatMap((path) => {
        const { label, value } = describeValue(state, path);
        return [h('dt', {}, ...label), h('dd', {}, value)];
      }));
    },
  };
}
