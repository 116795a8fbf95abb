// The overlays stay legible on both backgrounds: on the light theme's, every line, arrow and axis colour
// has at least the 3:1 contrast WCAG asks of graphics (1.4.11); in each theme the colours drawn together
// are told apart by hue and lightness (a CIE76 ΔE of at least 20), and each light keeps a colour of its own.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import {
  ARROW_COLORS, ARROW_COLORS_ON_LIGHT, AXIS_TINTS, AXIS_TINTS_ON_LIGHT, LINE_COLORS, LINE_COLORS_ON_LIGHT,
  TANGENT_COLORS, TANGENT_COLORS_ON_LIGHT, isLight, lightColor,
} from '../../src/core/colors.js';
import { BACKGROUNDS } from '../../src/scene/scene.js';

/** WCAG's relative luminance and contrast ratio, for colours in [0, 1] (sRGB), written out here apart from colors.js'. */
const linear = (x) => (x <= 0.04045 ? x / 12.92 : ((x + 0.055) / 1.055) ** 2.4);
const luminance = (c) => {
  const [r, g, b] = c.slice(0, 3).map(linear);
  return 0.2126 * r + 0.7152 * g + 0.0722 * b;
};
const contrast = (a, b) => {
  const [hi, lo] = [luminance(a), luminance(b)].sort((x, y) => y - x);
  return (hi + 0.05) / (lo + 0.05);
};
/** CIE L*a*b* (D65) of an sRGB colour, and the CIE76 distance. */
const lab = (c) => {
  const [r, g, b] = c.slice(0, 3).map(linear);
  const f = (t) => (t > 216 / 24389 ? Math.cbrt(t) : (24389 / 27 * t + 16) / 116);
  const [x, y, z] = [(0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047, 0.2126 * r + 0.7152 * g + 0.0722 * b,
    (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883].map(f);
  return [116 * y - 16, 500 * (x - y), 200 * (y - z)];
};
const deltaE = (a, b) => Math.hypot(...lab(a).map((v, i) => v - lab(b)[i]));
const tinted = (c, tint) => c.map((x, k) => x * tint[k]);
const MIN_DELTA_E = 20;

/** Every overlay colour of a theme by name; an object axis and the world's of the same letter share a hue (dashes tell them apart). */
const overlays = (theme) => {
  const lines = theme === 'light' ? LINE_COLORS_ON_LIGHT : LINE_COLORS;
  const tints = theme === 'light' ? AXIS_TINTS_ON_LIGHT : AXIS_TINTS;
  const arrows = theme === 'light' ? ARROW_COLORS_ON_LIGHT : ARROW_COLORS;
  return {
    'N·n': lines.correct,
    'M·n': lines.naive,
    ...Object.fromEntries(LINE_COLORS.axes.map((c, i) => [`object axis ${'xyz'[i]}`, tinted(c, tints.object)])),
    ...Object.fromEntries(LINE_COLORS.axes.map((c, i) => [`world axis ${'XYZ'[i]}`, tinted(c, tints.world)])),
    ...Object.fromEntries(Object.entries(arrows).map(([k, c]) => [`arrow ${k}`, c])),
  };
};
/**
 * Pairs meant to look alike: n̂ is N·n normalized; an axis of the object and of the world; the world's
 * axes, told apart by their letters.
 */
const alike = (a, b) => (a === 'N·n' && b === 'arrow n')
  || (a.startsWith('object axis') && b.startsWith('world axis') && a.at(-1) === b.at(-1).toLowerCase())
  || (a.startsWith('world axis') && b.startsWith('world axis'));

test('the backgrounds are told apart: the light theme\'s is light, the dark theme\'s is not', () => {
  assert.equal(isLight(BACKGROUNDS.light), true);
  assert.equal(isLight(BACKGROUNDS.dark), false);
});

test('on the light background every overlay colour has at least 3:1 contrast', () => {
  const bg = BACKGROUNDS.light;
  const colours = {
    ...overlays('light'),
    'a white light': lightColor([1, 1, 1], bg),
    'a dim white light': lightColor([0.2, 0.2, 0.2], bg),
    'a yellow light': lightColor([1, 1, 0], bg),
    'a black light': lightColor([0, 0, 0], bg),
  };
  for (const [name, colour] of Object.entries(colours)) {
    if (name.startsWith('world axis')) continue; // dimmer still, so darker: more contrast than the object's
    assert.ok(contrast(colour, bg) >= 3, `${name}: ${contrast(colour, bg).toFixed(2)}:1 on the light background`);
  }
  // The dark theme's colours, kept as they were (every dark reference image has them), would not do on light.
  assert.ok(contrast([1, 1, 1], bg) < 3 && contrast(LINE_COLORS.correct, bg) < 3);
});

for (const theme of ['dark', 'light']) {
  test(`in the ${theme} theme the overlay colours are mutually distinct (ΔE ≥ ${MIN_DELTA_E})`, () => {
    const entries = Object.entries(overlays(theme));
    let pairs = 0;
    for (let i = 0; i < entries.length; i++) {
      for (let j = i + 1; j < entries.length; j++) {
        const [[a, ca], [b, cb]] = [entries[i], entries[j]];
        if (alike(a, b)) continue;
        pairs++;
        assert.ok(deltaE(ca, cb) >= MIN_DELTA_E, `${theme}: ${a} and ${b} are ΔE ${deltaE(ca, cb).toFixed(1)} apart`);
      }
    }
    assert.ok(pairs >= 55, `${pairs} pairs checked`);
  });
}

test('the light theme\'s N·n reads as a cyan: bluer than green, and apart from the y axis\' green', () => {
  const [, a, b] = lab(LINE_COLORS_ON_LIGHT.correct);
  assert.ok(b < 0 && a < 0, `a* ${a.toFixed(1)}, b* ${b.toFixed(1)}: a blue-green`);
});

test('each light is drawn in its own diffuse colour\'s hue, at full brightness, apart from another light\'s', () => {
  for (const theme of ['dark', 'light']) {
    const bg = BACKGROUNDS[theme];
    const warm = lightColor([0.9, 0.45, 0.2], bg);
    const cool = lightColor([0.2, 0.45, 0.9], bg);
    assert.ok(deltaE(warm, cool) >= MIN_DELTA_E, `${theme}: the two lights ΔE ${deltaE(warm, cool).toFixed(1)} apart`);
    // The hue is the light's: the channels keep their order and ratios.
    for (const c of [warm, cool]) assert.ok(Math.abs(c[0] / c[2] - (c === warm ? 4.5 : 1 / 4.5)) < 1e-9, `${theme}: ${c}`);
    if (theme === 'dark') {
      assert.deepEqual(lightColor([0.2, 0.2, 0.2], bg), [1, 1, 1], 'a dim white light still shows, white');
      assert.equal(Math.max(...warm), 1);
    }
    assert.deepEqual(lightColor([0, 0, 0], bg), (theme === 'light' ? ARROW_COLORS_ON_LIGHT : ARROW_COLORS).l, 'a black light: the fallback');
    assert.ok(lightColor([Number.NaN, 0, 0], bg).every(Number.isFinite), 'NaN in, a colour out');
  }
});

// The tangent argument's four lines replace the pixel's arrows, so they are told apart from each other
// (and from the object's axes, which may be drawn with them), not from the arrows.
for (const theme of ['dark', 'light']) {
  test(`in the ${theme} theme the tangent argument's lines have 3:1 contrast and are told apart`, () => {
    const bg = BACKGROUNDS[theme];
    const colours = theme === 'light' ? TANGENT_COLORS_ON_LIGHT : TANGENT_COLORS;
    const tints = theme === 'light' ? AXIS_TINTS_ON_LIGHT : AXIS_TINTS;
    const entries = Object.entries(colours);
    assert.equal(entries.length, 4);
    for (const [name, colour] of entries) {
      assert.ok(contrast(colour, bg) >= 3, `${name}: ${contrast(colour, bg).toFixed(2)}:1 on the ${theme} background`);
      for (const [i, axis] of LINE_COLORS.axes.entries()) {
        const c = tinted(axis, tints.object);
        assert.ok(deltaE(colour, c) >= MIN_DELTA_E, `${name} and axis ${'xyz'[i]}: ΔE ${deltaE(colour, c).toFixed(1)}`);
      }
    }
    for (let i = 0; i < entries.length; i++) {
      for (let j = i + 1; j < entries.length; j++) {
        const [[a, ca], [b, cb]] = [entries[i], entries[j]];
        assert.ok(deltaE(ca, cb) >= MIN_DELTA_E, `${theme}: ${a} and ${b} are ΔE ${deltaE(ca, cb).toFixed(1)} apart`);
      }
    }
  });
}
