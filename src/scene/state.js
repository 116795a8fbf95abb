// The one plain state object behind the page: its schema, its defaults and the validator that every
// input (URL, sliders, window.demo.set) goes through. Keys follow the lecture's symbols:
// globalAmbient = g_a, lights[i].ambient = l_a,i, material.diffuse = m_d, material.shininess = s.
import { FILE_KIND, MESH_KINDS, hasFileMesh } from './meshes.js';
import { MAX_LIGHTS } from '../core/limits.js';
import { CAMERA } from './scene.js';
import { SPLIT_KINDS, useWords } from './split.js';
import { decimalSeparator, t } from '../i18n/i18n.js';

// The split view's labels in the page's language (split.js imports no messages: the render worker loads it).
useWords(t);

export { MAX_LIGHTS };

/**
 * @typedef {[number, number, number]} Vec3 three numbers: a point, a direction, degrees or an RGB colour in [0, 1]
 *
 * The nodes SCHEMA is built of (the helpers below make them).
 * @typedef {{type: 'number', min: number, max: number, default: number, integer: boolean}} NumberSchema
 * @typedef {{type: 'vector', min: number, max: number, default: Vec3}} VectorSchema
 * @typedef {{type: 'enum', values: readonly string[], default: string}} EnumSchema
 * @typedef {{type: 'boolean', default: boolean}} BooleanSchema
 * @typedef {{type: 'object', fields: Record<string, Schema>}} ObjectSchema
 * @typedef {{type: 'array', item: Schema, maxLength: number, default: unknown[]}} ArraySchema
 * @typedef {NumberSchema|VectorSchema|EnumSchema|BooleanSchema|ObjectSchema|ArraySchema} Schema
 */

/**
 * The value a schema node describes, read off the node's own type: State is ValueOf<typeof SCHEMA>,
 * so a field added to, renamed in or removed from SCHEMA changes State with it, and every use of the
 * old shape fails to type-check.
 * @template S
 * @typedef {S extends {type: 'number'} ? number
 *   : S extends {type: 'vector'} ? Vec3
 *   : S extends {type: 'enum', values: readonly (infer V)[]} ? V
 *   : S extends {type: 'boolean'} ? boolean
 *   : S extends {type: 'array', item: infer I} ? ValueOf<I>[]
 *   : S extends {type: 'object', fields: infer F} ? {[K in keyof F]: ValueOf<F[K]>}
 *   : never} ValueOf
 */

/**
 * The whole page state, as SCHEMA describes it (docs/links.md shows it with its ranges; SCHEMA's comments
 * say what each field is in the lecture's symbols).
 * @typedef {ValueOf<typeof SCHEMA>} State
 * @typedef {ValueOf<typeof LIGHT_SCHEMA>} Light one light (LIGHT_SCHEMA)
 * @typedef {State['material']} Material m_a, m_d, m_s and the shininess s
 * @typedef {State['terms']} Terms which terms of I = I_a + I_d + I_s are on
 * @typedef {State['view']} View the teaching views
 */

/**
 * A value somewhere in a state, as the walkers below (defaults, copy, check, …) meet it beside its
 * schema node: its shape is the node's, which tsc cannot follow through a walk over the schema made at
 * run time, so it is `any` here and the exported functions give their results State's types.
 * @typedef {any} Walked
 */

/** @type {(min: number, max: number, value: number, integer?: boolean) => NumberSchema} */
const number = (min, max, value, integer = false) => ({ type: 'number', min, max, default: value, integer });
/** @type {(min: number, max: number, value: Vec3) => VectorSchema} */
const vector = (min, max, value) => ({ type: 'vector', min, max, default: value });
/** @param {Vec3} value an RGB colour in [0, 1] */
const color = (value) => vector(0, 1, value);
/**
 * @template {string} V
 * @param {readonly V[]} values
 * @param {NoInfer<V>} value
 */
const oneOf = (values, value) => ({ type: /** @type {const} */ ('enum'), values, default: value });
/** @param {boolean} value */
const flag = (value) => ({ type: /** @type {const} */ ('boolean'), default: value });
/**
 * @template F
 * @param {F} fields
 */
const record = (fields) => ({ type: /** @type {const} */ ('object'), fields });
/**
 * @template I
 * @param {I} item
 * @param {number} maxLength
 * @param {NoInfer<ValueOf<I>>[]} value
 */
const list = (item, maxLength, value) => ({ type: /** @type {const} */ ('array'), item, maxLength, default: value });

