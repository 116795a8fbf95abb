// Typed answers, read as a student writes them: integers, decimals (0.25, .5), exponents (1e-3),
// fractions (1/2, -3/4, 0.5/2), square roots (√2, sqrt(2), √2/2, 1/√3, 2√3) and the minus sign
// as typed or as printed (- or −). Never throws: a malformed answer gives a message that says what
// was expected, and the checker never sees it. A decimal comma reads as a decimal point (0,25) where it is
// the only separator, and anywhere in a number in a comma locale (German, Spanish: 0,5/2); the messages
// show the forms as the reader writes them.
import { decimalSeparator, formatNumber, t } from '../i18n/i18n.js';

/** A decimal number, unsigned: 2, 2.5, .5, 5., 1e-3. */
const NUMBER = String.raw`(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?`;
/** [k]√r, [k]sqrt(r), [k]sqrt r or a plain number k. */
const FACTOR = String.raw`(${NUMBER})?\s*(?:(?:√|sqrt)\s*(?:\(\s*(${NUMBER})\s*\)|(${NUMBER})))?`;
const FORM = new RegExp(String.raw`^([+-]?)\s*${FACTOR}\s*(?:/\s*${FACTOR})?$`, 'i');

/** What a number may look like, for the messages: '0.25' in English, '0,25' in German. */
export const numberForms = () => t('practice-number-forms', { decimal: formatNumber(0.25, 2) });

/**
 * @param {string|undefined} k the factor's number, if any
 * @param {string|undefined} root1 the root's argument in parentheses
 * @param {string|undefined} root2 the root's argument without
 * @returns {number|null} null if the factor is empty
 */
function factor(k, root1, root2) {
  const root = root1 ?? root2;
  if (k === undefined && root === undefined) return null;
  return (k === undefined ? 1 : Number(k)) * (root === undefined ? 1 : Math.sqrt(Number(root)));
}

/**
 * One typed number.
 * @param {string} text
 * @param {string} [what] what the number is, for the message ("row 1, column 2"); 'the answer' if omitted
 * @returns {{value: number, error?: undefined}|{value?: undefined, error: string}}
 */
export function parseNumber(text, what = t('practice-parse-answer')) {
  const typed = String(text ?? '').trim();
  const name = capital(what);
  if (typed === '') return { error: t('practice-parse-empty', { what: name, forms: numberForms() }) };
  const shown = typed.length > 24 ? `${typed.slice(0, 24)}…` : typed;
  // The printed minus (U+2212) and the en dash read as a minus; a comma as a decimal point when it is the
  // only separator, and between digits anywhere in a comma locale (0,5/2, 1,5√2).
  let normal = typed.replace(/[\u2212\u2013]/g, '-').replace(/^([+-]?\d*),(\d+)$/, '$1.$2');
  if (decimalSeparator() === ',') normal = normal.replace(/(\d*),(\d+)/g, '$1.$2');
  const match = FORM.exec(normal);
  const top = match && factor(match[2], match[3], match[4]);
  const notANumber = () => ({ error: t('practice-parse-not-a-number', { what: name, typed: shown, forms: numberForms() }) });
  if (!match || top === null || (match[5] === undefined && match[6] === undefined && match[7] === undefined && /\/\s*$/.test(normal))) {
    return notANumber();
  }
  const bottom = factor(match[5], match[6], match[7]);
  if (/\//.test(normal) && bottom === null) return notANumber();
  if (bottom === 0) return { error: t('practice-parse-zero', { what: name, typed: shown }) };
  const value = (match[1] === '-' ? -1 : 1) * top / (bottom ?? 1);
  if (!Number.isFinite(value) || !Number.isFinite(top)) return { error: t('practice-parse-too-large', { what: name, typed: shown }) };
  return { value: Object.is(value, -0) ? 0 : value };
}

/**
 * Several typed numbers, each named for its message (a matrix's cells, a colour's channels).
 * @param {string[]} texts
 * @param {string[]} names one per text, e.g. 'row 2, column 3'
 * @returns {{values: number[], errors?: undefined}|{values?: undefined, errors: string[]}}
 */
export function parseNumbers(texts, names) {
  /** @type {string[]} */
  const errors = [];
  const values = texts.map((text, i) => {
    const result = parseNumber(text, names[i]);
    if (result.error) errors.push(result.error);
    return result.value ?? NaN;
  });
  return errors.length > 0 ? { errors } : { values };
}

/** @param {string} text */
const capital = (text) => text.charAt(0).toUpperCase() + text.slice(1);
