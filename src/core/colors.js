// Colours that both the overlays (src/render/lines.js) draw and the controls' legends (src/ui/) show.

/** Line colours, RGB in [0, 1], chosen to read on the 0.4 grey background and on the shaded object. */
export const LINE_COLORS = Object.freeze({
  correct: [0.2, 1, 0.75], // n transformed by N = (M⁻¹)ᵀ: green-cyan
  naive: [1, 0.45, 0.1], // n transformed by M: orange
  axes: [[1, 0.3, 0.3], [0.3, 0.9, 0.3], [0.5, 0.7, 1]], // x red, y green, z blue
});

/**
 * Factors on the axis colours of each axes set: the world's are dimmer (and dashed, and lettered X/Y/Z
 * against the object's x/y/z), dim enough to be darker than the grey background (at 0.55 they matched
 * its brightness).
 */
export const AXIS_TINTS = Object.freeze({ object: [1, 1, 1], world: [0.3, 0.3, 0.3], eye: [1, 1, 1] });

/**
 * On the light theme's background (scene.js BACKGROUNDS.light) the same overlays in darker colours:
 * the green-cyan, the yellow and the white of the dark theme's all but vanish on light grey. N·n stays
 * a cyan (a blue-green, not the teal that read as the y axis' green).
 */
export const LINE_COLORS_ON_LIGHT = Object.freeze({
  correct: [0, 0.52, 0.54], // N·n: dark cyan
  naive: [0.78, 0.26, 0], // M·n: dark orange
});
/** The axes' tints on light: darker, and the world's still dimmer than the object's. */
export const AXIS_TINTS_ON_LIGHT = Object.freeze({ object: [0.5, 0.5, 0.5], world: [0.38, 0.38, 0.38], eye: [0.5, 0.5, 0.5] });

/**
 * Whether a background is light (the overlays take their darker colours on it).
 * @param {ArrayLike<number>} background RGB(A) in [0, 1]
 */
export const isLight = (background) => 0.2126 * background[0] + 0.7152 * background[1] + 0.0722 * background[2] > 0.6;

/**
 * The pixel inspector's arrows (src/render/inspector-arrows.js) and their key (src/ui/inspector.js).
 * Each light's l̂ takes its light's colour (lightColor), so n̂ is not white (a white light's is).
 */
export const ARROW_COLORS = Object.freeze({
  n: LINE_COLORS.correct, // n̂ = normalize(N·n): the normals' green-cyan
  v: [1, 0.85, 0], // v̂: yellow
  l: [1, 0.2, 0.8], // l̂_i of a light too dark to show its colour: magenta
  h: [0, 0.75, 1], // ĥ_i (r̂_i for Phong): sky blue
});
/** The arrows on light: v̂ amber where it was yellow, ĥ violet (the deep cyan is n̂'s). */
export const ARROW_COLORS_ON_LIGHT = Object.freeze({
  n: LINE_COLORS_ON_LIGHT.correct,
  v: [0.6, 0.38, 0],
  l: [0.8, 0, 0.6],
  h: [0.42, 0.2, 0.85],
});

/**
 * The tangent argument's lines at the inspected point (src/ui/inspector.js draws them instead of the
 * pixel's arrows): the tangents M·t, and the three normals M·n, N·n and the transformed surface's own
 * perpendicular. Each keeps 3:1 contrast on its theme's background; M·n is a lighter orange than the
 * normals' lines because theirs has 2:1 on the dark grey, too little for the one line the step is about.
 */
export const TANGENT_COLORS = Object.freeze({
  tangent: [1, 0.85, 0], // M·t₁, M·t₂: yellow
  naive: [1, 0.68, 0.35], // M·n: light orange
  correct: LINE_COLORS.correct, // N·n: the normals' green-cyan
  perpendicular: [1, 1, 1], // (M·t₁)×(M·t₂): white
});
export const TANGENT_COLORS_ON_LIGHT = Object.freeze({
  tangent: [0.6, 0.38, 0],
  naive: LINE_COLORS_ON_LIGHT.naive,
  correct: LINE_COLORS_ON_LIGHT.correct,
  perpendicular: [0.12, 0.12, 0.12],
});

/**
 * WCAG's relative luminance of an sRGB colour in [0, 1].
 * @param {ArrayLike<number>} rgb
 * @returns {number}
 */
export function luminance(rgb) {
  const [r, g, b] = [0, 1, 2].map((i) => (rgb[i] <= 0.04045 ? rgb[i] / 12.92 : ((rgb[i] + 0.055) / 1.055) ** 2.4));
  return 0.2126 * r + 0.7152 * g + 0.0722 * b;
}

/**
 * WCAG's contrast ratio of two colours, 1 to 21.
 * @param {ArrayLike<number>} a
 * @param {ArrayLike<number>} b
 * @returns {number}
 */
export function contrast(a, b) {
  const [hi, lo] = [luminance(a), luminance(b)].sort((x, y) => y - x);
  return (hi + 0.05) / (lo + 0.05);
}

/**
 * A light's colour as the overlays draw it (its handle, its l̂ arrow) and the key shows it: the light's
 * diffuse colour l_d at full brightness, so a dim light still shows its hue; on a light background
 * darkened until it has 3:1 contrast. A light too dark to have a hue takes ARROW_COLORS.l.
 * @param {ArrayLike<number>} diffuse l_d, RGB
 * @param {ArrayLike<number>} background the scene's
 * @returns {number[]} RGB in [0, 1]
 */
export function lightColor(diffuse, background) {
  const light = isLight(background);
  const peak = Math.max(diffuse[0], diffuse[1], diffuse[2]);
  if (!(peak >= 0.05)) return (light ? ARROW_COLORS_ON_LIGHT : ARROW_COLORS).l.slice();
  const full = [diffuse[0] / peak, diffuse[1] / peak, diffuse[2] / peak];
  if (!light) return full;
  let k = 1;
  while (k > 0.05 && contrast(full.map((c) => c * k), background) < 3) k -= 0.02;
  return full.map((c) => c * k);
}
