// The pixel inspector's panel: click (or move with the arrow keys) to a pixel of the canvas and see what
// the lecture's equation computes there, in float64, next to the colour the GPU wrote. The numbers come
// from src/reference/inspection.js, looked up by the frame that draws the pixel's arrows (the renderer's
// engine, in a worker or on the page): this module keeps which pixel is selected, asks each frame for
// it, and shows what that frame found, so the numbers follow the picture. Beside the table, a plot of
// the specular factor against the angle (src/ui/specular-plot.js).
import { h, patchChildren } from './dom.js';
import { specularPlot } from './specular-plot.js';
import { TANGENT_COLORS, TANGENT_COLORS_ON_LIGHT, isLight } from '../core/colors.js';
import { to8bit } from '../reference/rasterizer.js';
import { arrowColors, clampPixel, lightArrowColors, viewAt, worstPixel } from '../reference/inspection.js';
import { angleDegrees } from '../lighting/normal-error.js';
import { pixelEquationLines } from './pixel-equation.js';
import { listSeparator, objectName } from './panels.js';
import { decimalSeparator, formatNumber, t, tAttr, tNodes } from '../i18n/i18n.js';

/** @typedef {import('../scene/scene.js').Scene} Scene */
/** @typedef {import('../reference/locator.js').PixelInspection} PixelInspection */
/** @typedef {import('../reference/inspection.js').Explained} Explained */
/** @typedef {import('../reference/inspection.js').Lookup} Lookup */
/** @typedef {import('../reference/inspection.js').Half} Half */
/** @typedef {import('../reference/inspection.js').TangentInspection} TangentInspection */

/** How long the same pixel's numbers must hold still before its summary says them (ms). */
const SUMMARY_SETTLE_MS = 600;
/** A number's text with the locale's decimal separator (the minus stays the hyphen-minus). */
const local = (/** @type {string} */ text) => text.replace('.', decimalSeparator());
const fmt = (/** @type {number} */ x) => local((Math.abs(x) < 5e-5 ? 0 : x).toFixed(4));
const vec = (/** @type {ArrayLike<number>} */ v) => `(${Array.from(v, fmt).join(listSeparator())})`;
const rgb8 = (/** @type {number[]|Float64Array} */ c) => `(${c.slice(0, 3).join(', ')})`;

/**
 * What the inspector shows about the selected pixel (window.demo.inspected()).
 * @typedef {object} Inspection
 * @property {number[]} pixel [x, y], y from the top
 * @property {number[]} gpu RGBA the GPU wrote
 * @property {number[]} reference RGBA of the float64 reference
 * @property {PixelInspection|null} hit null on the background
 * @property {Explained} [explained] the equation's numbers (lit views)
 * @property {number} [angle] degrees between the used and the correct normal (the error view)
 * @property {Half|null} half the split view's half the pixel is in, its label and the pixel within it;
 *   null when the view is not split
 * @property {TangentInspection} [tangent] the tangent argument at the point (view.tangents)
 */

/**
 * @param {HTMLElement} root the panel
 * @param {object} page
 * @param {HTMLElement} page.marker an element placed over the inspected pixel
 * @param {() => void} page.redraw asks for a frame: the new pixel's numbers and arrows come with it
 * @param {HTMLElement} [page.equation] where the pixel's equation with its numbers put in goes
 *   (presentation mode's view of a click, src/ui/pixel-equation.js)
 * @returns {{select(x: number, y: number): void, clear(): void, move(dx: number, dy: number): void,
 *   update(scene: Scene): void, result: () => Inspection|null,
 *   probe(scene: Scene): [number, number]|null, drawn(scene: Scene, lookup: Lookup|null): void}}
 *   probe: the pixel a frame of the scene looks up (and draws the arrows of), or null; drawn: what that
 *   frame found there, once it is on the canvas
 */
