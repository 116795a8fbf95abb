// The control panel as data: one entry per control, in the panel's order, saying what a person sees
// (label, the lecture's symbol, scale, step, digits, section) and which state path it sets. No range
// is written here: the builder (control-builder.js) reads min, max and whole-number-ness from the state's
// schema at the entry's path, so each range lives in one place. DOM-free, so node can check the
// table against the schema (tests/unit/control-table.test.js).
//
// The kind of control follows from the schema type at the path: a number is a slider, a vector a
// set of sliders (with a colour sample for 'rgb'), an enum a select, a boolean a checkbox.

/**
 * @typedef {object} ControlEntry
 * @property {string} group the section it sits in, a key of PANEL_SECTIONS
 * @property {(string|number)[]} [path] the state path it sets; in LIGHT_CONTROLS, relative to one light
 * @property {string} [id] the element's id (vector components: id-0, id-1, id-2; lights: light-<i>-id)
 * @property {string} [label] the words, after the symbol if there is one
 * @property {string} [symbol] the lecture's symbol, e.g. 'm_d'; in LIGHT_CONTROLS 'l_{d,i}', i the light's number
 * @property {'linear'|'log'} [scale] numbers and vectors: how the slider maps to the value (log: log2)
 * @property {number} [step] numbers and vectors: the slider's step, in slider units (log: of log2 s)
 * @property {number} [digits] numbers and vectors: decimals shown beside the slider; absent, the value as it is
 * @property {string} [unit] numbers and vectors: the unit a screen reader says after the value ('degrees')
 * @property {number} [reach] numbers and vectors: the slider covers only ±reach (within the schema's range), the
 *   useful region; the number field beside it takes the schema's whole range
 * @property {'xyz'|'rgb'} [components] vectors: the components' names; 'rgb' is a colour
 * @property {[string, string][]} [options] enums: [value, label] in the schema's order; absent, the values are the labels
 * @property {string} [row] inline controls (selects, checkboxes, inline slots) with the same row share one
 *   `div.row <row>`; without one, each has its own row
 * @property {{id: string, shown: (state: import('../scene/state.js').State) => boolean}} [box] consecutive entries with the same box
 *   sit in one div with that id, hidden unless shown(state)
 * @property {string} [slot] not a state control: a widget the builder makes under this name (the preset
 *   menu, the term-view shortcut, colour keys, the lights list, a light's Remove button)
 */

/** The panel's sections in order: key -> title. */
export const PANEL_SECTIONS = {
  scene: 'Scene',
  object: 'Object',
  normals: 'Normals and axes',
  transform: 'Transform (MV = V·T·Rx·Ry·Rz·S·R₂)',
  camera: 'Camera (V)',
  material: 'Material',
  ambient: 'Global ambient',
  lights: 'Lights',
};

/** The sections the skip links at the top of the panel move to, in the links' order; each link says its key. */
export const SKIP_LINKS = ['material', 'lights', 'transform', 'camera'];

/** A vector control's component names, as shown and as said (in the slider's accessible name). */
export const COMPONENTS = { xyz: ['x', 'y', 'z'], rgb: ['R', 'G', 'B'] };
const SPOKEN_COMPONENTS = { xyz: ['x', 'y', 'z'], rgb: ['red', 'green', 'blue'] };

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
  const words = [n ? `light ${n}` : '', entry.symbol ? symbolText(entry.symbol, n) : '', (entry.label ?? '').replace(/\s*\(.*\)$/, '')];
  const name = words.filter(Boolean).join(' ');
  return component === undefined ? name : `${name}, ${SPOKEN_COMPONENTS[entry.components ?? 'xyz'][component]}`;
}

/**
 * A slider's aria-valuetext: the value shown beside it (without trailing zeros), after the symbol of
 * a one-number control ('s = 64', where the slider itself is at log2 s = 6) or before its unit ('30 degrees').
 * @param {ControlEntry} entry
 * @param {string} shown the text beside the slider
 * @returns {string}
 */
export function sliderValueText(entry, shown) {
  const value = String(Number(shown));
  if (entry.unit) return `${value} ${entry.unit}`;
  return entry.symbol && !entry.components ? `${entry.symbol} = ${value}` : value;
}

