// Undo, redo and reset all. The keys (Ctrl+Z, Ctrl+Shift+Z, Ctrl+Y) are the page's (main.js); the
// buttons say them and are disabled when there is nothing to undo or redo.
import { h } from './dom.js';

/**
 * @param {object} app
 * @param {() => void} app.undo
 * @param {() => void} app.redo
 * @param {() => void} app.resetAll the whole step's preset
 */
export function createHistoryButtons(app) {
  const undo = h('button', { type: 'button', id: 'undo', 'aria-keyshortcuts': 'Control+Z', title: 'Undo (Ctrl+Z)', onclick: () => app.undo() }, '↶ Undo');
  const redo = h('button', { type: 'button', id: 'redo', 'aria-keyshortcuts': 'Control+Shift+Z Control+Y', title: 'Redo (Ctrl+Shift+Z or Ctrl+Y)', onclick: () => app.redo() }, '↷ Redo');
  const resetAll = h('button', { type: 'button', id: 'reset-all', title: 'Every control back to this step\'s preset', onclick: () => app.resetAll() }, 'Reset all');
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
