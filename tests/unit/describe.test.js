// The picture described: what src/reference/describe.js claims from its small picture, checked against
// the reference renderer's own pictures at 256×256, drawn here with the lighting cut down to what a
// claim is about: the highlight's stated cell holds the brightest specular pixel (within a ninth of the
// picture), the stated dark side's far end is where l̂·n̂ ≤ 0 for every light, for every preset and for
// seeded random scenes.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { PRESETS, presetState } from '../../src/scene/presets.js';
import { buildScene } from '../../src/scene/scene.js';
import { validate } from '../../src/scene/state.js';
import { renderReference } from '../../src/reference/rasterizer.js';
import {
  DARK_NONE, FAR_END, HIGHLIGHT_NONE, HIGHLIGHT_SPOT, describePicture, gridPlace, shapeFacts, sideDirection, sideOf,
} from '../../src/reference/describe.js';
import { randomState } from '../support/random-state.js';

const SIZE = 256;
const SEEDS = Number(process.env.DESCRIBE_STATES ?? 40);
const FIRST_SEED = Number(process.env.DESCRIBE_SEED ?? 1);

/** Rows and columns of the 3×3 grid, as the claims name its cells. */
const CELLS = {
  'upper-left': [0, 0], top: [0, 1], 'upper-right': [0, 2],
  left: [1, 0], center: [1, 1], right: [1, 2],
  'lower-left': [2, 0], bottom: [2, 1], 'lower-right': [2, 2],
};

/**
 * The states each view of a state draws at SIZE × SIZE, as single views: the state itself, or its two
 * halves at their own viewports.
 */
function views(state) {
  const scene = buildScene(state, [SIZE, SIZE]);
  return scene.halves ? scene.halves.map((half) => half.scene.viewport) : [scene.viewport];
}

/** The picture of `patch` over the state, at SIZE, as drawn: for a split, the half's part of it. */
function drawn(state, patch, half) {
  const { state: cut } = validate(patch, state);
  const image = renderReference(buildScene(cut, [SIZE, SIZE]));
  if (half === null) return { ...image, offset: 0, viewWidth: image.width };
  const left = Math.floor(SIZE / 2);
  return { ...image, offset: half === 0 ? 0 : left, viewWidth: half === 0 ? left : SIZE - left };
}

/** The pixels of one view (x within the view), with their r + g + b and coverage. */
function pixelsOf(image) {
  const out = [];
  for (let y = 0; y < image.height; y++) {
    for (let x = 0; x < image.viewWidth; x++) {
      const i = y * image.width + x + image.offset;
      if (!image.coverage[i]) continue;
      out.push({ x, y, sum: image.rgba[4 * i] + image.rgba[4 * i + 1] + image.rgba[4 * i + 2] });
    }
  }
  return out;
}

/** The specular term alone, the other terms off (the background stays out: coverage says what is object). */
const SPECULAR_ONLY = { terms: { ambient: false, diffuse: false } };

/**
 * Only l̂·n̂ lit: every light that adds diffuse light in the state made white, the others off, a white
 * material, no ambient, no specular, shaded per fragment in the lit view, so a pixel is black exactly
 * where l̂·n̂ ≤ 0 for every such light (or below half a level of 255).
 */
function facingOnly(state) {
  const adds = (light) => light.enabled && state.terms.diffuse && light.diffuse.some((c, k) => c * state.material.diffuse[k] > 0);
  return {
    terms: { ambient: false, diffuse: true, specular: false },
    globalAmbient: [0, 0, 0],
    shading: 'fragment',
    material: { diffuse: [1, 1, 1] },
    lights: state.lights.map((light) => ({ enabled: adds(light), diffuse: [1, 1, 1], ambient: [0, 0, 0] })),
    view: { output: 'shaded' },
  };
}

/** Whether pixel (x, y) of a w × h view lies in the cell, or within a ninth of the view of it. */
function nearCell(place, x, y, w, h) {
  const [row, col] = CELLS[place];
  const dx = Math.max(col * w / 3 - x, x - (col + 1) * w / 3, 0);
  const dy = Math.max(row * h / 3 - y, y - (row + 1) * h / 3, 0);
  return dx <= w / 9 && dy <= h / 9;
}

