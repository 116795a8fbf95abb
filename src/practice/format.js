// Numbers as a lecture writes them: 2, −1, 1/2, −√2/2, 1/3; anything else to 3 decimals. The exercises
// are built from integer-friendly numbers, so what the page prints is exact. Decimals are written with
// the reader's decimal separator (0,25 in German); fractions and roots are the same in every language.
import { decimalSeparator } from '../i18n/i18n.js';

const MINUS = '\u2212';
const EPSILON = 1e-9;

/**
 * @param {number} x
 * @returns {string} e.g. '1/2', '−√2/2', '3', '0.125' (never '-0')
 */
export function exact(x) {
  if (!Number.isFinite(x)) return String(x);
  const sign = x < 0 ? MINUS : '';
  const a = Math.abs(x);
  if (a < EPSILON) return '0';
  /** @type {(value: number, root: number) => string|null} */
  const fraction = (value, root) => {
    for (let q = 1; q <= 16; q++) {
      const p = Math.round(value * q);
      if (p !== 0 && Math.abs(value - p / q) < EPSILON) {
        const top = root ? `${p === 1 ? '' : p}√${root}` : String(p);
        return q === 1 ? top : `${top}/${q}`;
      }
    }
    return null;
  };
  const plain = fraction(a, 0) ?? fraction(a / Math.SQRT2, 2) ?? fraction(a / Math.sqrt(3), 3) ?? localized(String(Number(a.toFixed(3))));
  return plain === '0' ? '0' : sign + plain; // −0.0004 prints as 0, not −0
}

/**
 * A number for a sentence: 3 decimals at most, the printed minus.
 * @param {number} x
 * @param {number} [digits]
 */
export function decimal(x, digits = 3) {
  const text = String(Number(x.toFixed(digits)));
  return text === '-0' ? '0' : localized(text).replace('-', MINUS);
}

/** @param {string} text a number as JavaScript writes it @returns {string} with the locale's decimal separator */
const localized = (text) => (decimalSeparator() === '.' ? text : text.replace('.', decimalSeparator()));

/**
 * Numbers written as a list, '(2, −3, 1)': where a number has a decimal comma the list is separated by
 * semicolons, '(0,48; 0,36; 0,8)', as German and Spanish write it.
 * @param {string[]} numbers display strings (exact(), decimal())
 */
export function numberList(numbers) {
  return numbers.join(numbers.some((n) => n.includes(',')) ? '; ' : ', ');
}
