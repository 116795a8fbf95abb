// Links that last: the version of the link format, the presets as older versions knew them, and the
// migrations from each version to the next. A link written today opens the same scene next year.
//
// What a version fixes: the state's schema (its fields and defaults) and the presets' definitions a
// link's patch is read against. Any change to either is a new version:
//   - a schema change (a field renamed, moved or removed, a default changed) adds a migration to
//     MIGRATIONS, from the previous version's plain JSON to the new one's (a small, tested function);
//   - a retuned preset keeps its old definition in RETIRED_PRESETS under the version that had it (its
//     full state, which tests/golden/presets.json holds for every version), and the migration is
//     the identity if nothing else changed;
//   - a tour with steps added, removed or moved keeps its old numbering in TOUR_NUMBERINGS under the
//     first format that had it, so #step=<n> keeps opening the step it opened when the link was written.
// A link that is only a preset's name (#preset=mirrored) is not pinned: it means that point of the
// lecture and shows its latest version. Everything here is data and pure functions; url.js reads and
// writes links with them, and tests build retuned or migrated "page versions" from the same pieces.
import { PRESETS, presetState } from './presets.js';
import { STEPS } from './tour.js';
import { t } from '../i18n/i18n.js';

/**
 * The link format the page writes (v=3 in the hash). A link without v is format 1: every link before v
 * existed. Format 2 retuned two presets (phong-specular and object-space-normals became split views); the
 * schema did not change. Format 3 numbered the tour anew (two steps added: the tangent argument and the
 * staged derivation); its presets and schema are format 2's.
 */
export const LINK_VERSION = 3;

/**
 * A step from one version's plain JSON to the next: a state or a patch (the same shape, partial) in, the
 * next version's shape out, with a message for each field that has no equivalent any more.
 * @typedef {(raw: any) => {raw: any, messages: string[]}} Migration
 *
 * Everything that gives a link its meaning in one version of the page: tests make others (a retuned preset,
 * a renamed field) to show that old links keep theirs.
 * @typedef {object} LinkTable
 * @property {number} version the format this page writes
 * @property {(name: string) => import('./state.js').State} presetState today's definition of a preset
 * @property {(name: string) => boolean} hasPreset
 * @property {Record<number, Record<string, object>>} retired a preset's full state as format k had it,
 *   for each preset changed after format k
 * @property {Migration[]} migrations migrations[k - 1] turns format k into format k + 1
 * @property {Record<number, readonly string[]>} numberings the tour's steps (their presets, in order) from
 *   each format that numbered them anew up to the next: #step=<n> in a format-k link is the n-th of the
 *   numbering of the greatest format up to k that has one
 */

/**
 * Presets retuned since a format: RETIRED_PRESETS[k][name] is the full state the preset had in format k
 * (tests/golden/presets.json holds every format's). Written out whole, so a later default cannot move them.
 * @type {Record<number, Record<string, object>>}
 */
export const RETIRED_PRESETS = {
  1: {
    'phong-specular': {
      mesh: { kind: 'sphere', segments: 64 },
      transform: { translate: [0, 0, 0], rotate: [0, 0, 0], scale: [1, 1, 1], preRotate: [0, 0, 0] },
      scene: 'single',
      arm: { base: 30, elbow: 40 },
      camera: { yaw: 0, pitch: 0, distance: 4 },
      globalAmbient: [0.05, 0.05, 0.05],
      material: { ambient: [0.2, 0.35, 0.7], diffuse: [0.2, 0.35, 0.7], specular: [0.8, 0.8, 0.8], shininess: 64 },
      lights: [{ enabled: true, type: 'directional', position: [1, 1, 1], ambient: [0.2, 0.2, 0.2], diffuse: [0.8, 0.8, 0.8], specular: [1, 1, 1] }],
      terms: { ambient: true, diffuse: true, specular: true },
      specularModel: 'phong',
      shading: 'fragment',
      view: { normalMatrix: 'correct', output: 'shaded', normals: false, axes: false, lights: false, split: 'none' },
    },
    'object-space-normals': {
      mesh: { kind: 'torus', segments: 64 },
      transform: { translate: [0, 0, 0], rotate: [-60, 0, 40], scale: [1, 1, 1], preRotate: [0, 0, 0] },
      scene: 'single',
      arm: { base: 30, elbow: 40 },
      camera: { yaw: 0, pitch: 0, distance: 4 },
      globalAmbient: [0.05, 0.05, 0.05],
      material: { ambient: [0.2, 0.35, 0.7], diffuse: [0.2, 0.35, 0.7], specular: [0.8, 0.8, 0.8], shininess: 64 },
      lights: [{ enabled: true, type: 'directional', position: [1, 1, 1], ambient: [0.2, 0.2, 0.2], diffuse: [0.8, 0.8, 0.8], specular: [1, 1, 1] }],
      terms: { ambient: true, diffuse: true, specular: true },
      specularModel: 'blinn',
      shading: 'fragment',
      view: { normalMatrix: 'object', output: 'shaded', normals: false, axes: false, lights: false, split: 'none' },
    },
  },
};

