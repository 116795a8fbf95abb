// The scene's link inside a PNG: an iTXt chunk (PNG spec 11.3.4.5, uncompressed UTF-8 text) written
// before IEND, and read back. Pure bytes in, bytes out, so node tests load it; the page's save button
// and picture drop (src/ui/picture-file.js) use it. In core: the ui and the app layers both read it.

/** The chunk's keyword (1 to 79 Latin-1 characters, PNG spec 11.3.4.2). */
export const LINK_KEYWORD = 'phong-demo-link';

const SIGNATURE = [137, 80, 78, 71, 13, 10, 26, 10];

/** CRC-32 as the PNG spec's annex D computes it (polynomial 0xEDB88320). */
const CRC_TABLE = (() => {
  const table = new Uint32Array(256);
  for (let n = 0; n < 256; n++) {
    let c = n;
    for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
    table[n] = c >>> 0;
  }
  return table;
})();

/**
 * @param {Uint8Array} bytes
 * @returns {number} the CRC-32 of bytes, unsigned
 */
export function crc32(bytes) {
  let c = 0xffffffff;
  for (let i = 0; i < bytes.length; i++) c = CRC_TABLE[(c ^ bytes[i]) & 0xff] ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}

/** Why a file is not a PNG this page can read. */
export class PngError extends Error {
  /**
   * @param {string} message in English, for developers
   * @param {'signature'|'short'|'crc'|'text'} kind what is wrong, for the reader's message (src/ui/picture-file.js)
   * @param {string} [part] the chunk or text named
   */
  constructor(message, kind, part = '') {
    super(message);
    this.kind = kind;
    this.part = part;
  }
}

/**
 * The chunks of a PNG, checked: the signature, each length against the file, each CRC, an IEND last.
 * @param {Uint8Array} png
 * @returns {{type: string, start: number, data: Uint8Array}[]} start: the chunk's first byte (its length)
 */
export function readChunks(png) {
  if (png.length < 8 || SIGNATURE.some((b, i) => png[i] !== b)) throw new PngError('not a PNG file (its first bytes are not the PNG signature)', 'signature');
  const view = new DataView(png.buffer, png.byteOffset, png.byteLength);
  const chunks = [];
  let at = 8;
  while (at < png.length) {
    if (at + 12 > png.length) throw new PngError('the PNG is cut short (a chunk header runs past the end)', 'short');
    const length = view.getUint32(at);
    if (at + 12 + length > png.length) throw new PngError('the PNG is cut short (a chunk runs past the end)', 'short');
    const type = String.fromCharCode(...png.subarray(at + 4, at + 8));
    if (crc32(png.subarray(at + 4, at + 8 + length)) !== view.getUint32(at + 8 + length)) {
      const chunk = type.replace(/[^\x20-\x7e]/g, '?');
      throw new PngError(`the PNG is damaged (the ${chunk} chunk's CRC does not match)`, 'crc', chunk);
    }
    chunks.push({ type, start: at, data: png.subarray(at + 8, at + 8 + length) });
    at += 12 + length;
    if (type === 'IEND') break;
  }
  if (chunks.at(-1)?.type !== 'IEND') throw new PngError('the PNG is cut short (no IEND chunk)', 'short');
  return chunks;
}

/**
 * One chunk's bytes: length, type, data, CRC of type and data.
 * @param {string} type four ASCII letters
 * @param {Uint8Array} data
 * @returns {Uint8Array}
 */
export function chunk(type, data) {
  const out = new Uint8Array(12 + data.length);
  const view = new DataView(out.buffer);
  view.setUint32(0, data.length);
  for (let i = 0; i < 4; i++) out[4 + i] = type.charCodeAt(i);
  out.set(data, 8);
  view.setUint32(8 + data.length, crc32(out.subarray(4, 8 + data.length)));
  return out;
}

/**
 * The PNG with an iTXt chunk holding `text` under `keyword` inserted just before IEND.
 * @param {Uint8Array} png a valid PNG (canvas.toBlob's bytes)
 * @param {string} text any Unicode (stored as UTF-8)
 * @param {string} [keyword]
 * @returns {Uint8Array}
 */
export function addTextChunk(png, text, keyword = LINK_KEYWORD) {
  const chunks = readChunks(png); // never empty: it ends with IEND or throws
  const end = chunks[chunks.length - 1].start;
  const encoder = new TextEncoder();
  // keyword \0, compression flag 0, method 0, language "" \0, translated keyword "" \0, text
  const data = new Uint8Array([...encoder.encode(keyword), 0, 0, 0, 0, 0, ...encoder.encode(text)]);
  const inserted = chunk('iTXt', data);
  const out = new Uint8Array(png.length + inserted.length);
  out.set(png.subarray(0, end), 0);
  out.set(inserted, end);
  out.set(png.subarray(end), end + inserted.length);
  return out;
}

/**
 * The text under `keyword` in an uncompressed iTXt (or tEXt) chunk, or null if there is none.
 * Throws PngError if the file is not a whole, undamaged PNG.
 * @param {Uint8Array} png
 * @param {string} [keyword]
 * @returns {string|null}
 */
export function readTextChunk(png, keyword = LINK_KEYWORD) {
  const decoder = new TextDecoder();
  for (const { type, data } of readChunks(png)) {
    if (type !== 'iTXt' && type !== 'tEXt') continue;
    const zero = data.indexOf(0);
    if (zero < 0 || decoder.decode(data.subarray(0, zero)) !== keyword) continue;
    if (type === 'tEXt') return new TextDecoder('latin1').decode(data.subarray(zero + 1));
    if (data[zero + 1] !== 0) continue; // compressed: this page never writes one
    const language = data.indexOf(0, zero + 3);
    const translated = language < 0 ? -1 : data.indexOf(0, language + 1);
    if (translated < 0) throw new PngError(`the PNG's ${keyword} text is damaged`, 'text', keyword);
    return decoder.decode(data.subarray(translated + 1));
  }
  return null;
}
