// Embed mode, for an iframe in a slide or a course page: `?embed` shows only the picture and the
// step's caption, `?embed=inspector`, `?embed=matrices` or `?embed=equation` one panel beside (or
// under) them, and a link to the full page; the layout is CSS under html.embedded (embed.css), which
// fits any frame without scrollbars. Also the Embed button (an iframe snippet for the current scene)
// and the window end of the postMessage protocol (the protocol itself: src/app/embed-messages.js).
// The URL helpers are DOM-free, for node's tests (so main.js, not this module, imports embed.css).
import { h } from './dom.js';
import { t, tAttr } from '../i18n/i18n.js';
import { STEPS } from '../scene/tour.js';

/** The panels one embed may show, the values of ?embed=. */
export const EMBED_PANELS = ['inspector', 'matrices', 'equation'];

/** The Embed button's frame size: 16:9, small enough for a slide's column. */
export const SNIPPET_SIZE = [640, 360];

/**
 * Reads ?embed from a query string.
 * @param {string} search location.search
 * @returns {{on: boolean, panel: string|null, messages: string[]}} panel: one of EMBED_PANELS or null
 */
export function readEmbedQuery(search) {
  const query = new URLSearchParams(search);
  if (!query.has('embed')) return { on: false, panel: null, messages: [] };
  const value = query.get('embed') ?? '';
  if (value === '') return { on: true, panel: null, messages: [] };
  if (EMBED_PANELS.includes(value)) return { on: true, panel: value, messages: [] };
  return {
    on: true,
    panel: null,
    messages: [t('embed-url-panel', { panels: EMBED_PANELS.join(', '), got: value.slice(0, 40) })],
  };
}

/** A query's text, with the page's bare flags (?present, ?embed) written without '='. */
const queryText = (/** @type {URLSearchParams} */ query) => query.toString().replace(/(^|&)(present|embed)=(?=&|$)/g, '$1$2');

/**
 * The same scene on the full page: the URL without `embed` (other parameters and the hash kept).
 * @param {string} href
 */
export function fullPageUrl(href) {
  const url = new URL(href);
  const query = new URLSearchParams(url.search);
  query.delete('embed');
  url.search = queryText(query);
  return url.href;
}

/**
 * The embedded page for the scene at `href`: ?embed (or ?embed=<panel>) and the same hash. ?size and
 * ?present are dropped: an embed fits its frame.
 * @param {string} href
 * @param {string|null} [panel]
 */
export function embedUrl(href, panel = null) {
  const url = new URL(href);
  url.search = queryText(new URLSearchParams({ embed: panel ?? '' }));
  return url.href;
}

/** Text for an HTML attribute in double quotes. */
const attribute = (/** @type {string} */ text) => text.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;').replace(/>/g, '&gt;');

/**
 * The iframe's title for a step: what a screen reader announces for the frame.
 * @param {string} base the preset the scene was made from (app.base)
 */
export function embedTitle(base) {
  const step = STEPS.find((s) => s.preset === base);
  return step ? t('embed-frame-title-step', { step: step.title }) : t('embed-frame-title');
}

/**
 * The HTML to paste into a page or a slide for the scene at `href`.
 * @param {string} href the page's URL with the current scene in its hash
 * @param {string} title the frame's accessible name
 */
export function embedSnippet(href, title) {
  const [width, height] = SNIPPET_SIZE;
  return `<iframe src="${attribute(embedUrl(href))}" width="${width}" height="${height}" title="${attribute(title)}" loading="lazy" style="border:0"></iframe>`;
}

/**
 * Turns embed mode on: the class on <html> (and embed-<panel>), the chosen panel opened, and the link
 * to the full page (its address follows the scene: it is written when the link is used).
 * @param {{root: HTMLElement, layout: HTMLElement, panel: string|null, panels: Record<string, HTMLElement>,
 *   href: () => string}} page root: the <html>; layout: where the link goes; panels: the caption and each
 *   panel's box by name (a <details> is opened when chosen); href: the current scene's URL (after a URL flush)
 */
export function createEmbed({ root, layout, panel, panels, href }) {
  root.classList.add('embedded');
  if (panel) root.classList.add(`embed-${panel}`);
  const box = panel ? panels[panel] : null;
  if (box instanceof HTMLDetailsElement) box.open = true;
  // The caption and a panel may scroll in their boxes: the keyboard reaches them (a panel that folds
  // has its summary for that).
  // So may the normal-error legend, shown in embed mode while that view is on.
  for (const scroller of [panels.caption, panels.legend, box instanceof HTMLDetailsElement ? null : box]) scroller?.setAttribute('tabindex', '0');
  const link = h('a', {
    class: 'embed-link', target: '_blank', rel: 'noopener', href: fullPageUrl(location.href),
    title: tAttr('embed-full-page', 'title'),
  }, t('embed-full-page'));
  // A patch from the host changes the scene without a navigation: the address is written when used.
  const refresh = () => { link.href = fullPageUrl(href()); };
  for (const type of ['pointerenter', 'focus', 'click', 'auxclick', 'contextmenu']) link.addEventListener(type, refresh);
  layout.append(link);
  return { link };
}

/**
 * The Embed button and its status, for the slot beside "Copy link": copies the iframe snippet, or,
 * without a clipboard, shows it in a field to copy by hand.
 * @param {() => string} snippet the snippet for the current scene (after a URL flush)
 * @returns {HTMLElement[]}
 */
export function embedButton(snippet) {
  const status = h('span', { class: 'hint', role: 'status' });
  const field = h('input', { type: 'text', readOnly: true, class: 'embed-code', 'aria-label': t('embed-code'), hidden: true });
  const button = h('button', {
    type: 'button', id: 'copy-embed',
    title: tAttr('embed-button', 'title'),
    onclick: async () => {
      const text = snippet();
      field.value = text;
      try {
        await navigator.clipboard.writeText(text);
        field.hidden = true;
        status.textContent = t('embed-copied');
      } catch {
        field.hidden = false;
        field.select();
        status.textContent = t('embed-copy-by-hand');
      }
    },
  }, t('embed-button'));
  return [button, status, field];
}

/**
 * Answers the host page's messages: only those from window.parent (a sibling frame, a popup or the
 * page itself is ignored), and only when the page is in a frame. Each reply goes to the window that
 * asked, at its origin.
 * @param {Window} win
 * @param {(data: unknown) => Promise<object>|null} answer the reply, or null for a message that is not ours
 * @param {(origin: string) => string} targetOrigin the targetOrigin for a reply to a message from origin
 * @returns {boolean} whether it listens (false outside a frame)
 */
export function listenToHost(win, answer, targetOrigin) {
  if (win.parent === win) return false;
  win.addEventListener('message', (event) => {
    if (event.source === null || event.source !== win.parent) return;
    const source = /** @type {Window} */ (event.source);
    answer(event.data)?.then((reply) => source.postMessage(reply, targetOrigin(event.origin)));
  });
  return true;
}
