// The control panel, built from the table in control-table.js: each entry becomes a slider, a set of
// sliders, a select or a checkbox, by the schema type at its path, with its range read from the
// schema. Controls keep no state of their own: an input calls app.edit(path, value), which the page
// validates like any other input, and sync() writes the current state back into every control.
import { copyLink, h, setHidden, symbol } from './dom.js';
import { COMPONENTS, CONTROLS, LIGHT_CONTROLS, PANEL_SECTIONS, SKIP_LINKS, controlLabel, controlName, precision, readNumber, roundTo, sliderValueText } from './control-table.js';
import { LIGHT_SCHEMA, MAX_LIGHTS, SCHEMA, checkTyped, defaults, schemaAt } from '../scene/state.js';
import { TOUR_SECTIONS } from '../scene/tour.js';
import { LINE_COLORS } from '../core/colors.js';
import { fromHex, fromHue, hueOf, intensityOf, toHex } from './color-intensity.js';
import './controls.css';

const read = (state, path) => path.reduce((o, k) => o[k], state);

/** A control's messages name it in the lecture's words ('g_a (global ambient), red: …'), not by its state path. */
const WORDS = { name: (path) => controlLabel(path) };

/** A slider's scale: `toUi` maps a value to the slider's position, `fromUi` back, `format` shows a value. */
const SCALES = {
  linear: {
    toUi: (v) => v,
    fromUi: (t) => t,
    format: (v, digits) => (digits === undefined ? String(v) : v.toFixed(digits)),
  },
  log: {
    toUi: (v) => Math.log2(v),
    fromUi: (t) => Math.round(2 ** t * 100) / 100,
    format: (v, digits) => (v >= 100 ? v.toFixed(0) : v.toFixed(digits)),
  },
};

/** One term alone, or all three: the term-view shortcut for the three term switches. */
const TERM_VIEWS = {
  all: [true, true, true], ambient: [true, false, false], diffuse: [false, true, false], specular: [false, false, true],
};

/** Fills a colour sample. @param {HTMLElement} el @param {number[]} rgb in [0, 1] */
/** Paints a colour sample; only a new colour touches the element. */
const paint = (el, rgb) => {
  const css = `rgb(${rgb.map((c) => Math.round(c * 255)).join(' ')})`;
  if (el.dataset.rgb !== css) {
    el.style.background = css;
    el.dataset.rgb = css;
  }
};
const swatch = (rgb) => {
  const el = h('span', { class: 'swatch', 'aria-hidden': 'true' });
  if (rgb) paint(el, rgb);
  return el;
};
const fragment = (...nodes) => {
  const f = document.createDocumentFragment();
  f.append(...nodes);
  return f;
};

/**
 * @param {HTMLElement} root the panel element
 * @param {object} app
 * @param {() => import('../scene/state.js').State} app.getState the current state (the controls may show an older one)
 * @param {(path: (string|number)[], value: unknown, words?: {name?: (path: (string|number)[]) => (string|undefined),
 *   messages?: string[]}) => void} app.edit sets the value at a state path; words: how its messages name the
 *   control, and problems found before the state's (a typed intensity)
 * @param {(patch: object) => void} app.update merges a partial state
 * @param {(name: string) => void} app.loadPreset
 * @param {() => string} app.link the exact link to the current scene (written to the URL first)
 * @param {() => void} app.resetView the camera back to the step's preset
 * @param {() => void} app.endEdit a gesture ended: the next edit of the same path is a new undo step
 * @param {(path: (string|number)[]) => void} app.reset sets the value at a path back to the step's preset
 * @param {() => void} app.resetAll the whole step's preset
 * @param {() => void} app.undo
 * @param {() => void} app.redo
 * @param {Record<string, () => Node[]>} [app.slots] the DOM of slots other modules own (the OBJ file's button)
 * @returns {{sync: (state: object, preset: string|null, history?: {undo: number, redo: number}) => void}}
 */
