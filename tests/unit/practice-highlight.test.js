import { test } from 'node:test';
import assert from 'node:assert/strict';
import { brightest } from '../support/pixels.js';
import { mat4, vec4 } from 'gl-matrix';
import { highlightFallback, highlightKind } from '../../src/practice/highlight.js';
import { pictureScene, renderPicture } from '../../src/practice/pictures.js';
import { presetState } from '../../src/scene/presets.js';
import { validate } from '../../src/scene/state.js';

// The true maximum is checked against the pictures themselves: the brightest pixel of the specular term
// as the reference renderer draws it, and ĥ·n̂ = 1 at the sphere point seen through the key's pixel
// (a ray cast from the eye, independent of the generator's search).

const SEEDS = Array.from({ length: 50 }, (_, i) => i + 1);
const point = (x, y) => ({ type: 'point', x, y });
const distance = (a, b) => Math.hypot(a.x - b.x, a.y - b.y);

const unit = (a) => { const l = Math.hypot(...a); return a.map((x) => x / l); };
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

/** The first point of the sphere (centre c, radius r, eye space) seen through a pixel, or null. */
function seenThrough(scene, { x, y }) {
  const [width, height] = scene.viewport;
  const inverse = mat4.invert(mat4.create(), scene.projection);
  const far = vec4.transformMat4(vec4.create(), [2 * x / width - 1, 1 - 2 * y / height, 1, 1], inverse);
  const ray = unit([far[0] / far[3], far[1] / far[3], far[2] / far[3]]); // from the eye at the origin
  const mv = scene.objects[0].modelView;
  const c = [mv[12], mv[13], mv[14]];
  const r = Math.hypot(mv[0], mv[1], mv[2]);
  // |t·ray − c|² = r²: t² − 2t(ray·c) + |c|² − r² = 0, the nearer root.
  const b = dot(ray, c), disc = b * b - dot(c, c) + r * r;
  if (disc < 0) return null;
  const p = ray.map((q) => (b - Math.sqrt(disc)) * q);
  return { p, n: unit(p.map((q, i) => q - c[i])) };
}

/** Everything the tests ask of one exercise. */
function assertWellPosed(exercise) {
  const { seed, key } = exercise;
  const spec = exercise.form.picture;
  const size = spec.size;
  const radius = 0.08 * size;

  // The prompt's picture: a valid state, a sphere, one directional light, no specular term.
  assert.deepEqual(validate(spec.state, presetState('lecture')), { state: spec.state, messages: [] }, `seed ${seed}`);
  assert.equal(spec.state.mesh.kind, 'sphere');
  assert.deepEqual(spec.state.lights.filter((l) => l.enabled).map((l) => l.type), ['directional']);
  assert.deepEqual(spec.state.terms, { ambient: true, diffuse: true, specular: false });
  const solution = exercise.solution.find((b) => b.type === 'picture').picture;
  assert.deepEqual(solution.state.terms, { ambient: true, diffuse: true, specular: true });
  assert.deepEqual({ ...solution.state, terms: spec.state.terms }, spec.state, `seed ${seed}: the solution draws the same scene`);
  const [mark] = solution.marks;
  assert.equal(mark.label, 'maximum of (ĥ·n̂)^s');
  assert.deepEqual({ x: mark.x, y: mark.y }, key.max);

  // The maximum is on the sphere, on its visible side, and there n̂ = ĥ (so ĥ·n̂ = 1, its largest).
  const prompt = renderPicture(spec);
  assert.equal(prompt.coverage[Math.floor(key.max.y) * size + Math.floor(key.max.x)], 1, `seed ${seed}: the maximum is covered`);
  const scene = pictureScene(spec);
  const hit = seenThrough(scene, key.max);
  assert.ok(hit, `seed ${seed}: the ray through the maximum meets the sphere`);
  const v = unit(hit.p.map((q) => -q));
  assert.ok(dot(v, hit.n) > 0, `seed ${seed}: the visible side`);
  const l = unit(scene.lights[0].positionEye.slice(0, 3));
  const h = unit(l.map((q, i) => q + v[i]));
  assert.ok(dot(h, hit.n) > 1 - 1e-6, `seed ${seed}: ĥ·n̂ = ${dot(h, hit.n)} at the maximum`);

  // It matches the brightest pixel of the specular term alone, drawn by the reference renderer.
  const terms = { ambient: false, diffuse: false, specular: true };
  const specularOnly = { ...solution, marks: undefined, state: { ...solution.state, terms } };
  const peak = brightest(renderPicture(specularOnly));
  assert.ok(distance(peak, key.max) <= 2, `seed ${seed}: brightest specular pixel ${peak.x}, ${peak.y} vs ${key.max.x}, ${key.max.y}`);

  // Right within 8% of the picture; the message gives the distance.
  for (const [dx, dy] of [[0, 0], [0.9, 0], [0, -0.9], [-0.6, 0.6]]) {
    const verdict = highlightKind.check(exercise, point(key.max.x + dx * radius, key.max.y + dy * radius));
    assert.equal(verdict.right, true, `seed ${seed}: ${verdict.message}`);
    assert.match(verdict.message, new RegExp(`${Math.round(Math.hypot(dx, dy) * radius)} px`));
  }
  // The common mistake: clicking the brightest point of the prompt's picture, the diffuse maximum.
  const diffuse = brightest(prompt);
  assert.ok(distance(diffuse, key.max) > radius, `seed ${seed}: the diffuse maximum is outside the radius`);
  const atDiffuse = highlightKind.check(exercise, point(diffuse.x, diffuse.y));
  assert.equal(atDiffuse.right, false, `seed ${seed}: the diffuse maximum is rejected`);
  assert.match(atDiffuse.message, /diffuse maximum/);
  assert.match(atDiffuse.message, new RegExp(`${Math.round(distance(diffuse, key.max))} px`));
  // The mirror image through the centre of the picture (the sphere is in the middle).
  const mirror = point(size - key.max.x, size - key.max.y);
  const atMirror = highlightKind.check(exercise, mirror);
  assert.equal(atMirror.right, false);
  assert.match(atMirror.message, /mirror image/);
  // Just outside the radius, away from the diffuse maximum: wrong, with the distance.
  const away = unit([key.max.x - diffuse.x, key.max.y - diffuse.y, 0]);
  const outside = highlightKind.check(exercise, point(key.max.x + 1.1 * radius * away[0], key.max.y + 1.1 * radius * away[1]));
  assert.equal(outside.right, false, `seed ${seed}: 1.1 × the radius away`);
  assert.match(outside.message, new RegExp(`${Math.round(1.1 * radius)} px`));
  // A click off the sphere says so.
  for (const corner of [point(2, 2), point(size - 3, size / 2), point(-5, 40), point(size + 100, size + 100)]) {
    const verdict = highlightKind.check(exercise, corner);
    assert.equal(verdict.right, false);
    assert.equal(verdict.errors, undefined);
    assert.match(verdict.message, /off the sphere/);
  }
}

