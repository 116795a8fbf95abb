// The page's keys, in one place. A key goes first to the focused picture (the camera's keys, then the
// pixel inspector's), then to the tour and presentation mode (wherever the focus is, unless the focused
// element uses the key), then to undo and redo; a key an earlier one used goes no further, and none
// while Practice is open. Also how the focus reached the focused element: a slider dragged with a
// mouse keeps the focus, as does one tabbed into before a finger orbits the picture, and the clicker's
// PageDown that follows is the tour's; a slider reached by Tab, and only used by keys since, keeps it.
import { historyKey, inspectorMove, pageKey } from './input.js';

/**
 * @typedef {{key: string, shiftKey: boolean, ctrlKey: boolean, altKey: boolean, metaKey: boolean,
 *   defaultPrevented: boolean, preventDefault(): void}} Key a keydown event, as far as the keys read it
 * @typedef {{tagName: string, type?: string, isContentEditable?: boolean}} Focused the focused element
 *
 * @typedef {object} KeyDoors
 * @property {(event: Key) => boolean} cameraKey the picture's camera keys: true if it used the key
 * @property {{clear(): void, move(dx: number, dy: number): void}} inspector the pixel inspector
 * @property {{go(step: number): void, reset(): void}} tour
 * @property {() => boolean} presenting whether presentation mode is on
 * @property {() => void} present turns presentation mode on
 * @property {() => void} qr opens or closes the room's QR code
 * @property {() => void} [presenterView] opens the presenter view (a second window)
 * @property {() => void} leave leaves presentation mode
 * @property {() => void} play starts or stops turning the object
 * @property {() => void} undo
 * @property {() => void} redo
 * @property {() => boolean} practicing whether the Practice view is open (its keys are its own)
 */

/** @param {KeyDoors} doors */
export function createKeys(doors) {
  let pointing = false;
  /** @type {'keyboard'|'pointer'} */
  let focusedBy = 'keyboard';

  /** The picture's keys. @param {Key} event */
  const canvasKey = (event) => {
    if (doors.cameraKey(event)) event.preventDefault();
    // Escape lets go of the inspected pixel (and its arrows); in presentation mode it leaves.
    if (event.key === 'Escape' && !doors.presenting()) {
      event.preventDefault();
      doors.inspector.clear();
      return;
    }
    const move = inspectorMove(event);
    if (!move) return;
    event.preventDefault();
    doors.inspector.move(...move);
  };

  /** The tour's keys and presentation mode's. @param {Key} event @param {Focused|null} focused */
  const tourKey = (event, focused) => {
    const action = pageKey(event, focused, focusedBy);
    if (!action || (action === 'leave' && !doors.presenting())) return;
    event.preventDefault();
    if (action === 'next') doors.tour.go(1);
    else if (action === 'previous') doors.tour.go(-1);
    else if (action === 'reset') doors.tour.reset();
    else if (action === 'present') doors.present();
    else if (action === 'qr') doors.qr();
    else if (action === 'presenter') doors.presenterView?.();
    else if (action === 'play') doors.play();
    else doors.leave();
  };

  return {
    /** A pointer went down somewhere on the page. */
    pointerDown() {
      pointing = true;
      focusedBy = 'pointer';
    },
    /** The focus moved: by the pointer if one was used since the last key. */
    focusIn() {
      focusedBy = pointing ? 'pointer' : 'keyboard';
    },
    /**
     * A key went down (after the focused element's own handlers: a key it used is default-prevented).
     * @param {Key} event
     * @param {Focused|null} focused the focused element
     * @param {boolean} onPicture whether the key went to the picture (the canvas has the focus)
     */
    keyDown(event, focused, onPicture) {
      pointing = false;
      if (onPicture) canvasKey(event);
      if (event.defaultPrevented || doors.practicing()) return;
      tourKey(event, focused);
      // Undo and redo: Ctrl+Z, Ctrl+Shift+Z, Ctrl+Y; a text field keeps its own undo.
      const action = event.defaultPrevented ? null : historyKey(event, focused);
      if (!action) return;
      event.preventDefault();
      doors[action]();
    },
  };
}
