// A colour as a picker and an intensity: the picker holds the hue and chroma at full intensity (the
// colour divided by its largest component), the intensity is that largest component. DOM-free, so
// node tests the conversion (tests/unit/color-intensity.test.js).

/** Written components are rounded to this many decimals: far below 1/255, and a step up then down returns exactly. */
const DECIMALS = 4;
const round = (/** @type {number} */ x) => Math.round(x * 10 ** DECIMALS) / 10 ** DECIMALS;

/**
 * The intensity of a colour: its largest component.
 * @param {number[]} rgb in [0, 1]
 * @returns {number}
 */
export const intensityOf = (rgb) => Math.max(...rgb);

/**
 * The colour at full intensity: rgb / max(rgb); white for black, which has no hue.
 * @param {number[]} rgb in [0, 1]
 * @returns {number[]} with largest component 1
 */
export function hueOf(rgb) {
  const max = intensityOf(rgb);
  return max > 0 ? rgb.map((c) => c / max) : [1, 1, 1];
}

/**
 * The colour for a hue at an intensity: hue / max(hue) · intensity, rounded; black for a black hue.
 * @param {number[]} hue any RGB in [0, 1] (a picker's colour; it is brought to full intensity first)
 * @param {number} intensity in [0, 1]
 * @returns {number[]} rgb
 */
export function fromHue(hue, intensity) {
  const max = intensityOf(hue);
  return hue.map((c) => (max > 0 ? round((c / max) * intensity) : 0));
}

/**
 * A hue as the `#rrggbb` of an <input type=color>.
 * @param {number[]} rgb in [0, 1]
 * @returns {string}
 */
export const toHex = (rgb) => `#${rgb.map((c) => Math.round(c * 255).toString(16).padStart(2, '0')).join('')}`;

/**
 * An <input type=color>'s `#rrggbb` as RGB in [0, 1].
 * @param {string} hex
 * @returns {number[]}
 */
export const fromHex = (hex) => [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16) / 255);
