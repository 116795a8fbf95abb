// Small matrices for the practice exercises (the normal-matrix and inverse kinds): arrays of rows, as
// the page shows them and as JSON keeps them; typed cells read into one with a message per bad cell.
import { parseNumbers } from './parse.js';
import { exact } from './format.js';
import { t } from '../i18n/i18n.js';

/** @typedef {number[][]} Matrix row by row */
/** @typedef {'x'|'y'|'z'} Axis */

/** The values sin and cos take at the drawn angles, so that cos 90° is 0 and not 6e-17. */
const EXACT_TRIG = [0, 1 / 2, Math.SQRT1_2, Math.sqrt(3) / 2, 1];

/**
 * @param {number} size
 * @returns {Matrix} the identity
 */
export function identity(size) {
  return Array.from({ length: size }, (_, i) => Array.from({ length: size }, (_, j) => (i === j ? 1 : 0)));
}

/**
 * @param {Matrix} a
 * @param {Matrix} b
 * @returns {Matrix} a·b
 */
export function multiply(a, b) {
  return a.map((row) => b[0].map((_, j) => clean(row.reduce((sum, x, k) => sum + x * b[k][j], 0))));
}

/**
 * @param {Matrix} a
 * @returns {Matrix} aᵀ
 */
export function transpose(a) {
  return a[0].map((_, j) => a.map((row) => row[j]));
}

/**
 * @param {Matrix} a
 * @param {number} k
 * @returns {Matrix} k·a
 */
export function scaled(a, k) {
  return a.map((row) => row.map((x) => clean(k * x)));
}

/**
 * @param {number[]} d the diagonal
 * @returns {Matrix}
 */
export function diagonal(d) {
  return d.map((x, i) => d.map((_, j) => (i === j ? x : 0)));
}

/**
 * The rotation by degrees about a coordinate axis (column vectors, right-handed: R_z(90°) turns x into y).
 * @param {Axis} axis
 * @param {number} degrees
 * @param {number} [size] 3, or 4 for the homogeneous form
 * @returns {Matrix}
 */
export function rotation(axis, degrees, size = 3) {
  const c = snap(Math.cos(degrees * Math.PI / 180));
  const s = snap(Math.sin(degrees * Math.PI / 180));
  const r = identity(size);
  const [i, j] = axis === 'x' ? [1, 2] : axis === 'y' ? [2, 0] : [0, 1];
  r[i][i] = c; r[i][j] = clean(-s);
  r[j][i] = s; r[j][j] = c;
  return r;
}

/**
 * @param {Matrix} a
 * @returns {string[][]} display strings, as a MatrixBlock's rows
 */
export function display(a) {
  return a.map((row) => row.map(exact));
}

/**
 * The largest difference between two matrices of the same shape.
 * @param {Matrix} a
 * @param {Matrix} b
 */
export function distance(a, b) {
  let d = 0;
  a.forEach((row, i) => row.forEach((x, j) => { d = Math.max(d, Math.abs(x - b[i][j])); }));
  return d;
}

/**
 * Reads a typed size×size matrix. A missing cell (a short row, a missing row) reads as empty, so
 * its message names it ("Row 2, column 3 is empty"); never throws, whatever `cells` is.
 * @param {unknown} cells rows of strings
 * @param {number} size
 * @returns {{values: Matrix, texts: string[][], errors?: undefined}|{values?: undefined, texts?: undefined, errors: string[]}}
 *   texts: the cells as typed (trimmed), for the messages
 */
export function readCells(cells, size) {
  if (!Array.isArray(cells)) return { errors: [t('practice-cells-none', { count: size * size })] };
  /** @type {string[]} */
  const errors = [];
  /** @type {string[]} */
  const texts = [];
  /** @type {string[]} */
  const names = [];
  for (let r = 0; r < size; r++) {
    const row = cells[r];
    if (row != null && !Array.isArray(row)) {
      errors.push(t('practice-cells-not-a-row', { row: r + 1, size }));
      continue;
    }
    if (row && row.length > size) errors.push(t('practice-cells-long-row', { row: r + 1, count: row.length, size }));
    for (let c = 0; c < size; c++) {
      const cell = row?.[c];
      texts.push(typeof cell === 'string' || typeof cell === 'number' ? String(cell) : '');
      names.push(cellName(r, c));
    }
  }
  if (cells.length > size) errors.push(t('practice-cells-rows', { count: cells.length, size }));
  const parsed = parseNumbers(texts, names);
  if (parsed.errors) errors.unshift(...parsed.errors);
  if (errors.length > 0) return { errors };
  const rows = (/** @type {any[]} */ list) => Array.from({ length: size }, (_, r) => list.slice(r * size, r * size + size));
  // No errors, so parseNumbers() gave the values.
  return { values: rows(/** @type {number[]} */ (parsed.values)), texts: rows(texts.map((t) => t.trim())) };
}

/**
 * The verdict for an answer that could not be read.
 * @param {string[]} errors
 * @returns {import('./exercise.js').Verdict}
 */
export function unreadable(errors) {
  return { right: false, message: t('practice-unreadable', { count: errors.length }), errors };
}

/**
 * "row 2, column 3"
 * @param {number} i
 * @param {number} j
 */
export const cellName = (i, j) => t('practice-cell', { row: i + 1, column: j + 1 });

/**
 * @param {number} x
 * @returns {number} x, or 0 where it is rounding's residue
 */
export function clean(x) {
  return Math.abs(x) < 1e-12 ? 0 : x;
}

/** @param {number} x */
function snap(x) {
  for (const v of EXACT_TRIG) if (Math.abs(Math.abs(x) - v) < 1e-9) return v === 0 ? 0 : Math.sign(x) * v;
  return x;
}


/**
 * @param {number} d
 * @returns {string} '−60°'
 */
export const degreesName = (d) => `${exact(d)}°`;
