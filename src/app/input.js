// Page input that is not a state edit, as pure functions: the ?size query, and where a click or an
// arrow key puts the pixel inspector.
import { t } from '../i18n/i18n.js';

/** The smallest and largest fixed drawing-buffer size ?size=N accepts. */
export const SIZE_RANGE = Object.freeze([16, 4096]);

/**
 * Reads ?size=N, which fixes the drawing buffer at N×N pixels whatever the device pixel ratio.
 * @param {string} search location.search
 * @returns {{size: number|null, messages: string[]}} size null: the canvas follows the window
 */
export function parseSizeQuery(search) {
  const query = new URLSearchParams(search);
  if (!query.has('size')) return { size: null, messages: [] };
  const text = query.get('size') ?? '';
  const n = /^\d{1,4}$/.test(text) ? Number(text) : NaN;
  if (n >= SIZE_RANGE[0] && n <= SIZE_RANGE[1]) return { size: n, messages: [] };
  return {
    size: null,
    messages: [t('app-url-size', { min: String(SIZE_RANGE[0]), max: String(SIZE_RANGE[1]), got: text.slice(0, 20) })],
  };
}

/**
 * The drawing-buffer pixel under a pointer, clamped to the buffer.
 * @param {{clientX: number, clientY: number}} point
 * @param {{left: number, top: number, width: number, height: number}} rect the canvas' client rectangle
 * @param {[number, number]} size the drawing buffer's width and height
 * @returns {[number, number]} [x, y], y from the top
 */
export function pixelAt({ clientX, clientY }, rect, [width, height]) {
  const x = Math.floor(((clientX - rect.left) / rect.width) * width);
  const y = Math.floor(((clientY - rect.top) / rect.height) * height);
  return [Math.min(Math.max(x, 0), width - 1), Math.min(Math.max(y, 0), height - 1)];
}

/**
 * How a key on the focused canvas moves the inspected pixel: the arrows by 1 (10 with Shift); Enter
 * and Space select the current pixel (the centre if none). null: not the inspector's key.
 * @param {{key: string, shiftKey: boolean}} event
 * @returns {[number, number]|null}
 */
export function inspectorMove({ key, shiftKey }) {
  const step = shiftKey ? 10 : 1;
  switch (key) {
    case 'ArrowLeft': return [-step, 0];
    case 'ArrowRight': return [step, 0];
    case 'ArrowUp': return [0, -step];
    case 'ArrowDown': return [0, step];
    case 'Enter':
    case ' ': return [0, 0];
    default: return null;
  }
}

/** Inputs where the browser's own undo edits the text, and where a typed key is the field's. */
const TEXT_INPUTS = new Set(['text', 'number', 'search', 'email', 'url', 'tel', 'password']);

/** Elements whose own arrow keys move something: a slider, a menu, the inspected pixel. */
const OWN_ARROWS = new Set(['INPUT', 'SELECT', 'CANVAS']);

/**
 * A page-wide key: the tour's next and previous step (the arrows, and PageUp/PageDown, which
 * presentation clickers send), R to reset the step, P to present, Q for the room's QR code, N to open the
 * presenter view (its notes), K to play or pause (as video players do), Escape to leave. The arrows are
 * left to a focused slider, menu or canvas; PageUp/PageDown to a slider or menu the keyboard reached (Tab),
 * but not to one a pointer left the focus on (a dragged slider still has it when the clicker is pressed),
 * and to a text field however it was reached; every key to a textarea; and any key with Ctrl, Alt or Meta
 * to the browser.
 * @param {{key: string, ctrlKey?: boolean, altKey?: boolean, metaKey?: boolean}} event
 * @param {{tagName: string, type?: string, isContentEditable?: boolean}|null} target the focused element
 * @param {'keyboard'|'pointer'} [focusedBy] how the focus reached `target`
 * @returns {'next'|'previous'|'reset'|'present'|'qr'|'presenter'|'play'|'leave'|null}
 */
export function pageKey({ key, ctrlKey, altKey, metaKey }, target, focusedBy = 'keyboard') {
  if (ctrlKey || altKey || metaKey) return null;
  const tag = target?.tagName ?? '';
  if (tag === 'TEXTAREA' || target?.isContentEditable) return null;
  const control = tag === 'INPUT' || tag === 'SELECT';
  const pages = control && (focusedBy === 'keyboard' || TEXT_INPUTS.has(target?.type ?? ''));
  switch (key) {
    case 'PageDown': return pages ? null : 'next';
    case 'PageUp': return pages ? null : 'previous';
    case 'ArrowRight': return OWN_ARROWS.has(tag) ? null : 'next';
    case 'ArrowLeft': return OWN_ARROWS.has(tag) ? null : 'previous';
    case 'r':
    case 'R': return control ? null : 'reset';
    case 'p':
    case 'P': return control ? null : 'present';
    case 'q':
    case 'Q': return control ? null : 'qr';
    case 'n':
    case 'N': return control ? null : 'presenter';
    case 'k':
    case 'K': return control ? null : 'play';
    case 'Escape': return 'leave';
    default: return null;
  }
}

/**
 * The page's undo and redo keys: Ctrl+Z (Cmd+Z) undoes, Ctrl+Shift+Z and Ctrl+Y redo; none while the
 * focus is in a text field, whose own undo edits the text.
 * @param {{key: string, ctrlKey?: boolean, metaKey?: boolean, shiftKey?: boolean, altKey?: boolean}} event
 * @param {{tagName: string, type?: string, isContentEditable?: boolean}|null} target the focused element
 * @returns {'undo'|'redo'|null}
 */
export function historyKey({ key, ctrlKey, metaKey, shiftKey, altKey }, target) {
  if (!(ctrlKey || metaKey) || altKey) return null;
  const tag = target?.tagName ?? '';
  if (tag === 'TEXTAREA' || target?.isContentEditable || (tag === 'INPUT' && TEXT_INPUTS.has(target?.type ?? ''))) return null;
  const letter = key.toLowerCase();
  if (letter === 'z') return shiftKey ? 'redo' : 'undo';
  return letter === 'y' && !shiftKey ? 'redo' : null;
}
