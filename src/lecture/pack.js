// A small lecture carried by a link itself (?lecture=z:<text>): its JSON compressed with the platform's
// deflate (CompressionStream, in every browser this page runs in and in node) and written in base64url,
// which a URL's query holds as it is. A link is kept short enough to paste, mail and put in a QR code:
// a lecture whose packed text is longer than MAX_PACKED is saved as a file instead.
import { readLecture, writeLecture } from './format.js';
import { t } from '../i18n/i18n.js';

/** The prefix that says the parameter is the lecture itself, not its address. */
export const PACKED_PREFIX = 'z:';

/**
 * The longest packed lecture a link carries: a link of about 4,000 characters still opens from every
 * browser and server, and a QR code of it is still read by a phone's camera from a screen.
 */
export const MAX_PACKED = 3500;

/** @param {Uint8Array} bytes @returns {string} */
const toBase64Url = (bytes) => {
  let binary = '';
  for (const byte of bytes) binary += String.fromCharCode(byte);
  return btoa(binary).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
};

/** @param {string} text @returns {Uint8Array<ArrayBuffer>} throws on a character base64url has not */
const fromBase64Url = (text) => {
  if (!/^[A-Za-z0-9_-]*$/.test(text)) throw new Error('not base64url');
  const binary = atob(text.replace(/-/g, '+').replace(/_/g, '/'));
  return Uint8Array.from(binary, (c) => c.charCodeAt(0));
};

/** @param {Uint8Array<ArrayBuffer>} bytes @param {CompressionStream|DecompressionStream} stream */
const through = async (bytes, stream) => new Uint8Array(await new Response(new Blob([bytes]).stream().pipeThrough(stream)).arrayBuffer());

/**
 * The lecture as a link's parameter, or null when it is too long for a link.
 * @param {import('./format.js').LectureData} lecture
 * @returns {Promise<string|null>} 'z:…', at most MAX_PACKED characters
 */
export async function packLecture(lecture) {
  const json = JSON.stringify(JSON.parse(writeLecture(lecture)));
  const packed = PACKED_PREFIX + toBase64Url(await through(new TextEncoder().encode(json), new CompressionStream('deflate-raw')));
  return packed.length <= MAX_PACKED ? packed : null;
}

/**
 * Reads a packed lecture. Never throws: a text cut short or changed gives the reason.
 * @param {string} text the parameter, with its prefix
 * @returns {Promise<{lecture: import('./format.js').LectureData|null, messages: string[]}>}
 */
export async function unpackLecture(text) {
  const name = t('lecture-name-link');
  if (text.length > MAX_PACKED + 100) {
    return { lecture: null, messages: [t('lecture-read-about', { name, message: t('lecture-pack-too-long', { length: String(text.length), max: String(MAX_PACKED) }) })] };
  }
  let json;
  try {
    const bytes = await through(fromBase64Url(text.slice(PACKED_PREFIX.length)), new DecompressionStream('deflate-raw'));
    json = new TextDecoder('utf-8', { fatal: true }).decode(bytes);
  } catch {
    return { lecture: null, messages: [t('lecture-read-about', { name, message: t('lecture-pack-unreadable') })] };
  }
  return readLecture(json, { name });
}
