// Colours that both the overlays (src/render/lines.js) draw and the controls' legends (src/ui/) show.

/** Line colours, RGB in [0, 1], chosen to read on the 0.4 grey background and on the shaded object. */
export const LINE_COLORS = Object.freeze({
  correct: [0.2, 1, 0.75], // n transformed by N = (M⁻¹)ᵀ: green-cyan
  naive: [1, 0.45, 0.1], // n transformed by M: orange
  axes: [[1, 0.3, 0.3], [0.3, 0.9, 0.3], [0.5, 0.7, 1]], // x red, y green, z blue
});

/**
 * Factors on the axis colours of each axes set: the world's are dimmer, so they read apart from the
 * object's; dim enough to be darker than the grey background (at 0.55 they matched its brightness).
 */
export const AXIS_TINTS = Object.freeze({ object: [1, 1, 1], world: [0.3, 0.3, 0.3], eye: [1, 1, 1] });

/**
 * On the light theme's background (scene.js BACKGROUNDS.light) the same overlays in darker colours:
 * the green-cyan, the yellow and the white of the dark theme's all but vanish on light grey.
 */
export const LINE_COLORS_ON_LIGHT = Object.freeze({
  correct: [0, 0.5, 0.35], // N·n: dark green-teal
  naive: [0.78, 0.26, 0], // M·n: dark orange
});
/** The axes' tints on light: darker, and the world's still dimmer than the object's. */
export const AXIS_TINTS_ON_LIGHT = Object.freeze({ object: [0.5, 0.5, 0.5], world: [0.3, 0.3, 0.3], eye: [0.5, 0.5, 0.5] });
/** The lights' handles are drawn in their diffuse colour, times this on light (a white light's handle is grey). */
export const HANDLE_TINT_ON_LIGHT = Object.freeze([0.42, 0.42, 0.42]);

/**
 * Whether a background is light (the overlays take their darker colours on it).
 * @param {ArrayLike<number>} background RGB(A) in [0, 1]
 */
export const isLight = (background) => 0.2126 * background[0] + 0.7152 * background[1] + 0.0722 * background[2] > 0.6;

/** The pixel inspector's arrows (src/render/inspector-arrows.js) and their key (src/ui/inspector.js). */
export const ARROW_COLORS = Object.freeze({
  n: [1, 1, 1], // n̂: white
  v: [1, 0.85, 0], // v̂: yellow
  l: [1, 0.2, 0.8], // l̂_i: magenta
  h: [0, 0.75, 1], // ĥ_i (r̂_i for Phong): sky blue
});
/** The arrows on light: n̂ black where it was white, v̂ amber where it was yellow. */
export const ARROW_COLORS_ON_LIGHT = Object.freeze({
  n: [0.1, 0.1, 0.1],
  v: [0.6, 0.38, 0],
  l: [0.8, 0, 0.6],
  h: [0, 0.45, 0.8],
});
