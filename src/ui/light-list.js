// The lights' section: one collapsible block per light, made from LIGHT_CONTROLS by the control
// builder, with "Add a light" under them and a Remove button in each. The blocks are rebuilt when the
// number of lights changes; their syncs are a sync group of the builder that the rebuild refills.
import { t, tAttr } from '../i18n/i18n.js';
import { h } from './dom.js';
import { LIGHT_CONTROLS } from './control-table.js';
import { LIGHT_SCHEMA, MAX_LIGHTS, defaults } from '../scene/state.js';

/** @typedef {import('../scene/state.js').State} State */
/** @typedef {import('../scene/state.js').Light} Light */

/**
 * @param {object} app
 * @param {() => State} app.getState
 * @param {(patch: {lights: Partial<Light>[]}) => unknown} app.update merges a partial state
 * @param {import('./control-builder.js').ControlBuilder} builder makes each light's controls
 */
export function createLightList(app, builder) {
  const box = h('div', { class: 'lights' });
  const add = h('button', {
    type: 'button',
    onclick: () => {
      const { lights } = app.getState();
      if (lights.length < MAX_LIGHTS) app.update({ lights: [...lights, /** @type {Light} */ (defaults(LIGHT_SCHEMA))] });
    },
  }, t('controls-add-light'));
  const syncs = builder.syncGroup();

  /**
   * A light's Remove button. The list without light i: the others are sent whole, since validate()
   * merges entry by entry.
   * @type {import('./control-builder.js').SlotMaker}
   */
  const remove = ({ i, n }) => [h('button', {
    type: 'button',
    'aria-label': tAttr('controls-remove-light', 'aria-label', { n: /** @type {number} */ (n) }),
    onclick: () => app.update({ lights: app.getState().lights.filter((_, j) => j !== i) }),
  }, t('controls-remove-light'))];

  /** @param {number} count */
  function build(count) {
    // A rebuild (a light removed or added) must not drop the keyboard focus to the page's start:
    // focus inside the list moves to the summary of the light now at that place, or to "Add a light".
    const focused = [...box.children].findIndex((light) => light.contains(document.activeElement));
    box.replaceChildren();
    syncs.length = 0;
    for (let i = 0; i < count; i++) {
      const at = { id: `light-${i}-`, path: ['lights', i], schema: LIGHT_SCHEMA, i, n: i + 1, syncs };
      box.append(h('details', { class: 'light', open: i === 0 },
        h('summary', {}, t('controls-light-summary', { n: i + 1 })), ...builder.layout(LIGHT_CONTROLS, at, { remove })));
    }
    if (focused >= 0) (box.children[Math.min(focused, count - 1)]?.querySelector('summary') ?? add).focus();
  }

  let count = -1;
  return {
    /** @returns {DocumentFragment} the section's block: the lights and "Add a light" */
    nodes() {
      const fragment = document.createDocumentFragment();
      fragment.append(box, add);
      return fragment;
    },
    /** Rebuilds the blocks if the number of lights changed (the builder's sync fills them). @param {State} state */
    sync(state) {
      if (state.lights.length !== count) {
        count = state.lights.length;
        build(count);
      }
      const full = state.lights.length >= MAX_LIGHTS;
      if (add.disabled !== full) add.disabled = full;
    },
  };
}
