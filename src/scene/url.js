// The URL hash holds the whole state, so a link restores the exact scene:
//   #state=<JSON>                 the full state (what the page writes)
//   #preset=<name>                a named preset
//   #preset=<name>&state=<JSON>   a patch over a preset
// Everything read from the hash goes through validate(); nothing is inserted as HTML or evaluated.
import { DEFAULT_PRESET, PRESETS, presetState } from './presets.js';
import { validate } from './state.js';

/** Longer hashes are ignored whole: no scene needs more, and parsing one costs time. */
export const MAX_HASH_LENGTH = 16384;

/**
 * @param {object} state a valid state
 * @returns {string} the hash, without the leading '#'
 */
export function encodeHash(state) {
  return new URLSearchParams({ state: JSON.stringify(state) }).toString();
}

/**
 * Reads a state from a URL hash. Never throws; problems become messages and defaults.
 * @param {string} hash location.hash, with or without the leading '#'
 * @returns {{state: object, messages: string[], preset: string|null}}
 */
export function decodeHash(hash) {
  const text = hash.startsWith('#') ? hash.slice(1) : hash;
  const fallback = (messages) => ({ state: presetState(DEFAULT_PRESET), messages, preset: null });
  if (text.length === 0) return fallback([]);
  if (text.length > MAX_HASH_LENGTH) {
    return fallback([`URL: the hash is ${text.length} characters long, over the limit of ${MAX_HASH_LENGTH}; ignored it and loaded the '${DEFAULT_PRESET}' preset`]);
  }

  const messages = [];
  let params;
  try {
    params = new URLSearchParams(text);
  } catch {
    return fallback(['URL: the hash could not be read; loaded the default scene']);
  }
  for (const key of new Set(params.keys())) {
    if (key !== 'preset' && key !== 'state') messages.push(`URL: unknown parameter '${key.slice(0, 40)}' ignored`);
  }

  let preset = params.get('preset');
  if (preset !== null && !Object.hasOwn(PRESETS, preset)) {
    messages.push(`URL: preset: unknown preset "${preset.slice(0, 40)}"; loaded '${DEFAULT_PRESET}' (presets: ${Object.keys(PRESETS).join(', ')})`);
    preset = null;
  }
  const base = presetState(preset ?? DEFAULT_PRESET);

  const json = params.get('state');
  if (json === null) return { state: base, messages, preset };
  let patch;
  try {
    patch = JSON.parse(json);
  } catch {
    messages.push('URL: state: not valid JSON; ignored it');
    return { state: base, messages, preset };
  }
  const result = validate(patch, base);
  // A patched preset is a custom scene: `preset` is null so the page does not show the preset's caption.
  return { state: result.state, messages: messages.concat(result.messages.map((m) => `URL: ${m}`)), preset: null };
}
