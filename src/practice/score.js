// The session's score: which exercises were tried, which answered right and on which try. Kept in
// sessionStorage by the page (nothing leaves the browser); DOM-free, so node tests drive it.
import { t } from '../i18n/i18n.js';

/**
 * One exercise's record.
 * @typedef {object} Attempt
 * @property {number} tries checked answers (malformed ones do not count)
 * @property {boolean} right answered right (before the answer was shown)
 * @property {boolean} shown the answer was shown before a right answer
 *
 * @typedef {Record<string, Attempt>} Score keyed by `${kind}&${seed}`
 */

/** @param {string} kind @param {number} seed */
export const exerciseId = (kind, seed) => `${kind}&${seed}`;

/**
 * A checked answer (a verdict without errors), recorded once an exercise is right or shown: an
 * exercise is scored by what happened before then.
 * @param {Score} score
 * @param {string} id
 * @param {boolean} right
 * @returns {Score} a new score
 */
export function recordCheck(score, id, right) {
  const before = score[id] ?? { tries: 0, right: false, shown: false };
  if (before.right || before.shown) return score;
  return { ...score, [id]: { tries: before.tries + 1, right, shown: false } };
}

/**
 * The answer was shown: the exercise counts as tried and, unless it was already right, not right.
 * @param {Score} score
 * @param {string} id
 * @returns {Score}
 */
export function recordShown(score, id) {
  const before = score[id] ?? { tries: 0, right: false, shown: false };
  if (before.right || before.shown) return score;
  return { ...score, [id]: { ...before, shown: true } };
}

/**
 * @param {Score} score
 * @returns {{tried: number, right: number, firstTry: number}}
 */
export function summary(score) {
  const attempts = Object.values(score);
  return {
    tried: attempts.filter((a) => a.tries > 0 || a.shown).length,
    right: attempts.filter((a) => a.right).length,
    firstTry: attempts.filter((a) => a.right && a.tries === 1).length,
  };
}

/**
 * A stored score read back: anything that is not a score's shape is dropped (storage is a door too).
 * @param {string|null} text
 * @returns {Score}
 */
export function readScore(text) {
  /** @type {Score} */
  const score = {};
  let data;
  try {
    data = JSON.parse(text ?? '{}');
  } catch {
    return score;
  }
  if (!data || typeof data !== 'object' || Array.isArray(data)) return score;
  for (const [id, a] of Object.entries(data)) {
    if (/^[a-z-]{1,40}&\d{1,6}$/.test(id) && a && Number.isInteger(a.tries) && a.tries >= 0 && a.tries < 1e6 &&
      typeof a.right === 'boolean' && typeof a.shown === 'boolean') {
      score[id] = { tries: a.tries, right: a.right, shown: a.shown };
    }
  }
  return score;
}

/**
 * The score in words.
 * @param {{tried: number, right: number, firstTry: number}} s
 */
export function scoreText({ tried, right, firstTry }) {
  if (tried === 0) return t('practice-score-none');
  return t('practice-score', { right, tried, firstTry });
}