test('predict the highlight: for 50 seeds the maximum of (ĥ·n̂)^s is on the visible sphere, is the brightest specular pixel, and the diffuse maximum is rejected', () => {
  for (const seed of SEEDS) assertWellPosed(highlightKind.generate(seed));
});

test('predict the highlight: the fallback exercise is well posed too', () => {
  assertWellPosed(highlightFallback(4));
});

test('predict the highlight: malformed clicks get errors, never an exception', () => {
  const exercise = highlightKind.generate(8);
  const cases = [
    [{ type: 'point', y: 10 }, /x is not a number.*missing/],
    [{ type: 'point', x: 10 }, /y is not a number/],
    [{ type: 'point', x: Number.NaN, y: 10 }, /x is not a number/],
    [{ type: 'point', x: 'abc', y: 10 }, /x is not a number/],
    [{ type: 'point', x: '12', y: 10 }, /x is not a number/],
    [{ type: 'point', x: Infinity, y: 10 }, /x is not a number/],
    [{ type: 'point', x: 10, y: null }, /y is not a number/],
    [{ type: 'point' }, /x is not a number/],
    [null, /Click a point/], [undefined, /Click a point/], ['here', /Click a point/], [{ x: 10, y: 10 }, /Click a point/],
    [{ type: 'rgb', channels: ['1', '1', '1'], scale: 1 }, /Click a point/],
  ];
  for (const [answer, error] of cases) {
    const verdict = highlightKind.check(exercise, answer);
    assert.equal(verdict.right, false);
    assert.ok(verdict.errors?.some((e) => error.test(e)), `${JSON.stringify(answer)}: ${verdict.errors}`);
  }
});

test('predict the highlight: the exercise is plain JSON, the same for the same seed, and checks the same after a round trip', () => {
  for (const seed of [1, 2, 77, 999999]) {
    const exercise = highlightKind.generate(seed);
    assert.equal(JSON.stringify(highlightKind.generate(seed)), JSON.stringify(exercise));
    const copy = JSON.parse(JSON.stringify(exercise));
    assert.deepEqual(copy, exercise);
    const { max, diffuse } = exercise.key;
    for (const answer of [point(max.x, max.y), point(diffuse.x, diffuse.y), point(1, 1), point(max.x + 30, max.y), { type: 'point' }]) {
      assert.deepEqual(highlightKind.check(copy, answer), highlightKind.check(exercise, answer));
    }
  }
});

test('predict the highlight: the prompt says where the light and the viewer are; hints from gentle to almost the answer', () => {
  const exercise = highlightKind.generate(3);
  assert.equal(exercise.kind, 'highlight');
  assert.equal(exercise.title, 'Predict the highlight');
  assert.match(exercise.practises, /Specular Reflections/);
  assert.equal(exercise.form.type, 'point');
  const words = exercise.prompt.map((b) => b.text).join(' ');
  const l = exercise.form.picture.state.lights[0].position;
  assert.ok(words.includes(`l̂ = (${l.map((x) => String(x).replace('-', '−')).join(', ')}) in eye coordinates`), words);
  assert.match(words, /(above|below|to the (left|right) of) the sphere/);
  assert.match(words, /eye is at the origin looking down −z/);
  assert.ok(exercise.hints.length >= 2 && exercise.hints.length <= 3);
  assert.match(exercise.solution.map((b) => b.text ?? '').join(' '), /ĥ = normalize\(l̂ \+ v̂\) = \(/);
});