export function createInspector(root, { marker, redraw, equation }) {
  /** @type {[number, number]|null} */
  let pixel = null;
  /** @type {[number, number]|null} the viewport of the frame that last looked the pixel up; null: a click's, the next frame's */
  let pixelIn = null;
  /** @type {Scene|null} */
  let scene = null;
  /** @type {Inspection|null} */
  let result = null;
  /** @type {{scene: Scene, lookup: Lookup}|null} the latest frame's lookup, which the panel after it shows */
  let looked = null;
  const hint = h('p', { class: 'hint' }, t('inspector-hint'));
  // The result in sentences, for a screen reader: announced (politely, whole) when another pixel is
  // inspected, and when the same pixel's numbers change only once they have settled (a slider's drag
  // says its last numbers, not each frame's); the tables beside it are read on request, not cell by
  // cell as they change.
  const summary = h('p', { class: 'sr-only inspector-summary', role: 'status', 'aria-atomic': 'true' });
  const body = h('div', { class: 'inspector-body' });
  root.replaceChildren(hint, summary, body);
  let saidAt = '';
  /** @type {ReturnType<typeof setTimeout>|undefined} */
  let saying;
  /**
   * @param {string} text the summary ('' when no pixel is inspected)
   * @param {string} [at] the inspected pixel, as a key
   */
  const say = (text, at = '') => {
    clearTimeout(saying);
    const put = () => { if (summary.textContent !== text) summary.textContent = text; };
    if (at !== saidAt || !text) put();
    else saying = setTimeout(put, SUMMARY_SETTLE_MS);
    saidAt = at;
  };
  const equationHint = () => [h('p', { class: 'hint' }, t('inspector-equation-hint'))];
  /** Presentation mode's lines: the hint, a sentence (the background, the error view) or the equation. */
  const present = (/** @type {Node[]} */ nodes) => {
    // The hint has done its work once a pixel is chosen: its line goes to the readout.
    if (hint.hidden !== Boolean(pixel)) hint.hidden = Boolean(pixel);
    details?.classList.toggle('has-pixel', Boolean(pixel));
    if (!equation) return;
    equation.classList.toggle('has-pixel', Boolean(pixel));
    patchChildren(equation, nodes);
  };
  // A collapsed inspector does nothing: it catches up when it is opened.
  const details = root.closest('details');
  let stale = false;
  const refresh = () => {
    // (Presentation mode shows the equation's lines instead of the box, whether the box is open or not.)
    if (details && !details.open && !equation?.checkVisibility()) { stale = true; return; }
    stale = false;
    show();
  };
  details?.addEventListener('toggle', () => { if (stale) refresh(); });
  present(equationHint());
  // A new pixel: its numbers and arrows come with the next frame, after which update() shows them.
  const moved = () => { looked = null; redraw(); };
  /** In the one-column layout the readout sits under the sticky picture: a click brings it into sight. */
  const revealReadout = () => {
    const box = marker.parentElement;
    if (!details || !box || getComputedStyle(box).position !== 'sticky') return;
    const top = details.getBoundingClientRect().top;
    const under = box.getBoundingClientRect().bottom;
    if (top < under || top > window.innerHeight - 48) window.scrollBy(0, top - under - 8);
  };

  function show() {
    if (!pixel || !scene) { body.replaceChildren(); say(''); marker.hidden = true; result = null; present(equationHint()); return; }
    // Until the frame of this scene and pixel is drawn, the panel keeps showing the picture on screen.
    if (!looked || looked.scene !== scene || looked.lookup.x !== pixel[0] || looked.lookup.y !== pixel[1]) return;
    const { x, y, hit, explained: e, half, tangent } = looked.lookup;
    const gpu = /** @type {number[]} */ (looked.lookup.gpu);
    const { view } = viewAt(scene, x, y);
    const head = pixelHead(x, y, half);
    const at = `${x},${y}`;
    const [width, height] = scene.viewport;
    marker.hidden = false;
    marker.style.left = `${((x + 0.5) / width) * 100}%`;
    marker.style.top = `${((y + 0.5) / height) * 100}%`;
    if (!hit) {
      result = { pixel: [x, y], gpu, reference: scene.background.map(to8bit), hit: null, half };
      const text = t('inspector-background', { pixel: head, gpu: rgb8(gpu) });
      patchChildren(body, [h('p', {}, text)]);
      say(text, at);
      present([h('p', { class: 'pe-head' }, text)]);
      return;
    }
    const lines = [];
    const difference = Math.max(...[0, 1, 2].map((c) => Math.abs(gpu[c] - hit.rgba8[c])));
    const named = t('inspector-pixel-object', { pixel: head, name: objectName(hit.name) });
    lines.push(h('p', { class: 'inspector-colour' }, ...tNodes('inspector-colour', { pixel: named, gpu: rgb8(gpu), reference: rgb8(hit.rgba8),
      agreement: h('span', { class: difference <= 1 ? 'ok' : 'warning' }, t('inspector-agreement', { within: difference <= 1 ? 'yes' : 'no' })) })));
    /** @type {Inspection} */
    const shown = { pixel: [x, y], gpu, reference: hit.rgba8, hit, half };
    result = shown;
    if (tangent) {
      shown.tangent = tangent;
      lines.push(...tangentSection(tangent, view));
    }
    explainHit(view, hit, e, lines, shown);
    if (tangent) {
      const presented = tangentLines(tangent, named);
      say(presented[0].textContent ?? '', at);
      present(presented);
    } else if (e) {
      say(litSummary(named, e, view), at);
      present(pixelEquationLines({ head: named, explained: e, scene: view,
        gpu: rgb8(gpu), reference: rgb8(hit.rgba8), to8: (c) => rgb8(Array.from(c, to8bit)) }));
    } else {
      const text = t('inspector-error-angle', { pixel: named, angle: local((shown.angle ?? 0).toFixed(1)) });
      say(text, at);
      present([h('p', { class: 'pe-head' }, text)]);
    }
  }

  /**
   * The equation's numbers at the hit, from the view (the scene, or the half) the pixel is in.
   * @param {Scene} scene
   * @param {PixelInspection} hit
   * @param {Explained|null} e the equation there (null in the error view)
   * @param {Node[]} lines the panel's lines so far
   * @param {Inspection} shown the inspection, which takes the angle or the equation's numbers
   */
  function explainHit(scene, hit, e, lines, shown) {
    if (scene.view.output === 'normal-error' || !e) {
      const angle = angleDegrees(hit.normalEye, hit.correctNormalEye);
      shown.angle = angle;
      lines.push(table([
        [t('inspector-normal-used'), vec(hit.normalEye)],
        [t('inspector-normal-correct'), vec(hit.correctNormalEye)],
        [t('inspector-angle-between'), `${local(angle.toFixed(2))}°`],
      ]));
      patchChildren(body, lines);
      return;
    }
    shown.explained = e;
    const blinn = scene.specularModel !== 'phong';
    const [a, b] = blinn ? ['ĥ', 'n̂'] : ['r̂', 'v̂'];
    const on = (/** @type {keyof Scene['terms']} */ key) => (scene.terms[key] ? '' : ` ${t('equation-term-off')}`);
    // The ambient term's formula keeps its spaces unbroken (U+00A0); the total's label is words and wraps in
    // a narrow window rather than push the numbers out of it.
    lines.push(table([
      [`I_a\u00a0=\u00a0g_a\u00a0+\u00a0Σ\u00a0l_a·m_a${on('ambient')}`, vec(e.terms.ambient)],
      [`I_d${on('diffuse')}`, vec(e.terms.diffuse)],
      [`I_s${on('specular')}`, vec(e.terms.specular)],
      [t('inspector-total'), `${vec(e.color)} → ${rgb8(e.color.map(to8bit))}`],
    ], 'values inspector-result'));
    lines.push(table([
      ['p_eye', vec(e.p)],
      ['n̂', `${vec(e.n)} ${t('inspector-normals-by', { matrix: scene.view.normalMatrix })}`],
      ['v̂ = normalize(−p_eye)', vec(e.v)],
    ]));
    // Each light's numbers in two tables (its vectors and factors, then its terms), so that they fit the
    // box instead of scrolling out of it; focusable, so the keyboard can scroll one that still does not.
    /** @typedef {(light: Explained['lights'][number]) => [string, string?][]} Cells a light's cells: text and class */
    const lightRows = (/** @type {Cells} */ cells) => e.lights.map((l, i) => h('tr', {}, h('td', {}, String(i + 1)), ...cells(l).map(([value, cls]) => h('td', cls ? { class: cls } : {}, value))));
    /** @type {(label: string, heads: string[], cells: Cells) => HTMLTableElement} */
    const lightsTable = (label, heads, cells) => h('table', { class: 'lights-table', tabIndex: 0, 'aria-label': label },
      h('thead', {}, h('tr', {}, ...[t('inspector-light'), ...heads].map((head) => h('th', {}, head)))), h('tbody', {}, ...lightRows(cells)));
    lines.push(lightsTable(tAttr('inspector-lights-vectors', 'aria-label'), ['l̂_i', 'l̂·n̂', `${a}_i`, `${a}·${b}`, `(${a}·${b})^s`],
      (l) => [[vec(l.l)], [fmt(l.ln)], [vec(l.specularVector)], [fmt(l.specularDot), 'specular-dot'], [fmt(l.specular)]]));
    lines.push(lightsTable(tAttr('inspector-lights-terms', 'aria-label'), ['l_a·m_a', t('inspector-diffuse'), t('inspector-specular')],
      (l) => [[vec(l.ambient)], [vec(l.diffuseTerm)], [vec(l.specularTerm)]]));
    // With the tangent argument on, its lines replace the arrows, and its table says their colours.
    lines.push(...(scene.view.tangents ? [] : [arrowKey(a, scene)]), specularPlot(scene.material.shininess, e.lights.map((l) => l.specularDot), scene.specularModel ?? 'blinn'));
    if (scene.shading === 'vertex') {
      lines.push(h('p', { class: 'note' }, t('inspector-per-vertex', { reference: rgb8(hit.rgba8), equation: rgb8(e.color.map(to8bit)) })));
    }
    patchChildren(body, lines);
  }

  /** Whether the pixel is the tangent argument's own choice (worstPixel), not the student's. */
  let auto = false;
  /** Whether the student let go of the point (Escape) while the argument is on: no new one until it is off. */
  let dismissed = false;
  /** view.tangents in the last scene seen, and whether pick() has just dropped its own point. */
  let wasOn = false;
  /** The viewport the argument's own point was picked in: scaling a point picked in the first, small
   * frames of a loading page would lose it, so it is picked again at each new size. */
  let pickedIn = '';
  let dropped = false;
  /**
   * The tangent argument, turned on, starts at the point where M·n is most wrong (and again whenever no
   * point is chosen), so the step shows its argument without a click, whatever pixel an earlier step
   * left; turned off, its own point goes with it. A click or an arrow key makes the point the student's.
   * @param {Scene} at
   */
  const pick = (at) => {
    const on = at.view.tangents;
    if (on && !wasOn) dismissed = false;
    const size = at.viewport.join('×');
    if (on && (!wasOn || (!pixel && !dismissed) || (auto && size !== pickedIn))) {
      const worst = worstPixel(at);
      if (worst) { pixel = worst; auto = true; looked = null; pickedIn = size; }
    } else if (!on && auto) {
      pixel = null; looked = null; auto = false; dropped = true;
    }
    wasOn = on;
  };

  return {
    select(x, y) { pixel = [x, y]; pixelIn = null; auto = false; moved(); revealReadout(); },
    /** No pixel selected: the panel shows its hint only, and the next frame draws no arrows. */
    clear() {
      if (!pixel) return;
      pixel = null;
      auto = false;
      dismissed = true;
      dropped = true; // the panel empties with the frame that takes the arrows away
      moved();
    },
    move(dx, dy) {
      if (!scene) return;
      pixel = pixel ? [pixel[0] + dx, pixel[1] + dy] : [scene.viewport[0] >> 1, scene.viewport[1] >> 1];
      auto = false;
      moved();
    },
    update(next) {
      scene = next;
      pick(next);
      // A point the frame's pick() dropped still has its marker and numbers up: they go now.
      if (pixel || dropped) refresh();
      dropped = false;
    },
    result: () => structuredClone(result),
    /** The pixel a frame of `at` looks up (kept inside its viewport), or null: no pixel is selected. */
    probe(at) {
      // A resized canvas keeps the inspected spot: the pixel scales with the drawing buffer, from the
      // frame it was last drawn in (the argument's own point is picked anew at the new size, by pick()).
      // A click's pixel is the canvas' now, which is the next frame's.
      if (pixel && !auto && pixelIn && (at.viewport[0] !== pixelIn[0] || at.viewport[1] !== pixelIn[1])) {
        const [from, to] = [pixelIn, at.viewport];
        const scaled = (/** @type {number} */ p, /** @type {0|1} */ i) => Math.floor(((p + 0.5) / from[i]) * to[i]);
        pixel = [scaled(pixel[0], 0), scaled(pixel[1], 1)];
      }
      pick(at);
      pixelIn = [at.viewport[0], at.viewport[1]];
      if (!pixel) return null;
      pixel = clampPixel(at, pixel);
      return pixel;
    },
    /** What the frame of `at` found at the pixel, now on the canvas: the panel after the frame shows it. */
    drawn(at, lookup) {
      looked = lookup ? { scene: at, lookup } : null;
    },
  };
}

