// The presenter view: a second window of the page (?presenter, opened by the "Presenter view" button or
// N) that shows the instructor the current step with its picture and controls, the next step, the step's
// notes and a clock, and keeps the audience window in step (src/app/presenter-sync.js has the protocol).
// While a presenter window is open the audience window shows only the picture, the caption and the step's
// panel (class `audience` on its <html>); the presenter window has class `presenter` (src/ui/presenter.css).
// Both windows take the clicker and every control; a press the step's activity takes (a stage, a reveal)
// is passed on as a press, everything else as the scene the press made.
import { encodeHash } from '../scene/url.js';
import { h, setHidden, setText } from './dom.js';
import { LANGUAGE_KEY, language, languageTag, pickLanguage, t, tAttr } from '../i18n/i18n.js';

/** The window name the presenter view opens in: a second press finds the same window. */
export const PRESENTER_WINDOW = 'phong-presenter';

/** The new window's size: a laptop's screen beside the projector's. */
const WINDOW_FEATURES = 'popup,width=1366,height=768';

/** How often the clock's words are written, in ms. */
const CLOCK_MS = 1000;

/**
 * The presenter's clock, in words: the time since the lecture started as m:ss, or h:mm:ss from an hour.
 * @param {number} ms elapsed milliseconds (negative or not finite: 0)
 */
export function elapsedText(ms) {
  const total = Number.isFinite(ms) && ms > 0 ? Math.floor(ms / 1000) : 0;
  const [h, m, s] = [Math.floor(total / 3600), Math.floor(total / 60) % 60, total % 60];
  const two = (/** @type {number} */ n) => String(n).padStart(2, '0');
  return h > 0 ? `${h}:${two(m)}:${two(s)}` : `${m}:${two(s)}`;
}

/**
 * Whether the page is the presenter view (?presenter).
 * @param {string} search location.search
 */
export const readPresenterQuery = (search) => new URLSearchParams(search).has('presenter');

/**
 * The presenter view's address: this page with its query and hash, plus ?presenter, without ?present
 * (the presenter window has its own layout), and with ?lang= when a language is given: the window this
 * page opens speaks this page's language (openerLanguage says when it must be told). It is no link to
 * share: only this page opens it.
 * @param {string} href the current address, its hash written
 * @param {string} [lang] the opener's language (src/i18n/i18n.js language())
 */
export function presenterUrl(href, lang) {
  const url = new URL(href);
  const query = new URLSearchParams(url.search);
  query.delete('present');
  query.delete('presenter');
  if (lang) query.set('lang', lang);
  const rest = query.toString();
  url.search = `?presenter${rest ? `&${rest}` : ''}`;
  return url.href;
}

/**
 * The language a window this page opens must be told (?lang=), or null when it would pick this page's
 * language by itself: from the same storage and the same browser, as src/ui/language.js picks it. A
 * language this page took from ?lang= (a test locale among them) is told.
 * @param {Window} view
 * @returns {string|null}
 */
export function openerLanguage(view) {
  let stored = null;
  try { stored = view.localStorage?.getItem(LANGUAGE_KEY) ?? null; } catch { /* refused: the window picks without it too */ }
  const own = pickLanguage({ query: null, stored, browser: view.navigator?.languages ?? [] }).code;
  return own === language() ? null : language();
}

/**
 * The app's doors the presenter view uses (src/app/app.js).
 * @typedef {{readonly state: import('../scene/state.js').State, readonly base: string, readonly playing: boolean,
 *   openHash(hash: string): unknown, play(on: boolean): void}} App
 * @typedef {ReturnType<typeof import('./tour.js').createTour>} Tour
 * @typedef {{hash: string, step: number, playing: boolean}} Shown what a window shows, as the other follows it
 * @typedef {object} Doors this window's side of the protocol (src/app/presenter-sync.js' SyncDoors)
 * @property {() => Shown} shown
 * @property {(shown: Shown) => boolean} apply
 * @property {(delta: number) => void} press
 * @property {(connected: boolean) => void} presence
 * @property {(started: number) => void} clock
 * @property {() => number|null} started
 * @property {PresenterOptions['lecture']} [lecture]
 * @typedef {{report(): void, pressed(delta: number, at: number): void, clockStarted(): void, visible(on: boolean): void,
 *   close(): void}} Sync this window's end of the protocol
 *
 * @typedef {object} PresenterOptions
 * @property {HTMLElement} root the <html>
 * @property {Tour} tour the tour's box (its at, goTo, steps)
 * @property {() => App} app the app, once it is made
 * @property {HTMLElement} tourBox the tour's box, which the presenter's blocks go around
 * @property {(role: 'audience'|'presenter', doors: Doors) => Sync|null} connect opens this window's end of the
 *   protocol (null: the browser cannot)
 * @property {() => string} link the current address, its hash written
 * @property {(messages: string[]) => void} notify a message that changes no state
 * @property {{active(): ({source: string, lecture: object}|null), adopt(lecture: object, source: string): boolean}} [lecture]
 *   the active lecture (main.js' lectures), when there is one to keep in step
 * @property {Window} [view] the window (tests of this module pass none)
 */

