// Which lecture the page plays, and where it came from: the built-in tour, or one named by the URL
// (?lecture=<a .json beside the page>, ?lecture=z:<the lecture itself, packed>, ?lecture=draft: the one being
// edited in this browser), a file, or the editor. One owner: the tour, the editor and the presenter view ask
// it and follow its changes. DOM-free: main.js hands it fetch and storage, so node tests drive it with fakes.
import { BUILTIN_LECTURE, BUILTIN_STEPS } from '../lecture/builtin.js';
import { LECTURE_LIMITS, bytesText, readLecture } from '../lecture/format.js';
import { PACKED_PREFIX, unpackLecture } from '../lecture/pack.js';
import { playSteps } from '../lecture/play.js';

/** Where the lecture being edited is kept in this browser (localStorage): its document, as writeLecture writes it. */
export const DRAFT_KEY = 'phong.lecture.draft';

/** ?lecture=draft: the lecture being edited, from this browser's storage. */
export const DRAFT = 'draft';

/**
 * @typedef {import('../lecture/format.js').LectureData} LectureData
 * @typedef {'builtin'|'draft'|'file'|'link'|'url'} LectureSource builtin: the tour; draft: the editor's;
 *   file: opened from a file; link: packed in the URL; url: a .json beside the page
 * @typedef {{lecture: LectureData, source: LectureSource, steps: import('../lecture/play.js').PlayStep[],
 *   query: string|null}} ActiveLecture query: what ?lecture= says to open it again (null: the tour, or a file)
 */

/**
 * The ?lecture= parameter of a query, or null.
 * @param {string} search location.search
 */
export const lectureQuery = (search) => new URLSearchParams(search).get('lecture');

/**
 * Opens what a ?lecture= parameter names. Never throws: what went wrong is in the messages, and the lecture
 * is null (the page goes on with the tour).
 * @param {string} value the parameter
 * @typedef {{ok: boolean, status: number, headers: {get(name: string): string|null}, text(): Promise<string>}} Fetched
 * @param {{fetch: (url: string) => Promise<Fetched>, href: string, storage: {getItem(key: string): string|null}|null}} doors
 *   href: the page's address
 * @returns {Promise<{lecture: LectureData|null, source: LectureSource, messages: string[]}>}
 */
export async function openLectureQuery(value, { fetch, href, storage }) {
  if (value === DRAFT) {
    const text = storage?.getItem(DRAFT_KEY) ?? null;
    if (text === null) {
      return { lecture: null, source: 'draft', messages: ['URL: lecture=draft: no lecture is being edited in this browser (a draft lives in the browser it was made in); showed the built-in tour'] };
    }
    return { ...readLecture(text, { name: 'the lecture being edited' }), source: 'draft' };
  }
  if (value.startsWith(PACKED_PREFIX)) return { ...(await unpackLecture(value)), source: 'link' };
  const name = `the lecture "${value.slice(0, 80)}"`;
  /** @param {string} text */
  const fail = (text) => ({ lecture: null, source: /** @type {LectureSource} */ ('url'), messages: [`URL: lecture: ${name} ${text}; showed the built-in tour`] });
  if (value.trim() === '') return fail('is empty (?lecture= takes the address of a lecture\'s .json file beside the page)');
  if (/^[a-z][a-z0-9+.-]*:|^\/\//i.test(value.trim())) {
    return fail('is not an address beside the page: ?lecture= takes a relative address such as lectures/week3.json (or a lecture packed in the link)');
  }
  const page = new URL(href);
  const url = new URL(value, href);
  if (page.protocol === 'file:') return fail('cannot be fetched by a page opened from a file: open it with "Open lecture" instead');
  if (url.origin !== page.origin) return fail('is not beside the page');
  let response;
  try {
    response = await fetch(url.href);
  } catch (error) {
    return fail(`could not be fetched (${/** @type {Error} */ (error).message})`);
  }
  if (!response.ok) return fail(response.status === 404 ? 'was not found (HTTP 404)' : `could not be fetched (HTTP ${response.status})`);
  const length = Number(response.headers.get('content-length'));
  if (length > LECTURE_LIMITS.bytes) return fail(`is ${bytesText(length)}, over the limit of ${bytesText(LECTURE_LIMITS.bytes)} for a lecture`);
  const read = readLecture(await response.text(), { name });
  return { ...read, source: 'url', messages: read.messages.map((m) => `URL: lecture: ${m}`).concat(read.lecture ? [] : ['URL: lecture: showed the built-in tour']) };
}

/**
 * @param {{onChange?: (active: ActiveLecture) => void}} [options]
 */
export function createLectures({ onChange } = {}) {
  /** @type {ActiveLecture} */
  let active = { lecture: BUILTIN_LECTURE, source: 'builtin', steps: BUILTIN_STEPS, query: null };
  /** @type {((active: ActiveLecture) => void)[]} */
  const listeners = onChange ? [onChange] : [];
  return {
    /** @returns {ActiveLecture} */
    active: () => active,
    /** @returns {boolean} whether the built-in tour is played */
    get builtin() { return active.source === 'builtin'; },
    /**
     * Plays a lecture from now on (a lecture without steps plays the built-in tour).
     * @param {LectureData} lecture
     * @param {LectureSource} source
     * @param {string|null} [query] what ?lecture= says to open it again
     */
    play(lecture, source, query = null) {
      active = lecture.steps.length > 0
        ? { lecture, source, steps: playSteps(lecture), query }
        : { lecture: BUILTIN_LECTURE, source: 'builtin', steps: BUILTIN_STEPS, query: null };
      for (const listener of listeners) listener(active);
    },
    /** Back to the built-in tour. */
    builtinTour() {
      this.play(BUILTIN_LECTURE, 'builtin');
    },
    /** @param {(active: ActiveLecture) => void} listener called after each play() */
    onChange(listener) {
      listeners.push(listener);
    },
  };
}
