// The page's lighting equation (Blinn-Phong in eye coordinates, summed over the enabled lights i),
// typeset with KaTeX. Each term and each line is a separately rendered KaTeX piece inside a wrapper
// of ours, so switching a term on or off, or the specular model, only toggles classes and `hidden`:
// nothing is typeset again. KaTeX's output keeps its MathML for screen readers; a piece that KaTeX
// cannot render shows the formula as plain text instead.
import katex from 'katex';
import 'katex/dist/katex.min.css';
import './equation.css';
import { h } from './dom.js';

const TERMS = ['ambient', 'diffuse', 'specular'];
const normalize = (x) => `{\\operatorname{normalize}(${x})}`; // braces: no line break inside
const pEye = '\\mathbf{p}_{\\text{eye}}';

/**
 * One piece of the equation: a formula (KaTeX source and the plain text shown if KaTeX throws), or
 * words between formulas, which wrap like text (`*x*` is a symbol).
 * @typedef {{tex?: string, text?: string, words?: string, term?: string}} Piece
 */
/** @type {(tex: string, text: string) => Piece} */
const f = (tex, text) => ({ tex, text });
/** @type {(text: string) => Piece} */
const words = (text) => ({ words: text });

// The top line, in pieces so that each term has its own wrapper.
const TOTAL = [
  f('I = \\operatorname{clamp}(', 'I = clamp('),
  { term: 'ambient', ...f('I_a', 'I_a') },
  f('{}+{}', ' + '),
  { term: 'diffuse', ...f('I_d', 'I_d') },
  f('{}+{}', ' + '),
  { term: 'specular', ...f('I_s', 'I_s') },
  f(',\\, 0,\\, 1)', ', 0, 1)'),
];

const GATE = '{[\\hat{l}_i \\cdot \\hat{n} > 0]}\\,\\allowbreak';
const TAIL = '\\,\\allowbreak l_{s,i}\\, m_s';

// The other lines; a line wraps between its formulas on a narrow screen.
const LINES = [
  { term: 'ambient', formulas: [f('I_a = g_a + \\sum\\nolimits_i l_{a,i}\\, m_a', 'I_a = g_a + Σ_i l_{a,i} m_a')] },
  { term: 'diffuse', formulas: [f('I_d = \\sum\\nolimits_i {\\max(\\hat{l}_i \\cdot \\hat{n},\\, 0)}\\,\\allowbreak l_{d,i}\\, m_d',
    'I_d = Σ_i max(l̂_i·n̂, 0) l_{d,i} m_d')] },
  { term: 'specular', model: 'blinn', formulas: [
    f(`I_s = \\sum\\nolimits_i ${GATE} {\\max(\\hat{h}_i \\cdot \\hat{n},\\, 0)^s} ${TAIL},`,
      'I_s = Σ_i [l̂_i·n̂ > 0] max(ĥ_i·n̂, 0)^s l_{s,i} m_s,'),
    f(`\\hat{h}_i = ${normalize('\\hat{l}_i + \\hat{v}')}`, 'ĥ_i = normalize(l̂_i + v̂)'),
  ] },
  { term: 'specular', model: 'phong', formulas: [
    f(`I_s = \\sum\\nolimits_i ${GATE} {\\max(\\hat{r}_i \\cdot \\hat{v},\\, 0)^s} ${TAIL},`,
      'I_s = Σ_i [l̂_i·n̂ > 0] max(r̂_i·v̂, 0)^s l_{s,i} m_s,'),
    f('\\hat{r}_i = 2(\\hat{n} \\cdot \\hat{l}_i)\\,\\hat{n} - \\hat{l}_i', 'r̂_i = 2(n̂·l̂_i)n̂ − l̂_i'),
  ] },
  { formulas: [
    f(`\\hat{v} = ${normalize(`-${pEye}`)},`, 'v̂ = normalize(−p_eye),'),
    f(`\\hat{l}_i = ${normalize(`\\mathbf{p}_{\\text{light},i} - ${pEye}`)}`, 'l̂_i = normalize(p_{light,i} − p_eye)'),
    words('for a point light, or the unit direction toward light *i* for a directional one'),
  ] },
  { formulas: [
    f(`\\hat{n} = ${normalize('N\\, \\mathbf{n}_{\\text{object}}')},`, 'n̂ = normalize(N n_object),'),
    f('N = (M^{-1})^{\\mathsf{T}},', 'N = (M⁻¹)ᵀ,'),
    f('M = \\text{upper-left } 3 \\times 3 \\text{ of } MV', 'M = upper-left 3×3 of MV'),
  ] },
];

