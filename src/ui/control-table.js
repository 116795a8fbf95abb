// The control panel as data: one entry per control, in the panel's order, saying what a person sees
// (label, the lecture's symbol, scale, step, digits, section) and which state path it sets. No range
// is written here: the builder (control-builder.js) reads min, max and whole-number-ness from the state's
// schema at the entry's path, so each range lives in one place. DOM-free, so node can check the
// table against the schema (tests/unit/control-table.test.js).
//
// The kind of control follows from the schema type at the path: a number is a slider, a vector a
// set of sliders (with a colour sample for 'rgb'), an enum a select, a boolean a checkbox.
//
// The words are message ids (src/locales/<language>/controls.ftl): the table is built when the module is
// imported, before the page's language is set, so an entry's `label` and `options` are read through
// getters that look the words up when they are used, in the page's language.
import { decimalSeparator, formatNumber, parseDecimal, t } from '../i18n/i18n.js';

/**
 * @typedef {object} ControlEntry
 * @property {string} group the section it sits in, a key of PANEL_SECTIONS
 * @property {(string|number)[]} [path] the state path it sets; in LIGHT_CONTROLS, relative to one light
 * @property {string} [id] the element's id (vector components: id-0, id-1, id-2; lights: light-<i>-id)
 * @property {string} [label] the words, after the symbol if there is one (in the table a message id; read, the
 *   message in the page's language)
 * @property {string} [symbol] the lecture's symbol, e.g. 'm_d'; in LIGHT_CONTROLS 'l_{d,i}', i the light's number
 * @property {'linear'|'log'} [scale] numbers and vectors: how the slider maps to the value (log: log2)
 * @property {number} [step] numbers and vectors: the slider's step, in slider units (log: of log2 s)
 * @property {number} [digits] numbers and vectors: decimals shown beside the slider; absent, the value as it is
 * @property {string} [unit] numbers and vectors: the message that says the value with its unit, for a screen
 *   reader ('controls-unit-degrees': '30 degrees')
 * @property {number} [reach] numbers and vectors: the slider covers only ±reach (within the schema's range), the
 *   useful region; the number field beside it takes the schema's whole range
 * @property {'xyz'|'rgb'} [components] vectors: the components' names; 'rgb' is a colour
 * @property {[string, string][]} [options] enums: [value, label] in the schema's order (in the table, [value, message
 *   id]; read, the label in the page's language); absent, the values are the labels
 * @property {string} [row] inline controls (selects, checkboxes, inline slots) with the same row share one
 *   `div.row <row>`; without one, each has its own row
 * @property {{id: string, shown: (state: import('../scene/state.js').State) => boolean}} [box] consecutive entries with the same box
 *   sit in one div with that id, hidden unless shown(state)
 * @property {string} [slot] not a state control: a widget the builder makes under this name (the preset
 *   menu, the term-view shortcut, colour keys, the lights list, a light's Remove button)
 */

/** The panel's sections in order: key -> title, in the page's language when it is read. */
export const PANEL_SECTIONS = {
  get scene() { return t('controls-section-scene'); },
  get object() { return t('controls-section-object'); },
  get normals() { return t('controls-section-normals'); },
  get transform() { return t('controls-section-transform'); },
  get camera() { return t('controls-section-camera'); },
  get material() { return t('controls-section-material'); },
  get ambient() { return t('controls-section-ambient'); },
  get lights() { return t('controls-section-lights'); },
};

/** The sections the skip links at the top of the panel move to, in the links' order; each link says its key. */
export const SKIP_LINKS = ['material', 'lights', 'transform', 'camera'];

/** A vector control's component names, as shown and as said (in the slider's accessible name). */
export const COMPONENTS = { xyz: ['x', 'y', 'z'], rgb: ['R', 'G', 'B'] };
/** The components as said: the axes by their letters, a colour's channels by name. @type {Record<'xyz'|'rgb', () => string[]>} */
const SPOKEN_COMPONENTS = {
  xyz: () => ['x', 'y', 'z'],
  rgb: () => [t('controls-component-red'), t('controls-component-green'), t('controls-component-blue')],
};
/** @param {ControlEntry} entry @param {number} component */
const spoken = (entry, component) => SPOKEN_COMPONENTS[entry.components ?? 'xyz']()[component];

