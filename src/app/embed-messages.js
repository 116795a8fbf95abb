// The message protocol of an embedded page (?embed, src/ui/embed.js): the page that holds the iframe
// (a slide deck, a course page) posts requests with window.postMessage, and the page answers each one
// with a reply posted back to the requesting window. DOM-free: what is a request for us, whether it is
// well formed and small enough, and what to answer; src/ui/embed.js listens and posts.
//
// Requests (host → page), plain objects; `id` is optional (a string of at most 64 characters or a
// finite number) and is echoed in the reply, null when absent:
//   { type: 'phong:set', id, patch }    merges `patch` like window.demo.set(patch): validate(), as a link
//                                       is; replied to once the frame that shows it is drawn
//   { type: 'phong:get', id }           asks for the current state
//   { type: 'phong:preset', id, name }  loads a preset, as the tour's step menu does (its caption shows)
//   { type: 'phong:step', id, step }    opens step `step` (1 to the number of steps) of the lecture the page
//                                       plays (?lecture=, else the built-in tour), as Next and Previous do
// Replies (page → host), each with `messages`, a list of plain strings (never HTML):
//   { type: 'phong:result', id, messages }  the request was carried out; messages name every field that
//                                           was clamped, ignored or kept (validate()'s words), [] if none
//   { type: 'phong:state', id, state, messages }  the state (plain JSON, the shape docs/links.md shows)
//   { type: 'phong:error', id, messages }   the request was refused whole; the state is unchanged
// And once, when the first frame is drawn: { type: 'phong:ready', protocol: 1 } to window.parent.
//
// Ignored without a reply (so other scripts' messages, a reply's echo or a loop between two pages cost
// nothing): anything that is not a plain object whose own `type` is a string starting 'phong:', and our
// own reply types. Everything else gets exactly one reply. Nothing in a message is evaluated or
// inserted as HTML; a patch reaches the state only through validate().
import { PRESETS } from '../scene/presets.js';
import { t } from '../i18n/i18n.js';

/** The protocol's version, in the ready message. */
export const PROTOCOL_VERSION = 1;
export const PREFIX = 'phong:';
export const REQUEST_TYPES = ['phong:set', 'phong:get', 'phong:preset', 'phong:step'];
export const REPLY_TYPES = ['phong:result', 'phong:state', 'phong:error', 'phong:ready'];

/**
 * The most a request may weigh, in size units: every value (string, number, boolean, null, object or
 * list) counts 1, and every string and object key adds its length. A whole state with 8 lights is about
 * 900; a list of 10 000 empty lights is about 10 000 (validate() keeps the first 8); a 1 MB string is
 * refused. Measuring stops as soon as the limit is passed, so a huge request costs little more than
 * the browser's own copy of it.
 */
export const MAX_REQUEST_SIZE = 65536;
/** The longest string id. */
export const MAX_ID_LENGTH = 64;

/** The fields each request type may have. */
/** @type {Record<string, string[]>} */
const FIELDS = {
  'phong:set': ['type', 'id', 'patch'],
  'phong:get': ['type', 'id'],
  'phong:preset': ['type', 'id', 'name'],
  'phong:step': ['type', 'id', 'step'],
};

/**
 * @typedef {object} Door what the page does for a request (main.js: the app's own doors)
 * @property {(patch: object) => Promise<{messages: string[]}>} set window.demo.set: validates, draws,
 *   resolves once the frame is drawn
 * @property {() => object} get the current (valid) state
 * @property {(name: string) => Promise<unknown>} preset loads a preset (a name of PRESETS)
 * @property {(at: number) => Promise<unknown>} step opens a step of the lecture played (0-based, within it)
 * @property {() => number} steps how many steps the lecture played has
 *
 * @typedef {{type: string, id: string|number|null, messages: string[], state?: object}} Reply
 */

/**
 * A plain object: what JSON or a structured clone of one makes (not a list, a Map, a Date, …).
 * @param {unknown} value @returns {boolean}
 */
