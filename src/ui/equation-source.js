// The lighting equation's pieces as KaTeX source, with the plain text shown where KaTeX fails: pure
// data, so the build typesets it ahead of time (the typeset-equation plugin in vite.config.js) and the
// page ships KaTeX's output, not KaTeX. Its prose is named by message id (src/locales/*/equation.ftl),
// each sentence one message with its formulas as placeables, so a translator can move them; every TeX
// piece, those in the prose too, is one of ALL_TEX's, since only those are typeset at build time.

/** @typedef {'ambient'|'diffuse'|'specular'} Term a term of I = I_a + I_d + I_s, a key of State['terms'] */

/** @type {Term[]} */
export const TERMS = ['ambient', 'diffuse', 'specular'];
const normalize = (/** @type {string} */ x) => `{\\operatorname{normalize}(${x})}`; // braces: no line break inside
const pEye = '\\mathbf{p}_{\\text{eye}}';

/**
 * One piece of the equation: a formula (KaTeX source and the plain text shown if KaTeX throws), or
 * prose: a message (`id`) whose `{ $name }` placeables are the formulas of `slots`, and which wraps
 * like text (`*x*` in a message is a symbol).
 * @typedef {{tex?: string, text?: string, id?: string, slots?: Record<string, Piece>, term?: Term, formula?: boolean}} Piece
 *
 * What the page draws, as far as the equation's text depends on it.
 * @typedef {{specularModel: 'blinn'|'phong', normalMatrix: 'correct'|'naive'|'object',
 *   shading: 'fragment'|'vertex', output: 'shaded'|'normal-error'}} Mode
 *
 * One line: its formulas; `term` if it is a lighting term's line (marked on or off); `lighting` if it
 * belongs to the lighting equation (dimmed in the error view, which evaluates none of it); `when`,
 * the modes it is shown in (every key it names must match; none: always); `badge`, a word shown on it (a message id);
 * `warn`, a choice the page makes wrong on purpose.
 * @typedef {{formulas: Piece[], term?: Term, lighting?: boolean, when?: Partial<Mode>, badge?: string,
 *   warn?: boolean}} Line
 */
/** @type {(tex: string, text: string) => Piece} */
const f = (tex, text) => ({ tex, text });
/** @type {(id: string, slots?: Record<string, Piece>, formula?: boolean) => Piece} */
const prose = (id, slots, formula = false) => ({ id, slots, formula });

