// A lecture's rules for what the audience may touch, applied to the page: a hidden group (a section of the
// control panel, or a panel: the equation, the matrices, the stack, the pixel inspector) is hidden; a
// locked one stays in sight with its inputs disabled and a note that says so, which a screen reader reads
// where the controls were. The control panel is built in pieces after the first frame and a light's block
// is rebuilt when lights come and go, so the rules are applied again whenever the panel's elements change.
// Rules only ever hide or disable more: what presentation or embed mode hides stays hidden.
import { h } from './dom.js';
import { CONTROL_GROUPS } from '../lecture/format.js';
import { t } from '../i18n/i18n.js';

/** @typedef {import('../lecture/format.js').ControlRules} ControlRules */

/** What the page's gestures change, by the group whose lock stops them (orbit and zoom: the camera). */
const GESTURE_GROUPS = /** @type {const} */ (['camera', 'lights']);

/** The note a locked group shows under its title, in the reader's language. */
export const lockedNote = () => t('lecture-locked-note');

const INPUTS = 'input, select, textarea, button';

/**
 * @param {{controls: HTMLElement, panels: Record<'equation'|'matrices'|'stack'|'inspector', HTMLElement>}} page
 *   controls: the control panel (its sections are #section-<group>); panels: the panels by group
 */
export function createControlRules({ controls, panels }) {
  /** @type {ControlRules} */
  let rules = { hidden: [], locked: [] };
  /** @type {Set<HTMLElement>} the elements the rules hid */
  const hid = new Set();
  /** @type {Map<HTMLElement, HTMLElement>} a locked group's element, and its note */
  const notes = new Map();
  /** @type {Set<HTMLInputElement|HTMLSelectElement|HTMLTextAreaElement|HTMLButtonElement>} the inputs the rules disabled */
  const disabled = new Set();

  /** @param {string} group @returns {HTMLElement|null} */
  const elementOf = (group) => (group in panels ? panels[/** @type {keyof typeof panels} */ (group)] : controls.querySelector(`#section-${group}`));

  function refresh() {
    for (const group of CONTROL_GROUPS) {
      const element = elementOf(group);
      if (!element) continue;
      const hide = rules.hidden.includes(group);
      if (hide && !element.hidden) { element.hidden = true; hid.add(element); }
      else if (!hide && hid.has(element)) { element.hidden = false; hid.delete(element); }
      const lock = !hide && rules.locked.includes(group);
      if (lock) {
        if (!notes.has(element)) {
          const note = h('p', { class: 'rule-note' }, lockedNote());
          const head = element.firstElementChild;
          if (head && /^(SUMMARY|H2)$/.test(head.tagName)) head.after(note); else element.prepend(note);
          notes.set(element, note);
          element.classList.add('rule-locked');
        }
        for (const input of /** @type {NodeListOf<HTMLInputElement>} */ (element.querySelectorAll(INPUTS))) {
          if (!input.disabled) { input.disabled = true; disabled.add(input); }
        }
      } else if (notes.has(element)) {
        notes.get(element)?.remove();
        notes.delete(element);
        element.classList.remove('rule-locked');
        for (const input of [...disabled]) {
          if (!element.contains(input) && input.isConnected) continue;
          input.disabled = false;
          disabled.delete(input);
        }
      }
    }
  }

  // New controls (the panel's pieces, a light's block) come in locked as the rest of their group; a
  // control its own code enabled again (undo after an edit) is disabled again.
  const observer = new MutationObserver(() => { if (rules.hidden.length || rules.locked.length || hid.size || notes.size) refresh(); });
  for (const element of [controls, ...Object.values(panels)]) {
    observer.observe(element, { childList: true, subtree: true, attributes: true, attributeFilter: ['disabled'] });
  }

  let shown = '';
  return {
    /**
     * The rules from now on.
     * @param {ControlRules} next
     */
    apply(next) {
      const key = JSON.stringify(next);
      if (key === shown) return;
      shown = key;
      rules = { hidden: [...next.hidden], locked: [...next.locked] };
      refresh();
    },
    /** @returns {ControlRules} the rules shown */
    get rules() { return rules; },
    /**
     * Whether the rules let a gesture on the picture make this edit (a locked camera ignores orbit and
     * zoom; locked lights ignore dragging their handles).
     * @param {object} patch
     */
    allows(patch) {
      return !GESTURE_GROUPS.some((group) => group in patch && (rules.locked.includes(group) || rules.hidden.includes(group)));
    },
  };
}