export function isPlainObject(value) {
  if (typeof value !== 'object' || value === null || Array.isArray(value)) return false;
  const proto = Object.getPrototypeOf(value);
  return proto === Object.prototype || proto === null;
}

/** @param {string} text @param {number} [max] */
const clip = (text, max = 40) => (text.length > max ? `${text.slice(0, max)}…` : text);
/** @param {string} path @param {string} key */
const keyPath = (path, key) => (/^[A-Za-z_$][\w$]*$/.test(key) ? `${path}.${key}` : `${path}[${JSON.stringify(clip(key))}]`);

/** What kind of value this is, in a message: never the value itself beyond a clipped string. @param {unknown} value */
function kind(value) {
  if (value === null || value === undefined || typeof value === 'number' || typeof value === 'boolean') return String(value);
  if (typeof value === 'string') return t('embed-kind-string', { text: clip(value) });
  if (Array.isArray(value)) return t('embed-kind-list');
  if (typeof value === 'object') return isPlainObject(value) ? t('embed-kind-object') : t('embed-kind-class', { name: Object.prototype.toString.call(value).slice(8, -1) });
  return t('app-value-kind', { kind: typeof value });
}

/**
 * Checks that a value is plain data (objects, lists without holes, strings, numbers, booleans, null,
 * undefined) no larger than `limit` size units (MAX_REQUEST_SIZE). Iterative, and it stops at the
 * first problem: a deep, huge or self-referencing value (a structured clone may hold cycles; they
 * count as ever larger) costs at most about `limit` steps.
 * @param {unknown} value
 * @param {number} [limit]
 * @param {string} [name] the value's name in the message
 * @returns {string|null} what is wrong, or null
 */
export function checkPlainData(value, limit = MAX_REQUEST_SIZE, name = 'request') {
  let size = 0;
  const tooLarge = () => t('embed-too-large', { name, limit: String(limit) });
  /** @type {[unknown, string][]} */
  const stack = [[value, name]];
  while (stack.length > 0) {
    const [v, path] = /** @type {[unknown, string]} */ (stack.pop());
    size += 1;
    if (typeof v === 'string') size += v.length;
    if (size > limit) return tooLarge();
    if (typeof v !== 'object' || v === null) continue;
    if (Array.isArray(v)) {
      if (Object.getPrototypeOf(v) !== Array.prototype) return t('embed-not-plain-list', { path, kind: kind(v) });
      if (size + v.length > limit) return tooLarge();
      for (let i = v.length - 1; i >= 0; i--) {
        // A structured clone keeps a list's holes, and validate() would keep them as holes.
        if (!(i in v)) return t('embed-holes', { path, entry: String(i) });
        stack.push([v[i], `${path}[${i}]`]);
      }
      continue;
    }
    if (!isPlainObject(v)) return t('embed-not-plain', { path, kind: kind(v) });
    for (const key in v) {
      if (!Object.hasOwn(v, key)) continue;
      size += key.length;
      if (size + stack.length > limit) return tooLarge();
      stack.push([/** @type {Record<string, unknown>} */ (v)[key], keyPath(path, key)]);
    }
  }
  return null;
}

/** The target origin for a reply to a message from `origin`: an opaque origin ('null': a file:// page,
 * a sandboxed frame) can only be named '*'; the reply still goes only to the window that asked. */
export const replyOrigin = (/** @type {string} */ origin) => (origin === 'null' || !origin ? '*' : origin);

/** The ready message, posted to window.parent once the first frame is drawn. */
export const readyMessage = () => ({ type: 'phong:ready', protocol: PROTOCOL_VERSION });

/**
 * @typedef {{kind: 'ignore'}
 *   | {kind: 'error', id: string|number|null, messages: string[]}
 *   | {kind: 'set', id: string|number|null, patch: object, messages: string[]}
 *   | {kind: 'get', id: string|number|null, messages: string[]}
 *   | {kind: 'preset', id: string|number|null, name: string, messages: string[]}
 *   | {kind: 'step', id: string|number|null, step: number, messages: string[]}} Request
 */

/**
 * Reads a message's data as a request. Never throws, never evaluates anything.
 * @param {unknown} data a MessageEvent's data (a structured clone)
 * @returns {Request}
 */
