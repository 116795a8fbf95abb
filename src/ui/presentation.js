// Presentation mode, for a projector: the picture fills the window's height, and beside it the tour's
// step, caption, equation and the step's values in large type (the layout is in style.css, under
// html.presenting). Entered by the Present button, the P key or ?present in the URL; Escape, the
// Leave button or leaving full screen ends it. The URL's query says whether it is on, so a link
// opens the page the way it was shared.
import { t } from '../i18n/i18n.js';
import { h } from './dom.js';

/**
 * @param {{root: HTMLElement, button: HTMLButtonElement, location: Location, history: History}} page
 *   root: the element that gets the class `presenting` (the <html>, so rem sizes scale with it);
 *   button: the Present button, which its owner wires to toggle(); the canvas follows the new layout
 *   through its ResizeObserver
 */
export function createPresentation({ root, button, location, history }) {
  // Present and Leave swap places; their hidden flags, set here, decide which shows.
  const leave = h('button', { type: 'button', id: 'leave-presentation', 'aria-keyshortcuts': 'Escape', hidden: true }, t('controls-leave-presentation'));
  button.after(leave);

  const query = () => new URLSearchParams(location.search);
  let on = false;

  /**
   * @param {boolean} value presenting or not
   * @param {{fullscreen?: boolean, focus?: boolean}} [how]
   */
  function set(value, { fullscreen = false, focus = true } = {}) {
    if (value === on) return;
    on = value;
    root.classList.toggle('presenting', on);
    button.hidden = on;
    leave.hidden = !on;
    const search = query();
    if (on) search.set('present', ''); else search.delete('present');
    const text = search.toString().replace(/(^|&)present=(?=&|$)/, '$1present');
    history.replaceState(history.state, '', `${location.pathname}${text ? `?${text}` : ''}${location.hash}`);
    // Full screen only on a person's gesture (a browser refuses it otherwise), and never required.
    if (on && fullscreen && document.fullscreenEnabled && !document.fullscreenElement) {
      document.documentElement.requestFullscreen().catch(() => {});
    }
    if (!on && document.fullscreenElement) document.exitFullscreen().catch(() => {});
    if (focus) (on ? leave : button).focus({ preventScroll: true });
  }

  leave.addEventListener('click', () => set(false));
  // Escape in full screen leaves full screen without a keydown reaching the page: leave with it.
  document.addEventListener('fullscreenchange', () => { if (!document.fullscreenElement) set(false); });
  if (query().has('present')) set(true, { focus: false });

  return {
    get on() { return on; },
    /** @param {boolean} [fullscreen] whether to ask for full screen (from a key press) */
    toggle: (fullscreen = false) => set(!on, { fullscreen }),
    leave: () => set(false),
  };
}
