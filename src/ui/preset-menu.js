// The step menu at the top of the panel: the presets in the tour's order and groups, each named by its
// step, and "Copy link" beside it. A scene that no step shows selects the disabled "changed" entry.
import { SOURCE, hasMessage, t } from '../i18n/i18n.js';
import { copyLink, h } from './dom.js';
import { TOUR_SECTIONS } from '../scene/tour.js';

/**
 * A step's title in the menu: the tour's message for its preset where the tour's messages have one, else
 * the title as the tour gives it.
 * @param {import('../scene/tour.js').TourStep} step
 */
const stepTitle = (step) => (hasMessage(`tour-${step.preset}-title`, SOURCE) ? t(`tour-${step.preset}-title`) : step.title);

/**
 * @param {object} app
 * @param {(name: string) => void} app.loadPreset
 * @param {() => string} app.link the exact link to the current scene (written to the URL first)
 */
export function createPresetMenu(app) {
  let number = 0;
  const menu = h('select', { id: 'preset' },
    ...TOUR_SECTIONS.map((section) => h('optgroup', { label: section.title },
      ...section.steps.map((s) => h('option', { value: s.preset }, t('controls-step-option', { n: ++number, title: stepTitle(s) }))))),
    h('option', { value: '', disabled: true }, t('controls-step-changed')));
  menu.addEventListener('change', () => app.loadPreset(menu.value));
  const copied = h('span', { class: 'hint', role: 'status' });
  return {
    /** @returns {Node[]} the row's nodes */
    nodes: () => [h('label', { for: 'preset' }, `${t('controls-step')} `), menu,
      h('button', { type: 'button', onclick: () => copyLink(app.link(), copied) }, t('controls-copy-link')), copied],
    /** @param {string|null} preset the step's preset, null for a changed scene */
    sync(preset) {
      if (menu.value !== (preset ?? '')) menu.value = preset ?? '';
    },
  };
}