/**
 * @param {PresenterOptions} options
 */
export function createPresenter({ root, tour, app, tourBox, connect, link, notify, lecture, view = window }) {
  const role = readPresenterQuery(view.location.search) ? 'presenter' : 'audience';
  const Channel = 'BroadcastChannel' in view;
  /** @type {Sync|null} */
  let sync = null;
  /** @type {string|null} the link while the object turns: the turn's start, as the URL has it */
  let held = null;
  /** @type {number|null} when the lecture started (ms since 1970): the presenter's clock */
  let started = role === 'presenter' ? Date.now() : null;
  /** @type {Window|null} */
  let opened = null;

  const hashNow = () => encodeHash(app().state, app().base);
  const shownHash = () => (app().playing && held !== null ? held : (held = hashNow()));

  /** @type {Doors} */
  const doors = {
    shown: () => ({ hash: shownHash(), step: tour.at, playing: app().playing }),
    apply(shown) {
      let changed = false;
      if (shown.step !== tour.at && shown.step < tour.steps().length) {
        tour.goTo(shown.step);
        changed = true;
      }
      if (shownHash() !== shown.hash) {
        app().openHash(`#${shown.hash}`);
        held = hashNow();
        changed = true;
      }
      if (shown.playing !== app().playing) {
        app().play(shown.playing);
        changed = true;
      }
      return changed;
    },
    press: (delta) => tour.go(delta),
    presence: (on) => connected(on),
    clock: (time) => { started = time; showClock(); },
    started: () => started,
    ...(lecture ? { lecture } : {}),
  };

  const start = () => {
    if (sync) return;
    sync = connect(role, doors);
    sync?.report(); // this window's own start: what it shows before it hears the other window
    sync?.visible(!view.document.hidden);
  };
  // A window that goes says so; one that comes back from the back-forward cache says hello again.
  view.addEventListener('pagehide', () => { sync?.close(); sync = null; });
  view.addEventListener('pageshow', (event) => { if (/** @type {PageTransitionEvent} */ (event).persisted) start(); });
  view.document.addEventListener('visibilitychange', () => sync?.visible(!view.document.hidden));

  /** The clicker and the page's keys: a press the step's activity took travels as a press. @param {number} delta */
  const go = (delta) => {
    const at = tour.at;
    const before = hashNow();
    tour.go(delta);
    if (tour.at === at && hashNow() === before) sync?.pressed(delta, at);
  };

  // The presenter window's own blocks: the clock and the clicker's buttons above the step, the notes and
  // the next step under it.
  const time = h('span', { id: 'presenter-time', class: 'presenter-figure' });
  const elapsed = h('span', { id: 'presenter-elapsed', class: 'presenter-figure', role: 'timer', 'aria-label': tAttr('lecture-presenter-elapsed', 'aria-label') });
  const status = h('p', { id: 'presenter-status', class: 'presenter-status', role: 'status' });
  const notesText = h('p', { id: 'presenter-notes-text', class: 'presenter-notes-text' });
  const nextTitle = h('p', { id: 'presenter-next-title', class: 'presenter-next-title' });
  const nextCaption = h('p', { id: 'presenter-next-caption', class: 'presenter-next-caption' });
  const previous = h('button', { type: 'button', id: 'presenter-previous', 'aria-keyshortcuts': 'ArrowLeft PageUp', onclick: () => go(-1) }, t('lecture-presenter-previous'));
  const next = h('button', { type: 'button', id: 'presenter-next', 'aria-keyshortcuts': 'ArrowRight PageDown', onclick: () => go(1) }, t('lecture-presenter-next'));
  let shownClock = '';
  function showClock() {
    const now = Date.now();
    const text = `${new Date(now).toLocaleTimeString(languageTag(), { hour: '2-digit', minute: '2-digit' })} ${elapsedText(now - (started ?? now))}`;
    if (text === shownClock) return;
    shownClock = text;
    setText(time, text.slice(0, text.lastIndexOf(' ')));
    setText(elapsed, text.slice(text.lastIndexOf(' ') + 1));
  }
  const connected = (/** @type {boolean} */ on) => {
    if (role === 'audience') root.classList.toggle('audience', on);
    else setText(status, t(on ? 'lecture-presenter-connected' : 'lecture-presenter-alone'));
  };

  if (role === 'presenter') {
    root.classList.add('presenter');
    view.document.title = t('lecture-presenter-window-title', { title: view.document.title });
    const restart = h('button', {
      type: 'button', id: 'presenter-restart',
      onclick: () => { started = Date.now(); showClock(); sync?.clockStarted(); },
    }, t('lecture-presenter-restart'));
    tourBox.before(h('section', { id: 'presenter-bar', class: 'presenter-bar', 'aria-label': tAttr('lecture-presenter-bar', 'aria-label') },
      h('p', { class: 'presenter-clock' }, h('span', { class: 'presenter-label' }, `${t('lecture-presenter-time')} `), time,
        h('span', { class: 'presenter-label' }, ` ${t('lecture-presenter-elapsed')} `), elapsed, ' ', restart),
      h('div', { class: 'presenter-nav' }, previous, next),
      status));
    tourBox.after(
      h('section', { id: 'presenter-notes', class: 'presenter-notes', 'aria-labelledby': 'presenter-notes-title' },
        h('h2', { id: 'presenter-notes-title' }, t('lecture-presenter-notes')), notesText),
      h('section', { id: 'presenter-coming', class: 'presenter-coming', 'aria-labelledby': 'presenter-coming-title' },
        h('h2', { id: 'presenter-coming-title' }, t('lecture-presenter-coming')), nextTitle, nextCaption));
    connected(false);
    showClock();
    view.setInterval(showClock, CLOCK_MS);
  } else if (Channel) {
    // After Leave and the room's QR code, in presentation mode's row of buttons: an instructor's tool, in short.
    const place = ['qr-open-present', 'leave-presentation', 'present'].map((id) => view.document.getElementById(id)).find(Boolean);
    place?.after(h('button', {
      type: 'button', id: 'presenter-open', class: 'tour-tool', 'aria-keyshortcuts': 'N',
      title: tAttr('lecture-presenter-open', 'title'),
      onclick: () => open(),
    }, t('lecture-presenter-open')));
  }

  let shownAt = -1;
  /** The presenter's words for the step: its notes, and the next step's title and caption. */
  const showStep = () => {
    const at = tour.at;
    if (role !== 'presenter' || at === shownAt) return;
    shownAt = at;
    const steps = tour.steps();
    const notes = steps[at]?.notes ?? '';
    setText(notesText, notes || t('lecture-presenter-no-notes'));
    notesText.classList.toggle('presenter-empty', !notes);
    const coming = steps[at + 1];
    setText(nextTitle, coming ? `${at + 2}. ${coming.title}` : t('lecture-presenter-last'));
    setText(nextCaption, coming?.caption ?? '');
    setHidden(nextCaption, !coming);
    if (previous.disabled !== (at === 0)) previous.disabled = at === 0;
    if (next.disabled !== !coming) next.disabled = !coming;
  };

  /** Opens the presenter window, or brings it to the front. */
  function open() {
    if (role === 'presenter') return;
    if (!Channel) {
      notify([t('lecture-presenter-no-channel')]);
      return;
    }
    if (opened && !opened.closed) { opened.focus(); return; }
    const url = presenterUrl(link(), openerLanguage(view) ?? undefined);
    opened = view.open(url, PRESENTER_WINDOW, WINDOW_FEATURES);
    if (!opened) notify([t('lecture-presenter-blocked', { url })]);
  }

  return {
    role,
    /** The panels show a change: the presenter's words follow, and the other window is told. */
    update() {
      start();
      showStep();
      sync?.report();
    },
    /** Play started or stopped: the turn's start is the link while it turns. @param {boolean} on */
    playing(on) {
      if (on) held = hashNow();
      sync?.report();
    },
    /** The page's keys' tour: Next and Previous through the presenter's clicker. */
    keys: { go, reset: () => tour.reset() },
    open,
  };
}
