// Which address the room's QR code carries, DOM-free: the page's own link as a phone should open it (the
// scene, not presentation mode), or, when the page runs where no phone can reach it (a file on disk, this
// computer's own addresses, a bare host name), the public address of the published page the instructor set
// once, with the scene's query and hash carried over onto it; or why there is no code.

/** The localStorage key of the public address. */
export const PUBLIC_ADDRESS_KEY = 'phong.share.address';

/** What to do when there is no code: the words that end every reason. */
const SET_IT = 'set the public address of the published page to get a code';

/** Query parameters the code leaves out: a phone opens the scene, not the projector's presentation mode. */
const DROPPED = new Set(['present']);

/** @param {string} text @returns {string} the text with a capital first letter */
const sentence = (text) => text.charAt(0).toUpperCase() + text.slice(1);

/**
 * Why phones cannot reach a page at this URL, or null when they can.
 * @param {URL} url
 * @returns {string|null} e.g. "this page runs from file:", ending without a full stop
 */
export function unreachable(url) {
  if (url.protocol === 'file:') return 'this page runs from file: (a file on this computer)';
  if (url.protocol !== 'http:' && url.protocol !== 'https:') return `this page runs from ${url.protocol}`;
  const host = url.hostname.toLowerCase();
  if (host === 'localhost' || host.endsWith('.localhost')) return `this page runs from ${host}, this computer's own address`;
  if (/^127\.\d{1,3}\.\d{1,3}\.\d{1,3}$/.test(host) || host === '[::1]') return `this page runs from ${host}, this computer's own address`;
  if (host === '0.0.0.0' || host === '[::]') return `this page runs from ${host}, which no phone can open`;
  // An IPv6 literal has no dot and may still be reachable; a bare name is looked up only on its own network.
  if (!host.includes('.') && !host.startsWith('[')) return `this page runs from "${host}", a name without a dot that phones cannot look up`;
  return null;
}

/**
 * A public address as typed in the field: an http(s) URL of a place phones can reach, or a message.
 * An empty field forgets the address.
 * @param {string} text
 * @returns {{address: string|null, message: string|null}} address: the URL as the page keeps it
 */
export function readPublicAddress(text) {
  const typed = text.trim();
  if (typed === '') return { address: null, message: null };
  const shown = typed.length > 80 ? `${typed.slice(0, 80)}…` : typed;
  let url;
  try {
    url = new URL(typed);
  } catch {
    return { address: null, message: `public address: "${shown}" is not a web address; give the published page's, starting with https://` };
  }
  if (url.protocol !== 'http:' && url.protocol !== 'https:') {
    return { address: null, message: `public address: "${shown}" is a ${url.protocol} address, not a web page's; give the published page's, starting with https://` };
  }
  const why = unreachable(url);
  if (why) {
    return { address: null, message: `public address: phones cannot open "${shown}" (${why.replace('this page runs from', 'it is')}); give the published page's` };
  }
  return { address: url.href, message: null };
}

/**
 * The query without the parameters in `dropped`, every other one kept as it was written (so a compressed
 * lecture or a theme means what it meant).
 * @param {string} search a URL's search, with or without '?'
 * @param {Set<string>} dropped parameter names
 * @returns {string} the search with its '?', or '' when nothing is left
 */
function keepQuery(search, dropped) {
  const kept = search.replace(/^\?/, '').split('&').filter((part) => {
    if (part === '') return false;
    const name = part.split('=')[0].replace(/\+/g, ' ');
    try {
      return !dropped.has(decodeURIComponent(name));
    } catch {
      return true;
    }
  });
  return kept.length ? `?${kept.join('&')}` : '';
}

/**
 * @typedef {object} ShareAddress
 * @property {string|null} address what the code carries; null: no code, `reason` says why
 * @property {'page'|'public'|null} from the page's own link, or the public address with the scene on it
 * @property {string|null} reason why there is no code (a sentence)
 * @property {string[]} notes what a person should know about the address (a sentence each)
 * @property {string|null} sceneOnly the same address without the lecture (a shorter code), when it has one
 */

/**
 * The address the room's code carries.
 * @param {string} link the page's current link (location.href once the URL is written)
 * @param {string|null} publicAddress the stored public address (readPublicAddress' address), or null
 * @returns {ShareAddress}
 */
export function shareAddress(link, publicAddress) {
  const page = new URL(link);
  /** @type {string[]} */
  const notes = [];
  const dropped = new Set(DROPPED);
  const lecture = new URLSearchParams(page.search).get('lecture');
  if (lecture === 'draft') {
    // The lecture being edited is in this browser's storage: a phone would find no lecture there.
    dropped.add('lecture');
    notes.push('The lecture you are editing lives only in this browser: the code opens this scene alone, without the lecture.');
  }
  const query = keepQuery(page.search, dropped);
  const why = unreachable(page);
  /** @type {string|null} */
  let base = null;
  if (!why) {
    base = `${page.origin}${page.pathname}`;
  } else if (publicAddress) {
    const published = new URL(publicAddress);
    base = `${published.origin}${published.pathname}`;
    notes.push(`${sentence(why)}: the code carries the public address, ${base}, with this scene on it.`);
  }
  if (base === null) {
    return { address: null, from: null, reason: `${sentence(why ?? '')}; ${SET_IT}.`, notes, sceneOnly: null };
  }
  const address = `${base}${query}${page.hash}`;
  const hasLecture = lecture !== null && lecture !== 'draft';
  const sceneOnly = hasLecture ? `${base}${keepQuery(page.search, new Set([...dropped, 'lecture']))}${page.hash}` : null;
  return { address, from: why ? 'public' : 'page', reason: null, notes, sceneOnly };
}
