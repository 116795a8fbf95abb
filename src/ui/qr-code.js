// The room's QR code: a modal <dialog> (the platform's focus trap and Escape) with a large code of the
// scene's address for students' phones, the address as text with a Copy button, and the public address of
// the published page, which the code carries when this page runs where phones cannot reach it. Opened by
// Q and by its buttons (beside Leave in presentation mode, in the controls otherwise); it follows the scene,
// so a clicker's PageDown while it is open shows the new step's code. The encoder (uqr) is loaded the first
// time the dialog opens: the page's start never parses it.
import { h } from './dom.js';
import { t, tAttr } from '../i18n/i18n.js';

/**
 * @typedef {{address: string|null, reason: string|null, notes: string[], sceneOnly: string|null}} ShareAddress
 *   what the code carries and why, as src/app/share-address.js says it (the UI may not import the app's modules)
 * @typedef {{data: boolean[][], size: number, version: number}} QrMatrix the encoder's module matrix, quiet zone included
 * @typedef {(text: string) => QrMatrix} Encode throws a RangeError when the text does not fit a code
 */

/**
 * Level M restores up to 15% of the code. A projected code is not torn or stained as a printed one is;
 * what fails at the back of a hall is the modules' size, and level Q (25%) needs about a third more
 * modules for the same link, so each is smaller at the same height. M is the level phones' readers meet most.
 */
const LEVEL = 'M';
/** The quiet zone the standard asks for, in modules, on every side. */
const QUIET_ZONE = 4;

/** The module matrix of `text` at LEVEL with its quiet zone, from uqr, loaded on first use. */
export const loadEncoder = () => import('uqr').then(({ encode }) => /** @type {Encode} */ (
  (text) => encode(text, { ecc: LEVEL, border: QUIET_ZONE })));

const SVG = 'http://www.w3.org/2000/svg';

/**
 * The dark modules as one SVG path, a rectangle per run of dark modules in a row (a few hundred, not a
 * node per module).
 * @param {boolean[][]} data rows of modules, true for dark
 * @returns {string} the path's d
 */
export function modulePath(data) {
  let d = '';
  data.forEach((row, y) => {
    for (let x = 0; x < row.length; x++) {
      if (!row[x]) continue;
      let end = x;
      while (end + 1 < row.length && row[end + 1]) end++;
      d += `M${x} ${y}h${end - x + 1}v1h${-(end - x + 1)}z`;
      x = end;
    }
  });
  return d;
}

/**
 * The side of the code in CSS pixels: whole device pixels per module, as many as fit `room`.
 * @param {number} modules the matrix' side, quiet zone included
 * @param {number} room the box's smaller side, CSS pixels
 * @param {number} ratio device pixels per CSS pixel
 * @returns {{side: number, perModule: number}} perModule: device pixels per module (at least 1)
 */
export function codeSide(modules, room, ratio) {
  const perModule = Math.max(1, Math.floor((room * ratio) / modules));
  return { side: (modules * perModule) / ratio, perModule };
}

/**
 * The code for `target`, or why there is none: the whole link, else the scene without its lecture when the
 * lecture makes the link too long for a code.
 * @param {ShareAddress} target
 * @param {Encode} encode
 * @returns {{matrix: QrMatrix|null, address: string|null, notes: string[], reason: string|null}} address: what
 *   the code carries (or, with no code, the address to copy)
 */
export function codeFor(target, encode) {
  if (!target.address) return { matrix: null, address: null, notes: target.notes, reason: target.reason };
  const tries = /** @type {[string|null, string|null][]} */ ([[target.address, null],
    [target.sceneOnly, t('lecture-qr-scene-only')]]);
  for (const [candidate, note] of tries) {
    if (!candidate) continue;
    try {
      return { matrix: encode(candidate), address: candidate, notes: note ? [...target.notes, note] : target.notes, reason: null };
    } catch (error) {
      if (!(error instanceof RangeError)) throw error;
    }
  }
  return {
    matrix: null, address: target.address, notes: target.notes,
    reason: t('lecture-qr-too-long', { length: String(target.address.length) }),
  };
}

