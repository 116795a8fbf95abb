// The page's light and dark themes. The theme is <html data-theme="light|dark">, set before
// the first paint by the inline script in index.html's <head>: ?theme=light|dark wins, then the reader's
// choice (localStorage 'phong-theme'), then the system's prefers-color-scheme; the colours are CSS
// variables (src/style.css). This module is the live part: the control beside the title, the URL's
// message for a bad ?theme, and following the system while the reader has not picked a theme.
import { t } from '../i18n/i18n.js';
import { h } from './dom.js';

/** @typedef {'light'|'dark'} Theme */
/** @typedef {Theme|'system'} ThemeChoice */

/** The reader's choice in localStorage (the inline script in index.html reads the same key). */
export const THEME_KEY = 'phong-theme';
/** @type {readonly Theme[]} */
export const THEMES = Object.freeze(['light', 'dark']);
const isTheme = (/** @type {unknown} */ value) => THEMES.includes(/** @type {Theme} */ (value));

/**
 * The URL's theme: ?theme=light or ?theme=dark, or nothing (the page's own choice) with a message
 * for any other value.
 * @param {string} search location.search
 * @param {Theme} shown the theme the page shows instead
 * @returns {{theme: Theme|null, messages: string[]}}
 */
export function readThemeQuery(search, shown) {
  const query = new URLSearchParams(search);
  if (!query.has('theme')) return { theme: null, messages: [] };
  const value = query.get('theme') ?? '';
  if (isTheme(value)) return { theme: /** @type {Theme} */ (value), messages: [] };
  return { theme: null, messages: [t('theme-unknown', { value: value.slice(0, 20), shown })] };
}

/**
 * The theme to show, in the inline script's order: the URL's, the reader's stored choice, the system's.
 * @param {{query: Theme|null, stored: string|null, systemLight: boolean}} sources
 * @returns {Theme}
 */
export function resolveTheme({ query, stored, systemLight }) {
  if (query) return query;
  if (isTheme(stored)) return /** @type {Theme} */ (stored);
  return systemLight ? 'light' : 'dark';
}

/**
 * The theme on the page now.
 * @param {HTMLElement} [root] the element with data-theme
 * @returns {Theme}
 */
export function currentTheme(root = document.documentElement) {
  return root.dataset.theme === 'light' ? 'light' : 'dark';
}

/**
 * localStorage's value, or null where it is refused (a sandboxed frame, a browser setting).
 * @param {Storage|null|undefined} storage
 */
const read = (storage) => { try { return storage?.getItem(THEME_KEY) ?? null; } catch { return null; } };
/** @type {(storage: Storage|null|undefined, choice: string) => void} */
const write = (storage, choice) => {
  try {
    if (choice === 'system') storage?.removeItem(THEME_KEY);
    else storage?.setItem(THEME_KEY, choice);
  } catch {
    // refused: the choice holds for this page only
  }
};

/**
 * The Theme menu (System, Light, Dark) in `box`. Picking stores the choice (System clears it) and shows it;
 * under System the page follows the system's setting as it changes. The URL's ?theme shows first, unstored.
 * @param {HTMLElement} box where the control goes (beside the Explore and Practice links)
 * @param {{root: HTMLElement, search: string, storage: Storage|null, media: MediaQueryList, onChange: (theme: Theme) => void}} options
 *   `media` is matchMedia('(prefers-color-scheme: light)'); `onChange` is called after each change of the theme
 * @returns {{select: HTMLSelectElement, choice(): ThemeChoice, messages: string[]}} `messages`: the URL's, for the page's messages
 */
export function createThemeControl(box, { root, search, storage, media, onChange }) {
  const { theme: query, messages } = readThemeQuery(search, currentTheme(root));
  const stored = read(storage);
  /** @type {ThemeChoice} */
  let choice = query ?? (isTheme(stored) ? /** @type {Theme} */ (stored) : 'system');
  const show = () => {
    const theme = choice === 'system' ? resolveTheme({ query: null, stored: null, systemLight: media.matches }) : choice;
    if (root.dataset.theme === theme) return;
    root.dataset.theme = theme;
    onChange(theme);
  };
  const select = h('select', {
    id: 'theme',
    title: t('theme-menu-title'),
    onchange: () => {
      choice = /** @type {ThemeChoice} */ (select.value);
      write(storage, choice);
      show();
    },
  }, ...['system', 'light', 'dark'].map((value) => h('option', { value }, t(`theme-${value}`))));
  select.value = choice;
  // The inline script in index.html has set the theme before the first paint; without it, set it now.
  if (!isTheme(root.dataset.theme)) root.dataset.theme = resolveTheme({ query, stored, systemLight: media.matches });
  box.replaceChildren(h('label', { for: 'theme' }, t('theme-label')), select);
  media.addEventListener('change', () => { if (choice === 'system') show(); });
  return { select, choice: () => choice, messages };
}
