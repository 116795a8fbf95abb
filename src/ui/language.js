// The page's language, picked when it opens, and the Language menu beside the Theme menu. The order:
// ?lang= (a language, or a test locale: long, double, rtl), then the reader's choice in the menu
// (localStorage), then the browser's languages. Picking another language stores it and opens the page
// again at the same address: every panel is built in its language from the start, and the scene, the
// tour's step and Practice's exercise are in the address, so nothing of the reader's place is lost. The
// markup's own words (index.html) name their messages with data-l10n-id; localize() fills them.
import { LANGUAGES, LANGUAGE_KEY, TEST_LOCALES, attributesOf, direction, hasValue, language, languageTag, pickLanguage, setLanguage, t, tAttr } from '../i18n/i18n.js';
import { h } from './dom.js';

/** @param {Storage|null|undefined} storage */
const read = (storage) => { try { return storage?.getItem(LANGUAGE_KEY) ?? null; } catch { return null; } };

/**
 * Picks and sets the page's language, and sets <html lang dir>. Call before anything builds text.
 * @param {{search: string, storage: Storage|null, browser: readonly string[], root?: HTMLElement}} sources
 * @returns {string[]} messages for the page (an unknown ?lang=)
 */
export function startLanguage({ search, storage, browser, root = document.documentElement }) {
  const { code, messages } = pickLanguage({ query: new URLSearchParams(search).get('lang'), stored: read(storage), browser });
  setLanguage(code);
  root.lang = languageTag();
  root.dir = direction();
  return messages;
}

/**
 * Fills every element under `root` that names a message (data-l10n-id): its text from the message's
 * value (when it has one) and an attribute from each of the message's attributes (aria-label, title…).
 * @param {ParentNode} root
 */
export function localize(root) {
  for (const el of root.querySelectorAll('[data-l10n-id]')) {
    const id = /** @type {string} */ (el.getAttribute('data-l10n-id'));
    if (hasValue(id)) el.textContent = t(id);
    for (const name of attributesOf(id)) el.setAttribute(name, tAttr(id, name));
  }
}

/**
 * The Language menu in `box`: the page's languages, each in its own name, and the test locale when ?lang=
 * asked for one. Picking stores the choice and opens the page again without ?lang=.
 * @param {HTMLElement} box
 * @param {{storage: Storage|null, reload: (search: string) => void, search: string}} options
 * @returns {HTMLSelectElement}
 */
export function createLanguageMenu(box, { storage, reload, search }) {
  const codes = [...LANGUAGES.map((l) => [l.code, l.name])];
  if (TEST_LOCALES.includes(/** @type {any} */ (language()))) codes.push([language(), `${language()} (test)`]);
  const select = h('select', {
    id: 'language',
    title: t('language-menu-title'),
    onchange: () => {
      try { storage?.setItem(LANGUAGE_KEY, select.value); } catch { /* refused: the address says it instead */ }
      const query = new URLSearchParams(search);
      query.delete('lang');
      // Stored: the page opens in it. Where storage is refused, the address carries it.
      if (read(storage) !== select.value) query.set('lang', select.value);
      const rest = query.toString();
      reload(rest ? `?${rest}` : '');
    },
  }, ...codes.map(([value, name]) => h('option', { value, lang: LANGUAGES.some((l) => l.code === value) ? value : null }, name)));
  select.value = language();
  box.replaceChildren(h('label', { for: 'language' }, t('language-label')), select);
  return select;
}

/**
 * An address without ?lang=: what the page hands on as a link (Copy link, the QR code, a picture's link, an
 * exercise's, the embed snippet), so it opens in each reader's own language.
 * @param {string} href
 * @returns {string}
 */
export function withoutLanguage(href) {
  const url = new URL(href);
  if (!url.searchParams.has('lang')) return href;
  url.searchParams.delete('lang');
  return url.href;
}
