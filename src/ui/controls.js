// The control panel: its sections, made from the table in control-table.js by the generic builder
// (control-builder.js), with the widgets that are not one state value put in the table's slots (the
// step menu, undo and redo, the term view, the line keys, the lights list, and the slots other
// modules own). Controls keep no state of their own: an input calls app.edit(path, value), which the
// page validates like any other input, and sync() writes the current state back into every control.
import { t, tAttr } from '../i18n/i18n.js';
import { h } from './dom.js';
import { CONTROLS, PANEL_SECTIONS, SKIP_LINKS } from './control-table.js';
import { SCHEMA } from '../scene/state.js';
import { createControlBuilder } from './control-builder.js';
import { createHistoryButtons } from './history-buttons.js';
import { createLightList } from './light-list.js';
import { createPresetMenu } from './preset-menu.js';
import { createTermView } from './term-view.js';
import { axesKey, normalsKey } from './line-keys.js';
import './controls.css';

/** @typedef {import('../scene/state.js').State} State */
/** @typedef {import('./control-builder.js').SlotMaker} SlotMaker */

/**
 * What the panel asks of the page.
 * @typedef {object} ControlsApp
 * @property {() => State} getState the current state (the controls may show an older one)
 * @property {import('./control-builder.js').BuilderApp['edit']} edit sets the value at a state path; words: how its
 *   messages name the control, and problems found before the state's (a typed intensity)
 * @property {(patch: object) => unknown} update merges a partial state
 * @property {(name: string) => void} loadPreset
 * @property {() => string} link the exact link to the current scene (written to the URL first)
 * @property {() => void} resetView the camera back to the step's preset
 * @property {() => void} endEdit a gesture ended: the next edit of the same path is a new undo step
 * @property {(path: (string|number)[]) => void} reset sets the value at a path back to the step's preset
 * @property {() => void} resetAll the whole step's preset
 * @property {() => void} undo
 * @property {() => void} redo
 * @property {Record<string, () => Node[]>} [slots] the DOM of slots other modules own (the OBJ file's button)
 */

/**
 * The panel: its sections' boxes at once, their controls made by `pieces`, one section each (the start
 * runs one per frame, so no task holds a phone's thread for the whole panel); sync() makes whatever
 * pieces have not run yet first.
 * @param {HTMLElement} root the panel element
 * @param {ControlsApp} app
 * @returns {{sync: (state: State, preset: string|null, history?: {undo: number, redo: number}) => void,
 *   pieces: (() => void)[]}}
 */
export function createControls(root, app) {
  const builder = createControlBuilder(app);
  const presetMenu = createPresetMenu(app);
  const history = createHistoryButtons(app);
  const termView = createTermView(app);
  builder.watch(termView.sync);
  const lights = createLightList(app, builder);

  /** @type {Record<string, SlotMaker>} */
  const slots = {
    ...app.slots,
    history: history.nodes,
    preset: presetMenu.nodes,
    'term-view': termView.nodes,
    'normals-key': normalsKey,
    'axes-key': axesKey,
    lights: lights.nodes,
    // The camera of the step's preset (what double-click and 0 on the canvas do).
    'reset-view': () => [h('button', { type: 'button', id: 'reset-view', onclick: () => app.resetView() }, t('controls-reset-view'))],
  };

  const top = builder.top(SCHEMA);
  /** @type {Record<string, HTMLDetailsElement>} */
  const sections = Object.fromEntries(Object.entries(PANEL_SECTIONS).map(([key, title]) => [key,
    h('details', { class: 'section', id: `section-${key}`, open: true }, h('summary', {}, title))]));
  // The panel's background is on a box inside the column, not on the scrolling column itself: Chrome
  // composites a scroller with an opaque background into layers of its own, and on a software
  // compositor (SwiftShader) that doubled what every frame cost (docs/speed.md, "The controls' column").
  root.replaceChildren(h('div', { class: 'controls-body' }, skipLinks(sections), ...Object.values(sections)));

  // A section's controls, shown at once in the current state (the lights' blocks too, which their sync
  // makes), so the first panel pass finds them right and writes nothing.
  const pieces = Object.entries(sections).map(([key, section]) => (/** @type {State} */ state) => {
    section.append(...builder.layout(CONTROLS.filter((entry) => entry.group === key), top, slots));
    if (key === 'lights') lights.sync(state);
    builder.sync(state);
  });
  let built = 0;
  /**
   * Runs the pieces up to i that have not run, in order; one that throws runs again next time (the
   * panel pass reports it).
   * @param {number} i
   * @param {State} state
   */
  const buildTo = (i, state) => {
    for (; built <= i; built++) pieces[built](state);
  };

  return {
    pieces: pieces.map((_, i) => () => buildTo(i, app.getState())),
    sync(state, preset, steps = { undo: 0, redo: 0 }) {
      buildTo(pieces.length - 1, state);
      history.sync(steps);
      lights.sync(state);
      presetMenu.sync(preset);
      builder.sync(state);
    },
  };
}

/**
 * The links at the top of the panel that move the keyboard to a section (SKIP_LINKS), opening it if
 * it was closed: focus goes to its summary, so the next Tab is its first control.
 * @param {Record<string, HTMLDetailsElement>} sections by key
 */
function skipLinks(sections) {
  const link = (/** @type {string} */ key) => h('a', {
    href: `#section-${key}`,
    onclick: (/** @type {MouseEvent} */ event) => {
      event.preventDefault(); // the URL's hash holds the scene
      sections[key].open = true;
      sections[key].querySelector('summary')?.focus();
    },
  }, t(`controls-skip-${key}`));
  return h('nav', { class: 'skip-links', 'aria-label': tAttr('controls-skip-to', 'aria-label') },
    t('controls-skip-to'), ' ', ...SKIP_LINKS.flatMap((key, i) => (i ? [' · ', link(key)] : [link(key)])));
}
