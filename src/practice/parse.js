// Typed answers, read as a student writes them: integers, decimals (0.25, .5), exponents (1e-3),
// fractions (1/2, -3/4, 0.5/2), square roots (√2, sqrt(2), √2/2, 1/√3, 2√3) and the minus sign
// as typed or as printed (- or −). Never throws: a malformed answer gives a message that says what
// was expected, and the checker never sees it.

/** A decimal number, unsigned: 2, 2.5, .5, 5., 1e-3. */
const NUMBER = String.raw`(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?`;
/** [k]√r, [k]sqrt(r), [k]sqrt r or a plain number k. */
const FACTOR = String.raw`(${NUMBER})?\s*(?:(?:√|sqrt)\s*(?:\(\s*(${NUMBER})\s*\)|(${NUMBER})))?`;
const FORM = new RegExp(String.raw`^([+-]?)\s*${FACTOR}\s*(?:/\s*${FACTOR})?$`, 'i');

/** What a number may look like, for the messages. */
export const NUMBER_FORMS = 'a decimal such as 0.25, a fraction such as 1/4, or a root such as √2/2';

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
export function parseNumber(text, what = 'the answer') {
  const typed = String(text ?? '').trim();
  if (typed === '') return { error: `${capital(what)} is empty: type ${NUMBER_FORMS}.` };
  const shown = typed.length > 24 ? `${typed.slice(0, 24)}…` : typed;
  // The printed minus (U+2212) and the en dash read as a minus; a comma as a decimal point only when it is the only separator.
  const normal = typed.replace(/[\u2212\u2013]/g, '-').replace(/^([+-]?\d*),(\d+)$/, '$1.$2');
  const match = FORM.exec(normal);
  const top = match && factor(match[2], match[3], match[4]);
  if (!match || top === null || (match[5] === undefined && match[6] === undefined && match[7] === undefined && /\/\s*$/.test(normal))) {
    return { error: `${capital(what)}: "${shown}" is not a number; type ${NUMBER_FORMS}.` };
  }
  const bottom = factor(match[5], match[6], match[7]);
  if (/\//.test(normal) && bottom === null) return { error: `${capital(what)}: "${shown}" is not a number; type ${NUMBER_FORMS}.` };
  if (bottom === 0) return { error: `${capital(what)}: "${shown}" divides by zero.` };
  const value = (match[1] === '-' ? -1 : 1) * top / (bottom ?? 1);
  if (!Number.isFinite(value) || !Number.isFinite(top)) return { error: `${capital(what)}: "${shown}" is too large to be an answer here.` };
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
