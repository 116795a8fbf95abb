// The read-only panels beside the canvas: the matrices of one object (MV, M, M⁻¹, N, det M, κ and
// M = R1·S·R2 from the sliders, or the SVD, with N = R1·S⁻¹·R2 or, for a singular M, the cofactor N),
// the matrix-stack operations that drew the frame, and the legend of the normal-error view. Each is
// rebuilt from the scene the renderer drew, as text only.
import { h, matrixSections, needed, symbol } from './dom.js';
import { decimalSeparator, t, tAttr, tNodes } from '../i18n/i18n.js';
import { describeTransform } from '../math/decompose.js';
import { NORMAL_ERROR_MAX_DEGREES, NORMAL_ERROR_RAMP, normalErrorColor } from '../lighting/normal-error.js';

/** @typedef {import('../scene/scene.js').Scene} Scene */
/** @typedef {NonNullable<ReturnType<typeof describeTransform>>} Described what the matrices panel shows of an MV */

/**
 * An object of the scene by its name ('object', or 'base' and 'arm' in the arm scene), in the reader's words.
 * @param {string} name
 */
export const objectName = (name) => t('panels-object-name', { name });

/**
 * A number for a matrix cell: 3 decimals, or scientific notation when that would hide it, with the
 * locale's decimal separator ('0,250' in German). The minus stays the hyphen-minus, as it was.
 * @param {number} x
 */
export function formatNumber(x) {
  if (!Number.isFinite(x)) return String(x);
  const a = Math.abs(x);
  const text = a !== 0 && (a < 1e-3 || a >= 1e5) ? x.toExponential(2) : (x + 0).toFixed(3); // + 0 turns -0 into 0
  return text.replace('.', decimalSeparator());
}

/**
 * A column-major matrix as a table, row by row.
 * @param {ArrayLike<number>} m n×n numbers
 * @param {number} n 3 or 4
 * @param {string} label for screen readers
 */
export function matrixTable(m, n, label) {
  // float32 rounding leaves entries like 2e-8 where the exact matrix has 0: show those as 0.
  const largest = Math.max(...Array.from(m, Math.abs));
  const cell = (/** @type {number} */ x) => formatNumber(Math.abs(x) <= 1e-6 * largest ? 0 : x);
  return h('table', { class: 'matrix', 'aria-label': label },
    ...matrixSections(Array.from({ length: n }, (_, r) => Array.from({ length: n }, (_, c) => cell(m[c * n + r])))));
}

/**
 * A panel that renders only while the <details> around its root is open, and only when key(scene)
 * changed since it last rendered; opening it renders what it missed. A closed panel does no DOM work.
 * @template T
 * @param {HTMLElement} root
 * @param {(value: T) => string} key what the rendering depends on
 * @param {(value: T) => void} render
 * @returns {{update(value: T): void, refresh(): void}} refresh renders again whatever the key
 */
export function lazyPanel(root, key, render) {
  const details = root.closest('details');
  /** @type {T|null} */
  let latest = null;
  /** @type {string|null} */
  let shownKey = null;
  const run = () => {
    if (latest === null || (details && !details.open)) return;
    const next = key(latest);
    if (next === shownKey) return;
    shownKey = next;
    render(latest);
  };
  details?.addEventListener('toggle', run);
  return {
    update(value) { latest = value; run(); },
    refresh() { shownKey = null; run(); },
  };
}

/** @type {(title: (Node|string)[], content: Node) => HTMLElement} */
const figure = (title, content) => h('figure', { class: 'matrix-figure' }, h('figcaption', {}, ...title), content);

