// The URL hash holds the scene, so a link restores it exactly:
//   #preset=<name>                a named preset, unchanged
//   #preset=<name>&state=<JSON>   what differs from that preset (what the page writes)
//   #state=<JSON>                 a patch over the default preset (older, full links read the same)
//   #step=<n>                     the guided tour's step n (src/scene/tour.js), read but never written:
//                                 the page writes the step's preset name, which outlives a reordering
// Everything read from the hash goes through validate(); nothing is inserted as HTML or evaluated.
import { DEFAULT_PRESET, PRESETS, presetState } from './presets.js';
import { diffState, validate } from './state.js';
import { STEPS } from './tour.js';
import { FILE_KIND } from './meshes.js';

/** Longer hashes are ignored whole: no scene needs more, and parsing one costs time. */
export const MAX_HASH_LENGTH = 16384;

/**
 * The hash for a state: the preset it started from, and only what differs from it, so a link is short
 * enough to read and paste into a slide. JSON punctuation that a URL fragment may hold ({ } [ ] : ,)
 * is left as it is; the rest is percent-encoded.
 * @param {import('./state.js').State} state a valid state
 * @param {string} [base] the preset the state was made from (DEFAULT_PRESET if omitted)
 * @returns {string} the hash, without the leading '#'
 */
export function encodeHash(state, base = DEFAULT_PRESET) {
  const patch = diffState(presetState(base), withoutFile(state, base));
  if (Object.keys(patch).length === 0) return `preset=${base}`;
  const json = encodeURIComponent(JSON.stringify(patch)).replace(/%(7B|7D|5B|5D|3A|2C)/g, (code) => decodeURIComponent(code));
  return `preset=${base}&state=${json}`;
}

/**
 * An opened OBJ file is not in a link (a link holds numbers, not a mesh): a state showing one is
 * linked with the base preset's mesh in its place.
 * @param {import('./state.js').State} state
 * @param {string} base
 */
function withoutFile(state, base) {
  return state.mesh.kind === FILE_KIND ? { ...state, mesh: { ...state.mesh, kind: presetState(base).mesh.kind } } : state;
}

/**
 * What the page says while it shows an opened file.
 * @param {string} base the preset the link names
 */
export const fileNotInLink = (base) =>
  `an opened file is not in the link; the link shows this scene with the '${base}' step's mesh (${presetState(base).mesh.kind})`;

/**
 * A `+` typed in a hash, read as a person means it: in an exponent (1e+3, 2.5E+2) it is a plus;
 * anywhere else it is a space, as form encoding (and so URLSearchParams) writes one. %2B is always +.
 * @param {string} text one raw parameter
 */
const plusAsMeant = (text) => text.replace(/\+/g, (plus, at) => (/[\d.][eE]$/.test(text.slice(0, at)) && /^\d/.test(text.slice(at + 1)) ? plus : ' '));

/**
 * The parameters of a hash, each decoded with decodeURIComponent after plusAsMeant().
 * @param {string} text the hash without '#'
 * @returns {[string, string][]|null} null if a parameter is not valid percent-encoding
 */
function parameters(text) {
  const decode = (raw) => decodeURIComponent(plusAsMeant(raw));
  try {
    return text.split('&').filter((part) => part.length > 0).map((part) => {
      const at = part.indexOf('=');
      return at < 0 ? [decode(part), ''] : [decode(part.slice(0, at)), decode(part.slice(at + 1))];
    });
  } catch {
    return null;
  }
}

/**
 * Reads a state from a URL hash. Never throws; problems become messages and defaults.
 * @param {string} hash location.hash, with or without the leading '#'
 * @returns {{state: import('./state.js').State, messages: string[], preset: string|null, base: string}}
 *   preset: the preset shown unchanged (null for a changed or no preset); base: the preset the state
 *   was made from, for the next link
 */
export function decodeHash(hash) {
  const text = hash.startsWith('#') ? hash.slice(1) : hash;
  // The default preset, shown as itself: the bare URL opens the tour's first step with its caption.
  const fallback = (messages) => ({ state: presetState(DEFAULT_PRESET), messages, preset: DEFAULT_PRESET, base: DEFAULT_PRESET });
  if (text.length === 0) return fallback([]);
  if (text.length > MAX_HASH_LENGTH) {
    return fallback([`URL: the hash is ${text.length} characters long, over the limit of ${MAX_HASH_LENGTH}; ignored it and loaded the '${DEFAULT_PRESET}' preset`]);
  }

  const messages = [];
  const params = parameters(text);
  if (!params) return fallback(['URL: the hash could not be read; loaded the default scene']);
  const get = (name) => params.find(([key]) => key === name)?.[1] ?? null;
  for (const key of new Set(params.map(([k]) => k))) {
    if (key !== 'preset' && key !== 'state' && key !== 'step') messages.push(`URL: unknown parameter '${key.slice(0, 40)}' ignored`);
  }

  let preset = get('preset');
  const step = get('step');
  if (step !== null && preset === null) {
    const n = /^\d{1,3}$/.test(step.trim()) ? Number(step) : NaN;
    if (n >= 1 && n <= STEPS.length) preset = STEPS[n - 1].preset;
    else messages.push(`URL: step: "${step.slice(0, 40)}" is not a step of the tour (1 to ${STEPS.length}); loaded step 1`);
  } else if (step !== null) {
    messages.push('URL: step: ignored, since the link names a preset');
  }
  if (preset !== null && !Object.hasOwn(PRESETS, preset)) {
    messages.push(`URL: preset: unknown preset "${preset.slice(0, 40)}"; loaded '${DEFAULT_PRESET}' (presets: ${Object.keys(PRESETS).join(', ')})`);
    preset = null;
  }
  const base = preset ?? DEFAULT_PRESET;
  const baseState = presetState(base);

  const json = get('state');
  // Without a patch the state is the base preset itself, shown with its caption.
  if (json === null) return { state: baseState, messages, preset: base, base };
  let patch;
  try {
    patch = JSON.parse(json);
  } catch {
    messages.push('URL: state: not valid JSON; ignored it');
    return { state: baseState, messages, preset: base, base };
  }
  if (patch?.mesh?.kind === FILE_KIND) {
    patch = { ...patch, mesh: { ...patch.mesh, kind: baseState.mesh.kind } };
    messages.push(`URL: state.mesh.kind: ${fileNotInLink(base)}`);
  }
  const result = validate(patch, baseState);
  // A patched preset is a custom scene: `preset` is null so the page does not show the preset's caption.
  return { state: result.state, messages: messages.concat(result.messages.map((m) => `URL: ${m}`)), preset: null, base };
}