/** One light: `position` is a world-space point, or for a directional light the direction *toward* it. */
export const LIGHT_SCHEMA = record({
  enabled: flag(true),
  type: oneOf(['directional', 'point'], 'directional'),
  position: vector(-20, 20, [1, 1, 1]),
  ambient: color([0.2, 0.2, 0.2]),
  diffuse: color([0.8, 0.8, 0.8]),
  specular: color([1, 1, 1]),
});

export const SCHEMA = record({
  mesh: record({
    kind: oneOf([...MESH_KINDS, FILE_KIND], 'sphere'), // FILE_KIND: an opened OBJ file, while one is open
    segments: number(3, 512, 64, true),
  }),
  // The object (or, in the arm scene, the whole arm): MV = V · T · R · S · R₂, R = Rx·Ry·Rz in degrees.
  // preRotate R₂ turns the object before it is scaled, so M can be any R₁·S·R₂.
  transform: record({
    translate: vector(-5, 5, [0, 0, 0]),
    rotate: vector(-360, 360, [0, 0, 0]),
    scale: vector(-4, 4, [1, 1, 1]),
    preRotate: vector(-360, 360, [0, 0, 0]),
  }),
  // 'single': one object. 'arm': a base and an arm placed with push/pop on the matrix stack.
  scene: oneOf(['single', 'arm'], 'single'),
  arm: record({
    base: number(-180, 180, 30),  // the base's turn about its vertical axis, degrees
    elbow: number(-150, 150, 40), // the arm's angle at the joint, degrees
  }),
  // The camera orbits the origin: V = lookAt(eye(yaw, pitch, distance), origin, +y).
  camera: record({
    yaw: number(-180, 180, 0),
    pitch: number(-85, 85, 0),
    // From outside the unit sphere to far enough that the objects are a few pixels.
    distance: number(1.5, 20, CAMERA.distance),
  }),
  globalAmbient: color([0.05, 0.05, 0.05]),
  material: record({
    ambient: color([0.2, 0.35, 0.7]),
    diffuse: color([0.2, 0.35, 0.7]),
    specular: color([0.8, 0.8, 0.8]),
    shininess: number(1, 2048, 64),
  }),
  lights: list(LIGHT_SCHEMA, MAX_LIGHTS, [defaults(LIGHT_SCHEMA)]),
  terms: record({ ambient: flag(true), diffuse: flag(true), specular: flag(true) }),
  // 'blinn': max(ĥ·n̂, 0)^s, the lecture's half-angle form. 'phong': max(r̂·v̂, 0)^s, r̂ the reflected l̂.
  specularModel: oneOf(['blinn', 'phong'], 'blinn'),
  shading: oneOf(['fragment', 'vertex'], 'fragment'),
  // The canvas' background: the page theme's (a dark grey in the dark theme, a light grey in the light
  // one), or one of them whatever the theme (scene.js BACKGROUNDS).
  background: oneOf(['theme', 'light', 'dark'], 'theme'),
  // Teaching views.
  view: record({
    // The matrix the normals are transformed with: 'correct' N = (M⁻¹)ᵀ, 'naive' M itself,
    // 'object' none (object-space normals used as if they were eye-space ones).
    normalMatrix: oneOf(['correct', 'naive', 'object'], 'correct'),
    // 'shaded': the lighting; 'normal-error': the angle between the normal used and the correct one.
    output: oneOf(['shaded', 'normal-error'], 'shaded'),
    normals: flag(false), // per-vertex normals as lines, the correct and the naive ones
    axes: flag(false),    // object, world and eye axes
    lights: flag(false),  // the lights' handles, to see and drag
    // At the inspected point (or, with none, where M·n is most wrong): two tangents carried by M, and
    // M·n, N·n and the transformed surface's perpendicular, with their numbers in the inspector.
    tangents: flag(false),
    // The split view: two halves side by side, each with one setting of the pairing (src/scene/split.js).
    split: oneOf(SPLIT_KINDS, 'none'),
  }),
});

/**
 * A schema's defaults as a fresh value: SCHEMA's are a fresh state object.
 * @template {Schema} S
 * @param {S} schema
 * @returns {ValueOf<S>}
 */
export function defaults(schema) {
  return defaultsBelow(schema);
}

/**
 * @param {Schema} schema
 * @returns {Walked}
 */
function defaultsBelow(schema) {
  if (schema.type === 'object') {
    return Object.fromEntries(Object.entries(schema.fields).map(([k, s]) => [k, defaultsBelow(s)]));
  }
  return structuredClone(schema.default);
}

/** @type {Readonly<State>} */
export const DEFAULT_STATE = Object.freeze(defaults(SCHEMA));

