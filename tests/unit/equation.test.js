import { test } from 'node:test';
import assert from 'node:assert/strict';
import { explainShading, lightingTerms, newTerms, shade } from '../../src/lighting/equation.js';

const scene = (lights, shininess = 32) => ({
  globalAmbient: [0.05, 0.05, 0.05],
  material: { ambient: [0.2, 0.2, 0.2], diffuse: [0.5, 0.5, 0.5], specular: [1, 1, 1], shininess },
  lights: lights.map((positionEye) => ({ positionEye, ambient: [0.1, 0.1, 0.1], diffuse: [0.8, 0.8, 0.8], specular: [0.6, 0.6, 0.6] })),
  terms: { ambient: true, diffuse: true, specular: true },
});
const terms = (p, n, s) => lightingTerms(newTerms(), p, n, s);
const near = (a, b) => a.forEach((v, i) => assert.ok(Math.abs(v - b[i]) < 1e-12, `${a} != ${b}`));

test('head-on: I = g_a + l_a·m_a + l_d·m_d + l_s·m_s, by hand', () => {
  const t = terms([0, 0, -2], [0, 0, 1], scene([[0, 0, 1, 0]]));
  near(t.ambient, [0.07, 0.07, 0.07]); // 0.05 + 0.1 · 0.2
  near(t.diffuse, [0.4, 0.4, 0.4]); // 1 · 0.8 · 0.5
  near(t.specular, [0.6, 0.6, 0.6]); // ĥ = n̂: 1^s · 0.6 · 1
  near(shade([0, 0, 0], [0, 0, -2], [0, 0, 1], scene([[0, 0, 1, 0]])), [1, 1, 1]); // 1.07, clamped
});

test('a surface facing away from the light gets ambient only: the [l̂·n̂ > 0] gate', () => {
  // l̂ just behind the surface, but ĥ = normalize(l̂ + v̂) still above it: only the gate removes the highlight.
  const t = terms([0, 0, -2], [0, 0, 1], scene([[1, 0, -0.2, 0]], 1));
  near(t.diffuse, [0, 0, 0]);
  near(t.specular, [0, 0, 0]);
});

test('ĥ undefined (l̂ = −v̂ with l̂·n̂ > 0): no specular, and no NaN', () => {
  const t = terms([0, 0, -2], [0, 0, -1], scene([[0, 0, -1, 0]]));
  near(t.diffuse, [0.4, 0.4, 0.4]);
  near(t.specular, [0, 0, 0]);
});

test('a point light at the surface point or a zero direction adds ambient only', () => {
  for (const light of [[0.3, 0.2, -2, 1], [0, 0, 0, 0]]) {
    const t = terms([0.3, 0.2, -2], [0, 0, 1], scene([light]));
    near(t.ambient, [0.07, 0.07, 0.07]);
    near(t.diffuse, [0, 0, 0]);
    near(t.specular, [0, 0, 0]);
  }
});

test('the eye at the surface point looks along +z; a zero normal faces nothing', () => {
  const atEye = terms([0, 0, 0], [0, 0, 1], scene([[0, 0, 1, 0]]));
  near(atEye.specular, [0.6, 0.6, 0.6]);
  const flat = terms([0, 0, -2], [0, 0, 0], scene([[0, 0, 1, 0]]));
  near(flat.diffuse, [0, 0, 0]);
  for (const v of [...flat.ambient, ...flat.specular]) assert.ok(Number.isFinite(v));
});

test('pow is applied to a clamped base: ĥ·n̂ < 0 with l̂·n̂ > 0 gives 0, also for fractional s', () => {
  const t = terms([2, 0, 1], [0, 0, 1], scene([[1, 0, 0.1, 0]], 12.5));
  near(t.specular, [0, 0, 0]);
  assert.ok(t.diffuse[0] > 0);
});

test('the Phong model uses r̂·v̂, the lecture\'s Blinn model ĥ·n̂: a light 45° off the view axis, by hand', () => {
  const lit = (model) => ({ ...scene([[Math.SQRT1_2, 0, Math.SQRT1_2, 0]], 8), specularModel: model });
  // v̂ = n̂ = +z. Blinn: ĥ is 22.5° from n̂. Phong: r̂ = 2(n̂·l̂)n̂ − l̂ is 45° from v̂ on the other side.
  const blinn = terms([0, 0, -2], [0, 0, 1], lit('blinn')).specular[0];
  const phong = terms([0, 0, -2], [0, 0, 1], lit('phong')).specular[0];
  assert.ok(Math.abs(blinn - 0.6 * Math.cos(Math.PI / 8) ** 8) < 1e-12, `${blinn}`);
  assert.ok(Math.abs(phong - 0.6 * Math.SQRT1_2 ** 8) < 1e-12, `${phong}`);
  assert.ok(Math.abs(terms([0, 0, -2], [0, 0, 1], lit(undefined)).specular[0] - blinn) < 1e-15, 'Blinn is the default');
});

test('explainShading() lists the vectors and each light\'s terms, and they add up to lightingTerms()', () => {
  const s = scene([[0, 0, 1, 0], [3, 0, 1, 1], [0, 0, -1, 0]], 16); // the third light is behind the surface
  const e = explainShading([0.2, 0.1, -2], [0.1, 0.2, 2], s);
  near(e.n, [0.1, 0.2, 2].map((c) => c / Math.hypot(0.1, 0.2, 2)));
  near(e.v, [-0.2, -0.1, 2].map((c) => c / Math.hypot(0.2, 0.1, 2)));
  const toLight = [3 - 0.2, -0.1, 1 + 2];
  near(e.lights[1].l, toLight.map((c) => c / Math.hypot(...toLight)));
  near(e.lights[0].l, [0, 0, 1]);
  const sum = (key) => [0, 1, 2].map((c) => e.lights.reduce((a, l) => a + l[key][c], 0));
  near(sum('diffuseTerm'), e.terms.diffuse);
  near(sum('specularTerm'), e.terms.specular);
  near(sum('ambient').map((v, c) => v + s.globalAmbient[c]), e.terms.ambient);
  near(e.terms.diffuse, terms([0.2, 0.1, -2], [0.1, 0.2, 2], s).diffuse);
});

test('every piece of the page\'s equation typesets with KaTeX (the build does it ahead of time)', async () => {
  const { default: katex } = await import('katex');
  const { ALL_TEX } = await import('../../src/ui/equation-source.js');
  assert.ok(ALL_TEX.length >= 12, `${ALL_TEX.length} pieces`);
  for (const tex of ALL_TEX) assert.match(katex.renderToString(tex, { throwOnError: true }), /<math/, tex);
});