/**
 * @param {object} options
 * @param {(publicAddress: string|null) => ShareAddress} options.address the address for the scene shown now
 * @param {(text: string) => {address: string|null, message: string|null}} options.readPublicAddress checks the field
 * @param {Storage|null} options.storage where the public address is kept (null: refused, kept for this page only)
 * @param {string} options.storageKey
 * @param {() => Promise<Encode>} [options.encoder] the encoder (tests may give another)
 */
export function createQrCode({ address, readPublicAddress, storage, storageKey, encoder = loadEncoder }) {
  /** @type {string|null} */
  let kept = null;
  try { kept = storage?.getItem(storageKey) ?? null; } catch { /* storage refused: nothing kept */ }
  // A stored address from an older page or typed elsewhere goes through the field's own check.
  if (kept !== null) kept = readPublicAddress(kept).address;

  const title = h('h2', { id: 'qr-title' }, t('lecture-qr-title'));
  // Why there is no code, where the code would be: the one thing the dialog then has to say.
  const why = h('p', { id: 'qr-reason', class: 'qr-reason', hidden: true });
  const box = h('div', { class: 'qr-box' }, why);
  const text = h('code', { id: 'qr-address', class: 'qr-address' });
  const copied = h('span', { class: 'hint', role: 'status' });
  const copy = h('button', { type: 'button', id: 'qr-copy', onclick: () => copyAddress() }, t('lecture-qr-copy'));
  const addressRow = h('div', { class: 'qr-address-row' }, text, h('div', {}, copy, ' ', copied));
  const notes = h('ul', { id: 'qr-notes', class: 'qr-notes', 'aria-live': 'polite' });
  const field = h('input', {
    type: 'url', id: 'qr-public', name: 'public-address', placeholder: 'https://example.edu/phong/',
    autocomplete: 'url', spellcheck: false, 'aria-describedby': 'qr-public-hint qr-public-message',
  });
  const fieldMessage = h('p', { id: 'qr-public-message', class: 'qr-public-message', role: 'status' });
  const form = h('form', { class: 'qr-public', noValidate: true },
    h('label', { for: 'qr-public' }, t('lecture-qr-public')),
    h('div', { class: 'qr-public-row' }, field, h('button', { type: 'submit', id: 'qr-save' }, t('lecture-qr-save'))),
    h('p', { id: 'qr-public-hint', class: 'hint' }, t('lecture-qr-public-hint')),
    fieldMessage);
  const close = h('button', { type: 'button', id: 'qr-close', class: 'qr-close', autofocus: true, onclick: () => dialog.close() }, t('lecture-qr-close'));
  const dialog = h('dialog', { id: 'qr-dialog', class: 'qr-dialog', 'aria-labelledby': 'qr-title' },
    box, h('div', { class: 'qr-side' }, h('div', { class: 'qr-head' }, title, close), addressRow, notes, form));

  /** @type {Encode|null} */
  let encode = null;
  /** @type {ShareAddress|null} */
  let shown = null;
  let drawnFor = '';
  let room = 0;

  field.value = kept ?? '';
  form.addEventListener('submit', (event) => {
    event.preventDefault();
    save();
  });
  // Escape closes the dialog (the platform's cancel) and goes no further: presentation mode stays on.
  dialog.addEventListener('keydown', (event) => { if (event.key === 'Escape') event.stopPropagation(); });
  dialog.addEventListener('close', () => { copied.textContent = ''; });
  new ResizeObserver(() => {
    const next = Math.min(box.clientWidth, box.clientHeight);
    if (next !== room) { room = next; draw(true); }
  }).observe(box);

  function save() {
    const read = readPublicAddress(field.value);
    field.setAttribute('aria-invalid', String(read.message !== null));
    if (read.message) {
      fieldMessage.textContent = read.message;
      return;
    }
    kept = read.address;
    try {
      if (kept) storage?.setItem(storageKey, kept); else storage?.removeItem(storageKey);
      fieldMessage.textContent = t(kept ? 'lecture-qr-saved' : 'lecture-qr-forgotten');
    } catch {
      fieldMessage.textContent = t('lecture-qr-not-kept');
    }
    if (kept) field.value = kept;
    follow();
  }

  async function copyAddress() {
    if (!shown?.address) return;
    try {
      await navigator.clipboard.writeText(shown.address);
      copied.textContent = t('lecture-qr-copied');
    } catch {
      copied.textContent = t('lecture-qr-no-clipboard');
    }
  }

  /** Draws the code for the scene shown now. @param {boolean} [resized] the box changed size */
  function draw(resized = false) {
    if (!dialog.open || !encode) return;
    shown = address(kept);
    const key = JSON.stringify(shown);
    if (key === drawnFor && !resized) return;
    drawnFor = key;
    const result = codeFor(shown, encode);
    text.textContent = result.address ?? '';
    addressRow.hidden = result.address === null;
    why.hidden = result.reason === null;
    why.textContent = result.reason ?? '';
    notes.replaceChildren(...result.notes.map((note) => h('li', {}, note)));
    dialog.dataset.address = result.matrix ? /** @type {string} */ (result.address) : '';
    if (!result.matrix) {
      box.replaceChildren(why);
      return;
    }
    const n = result.matrix.size;
    const { side, perModule } = codeSide(n, room, window.devicePixelRatio || 1);
    const svg = document.createElementNS(SVG, 'svg');
    for (const [name, value] of Object.entries({
      viewBox: `0 0 ${n} ${n}`, width: String(side), height: String(side), 'shape-rendering': 'crispEdges',
      role: 'img', 'aria-label': tAttr('lecture-qr-code', 'aria-label', { address: /** @type {string} */ (result.address) }), class: 'qr-code',
      'data-modules': String(n), 'data-module-pixels': String(perModule),
    })) svg.setAttribute(name, value);
    const white = document.createElementNS(SVG, 'rect');
    white.setAttribute('width', String(n));
    white.setAttribute('height', String(n));
    white.setAttribute('fill', '#fff');
    const dark = document.createElementNS(SVG, 'path');
    dark.setAttribute('d', modulePath(result.matrix.data));
    dark.setAttribute('fill', '#000');
    svg.append(white, dark);
    box.replaceChildren(svg, why);
  }

  /** Redraws the code if the scene's address changed (a step, a lecture, a saved public address). */
  function follow() {
    if (dialog.open) draw();
  }

  async function open() {
    if (!dialog.isConnected) document.body.append(dialog);
    if (dialog.open) return;
    copied.textContent = '';
    dialog.showModal();
    room = Math.min(box.clientWidth, box.clientHeight);
    if (!encode) {
      try {
        encode = await encoder();
      } catch (error) {
        why.hidden = false;
        why.textContent = t('lecture-qr-no-encoder', { error: error instanceof Error ? error.message : String(error) });
        return;
      }
    }
    drawnFor = '';
    draw();
  }

  /**
   * A button that opens the dialog, for one place on the page.
   * @param {string} id
   * @param {{short?: boolean, tool?: boolean}} [how] short: its short words (in presentation mode's row of
   *   buttons, where the audience reads the step, not the tools); tool: an instructor's tool in that row
   */
  const button = (id, { short = false, tool = false } = {}) => h('button', {
    type: 'button', id, class: tool ? 'qr-open tour-tool' : 'qr-open', 'aria-keyshortcuts': 'Q', 'aria-haspopup': 'dialog',
    title: tAttr('lecture-qr-open', 'title'), onclick: () => { open(); },
  }, t(short ? 'lecture-qr-open-short' : 'lecture-qr-open'));

  return {
    button,
    open,
    /** Opens the dialog, or closes it when it is open (the Q key). */
    toggle: () => { if (dialog.open) dialog.close(); else open(); },
    follow,
    get isOpen() { return dialog.open; },
  };
}
