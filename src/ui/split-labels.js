// The split view's labels: one over each half of the canvas, saying which setting that half draws.
// Plain positioned text in the canvas' box, so screen readers and the page's zoom treat it like any text.
import { tAttr } from '../i18n/i18n.js';
import { h, setHidden, setText } from './dom.js';

/**
 * @param {HTMLElement} box the canvas' positioned box
 * @returns {(labels: [string, string]|null) => void} shows the two labels, left then right, or hides them
 */
export function createSplitLabels(box) {
  const group = h('div', { class: 'split-labels', role: 'group', 'aria-label': tAttr('controls-split-labels', 'aria-label') });
  const left = h('p', { class: 'split-label split-left', id: 'split-left' });
  const right = h('p', { class: 'split-label split-right', id: 'split-right' });
  group.append(left, right);
  group.hidden = true;
  box.prepend(group); // before the fatal box, which covers it
  return (labels) => {
    setHidden(group, !labels);
    if (!labels) return;
    setText(left, labels[0]);
    setText(right, labels[1]);
  };
}