/**
 * A lecture symbol as plain text, with the light's number for i: 'l_{d,i}' for light 1 is 'l_d,1'.
 * @param {string} symbol
 * @param {number} [n] the light's number
 */
const symbolText = (symbol, n) => (n ? symbol.replace(',i}', `,${n}}`) : symbol).replace(/[{}]/g, '');

/**
 * A control's accessible name: its group (the light, the symbol, the label without its note in
 * parentheses) and, for a vector's slider, the component: 'scale S, x', 'light 1 position, z',
 * 'm_d diffuse, red', 'light 2 l_s,2 specular, blue', 'light 1 on'.
 * @param {ControlEntry} entry
 * @param {{n?: number, component?: number}} [at] n: the light's number (LIGHT_CONTROLS); component: its index
 * @returns {string}
 */
export function controlName(entry, { n, component } = {}) {
  const words = [entry.symbol ? symbolText(entry.symbol, n) : '', (entry.label ?? '').replace(/\s*\(.*\)$/, '')];
  const own = words.filter(Boolean).join(' ');
  const name = n ? t('controls-name-light', { n, name: own }) : own;
  return component === undefined ? name : t('controls-name-component', { name, component: spoken(entry, component) });
}

/**
 * A slider's aria-valuetext: the value shown beside it (without trailing zeros), after the symbol of
 * a one-number control ('s = 64', where the slider itself is at log2 s = 6) or before its unit ('30 degrees').
 * @param {ControlEntry} entry
 * @param {string} shown the text beside the slider
 * @returns {string}
 */
export function sliderValueText(entry, shown) {
  const value = plainNumber(parseDecimal(shown));
  if (entry.unit) return t(entry.unit, { value });
  return entry.symbol && !entry.components ? `${entry.symbol} = ${value}` : value;
}

/**
 * A number without trailing zeros, with the locale's decimal separator and the keyboard's minus (what a
 * person types back): '0,8' in German, '-15'.
 * @param {number} x
 */
export const plainNumber = (x) => String(x + 0).replace('.', decimalSeparator());

/**
 * A number as the field beside a slider shows it: `digits` decimals with the locale's separator, and
 * the keyboard's minus, since the reader edits it there ('-0,50' in German). Links never use this.
 * @param {number} x
 * @param {number} digits
 */
export const fieldNumber = (x, digits) => formatNumber(x, digits).replace('\u2212', '-');

/** @type {ControlEntry['box']} */
const ARM_ONLY = { id: 'arm-controls', shown: (state) => state.scene === 'arm' };

/** @typedef {Omit<ControlEntry, 'group'>} SectionEntry an entry before group() names its section */

/**
 * The entries of one section, in order.
 * @param {string} key a key of PANEL_SECTIONS
 * @param {SectionEntry[]} entries
 * @returns {ControlEntry[]}
 */
const group = (key, entries) => entries.map((entry) => localized({ group: key, ...entry }));

/**
 * An entry whose label and options, message ids in the table, read as the messages in the page's
 * language at the time they are read (never at import, before the language is set).
 * @param {ControlEntry} entry
 * @returns {ControlEntry}
 */
function localized(entry) {
  const { label, options, ...rest } = entry;
  /** @type {ControlEntry} */
  const out = rest;
  if (label !== undefined) Object.defineProperty(out, 'label', { enumerable: true, get: () => t(label) });
  if (options !== undefined) {
    Object.defineProperty(out, 'options', { enumerable: true, get: () => options.map(([value, id]) => [value, t(id)]) });
  }
  return out;
}
/** @type {SectionEntry} */
const position = { scale: 'linear', step: 0.01, digits: 2, components: 'xyz' };
/** @type {SectionEntry} */
const angles = { scale: 'linear', step: 1, digits: 0, components: 'xyz', unit: 'controls-unit-degrees' };
/** @type {SectionEntry} */
const degrees = { scale: 'linear', step: 1, unit: 'controls-unit-degrees' };
/** @type {(id: string, path: string[], symbol: string, label: string) => SectionEntry} */
const color = (id, path, symbol, label) => ({ id, path, symbol, label, scale: 'linear', step: 0.01, digits: 2, components: 'rgb' });

