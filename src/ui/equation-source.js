// The lighting equation's pieces as KaTeX source, with the plain text shown where KaTeX fails: pure
// data, so the build typesets it ahead of time (the typeset-equation plugin in vite.config.js) and the
// page ships KaTeX's output, not KaTeX.

export const TERMS = ['ambient', 'diffuse', 'specular'];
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

// The other lines; a line wraps between its formulas on a narrow screen.
export const LINES = [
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

/** Every KaTeX source of the equation, in order. */
export const ALL_TEX = [...TOTAL, ...LINES.flatMap((line) => line.formulas)].filter((piece) => piece.tex).map((piece) => piece.tex);
