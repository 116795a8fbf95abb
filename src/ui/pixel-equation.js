// The inspected pixel's equation with its numbers put in, term by term and light by light
// ("I_d = max(0.79, 0)·0.8·0.3 = 0.19"): presentation mode's view of a click, in type read from the
// back of a hall. Its numbers are the inspector's own float64 evaluation (src/lighting/equation.js).
import { h } from './dom.js';
import { TERMS } from './equation-source.js';
import { listSeparator } from './panels.js';
import { decimalSeparator, t } from '../i18n/i18n.js';

/** @typedef {import('./equation-source.js').Term} Term */

/** A number as the hall reads it: 2 decimals, no trailing zeros, no −0, the locale's decimal separator. */
const num = (/** @type {number} */ x) => String(Math.round(x * 100) / 100 + 0).replace('.', decimalSeparator());
/** A colour: one number when its channels agree, else (r, g, b) ('; ' between them where the decimal separator is a comma). */
const colour = (/** @type {ArrayLike<number>} */ c) => (c[0] === c[1] && c[1] === c[2] ? num(c[0]) : `(${Array.from({ length: 3 }, (_, i) => num(c[i])).join(listSeparator())})`);
const vector = (/** @type {ArrayLike<number>} */ v) => `(${Array.from(v, num).join(listSeparator())})`;

/**
 * One line: the symbol, then the substituted expression (data-term, data-light name it for tests and styles).
 * @param {string|(string|Node)[]} symbol
 * @param {string|(string|Node)[]} expression
 * @param {Record<string, string>} [data]
 */
const line = (symbol, expression, data = {}) => h('p', { class: 'pe-line', ...data },
  h('span', { class: 'pe-symbol' }, ...[symbol].flat()), ' = ', h('span', { class: 'pe-expr' }, ...[expression].flat()));

/**
 * The lines for a lit pixel.
 * @param {object} shown
 * @param {string} shown.head the pixel and its object, named (e.g. "Pixel (120, 88), sphere")
 * @param {ReturnType<typeof import('../lighting/equation.js').explainShading>} shown.explained
 * @param {import('../lighting/equation.js').LightingInputs & {shading?: string}} shown.scene
 *   the view the pixel is in (the scene, or the split view's half)
 * @param {string} shown.gpu the GPU's 8-bit colour, as text
 * @param {string} shown.reference the float64 reference's 8-bit colour, as text
 * @param {(c: ArrayLike<number>) => string} shown.to8 a colour in 8 bits, as text
 * @returns {HTMLElement[]}
 */
export function pixelEquationLines({ head, explained: e, scene, gpu, reference, to8 }) {
  const { material, lights, terms } = scene;
  const many = lights.length > 1;
  /** I with its term's letter (and the light's number) as a subscript, as the lecture writes it. */
  const I = (/** @type {string} */ term, i = -1) => ['I', h('sub', {}, i >= 0 && many ? `${term},${i + 1}` : term)];
  const off = (/** @type {Term} */ key) => (terms[key] ? '' : ` ${t('equation-term-off')}`);
  const phong = scene.specularModel === 'phong';
  const sep = listSeparator();
  const lines = [h('p', { class: 'pe-head' }, head)];
  lines.push(h('p', { class: 'pe-vectors' }, `p_eye = ${vector(e.p)}, n̂ = ${vector(e.n)}, v̂ = ${vector(e.v)}`,
    ...e.lights.map((l, i) => `, l̂${many ? `_${i + 1}` : ''} = ${vector(l.l)}`)));
  const ambientParts = [colour(scene.globalAmbient), ...lights.map((light) => `${colour(light.ambient)}·${colour(material.ambient)}`)];
  lines.push(line([...I('a'), off('ambient')], `${ambientParts.join(' + ')} = ${colour(e.terms.ambient)}`, { 'data-term': 'ambient' }));
  e.lights.forEach((l, i) => {
    lines.push(line([...I('d', i), many ? '' : off('diffuse')], `max(${num(l.ln)}${sep}0)·${colour(lights[i].diffuse)}·${colour(material.diffuse)} = ${colour(l.diffuseTerm)}`,
      { 'data-term': 'diffuse', 'data-light': String(i) }));
  });
  if (many) lines.push(line([...I('d'), off('diffuse')], `${e.lights.map((l) => colour(l.diffuseTerm)).join(' + ')} = ${colour(e.terms.diffuse)}`, { 'data-term': 'diffuse' }));
  e.lights.forEach((l, i) => {
    // The [l̂·n̂ > 0] gate: a light behind the surface adds no highlight.
    const expression = l.ln > 0
      ? [`max(${num(l.specularDot)}${sep}0)`, h('sup', {}, num(material.shininess)),
        `·${colour(lights[i].specular)}·${colour(material.specular)} = ${colour(l.specularTerm)}`]
      : t('inspector-equation-behind', { dot: num(l.ln) });
    lines.push(line([...I('s', i), many ? '' : off('specular')], expression, { 'data-term': 'specular', 'data-light': String(i), title: phong ? 'max(r̂·v̂, 0)^s' : 'max(ĥ·n̂, 0)^s' }));
  });
  if (many) lines.push(line([...I('s'), off('specular')], `${e.lights.map((l) => colour(l.specularTerm)).join(' + ')} = ${colour(e.terms.specular)}`, { 'data-term': 'specular' }));
  const on = TERMS.filter((key) => terms[key]);
  lines.push(line('I', `clamp(${on.map((key) => colour(e.terms[key])).join(' + ') || '0'}) = ${colour(e.color)} → ${to8(e.color)}`, { 'data-term': 'total' }));
  // Per vertex the GPU's colour is interpolated from the vertices', not the equation at this pixel.
  lines.push(h('p', { class: 'pe-gpu' }, t('inspector-equation-gpu', { gpu, reference, shading: scene.shading === 'vertex' ? 'vertex' : 'fragment' })));
  return lines;
}
