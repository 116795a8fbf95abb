// The page's lighting equation (Blinn-Phong in eye coordinates, summed over the enabled lights i),
// typeset with KaTeX ahead of time: the build runs KaTeX on every piece of equation-source.js (the
// typeset-equation plugin in vite.config.js), so the page carries KaTeX's HTML and CSS but not KaTeX
// itself, and the first frame waits for no typesetting. Each term and each line is a separate piece
// inside a wrapper of ours, so switching a term on or off, or the specular model, only toggles classes
// and `hidden`. KaTeX's output keeps its MathML for screen readers; a piece that KaTeX could not render
// shows the formula as plain text instead.
import typeset from 'virtual:typeset-equation';
import 'katex/dist/katex.min.css';
import './equation.css';
import { h } from './dom.js';
import { LINES, TERMS, TOTAL } from './equation-source.js';

/**
 * A span holding one typeset formula (or its plain text where KaTeX failed), or words.
 * @param {import('./equation-source.js').Piece} piece
 */
function piece({ tex, text, words }) {
  if (words) {
    const parts = words.split(/\*([^*]+)\*/); // odd indices are the *symbols*
    return h('span', { class: 'eq-words' }, ...parts.map((part, i) => (i % 2 ? h('var', {}, part) : part)));
  }
  const el = h('span', { class: 'eq-math' });
  const html = typeset[tex];
  if (html) {
    el.innerHTML = html; // KaTeX's output for our own source, made at build time: no input reaches it
  } else {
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

  const total = h('div', { class: 'eq-line eq-total' }, ...TOTAL.map((part) => (part.term
    ? mark(h('span', { class: 'eq-term' }, piece(part)), part.term, ' (off)')
    : piece(part))));
  const lines = LINES.map(({ term, model, formulas }) => {
    const line = h('div', { class: term ? 'eq-line eq-term' : 'eq-line' }, ...formulas.map(piece));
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
