// Play's buttons: one in the controls' transform section (always there) and one in the tour's box for
// a step that plays on its own (so that its Pause is at hand beside the caption, in presentation mode
// too). Both toggle Play and show whether the object turns.
import { t, tAttr } from '../i18n/i18n.js';
import { h } from './dom.js';

/**
 * @param {() => void} toggle starts or stops Play
 * @returns {{button(id: string): HTMLButtonElement, playing(on: boolean): void, readonly on: boolean}}
 */
export function createPlayButtons(toggle) {
  /** @type {HTMLButtonElement[]} */
  const buttons = [];
  let on = false;
  const show = (/** @type {HTMLButtonElement} */ button) => {
    button.setAttribute('aria-pressed', String(on));
    button.textContent = on ? t('controls-pause') : t('controls-play');
  };
  return {
    button(id) {
      const button = h('button', {
        type: 'button', id, class: 'play', 'aria-keyshortcuts': 'K', title: tAttr('controls-play', 'title'),
        onclick: toggle,
      });
      show(button);
      buttons.push(button);
      return button;
    },
    playing(next) {
      if (next === on) return;
      on = next;
      buttons.forEach(show);
    },
    get on() { return on; },
  };
}
