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

/** The pixel inspector's arrows (src/render/inspector-arrows.js) and their key (src/ui/inspector.js). */
export const ARROW_COLORS = Object.freeze({
  n: [1, 1, 1], // n̂: white
  v: [1, 0.85, 0], // v̂: yellow
  l: [1, 0.2, 0.8], // l̂_i: magenta
  h: [0, 0.75, 1], // ĥ_i (r̂_i for Phong): sky blue
});
