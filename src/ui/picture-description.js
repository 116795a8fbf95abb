// The picture told to a reader who cannot see it: the canvas' accessible description, kept current, and
// a polite live region that says what a change did once the change has settled (src/reference/describe.js
// has the facts, describe-text.js the words). A drag or a held key changes the state every frame; only
// the state the page comes to rest on is described: after QUIET_MS without a new state, and not while a
// pointer is down. The timer is passed in, so tests drive it; the page's is setTimeout.
import { changeSentences, describeSentences } from './describe-text.js';
import { t } from '../i18n/i18n.js';

/** How long the state must stay the same before it is described. */
export const QUIET_MS = 600;

/**
 * @typedef {import('../scene/state.js').State} State
 * @typedef {import('../reference/describe.js').Facts} Facts
 *
 * @typedef {object} PictureDescriptionOptions
 * @property {{textContent: string|null, dataset?: Record<string, string|undefined>}} description the element the
 *   canvas' aria-describedby names; its data-described counts the descriptions (tests wait for it)
 * @property {{textContent: string|null, dataset: Record<string, string|undefined>}} region the live region
 * @property {(state: State, labels: [string, string]|null|undefined) => Facts} describe the facts of the
 *   picture drawn of the state, with the split's labels as shown (undefined: the state's own)
 * @property {(callback: () => void, ms: number) => () => void} schedule runs callback after ms; returns a cancel
 */

/** @param {PictureDescriptionOptions} options */
export function createPictureDescription({ description, region, describe, schedule }) {
  /** @type {Facts|null} */
  let described = null;
  let describedKey = '';
  /** @type {State|null} */
  let pending = null;
  /** @type {[string, string]|null|undefined} */
  let pendingLabels;
  let pendingKey = '';
  /** @type {(() => void)|null} */
  let cancel = null;
  let held = false;
  const stats = { descriptions: 0, announcements: 0 };

  const describeNow = () => {
    cancel = null;
    if (!pending) return;
    if (held) { // described when the pointer lets go; 'held' says the quiet time passed meanwhile (tests wait for it)
      region.dataset.pending = 'held';
      return;
    }
    const state = pending;
    const labels = pendingLabels;
    pending = null;
    delete region.dataset.pending;
    /** @type {Facts} */
    let facts;
    try {
      facts = describe(state, labels);
    } catch {
      // The picture still stands; its description says it has none rather than an old one.
      description.textContent = t('describe-failed');
      described = null;
      describedKey = '';
      return;
    }
    stats.descriptions++;
    description.textContent = describeSentences(facts).join(' ');
    if (description.dataset) description.dataset.described = String(stats.descriptions);
    const changes = described ? changeSentences(described, facts) : [];
    described = facts;
    describedKey = pendingKey;
    if (changes.length === 0) return;
    region.textContent = changes.join(' ');
    stats.announcements++;
  };

  const restart = () => {
    cancel?.();
    cancel = schedule(describeNow, QUIET_MS);
  };

  return {
    stats,
    /**
     * A frame drew this state (the picture's own: a step's look applied), or the split's labels changed:
     * it is described once it has stayed for QUIET_MS.
     * @param {State} state
     * @param {[string, string]|null} [labels] the split's labels as the picture shows them
     */
    drawn(state, labels) { // in the frame's pass: no DOM work here, only the timer
      const key = JSON.stringify([state, labels ?? null]);
      if (key === (pending ? pendingKey : describedKey)) return;
      if (key === describedKey) { // back where it was before the change: nothing to say
        pending = null;
        cancel?.();
        cancel = null;
        if (region.dataset.pending) delete region.dataset.pending; // only if set (a held drag): no mutation otherwise
        return;
      }
      pending = state;
      pendingLabels = labels;
      pendingKey = key;
      restart();
    },
    /**
     * A pointer went down (true) or let go (false): a drag is described once, after it ends.
     * @param {boolean} on
     */
    hold(on) {
      held = on;
      if (!on && pending) restart();
    },
    /** Whether a drawn state still waits to be described (tests wait for false: window.demo.describing). */
    waiting: () => pending !== null,
    /** The description of the state described last, as sentences. */
    sentences: () => (described ? describeSentences(described) : []),
  };
}