/**
 * A span holding one typeset formula (or its plain text if KaTeX throws), or words.
 * @param {Piece} piece
 */
function typeset({ tex, text, words }) {
  if (words) {
    const parts = words.split(/\*([^*]+)\*/); // odd indices are the *symbols*
    return h('span', { class: 'eq-words' }, ...parts.map((part, i) => (i % 2 ? h('var', {}, part) : part)));
  }
  const el = h('span', { class: 'eq-math' });
  try {
    katex.render(tex, el, { displayMode: false, throwOnError: true });
  } catch (error) {
    console.warn('equation: KaTeX could not render', tex, error);
    el.className = 'eq-math eq-fallback';
    el.textContent = text;
  }
  return el;
}

/**
 * Renders the lighting equation into `container` (emptied first).
 * @param {HTMLElement} container
 * @returns {{update: (state: {terms: {ambient: boolean, diffuse: boolean, specular: boolean},
 *   specularModel: 'blinn'|'phong'}) => void}}
 */
export function createEquation(container) {
  /** Wrappers to mark on or off, each with the "off" text it shows or hides, by term. */
  const marked = Object.fromEntries(TERMS.map((t) => [t, []]));
  /** Specular lines, by model. */
  const models = {};

  const mark = (wrapper, term, offText) => {
    const off = h('span', { class: offText === 'off' ? 'eq-badge' : 'eq-sr', hidden: true }, offText);
    wrapper.append(off);
    marked[term].push({ wrapper, off });
    return wrapper;
  };

  const total = h('div', { class: 'eq-line eq-total' }, ...TOTAL.map((piece) => (piece.term
    ? mark(h('span', { class: 'eq-term' }, typeset(piece)), piece.term, ' (off)')
    : typeset(piece))));
  const lines = LINES.map(({ term, model, formulas }) => {
    const line = h('div', { class: term ? 'eq-line eq-term' : 'eq-line' }, ...formulas.map(typeset));
    if (model) models[model] = line;
    return term ? mark(line, term, 'off') : line;
  });
  container.replaceChildren(h('div', { class: 'eq' }, total, ...lines));

  /** @type {{ambient?: boolean, diffuse?: boolean, specular?: boolean, model?: string}} */
  let shown = {};
  const equation = {
    /** Marks each term on or off and shows the chosen specular model's line; touches only what changed. */
    update({ terms, specularModel }) {
      /** @type {{ambient?: boolean, diffuse?: boolean, specular?: boolean, model?: string}} */
      const next = Object.fromEntries(TERMS.map((t) => [t, Boolean(terms?.[t])]));
      next.model = specularModel === 'phong' ? 'phong' : 'blinn';
      for (const term of TERMS) {
        if (shown[term] === next[term]) continue;
        for (const { wrapper, off } of marked[term]) {
          wrapper.classList.toggle('eq-on', next[term]);
          wrapper.classList.toggle('eq-disabled', !next[term]);
          off.hidden = next[term];
        }
      }
      if (shown.model !== next.model) {
        for (const [model, line] of Object.entries(models)) line.hidden = model !== next.model;
      }
      shown = next;
    },
  };
  equation.update({ terms: { ambient: true, diffuse: true, specular: true }, specularModel: 'blinn' });
  return equation;
}
