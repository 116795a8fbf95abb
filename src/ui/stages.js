// The derivation's stages as a tour step's activity (src/ui/step-activity.js): a button per stage of
// M = R1·S·R2 (the object, R2, S·R2, R1·S·R2) with the factor it adds, Previous and Next stage, and one
// live sentence that says what the stage does to the surface and to its normals. Next and Previous of
// the tour (a clicker's Page Down and Page Up) build the stages first, as a slide's builds. A stage is
// what the picture draws (the app's look), never an edit: no undo step, no link, the step unchanged;
// an edit of the step's sliders keeps the stage.
import { t, tAttr } from '../i18n/i18n.js';
import { h, setHidden, setText } from './dom.js';
import { FULL, STAGE_COUNT, describeStage, stagedState } from '../scene/stages.js';

/** @typedef {import('../scene/state.js').State} State */

/**
 * @typedef {object} StagesDoors
 * @property {(look: ((state: State) => State)|null) => unknown} setLook what the picture draws of the state (app.setLook)
 * @property {() => string} base the preset the shown scene was made from (app.base): the stages are its step's only
 * @property {() => State} state the state shown
 * @property {HTMLElement} [panelNote] a line in the matrices panel that says which stage its tables show
 */

/**
 * @param {StagesDoors} doors
 * @returns {import('./step-activity.js').Activity & {update(): void, readonly stage: number}}
 *   update: the state shown changed (a slider of the step): the words follow its numbers
 */
export function createStagesActivity(doors) {
  let stage = 0;
  /** @type {string|null} the step's preset while the activity is entered */
  let preset = null;
  /** @type {HTMLButtonElement[]} */
  let stageButtons = [];
  // The stage's M and N, then what it does: presenting, the head alone (the caption says the rest).
  const head = h('strong', { class: 'stage-head' });
  const more = h('span', { class: 'stage-more' });
  const text = h('p', { id: 'stage-text', class: 'stage-text', 'aria-live': 'polite' }, head, ' ', more);
  const previous = h('button', { type: 'button', id: 'stage-previous', class: 'stage-step', onclick: () => go(stage - 1) }, t('controls-stage-previous'));
  const next = h('button', { type: 'button', id: 'stage-next', class: 'stage-step', onclick: () => go(stage + 1) }, t('controls-stage-next'));
  /** @type {string} the words as last shown */
  let shown = '';

  // The look draws the stage only while the step's own scene is shown: the first frame of the step the
  // tour moves to (drawn before the tour's box leaves this step) is that step's own picture.
  /** @param {State} state */
  const look = (state) => (doors.base() === preset ? stagedState(state, stage) : state);

  /** The words and the buttons' state for the stage and the state's numbers. */
  const show = () => {
    const state = doors.state();
    const words = Array.from({ length: STAGE_COUNT }, (_, k) => describeStage(state, k));
    const key = JSON.stringify([stage, words]);
    if (key === shown) return;
    shown = key;
    words.forEach((w, k) => {
      const button = stageButtons[k];
      button.setAttribute('aria-pressed', String(k === stage));
      const factor = /** @type {Element} */ (button.querySelector('.stage-factor'));
      // A narrow button breaks a product of turns between its factors, never inside one.
      if (factor.textContent !== w.factor) factor.replaceChildren(...w.factor.split('·').flatMap((part, i) => (i ? ['·', h('wbr'), part] : [part])));
    });
    setText(head, words[stage].head);
    setText(more, words[stage].more);
    previous.disabled = stage === 0;
    next.disabled = stage === FULL;
    if (doors.panelNote) {
      // The tables show the stage's factors: before the last stage the note says why R1 or S is I there.
      const so = stage === 0 ? 'I' : words[stage].label;
      setText(doors.panelNote, t('controls-stage-panel-note', { n: stage + 1, count: STAGE_COUNT, matrix: so }));
      setHidden(doors.panelNote, stage === FULL);
    }
  };

  /** @param {number} k */
  function go(k) {
    if (preset === null || k < 0 || k > FULL) return false;
    stage = k;
    show();
    doors.setLook(look);
    return true;
  }

  return {
    get stage() { return stage; },
    enter(step, box) {
      preset = step.preset;
      stage = 0;
      shown = '';
      stageButtons = Array.from({ length: STAGE_COUNT }, (_, k) => {
        const { label } = describeStage(doors.state(), k);
        return h('button', { type: 'button', class: 'stage-button', 'data-stage': String(k), 'aria-pressed': 'false', onclick: () => go(k) },
          h('span', { class: 'stage-label' }, label), ' ', h('span', { class: 'stage-factor' }));
      });
      box.replaceChildren(
        h('div', { class: 'stages', role: 'group', 'aria-label': tAttr('controls-stages', 'aria-label') },
          h('div', { class: 'stage-buttons' }, ...stageButtons),
          text,
          h('div', { class: 'stage-steps' }, previous, next)));
      go(0);
    },
    beat(delta) {
      const k = stage + Math.sign(delta);
      return k >= 0 && k <= FULL && go(k);
    },
    leave() {
      preset = null;
      stage = 0;
      if (doors.panelNote) setHidden(doors.panelNote, true);
      doors.setLook(null);
    },
    update() {
      if (preset !== null) show();
    },
  };
}