/**
 * MIGRATIONS[k - 1]: format k → k + 1. Format 2 only retuned presets and format 3 only renumbered the
 * tour: their states are format 1's.
 * @type {Migration[]}
 */
export const MIGRATIONS = [(raw) => ({ raw, messages: [] }), (raw) => ({ raw, messages: [] })];

/**
 * The tour's numbering from each format that changed it. Format 1's (also format 2's) is written out
 * whole: a step added today cannot move it. The latest is the tour itself.
 * @type {Record<number, readonly string[]>}
 */
export const TOUR_NUMBERINGS = {
  1: Object.freeze(['lecture', 'ambient-only', 'diffuse-only', 'specular-only', 'high-shininess', 'phong-specular',
    'two-lights', 'normals-are-directions', 'translation-only', 'rotation-only', 'uniform-scale', 'non-uniform-scale',
    'naive-normals', 'normal-error', 'rotate-scale-rotate', 'mirrored', 'flattened', 'eye-coordinates',
    'object-space-normals', 'matrix-stack', 'per-vertex']),
  3: Object.freeze(STEPS.map((s) => s.preset)),
};

/** The page's own table. @type {LinkTable} */
export const LINKS = {
  version: LINK_VERSION,
  presetState,
  hasPreset: (name) => Object.hasOwn(PRESETS, name),
  retired: RETIRED_PRESETS,
  migrations: MIGRATIONS,
  numberings: TOUR_NUMBERINGS,
};

/**
 * The tour as a format-`version` link numbers it: its steps' presets, in order.
 * @param {number} version
 * @param {LinkTable} [table]
 * @returns {readonly string[]}
 */
export function numberingAt(version, table = LINKS) {
  const from = Math.max(...Object.keys(table.numberings).map(Number).filter((k) => k <= version));
  return table.numberings[from];
}

/**
 * Reads the v parameter: the format a link was written in.
 * @param {string[]} values every value given for v (none: format 1)
 * @param {LinkTable} table
 * @returns {{version: number, messages: string[]}} the version to read the link as, and what to say
 */
export function readVersion(values, table = LINKS) {
  if (values.length === 0) return { version: 1, messages: [] };
  const messages = [];
  if (values.length > 1) messages.push(t('app-url-version-repeated', { count: values.length, values: values.map((v) => `"${v.slice(0, 10)}"`).join(', ') }));
  const text = values[0].trim();
  if (!/^\d{1,9}$/.test(text) || Number(text) < 1) {
    messages.push(t('app-url-version-invalid', { text: text.slice(0, 20), version: String(table.version) }));
    return { version: table.version, messages };
  }
  const version = Number(text);
  if (version > table.version) {
    messages.push(t('app-url-version-newer', { version: String(version), current: String(table.version) }));
    return { version: table.version, messages };
  }
  return { version, messages };
}

/**
 * A format-`from` state or patch in today's shape.
 * @param {any} raw plain JSON
 * @param {number} from
 * @param {LinkTable} table
 * @returns {{raw: any, messages: string[]}}
 */
export function migrate(raw, from, table = LINKS) {
  let current = raw;
  const messages = [];
  for (let k = from; k < table.version; k++) {
    const step = table.migrations[k - 1](current);
    current = step.raw;
    messages.push(...step.messages.map((message) => t('app-url-migrated', { message, version: String(k + 1) })));
  }
  return { raw: current, messages };
}

/**
 * The state a format-`version` link's patch is read against: the preset as that format had it, in
 * today's shape (a preset unchanged since then is today's).
 * @param {string} name a preset that exists
 * @param {number} version
 * @param {LinkTable} table
 * @returns {object} a full state (plain JSON) to validate the patch over
 */
export function presetAt(name, version, table = LINKS) {
  for (let k = version; k < table.version; k++) {
    const old = table.retired[k]?.[name];
    if (old) return migrate(structuredClone(old), k, table).raw;
  }
  return table.presetState(name);
}
