// Visible, non-blocking messages (bad URL fields, clamped values) and the fatal box that replaces
// the picture when the page cannot draw at all (no WebGL2, a shader that does not compile).
import { h } from './dom.js';

/**
 * Shows the problems of the latest change, replacing the previous ones.
 * @param {HTMLElement} box
 * @param {string[]} messages
 */
export function showMessages(box, messages) {
  const shown = Array.from(box.children, (li) => li.textContent);
  if (shown.length === messages.length && shown.every((text, i) => text === messages[i])) return;
  box.replaceChildren(...messages.map((text) => h('li', {}, text)));
  box.hidden = messages.length === 0;
}

/**
 * @param {HTMLElement} box
 * @param {string} title one sentence
 * @param {string} [details] preformatted text (a shader log with line numbers)
 */
export function showFatal(box, title, details) {
  box.replaceChildren(h('strong', {}, title), ...(details ? [h('pre', {}, details)] : []));
  box.hidden = false;
}