const fmtAngle = (/** @type {number|null} */ a) => (a === null ? t('inspector-angle-undefined') : `${local(a.toFixed(2))}°`);
/** A number for the proof: small ones in scientific notation, so rounding reads as rounding. */
const num = (/** @type {number} */ x) => local(x === 0 ? '0' : Math.abs(x) < 1e-4 ? x.toExponential(1) : x.toFixed(4));

/**
 * The pixel, named in a sentence: "Pixel (120, 88)", with the split view's half when there is one.
 * @param {number} x
 * @param {number} y
 * @param {Half|null} half
 */
const pixelHead = (x, y, half) => t('inspector-pixel', { x: String(x), y: String(y), side: half?.side ?? 'none', half: half?.label ?? '' });

/**
 * A lit pixel's result in one sentence for a screen reader: I, its terms and each light's l̂·n̂.
 * @param {string} named the pixel and its object
 * @param {Explained} e
 * @param {Scene} scene
 */
function litSummary(named, e, scene) {
  const two = (/** @type {number} */ x) => formatNumber(x, 2);
  const colour = (/** @type {ArrayLike<number>} */ c) => Array.from({ length: 3 }, (_, i) => two(c[i])).join(' · ');
  const term = (/** @type {ArrayLike<number>} */ c) => (c[0] === c[1] && c[1] === c[2] ? two(c[0]) : `(${colour(c)})`);
  const many = e.lights.length > 1;
  const dots = e.lights.map((l, i) => (many ? t('inspector-summary-dot-light', { light: i + 1, dot: two(l.ln) }) : t('inspector-summary-dot', { dot: two(l.ln) })))
    .join(listSeparator());
  const on = (/** @type {keyof Scene['terms']} */ key) => (scene.terms[key] ? 'on' : 'off');
  return t('inspector-summary', { pixel: named, color: colour(e.color), ambient: term(e.terms.ambient), diffuse: term(e.terms.diffuse),
    specular: term(e.terms.specular), dots, ambientOn: on('ambient'), diffuseOn: on('diffuse'), specularOn: on('specular') });
}
/** A factor of a product: a negative one in brackets, so k·(−2.8e-17) does not read as a subtraction. */
const factor = (/** @type {number} */ x) => (x < 0 ? `(${num(x)})` : num(x));