// The top line, in pieces so that each term has its own wrapper.
/** @type {Piece[]} */
export const TOTAL = [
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
const nObject = '\\mathbf{n}_{\\text{object}}';
// Words that are part of a formula (M = upper-left 3×3 of MV): kept when presenting, where prose is not.
const UPPER_LEFT = prose('equation-upper-left', { M: f('M =', 'M ='), size: f('3 \\times 3', '3×3'), MV: f('MV', 'MV') }, true);

// The other lines; a line wraps between its formulas on a narrow screen.
/** @type {Line[]} */
export const LINES = [
  // The error view: what its picture shows, above the lighting it does not evaluate.
  { when: { output: 'normal-error' }, badge: 'equation-badge-error-view', formulas: [
    prose('equation-error-angle', { theta: f('\\theta = \\arccos(\\hat{n}_{\\text{used}} \\cdot \\hat{n}_{\\text{correct}})', 'θ = arccos(n̂_used · n̂_correct)') }),
  ] },
  { term: 'ambient', lighting: true, formulas: [f('I_a = g_a + \\sum\\nolimits_i l_{a,i}\\, m_a', 'I_a = g_a + Σ_i l_{a,i} m_a')] },
  { term: 'diffuse', lighting: true, formulas: [f('I_d = \\sum\\nolimits_i {\\max(\\hat{l}_i \\cdot \\hat{n},\\, 0)}\\,\\allowbreak l_{d,i}\\, m_d',
    'I_d = Σ_i max(l̂_i·n̂, 0) l_{d,i} m_d')] },
  { term: 'specular', lighting: true, when: { specularModel: 'blinn' }, formulas: [
    f(`I_s = \\sum\\nolimits_i ${GATE} {\\max(\\hat{h}_i \\cdot \\hat{n},\\, 0)^s} ${TAIL},`,
      'I_s = Σ_i [l̂_i·n̂ > 0] max(ĥ_i·n̂, 0)^s l_{s,i} m_s,'),
    f(`\\hat{h}_i = ${normalize('\\hat{l}_i + \\hat{v}')}`, 'ĥ_i = normalize(l̂_i + v̂)'),
  ] },
  { term: 'specular', lighting: true, when: { specularModel: 'phong' }, formulas: [
    f(`I_s = \\sum\\nolimits_i ${GATE} {\\max(\\hat{r}_i \\cdot \\hat{v},\\, 0)^s} ${TAIL},`,
      'I_s = Σ_i [l̂_i·n̂ > 0] max(r̂_i·v̂, 0)^s l_{s,i} m_s,'),
    f('\\hat{r}_i = 2(\\hat{n} \\cdot \\hat{l}_i)\\,\\hat{n} - \\hat{l}_i', 'r̂_i = 2(n̂·l̂_i)n̂ − l̂_i'),
  ] },
  { lighting: true, formulas: [
    f(`\\hat{v} = ${normalize(`-${pEye}`)},`, 'v̂ = normalize(−p_eye),'),
    prose('equation-light-direction', { light: f(`\\hat{l}_i = ${normalize(`\\mathbf{p}_{\\text{light},i} - ${pEye}`)}`, 'l̂_i = normalize(p_{light,i} − p_eye)') }),
  ] },
  // The normal the page actually uses (view.normalMatrix).
  { when: { normalMatrix: 'correct' }, formulas: [
    f(`\\hat{n} = ${normalize(`N\\, ${nObject}`)},`, 'n̂ = normalize(N n_object),'),
    f('N = (M^{-1})^{\\mathsf{T}},', 'N = (M⁻¹)ᵀ,'),
    UPPER_LEFT,
  ] },
  { when: { normalMatrix: 'naive' }, badge: 'equation-badge-wrong', warn: true, formulas: [
    f(`\\hat{n} = ${normalize(`M\\, ${nObject}`)},`, 'n̂ = normalize(M n_object),'),
    UPPER_LEFT,
    prose('equation-naive-note'),
  ] },
  { when: { normalMatrix: 'object' }, badge: 'equation-badge-untransformed', warn: true, formulas: [
    f(`\\hat{n} = ${normalize(nObject)}`, 'n̂ = normalize(n_object)'),
    prose('equation-object-note'),
  ] },
  // Where the equation is evaluated (shading); the error view has its own line.
  { when: { shading: 'fragment', output: 'shaded' }, formulas: [
    prose('equation-per-fragment'),
  ] },
  { when: { shading: 'vertex', output: 'shaded' }, formulas: [
    prose('equation-per-vertex'),
  ] },
];

/**
 * The mode of a state (or a scene): the four choices the equation's text follows.
 * @param {{specularModel: Mode['specularModel'], shading: Mode['shading'],
 *   view: {normalMatrix: Mode['normalMatrix'], output: Mode['output']}}} state
 * @returns {Mode}
 */
export function modeOf(state) {
  return {
    specularModel: state.specularModel === 'phong' ? 'phong' : 'blinn',
    normalMatrix: state.view.normalMatrix,
    shading: state.shading,
    output: state.view.output,
  };
}

/**
 * Whether a line is shown in a mode: every key of its `when` matches.
 * @param {Line} line
 * @param {Mode} mode
 */
export function shows(line, mode) {
  return Object.entries(line.when ?? {}).every(([key, value]) => mode[/** @type {keyof Mode} */ (key)] === value);
}

/** @type {(piece: Piece) => Piece[]} a piece and the formulas in its prose */
const withSlots = (piece) => [piece, ...Object.values(piece.slots ?? {}).flatMap(withSlots)];
/** Every KaTeX source of the equation, in order, the prose's formulas included. */
export const ALL_TEX = [...TOTAL, ...LINES.flatMap((line) => line.formulas)].flatMap(withSlots).filter((piece) => piece.tex)
  .map((piece) => /** @type {string} */ (piece.tex));
