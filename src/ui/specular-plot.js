// The classic Phong applets' plot: the specular factor max(cos θ, 0)^s against θ, the angle between
// ĥ and n̂ (Blinn) or r̂ and v̂ (Phong), from 0° to 90°, for the current shininess s, with the
// inspected pixel's lights as points on the curve. An inline SVG, rebuilt by the pixel inspector.
import { decimalSeparator, formatNumber, t } from '../i18n/i18n.js';

const SVG = 'http://www.w3.org/2000/svg';
/** The plot area inside the SVG's viewBox (the axes' labels sit outside it). */
export const PLOT_AREA = Object.freeze({ left: 30, top: 8, width: 200, height: 100 });
const VIEW = [0, 0, PLOT_AREA.left + PLOT_AREA.width + 12, PLOT_AREA.top + PLOT_AREA.height + 34];
/** Samples of the curve, closer together near 0°, where a large s puts all of its peak. */
const SAMPLES = 240;

/** A number as the reader reads it, without trailing zeros: s = 64, s = 2,5 in German. @param {number} v */
const plain = (v) => String(v).replace('.', decimalSeparator());
const round = (/** @type {number} */ x) => Math.round(x * 1000) / 1000;
const x = (/** @type {number} */ degrees) => round(PLOT_AREA.left + (degrees / 90) * PLOT_AREA.width);
const y = (/** @type {number} */ value) => round(PLOT_AREA.top + (1 - value) * PLOT_AREA.height);

/**
 * The specular factor at an angle.
 * @param {number} degrees θ
 * @param {number} shininess s
 */
export const specularFactor = (degrees, shininess) => Math.max(Math.cos((degrees * Math.PI) / 180), 0) ** shininess;

/**
 * The curve's SVG path: M then L commands in viewBox units.
 * @param {number} shininess
 * @returns {string}
 */
export function curvePath(shininess) {
  const points = [];
  for (let k = 0; k <= SAMPLES; k++) {
    const degrees = 90 * (k / SAMPLES) ** 2;
    points.push(`${x(degrees)},${y(specularFactor(degrees, shininess))}`);
  }
  return `M${points.join('L')}`;
}

/**
 * An SVG element with attributes and children.
 * @param {string} tag
 * @param {Record<string, string|number>} attributes
 * @param {...(Node|string)} children
 * @returns {SVGElement}
 */
function svg(tag, attributes, ...children) {
  const el = document.createElementNS(SVG, tag);
  for (const [key, value] of Object.entries(attributes)) el.setAttribute(key, String(value));
  el.append(...children);
  return el;
}

/**
 * @param {number} shininess s
 * @param {number[]} dots each light's ĥ·n̂ (or r̂·v̂) at the inspected pixel
 * @param {'blinn'|'phong'} model
 * @returns {SVGSVGElement}
 */
export function specularPlot(shininess, dots, model) {
  const [a, b] = model === 'phong' ? ['r̂', 'v̂'] : ['ĥ', 'n̂'];
  const { left, top, width, height } = PLOT_AREA;
  const bottom = top + height;
  const s = plain(shininess);
  const label = t('controls-plot-label', { a, b, s });
  /** @type {(tx: number, ty: number, anchor: string, content: string) => SVGElement} */
  const text = (tx, ty, anchor, content) => svg('text', { x: tx, y: ty, 'text-anchor': anchor }, content);
  const points = dots.map((dot, i) => {
    const clamped = Math.min(Math.max(dot, -1), 1);
    const degrees = Math.min((Math.acos(clamped) * 180) / Math.PI, 90);
    return svg('circle', { class: 'plot-point', cx: x(degrees), cy: y(Math.max(clamped, 0) ** shininess), r: 3, 'data-dot': dot },
      svg('title', {}, t('controls-plot-point', { n: i + 1, a, b, dot: formatNumber(dot, 4), angle: formatNumber(degrees, 2) })));
  });
  return /** @type {SVGSVGElement} */ (svg('svg', {
    class: 'specular-plot', viewBox: VIEW.join(' '), role: 'img', 'aria-label': label,
    'data-plot': [left, top, width, height].join(' '), 'data-shininess': shininess,
  },
  svg('title', {}, label),
  svg('path', { class: 'plot-axes', d: `M${left},${top}V${bottom}H${left + width}`, fill: 'none' }),
  svg('path', { class: 'plot-curve', d: curvePath(shininess), fill: 'none' }),
  ...points,
  text(left - 4, top + 4, 'end', '1'), text(left - 4, bottom, 'end', '0'),
  text(left, bottom + 13, 'middle', '0°'), text(left + width / 2, bottom + 13, 'middle', '45°'), text(left + width, bottom + 13, 'middle', '90°'),
  text(left + width / 2, bottom + 28, 'middle', t('controls-plot-axis', { a, b, s }))));
}