export function createControls(root, app) {
  const syncs = [];
  /** @type {((state: object) => void)[]} the syncs of the current list of lights (rebuilt when it changes length) */

  /**
   * Sets a value from a control and shows it in every control at once, in the input's own frame: the
   * field beside a slider, its spoken value, a colour's swatch and picker change with the thumb, and
   * the panel pass after the frame finds the controls already right (no second frame to composite).
   */
  function edit(path, value, words = WORDS) {
    const done = app.edit(path, value, words);
    const state = app.getState();
    for (const s of syncs) s(state);
    for (const s of lightSyncs) s(state);
    return done;
  }

  /** Connects an input to a state path: its input event edits the state, sync() writes the value back. */
  function bind(input, path, { toUi = (v) => v, fromUi = (v) => v } = {}) {
    const raw = () => (input.type === 'checkbox' ? input.checked : input.type === 'range' || input.type === 'number' ? Number(input.value) : input.value);
    input.addEventListener('input', () => edit(path, fromUi(raw())));
    input.addEventListener('change', () => app.endEdit());
    // sync() writes only what differs from what the control shows, so a state change touches only
    // the controls of the values that changed.
    syncs.push((state) => {
      const value = read(state, path);
      if (input.type === 'checkbox') {
        if (input.checked !== value) input.checked = value;
      } else {
        const text = String(toUi(value));
        if (input.value !== text) input.value = text;
      }
    });
    return input;
  }

  // One maker per schema type: (entry, element id, full path, schema, text) -> a block element, or
  // an array of inline nodes that go in a row. text.label() and text.symbol() make fresh nodes.
  // A slider says what the field beside it shows ('s = 64', not the log2 s it is at), written by edit()
  // in the input event itself, so a screen reader hears the new value as the slider moves, before the frame.
  // A slider with a reach covers ±reach, the useful region; its field takes the schema's whole range.
  function slider(entry, id, path, { min, max }, label, name) {
    const scale = SCALES[entry.scale];
    const [low, high] = entry.reach ? [Math.max(min, -entry.reach), Math.min(max, entry.reach)] : [min, max];
    const input = bind(h('input', { type: 'range', id, min: scale.toUi(low), max: scale.toUi(high), step: entry.step, 'aria-label': name }), path, scale);
    const field = valueField(`${id}-value`, name, {
      value: (state) => read(state, path),
      format: (v) => scale.format(v, entry.digits),
      step: entry.scale === 'log' ? 1 : entry.step,
      decimals: precision(entry),
      // A typed value goes to validate() as typed: a number, or the text itself, which it names.
      edit: (typed) => edit(path, typed),
    });
    const say = (text) => input.setAttribute('aria-valuetext', sliderValueText(entry, text));
    let said = null;
    syncs.push((state) => {
      const text = scale.format(read(state, path), entry.digits);
      if (said !== text) {
        said = text;
        say(text);
      }
    });
    const labelEl = h('label', { for: id, ondblclick: () => app.reset(path) }, label);
    return h('div', { class: 'slider' }, labelEl, input, field, entry.components ? null : resetButton(name, path));
  }

  /** The ↺ button that sets a control back to the current step's preset (as does a double-click on its label). */
  const resetButton = (name, path) => h('button', {
    type: 'button', class: 'reset', 'aria-label': `reset ${name}`, title: 'Reset to this step\'s value (or double-click the label)',
    onclick: () => app.reset(path),
  }, '↺');

  /**
   * The number field beside a slider: shows the value, takes a typed one on Enter or leaving the
   * field (a bad one gets validate()'s message, and the field shows the value kept), and steps by
   * `step` with the up and down arrows. While it is being typed in, sync() leaves it alone. A typed
   * number is read with a decimal comma as a point and kept to the `decimals` the field shows.
   */
  function valueField(id, name, { value, format, step, decimals: kept, edit }) {
    const field = h('input', { type: 'text', inputmode: 'decimal', id, class: 'value', 'aria-label': `${name}, value`, autocomplete: 'off', spellcheck: false });
    let typing = false;
    const decimals = (String(step).split('.')[1] ?? '').length;
    field.addEventListener('input', () => { typing = true; });
    field.addEventListener('blur', () => { typing = false; });
    field.addEventListener('change', () => {
      typing = false;
      const typed = readNumber(field.value);
      edit(typeof typed === 'number' ? roundTo(typed, kept) : typed);
      app.endEdit();
      // A kept value: the state did not change, so put the shown value back here.
      field.value = format(value(app.getState()));
    });
    field.addEventListener('keydown', (/** @type {KeyboardEvent} */ event) => {
      const sign = { ArrowUp: 1, ArrowDown: -1 }[event.key];
      if (!sign) return;
      event.preventDefault();
      typing = false;
      edit(Number((value(app.getState()) + sign * step).toFixed(decimals)));
      app.endEdit();
    });
    syncs.push((state) => {
      const text = format(value(state));
      if (!typing && field.value !== text) field.value = text;
    });
    return field;
  }

  /**
   * A colour: a picker for its hue, an intensity slider (its largest component) with a field, and the
   * R, G, B sliders under "RGB". The hue is kept while the colour is the one these controls wrote, so
   * an intensity taken to 0 and back keeps it; picking a colour at intensity 0 picks it at 1.
   */
  function color(entry, id, path, schema, text) {
    const sample = swatch();
    syncs.push((state) => paint(sample, read(state, path)));
    let kept = null; // {hue, rgb}: the hue behind the colour last written here
    const hueNow = (rgb) => (kept && kept.rgb.every((c, k) => c === rgb[k]) ? kept.hue : hueOf(rgb));
    const write = (hue, intensity, words = WORDS) => {
      kept = { hue, rgb: fromHue(hue, intensity) };
      return edit(path, kept.rgb, words);
    };
    const name = text.name();
    const picker = h('input', { type: 'color', id: `${id}-picker`, 'aria-label': `${name}, colour` });
    picker.addEventListener('input', () => {
      const intensity = intensityOf(read(app.getState(), path));
      write(fromHex(picker.value), intensity > 0 ? intensity : 1);
    });
    picker.addEventListener('change', () => app.endEdit());
    syncs.push((state) => {
      const hex = toHex(hueNow(read(state, path)));
      if (picker.value !== hex) picker.value = hex;
    });
    const intensityId = `${id}-intensity`;
    const intensityName = `${name}, intensity`;
    const setIntensity = (value) => {
      const rgb = read(app.getState(), path);
      // The intensity is checked as one number in its own words: out of range, one message (not one
      // per channel the hue spreads it to); not a number, the colour stays with one message.
      const now = intensityOf(rgb);
      const typed = checkTyped(schemaAt([0], schema), value, now, controlLabel(path, 'intensity'));
      const words = { ...WORDS, messages: typed.messages };
      if (typed.value === now) return edit(path, rgb, words);
      return write(hueNow(rgb), typed.value, words);
    };
    const format = (v) => v.toFixed(entry.digits);
    const intensity = h('input', { type: 'range', id: intensityId, min: 0, max: 1, step: entry.step, 'aria-label': intensityName });
    const say = (value) => intensity.setAttribute('aria-valuetext', sliderValueText(entry, value));
    intensity.addEventListener('input', () => setIntensity(Number(intensity.value)));
    intensity.addEventListener('change', () => app.endEdit());
    let said = null;
    syncs.push((state) => {
      const shown = format(intensityOf(read(state, path)));
      if (intensity.value !== shown) intensity.value = shown;
      if (said !== shown) {
        said = shown;
        say(shown);
      }
    });
    const field = valueField(`${intensityId}-value`, intensityName, {
      value: (state) => intensityOf(read(state, path)), format, step: entry.step, decimals: precision(entry), edit: setIntensity,
    });
    return h('fieldset', { class: 'vector color' },
      h('legend', {}, text.label(), sample, resetButton(name, path)),
      h('div', { class: 'slider' }, h('label', { for: picker.id, ondblclick: () => app.reset(path) }, 'colour'), picker),
      h('div', { class: 'slider' }, h('label', { for: intensityId, ondblclick: () => app.reset(path) }, 'intensity'), intensity, field),
      h('details', { class: 'rgb' }, h('summary', {}, 'RGB'),
        ...COMPONENTS.rgb.map((label, k) => slider(entry, `${id}-${k}`, [...path, k], schema, label, text.name(k)))));
  }

  function vector(entry, id, path, schema, text) {
    if (entry.components === 'rgb') return color(entry, id, path, schema, text);
    return h('fieldset', { class: 'vector' },
      h('legend', {}, text.label(), resetButton(text.name(), path)),
      ...COMPONENTS[entry.components].map((name, k) => slider(entry, `${id}-${k}`, [...path, k], schema, name, text.name(k))));
  }

  function select(entry, id, path, schema, text) {
    const options = entry.options ?? schema.values.map((value) => [value, value]);
    return [h('label', { for: id }, `${entry.label} `),
      bind(h('select', { id, 'aria-label': text.lightName() }, ...options.map(([value, label]) => h('option', { value }, label))), path)];
  }

  const checkbox = (entry, id, path, schema, text) =>
    [h('label', { class: 'toggle' }, bind(h('input', { type: 'checkbox', id, 'aria-label': text.lightName() }), path), text.symbol(), ` ${entry.label}`)];

  const MAKERS = {
    number: (entry, id, path, schema, text) => slider(entry, id, path, schema, text.label(), text.name()),
    vector,
    enum: select,
    boolean: checkbox,
  };

  /**
   * Makes one entry. `at` places it: `id` prefixes the element id, `path` the state path, `schema`
   * is where the entry's path starts, `n` is a light's number (for the i in l_{d,i}).
   */
  function make(entry, at) {
    if (entry.slot) return (SLOTS[entry.slot] ?? app.slots[entry.slot])(at);
    const text = {
      symbol: () => (entry.symbol ? symbol(at.n ? entry.symbol.replace(',i}', `,${at.n}}`) : entry.symbol) : null),
      label: () => (entry.symbol ? h('span', {}, text.symbol(), ` ${entry.label}`) : entry.label),
      // The accessible name, with the group; a light's select or checkbox needs one for the light's number.
      name: (component) => controlName(entry, { n: at.n, component }),
      lightName: () => (at.n ? controlName(entry, { n: at.n }) : null),
    };
    const schema = schemaAt(entry.path, at.schema);
    return MAKERS[schema.type](entry, `${at.id}${entry.id}`, [...at.path, ...entry.path], schema, text);
  }

  /** Makes the entries and lays them out: inline ones in rows, consecutive entries of one box in its div. */
  function layout(entries, at) {
    const nodes = [];
    let row = null;
    let box = null;
    for (const entry of entries) {
      if (entry.box !== box?.spec) {
        row = null;
        box = entry.box ? { spec: entry.box, el: h('div', { id: entry.box.id }) } : null;
        if (box) {
          const { el, spec } = box;
          syncs.push((state) => setHidden(el, !spec.shown(state)));
          nodes.push(el);
        }
      }
      const append = (node) => (box ? box.el.append(node) : nodes.push(node));
      const made = make(entry, at);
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

  // The widgets that are not one state value.
  // The presets in the tour's order and groups, each named by its step.
  let number = 0;
  const presetSelect = h('select', { id: 'preset' },
    ...TOUR_SECTIONS.map((section) => h('optgroup', { label: section.title },
      ...section.steps.map((s) => h('option', { value: s.preset }, `${++number}. ${s.title}`)))),
    h('option', { value: '', disabled: true }, 'changed (copy the link to keep it)'));
  presetSelect.addEventListener('change', () => app.loadPreset(presetSelect.value));
  const copied = h('span', { class: 'hint', role: 'status' });

  const termView = h('select', { id: 'term-view' },
    ...Object.keys(TERM_VIEWS).map((k) => h('option', { value: k }, k === 'all' ? 'all terms' : `${k} alone`)),
    h('option', { value: '', disabled: true }, 'other mix'));
  termView.addEventListener('change', () => {
    const [ambient, diffuse, specular] = TERM_VIEWS[termView.value];
    app.update({ terms: { ambient, diffuse, specular } });
  });
  syncs.push((state) => {
    const { ambient, diffuse, specular } = state.terms;
    const match = Object.entries(TERM_VIEWS).find(([, t]) => t[0] === ambient && t[1] === diffuse && t[2] === specular);
    const value = match ? match[0] : '';
    if (termView.value !== value) termView.value = value;
  });

  const lightsBox = h('div', { class: 'lights' });
  const addLight = h('button', {
    type: 'button',
    onclick: () => {
      const { lights } = app.getState();
      if (lights.length < MAX_LIGHTS) app.update({ lights: [...lights, defaults(LIGHT_SCHEMA)] });
    },
  }, 'Add a light');

  // Undo, redo and reset all; the keys (Ctrl+Z, Ctrl+Shift+Z, Ctrl+Y) are the page's (main.js).
  const undo = h('button', { type: 'button', id: 'undo', 'aria-keyshortcuts': 'Control+Z', title: 'Undo (Ctrl+Z)', onclick: () => app.undo() }, '↶ Undo');
  const redo = h('button', { type: 'button', id: 'redo', 'aria-keyshortcuts': 'Control+Shift+Z Control+Y', title: 'Redo (Ctrl+Shift+Z or Ctrl+Y)', onclick: () => app.redo() }, '↷ Redo');
  const resetAll = h('button', { type: 'button', id: 'reset-all', title: 'Every control back to this step\'s preset', onclick: () => app.resetAll() }, 'Reset all');

  const SLOTS = {
    history: () => [undo, redo, resetAll],
    preset: () => [h('label', { for: 'preset' }, 'step '), presetSelect,
      h('button', { type: 'button', onclick: () => copyLink(app.link(), copied) }, 'Copy link'), copied],
    'term-view': () => [h('label', { for: 'term-view' }, 'show '), termView],
    'normals-key': () => [h('span', { class: 'hint' }, swatch(LINE_COLORS.correct), ' N·n (correct), ', swatch(LINE_COLORS.naive), ' M·n (naive)')],
    'axes-key': () => [h('span', { class: 'hint' }, 'x ', swatch(LINE_COLORS.axes[0]), ' y ', swatch(LINE_COLORS.axes[1]), ' z ', swatch(LINE_COLORS.axes[2]),
      '; the object\'s bright, the world\'s dim, the eye\'s lower left')],
    lights: () => fragment(lightsBox, addLight),
    // The camera of the step's preset (what double-click and 0 on the canvas do).
    'reset-view': () => [h('button', { type: 'button', id: 'reset-view', onclick: () => app.resetView() }, 'Reset view')],
    // The list without light i: the others are sent whole, since validate() merges entry by entry.
    remove: ({ i, n }) => [h('button', {
      type: 'button',
      'aria-label': `Remove light ${n}`,
      onclick: () => app.update({ lights: app.getState().lights.filter((_, j) => j !== i) }),
    }, 'Remove')],
  };

  let lightCount = -1;
  const lightSyncs = [];
  function buildLights(count) {
    // A rebuild (a light removed or added) must not drop the keyboard focus to the page's start:
    // focus inside the list moves to the summary of the light now at that place, or to "Add a light".
    const focused = [...lightsBox.children].findIndex((light) => light.contains(document.activeElement));
    lightsBox.replaceChildren();
    lightSyncs.length = 0;
    for (let i = 0; i < count; i++) {
      const before = syncs.length;
      const at = { id: `light-${i}-`, path: ['lights', i], schema: LIGHT_SCHEMA, i, n: i + 1 };
      lightsBox.append(h('details', { class: 'light', open: i === 0 },
        h('summary', {}, `Light ${i + 1}`), ...layout(LIGHT_CONTROLS, at)));
      // The light's syncs belong to this build of the list; move them out of the fixed ones.
      lightSyncs.push(...syncs.splice(before));
    }
    if (focused >= 0) (lightsBox.children[Math.min(focused, count - 1)]?.querySelector('summary') ?? addLight).focus();
  }

  const top = { id: '', path: [], schema: SCHEMA };
  const sections = Object.fromEntries(Object.entries(PANEL_SECTIONS).map(([key, title]) => [key,
    h('details', { class: 'section', id: `section-${key}`, open: true }, h('summary', {}, title),
      ...layout(CONTROLS.filter((entry) => entry.group === key), top))]));
  // The panel's background is on a box inside the column, not on the scrolling column itself: Chrome
  // composites a scroller with an opaque background into layers of its own, and on a software
  // compositor (SwiftShader) that doubled what every frame cost (docs/speed.md, "The controls' column").
  root.replaceChildren(h('div', { class: 'controls-body' }, skipLinks(sections), ...Object.values(sections)));

  return {
    sync(state, preset, history = { undo: 0, redo: 0 }) {
      if (undo.disabled !== !history.undo) undo.disabled = !history.undo;
      if (redo.disabled !== !history.redo) redo.disabled = !history.redo;
      if (state.lights.length !== lightCount) {
        lightCount = state.lights.length;
        buildLights(lightCount);
      }
      if (presetSelect.value !== (preset ?? '')) presetSelect.value = preset ?? '';
      const full = state.lights.length >= MAX_LIGHTS;
      if (addLight.disabled !== full) addLight.disabled = full;
      for (const s of syncs) s(state);
      for (const s of lightSyncs) s(state);
    },
  };
}

/**
 * The links at the top of the panel that move the keyboard to a section (SKIP_LINKS), opening it if
 * it was closed: focus goes to its summary, so the next Tab is its first control.
 * @param {Record<string, HTMLDetailsElement>} sections by key
 */
function skipLinks(sections) {
  const link = (key) => h('a', {
    href: `#section-${key}`,
    onclick: (/** @type {MouseEvent} */ event) => {
      event.preventDefault(); // the URL's hash holds the scene
      sections[key].open = true;
      sections[key].querySelector('summary').focus();
    },
  }, key);
  return h('nav', { class: 'skip-links', 'aria-label': 'Skip to a section' },
    'Skip to: ', ...SKIP_LINKS.flatMap((key, i) => (i ? [' · ', link(key)] : [link(key)])));
}