/**
 * Whether M·n leans off the perpendicular here by more than rounding.
 * @param {TangentInspection} tangent
 */
const leans = ({ angleToPerpendicular }) => angleToPerpendicular !== null && angleToPerpendicular > 1e-6;

/**
 * What the matrix kind means for the argument, in words.
 * @param {TangentInspection} tangent
 */
function kindNote({ kind, det }) {
  switch (kind) {
    case 'mirrored':
      return t('inspector-kind-mirrored', { det: num(det) });
    case 'singular':
      return t('inspector-kind-singular', { det: num(det) });
    case 'degenerate':
      return t('inspector-kind-degenerate');
    default:
      return t('inspector-kind-orientation', { det: num(det) });
  }
}

/**
 * The inspector's section on the tangent argument: the vectors, the dot products, the angles and the
 * proof with the numbers, as a table a screen reader reads row by row.
 * @param {TangentInspection} tangent
 * @param {Scene} scene
 * @returns {Node[]}
 */
function tangentSection(tangent, scene) {
  const { n, t: tangents, Mt, Mn, Nn, perpendicular, normalDots, naiveDots, correctDots, k } = tangent;
  const colors = isLight(scene.background) ? TANGENT_COLORS_ON_LIGHT : TANGENT_COLORS;
  const css = (/** @type {readonly number[]} */ c) => `rgb(${c.map((x) => Math.round(x * 255)).join(' ')})`;
  /** @type {(color: readonly number[]) => HTMLElement} */
  const swatch = (color) => h('span', { class: 'swatch', style: `background: ${css(color)}`, 'aria-hidden': 'true' });
  /** @type {(label: string, value: string, color?: readonly number[]) => HTMLElement} */
  const row = (label, value, color) => h('tr', {}, h('th', { scope: 'row' }, ...(color ? [swatch(color), ' '] : []), label), h('td', {}, value));
  const pair = (/** @type {string} */ a, /** @type {string} */ b) => `${a}${listSeparator()}${b}`;
  const rows = [
    row(t('inspector-tangent-n'), vec(n)),
    row(t('inspector-tangent-t'), pair(vec(tangents[0]), vec(tangents[1]))),
    row('nᵀt₁, nᵀt₂', pair(num(normalDots[0]), num(normalDots[1]))),
    row(t('inspector-tangent-mt'), pair(vec(Mt[0]), vec(Mt[1])), colors.tangent),
    row(t('inspector-tangent-mn'), vec(Mn), colors.naive),
    row('N·n', vec(Nn), colors.correct),
    row(t('inspector-tangent-perpendicular'), perpendicular ? vec(perpendicular) : t('inspector-tangent-parallel'), colors.perpendicular),
    row('(M·t₁)·(M·n), (M·t₂)·(M·n)', pair(num(naiveDots[0]), num(naiveDots[1]))),
    row('(M·t₁)·(N·n), (M·t₂)·(N·n)', pair(num(correctDots[0]), num(correctDots[1]))),
    row(t('inspector-tangent-angle-surface'), fmtAngle(tangent.angleToSurface)),
    row(t('inspector-tangent-angle-naive'), fmtAngle(tangent.angleToPerpendicular)),
    row(t('inspector-tangent-angle-correct'), fmtAngle(tangent.correctAngleToPerpendicular)),
  ];
  const proof = tangent.kind === 'degenerate' ? []
    : [h('p', { class: 'tangent-proof' }, t('inspector-tangent-proof', {
      correct: `(N·n)ᵀ(M·t₁) = nᵀ·NᵀM·t₁ = ${num(k)}·nᵀt₁ = ${num(k)}·${factor(normalDots[0])} = ${num(correctDots[0])}`,
      naive: `(M·n)ᵀ(M·t₁) = nᵀ·MᵀM·t₁ = ${num(naiveDots[0])}`,
      leans: leans(tangent) ? 'yes' : 'no',
    }))];
  return [
    h('table', { class: 'values tangent-table' }, h('caption', {}, t('inspector-tangent-caption')), h('tbody', {}, ...rows)),
    ...proof,
    h('p', { class: 'note' }, kindNote(tangent)),
  ];
}

