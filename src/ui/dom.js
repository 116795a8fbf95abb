// Small DOM helpers. Text always goes in as text nodes: nothing here parses HTML.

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

/** el.hidden = hidden, only if that changes it: setting an attribute to its own value is still a DOM mutation. */
export function setHidden(el, hidden) {
  if (el.hidden !== hidden) el.hidden = hidden;
}

/** el.textContent = text, only if that changes it (a new text node means layout, paint and a composite). */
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