/**
 * The schema of the value at `path`: a field, a list entry, or a vector's component (a number schema
 * with the vector's range). Undefined when the state has no such place.
 * @param {(string|number)[]} path keys and indices, e.g. ['lights', 0, 'position', 2]
 * @param {Schema} [start] where the path starts, SCHEMA if omitted (LIGHT_SCHEMA for one light)
 * @returns {Schema|undefined}
 */
export function schemaAt(path, start = SCHEMA) {
  /** @type {Schema|undefined} */
  let schema = start;
  for (const key of path) {
    if (schema?.type === 'object' && Object.hasOwn(schema.fields, key)) schema = schema.fields[key];
    else if (schema?.type === 'array' && isIndex(key, schema.maxLength)) schema = schema.item;
    else if (schema?.type === 'vector' && isIndex(key, schema.default.length)) schema = number(schema.min, schema.max, schema.default[key]);
    else return undefined;
  }
  return schema;
}

/**
 * The smallest patch that sets the value at `path` to `value` when validate(patch, state) merges it.
 * validate() takes a vector whole and a list entry by entry, with the patch's length as the list's,
 * so a vector component sends the whole vector and a list entry sends every current entry ({} for
 * the others). The value itself is not checked here: that is validate()'s job.
 * @param {State} state the valid state the patch will be merged over
 * @param {(string|number)[]} path e.g. ['lights', 2, 'enabled'] or ['transform', 'scale', 0]
 * @param {unknown} value
 * @returns {object} the patch
 */
export function patchAt(state, path, value) {
  if (schemaAt(path) === undefined) throw new RangeError(`the state has no field at ${JSON.stringify(path)}`);
  return patchBelow(SCHEMA, state, path, value);
}

/**
 * @param {Schema} schema
 * @param {Walked} current
 * @param {(string|number)[]} path
 * @param {unknown} value
 * @returns {Walked}
 */
function patchBelow(schema, current, path, value) {
  if (path.length === 0) return value;
  const [key, ...rest] = path;
  switch (schema.type) {
    case 'object': return { [key]: patchBelow(schema.fields[key], current[key], rest, value) };
    case 'array':
      // Entries past the end (this one, and any between) start from the item's defaults, as in validate().
      return Array.from({ length: Math.max(current.length, /** @type {number} */ (key) + 1) }, (_, i) =>
        (i === key ? patchBelow(schema.item, current[i] ?? defaultsBelow(schema.item), rest, value) : {}));
    case 'vector': return current.map((/** @type {number} */ v, /** @type {number} */ i) => (i === key ? value : v));
    default: throw new RangeError(`unexpected schema type ${schema.type}`);
  }
}

/** @type {(key: string|number, length: number) => key is number} */
const isIndex = (key, length) => typeof key === 'number' && Number.isInteger(key) && key >= 0 && key < length;

/**
 * The smallest patch that validate(patch, base) turns into `state`: only the fields that differ (a
 * vector whole; a list entry by entry, {} for an unchanged one, when the lists differ at all). An
 * empty object when the two are equal. Short links are `base` and this patch.
 * @param {State} base a valid state
 * @param {State} state a valid state
 * @returns {Partial<State>}
 */
export function diffState(base, state) {
  return /** @type {Partial<State>} */ (diffBelow(SCHEMA, base, state) ?? {});
}

/**
 * The patch for one field, or undefined where the two values are the same.
 * @param {Schema} schema
 * @param {Walked} base
 * @param {Walked} value
 * @returns {Walked}
 */
function diffBelow(schema, base, value) {
  switch (schema.type) {
    case 'object': {
      /** @type {Record<string, unknown>|undefined} */
      let out;
      for (const key in schema.fields) {
        const patch = diffBelow(schema.fields[key], base[key], value[key]);
        if (patch !== undefined) (out ??= {})[key] = patch;
      }
      return out;
    }
    case 'array': {
      /** @type {object[]} */
      const entries = value.map((/** @type {Walked} */ v, /** @type {number} */ i) =>
        diffBelow(schema.item, base[i] ?? defaultsBelow(schema.item), v) ?? {});
      const same = value.length === base.length && entries.every((e) => Object.keys(e).length === 0);
      return same ? undefined : entries;
    }
    case 'vector':
      return value.every((/** @type {number} */ v, /** @type {number} */ i) => Object.is(v, base[i])) ? undefined : value.slice();
    default:
      return Object.is(value, base) ? undefined : value;
  }
}

/** The most messages one validation reports; the rest are counted. */
const MAX_MESSAGES = 20;

