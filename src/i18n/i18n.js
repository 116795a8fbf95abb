// The page's words in the reader's language. Every string the page shows or announces is a message in
// src/locales/<language>/<area>.ftl (Project Fluent syntax: https://projectfluent.org/fluent/guide/),
// looked up by its id with t(id, args); numbers are formatted and read in the language's locale. A
// message missing from a language falls back to English, never to a blank; one missing from English
// too shows its id, which tests/unit/messages.test.js makes impossible to ship.
//
// The language is picked once, when the page opens (src/ui/language.js): ?lang=, else the reader's
// choice in the menu (localStorage), else the browser's languages (@fluent/langneg). A link never
// carries it. Three test locales, after PhET's stringTest, check layouts before a translator arrives:
// ?lang=long (every string half as long again), ?lang=double (every string twice) and ?lang=rtl (every
// string right to left, on a right-to-left page). DOM-free: node's tests load it.
import { FluentBundle, FluentResource } from '@fluent/bundle';
import { negotiateLanguages } from '@fluent/langneg';
import { SOURCES } from './catalog.js';

/** @typedef {Record<string, string|number>} Args a message's arguments */
/** @typedef {{code: string, name: string}} Language */

/** The page's languages, each named in itself (the menu's options). */
export const LANGUAGES = /** @type {readonly Language[]} */ (Object.freeze([
  { code: 'en', name: 'English' },
  { code: 'de', name: 'Deutsch' },
  { code: 'es', name: 'Español' },
]));
/** The test locales: English, transformed; only ?lang= picks them. */
export const TEST_LOCALES = Object.freeze(/** @type {const} */ (['long', 'double', 'rtl']));
/** The source language, and every message's fallback. */
export const SOURCE = 'en';
/** The reader's choice in localStorage. */
export const LANGUAGE_KEY = 'phong-language';

const isLanguage = (/** @type {unknown} */ code) => LANGUAGES.some((language) => language.code === code);
const isTestLocale = (/** @type {unknown} */ code) => TEST_LOCALES.includes(/** @type {any} */ (code));

/**
 * A bundle of one language's messages. Isolation marks around placeables are off: every language here is
 * written left to right, and the marks would sit inside every copied message and every test's expected text.
 * @param {string} code
 */
function bundleOf(code) {
  const bundle = new FluentBundle(code, { useIsolating: false });
  const errors = bundle.addResource(new FluentResource(sources[code] ?? ''));
  if (errors.length > 0) console.warn(`Messages (${code}): ${errors.map(String).join('; ')}`);
  return bundle;
}

/** @type {Record<string, string>} language → its messages' text */
let sources = SOURCES;
/** @type {Map<string, FluentBundle>} */
const bundles = new Map();

/**
 * Other messages in place of the files' (the tests' fallback check); useSources(SOURCES) puts them back.
 * @param {Record<string, string>} replacement language → Fluent text
 */
export function useSources(replacement) {
  sources = replacement;
  bundles.clear();
}
const bundle = (/** @type {string} */ code) => {
  let found = bundles.get(code);
  if (!found) bundles.set(code, found = bundleOf(code));
  return found;
};

/** Words that pad the long test locale's strings. */
const FILLER = 'lorem ipsum dolor sit amet consectetur adipiscing elit sed do eiusmod tempor incididunt ut labore';

/**
 * A test locale's version of an English string.
 * @param {string} code 'long', 'double' or 'rtl'
 * @param {string} text
 */
export function pseudo(code, text) {
  if (text.trim() === '') return text;
  if (code === 'double') return `${text} ${text}`;
  if (code === 'rtl') return `\u202B${text}\u202C`;
  let extra = '';
  while (extra.length < Math.ceil(text.length / 2)) extra += (extra ? ' ' : '') + FILLER;
  return `${text} ${extra.slice(0, Math.ceil(text.length / 2)).trimEnd()}`;
}

/** @type {{code: string, messages: string, numbers: string}} the page's language, its messages' and its numbers' locale */
let current = { code: SOURCE, messages: SOURCE, numbers: SOURCE };

/**
 * Sets the page's language: one of LANGUAGES' codes or a test locale; anything else is English.
 * @param {string} code
 * @returns {string} the code set
 */
export function setLanguage(code) {
  if (isLanguage(code)) current = { code, messages: code, numbers: code };
  else if (isTestLocale(code)) current = { code, messages: SOURCE, numbers: SOURCE };
  else current = { code: SOURCE, messages: SOURCE, numbers: SOURCE };
  return current.code;
}

/** The page's language: a code of LANGUAGES or a test locale. */
export const language = () => current.code;
/** The BCP 47 tag for <html lang> and Intl. */
export const languageTag = () => current.messages;
/** The page's direction, for <html dir>. */
export const direction = () => (current.code === 'rtl' ? 'rtl' : 'ltr');

/**
 * Whether a message exists in a language (the tests' check).
 * @param {string} id
 * @param {string} [code]
 */
export const hasMessage = (id, code = current.messages) => bundle(code).hasMessage(id);

/**
 * The message's value or attribute, formatted; the English one where this language lacks it.
 * @param {string} id
 * @param {Args} [args]
 * @param {string} [attribute] an attribute's name (a message's `.name = …` line)
 * @returns {string|null} null if no language has it
 */
function format(id, args, attribute) {
  for (const code of current.messages === SOURCE ? [SOURCE] : [current.messages, SOURCE]) {
    const found = bundle(code).getMessage(id);
    const pattern = attribute ? found?.attributes[attribute] : found?.value;
    if (!pattern) continue;
    /** @type {Error[]} */
    const errors = [];
    const text = bundle(code).formatPattern(pattern, args, errors);
    if (errors.length === 0 || code === SOURCE) return text;
  }
  return null;
}

