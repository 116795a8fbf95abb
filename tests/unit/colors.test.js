// The overlays stay legible on both backgrounds: on the light theme's, every line, arrow and axis colour
// has at least the 3:1 contrast WCAG asks of graphics (1.4.11); the dark theme's keep today's colours.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import {
  ARROW_COLORS, ARROW_COLORS_ON_LIGHT, AXIS_TINTS_ON_LIGHT, HANDLE_TINT_ON_LIGHT, LINE_COLORS, LINE_COLORS_ON_LIGHT, isLight,
} from '../../src/core/colors.js';
import { BACKGROUNDS } from '../../src/scene/scene.js';

/** WCAG's relative luminance and contrast ratio, for colours in [0, 1] (sRGB). */
const luminance = (c) => {
  const [r, g, b] = c.slice(0, 3).map((x) => (x <= 0.04045 ? x / 12.92 : ((x + 0.055) / 1.055) ** 2.4));
  return 0.2126 * r + 0.7152 * g + 0.0722 * b;
};
const contrast = (a, b) => {
  const [hi, lo] = [luminance(a), luminance(b)].sort((x, y) => y - x);
  return (hi + 0.05) / (lo + 0.05);
};

test('the backgrounds are told apart: the light theme\'s is light, the dark theme\'s is not', () => {
  assert.equal(isLight(BACKGROUNDS.light), true);
  assert.equal(isLight(BACKGROUNDS.dark), false);
});

test('on the light background every overlay colour has at least 3:1 contrast', () => {
  const bg = BACKGROUNDS.light;
  const colours = {
    'N·n': LINE_COLORS_ON_LIGHT.correct,
    'M·n': LINE_COLORS_ON_LIGHT.naive,
    ...Object.fromEntries(Object.entries(ARROW_COLORS_ON_LIGHT).map(([k, c]) => [`arrow ${k}`, c])),
    ...Object.fromEntries(LINE_COLORS.axes.map((c, i) => [`object axis ${'xyz'[i]}`, c.map((x, k) => x * AXIS_TINTS_ON_LIGHT.object[k])])),
    'a white light\'s handle': [1, 1, 1].map((x, k) => x * HANDLE_TINT_ON_LIGHT[k]),
  };
  for (const [name, colour] of Object.entries(colours)) {
    assert.ok(contrast(colour, bg) >= 3, `${name}: ${contrast(colour, bg).toFixed(2)}:1 on the light background`);
  }
  // The dark theme's colours, kept as they were (every dark reference image has them), would not do on light.
  assert.ok(contrast(ARROW_COLORS.n, bg) < 3 && contrast(LINE_COLORS.correct, bg) < 3);
});
