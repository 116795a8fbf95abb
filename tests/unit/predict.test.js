import { test } from 'node:test';
import assert from 'node:assert/strict';
import { brightest } from '../support/pixels.js';
import { PREDICTIONS, predictionOf } from '../../src/practice/predictions.js';
import { answerText, choiceQuestion, highlightQuestion, judge } from '../../src/practice/predict.js';
import { renderPicture } from '../../src/practice/pictures.js';
import { KINDS } from '../../src/practice/kinds.js';
import { PRACTICE_STEPS } from '../../src/practice/link.js';
import { presetState } from '../../src/scene/presets.js';
import { SceneBuilder } from '../../src/scene/scene.js';
import { halfStates, splitLabels } from '../../src/scene/split.js';
import { validate } from '../../src/scene/state.js';
import { STEPS } from '../../src/scene/tour.js';
import { renderReference } from '../../src/reference/rasterizer.js';

// The tour's predictions are Practice exercises built from the step's own scene and judged by the kinds'
// own check(). Where the right answer is, is found here from the reference renderer's pictures of the
// step (the brightest pixel of the specular term alone), not from the code that builds the question.

const point = (x, y) => ({ type: 'point', x, y });
const choice = (id) => ({ type: 'choice', id });
const distance = (a, b) => Math.hypot(a.x - b.x, a.y - b.y);

/** The step's state with only some terms on, drawn by the reference renderer at a viewport. */
function drawnWith(state, terms, viewport) {
  const { state: only } = validate({ terms }, state);
  return renderReference(new SceneBuilder().build(only, viewport));
}

test('the tour\'s predict steps are the steps with a prediction, each judged by a Practice kind', () => {
  const asking = STEPS.filter((s) => s.activity === 'predict').map((s) => s.preset);
  assert.deepEqual(asking.sort(), Object.keys(PREDICTIONS).sort());
  for (const preset of asking) assert.ok(KINDS.some((k) => k.id === predictionOf(preset).kind), `${preset}'s kind is one of Practice's`);
  assert.equal(predictionOf('lecture'), null);
  assert.equal(predictionOf('__proto__'), null);
});

test('every Practice kind links back to a step of the tour', () => {
  for (const kind of KINDS) assert.ok(STEPS.some((s) => s.preset === PRACTICE_STEPS[kind.id]), `${kind.id} → ${PRACTICE_STEPS[kind.id]}`);
  for (const preset of Object.keys(PREDICTIONS)) assert.ok(PRACTICE_STEPS[predictionOf(preset).kind], `${preset}'s kind has a step`);
});

test('a look draws the state differently without changing it, and what it draws is a valid state', () => {
  for (const [preset, prediction] of Object.entries(PREDICTIONS)) {
    if (!prediction.look) continue;
    const state = presetState(preset);
    const before = structuredClone(state);
    const drawn = prediction.look(state);
    assert.deepEqual(state, before, `${preset}: the state is not edited`);
    assert.notDeepEqual(drawn, state, `${preset}: the picture before the reveal differs`);
    assert.deepEqual(validate(drawn, drawn).messages, [], `${preset}: the look is a valid state`);
  }
  assert.equal(PREDICTIONS['high-shininess'].look(presetState('high-shininess')).terms.specular, false, 'the highlight step hides the highlight');
  assert.deepEqual(PREDICTIONS.mirrored.look(presetState('mirrored')).transform.scale, [1, 1, 1], 'the mirror step shows the F unmirrored');
  assert.equal(PREDICTIONS['per-vertex'].look(presetState('per-vertex')).view.split, 'none', 'the per-vertex step shows one sphere');
  assert.ok(!PREDICTIONS['naive-normals'].labels.some((l) => splitLabels(presetState('naive-normals')).includes(l)), 'the neutral labels name neither matrix');
});

for (const viewport of [[160, 160], [200, 150], [150, 220]]) {
  test(`the highlight question at ${viewport.join('×')}: the specular term's brightest pixel is right, the diffuse maximum and the mirror image are the named mistakes`, () => {
    const state = presetState('high-shininess');
    const exercise = highlightQuestion(state, viewport);
    assert.equal(exercise.kind, 'highlight');
    const specular = brightest(drawnWith(state, { ambient: false, diffuse: false, specular: true }, viewport));
    const diffuse = brightest(drawnWith(state, { ambient: false, diffuse: true, specular: false }, viewport));
    const right = judge(exercise, point(specular.x, specular.y));
    assert.equal(right.right, true, right.message);
    const wrong = judge(exercise, point(diffuse.x, diffuse.y));
    assert.equal(wrong.right, false);
    assert.match(wrong.message, /diffuse maximum/);
    // The highlight's mirror image through the disc's centre (the disc's centre: the picture's, the camera looks at the sphere).
    const mirror = point(viewport[0] - specular.x, viewport[1] - specular.y);
    assert.match(judge(exercise, mirror).message, /mirror image/);
    assert.match(judge(exercise, point(1, 1)).message, /off the sphere/);
    assert.ok(judge(exercise, point(NaN, 3)).errors.length > 0, 'a missing point is not counted as a try');
    assert.ok(distance(exercise.key.max, specular) < 2, `the answer's words name the point: ${answerText(exercise)}`);
    assert.match(answerText(exercise), new RegExp(`\\(${Math.round(exercise.key.max.x)}, ${Math.round(exercise.key.max.y)}\\)`));
  });
}

