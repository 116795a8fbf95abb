// Save the picture, and open it again: the canvas as a PNG carrying the scene's link in an iTXt chunk
// (src/core/png-link.js), and a dropped PNG read back to that link's hash, which the app opens like any
// link (decodeHash: validated, with the URL's messages). Other dropped files are left to their own
// handlers (the OBJ meshes).
import { t } from '../i18n/i18n.js';
import { LINK_KEYWORD, PngError, addTextChunk, readTextChunk } from '../core/png-link.js';

/** Whether a file is one this module reads (a PNG by type or name). */
export const isPicture = (/** @type {File} */ file) => file.type === 'image/png' || /\.png$/i.test(file.name);

/**
 * The scene link's hash in a PNG's bytes, or the message that says why there is none.
 * @param {Uint8Array} bytes
 * @returns {{hash: string}|{message: string}}
 */
export function pictureHash(bytes) {
  try {
    const link = readTextChunk(bytes);
    if (link === null) return { message: t('controls-picture-no-link', { keyword: LINK_KEYWORD }) };
    let hash = '';
    try { hash = new URL(link).hash; } catch { /* not a URL: no hash */ }
    if (!hash) return { message: t('controls-picture-no-scene') };
    return { hash };
  } catch (error) {
    if (!(error instanceof PngError)) throw error;
    return { message: t('controls-picture-damaged', { reason: t('controls-picture-reason', { kind: error.kind, part: error.part }) }) };
  }
}

/**
 * Saves the canvas as a PNG download whose metadata holds `link`.
 * @param {HTMLCanvasElement} canvas (preserveDrawingBuffer: the last frame is still there)
 * @param {string} link the scene's link (location.href after the app wrote the URL)
 * @param {string} filename
 * @returns {Promise<void>}
 */
export async function savePicture(canvas, link, filename) {
  const blob = await new Promise((resolve) => { canvas.toBlob(resolve, 'image/png'); });
  if (!blob) throw new Error('the canvas gave no PNG');
  const bytes = addTextChunk(new Uint8Array(await blob.arrayBuffer()), link);
  const url = URL.createObjectURL(new Blob([/** @type {Uint8Array<ArrayBuffer>} */ (bytes)], { type: 'image/png' }));
  const anchor = Object.assign(document.createElement('a'), { href: url, download: filename });
  anchor.click();
  // Revoked later, not at once: some browsers start the download after click() returns.
  setTimeout(() => URL.revokeObjectURL(url), 60_000);
}

/**
 * Opens PNGs dropped anywhere on the page.
 * @param {EventTarget} target the document
 * @param {{open(hash: string): void, report(messages: string[]): void}} app
 */
export function attachPictureDrop(target, app) {
  const picture = (/** @type {Event} */ event) => {
    const file = /** @type {DragEvent} */ (event).dataTransfer?.files?.[0];
    return file && isPicture(file) ? file : null;
  };
  target.addEventListener('dragover', (event) => {
    if (/** @type {DragEvent} */ (event).dataTransfer?.types?.includes('Files')) event.preventDefault();
  });
  target.addEventListener('drop', async (event) => {
    const file = picture(event);
    if (!file) return;
    event.preventDefault();
    const result = pictureHash(new Uint8Array(await file.arrayBuffer()));
    if ('hash' in result) app.open(result.hash);
    else app.report([result.message]);
  });
}
