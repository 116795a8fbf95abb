// The generic half of the control panel: turns entries of the table in control-table.js into labelled
// widgets, each by the schema type at its path (a number is a slider with a number field, a vector a
// set of sliders, a colour the colour control, an enum a select, a boolean a checkbox), with its range
// read from the schema. Widgets keep no state of their own: an input calls app.edit(path, value, words),
// which the page validates like any other input (out of range is clamped, with a message in the
// control's own words), and sync() writes the current state back into every widget. Entries that are
// not one state value (`slot`) are made by the widget the caller names for the slot.
import { h, setHidden, symbol } from './dom.js';
import { COMPONENTS, CONTROL_WORDS, controlName, fieldNumber, plainNumber, precision, readNumber, roundTo, sliderValueText } from './control-table.js';
import { t, tAttr } from '../i18n/i18n.js';
import { schemaAt } from '../scene/state.js';
import { createColorControl } from './color-control.js';
import { valueAt } from './state-path.js';

/** @typedef {import('../scene/state.js').State} State */
/** @typedef {import('./control-table.js').ControlEntry} ControlEntry */
/** @typedef {import('./state-path.js').StatePath} StatePath */
/** @typedef {(state: State) => void} Sync writes the state into one widget, touching only what differs */

/**
 * How an edit's messages name the control, and problems found before the state's (a typed intensity).
 * @typedef {object} EditWords
 * @property {(path: StatePath) => (string|undefined)} [name]
 * @property {string[]} [messages]
 */

/**
 * What the widgets ask of the page.
 * @typedef {object} BuilderApp
 * @property {() => State} getState the current state (the widgets may show an older one)
 * @property {(path: StatePath, value: unknown, words?: EditWords) => unknown} edit sets the value at a state path
 * @property {() => void} endEdit a gesture ended: the next edit of the same path is a new undo step
 * @property {(path: StatePath) => void} reset sets the value at a path back to the step's preset
 */

/**
 * The schema node at an entry's path (src/scene/state.js): the kinds a control is made for.
 * @typedef {import('../scene/state.js').NumberSchema|import('../scene/state.js').VectorSchema
 *   |import('../scene/state.js').EnumSchema|import('../scene/state.js').BooleanSchema} FieldSchema
 */

/**
 * Where a table's entries are made (the state's top, or one light): `id` prefixes the element ids,
 * `path` the state paths, `schema` is where the entries' paths start, `n` is a light's number (the i
 * in l_{d,i}) and `i` its index; `syncs` collects the syncs of what is made there.
 * @typedef {object} Scope
 * @property {string} id
 * @property {StatePath} path
 * @property {import('../scene/state.js').Schema} schema
 * @property {number} [i]
 * @property {number} [n]
 * @property {Sync[]} syncs
 */

/**
 * A widget for an entry with a `slot`: an array of inline nodes that go in a row, or one block node.
 * @typedef {(scope: Scope) => Node|Node[]} SlotMaker
 */

/**
 * An entry's words, made fresh for each use: label() and symbol() are new nodes every time.
 * @typedef {object} EntryText
 * @property {() => DocumentFragment|null} symbol the lecture's symbol, with the light's number for i
 * @property {() => Node|string} label the symbol and the words
 * @property {(component?: number) => string} name the accessible name, with the group and the component
 * @property {() => string|null} lightName a light's select or checkbox's accessible name (its number)
 */

/**
 * What a maker is given for one entry: its element id, its full state path, its schema, its words,
 * and where its syncs go.
 * @typedef {object} Target
 * @property {string} id
 * @property {StatePath} path
 * @property {FieldSchema} schema
 * @property {EntryText} text
 * @property {(sync: Sync) => void} watch
 */

/**
 * A slider's scale: `toUi` maps a value to the slider's position, `fromUi` back, `format` shows a value
 * in the reader's locale (the field beside the slider; its decimal separator is the language's).
 * @typedef {object} Scale
 * @property {(v: number) => number} toUi
 * @property {(t: number) => number} fromUi
 * @property {(v: number, digits?: number) => string} format
 */

