// "show": one term of I = I_a + I_d + I_s alone, or all three, as a shortcut for the three term
// switches; a mix it has no entry for selects the disabled "other mix".
import { h } from './dom.js';
import { t } from '../i18n/i18n.js';

/** @type {Record<string, [boolean, boolean, boolean]>} the view's [ambient, diffuse, specular] */
const TERM_VIEWS = {
  all: [true, true, true], ambient: [true, false, false], diffuse: [false, true, false], specular: [false, false, true],
};

/**
 * @param {object} app
 * @param {(patch: {terms: import('../scene/state.js').Terms}) => unknown} app.update merges a partial state
 */
export function createTermView(app) {
  const menu = h('select', { id: 'term-view' },
    ...Object.keys(TERM_VIEWS).map((k) => h('option', { value: k }, t(`equation-show-${k}`))),
    h('option', { value: '', disabled: true }, t('equation-show-mix')));
  menu.addEventListener('change', () => {
    const [ambient, diffuse, specular] = TERM_VIEWS[menu.value];
    app.update({ terms: { ambient, diffuse, specular } });
  });
  return {
    /** @returns {Node[]} the row's nodes */
    nodes: () => [h('label', { for: 'term-view' }, t('equation-show'), ' '), menu],
    /** @param {import('../scene/state.js').State} state */
    sync(state) {
      const { ambient, diffuse, specular } = state.terms;
      const match = Object.entries(TERM_VIEWS).find(([, t]) => t[0] === ambient && t[1] === diffuse && t[2] === specular);
      const value = match ? match[0] : '';
      if (menu.value !== value) menu.value = value;
    },
  };
}