/**
 * Presentation mode's lines for the tangent argument: the point, the two dot products, the proof.
 * @param {TangentInspection} tangent
 * @param {string} head
 * @returns {Node[]}
 */
function tangentLines(tangent, head) {
  const { naiveDots, correctDots, k, normalDots } = tangent;
  return [
    h('p', { class: 'pe-head' }, t('inspector-tangent-head', { pixel: head, angle: fmtAngle(tangent.angleToPerpendicular) })),
    h('p', {}, tangent.kind === 'degenerate' ? kindNote(tangent)
      : `(M·t₁)·(M·n) = ${num(naiveDots[0])}; (N·n)ᵀ(M·t₁) = ${num(k)}·nᵀt₁ = ${num(k)}·${factor(normalDots[0])} = ${num(correctDots[0])}`),
  ];
}

/**
 * The arrows' colours, for the key under the table.
 * @param {string} a the specular vector's letter (ĥ or r̂)
 * @param {Scene} scene
 */
function arrowKey(a, scene) {
  const colors = arrowColors(scene);
  const css = (/** @type {readonly number[]} */ c) => `rgb(${c.map((x) => Math.round(x * 255)).join(' ')})`;
  /** @type {[readonly number[], string][]} */
  const entries = [[colors.n, 'n̂'], [colors.v, 'v̂'], ...lightArrowColors(scene).map((c, i) => /** @type {[readonly number[], string]} */ ([c, `l̂_${i + 1}`])), [colors.h, `${a}_i`]];
  return h('p', { class: 'arrow-key' }, t('inspector-arrows'), ' ', ...entries.flatMap(([color, name]) => [
    h('span', { class: 'swatch', style: `background: ${css(color)}`, 'aria-hidden': 'true' }), `${name} `]));
}

/**
 * @param {[string, string][]} rows header and value
 * @param {string} [cls]
 */
function table(rows, cls = 'values') {
  return h('table', { class: cls }, h('tbody', {}, ...rows.map(([k, v]) => h('tr', {}, h('th', { scope: 'row' }, k), h('td', {}, v)))));
}
