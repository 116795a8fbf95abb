// Which address the room's QR code carries, DOM-free: the page's own link as a phone should open it (the
// scene, not presentation mode), or, when the page runs where no phone can reach it (a file on disk, this
// computer's own addresses, a bare host name), the public address of the published page the instructor set
// once, with the scene's query and hash carried over onto it; or why there is no code, in the reader's
// language (the addresses themselves stay as they are).
import { languageTag, t } from '../i18n/i18n.js';

/** The localStorage key of the public address. */
export const PUBLIC_ADDRESS_KEY = 'phong.share.address';

/** Query parameters the code leaves out: a phone opens the scene, not the projector's presentation mode. */
const DROPPED = new Set(['present']);

/** @param {string} text @returns {string} the text with a capital first letter */
const sentence = (text) => text.charAt(0).toLocaleUpperCase(languageTag()) + text.slice(1);

/**
 * What kind of place phones cannot reach a URL is, or null when they can.
 * @param {URL} url
 * @returns {{kind: 'file'|'scheme'|'own'|'nowhere'|'bare', host: string}|null} host: the host, or the scheme
 */
function placeOf(url) {
  if (url.protocol === 'file:') return { kind: 'file', host: url.protocol };
  if (url.protocol !== 'http:' && url.protocol !== 'https:') return { kind: 'scheme', host: url.protocol };
  const host = url.hostname.toLowerCase();
  if (host === 'localhost' || host.endsWith('.localhost')) return { kind: 'own', host };
  if (/^127\.\d{1,3}\.\d{1,3}\.\d{1,3}$/.test(host) || host === '[::1]') return { kind: 'own', host };
  if (host === '0.0.0.0' || host === '[::]') return { kind: 'nowhere', host };
  // An IPv6 literal has no dot and may still be reachable; a bare name is looked up only on its own network.
  if (!host.includes('.') && !host.startsWith('[')) return { kind: 'bare', host };
  return null;
}

/**
 * Why phones cannot reach a page at this URL, or null when they can.
 * @param {URL} url
 * @returns {string|null} e.g. "this page runs from file:", ending without a full stop
 */
export function unreachable(url) {
  const place = placeOf(url);
  return place && t(`lecture-share-runs-${place.kind}`, { host: place.host });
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
    return { address: null, message: t('lecture-share-not-address', { shown }) };
  }
  if (url.protocol !== 'http:' && url.protocol !== 'https:') {
    return { address: null, message: t('lecture-share-not-web', { shown, scheme: url.protocol }) };
  }
  const place = placeOf(url);
  if (place) {
    return { address: null, message: t('lecture-share-unreachable', { shown, why: t(`lecture-share-is-${place.kind}`, { host: place.host }) }) };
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
    notes.push(t('lecture-share-draft-note'));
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
    notes.push(t('lecture-share-public-note', { why: sentence(why), base }));
  }
  if (base === null) {
    return { address: null, from: null, reason: t('lecture-share-no-code', { why: sentence(why ?? '') }), notes, sceneOnly: null };
  }
  const address = `${base}${query}${page.hash}`;
  const hasLecture = lecture !== null && lecture !== 'draft';
  const sceneOnly = hasLecture ? `${base}${keepQuery(page.search, new Set([...dropped, 'lecture']))}${page.hash}` : null;
  return { address, from: why ? 'public' : 'page', reason: null, notes, sceneOnly };
}
