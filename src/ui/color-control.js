// A colour control, made by the control builder for a vector entry with 'rgb' components: a picker for
// its hue, an intensity slider (its largest component) with a field, and the R, G, B sliders under
// "RGB". The hue is kept while the colour is the one these controls wrote, so an intensity taken to 0
// and back keeps it; picking a colour at intensity 0 picks it at 1. The conversions are
// color-intensity.js'.
import { h } from './dom.js';
import { COMPONENTS, CONTROL_WORDS, controlLabel, fieldNumber, precision, sliderValueText } from './control-table.js';
import { t } from '../i18n/i18n.js';
import { checkTyped, schemaAt } from '../scene/state.js';
import { fromHex, fromHue, hueOf, intensityOf, toHex } from './color-intensity.js';
import { paint, swatch } from './swatch.js';
import { valueAt } from './state-path.js';

/** @typedef {import('./control-builder.js').Target} Target */
/** @typedef {import('./control-builder.js').EditWords} EditWords */
/** @typedef {import('./control-table.js').ControlEntry} ControlEntry */
/** @typedef {import('../scene/state.js').State} State */

/**
 * The builder's parts a colour control is made of.
 * @typedef {object} ColorKit
 * @property {import('./control-builder.js').BuilderApp} app
 * @property {(path: (string|number)[], value: unknown, words?: EditWords) => unknown} edit sets a value and syncs every control
 * @property {(entry: ControlEntry, target: Target, label: Node|string, name: string) => HTMLElement} slider
 * @property {(id: string, name: string, how: {value: (state: State) => number, format: (v: number) => string,
 *   step: number, decimals: number, edit: (typed: number|string) => unknown}, watch: Target['watch']) => HTMLInputElement} valueField
 * @property {(name: string, path: (string|number)[]) => HTMLButtonElement} resetButton
 */

/**
 * @param {ColorKit} kit
 * @returns {(entry: ControlEntry, target: Target) => HTMLFieldSetElement}
 */
export function createColorControl({ app, edit, slider, valueField, resetButton }) {
  return function color(entry, target) {
    const { id, path, schema, text, watch } = target;
    const rgbAt = (/** @type {State} */ state) => /** @type {number[]} */ (valueAt(state, path));
    const sample = swatch();
    watch((state) => paint(sample, rgbAt(state)));
    /** @type {{hue: number[], rgb: number[]}|null} the hue behind the colour last written here */
    let kept = null;
    const hueNow = (/** @type {number[]} */ rgb) => (kept && kept.rgb.every((c, k) => c === rgb[k]) ? kept.hue : hueOf(rgb));
    /** @type {(hue: number[], intensity: number, words?: EditWords) => unknown} */
    const write = (hue, intensity, words) => {
      kept = { hue, rgb: fromHue(hue, intensity) };
      return edit(path, kept.rgb, words);
    };
    const name = text.name();
    const picker = h('input', { type: 'color', id: `${id}-picker`, 'aria-label': t('controls-color-name', { name }) });
    picker.addEventListener('input', () => {
      const intensity = intensityOf(rgbAt(app.getState()));
      write(fromHex(picker.value), intensity > 0 ? intensity : 1);
    });
    picker.addEventListener('change', () => app.endEdit());
    watch((state) => {
      const hex = toHex(hueNow(rgbAt(state)));
      if (picker.value !== hex) picker.value = hex;
    });
    const intensityId = `${id}-intensity`;
    const intensityName = t('controls-intensity-name', { name });
    /** @param {unknown} value */
    const setIntensity = (value) => {
      const rgb = rgbAt(app.getState());
      // The intensity is checked as one number in its own words: out of range, one message (not one
      // per channel the hue spreads it to); not a number, the colour stays with one message.
      const now = intensityOf(rgb);
      const range = /** @type {{min: number, max: number}} */ (schemaAt([0], schema));
      const typed = checkTyped(range, value, now, controlLabel(path, t('controls-intensity')) ?? intensityName);
      const words = { ...CONTROL_WORDS, messages: typed.messages };
      if (typed.value === now) return edit(path, rgb, words);
      return write(hueNow(rgb), typed.value, words);
    };
    // The slider's value is the page's own ('0.70'); the field and the spoken value are the reader's ('0,70').
    const format = (/** @type {number} */ v) => fieldNumber(v, entry.digits ?? 2);
    const intensity = h('input', { type: 'range', id: intensityId, min: 0, max: 1, step: entry.step, 'aria-label': intensityName });
    intensity.addEventListener('input', () => setIntensity(Number(intensity.value)));
    intensity.addEventListener('change', () => app.endEdit());
    /** @type {string|null} */
    let said = null;
    watch((state) => {
      const now = intensityOf(rgbAt(state));
      const at = now.toFixed(entry.digits ?? 2);
      if (intensity.value !== at) intensity.value = at;
      const shown = format(now);
      if (said !== shown) {
        said = shown;
        intensity.setAttribute('aria-valuetext', sliderValueText(entry, shown));
      }
    });
    const field = valueField(`${intensityId}-value`, intensityName, {
      value: (state) => intensityOf(rgbAt(state)), format, step: entry.step ?? 0.01, decimals: precision(entry), edit: setIntensity,
    }, watch);
    return h('fieldset', { class: 'vector color' },
      h('legend', {}, text.label(), sample, resetButton(name, path)),
      h('div', { class: 'slider' }, h('label', { for: picker.id, ondblclick: () => app.reset(path) }, t('controls-color')), picker),
      h('div', { class: 'slider' }, h('label', { for: intensityId, ondblclick: () => app.reset(path) }, t('controls-intensity')), intensity, field),
      h('details', { class: 'rgb' }, h('summary', {}, t('controls-rgb')),
        ...COMPONENTS.rgb.map((label, k) => slider(entry, { id: `${id}-${k}`, path: [...path, k], schema, text, watch }, label, text.name(k)))));
  };
}
