// The practice view's links: #practice opens it; #practice=<kind>&seed=<n> one exercise, so an
// instructor can hand the same exercise to a class. Read like every other door: never throws, and a
// bad kind or seed gives a message and a sane fallback (the first kind, a fresh seed).
import { SEED_MAX } from './random.js';
import { t } from '../i18n/i18n.js';

/**
 * Whether a hash belongs to the practice view.
 * @param {string} hash with or without '#'
 */
export function isPracticeHash(hash) {
  return /^#?practice(?:[=&]|$)/.test(hash);
}

/**
 * @param {string} hash a practice hash (isPracticeHash)
 * @param {string[]} kinds the kinds' ids, the first being the fallback
 * @returns {{kind: string, seed: number|null, messages: string[]}} seed null: draw a fresh one
 */
export function readPracticeHash(hash, kinds) {
  const text = hash.replace(/^#/, '');
  const messages = [];
  /** @type {Map<string, string>} */
  const params = new Map();
  for (const part of text.split('&')) {
    if (part === '') continue;
    const at = part.indexOf('=');
    let key = at < 0 ? part : part.slice(0, at);
    let value = at < 0 ? '' : part.slice(at + 1);
    try {
      key = decodeURIComponent(key);
      value = decodeURIComponent(value);
    } catch {
      messages.push(t('practice-link-unreadable'));
      continue;
    }
    if (key !== 'practice' && key !== 'seed') messages.push(t('practice-link-unknown', { key: key.slice(0, 40) }));
    else if (params.has(key)) messages.push(t('practice-link-twice', { key }));
    else params.set(key, value);
  }
  let kind = params.get('practice') ?? '';
  if (kind === '') kind = kinds[0];
  else if (!kinds.includes(kind)) {
    messages.push(t('practice-link-no-kind', { kind: kind.slice(0, 40), opened: kinds[0], kinds: kinds.join(', ') }));
    kind = kinds[0];
  }
  let seed = null;
  if (params.has('seed')) {
    const typed = /** @type {string} */ (params.get('seed')).trim(); // has('seed') just said so
    if (/^\d{1,6}$/.test(typed) && Number(typed) >= 1 && Number(typed) <= SEED_MAX) seed = Number(typed);
    else messages.push(t('practice-link-seed', { seed: typed.slice(0, 40), max: String(SEED_MAX) }));
  }
  return { kind, seed, messages };
}

/**
 * @param {string} kind
 * @param {number} seed
 * @returns {string} with the '#'
 */
export function practiceHash(kind, seed) {
  return `#practice=${kind}&seed=${seed}`;
}

/**
 * Each kind's step in the tour, by its preset: where Practice's exercises of that kind link back to
 * ("Back to the step"), and the tour's predictions' kinds link here ("Practise this").
 * @type {Readonly<Record<string, string>>}
 */
export const PRACTICE_STEPS = {
  'normal-matrix': 'rotate-scale-rotate',
  'which-picture': 'naive-normals',
  'light-pixel': 'lecture',
  highlight: 'high-shininess',
  inverse: 'rotate-scale-rotate',
};
