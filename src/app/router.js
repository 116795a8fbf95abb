// The page's two views, chosen by the URL's hash: Explore (the scene) and Practice (the exercises,
// loaded when first opened). While Practice is open the scene keeps its state but not the address
// bar: the scene's link goes to the Explore link instead, and coming back to the scene (the Explore
// link, or Back to where Practice was opened from) puts the scene's latest link back in the address.
// DOM-free: main.js hands it the page's doors, so node tests drive it with fakes.
import { t } from '../i18n/i18n.js';

/**
 * The Practice view once made (src/ui/practice.js).
 * @typedef {object} PracticeView
 * @property {(hash: string) => void} open shows the exercise a practice link names
 * @property {() => void} close
 * @property {() => void} focus moves the focus to the exercise
 * @property {() => Promise<void>} drawn resolves once the exercise's pictures are drawn
 */

/**
 * @template {PracticeView} V
 * @typedef {object} RouterOptions
 * @property {string} hash the URL's hash at start
 * @property {(hash: string) => boolean} isPractice whether a hash is a practice link
 * @property {() => Promise<() => V>} loadPractice loads the Practice view's code and resolves
 *   to what makes the view (made once, on the first opening that loads)
 * @property {(practicing: boolean, exploreHref: string) => void} show shows one view, and points the
 *   Explore link at the scene
 * @property {(hash: string) => void} replaceUrl replaces the address's hash without a history entry
 *   ('' for the page's bare address)
 * @property {(hash: string) => void} openScene opens a scene's link (the app)
 * @property {() => void} writeScene writes the scene's link now if it is due (the app)
 * @property {(messages: string[]) => void} report shows what went wrong
 */

/**
 * @template {PracticeView} V the Practice view's own type
 * @param {RouterOptions<V>} options
 */
export function createRouter(options) {
  const { isPractice, show } = options;
  /** @type {V|null} */
  let practice = null;
  let on = false;
  /** @type {Promise<void>} the practice view's latest opening, with its pictures drawn */
  let opened = Promise.resolve();
  /** The scene's link: where Explore goes back to (the scene keeps its state while Practice is open). */
  let sceneHash = isPractice(options.hash) ? '' : options.hash;
  /** The address Practice was opened from: going Back to it is going back to the scene too. */
  let enteredFrom = sceneHash;

  /** @param {boolean} practicing */
  const showView = (practicing) => {
    on = practicing;
    if (!practicing) practice?.close();
    show(practicing, sceneHash || '#');
  };

  /**
   * @param {string} hash a practice link
   * @param {boolean} focus move the focus to the exercise (the reader followed a link to it)
   */
  const openPractice = (hash, focus) => {
    showView(true);
    opened = options.loadPractice().then((make) => {
      const view = (practice ??= make());
      if (!on) return undefined; // the reader left before it loaded
      view.open(hash);
      if (focus) view.focus();
      return view.drawn();
    }).catch((/** @type {Error} */ error) => {
      showView(false);
      options.report([t('app-practice-not-loaded', { error: error.message })]);
    });
  };

  return {
    /** @returns {boolean} whether Practice is open */
    get on() { return on; },
    /** @returns {V|null} the Practice view, once made */
    get practice() { return practice; },
    /** @returns {string} the scene's link (Explore's) */
    get sceneHash() { return sceneHash; },
    /** @returns {Promise<void>} the latest opening of Practice, with its pictures drawn */
    opened: () => opened,
    /** The page opened: a practice link opens Practice. */
    start() {
      if (isPractice(options.hash)) openPractice(options.hash, false);
    },
    /**
     * The scene's link changed (the app's URL writer): in the address bar, or in the Explore link
     * while Practice holds the address.
     * @param {string} hash
     */
    writeScene(hash) {
      if (!on) options.replaceUrl(hash);
      else show(true, (sceneHash = hash));
    },
    /** The Practice link is about to be followed: the scene's link is written first, so Explore comes back to it. */
    leavingScene() {
      if (!on) options.writeScene();
    },
    /**
     * The address's hash changed (a link followed, Back or Forward). A practice link opens Practice;
     * any other closes it, and opens its scene unless it is the scene's own.
     * @param {string} hash the new hash
     * @param {string} oldHash the one before it
     */
    hashChanged(hash, oldHash) {
      if (isPractice(hash)) {
        if (!on) sceneHash = enteredFrom = oldHash;
        openPractice(hash, true);
        return;
      }
      const back = on && (hash === sceneHash || hash === enteredFrom);
      if (on) showView(false);
      // Back to the scene: the address is its latest link (a change written while Practice was open).
      if (back && hash !== sceneHash) options.replaceUrl(sceneHash);
      if (!back) options.openScene(hash);
    },
  };
}
