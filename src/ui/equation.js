// The page's lighting equation (Blinn-Phong in eye coordinates, summed over the enabled lights i),
// typeset with KaTeX ahead of time: the build runs KaTeX on every piece of equation-source.js (the
// typeset-equation plugin in vite.config.js), so the page carries KaTeX's HTML and CSS but not KaTeX
// itself, and the first frame waits for no typesetting. Each term and each line is a separate piece
// inside a wrapper of ours, so switching a term on or off, or the specular model, only toggles classes
// and `hidden`. KaTeX's output keeps its MathML for screen readers; a piece that KaTeX could not render
// shows the formula as plain text instead.
import TYPESET from 'virtual:typeset-equation';
import 'katex/dist/katex.min.css';
import './equation.css';
import { h } from './dom.js';
import { t, tNodes } from '../i18n/i18n.js';
import { LINES, modeOf, shows, TERMS, TOTAL } from './equation-source.js';

/** How many pieces the start typesets the formulas in, each in a frame of its own (src/app/startup.js). */
export const TYPESET_PIECES = 4;

/** @param {string} words a run of a message's text, its `*symbols*` as <var> */
const wordsSpan = (words) => {
  const parts = words.split(/\*([^*]+)\*/); // odd indices are the *symbols*
  return h('span', { class: 'eq-words' }, ...parts.map((part, i) => (i % 2 ? h('var', {}, part) : part)));
};

/**
 * A span holding one typeset formula (or its plain text where KaTeX failed), or a message: its words'
 * spans and the spans of the formulas placed in it, in the order the language puts them. A formula's
 * KaTeX is put in by `typeset` (its span waits empty in its place until then).
 * @param {import('./equation-source.js').Piece} piece
 * @param {(() => void)[]} typeset collects the formulas' fills, in source order
 * @returns {HTMLElement}
 */
function formula({ tex, text, id, slots, formula: inFormula }, typeset) {
  if (id) {
    const nodes = Object.fromEntries(Object.entries(slots ?? {}).map(([name, slot]) => [name, formula(slot, typeset)]));
    // One flex item of the line, wrapping inside like text: its words and formulas in the message's order.
    return h('span', { class: inFormula ? 'eq-prose eq-formula-words' : 'eq-prose' }, ...tNodes(id, /** @type {Record<string, Node>} */ (nodes))
      .map((part) => (typeof part === 'string' ? wordsSpan(part) : part)));
  }
  const el = h('span', { class: 'eq-math' });
  typeset.push(() => {
    const html = tex === undefined ? null : TYPESET[tex];
    if (html) {
      el.innerHTML = html; // KaTeX's output for our own source, made at build time: no input reaches it
    } else {
      el.className = 'eq-math eq-fallback';
      el.textContent = text ?? '';
    }
  });
  return el;
}

/** @typedef {import('./equation-source.js').Term} Term */
/**
 * What the equation shows of the state: the terms that are on and the mode (equation-source.js modeOf).
 * @typedef {Parameters<typeof modeOf>[0] & {terms: Record<Term, boolean>}} EquationState
 */
/** @typedef {Partial<Record<Term, boolean>> & {idle?: boolean, mode?: string}} Shown what the equation shows */

/**
 * Renders the lighting equation into `container` (emptied first): its lines at once, their formulas
 * typeset by `pieces` (TYPESET_PIECES of them, in order: KaTeX's HTML is most of the page's elements and
 * of its layout, so the start lays it out over several frames); update() typesets what is left first.
 * @param {HTMLElement} container
 * @returns {{update: (state: EquationState) => void, pieces: (() => void)[]}}
 */
