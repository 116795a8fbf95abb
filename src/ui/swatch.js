// A colour sample: the small square beside a colour control's legend and in the overlays' keys.
import { h } from './dom.js';

/**
 * Paints a colour sample; only a new colour touches the element.
 * @param {HTMLElement} el
 * @param {readonly number[]} rgb in [0, 1]
 */
export function paint(el, rgb) {
  const css = `rgb(${rgb.map((c) => Math.round(c * 255)).join(' ')})`;
  if (el.dataset.rgb !== css) {
    el.style.background = css;
    el.dataset.rgb = css;
  }
}

/**
 * A colour sample, hidden from screen readers (the words beside it say the colour).
 * @param {readonly number[]} [rgb] in [0, 1]; absent, painted later with paint()
 * @returns {HTMLSpanElement}
 */
export function swatch(rgb) {
  const el = h('span', { class: 'swatch', 'aria-hidden': 'true' });
  if (rgb) paint(el, rgb);
  return el;
}