/** The claims about one view, checked at SIZE. @param {number|null} half */
function checkView(name, state, picture, half) {
  if (!picture.visible || picture.output !== 'shaded') return;
  const where = `${name}${half === null ? '' : ` (${half ? 'right' : 'left'} half)`}`;

  const specular = drawn(state, SPECULAR_ONLY, half);
  const lit = pixelsOf(specular);
  const peak = Math.max(0, ...lit.map((p) => p.sum));
  const { highlight } = picture;
  if (highlight.size === 'none') {
    // The small picture can fall between a sharp highlight's brightest pixels: three times its threshold.
    assert.ok(peak <= 3 * HIGHLIGHT_NONE * 255, `${where}: no highlight was stated, but the brightest specular pixel is ${peak} / 765`);
  } else {
    const brightest = lit.filter((p) => p.sum >= peak - 3);
    const places = [highlight.place, ...highlight.others];
    assert.ok(brightest.some((p) => places.some((place) => nearCell(place, p.x, p.y, specular.viewWidth, specular.height))),
      `${where}: the highlights were stated at ${places.join(', ')}, but its brightest pixels are at ${JSON.stringify(brightest.slice(0, 4).map((p) => [p.x, p.y]))}`
      + ` (${brightest.map((p) => gridPlace(p.x, p.y, specular.viewWidth, specular.height)).filter((v, i, a) => a.indexOf(v) === i).join(', ')})`);
    const share = lit.filter((p) => p.sum >= 0.5 * peak).length / lit.length;
    if (highlight.size === 'spot') assert.ok(share < 2 * HIGHLIGHT_SPOT, `${where}: a spot was stated, but ${share} of the object is half as bright as its peak`);
    else assert.ok(share > HIGHLIGHT_SPOT / 2, `${where}: a sheen was stated, but only ${share} of the object is half as bright as its peak`);
  }

  const { light } = picture;
  if (light.kind === 'flat') return;
  const facing = drawn(state, facingOnly(state), half);
  const object = pixelsOf(facing);
  const darkShare = object.filter((p) => p.sum === 0).length / object.length;
  if (light.dark === 'none') assert.ok(darkShare < 2 * DARK_NONE, `${where}: no dark side was stated, but ${darkShare} of the object faces away`);
  if (light.dark === 'all') assert.ok(darkShare > 1 - 2 * DARK_NONE, `${where}: all dark was stated, but only ${darkShare} faces away`);
  if (light.dark !== 'side') return;
  const cx = object.reduce((s, p) => s + p.x, 0) / object.length;
  const cy = object.reduce((s, p) => s + p.y, 0) / object.length;
  const [ux, uy] = sideDirection(light.darkPlace);
  const far = object.map((p) => ({ ...p, along: (p.x - cx) * ux + (p.y - cy) * uy })).sort((a, b) => b.along - a.along)
    .slice(0, Math.max(1, Math.round(Math.min(FAR_END, darkShare / 2) * object.length)));
  const farDark = far.filter((p) => p.sum === 0).length / far.length;
  assert.ok(farDark >= 0.5, `${where}: the ${light.darkPlace} was stated dark, but only ${farDark} of its far end faces away from the lights`);
}

/** @param {string} name @param {import('../../src/scene/state.js').State} state */
function checkState(name, state) {
  const facts = describePicture(state);
  if (facts.picture) checkView(name, state, facts.picture, null);
  facts.halves.forEach(({ picture }, i) => checkView(name, state, picture, i));
  return facts;
}

for (const name of Object.keys(PRESETS)) {
  test(`preset ${name}: the description's highlight and dark side are where the reference renderer has them`, () => {
    const state = presetState(name);
    const facts = checkState(name, state);
    assert.equal(facts.halves.length, state.view.split === 'none' ? 0 : 2);
    assert.equal(views(state).length, state.view.split === 'none' ? 1 : 2);
  });
}

test('seeded random scenes: the description\'s highlight and dark side are where the reference renderer has them', () => {
  const failures = [];
  for (let seed = FIRST_SEED; seed < FIRST_SEED + SEEDS; seed++) {
    try { checkState(`seed ${seed}`, randomState(seed)); } catch (error) { failures.push(error.message); }
  }
  assert.deepEqual(failures, []);
});

test('the lecture\'s sphere is lit from the upper right, dark at the lower left, with a small spot in the middle', () => {
  const { picture } = describePicture(presetState('lecture'));
  assert.equal(picture.light.lit, 'upper-right');
  assert.equal(picture.light.darkPlace, 'lower-left');
  assert.equal(picture.highlight.size, 'spot');
  assert.equal(picture.highlight.place, 'center');
  assert.equal(picture.highlight.side, 'upper-right');
});

test('a light moved to the upper left turns the lit and the dark side; the sphere moved there takes its highlight', () => {
  const moved = describePicture(validate({ lights: [{ position: [-3, 3, 2] }] }, presetState('lecture')).state).picture;
  assert.equal(moved.light.lit, 'upper-left');
  assert.equal(moved.light.darkPlace, 'lower-right');
  const away = describePicture(validate({ transform: { translate: [-1.2, 1.2, 0] } }, presetState('lecture')).state).picture;
  assert.equal(away.objectPlace, 'upper-left');
  assert.equal(away.highlight.place, 'upper-left');
});

test('shininess 1 spreads the highlight into a sheen; specular off leaves none', () => {
  const dull = validate({ material: { shininess: 1 } }, presetState('lecture')).state;
  assert.equal(describePicture(dull).picture.highlight.size, 'sheen');
  const off = validate({ terms: { specular: false } }, presetState('lecture')).state;
  assert.equal(describePicture(off).picture.highlight.size, 'none');
});

test('the placement: turned, stretched, squashed, mirrored and flattened read off the transform', () => {
  const stretch = shapeFacts(presetState('non-uniform-scale'));
  assert.deepEqual(stretch.turns, [{ axis: 'z', degrees: 30 }]);
  assert.deepEqual(stretch.stretched, [{ axis: 'x', factor: 1.5 }]);
  assert.deepEqual(stretch.squashed, [{ axis: 'y', factor: 0.6 }]);
  assert.equal(stretch.mirrored, false);
  assert.equal(shapeFacts(presetState('mirrored')).mirrored, true);
  assert.deepEqual(shapeFacts(presetState('flattened')).flattened, ['z']);
  assert.equal(shapeFacts(presetState('uniform-scale')).uniform, 0.6);
  assert.equal(shapeFacts(presetState('uniform-scale')).stretched.length, 0);
});

test('nothing in sight: a scale of 0 on every axis is described as not visible', () => {
  const { state } = validate({ transform: { scale: [0, 0, 0] } });
  assert.equal(describePicture(state).picture.visible, false);
});

test('sides and cells: directions in picture coordinates (y down) name the side a student reads', () => {
  assert.equal(sideOf(1, -1), 'upper-right');
  assert.equal(sideOf(-1, 1), 'lower-left');
  assert.equal(sideOf(0, 1), 'bottom');
  assert.equal(gridPlace(0, 0, 48, 48), 'upper-left');
  assert.equal(gridPlace(47, 24, 48, 48), 'right');
  assert.deepEqual(sideDirection('top').map(Math.round), [0, -1]);
});