/** @type {Record<'linear'|'log', Scale>} */
const SCALES = {
  linear: {
    toUi: (v) => v,
    fromUi: (t) => t,
    format: (v, digits) => (digits === undefined ? plainNumber(v) : fieldNumber(v, digits)),
  },
  log: {
    toUi: (v) => Math.log2(v),
    fromUi: (t) => Math.round(2 ** t * 100) / 100,
    format: (v, digits) => (v >= 100 ? fieldNumber(v, 0) : fieldNumber(v, digits ?? 0)),
  },
};

/**
 * @param {BuilderApp} app
 */
export function createControlBuilder(app) {
  /** @type {Sync[][]} every scope's syncs: the fixed ones first, then each syncGroup() */
  const lists = [[]];
  const [fixed] = lists;
  const syncAll = (/** @type {State} */ state) => {
    for (const list of lists) for (const s of list) s(state);
  };

  /**
   * Sets a value from a control and shows it in every control at once, in the input's own frame: the
   * field beside a slider, its spoken value, a colour's swatch and picker change with the thumb, and
   * the panel pass after the frame finds the controls already right (no second frame to composite).
   * @param {StatePath} path
   * @param {unknown} value
   * @param {EditWords} [words]
   */
  function edit(path, value, words = CONTROL_WORDS) {
    const done = app.edit(path, value, words);
    syncAll(app.getState());
    return done;
  }

  /**
   * Connects an input to a state path: its input event edits the state, sync() writes the value back.
   * @template {HTMLInputElement|HTMLSelectElement} T
   * @param {T} input
   * @param {StatePath} path
   * @param {(sync: Sync) => void} watch
   * @param {{toUi?: (v: any) => unknown, fromUi?: (v: any) => unknown}} [scale]
   * @returns {T}
   */
  function bind(input, path, watch, { toUi = (v) => v, fromUi = (v) => v } = {}) {
    const checkbox = input instanceof HTMLInputElement && input.type === 'checkbox' ? input : null;
    const raw = () => (checkbox ? checkbox.checked : input.type === 'range' || input.type === 'number' ? Number(input.value) : input.value);
    input.addEventListener('input', () => edit(path, fromUi(raw())));
    input.addEventListener('change', () => app.endEdit());
    // sync() writes only what differs from what the control shows, so a state change touches only
    // the controls of the values that changed.
    watch((state) => {
      const value = valueAt(state, path);
      if (checkbox) {
        if (checkbox.checked !== value) checkbox.checked = /** @type {boolean} */ (value);
      } else {
        const text = String(toUi(value));
        if (input.value !== text) input.value = text;
      }
    });
    return input;
  }

  /**
   * The ↺ button that sets a control back to the current step's preset (as does a double-click on its label).
   * @param {string} name the control's accessible name
   * @param {StatePath} path
   */
  const resetButton = (name, path) => h('button', {
    type: 'button', class: 'reset', 'aria-label': tAttr('controls-reset', 'aria-label', { name }), title: tAttr('controls-reset', 'title'),
    onclick: () => app.reset(path),
  }, '↺');

  /**
   * The number field beside a slider: shows the value, takes a typed one on Enter or leaving the
   * field (a bad one gets validate()'s message, and the field shows the value kept), and steps by
   * `step` with the up and down arrows. While it is being typed in, sync() leaves it alone. A typed
   * number is read in the reader's locale (a decimal comma in German or Spanish; a comma is a decimal
   * point in English too) and kept to the `decimals` the field shows.
   * @param {string} id
   * @param {string} name the control's accessible name
   * @param {object} how
   * @param {(state: State) => number} how.value the value shown
   * @param {(value: number) => string} how.format
   * @param {number} how.step what an arrow key adds
   * @param {number} how.decimals a typed number is rounded to
   * @param {(typed: number|string) => unknown} how.edit sets a typed value (the text itself if it is no number)
   * @param {(sync: Sync) => void} watch
   */
  function valueField(id, name, { value, format, step, decimals: kept, edit: set }, watch) {
    const field = h('input', { type: 'text', inputmode: 'decimal', id, class: 'value', 'aria-label': t('controls-value-name', { name }), autocomplete: 'off', spellcheck: false });
    let typing = false;
    const decimals = (String(step).split('.')[1] ?? '').length;
    field.addEventListener('input', () => { typing = true; });
    field.addEventListener('blur', () => { typing = false; });
    field.addEventListener('change', () => {
      typing = false;
      const typed = readNumber(field.value);
      set(typeof typed === 'number' ? roundTo(typed, kept) : typed);
      app.endEdit();
      // A kept value: the state did not change, so put the shown value back here.
      field.value = format(value(app.getState()));
    });
    field.addEventListener('keydown', (event) => {
      const sign = /** @type {Record<string, number>} */ ({ ArrowUp: 1, ArrowDown: -1 })[event.key];
      if (!sign) return;
      event.preventDefault();
      typing = false;
      set(Number((value(app.getState()) + sign * step).toFixed(decimals)));
      app.endEdit();
    });
    watch((state) => {
      const text = format(value(state));
      if (!typing && field.value !== text) field.value = text;
    });
    return field;
  }

  /**
   * A slider with its field. It says what the field beside it shows ('s = 64', not the log2 s it is
   * at), written by edit() in the input event itself, so a screen reader hears the new value as the
   * slider moves, before the frame. A slider with a reach covers ±reach, the useful region; its field
   * takes the schema's whole range.
   * @param {ControlEntry} entry
   * @param {Target} target
   * @param {Node|string} label
   * @param {string} name the accessible name
   */
  function slider(entry, { id, path, schema, watch }, label, name) {
    const scale = SCALES[entry.scale ?? 'linear'];
    const { min, max } = /** @type {import('../scene/state.js').NumberSchema|import('../scene/state.js').VectorSchema} */ (schema);
    const [low, high] = entry.reach ? [Math.max(min, -entry.reach), Math.min(max, entry.reach)] : [min, max];
    const input = bind(h('input', { type: 'range', id, min: scale.toUi(low), max: scale.toUi(high), step: entry.step, 'aria-label': name }), path, watch, scale);
    const numberAt = (/** @type {State} */ state) => /** @type {number} */ (valueAt(state, path));
    const field = valueField(`${id}-value`, name, {
      value: numberAt,
      format: (v) => scale.format(v, entry.digits),
      step: entry.scale === 'log' ? 1 : entry.step ?? 1,
      decimals: precision(entry),
      // A typed value goes to validate() as typed: a number, or the text itself, which it names.
      edit: (typed) => edit(path, typed),
    }, watch);
    /** @type {string|null} */
    let said = null;
    watch((state) => {
      const text = scale.format(numberAt(state), entry.digits);
      if (said !== text) {
        said = text;
        input.setAttribute('aria-valuetext', sliderValueText(entry, text));
      }
    });
    const labelEl = h('label', { for: id, ondblclick: () => app.reset(path) }, label);
    return h('div', { class: 'slider' }, labelEl, input, field, entry.components ? null : resetButton(name, path));
  }

  const color = createColorControl({ app, edit, slider, valueField, resetButton });

  /**
   * @param {ControlEntry} entry
   * @param {Target} target
   */
  function vector(entry, target) {
    if (entry.components === 'rgb') return color(entry, target);
    const { path, text } = target;
    return h('fieldset', { class: 'vector' },
      h('legend', {}, text.label(), resetButton(text.name(), path)),
      ...COMPONENTS[entry.components ?? 'xyz'].map((name, k) => slider(entry, component(target, k), name, text.name(k))));
  }

  /**
   * A vector's component k as an entry of its own: id-k at path.k, a number with the vector's range.
   * @param {Target} target
   * @param {number} k
   * @returns {Target}
   */
  const component = ({ id, path, schema, text, watch }, k) => ({ id: `${id}-${k}`, path: [...path, k], schema, text, watch });

  /**
   * @param {ControlEntry} entry
   * @param {Target} target
   * @returns {Node[]}
   */
  function select(entry, { id, path, schema, text, watch }) {
    const options = entry.options ?? /** @type {import('../scene/state.js').EnumSchema} */ (schema).values.map((value) => [value, value]);
    return [h('label', { for: id }, `${entry.label} `),
      bind(h('select', { id, 'aria-label': text.lightName() }, ...options.map(([value, label]) => h('option', { value }, label))), path, watch)];
  }

  /**
   * @param {ControlEntry} entry
   * @param {Target} target
   * @returns {Node[]}
   */
  const checkbox = (entry, { id, path, text, watch }) =>
    [h('label', { class: 'toggle' }, bind(h('input', { type: 'checkbox', id, 'aria-label': text.lightName() }), path, watch), text.symbol(), ` ${entry.label}`)];

  /** @type {Record<string, (entry: ControlEntry, target: Target) => Node|Node[]>} one maker per schema type */
  const MAKERS = {
    number: (entry, target) => slider(entry, target, target.text.label(), target.text.name()),
    vector,
    enum: select,
    boolean: checkbox,
  };

  /**
   * Makes one entry in a scope.
   * @param {ControlEntry} entry
   * @param {Scope} at
   * @param {Record<string, SlotMaker>} slots
   * @returns {Node|Node[]}
   */
  function make(entry, at, slots) {
    if (entry.slot) {
      const maker = slots[entry.slot];
      if (!maker) throw new Error(`control table: no widget for the slot '${entry.slot}'`);
      return maker(at);
    }
    const path = entry.path ?? [];
    const label = entry.label ?? '';
    /** @type {EntryText} */
    const text = {
      symbol: () => (entry.symbol ? symbol(at.n ? entry.symbol.replace(',i}', `,${at.n}}`) : entry.symbol) : null),
      label: () => (entry.symbol ? h('span', {}, text.symbol(), ` ${label}`) : label),
      // The accessible name, with the group; a light's select or checkbox needs one for the light's number.
      name: (component) => controlName(entry, { n: at.n, component }),
      lightName: () => (at.n ? controlName(entry, { n: at.n }) : null),
    };
    const schema = /** @type {FieldSchema|undefined} */ (schemaAt(path, at.schema));
    const maker = schema && MAKERS[schema.type];
    if (!schema || !maker) throw new Error(`control table: ${entry.id} sets ${path.join('.')}, which has no control kind in the schema`);
    const watch = (/** @type {Sync} */ sync) => { at.syncs.push(sync); };
    return maker(entry, { id: `${at.id}${entry.id}`, path: [...at.path, ...path], schema, text, watch });
  }

  /**
   * Makes the entries and lays them out: inline ones in rows, consecutive entries of one box in its div.
   * @param {ControlEntry[]} entries
   * @param {Scope} at
   * @param {Record<string, SlotMaker>} slots the widgets for the entries' slots
   * @returns {Node[]}
   */
  function layout(entries, at, slots) {
    /** @type {Node[]} */
    const nodes = [];
    /** @type {{name: string|undefined, el: HTMLDivElement}|null} */
    let row = null;
    // Cast, not annotated: a `null` start would narrow the binding to null for the loop's first test.
    let box = /** @type {{spec: NonNullable<ControlEntry['box']>, el: HTMLDivElement}|null} */ (null);
    for (const entry of entries) {
      if (entry.box !== box?.spec) {
        row = null;
        box = entry.box ? { spec: entry.box, el: h('div', { id: entry.box.id }) } : null;
        if (box) {
          const { el, spec } = box;
          at.syncs.push((state) => setHidden(el, !spec.shown(state)));
          nodes.push(el);
        }
      }
      const into = box?.el;
      const append = (/** @type {Node} */ node) => (into ? into.append(node) : nodes.push(node));
      const made = make(entry, at, slots);
      if (!Array.isArray(made)) {
        row = null;
        append(made);
        continue;
      }
      if (!row || !entry.row || row.name !== entry.row) {
        row = { name: entry.row, el: h('div', { class: entry.row ? `row ${entry.row}` : 'row' }) };
        append(row.el);
      }
      row.el.append(...made);
    }
    return nodes;
  }

  return {
    /**
     * The scope at the state's top, whose syncs are the builder's fixed ones.
     * @type {(schema: import('../scene/state.js').Schema) => Scope}
     */
    top: (schema) => ({ id: '', path: [], schema, syncs: fixed }),
    /**
     * A list of syncs that sync() and every edit run, which its owner may empty and refill (a light
     * list rebuilt when it changes length).
     * @returns {Sync[]}
     */
    syncGroup() {
      /** @type {Sync[]} */
      const list = [];
      lists.push(list);
      return list;
    },
    /** Adds a sync to the fixed ones (a widget the caller made that shows a state value). @param {Sync} sync */
    watch(sync) {
      fixed.push(sync);
    },
    layout,
    edit,
    /** Writes the state into every widget. */
    sync: syncAll,
  };
}

/** @typedef {ReturnType<typeof createControlBuilder>} ControlBuilder */
