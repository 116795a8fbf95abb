// Small DOM helpers. Text always goes in as text nodes: nothing here parses HTML.
import { t } from '../i18n/i18n.js';

/**
 * @template {keyof HTMLElementTagNameMap} K
 * @param {K} tag
 * @param {Record<string, any>} [attributes] properties set on the element (`class` sets className,
 *   `for` htmlFor, `onX` adds a listener for X; aria-*, data-* and role are attributes)
 * @param {...(Node|string|null|undefined|false)} children strings become text nodes
 * @returns {HTMLElementTagNameMap[K]}
 */
export function h(tag, attributes = {}, ...children) {
  const el = document.createElement(tag);
  for (const [key, value] of Object.entries(attributes)) {
    if (value == null || value === false) continue;
    if (key === 'class') el.className = value;
    else if (key === 'for') /** @type {HTMLLabelElement} */ (/** @type {unknown} */ (el)).htmlFor = value;
    else if (key.startsWith('on')) el.addEventListener(key.slice(2), value);
    else if (key.startsWith('aria-') || key.startsWith('data-') || key === 'role') el.setAttribute(key, value);
    else /** @type {Record<string, any>} */ (/** @type {unknown} */ (el))[key] = value;
  }
  for (const child of children) {
    if (child == null || child === false) continue;
    el.append(typeof child === 'string' ? document.createTextNode(child) : child);
  }
  return el;
}

/**
 * The element with an id the page's markup must hold, as the type it must be; a clear error naming the
 * id when it is missing or of another kind (an edited index.html), not a null that fails later.
 * @template {HTMLElement} T
 * @param {string} id
 * @param {new () => T} type e.g. HTMLCanvasElement
 * @returns {T}
 */
export function byId(id, type) {
  const el = document.getElementById(id);
  if (!el) throw new Error(`the page has no element #${id}`);
  if (!(el instanceof type)) throw new Error(`#${id} is a <${el.localName}>, not the ${type.name} the page needs`);
  return el;
}

/**
 * A value the page's structure guarantees (an element's parent, a canvas' 2D context): a clear error
 * naming it when it is missing.
 * @template T
 * @param {T|null|undefined} value
 * @param {string} what what is missing, in words
 * @returns {T}
 */
export function needed(value, what) {
  if (value == null) throw new Error(`${what} is missing`);
  return value;
}

/**
 * A matrix's rows as a table's head and body, with a header for each row and column that a screen reader
 * announces ("row 2, column 3") and nobody sees (the bracketed numbers stay a matrix on screen).
 * @param {(Node|string)[][]} rows the cells, row by row
 * @returns {[HTMLTableSectionElement, HTMLTableSectionElement]}
 */
export function matrixSections(rows) {
  const header = (/** @type {'row'|'col'} */ scope, /** @type {string} */ text) => h('th', { scope, class: 'sr-header' }, h('span', { class: 'sr-only' }, text));
  const columns = rows[0]?.length ?? 0;
  return [
    h('thead', {}, h('tr', {}, h('td', { class: 'sr-header' }), ...Array.from({ length: columns }, (_, c) => header('col', t('panels-matrix-column', { column: c + 1 }))))),
    h('tbody', {}, ...rows.map((row, r) => h('tr', {}, header('row', t('panels-matrix-row', { row: r + 1 })), ...row.map((cell) => h('td', {}, cell))))),
  ];
}

/**
 * el.hidden = hidden, only if that changes it: setting an attribute to its own value is still a DOM mutation.
 * @param {{hidden: boolean}} el an HTML element
 * @param {boolean} hidden
 */
export function setHidden(el, hidden) {
  if (el.hidden !== hidden) el.hidden = hidden;
}

/**
 * el.textContent = text, only if that changes it (a new text node means layout, paint and a composite).
 * @param {Node} el
 * @param {string} text
 */
export function setText(el, text) {
  if (el.textContent !== text) el.textContent = text;
}

/**
 * A lecture symbol such as `l_{d,1}` or `m_s` as text with a <sub> subscript.
 * @param {string} text
 * @returns {DocumentFragment}
 */
export function symbol(text) {
  const fragment = document.createDocumentFragment();
  const match = /^([^_]+)_(?:\{([^}]*)\}|(.))(.*)$/.exec(text);
  if (!match) {
    fragment.append(text);
    return fragment;
  }
  const [, base, braced, single, rest] = match;
  fragment.append(h('var', {}, base), h('sub', {}, braced ?? single), rest);
  return fragment;
}

/**
 * Whether `a` can be patched into `b`: both text, or elements of one tag in one namespace.
 * @param {Node} a
 * @param {Node} b
 */
const sameKind = (a, b) => a.nodeType === b.nodeType && (a.nodeType === Node.TEXT_NODE ||
  (a.nodeName === b.nodeName && /** @type {Element} */ (a).namespaceURI === /** @type {Element} */ (b).namespaceURI));

/**
 * Makes `parent`'s children look like `nodes` and touches only what differs: an old child of the new
 * one's kind keeps its place and takes the new one's attributes and text (its children patched the same
 * way); any other is replaced. A panel that shows new numbers in the same tables every frame (the pixel
 * inspector) then changes those numbers' text, not the panel: less to lay out, paint and raster.
 * Listeners are not copied: a patched node keeps the old one's.
 * @param {Node} parent
 * @param {Node[]} nodes fresh nodes (built with h()), not in the document
 */
export function patchChildren(parent, nodes) {
  const old = [...parent.childNodes];
  nodes.forEach((node, i) => {
    const was = old[i];
    if (!was) parent.appendChild(node);
    else if (!sameKind(was, node)) parent.replaceChild(node, was);
    else if (node.nodeType === Node.TEXT_NODE) {
      if (was.nodeValue !== node.nodeValue) was.nodeValue = node.nodeValue;
    } else {
      const [from, to] = [/** @type {Element} */ (node), /** @type {Element} */ (was)];
      for (const { name } of [...to.attributes]) if (!from.hasAttribute(name)) to.removeAttribute(name);
      for (const { name, value } of from.attributes) if (to.getAttribute(name) !== value) to.setAttribute(name, value);
      patchChildren(to, [...from.childNodes]);
    }
  });
  for (const extra of old.slice(nodes.length)) parent.removeChild(extra);
}

/**
 * Copies a link to the clipboard and says so in `status` (or where to copy it from instead).
 * @param {string} link
 * @param {HTMLElement} status
 */
export async function copyLink(link, status) {
  try {
    await navigator.clipboard.writeText(link);
    status.textContent = t('page-link-copied');
  } catch {
    status.textContent = t('page-link-copy-by-hand');
  }
}