/** @param {HTMLElement} root */
export function createMatrixPanel(root) {
  let chosen = 0;
  const picker = h('select', { id: 'matrices-object', 'aria-label': tAttr('panels-object', 'aria-label') });
  picker.addEventListener('change', () => { chosen = Number(picker.value); panel.refresh(); });
  const body = h('div', { class: 'matrices-body' });
  root.replaceChildren(h('div', { class: 'row' }, h('label', { for: 'matrices-object' }, t('panels-object'), ' '), picker), body);

  /** @param {import('../scene/scene.js').Scene} scene */
  function render(scene) {
    const { objects } = scene;
    /** @type {(o: import('../scene/scene.js').SceneObject, i: number) => boolean} */
    const listed = (o, i) => picker.options[i].value === String(i) && picker.options[i].text === objectName(o.name);
    if (picker.options.length !== objects.length || !objects.every(listed)) {
      picker.replaceChildren(...objects.map((o, i) => h('option', { value: String(i) }, objectName(o.name))));
    }
    chosen = Math.min(chosen, objects.length - 1);
    picker.value = String(chosen);
    needed(picker.parentElement, 'the object picker\'s row').hidden = objects.length < 2;
    const object = objects[chosen];
    const d = describeTransform(object.modelView, object.factors);
    if (!d) {
      body.replaceChildren(h('p', { class: 'warning' }, t('panels-not-finite')));
      return;
    }
    // replaceChildren() would print a null as the text "null": leave the missing parts out instead.
    body.replaceChildren(...[
      h('div', { class: 'matrix-row' },
        figure(['MV (4×4)'], matrixTable(object.modelView, 4, t('panels-label-model-view'))),
        figure(tNodes('panels-upper-left', { M: symbol('M') }), matrixTable(d.M, 3, 'M'))),
      h('p', { class: 'figures' }, ...tNodes('panels-det-condition', {
        det: h('span', { id: 'det-m' }, formatNumber(d.det)),
        condition: h('span', { id: 'condition' }, Number.isFinite(d.condition) ? formatNumber(d.condition) : '∞'),
      })),
      d.singular ? null : h('div', { class: 'matrix-row' },
        figure(['M⁻¹'], matrixTable(needed(d.inverse, 'M⁻¹ of an invertible M'), 3, t('panels-label-inverse'))),
        figure(['N = (M⁻¹)ᵀ'], matrixTable(needed(d.normalMatrix, 'N of an invertible M'), 3, t('panels-label-normal-matrix')))),
      ...factorsPart(d),
      ...(d.singular ? singularPart(d, object.correctNormalMatrix) : derivationPart(d)),
      ...notes(d, scene.view.normalMatrix),
    ].filter((node) => node !== null));
  }
  // What the panel shows depends on the objects' names, MVs and factors and on the normal-matrix mode only.
  const panel = lazyPanel(root, (/** @type {Scene} */ scene) => JSON.stringify([chosen, scene.view.normalMatrix,
    scene.objects.map((o) => [o.name, o.modelView, o.factors])]), render);
  return { update: panel.update };
}

const diagonal = (/** @type {number[]} */ s) => [s[0], 0, 0, 0, s[1], 0, 0, 0, s[2]];
/** Between a list's numbers: '; ' where the decimal separator is a comma, so (1,000; 0,500) stays readable. */
export const listSeparator = () => (decimalSeparator() === ',' ? '; ' : ', ');
const diagText = (/** @type {number[]} */ s) => `diag(${s.map((x) => formatNumber(x)).join(listSeparator())})`;

/** M = R1·S·R2: where the factors come from, and the three tables. @param {Described} d */
function factorsPart(d) {
  const { R1, S, R2, source } = d.factors;
  const where = source === 'sliders'
    ? [t('panels-factors-sliders', { S: diagText(S) })]
    : [t('panels-factors-svd'), ' ', t('panels-factors-svd-order', { S: diagText(S) })];
  return [
    h('p', { class: 'figures', id: 'factors-source' }, ...where),
    h('div', { class: 'matrix-row' },
      figure(['R1'], matrixTable(R1, 3, 'R1')),
      figure(['S'], matrixTable(diagonal(S), 3, 'S')),
      figure(['R2'], matrixTable(R2, 3, 'R2'))),
  ];
}