/**
 * How one door names the places it reports on. Without it, a message names the field's path in the state
 * (`state.globalAmbient[0]: -5 is outside 0 to 1; clamped to 0`), what a link's or a script's writer sees.
 * With it, a place the function names is said in the lecture's words of the control that set it
 * (`g_a (global ambient), red: −5 is outside 0…1; set to 0`); other places keep their path.
 * @typedef {object} Wording
 * @property {(path: (string|number)[]) => (string|undefined)} [name] the words for a place in the state
 */

/**
 * Merges `patch` over `base` and validates the result. Never throws: every field that is missing
 * keeps its base value; every invalid one keeps its base value too (numbers out of range are
 * clamped instead) and adds a message that names the field.
 * @param {unknown} patch untrusted input (parsed URL JSON, a window.demo.set argument)
 * @param {State} [base] a valid state, DEFAULT_STATE if omitted
 * @param {Wording} [wording] how the messages name the fields (their paths if omitted)
 * @returns {{state: State, messages: string[]}}
 */
export function validate(patch, base = DEFAULT_STATE, wording = {}) {
  /** @type {string[]} */
  const messages = [];
  let dropped = 0;
  /** @param {string} text */
  const report = (text) => (messages.length < MAX_MESSAGES ? messages.push(text) : dropped++);
  const state = check(SCHEMA, patch, base, { up: null, key: null, text: 'state', name: wording.name }, report);
  if (state.mesh.kind === FILE_KIND && !hasFileMesh()) {
    const kept = base.mesh.kind === FILE_KIND ? DEFAULT_STATE.mesh.kind : base.mesh.kind;
    report(t('app-state-no-file', { kept }));
    state.mesh.kind = kept;
  }
  if (dropped) messages.push(t('app-state-more', { count: dropped, shown: String(dropped) }));
  return { state, messages };
}

/**
 * A place in the state as check() walks it: the place above and its key here (the keys are only
 * gathered for a message), its path as text, and the door's wording.
 * @typedef {{up: Place|null, key: string|number|null, text: string, name?: Wording['name']}} Place
 */

/** @param {Place} at @param {string|number} key @returns {Place} */
const below = (at, key) => ({ up: at, key, text: typeof key === 'number' ? `${at.text}[${key}]` : `${at.text}.${key}`, name: at.name });

/** @param {Place} at @returns {(string|number)[]} */
function keysOf(at) {
  const keys = [];
  for (let p = /** @type {Place|null} */ (at); p && p.key !== null; p = p.up) keys.unshift(p.key);
  return keys;
}

/**
 * One value checked against its schema node and merged over `base`, as validate() describes.
 * @param {Schema} schema
 * @param {unknown} value untrusted
 * @param {Walked} base the valid value at this place
 * @param {Place} at
 * @param {(text: string) => void} report
 * @returns {Walked} a fresh valid value
 */
function check(schema, value, base, at, report) {
  const path = at.text;
  switch (schema.type) {
    case 'number': return checkNumber(schema, value, base, at, report);
    case 'vector': {
      if (!Array.isArray(value) || value.length !== base.length) {
        report(t('app-state-expected-numbers', { path, count: String(base.length), got: describe(value), kept: describe(base) }));
        return base.slice();
      }
      return value.map((v, i) => checkNumber(schema, v, base[i], below(at, i), report));
    }
    case 'enum':
      // includes() compares with ===, so any value may be asked about.
      if (schema.values.includes(/** @type {string} */ (value))) return value;
      report(t('app-state-expected-one-of', { path, values: schema.values.join(', '), got: describe(value), kept: base }));
      return base;
    case 'boolean':
      if (typeof value === 'boolean') return value;
      report(t('app-state-expected-boolean', { path, got: describe(value), kept: String(base) }));
      return base;
    case 'object': {
      if (!isPlainObject(value)) {
        report(t('app-state-expected-object', { path, got: describe(value) }));
        return copy(schema, base);
      }
      for (const key of Object.keys(value)) {
        if (!Object.hasOwn(schema.fields, key)) report(t('app-state-unknown-field', { path, key: clip(key) }));
      }
      /** @type {Record<string, unknown>} */
      const out = {};
      for (const [key, field] of Object.entries(schema.fields)) {
        out[key] = Object.hasOwn(value, key)
          ? check(field, value[key], base[key], below(at, key), report)
          : copy(field, base[key]);
      }
      return out;
    }
    case 'array': {
      if (!Array.isArray(value)) {
        report(t('app-state-expected-list', { path, got: describe(value) }));
        return copy(schema, base);
      }
      if (value.length > schema.maxLength) {
        report(t('app-state-too-many', { path, max: String(schema.maxLength), count: String(value.length) }));
      }
      // Entry i is merged over the current entry i, or over the item's defaults for a new entry. Array.from
      // visits a list's holes too (map skips them and would keep them: new Array(2) from demo.set or a
      // structured clone), so a hole is checked as undefined and named like any bad entry.
      return Array.from(value.slice(0, schema.maxLength), (v, i) =>
        check(schema.item, v, base[i] ?? defaultsBelow(schema.item), below(at, i), report));
    }
    default: // unreachable while SCHEMA is built of the helpers above
      throw new Error(`unknown schema type ${/** @type {{type: string}} */ (schema).type}`);
  }
}