/** @type {ControlEntry[]} every control of the panel except those of one light, in the panel's order */
export const CONTROLS = [
  ...group('scene', [
    { slot: 'preset' },
    { slot: 'save-picture' },
    { slot: 'embed' }, // "Embed": an <iframe> of this scene in embed mode (src/ui/embed.js, owned by main.js)
    { slot: 'history' },
  ]),
  ...group('object', [
    { id: 'scene-kind', path: ['scene'], label: 'controls-scene-kind', options: [['single', 'controls-scene-kind-single'], ['arm', 'controls-scene-kind-arm']] },
    { id: 'mesh-kind', path: ['mesh', 'kind'], label: 'controls-mesh-kind', options: [['sphere', 'controls-mesh-kind-sphere'], ['cube', 'controls-mesh-kind-cube'], ['torus', 'controls-mesh-kind-torus'], ['letter-f', 'controls-mesh-kind-letter-f'], ['teapot', 'controls-mesh-kind-teapot'], ['file', 'controls-mesh-kind-file']] },
    { slot: 'mesh-file' }, // "Open an OBJ file…": src/ui/mesh-file.js
    { id: 'segments', path: ['mesh', 'segments'], label: 'controls-segments', scale: 'linear', step: 1, digits: 0 },
    { id: 'shading', path: ['shading'], label: 'controls-shading', options: [['fragment', 'controls-shading-fragment'], ['vertex', 'controls-shading-vertex']] },
    { id: 'term-ambient', path: ['terms', 'ambient'], symbol: 'I_a', label: 'controls-term-ambient', row: 'terms' },
    { id: 'term-diffuse', path: ['terms', 'diffuse'], symbol: 'I_d', label: 'controls-term-diffuse', row: 'terms' },
    { id: 'term-specular', path: ['terms', 'specular'], symbol: 'I_s', label: 'controls-term-specular', row: 'terms' },
    { slot: 'term-view' },
    { id: 'specular-model', path: ['specularModel'], label: 'controls-specular-model', options: [['blinn', 'controls-specular-model-blinn'], ['phong', 'controls-specular-model-phong']] },
    // The canvas' background is part of the scene (and so of its link): the theme's, or one of them.
    { id: 'background', path: ['background'], label: 'controls-background', options: [['theme', 'controls-background-theme'], ['light', 'controls-background-light'], ['dark', 'controls-background-dark']] },
  ]),
  ...group('normals', [
    { id: 'normal-matrix', path: ['view', 'normalMatrix'], label: 'controls-normal-matrix', options: [['correct', 'controls-normal-matrix-correct'], ['naive', 'controls-normal-matrix-naive'], ['object', 'controls-normal-matrix-object']] },
    { id: 'output', path: ['view', 'output'], label: 'controls-output', options: [['shaded', 'controls-output-shaded'], ['normal-error', 'controls-output-normal-error']] },
    { id: 'split', path: ['view', 'split'], label: 'controls-split', options: [['none', 'controls-split-none'], ['normal-matrix', 'controls-split-normal-matrix'], ['shading', 'controls-split-shading'], ['specular', 'controls-split-specular'], ['output', 'controls-split-output'], ['object-space', 'controls-split-object-space']] },
    { id: 'show-normals', path: ['view', 'normals'], label: 'controls-show-normals', row: 'normals' },
    { slot: 'normals-key', row: 'normals' },
    { id: 'show-axes', path: ['view', 'axes'], label: 'controls-show-axes', row: 'axes' },
    { slot: 'axes-key', row: 'axes' },
    { id: 'show-lights', path: ['view', 'lights'], label: 'controls-show-lights', row: 'lights' },
    { id: 'show-tangents', path: ['view', 'tangents'], label: 'controls-show-tangents' },
  ]),
  ...group('transform', [
    { id: 'translate', path: ['transform', 'translate'], label: 'controls-translate', ...position },
    { id: 'rotate', path: ['transform', 'rotate'], label: 'controls-rotate', ...angles },
    { slot: 'play' }, // Play: turns rotate y (src/ui/play-button.js, owned by main.js)
    { id: 'scale', path: ['transform', 'scale'], label: 'controls-scale', ...position },
    { id: 'pre-rotate', path: ['transform', 'preRotate'], label: 'controls-pre-rotate', ...angles },
    { id: 'arm-base', path: ['arm', 'base'], label: 'controls-arm-base', ...degrees, box: ARM_ONLY },
    { id: 'arm-elbow', path: ['arm', 'elbow'], label: 'controls-arm-elbow', ...degrees, box: ARM_ONLY },
  ]),
  ...group('camera', [
    { id: 'camera-yaw', path: ['camera', 'yaw'], label: 'controls-camera-yaw', ...degrees },
    { id: 'camera-pitch', path: ['camera', 'pitch'], label: 'controls-camera-pitch', ...degrees },
    { id: 'camera-distance', path: ['camera', 'distance'], label: 'controls-camera-distance', scale: 'linear', step: 0.01, digits: 2 },
    { slot: 'reset-view' },
  ]),
  ...group('material', [
    color('material-ambient', ['material', 'ambient'], 'm_a', 'controls-material-ambient'),
    color('material-diffuse', ['material', 'diffuse'], 'm_d', 'controls-material-diffuse'),
    color('material-specular', ['material', 'specular'], 'm_s', 'controls-material-specular'),
    // s from 1 to 2048 is 0 to 11 on a log2 slider.
    { id: 'shininess', path: ['material', 'shininess'], symbol: 's', label: 'controls-shininess', scale: 'log', step: 0.01, digits: 2 },
  ]),
  ...group('ambient', [
    color('global-ambient', ['globalAmbient'], 'g_a', 'controls-global-ambient'),
  ]),
  ...group('lights', [
    { slot: 'lights' },
  ]),
];

