// The URL hash holds the scene, so a link restores it exactly:
//   #v=2&preset=<name>              a named preset, as it is today (the point of the lecture)
//   #v=2&preset=<name>&state=<JSON> what differs from that preset as link format 2 defined it (what the
//                                   page writes): the same scene for as long as the page reads format 2
//   #state=<JSON>                   a patch over the default preset (older, full links read the same)
//   #step=<n>                       the guided tour's step n, read but never written: the page writes the
//   #v=3&step=<n>                   step's preset name, which outlives a reordering. n counts in the tour
//                                   of the link's format (without v, format 1's 21 steps; link-format.js)
// v is the link format (src/scene/link-format.js: its presets and migrations); a link without one is
// format 1, as every link written before v existed. Everything read from the hash goes through
// validate(); nothing is inserted as HTML or evaluated.
import { DEFAULT_PRESET, PRESETS } from './presets.js';
import { diffState, validate } from './state.js';
import { FILE_KIND } from './meshes.js';
import { LINKS, migrate, numberingAt, presetAt, readVersion } from './link-format.js';
import { t, tAttr } from '../i18n/i18n.js';

/** Longer hashes are ignored whole: no scene needs more, and parsing one costs time. */
export const MAX_HASH_LENGTH = 16384;

/**
 * The hash for a state: the link format, the preset it started from, and only what differs from that
 * preset, so a link is short enough to read and paste into a slide. JSON punctuation that a URL
 * fragment may hold ({ } [ ] : ,) is left as it is; the rest is percent-encoded.
 * @param {import('./state.js').State} state a valid state
 * @param {string} [base] the preset the state was made from (DEFAULT_PRESET if omitted)
 * @param {import('./link-format.js').LinkTable} [table] the page's presets and format (tests make others)
 * @returns {string} the hash, without the leading '#'
 */
export function encodeHash(state, base = DEFAULT_PRESET, table = LINKS) {
  const head = `v=${table.version}&preset=${base}`;
  const patch = diffState(table.presetState(base), withoutFile(state, base, table));
  if (Object.keys(patch).length === 0) return head;
  const json = encodeURIComponent(JSON.stringify(patch)).replace(/%(7B|7D|5B|5D|3A|2C)/g, (code) => decodeURIComponent(code));
  return `${head}&state=${json}`;
}

/**
 * An opened OBJ file is not in a link (a link holds numbers, not a mesh): a state showing one is
 * linked with the base preset's mesh in its place.
 * @param {import('./state.js').State} state
 * @param {string} base
 * @param {import('./link-format.js').LinkTable} table
 */
function withoutFile(state, base, table) {
  return state.mesh.kind === FILE_KIND ? { ...state, mesh: { ...state.mesh, kind: table.presetState(base).mesh.kind } } : state;
}

/**
 * What the page says while it shows an opened file.
 * @param {string} base the preset the link names
 */
export const fileNotInLink = (base) => t('app-file-not-in-link', { base, kind: LINKS.presetState(base).mesh.kind });

/**
 * A `+` typed in a hash, read as a person means it: in an exponent (1e+3, 2.5E+2) it is a plus;
 * anywhere else it is a space, as form encoding (and so URLSearchParams) writes one. %2B is always +.
 * @param {string} text one raw parameter
 */
const plusAsMeant = (text) => text.replace(/\+/g, (plus, at) => (/[\d.][eE]$/.test(text.slice(0, at)) && /^\d/.test(text.slice(at + 1)) ? plus : ' '));

/**
 * One raw parameter decoded as far as it can be: every well-formed %-escape (each run of them that makes
 * UTF-8), after plusAsMeant(); a broken one (a link cut inside "%2", "%E2%80" without its last byte, "%ZZ")
 * is kept as typed and reported, so the other parameters of the link still count.
 * @param {string} raw
 * @returns {{text: string, broken: null|{escape: string, cut: boolean}}} cut: the broken escape ends the text
 */
function decodeLoosely(raw) {
  const text = plusAsMeant(raw);
  try {
    return { text: decodeURIComponent(text), broken: null };
  } catch { /* decoded piece by piece below */ }
  let broken = null;
  const decoded = text.replace(/(?:%[0-9A-Fa-f]{2})+|%/g, (run, at) => {
    try {
      if (run !== '%') return decodeURIComponent(run);
    } catch { /* not UTF-8: kept as typed */ }
    const cut = /^(?:%[0-9A-Fa-f]{2})*(?:%[0-9A-Fa-f]?)?$/.test(text.slice(at));
    broken ??= { escape: cut ? text.slice(at) : text.slice(at, at + Math.max(run.length, 3)), cut };
    return run;
  });
  return { text: decoded, broken };
}

/**
 * The parameters of a hash, each decoded with decodeLoosely().
 * @param {string} text the hash without '#'
 * @returns {{key: string, value: string, broken: null|{escape: string, cut: boolean}}[]} broken: the value's
 */
function parameters(text) {
  return text.split('&').filter((part) => part.length > 0).map((part) => {
    const at = part.indexOf('=');
    const value = decodeLoosely(at < 0 ? '' : part.slice(at + 1));
    return { key: decodeLoosely(at < 0 ? part : part.slice(0, at)).text, value: value.text, broken: value.broken };
  });
}