/** @type {ControlEntry['box']} */
const ARM_ONLY = { id: 'arm-controls', shown: (state) => state.scene === 'arm' };

/** @typedef {Omit<ControlEntry, 'group'>} SectionEntry an entry before group() names its section */

/**
 * The entries of one section, in order.
 * @param {string} key a key of PANEL_SECTIONS
 * @param {SectionEntry[]} entries
 * @returns {ControlEntry[]}
 */
const group = (key, entries) => entries.map((entry) => ({ group: key, ...entry }));
/** @type {SectionEntry} */
const position = { scale: 'linear', step: 0.01, digits: 2, components: 'xyz' };
/** @type {SectionEntry} */
const angles = { scale: 'linear', step: 1, digits: 0, components: 'xyz', unit: 'degrees' };
/** @type {SectionEntry} */
const degrees = { scale: 'linear', step: 1, unit: 'degrees' };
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
    { id: 'scene-kind', path: ['scene'], label: 'scene', options: [['single', 'one object'], ['arm', 'base and arm (push/pop)']] },
    { id: 'mesh-kind', path: ['mesh', 'kind'], label: 'mesh', options: [['sphere', 'sphere'], ['cube', 'cube'], ['torus', 'torus'], ['letter-f', 'letter F (asymmetric)'], ['teapot', 'Utah teapot'], ['file', 'opened OBJ file']] },
    { slot: 'mesh-file' }, // "Open an OBJ file…": src/ui/mesh-file.js
    { id: 'segments', path: ['mesh', 'segments'], label: 'segments', scale: 'linear', step: 1, digits: 0 },
    { id: 'shading', path: ['shading'], label: 'shading', options: [['fragment', 'per-fragment (Phong shading)'], ['vertex', 'per-vertex (Gouraud shading)']] },
    { id: 'term-ambient', path: ['terms', 'ambient'], symbol: 'I_a', label: 'ambient', row: 'terms' },
    { id: 'term-diffuse', path: ['terms', 'diffuse'], symbol: 'I_d', label: 'diffuse', row: 'terms' },
    { id: 'term-specular', path: ['terms', 'specular'], symbol: 'I_s', label: 'specular', row: 'terms' },
    { slot: 'term-view' },
    { id: 'specular-model', path: ['specularModel'], label: 'specular', options: [['blinn', 'Blinn: (ĥ·n̂)^s, half-angle'], ['phong', 'Phong: (r̂·v̂)^s, reflection']] },
    // The canvas' background is part of the scene (and so of its link): the theme's, or one of them.
    { id: 'background', path: ['background'], label: 'background', options: [['theme', 'the page theme\'s'], ['light', 'light grey'], ['dark', 'dark grey']] },
  ]),
  ...group('normals', [
    { id: 'normal-matrix', path: ['view', 'normalMatrix'], label: 'normals transformed by', options: [['correct', 'N = (M⁻¹)ᵀ (correct)'], ['naive', 'M (naive)'], ['object', 'nothing (object space)']] },
    { id: 'output', path: ['view', 'output'], label: 'picture', options: [['shaded', 'lit'], ['normal-error', 'normal error (degrees)']] },
    { id: 'split', path: ['view', 'split'], label: 'split view', options: [['none', 'off: one picture'], ['normal-matrix', 'N | M (naive)'], ['shading', 'per fragment | per vertex'], ['specular', 'Blinn | Phong'], ['output', 'lit | normal error'], ['object-space', 'N | object space']] },
    { id: 'show-normals', path: ['view', 'normals'], label: 'normal vectors:', row: 'normals' },
    { slot: 'normals-key', row: 'normals' },
    { id: 'show-axes', path: ['view', 'axes'], label: 'axes:', row: 'axes' },
    { slot: 'axes-key', row: 'axes' },
    { id: 'show-lights', path: ['view', 'lights'], label: 'lights (drag a handle to move its light):', row: 'lights' },
    { id: 'show-tangents', path: ['view', 'tangents'], label: 'tangent argument at the inspected point (M·t, M·n, N·n, ⊥)' },
  ]),
  ...group('transform', [
    { id: 'translate', path: ['transform', 'translate'], label: 'translate T', ...position },
    { id: 'rotate', path: ['transform', 'rotate'], label: 'rotate R (degrees)', ...angles },
    { slot: 'play' }, // Play: turns rotate y (src/ui/play-button.js, owned by main.js)
    { id: 'scale', path: ['transform', 'scale'], label: 'scale S (through 0 to negative: flattened, mirrored)', ...position },
    { id: 'pre-rotate', path: ['transform', 'preRotate'], label: 'rotate R₂ before scaling (degrees)', ...angles },
    { id: 'arm-base', path: ['arm', 'base'], label: 'arm: base°', ...degrees, box: ARM_ONLY },
    { id: 'arm-elbow', path: ['arm', 'elbow'], label: 'arm: joint°', ...degrees, box: ARM_ONLY },
  ]),
  ...group('camera', [
    { id: 'camera-yaw', path: ['camera', 'yaw'], label: 'yaw°', ...degrees },
    { id: 'camera-pitch', path: ['camera', 'pitch'], label: 'pitch°', ...degrees },
    { id: 'camera-distance', path: ['camera', 'distance'], label: 'distance', scale: 'linear', step: 0.01, digits: 2 },
    { slot: 'reset-view' },
  ]),
  ...group('material', [
    color('material-ambient', ['material', 'ambient'], 'm_a', 'ambient'),
    color('material-diffuse', ['material', 'diffuse'], 'm_d', 'diffuse'),
    color('material-specular', ['material', 'specular'], 'm_s', 'specular'),
    // s from 1 to 2048 is 0 to 11 on a log2 slider.
    { id: 'shininess', path: ['material', 'shininess'], symbol: 's', label: 'shininess', scale: 'log', step: 0.01, digits: 2 },
  ]),
  ...group('ambient', [
    color('global-ambient', ['globalAmbient'], 'g_a', 'global ambient'),
  ]),
  ...group('lights', [
    { slot: 'lights' },
  ]),
];