/**
 * The names of a message's attributes (the `.name = …` lines), for markup that names a message.
 * @param {string} id
 * @returns {string[]}
 */
export function attributesOf(id) {
  const found = messageOf(id);
  return found ? Object.keys(found.attributes) : [];
}

/** @param {string} id the message in the page's language, else in English */
const messageOf = (id) => bundle(current.messages).getMessage(id) ?? bundle(SOURCE).getMessage(id);
/** Whether a message has a value (a line after `id =`), not only attributes. */
export const hasValue = (/** @type {string} */ id) => Boolean(messageOf(id)?.value);

/**
 * A message, in the page's language, with its arguments.
 * @param {string} id e.g. 'theme-label'
 * @param {Args} [args] e.g. { count: 3 }; numbers are formatted in the locale
 * @returns {string} the English message where the language lacks it; the id where English does too
 */
export function t(id, args) {
  const text = format(id, args) ?? id;
  return isTestLocale(current.code) ? pseudo(current.code, text) : text;
}

/**
 * One attribute of a message (`id` then `.attribute = …` in the file): a control's title or aria-label
 * beside its text.
 * @param {string} id
 * @param {string} attribute
 * @param {Args} [args]
 */
export function tAttr(id, attribute, args) {
  const text = format(id, args, attribute) ?? `${id}.${attribute}`;
  return isTestLocale(current.code) ? pseudo(current.code, text) : text;
}

/**
 * A message whose placeables are nodes (a formula, a link, a key): the message's text in pieces, each
 * string or node, to append in order. Every `{ $name }` whose argument is a Node is that node.
 * @param {string} id
 * @param {Record<string, string|number|Node>} args
 * @returns {(string|Node)[]}
 */
export function tNodes(id, args) {
  /** @type {Args} */
  const marked = {};
  /** @type {Node[]} */
  const nodes = [];
  for (const [name, value] of Object.entries(args)) {
    if (typeof value === 'object') {
      marked[name] = `\u0001${nodes.length}\u0001`;
      nodes.push(value);
    } else {
      marked[name] = value;
    }
  }
  // A node the message names twice (or the doubled test locale repeats) is cloned: a node has one place.
  const placed = new Set();
  const node = (/** @type {string} */ index) => {
    const found = nodes[Number(index)];
    if (!placed.has(found)) { placed.add(found); return found; }
    return found.cloneNode(true);
  };
  return t(id, marked).split('\u0001').map((piece, i) => (i % 2 === 1 ? node(piece) : piece)).filter((piece) => piece !== '');
}

/** @type {Map<string, Intl.NumberFormat>} */
const formats = new Map();

/**
 * A number as the reader reads it: the locale's decimal separator, `digits` decimals, no grouping, the
 * printed minus (U+2212). Links and files never use this: they stay locale-free.
 * @param {number} x
 * @param {number} [digits] decimals, fixed
 * @returns {string} e.g. '0,250' in German; never '−0'
 */
export function formatNumber(x, digits = 3) {
  if (!Number.isFinite(x)) return String(x);
  const key = `${current.numbers}:${digits}`;
  let f = formats.get(key);
  if (!f) {
    f = new Intl.NumberFormat(current.numbers, { minimumFractionDigits: digits, maximumFractionDigits: digits, useGrouping: false });
    formats.set(key, f);
  }
  const text = f.format(x + 0).replace('-', '\u2212');
  return /^\u2212[0.,]*$/.test(text) ? text.slice(1) : text;
}

/** The locale's decimal separator: '.' or ','. */
export function decimalSeparator() {
  return new Intl.NumberFormat(current.numbers).formatToParts(0.5).find((part) => part.type === 'decimal')?.value ?? '.';
}

/**
 * A typed decimal, in the reader's locale or as a link writes it: '0,25' and '0.25' are both ¼ in a comma
 * locale; the printed minus and the en dash read as a minus. A comma never groups digits here.
 * @param {string} text
 * @returns {number} NaN if it is not a number
 */
export function parseDecimal(text) {
  let typed = String(text).trim().replace(/[\u2212\u2013]/g, '-');
  if (decimalSeparator() === ',') typed = typed.replace(/^([+-]?\d*),(\d+(?:[eE][+-]?\d+)?)$/, '$1.$2');
  return /^[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?$/.test(typed) ? Number(typed) : NaN;
}

/**
 * The language to show: ?lang= (a language or a test locale), else the reader's stored choice, else the
 * best match of the browser's languages, else English.
 * @param {{query?: string|null, stored?: string|null, browser?: readonly string[]}} sources
 * @returns {{code: string, messages: string[]}} `messages`: what the URL asked that the page cannot show
 */
export function pickLanguage({ query = null, stored = null, browser = [] }) {
  if (query && (isLanguage(query) || isTestLocale(query))) return { code: query, messages: [] };
  /** @type {string[]} */
  const messages = [];
  const negotiated = () => negotiateLanguages([...browser], LANGUAGES.map((l) => l.code), { strategy: 'lookup', defaultLocale: SOURCE })[0];
  const fallback = isLanguage(stored) ? /** @type {string} */ (stored) : negotiated() ?? SOURCE;
  if (query) {
    setLanguage(fallback);
    messages.push(t('language-unknown', { asked: query.slice(0, 20), shown: LANGUAGES.find((l) => l.code === fallback)?.name ?? fallback }));
  }
  return { code: fallback, messages };
}
