// The read-only panels beside the canvas: the matrices of one object (MV, M, M⁻¹, N, det M, κ and
// M = R1·S·R2 from the sliders, or the SVD, with N = R1·S⁻¹·R2 or, for a singular M, the cofactor N),
// the matrix-stack operations that drew the frame, and the legend of the normal-error view. Each is
// rebuilt from the scene the renderer drew, as text only.
import { h, matrixSections, needed, symbol } from './dom.js';
import { describeTransform } from '../math/decompose.js';
import { NORMAL_ERROR_MAX_DEGREES, NORMAL_ERROR_RAMP, normalErrorColor } from '../lighting/normal-error.js';

/** @typedef {import('../scene/scene.js').Scene} Scene */
/** @typedef {NonNullable<ReturnType<typeof describeTransform>>} Described what the matrices panel shows of an MV */

/**
 * A number for a matrix cell: 3 decimals, or scientific notation when that would hide it.
 * @param {number} x
 */
export function formatNumber(x) {
  if (!Number.isFinite(x)) return String(x);
  const a = Math.abs(x);
  if (a !== 0 && (a < 1e-3 || a >= 1e5)) return x.toExponential(2);
  return (x + 0).toFixed(3); // + 0 turns -0 into 0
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
  const picker = h('select', { id: 'matrices-object', 'aria-label': 'object whose matrices are shown' });
  picker.addEventListener('change', () => { chosen = Number(picker.value); panel.refresh(); });
  const body = h('div', { class: 'matrices-body' });
  root.replaceChildren(h('div', { class: 'row' }, h('label', { for: 'matrices-object' }, 'object '), picker), body);

  /** @param {import('../scene/scene.js').Scene} scene */
  function render(scene) {
    const { objects } = scene;
    /** @type {(o: import('../scene/scene.js').SceneObject, i: number) => boolean} */
    const listed = (o, i) => picker.options[i].value === String(i) && picker.options[i].text === o.name;
    if (picker.options.length !== objects.length || !objects.every(listed)) {
      picker.replaceChildren(...objects.map((o, i) => h('option', { value: String(i) }, o.name)));
    }
    chosen = Math.min(chosen, objects.length - 1);
    picker.value = String(chosen);
    needed(picker.parentElement, 'the object picker\'s row').hidden = objects.length < 2;
    const object = objects[chosen];
    const d = describeTransform(object.modelView, object.factors);
    if (!d) {
      body.replaceChildren(h('p', { class: 'warning' }, 'MV is not finite: there is nothing to decompose.'));
      return;
    }
    // replaceChildren() would print a null as the text "null": leave the missing parts out instead.
    body.replaceChildren(...[
      h('div', { class: 'matrix-row' },
        figure(['MV (4×4)'], matrixTable(object.modelView, 4, 'model-view matrix')),
        figure([symbol('M'), ' = upper-left 3×3'], matrixTable(d.M, 3, 'M'))),
      h('p', { class: 'figures' },
        'det M = ', h('span', { id: 'det-m' }, formatNumber(d.det)),
        ', condition number κ = σ_max/σ_min = ', h('span', { id: 'condition' }, Number.isFinite(d.condition) ? formatNumber(d.condition) : '∞')),
      d.singular ? null : h('div', { class: 'matrix-row' },
        figure(['M⁻¹'], matrixTable(needed(d.inverse, 'M⁻¹ of an invertible M'), 3, 'inverse of M')),
        figure(['N = (M⁻¹)ᵀ'], matrixTable(needed(d.normalMatrix, 'N of an invertible M'), 3, 'normal matrix'))),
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
const diagText = (/** @type {number[]} */ s) => `diag(${s.map(formatNumber).join(', ')})`;

/** M = R1·S·R2: where the factors come from, and the three tables. @param {Described} d */
function factorsPart(d) {
  const { R1, S, R2, source } = d.factors;
  const where = source === 'sliders'
    ? ['M = R1 · S · R2 as the page built it from the sliders: R1 = V·R, the camera\'s turn V times the rotate sliders R = Rx·Ry·Rz; S = ',
      diagText(S), ', the scale sliders (signs as set); R2 = R₂, the preRotate sliders (Rx·Ry·Rz). The translation T does not enter M.']
    : ['M = R1 · S · R2 by the singular value decomposition: here M is a longer product (the stack\'s own scales and turns), not one R·S·R₂ of the sliders. ',
      'Its factors are ordered and signed to follow the object\'s own axes (R2 as close to the identity as the decomposition allows): S = ', diagText(S), '.'];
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
      h('p', { class: 'figures' }, 'N from the factors, with the inverse in the right order:'),
      h('p', { class: 'figures' }, 'M = R1 · S · R2'),
      h('p', { class: 'figures' }, 'M⁻¹ = R2⁻¹ · S⁻¹ · R1⁻¹ = R2ᵀ · S⁻¹ · R1ᵀ (the inverse of a product takes the factors in reverse order; a rotation\'s inverse is its transpose)'),
      h('p', { class: 'figures' }, 'N = (M⁻¹)ᵀ = (R1ᵀ)ᵀ · (S⁻¹)ᵀ · (R2ᵀ)ᵀ = R1 · S⁻¹ · R2 (the transpose reverses the order again; S⁻¹ is diagonal, its own transpose)'),
      h('p', { class: 'hint' }, 'The lecture\'s slide writes M⁻¹ = R1⁻¹S⁻¹R2⁻¹: the order is R2⁻¹S⁻¹R1⁻¹. Its final N = R1S⁻¹R2 is right.')),
    h('p', { class: 'figures' }, `N = R1 · S⁻¹ · R2 with S⁻¹ = ${diagText(d.factors.S.map((s) => 1 / s))}: the same rotations, the scale inverted, and the same N as (M⁻¹)ᵀ above:`),
    figure(['R1 · S⁻¹ · R2'], matrixTable(needed(d.normalFromFactors, 'R1·S⁻¹·R2 of an invertible M'), 3, 'R1 times S inverse times R2')),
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
  const onto = nonzero.length === 1 ? `a multiple of R1's ${['first', 'second', 'third'][nonzero[0]]} column` : 'nearly one direction';
  const why = rankTwo
    ? `The page uses N = sign(det M)·cof(M), the cofactor matrix (columns b×c, c×a, a×b of M = [a b c]): wherever M is invertible it is (M⁻¹)ᵀ·det M, a multiple that normalize() removes. Here cof(M) = R1·cof(S)·R2 with cof(S) = diag(s_y·s_z, s_z·s_x, s_x·s_y) = ${diagText(d.cofactorS)}: it sends every normal of the surface to ${onto}, the flattened surface's one normal, which lights it.`
    : 'M squashes the object to a line or a point, which covers no pixels: cof(M) is zero as well, so the page uploads the identity as N.';
  return [
    h('p', { class: 'warning', role: 'note', id: 'singular-note' }, 'M is singular (det M = 0): M⁻¹ and S⁻¹ do not exist, so N = (M⁻¹)ᵀ cannot be formed. ', why),
    figure([rankTwo ? 'N = sign(det M)·cof(M), as uploaded (largest entry 1)' : 'N, as uploaded (the identity)'], matrixTable(uploaded, 3, 'normal matrix')),
  ];
}

/**
 * @param {Described} d
 * @param {Scene['view']['normalMatrix']} mode
 */
function notes(d, mode) {
  const out = [];
  if (d.similarity && !d.singular) out.push(h('p', { class: 'note', id: 'similarity-note' }, 'A similarity (rotation, translation, uniform scale): N equals M up to a scale factor, so after normalizing, the naive M gives the same normals. The page takes this fast path.'));
  if (d.mirrored) out.push(h('p', { class: 'warning', role: 'note' }, 'M mirrors space (det M < 0): the page keeps the sign of det M in N so normals point outward, and swaps the front-face winding.'));
  if (mode === 'naive') out.push(h('p', { class: 'warning', role: 'note' }, 'The lighting now uses M instead of N: wrong wherever the scale is not uniform.'));
  if (mode === 'object') out.push(h('p', { class: 'warning', role: 'note' }, 'The lighting now uses the object-space normals untransformed: they ignore every rotation and scale.'));
  return out;
}

/**
 * The matrix-stack operations of the frame, each with the matrix it left on top of the stack.
 * @param {HTMLElement} root
 */
export function createStackPanel(root) {
  return lazyPanel(root, (/** @type {Scene} */ scene) => JSON.stringify(scene.operations), (scene) => {
      root.replaceChildren(
        h('p', { class: 'hint' }, 'Each operation, indented by the stack depth, with the matrix it leaves on top of the stack (the MV a draw uses):'),
        h('ol', { class: 'stack' }, ...scene.operations.map((op) =>
          h('li', { style: `--depth: ${op.depth}`, class: op.text.startsWith('draw') ? 'draw' : '' },
            h('code', {}, op.text), op.depth ? h('span', { class: 'hint' }, ` depth ${op.depth}`) : null,
            matrixTable(op.matrix, 4, `matrix after ${op.text}`)))));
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
    h('p', {}, 'Each pixel shows the angle between the normal the lighting used and the correct one, N·n:'),
    h('div', { class: 'ramp', style: `background: linear-gradient(to right, ${stops.join(', ')})`, role: 'img', 'aria-label': `colour ramp from 0° to ${NORMAL_ERROR_MAX_DEGREES}°` }),
    h('div', { class: 'ramp-labels' }, ...[0, 22.5, 45, 67.5, 90].map((d) => h('span', {}, `${d}°`))),
  );
}
