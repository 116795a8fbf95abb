// Undo, redo and reset all. The keys (Ctrl+Z, Ctrl+Shift+Z, Ctrl+Y) are the page's (main.js); the
// buttons say them and are disabled when there is nothing to undo or redo.
import { t, tAttr } from '../i18n/i18n.js';
import { h } from './dom.js';

/**
 * @param {object} app
 * @param {() => void} app.undo
 * @param {() => void} app.redo
 * @param {() => void} app.resetAll the whole step's preset
 */
export function createHistoryButtons(app) {
  const undo = h('button', { type: 'button', id: 'undo', 'aria-keyshortcuts': 'Control+Z', title: tAttr('controls-undo', 'title'), onclick: () => app.undo() }, t('controls-undo'));
  const redo = h('button', { type: 'button', id: 'redo', 'aria-keyshortcuts': 'Control+Shift+Z Control+Y', title: tAttr('controls-redo', 'title'), onclick: () => app.redo() }, t('controls-redo'));
  const resetAll = h('button', { type: 'button', id: 'reset-all', title: tAttr('controls-reset-all', 'title'), onclick: () => app.resetAll() }, t('controls-reset-all'));
  return {
    /** @returns {Node[]} the row's nodes */
    nodes: () => [undo, redo, resetAll],
    /** @param {{undo: number, redo: number}} history the steps there are to undo and to redo */
    sync(history) {
      if (undo.disabled !== !history.undo) undo.disabled = !history.undo;
      if (redo.disabled !== !history.redo) redo.disabled = !history.redo;
    },
  };
}