export function readRequest(data) {
  // Not for us: other scripts' messages, and our own replies (never answered, so two pages cannot loop).
  if (!isPlainObject(data)) return { kind: 'ignore' };
  const record = /** @type {Record<string, unknown>} */ (data);
  const type = Object.hasOwn(record, 'type') ? record.type : undefined;
  if (typeof type !== 'string' || !type.startsWith(PREFIX) || REPLY_TYPES.includes(type)) return { kind: 'ignore' };
  const rawId = Object.hasOwn(record, 'id') ? record.id : null;
  const idOk = rawId === null || (typeof rawId === 'number' && Number.isFinite(rawId)) ||
    (typeof rawId === 'string' && rawId.length <= MAX_ID_LENGTH);
  const id = idOk ? /** @type {string|number|null} */ (rawId) : null;
  const refuse = (/** @type {string[]} */ ...messages) => /** @type {Request} */ ({ kind: 'error', id, messages });
  // Size first: nothing below reads more than a few fields of a request that passed it.
  const problem = checkPlainData(data);
  if (problem) return refuse(problem);
  if (!idOk) return refuse(t('embed-bad-id', { max: String(MAX_ID_LENGTH), got: kind(rawId) }));
  if (!Object.hasOwn(FIELDS, type)) {
    return refuse(t('embed-unknown-type', { type: clip(type), types: REQUEST_TYPES.join(', ') }));
  }
  const messages = Object.keys(record).filter((key) => !FIELDS[type].includes(key))
    .map((key) => t('embed-unknown-field', { key: clip(key) }));
  if (type === 'phong:get') return { kind: 'get', id, messages };
  if (type === 'phong:preset') {
    const { name } = record;
    if (typeof name === 'string' && Object.hasOwn(PRESETS, name)) return { kind: 'preset', id, name, messages };
    return refuse(t('embed-bad-name', { presets: Object.keys(PRESETS).join(', '), got: kind(name) }));
  }
  if (type === 'phong:step') {
    const { step } = record;
    if (typeof step === 'number' && Number.isInteger(step) && step >= 1) return { kind: 'step', id, step, messages };
    return refuse(t('embed-bad-step', { got: kind(step) }));
  }
  if (!Object.hasOwn(record, 'patch')) return refuse(t('embed-no-patch'));
  const { patch } = record;
  if (!isPlainObject(patch)) return refuse(t('embed-bad-patch', { got: kind(patch) }));
  return { kind: 'set', id, patch: /** @type {object} */ (patch), messages };
}

/**
 * The reply to a message, or null for one that is not ours (no reply). A set's reply comes once its
 * frame is drawn.
 * @param {unknown} data
 * @param {Door} door
 * @returns {Promise<Reply>|null}
 */
export function answerRequest(data, door) {
  const request = readRequest(data);
  if (request.kind === 'ignore') return null;
  const { id } = request;
  const failed = (/** @type {Error|undefined} */ error) => ({ type: 'phong:error', id, messages: [t('embed-failed', { error: String(error?.message ?? error) })] });
  switch (request.kind) {
    case 'error': return Promise.resolve({ type: 'phong:error', id, messages: request.messages });
    case 'get': return Promise.resolve({ type: 'phong:state', id, state: door.get(), messages: request.messages });
    case 'preset':
      return Promise.resolve().then(() => door.preset(request.name))
        .then(() => ({ type: 'phong:result', id, messages: request.messages }), failed);
    case 'step': {
      const count = door.steps();
      if (request.step > count) return Promise.resolve({ type: 'phong:error', id, messages: [t('embed-step-range', { step: String(request.step), count: String(count) })] });
      return Promise.resolve().then(() => door.step(request.step - 1))
        .then(() => ({ type: 'phong:result', id, messages: request.messages }), failed);
    }
    case 'set':
      return Promise.resolve().then(() => door.set(request.patch))
        .then((result) => ({ type: 'phong:result', id, messages: [...request.messages, ...result.messages] }), failed);
    default: return null;
  }
}