/** @type {ControlEntry[]} the controls of one light, in the order they appear in its section */
export const LIGHT_CONTROLS = group('lights', [
  { id: 'enabled', path: ['enabled'], label: 'controls-light-enabled', row: 'head' },
  { id: 'type', path: ['type'], label: 'controls-light-type', options: [['directional', 'controls-light-type-directional'], ['point', 'controls-light-type-point']], row: 'head' },
  { slot: 'remove', row: 'head' },
  // ±5 holds every useful light: the objects fit in the unit sphere and the eye is 4 away, a point light
  // farther out is nearly a directional one, and a direction's length does not matter. Links may hold
  // up to the schema's ±20; the number field takes those.
  { id: 'position', path: ['position'], label: 'controls-light-position', ...position, reach: 5 },
  color('ambient', ['ambient'], 'l_{a,i}', 'controls-light-ambient'),
  color('diffuse', ['diffuse'], 'l_{d,i}', 'controls-light-diffuse'),
  color('specular', ['specular'], 'l_{s,i}', 'controls-light-specular'),
]);

/**
 * The entry that sets the value at a state path, with the light's number and the vector's component
 * the path names; null where no control sets it.
 * @param {(string|number)[]} path e.g. ['globalAmbient', 0], ['lights', 1, 'position'], ['camera', 'yaw']
 * @returns {{entry: ControlEntry, n?: number, component?: number}|null}
 */