test('the highlight question follows the picture: a light moved moves the answer', () => {
  const { state } = validate({ lights: [{ position: [-2, -1, 3] }] }, presetState('high-shininess'));
  const exercise = highlightQuestion(state, [160, 160]);
  const specular = brightest(drawnWith(state, { ambient: false, diffuse: false, specular: true }, [160, 160]));
  assert.ok(specular.x < 80 && specular.y > 80, 'the light is lower left');
  assert.equal(judge(exercise, point(specular.x, specular.y)).right, true);
});

test('the highlight question says so for a scene that is not the step\'s sphere', () => {
  for (const patch of [{ mesh: { kind: 'torus' } }, { transform: { scale: [1.5, 1, 1] } }, { transform: { translate: [1, 0, 0] } }]) {
    const { state } = validate(patch, presetState('high-shininess'));
    const built = highlightQuestion(state, [160, 160]);
    assert.ok('errors' in built && /Reset this step/.test(built.errors[0]), JSON.stringify(patch));
  }
});

test('which half of the split view is lit wrongly: the half drawn with M, by the split\'s own labels', () => {
  const state = presetState('naive-normals');
  const exercise = choiceQuestion('naive-normals');
  assert.equal(exercise.kind, 'which-picture');
  const naiveSide = splitLabels(state)[0] === 'M (naive)' ? 'left' : 'right';
  const otherSide = naiveSide === 'left' ? 'right' : 'left';
  assert.deepEqual(exercise.form.options.map((o) => o.picture.state), halfStates(state), 'the halves are the split\'s');
  const right = judge(exercise, choice(naiveSide));
  assert.equal(right.right, true, right.message);
  assert.match(right.message, /with M itself/);
  const wrong = judge(exercise, choice(otherSide));
  assert.equal(wrong.right, false);
  assert.match(wrong.message, new RegExp(`^Not the ${otherSide} half: .*N = \\(M⁻¹\\)ᵀ`));
  assert.ok(judge(exercise, choice('')).errors.length > 0);
});

test('the mirrored F: the step\'s own picture is right, normals turned inward and left in object space are the named mistakes', () => {
  const state = presetState('mirrored');
  const exercise = choiceQuestion('mirrored');
  const size = exercise.form.options[0].picture.size;
  const own = renderReference(new SceneBuilder().build(state, [size, size]));
  const by = Object.fromEntries(exercise.form.options.map((o) => [o.id, o]));
  const same = Object.keys(by).filter((id) => Buffer.from(renderPicture(by[id].picture).rgba).equals(Buffer.from(own.rgba)));
  assert.equal(same.length, 1, 'one picture is the step\'s own');
  assert.equal(judge(exercise, choice(same[0])).right, true);
  const words = { unsigned: /inward/, object: /object's normals/ };
  for (const option of exercise.form.options) {
    if (option.id === same[0]) continue;
    const verdict = judge(exercise, choice(option.id));
    assert.equal(verdict.right, false);
    assert.match(verdict.message, words[option.picture.normals], `${option.label}: ${verdict.message}`);
  }
});

test('the per-vertex sphere: the split\'s per-vertex half is right, per fragment and no highlight are the named mistakes', () => {
  const state = presetState('per-vertex');
  const exercise = choiceQuestion('per-vertex');
  const [, vertexHalf] = halfStates(state);
  assert.equal(splitLabels(state)[1], 'per vertex (Gouraud)');
  const size = exercise.form.options[0].picture.size;
  const own = renderReference(new SceneBuilder().build(vertexHalf, [size, size]));
  const same = exercise.form.options.filter((o) => Buffer.from(renderPicture(o.picture).rgba).equals(Buffer.from(own.rgba)));
  assert.equal(same.length, 1, 'one picture is the per-vertex half');
  assert.equal(judge(exercise, choice(same[0].id)).right, true);
  const messages = exercise.form.options.filter((o) => o !== same[0]).map((o) => judge(exercise, choice(o.id)));
  assert.ok(messages.every((v) => !v.right));
  assert.ok(messages.some((v) => /per fragment/.test(v.message)) && messages.some((v) => /no highlight/.test(v.message)), messages.map((v) => v.message).join(' | '));
});