/** The lecture's derivation of N from the factors, with the inverse's order right. @param {Described} d */
function derivationPart(d) {
  return [
    h('div', { class: 'derivation', id: 'derivation' },
      h('p', { class: 'figures' }, t('panels-derivation-head')),
      h('p', { class: 'figures' }, 'M = R1 · S · R2'),
      h('p', { class: 'figures' }, t('panels-derivation-inverse')),
      h('p', { class: 'figures' }, t('panels-derivation-transpose')),
      h('p', { class: 'hint' }, t('panels-derivation-slide'))),
    h('p', { class: 'figures' }, t('panels-derivation-factors', { inverse: diagText(d.factors.S.map((s) => 1 / s)) })),
    figure(['R1 · S⁻¹ · R2'], matrixTable(needed(d.normalFromFactors, 'R1·S⁻¹·R2 of an invertible M'), 3, t('panels-label-factors'))),
  ];
}

/**
 * A singular M: no M⁻¹, but the cofactor N the renderer uses, and why it still works.
 * @param {Described} d
 * @param {ArrayLike<number>} uploaded the normal matrix the renderer uses
 */
function singularPart(d, uploaded) {
  const nonzero = [0, 1, 2].filter((i) => d.cofactorS[i] !== 0);
  const rankTwo = nonzero.length > 0;
  // onto: 1, 2 or 3, R1's column every normal is sent to; 0: nearly one direction
  const onto = nonzero.length === 1 ? nonzero[0] + 1 : 0;
  const why = rankTwo ? t('panels-singular-cofactor', { cofactor: diagText(d.cofactorS), column: onto }) : t('panels-singular-degenerate');
  return [
    h('p', { class: 'warning', role: 'note', id: 'singular-note' }, t('panels-singular'), ' ', why),
    figure([rankTwo ? t('panels-singular-uploaded') : t('panels-singular-identity')], matrixTable(uploaded, 3, t('panels-label-normal-matrix'))),
  ];
}

/**
 * @param {Described} d
 * @param {Scene['view']['normalMatrix']} mode
 */
function notes(d, mode) {
  const out = [];
  if (d.similarity && !d.singular) out.push(h('p', { class: 'note', id: 'similarity-note' }, t('panels-note-similarity')));
  if (d.mirrored) out.push(h('p', { class: 'warning', role: 'note' }, t('panels-note-mirrored')));
  if (mode === 'naive') out.push(h('p', { class: 'warning', role: 'note' }, t('panels-note-naive')));
  if (mode === 'object') out.push(h('p', { class: 'warning', role: 'note' }, t('panels-note-object')));
  return out;
}

/**
 * The matrix-stack operations of the frame, each with the matrix it left on top of the stack.
 * @param {HTMLElement} root
 */
export function createStackPanel(root) {
  return lazyPanel(root, (/** @type {Scene} */ scene) => JSON.stringify(scene.operations), (scene) => {
      root.replaceChildren(
        h('p', { class: 'hint' }, t('panels-stack-hint')),
        h('ol', { class: 'stack' }, ...scene.operations.map((op) =>
          h('li', { style: `--depth: ${op.depth}`, class: op.text.startsWith('draw') ? 'draw' : '' },
            h('code', {}, op.text), op.depth ? h('span', { class: 'hint' }, ' ', t('panels-stack-depth', { depth: op.depth })) : null,
            matrixTable(op.matrix, 4, t('panels-stack-matrix', { operation: op.text }))))));
  });
}

/**
 * The colour ramp of the normal-error view, 0° to 90°.
 * @param {HTMLElement} root
 */
export function createLegend(root) {
  const stops = NORMAL_ERROR_RAMP.map((_, i) => {
    const degrees = (i / (NORMAL_ERROR_RAMP.length - 1)) * NORMAL_ERROR_MAX_DEGREES;
    const [r, g, b] = normalErrorColor([0, 0, 0], degrees).map((c) => Math.round(c * 255));
    return `rgb(${r} ${g} ${b}) ${(100 * i) / (NORMAL_ERROR_RAMP.length - 1)}%`;
  });
  root.replaceChildren(
    h('p', {}, t('panels-legend')),
    h('div', { class: 'ramp', style: `background: linear-gradient(to right, ${stops.join(', ')})`, role: 'img', 'aria-label': t('panels-legend-ramp', { max: NORMAL_ERROR_MAX_DEGREES }) }),
    h('div', { class: 'ramp-labels' }, ...[0, 22.5, 45, 67.5, 90].map((d) => h('span', {}, t('panels-degrees', { degrees: d })))),
  );
}
