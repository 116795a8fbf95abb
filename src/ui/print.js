// The printed handout (src/ui/print.css lays it out): before the browser prints, the picture is
// put in as an <img> of the canvas, since a WebGL canvas may print blank or stale in some browsers; the
// panels the handout needs are opened and the scene's link is written under the picture. After printing
// the page is as it was. Chrome's page.pdf() fires the same events as a print.
import { tNodes } from '../i18n/i18n.js';
import { h, needed } from './dom.js';

/**
 * @param {object} options
 * @param {HTMLCanvasElement} options.canvas the picture (a WebGL2 context with preserveDrawingBuffer: true,
 *   so its last frame can be read at any time)
 * @param {() => string} options.describe the image's alt text: what the picture shows
 * @param {() => string} options.link the scene's link, written under the picture
 * @param {HTMLDetailsElement[]} [options.open] panels the handout shows even if the reader closed them
 * @param {Window} [options.win]
 * @returns {{before(): void, after(): void}} what beforeprint and afterprint do (already listening)
 */
export function createPrintView({ canvas, describe, link, open = [], win = window }) {
  /** @type {{picture: HTMLImageElement, address: HTMLElement, wasOpen: boolean[], size: string[]}|null} */
  let printed = null;

  function before() {
    // A second beforeprint without an afterprint (a print started from the preview) prints the latest frame.
    if (printed) after();
    const picture = h('img', {
      class: 'print-only print-picture', src: canvas.toDataURL('image/png'), alt: describe(),
      width: canvas.width, height: canvas.height,
    });
    const address = h('p', { class: 'print-only print-link' }, ...tNodes('controls-print-link', { link: h('span', {}, link()) }));
    // The canvas keeps its size while it is hidden behind the image: the drawing buffer follows the
    // canvas' laid-out size (main.js), and a new size clears it until the next frame, so a print laid out
    // at another width would leave a blank canvas for the next print's image (and a frame to draw).
    // (Its exact size: clientWidth is rounded, and half a pixel less can round the drawing buffer down.)
    const size = [canvas.style.width, canvas.style.height];
    const { width, height } = canvas.getBoundingClientRect();
    canvas.style.width = `${width}px`;
    canvas.style.height = `${height}px`;
    canvas.after(picture);
    needed(canvas.parentElement, 'the picture\'s box').after(address);
    const wasOpen = open.map((details) => details.open);
    for (const details of open) {
      if (details.open) continue;
      details.open = true;
      // A panel renders when its <details> toggles (src/ui/panels.js), but the toggle event comes in a
      // later task, after the browser has laid the page out for printing: render it now.
      details.dispatchEvent(new Event('toggle'));
    }
    printed = { picture, address, wasOpen, size };
  }

  function after() {
    if (!printed) return;
    printed.picture.remove();
    printed.address.remove();
    const { wasOpen } = printed;
    open.forEach((details, i) => { details.open = wasOpen[i]; });
    [canvas.style.width, canvas.style.height] = printed.size;
    printed = null;
  }

  win.addEventListener('beforeprint', before);
  win.addEventListener('afterprint', after);
  return { before, after };
}
