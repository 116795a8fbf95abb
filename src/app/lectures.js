// Which lecture the page plays, and where it came from: the built-in tour, or one named by the URL
// (?lecture=<a .json beside the page>, ?lecture=z:<the lecture itself, packed>, ?lecture=draft: the one being
// edited in this browser), a file, or the editor. One owner: the tour, the editor and the presenter view ask
// it and follow its changes. DOM-free: main.js hands it fetch and storage, so node tests drive it with fakes.
import { BUILTIN_LECTURE, BUILTIN_STEPS } from '../lecture/builtin.js';
import { LECTURE_LIMITS, bytesText, readLecture } from '../lecture/format.js';
import { PACKED_PREFIX, unpackLecture } from '../lecture/pack.js';
import { playSteps } from '../lecture/play.js';
import { t } from '../i18n/i18n.js';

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
      return { lecture: null, source: 'draft', messages: [t('lecture-url-no-draft')] };
    }
    return { ...readLecture(text, { name: t('lecture-name-editing') }), source: 'draft' };
  }
  if (value.startsWith(PACKED_PREFIX)) return { ...(await unpackLecture(value)), source: 'link' };
  const name = t('lecture-name-url', { name: value.slice(0, 80) });
  /** @param {string} id @param {import('../i18n/i18n.js').Args} [args] */
  const fail = (id, args) => ({ lecture: null, source: /** @type {LectureSource} */ ('url'), messages: [t(id, { name, ...args })] });
  if (value.trim() === '') return fail('lecture-url-empty');
  if (/^[a-z][a-z0-9+.-]*:|^\/\//i.test(value.trim())) return fail('lecture-url-not-beside');
  const page = new URL(href);
  const url = new URL(value, href);
  if (page.protocol === 'file:') return fail('lecture-url-from-file');
  if (url.origin !== page.origin) return fail('lecture-url-other-origin');
  let response;
  try {
    response = await fetch(url.href);
  } catch (error) {
    return fail('lecture-url-fetch-failed', { error: /** @type {Error} */ (error).message });
  }
  if (!response.ok) return fail(response.status === 404 ? 'lecture-url-not-found' : 'lecture-url-http-error', { status: String(response.status) });
  const length = Number(response.headers.get('content-length'));
  if (length > LECTURE_LIMITS.bytes) return fail('lecture-url-too-big', { size: bytesText(length), limit: bytesText(LECTURE_LIMITS.bytes) });
  const read = readLecture(await response.text(), { name });
  return {
    ...read, source: 'url',
    messages: read.messages.map((message) => t('lecture-url-message', { message })).concat(read.lecture ? [] : [t('lecture-url-showed-tour')]),
  };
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