/** @type {ControlEntry[]} the controls of one light, in the order they appear in its section */
export const LIGHT_CONTROLS = group('lights', [
  { id: 'enabled', path: ['enabled'], label: 'on', row: 'head' },
  { id: 'type', path: ['type'], label: 'type', row: 'head' },
  { slot: 'remove', row: 'head' },
  // ±5 holds every useful light: the objects fit in the unit sphere and the eye is 4 away, a point light
  // farther out is nearly a directional one, and a direction's length does not matter. Links may hold
  // up to the schema's ±20; the number field takes those.
  { id: 'position', path: ['position'], label: 'position (world; for a directional light, the direction toward it)', ...position, reach: 5 },
  color('ambient', ['ambient'], 'l_{a,i}', 'ambient'),
  color('diffuse', ['diffuse'], 'l_{d,i}', 'diffuse'),
  color('specular', ['specular'], 'l_{s,i}', 'specular'),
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
 * ('intensity'). Undefined where no control sets the path.
 * @param {(string|number)[]} path
 * @param {string} [part]
 * @returns {string|undefined}
 */
export function controlLabel(path, part) {
  const found = entryAt(path);
  if (!found) return undefined;
  const { entry, n, component } = found;
  const words = (entry.label ?? '').replace(/\s*\(.*\)$/, '').replace(/:$/, '');
  const head = entry.symbol ? `${symbolText(entry.symbol, n)} (${words})` : words;
  const name = n ? `light ${n} ${head}` : head;
  const after = part ?? (component === undefined ? undefined : SPOKEN_COMPONENTS[entry.components ?? 'xyz'][component]);
  return after === undefined ? name : `${name}, ${after}`;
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
  const plain = trimmed.replace(/^[\u2212\u2013]/, '-');
  const pointed = /^[+-]?(\d+,\d*|,\d+)$/.test(plain) ? plain.replace(',', '.') : plain;
  const n = Number(pointed);
  return pointed !== '' && !Number.isNaN(n) ? n : trimmed;
}