export function entryAt(path) {
  const [entries, rest, n] = path[0] === 'lights' && typeof path[1] === 'number'
    ? [LIGHT_CONTROLS, path.slice(2), path[1] + 1] : [CONTROLS, path, undefined];
  /** @type {(a: (string|number)[], b: (string|number)[]) => boolean} */
  const same = (a, b) => a.length === b.length && a.every((k, i) => k === b[i]);
  for (const entry of entries) {
    if (!entry.path) continue;
    if (same(entry.path, rest)) return { entry, n };
    if (entry.components && typeof rest.at(-1) === 'number' && same(entry.path, rest.slice(0, -1))) return { entry, n, component: /** @type {number} */ (rest.at(-1)) };
  }
  return null;
}

/**
 * The control at a state path in the lecture's words, for its messages: the symbol, the label in
 * parentheses, and the component: 'g_a (global ambient), red', 'light 2 l_d,2 (diffuse), blue',
 * 'scale S, x', 's (shininess)'. `part` names a part of a colour control instead of a component
 * ('intensity', in the page's language). Undefined where no control sets the path.
 * @param {(string|number)[]} path
 * @param {string} [part]
 * @returns {string|undefined}
 */
export function controlLabel(path, part) {
  const found = entryAt(path);
  if (!found) return undefined;
  const { entry, n, component } = found;
  const words = (entry.label ?? '').replace(/\s*\(.*\)$/, '').replace(/:$/, '');
  const head = entry.symbol ? t('controls-name-symbol', { symbol: symbolText(entry.symbol, n), words }) : words;
  const name = n ? t('controls-name-light', { n, name: head }) : head;
  const after = part ?? (component === undefined ? undefined : spoken(entry, component));
  return after === undefined ? name : t('controls-name-component', { name, component: after });
}

/**
 * How a control's messages name it: in the lecture's words ('g_a (global ambient), red: …'), not by
 * its state path (validate()'s Wording).
 */
export const CONTROL_WORDS = { name: (/** @type {(string|number)[]} */ path) => controlLabel(path) };

/**
 * The decimals a control shows and keeps: its digits, or as many as its step has. What a control, a
 * drag or a typed number writes is rounded to them, so the state, the link and the slider agree.
 * @param {ControlEntry} entry
 * @returns {number}
 */
export function precision(entry) {
  return entry.digits ?? (String(entry.step ?? 1).split('.')[1] ?? '').length;
}

/**
 * A number to `decimals` places (a huge one, which the rounding would overflow, as it is).
 * @param {number} value
 * @param {number} decimals
 */
export function roundTo(value, decimals) {
  const factor = 10 ** decimals;
  const rounded = Math.round(value * factor) / factor;
  return Number.isFinite(rounded) ? rounded : value;
}

/**
 * A value for a state path at the precision of the control that shows it: a number, or each number
 * of a vector. Values no control shows, and non-numbers, are returned as they are.
 * @template T
 * @param {(string|number)[]} path
 * @param {T} value
 * @returns {T}
 */
export function roundAt(path, value) {
  const found = entryAt(path);
  if (!found || found.entry.step === undefined) return value;
  const decimals = precision(found.entry);
  const one = (/** @type {unknown} */ v) => (typeof v === 'number' && Number.isFinite(v) ? roundTo(v, decimals) : v);
  return /** @type {T} */ (Array.isArray(value) ? value.map(one) : one(value));
}

/**
 * A typed number as a person means it: a decimal comma is a decimal point ('1,5' is 1.5) and a
 * typographic minus a minus. Text that is still no number is returned trimmed, for validate() to name.
 * @param {string} text
 * @returns {number|string}
 */
export function readNumber(text) {
  const trimmed = text.trim();
  // The locale's way first ('0,5' in German, '0.5' anywhere), then a comma where the locale has a point.
  const read = parseDecimal(trimmed);
  if (!Number.isNaN(read)) return read;
  const plain = trimmed.replace(/^[\u2212\u2013]/, '-');
  const pointed = /^[+-]?(\d+,\d*|,\d+)$/.test(plain) ? plain.replace(',', '.') : plain;
  const n = Number(pointed);
  return pointed !== '' && !Number.isNaN(n) ? n : trimmed;
}