export function createEquation(container) {
  /** @type {(() => void)[]} */
  const fills = [];
  const piece = (/** @type {import('./equation-source.js').Piece} */ part) => formula(part, fills);
  const pieces = (/** @type {import('./equation-source.js').Piece[]} */ parts) => parts.map(piece);
  /** @type {Record<Term, {wrapper: HTMLElement, off: HTMLElement}[]>} wrappers to mark, with the "off" text each shows or hides */
  const marked = { ambient: [], diffuse: [], specular: [] };
  /** @type {{line: import('./equation-source.js').Line, el: HTMLElement}[]} the lines shown only in some modes */
  const conditional = [];

  /** @type {(wrapper: HTMLElement, term: Term, badge: boolean) => HTMLElement} a badge "off", or hidden words " (off)" */
  const mark = (wrapper, term, badge) => {
    const off = h('span', { class: badge ? 'eq-badge' : 'sr-only', hidden: true }, badge ? t('equation-badge-off') : t('equation-term-off'));
    wrapper.append(off);
    marked[term].push({ wrapper, off });
    return wrapper;
  };

  const total = h('div', { class: 'eq-line eq-total' }, ...TOTAL.map((part) => (part.term
    ? mark(h('span', { class: 'eq-term' }, piece(part)), part.term, false)
    : piece(part))));
  const lines = LINES.map((line) => {
    const { term, when, badge, warn, formulas } = line;
    const el = h('div', { class: `eq-line${term ? ' eq-term' : ''}${warn ? ' eq-wrong' : ''}` },
      ...pieces(formulas), badge ? h('span', { class: 'eq-badge' }, t(badge)) : null);
    if (when) conditional.push({ line, el });
    return term ? mark(el, term, true) : el;
  });
  // The error view evaluates none of the lighting equation: it is dimmed, and says so.
  const idleNote = h('p', { class: 'eq-idle-note', hidden: true }, t('equation-idle-note'));
  // In source order, with the lighting lines (and the top line) in one block where the first of them stands.
  const first = LINES.findIndex((line) => line.lighting);
  const lighting = h('div', { class: 'eq-lighting' }, idleNote, total, ...lines.filter((_, i) => LINES[i].lighting));
  container.replaceChildren(h('div', { class: 'eq' }, ...lines.slice(0, first), lighting,
    ...lines.filter((_, i) => i > first && !LINES[i].lighting)));

  const size = Math.ceil(fills.length / TYPESET_PIECES);
  let filled = 0;
  /** Typesets the formulas up to `end` that are not yet. @param {number} end */
  const fillTo = (end) => {
    for (; filled < Math.min(end, fills.length); filled++) fills[filled]();
  };

  /** @type {Shown} */
  let shown = {};
  /**
   * Marks each term on or off (and none highlighted in the error view) and shows the lines of the
   * page's mode: the specular model, the normal used, per fragment or per vertex, the error view.
   * Touches only what changed.
   * @param {EquationState} state
   */
  const show = (state) => {
    const mode = modeOf(state);
    /** @type {Required<Shown>} */
    const next = {
      ...(/** @type {Record<Term, boolean>} */ (Object.fromEntries(TERMS.map((t) => [t, Boolean(state.terms?.[t])])))),
      idle: mode.output === 'normal-error',
      mode: JSON.stringify(mode),
    };
    for (const term of TERMS) {
      if (shown[term] === next[term] && shown.idle === next.idle) continue;
      for (const { wrapper, off } of marked[term]) {
        wrapper.classList.toggle('eq-on', next[term] && !next.idle);
        wrapper.classList.toggle('eq-disabled', !next[term]);
        off.hidden = next[term];
      }
    }
    if (shown.idle !== next.idle) {
      lighting.classList.toggle('eq-idle', next.idle);
      idleNote.hidden = !next.idle;
    }
    if (shown.mode !== next.mode) {
      for (const { line, el } of conditional) el.hidden = !shows(line, mode);
    }
    shown = next;
  };
  show({ terms: { ambient: true, diffuse: true, specular: true }, specularModel: 'blinn', shading: 'fragment',
    view: { normalMatrix: 'correct', output: 'shaded' } });
  const equation = {
    pieces: Array.from({ length: TYPESET_PIECES }, (_, i) => () => fillTo((i + 1) * size)),
    /** What show() does, with every formula typeset first. @param {EquationState} state */
    update(state) {
      fillTo(fills.length);
      show(state);
    },
  };
  return equation;
}