/**
 * A deep copy of a valid value, led by its schema (structuredClone is several times slower here).
 * @param {Schema} schema
 * @param {Walked} value
 * @returns {Walked}
 */
function copy(schema, value) {
  switch (schema.type) {
    case 'vector': return value.slice();
    case 'object': {
      /** @type {Record<string, unknown>} */
      const out = {};
      for (const key in schema.fields) out[key] = copy(schema.fields[key], value[key]);
      return out;
    }
    case 'array': return value.map((/** @type {Walked} */ v) => copy(schema.item, v));
    default: return value; // numbers, enums and booleans are immutable
  }
}

/** A number as a person reads it: a real minus sign, the locale's decimal separator. @param {number} v */
const spoken = (v) => (v < 0 ? `−${-v}` : String(v)).replace('.', decimalSeparator());

/**
 * One number checked against its schema: non-numbers keep `base`, numbers out of range are clamped,
 * a fraction where a whole number belongs is rounded, each with a message.
 * @param {{min: number, max: number, integer?: boolean}} schema
 * @param {unknown} value
 * @param {number} base
 * @param {Place} at
 * @param {(text: string) => void} report
 * @returns {number}
 */
function checkNumber(schema, value, base, at, report) {
  // The control's words, looked up only for a message.
  const nameOf = () => at.name?.(keysOf(at));
  if (typeof value !== 'number' || !Number.isFinite(value)) {
    const name = nameOf();
    if (name === undefined) report(t('app-state-not-number', { path: at.text, min: String(schema.min), max: String(schema.max), got: describe(value), kept: String(base) }));
    else {
      const args = { name, got: describe(value), min: spoken(schema.min), max: spoken(schema.max), kept: spoken(base) };
      report(typeof value === 'string' ? t('app-control-not-number-typed', args) : t('app-control-not-number', args));
    }
    return base;
  }
  let v = schema.integer ? Math.round(value) : value;
  if (v < schema.min || v > schema.max) {
    v = Math.min(schema.max, Math.max(schema.min, v));
    const name = nameOf();
    report(name === undefined
      ? t('app-state-outside', { path: at.text, value: String(value), min: String(schema.min), max: String(schema.max), set: String(v) })
      : t('app-control-outside', { name, value: spoken(value), min: spoken(schema.min), max: spoken(schema.max), set: spoken(v) }));
  } else if (v !== value) {
    const name = nameOf();
    report(name === undefined
      ? t('app-state-not-whole', { path: at.text, value: String(value), set: String(v) })
      : t('app-control-not-whole', { name, value: spoken(value), set: spoken(v) }));
  }
  return v;
}

/**
 * One typed number for a value that is not a field of the state (a colour's intensity), checked as
 * validate() checks a field, in the same words.
 * @param {{min: number, max: number, integer?: boolean}} schema its range
 * @param {unknown} value
 * @param {number} base the value kept for a non-number
 * @param {string} name the control's words
 * @returns {{value: number, messages: string[]}}
 */
export function checkTyped(schema, value, base, name) {
  /** @type {string[]} */
  const messages = [];
  const checked = checkNumber(schema, value, base, { up: null, key: null, text: name, name: () => name }, (text) => messages.push(text));
  return { value: checked, messages };
}

/**
 * @param {unknown} value
 * @returns {value is Record<string, unknown>}
 */
function isPlainObject(value) {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}

/**
 * A short, inert description of an untrusted value for a message (shown as text, never as HTML).
 * @param {unknown} value
 * @returns {string}
 */
function describe(value) {
  if (typeof value === 'number' || typeof value === 'boolean' || value == null) return String(value);
  if (typeof value === 'string') return `"${clip(value)}"`;
  if (Array.isArray(value)) return value.length <= 4 && value.every((v) => typeof v === 'number')
    ? `[${value.join(', ')}]` : t('app-value-list', { count: value.length, shown: String(value.length) });
  return typeof value === 'object' ? t('app-value-object') : t('app-value-kind', { kind: typeof value });
}

/**
 * @param {string} text
 * @param {number} [max]
 * @returns {string}
 */
function clip(text, max = 40) {
  return text.length > max ? `${text.slice(0, max)}…` : text;
}
