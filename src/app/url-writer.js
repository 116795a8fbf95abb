// The URL follows the scene, off the input's path: a change asks for a write, which happens at most
// every URL_INTERVAL ms, and at once when a link is asked for or the page is hidden.
import { encodeHash } from '../scene/url.js';

/** The shortest time between two URL writes, in ms: a few a second while sliders move. */
export const URL_INTERVAL = 300;

/**
 * @param {object} options
 * @param {(hash: string) => void} options.writeHash replaces the URL's hash (with the '#')
 * @param {() => import('./history.js').Snapshot} options.shown the scene the link is for now
 * @param {(callback: () => void, ms: number) => unknown} options.setTimer setTimeout, or a fake
 */
export function createUrlWriter({ writeHash, shown, setTimer }) {
  let due = false;
  let timer = /** @type {unknown} */ (null);
  /** Writes the URL now if a change is not in it yet. */
  const flush = () => {
    timer = null;
    if (!due) return;
    due = false;
    const { state, base } = shown();
    writeHash(`#${encodeHash(state, base)}`);
  };
  return {
    /** A change the URL has yet to show: written within URL_INTERVAL. */
    later() {
      due = true;
      timer ??= setTimer(flush, URL_INTERVAL);
    },
    flush,
  };
}