/**
 * Reads a state from a URL hash. Never throws; problems become messages and defaults.
 * @param {string} hash location.hash, with or without the leading '#'
 * @param {import('./link-format.js').LinkTable} [table] the page's presets and format (tests make others)
 * @param {{problems?: boolean}} [options] problems: a message the page would follow with what it did instead
 *   ("; loaded step 1") says the problem alone (its .problem), for a reader that does something else (a
 *   lecture's step is left out)
 * @returns {{state: import('./state.js').State, messages: string[], preset: string|null, base: string}}
 *   preset: the preset shown unchanged (null for a changed or no preset); base: the preset the state
 *   was made from, for the next link
 */
export function decodeHash(hash, table = LINKS, { problems = false } = {}) {
  /** @type {(id: string, args: Record<string, string>) => string} */
  const fellBack = (id, args) => (problems ? tAttr(id, 'problem', args) : t(id, args));
  const text = hash.startsWith('#') ? hash.slice(1) : hash;
  // The default preset, shown as itself: the bare URL opens the tour's first step with its caption.
  /** @param {string[]} messages */
  const fallback = (messages) => ({ state: table.presetState(DEFAULT_PRESET), messages, preset: DEFAULT_PRESET, base: DEFAULT_PRESET });
  if (text.length === 0) return fallback([]);
  if (text.length > MAX_HASH_LENGTH) {
    return fallback([fellBack('app-url-too-long', { length: String(text.length), max: String(MAX_HASH_LENGTH), preset: DEFAULT_PRESET })]);
  }

  const params = parameters(text);
  const get = (/** @type {string} */ name) => params.find(({ key }) => key === name)?.value ?? null;
  const { version, messages } = readVersion(params.filter(({ key }) => key === 'v').map(({ value }) => value), table);
  for (const key of new Set(params.map((p) => p.key))) {
    if (!['preset', 'state', 'step', 'v'].includes(key)) messages.push(t('app-url-unknown-parameter', { key: key.slice(0, 40) }));
    else if (key !== 'v' && params.filter((p) => p.key === key).length > 1) messages.push(t('app-url-repeated', { key }));
  }

  let preset = get('preset');
  const step = get('step');
  if (step !== null && preset === null) {
    const n = /^\d{1,3}$/.test(step.trim()) ? Number(step) : NaN;
    const steps = numberingAt(version, table);
    if (n >= 1 && n <= steps.length) preset = steps[n - 1];
    else {
      const args = { step: step.slice(0, 40), count: String(steps.length), version: String(version), current: String(table.version) };
      messages.push(fellBack(version < table.version ? 'app-url-step-unknown-old' : 'app-url-step-unknown', args));
    }
  } else if (step !== null) {
    messages.push(t('app-url-step-ignored'));
  }
  if (preset !== null && !table.hasPreset(preset)) {
    messages.push(fellBack('app-url-preset-unknown', { preset: preset.slice(0, 40), loaded: DEFAULT_PRESET, presets: Object.keys(PRESETS).join(', ') }));
    preset = null;
  }
  const base = preset ?? DEFAULT_PRESET;

  const json = get('state');
  // Without a patch the link is a preset's name: that point of the lecture as it is today, with its caption.
  if (json === null) return { state: table.presetState(base), messages, preset: base, base };
  // A link cut inside a %-escape (pasted from an e-mail that wrapped it) keeps what is readable: the preset.
  // get('state') found it, so find() does too.
  const { broken } = /** @type {typeof params[number]} */ (
    params.find(({ key }) => key === 'state'));
  if (broken) {
    messages.push(broken.cut ? fellBack('app-url-state-cut', { escape: broken.escape, base }) : fellBack('app-url-state-escape', { escape: broken.escape, base }));
    return { state: table.presetState(base), messages, preset: base, base };
  }
  // A patch is read against the preset as the link's format defined it, in today's shape.
  const baseState = validate(presetAt(base, version, table)).state;
  let patch;
  try {
    patch = JSON.parse(json);
  } catch {
    messages.push(fellBack('app-url-state-json', { base }));
    return { state: table.presetState(base), messages, preset: base, base }; // the preset's name alone
  }
  const migrated = migrate(patch, version, table);
  messages.push(...migrated.messages);
  patch = migrated.raw;
  if (patch?.mesh?.kind === FILE_KIND) {
    patch = { ...patch, mesh: { ...patch.mesh, kind: baseState.mesh.kind } };
    messages.push(t('app-url-state-file', { message: fileNotInLink(base) }));
  }
  const result = validate(patch, baseState);
  // A patched preset is a custom scene: `preset` is null so the page does not show the preset's caption.
  // A patch that changes nothing (only ignored fields, or the preset's own values) leaves the step as it is.
  const same = Object.keys(diffState(table.presetState(base), result.state)).length === 0;
  return { state: result.state, messages: messages.concat(result.messages.map((message) => t('app-url-message', { message }))), preset: same ? base : null, base };
}
