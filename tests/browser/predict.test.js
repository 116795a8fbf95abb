// Predict, then reveal: each prediction step of the tour, entered through the tour, asks first with the
// picture drawn so as not to give the answer away; a wrong answer gets Practice's feedback and the
// picture stays hidden; a right one reveals it, and the revealed picture is the step's own reference
// image (tests/reference/<preset>.png). Reveal shows it without an answer; presenting, Page Down
// reveals once and then moves on. "Practise this" opens the kind in Practice, whose link goes back to
// the step. The state never changes: no "(changed)", no undo step. axe is clean at a question and after.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { PNG } from 'pngjs';
import { REFERENCE_DIR, compareWithReference, openPage, screenshotCanvas, startSession } from './harness.js';
import { axeScan } from './axe.js';
import { presetState } from '../../src/scene/presets.js';
import { STEPS } from '../../src/scene/tour.js';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

const SIZE = 512; // the presets' reference images' size
const at = (preset) => STEPS.findIndex((s) => s.preset === preset);

/**
 * Opens the page at the step beside `preset` and enters it through the tour (Previous from the step
 * after it, Next into the last step), then waits for the question.
 * @param {string} preset
 * @param {{query?: string, keys?: boolean, scheme?: 'dark'|'light'}} [how] keys: PageUp/PageDown, not the buttons
 */
async function enter(preset, { query = '', keys = false, scheme = 'dark' } = {}) {
  const i = at(preset);
  const from = i + 1 < STEPS.length ? i + 1 : i - 1;
  const opened = await openPage(session.browser, `${session.url}?size=${SIZE}${query}#preset=${STEPS[from].preset}`, { scheme });
  const { page } = opened;
  if (keys) {
    await page.evaluate(() => document.activeElement?.blur());
    await page.keyboard.press(from > i ? 'PageUp' : 'PageDown');
  } else {
    await page.click(from > i ? '#tour-previous' : '#tour-next');
  }
  await asked(page, i);
  return opened;
}

/** Waits for step i's question to be built and drawn. */
async function asked(page, i) {
  await page.waitForFunction((n) => document.getElementById('step-counter').textContent.startsWith(`Step ${n} `)
    && document.querySelector('.predict-area') && !document.querySelector('.predict-area').textContent.includes('Loading'), {}, i + 1);
  await page.evaluate(() => window.demo.settled());
}

/** What the box and the page show. */
const shown = (page) => page.evaluate(() => ({
  counter: document.getElementById('step-counter').textContent,
  veiled: document.getElementById('caption').classList.contains('predict-veiled'),
  hiddenCaption: document.getElementById('caption').getAttribute('aria-hidden'),
  feedback: document.querySelector('.predict-feedback')?.textContent ?? '',
  outcome: document.querySelector('.predict-feedback')?.className ?? '',
  answer: document.querySelector('.predict-answer')?.textContent ?? '',
  labels: Array.from(document.querySelectorAll('.split-label'), (el) => (el.closest('.split-labels').hidden ? null : el.textContent)),
  scene: window.demo.scene(),
  state: window.demo.get(),
}));

/**
 * The state is the step's preset, unchanged: no "(changed)", and the undo history is the tour's step
 * alone (one Undo goes back to the step the tour came from: the question added no undo step).
 */
function assertUnchanged(now, preset, where) {
  assert.doesNotMatch(now.counter, /changed/, `${where}: the step is unchanged`);
  assert.deepEqual(now.state, presetState(preset), `${where}: the state is the step's preset`);
}

/** One Undo goes back to the step the tour came from. */
async function assertOneUndoBack(page, from) {
  await page.click('#undo');
  await page.waitForFunction((n) => document.getElementById('step-counter').textContent.startsWith(`Step ${n} of`), {}, from + 1);
  assert.equal(await page.$eval('#undo', (b) => b.disabled), true, 'no undo step but the tour\'s');
}

/** Waits for the reveal (the caption unveiled, the answer written) and a settled frame. */
async function revealed(page) {
  await page.waitForFunction(() => !document.getElementById('caption').classList.contains('predict-veiled')
    && document.querySelector('.predict-answer')?.textContent !== '');
  await page.evaluate(() => window.demo.settled());
}

/** The revealed picture is the step's own reference picture. */
async function assertStepPicture(page, preset, where) {
  const result = compareWithReference(preset, await screenshotCanvas(page), { as: `predict-${preset}` });
  assert.ok(result.ok, `${where}: the revealed picture is ${preset}'s: ${result.report}`);
}

async function assertAxeClean(page, where) {
  const results = await axeScan(page);
  assert.equal(results.violations.length, 0, `${where}: ${results.violations.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`).join('; ')}`);
}

/** The centroid of the brightest pixels of a PNG (R + G + B), pixels from the top left. */
function brightest(png) {
  let best = -1, sx = 0, sy = 0, count = 0;
  for (let i = 0; i < png.width * png.height; i++) {
    const value = png.data[4 * i] + png.data[4 * i + 1] + png.data[4 * i + 2];
    if (value > best) { best = value; sx = 0; sy = 0; count = 0; }
    if (value === best) { sx += i % png.width; sy += Math.floor(i / png.width); count++; }
  }
  return [Math.round(sx / count), Math.round(sy / count)];
}

/** Moves the inspector's point to a pixel with the picture's arrow keys (Shift: 10 pixels). */
async function pointByKeys(page, [x, y]) {
  await page.focus('#view');
  await page.keyboard.press('Escape'); // no point: the next key puts it in the middle of the picture
  await page.keyboard.press('Enter');
  const [dx, dy] = [x - (SIZE >> 1), y - (SIZE >> 1)];
  for (const [d, plus, minus] of [[dx, 'ArrowRight', 'ArrowLeft'], [dy, 'ArrowDown', 'ArrowUp']]) {
    const key = d > 0 ? plus : minus;
    await page.keyboard.down('Shift');
    for (let k = 0; k < Math.floor(Math.abs(d) / 10); k++) await page.keyboard.press(key);
    await page.keyboard.up('Shift');
    for (let k = 0; k < Math.abs(d) % 10; k++) await page.keyboard.press(key);
  }
  await page.waitForFunction(([px, py]) => {
    const pixel = /** @type {any} */ (window.demo.inspected())?.pixel;
    return pixel && pixel[0] === px && pixel[1] === py;
  }, {}, [x, y]);
}

test('the highlight: asked on the picture without its specular term; the diffuse maximum is named, the highlight by keys is right and reveals the step\'s picture', async () => {
  const { page, errors } = await enter('high-shininess');
  try {
    let now = await shown(page);
    assert.equal(now.veiled, true, 'the caption is veiled');
    assert.equal(now.hiddenCaption, 'true', 'and hidden from screen readers');
    assert.equal(now.scene.terms.specular, false, 'the picture is drawn without its specular term');
    assertUnchanged(now, 'high-shininess', 'asked');
    await assertAxeClean(page, 'at the question');
    // The brightest point of the picture shown now, the diffuse maximum, is the common mistake.
    const diffuse = brightest(await screenshotCanvas(page));
    await page.mouse.click(...(await page.$eval('#view', (c, p) => {
      const r = c.getBoundingClientRect();
      return [r.left + p[0] + 0.5, r.top + p[1] + 0.5];
    }, diffuse)));
    await page.waitForFunction(() => window.demo.inspected());
    await page.click('.predict-check');
    await page.waitForFunction(() => document.querySelector('.predict-feedback').textContent !== '');
    now = await shown(page);
    assert.match(now.outcome, /wrong/);
    assert.match(now.feedback, /^✗ Not right\. .*diffuse maximum/);
    assert.equal(now.veiled, true, 'a wrong answer reveals nothing');
    assert.equal(now.scene.terms.specular, false);
    // The highlight of the step's own reference picture, reached with the arrow keys, checked by keyboard.
    const highlight = brightest(PNG.sync.read(readFileSync(path.join(REFERENCE_DIR, 'high-shininess.png'))));
    await pointByKeys(page, highlight);
    await page.focus('.predict-check');
    await page.keyboard.press('Enter');
    await revealed(page);
    now = await shown(page);
    assert.match(now.outcome, /right/);
    assert.match(now.feedback, /^✓ Right\. Your click is \d+ px from the maximum/);
    assert.equal(now.scene.terms.specular, true, 'the picture is the step\'s own');
    assert.match(now.answer, /brightest at \(\d+, \d+\)/);
    assertUnchanged(now, 'high-shininess', 'revealed');
    await assertAxeClean(page, 'after the reveal');
    await page.focus('#view');
    await page.keyboard.press('Escape'); // the inspector's marker and arrows off, to compare the picture
    await page.evaluate(() => window.demo.settled());
    await assertStepPicture(page, 'high-shininess', 'answered');
    // The answer's point, in the inspector: the specular term's brightest pixel.
    await page.click('.predict-inspect');
    await page.waitForFunction(() => window.demo.inspected());
    const inspected = (await page.evaluate(() => window.demo.inspected())).pixel;
    assert.ok(Math.hypot(inspected[0] - highlight[0], inspected[1] - highlight[1]) <= 3, `inspected ${inspected}, the brightest pixel ${highlight}`);
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

test('the naive half: the labels name neither matrix; the correct half is the named mistake, the half drawn with M is right', async () => {
  const { page, errors } = await enter('naive-normals');
  try {
    let now = await shown(page);
    assert.deepEqual(now.labels, ['one half', 'the other half'], 'the split labels do not give the answer away');
    assert.equal(now.veiled, true);
    await assertAxeClean(page, 'at the question');
    await page.click('.predict-half:first-child');
    await page.waitForFunction(() => document.querySelector('.predict-feedback').textContent !== '');
    now = await shown(page);
    assert.match(now.feedback, /^✗ Not right\. Not the left half: The left half transforms the normals with N = \(M⁻¹\)ᵀ/);
    assert.deepEqual(now.labels, ['one half', 'the other half'], 'still hidden after a wrong answer');
    await page.click('.predict-half:last-child');
    await revealed(page);
    now = await shown(page);
    assert.match(now.feedback, /^✓ Right\. The right half transforms the normals with M itself/);
    assert.deepEqual(now.labels, ['N = (M⁻¹)ᵀ', 'M (naive)'], 'the labels after the reveal');
    assertUnchanged(now, 'naive-normals', 'revealed');
    await assertStepPicture(page, 'naive-normals', 'answered');
    await assertAxeClean(page, 'after the reveal');
    await assertOneUndoBack(page, at('naive-normals') + 1);
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

test('the mirrored F: asked on the F before the mirror, with three pictures; normals turned inward are named, N\'s picture is right', async () => {
  const { page, errors } = await enter('mirrored', { scheme: 'light' });
  try {
    let now = await shown(page);
    assert.ok(now.scene.objects[0].frontFace > 0, 'the picture shows the F unmirrored');
    assert.equal(await page.$$eval('.predict .practice-choice canvas', (cs) => cs.length), 3, 'three pictures');
    await assertAxeClean(page, 'at the question, light theme');
    await page.click('#predict-choice-a');
    await page.click('.predict .practice-check');
    await page.waitForFunction(() => document.querySelector('.predict-feedback').textContent !== '');
    now = await shown(page);
    assert.match(now.feedback, /^✗ Not right\. Not A: .*inward/);
    assert.ok(now.scene.objects[0].frontFace > 0, 'still unmirrored after a wrong answer');
    // By keyboard: the radio group's arrow keys, then Enter submits the form.
    await page.focus('#predict-choice-a');
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('Enter');
    await revealed(page);
    now = await shown(page);
    assert.match(now.feedback, /^✓ Right\. B transforms the normals with N = \(M⁻¹\)ᵀ/);
    assert.ok(now.scene.objects[0].frontFace < 0, 'the picture is mirrored now');
    assertUnchanged(now, 'mirrored', 'revealed');
    await assertAxeClean(page, 'after the reveal, light theme');
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
  // The reference pictures are drawn in the dark theme.
  const { page: dark } = await enter('mirrored');
  try {
    await dark.click('.predict-reveal');
    await revealed(dark);
    await assertStepPicture(dark, 'mirrored', 'revealed');
  } finally {
    await dark.close();
  }
});

test('the per-vertex highlight: asked on the sphere per fragment; Reveal shows the split without an answer', async () => {
  const { page, errors } = await enter('per-vertex');
  try {
    let now = await shown(page);
    assert.equal(now.scene.view.split, 'none', 'one sphere before the reveal');
    assert.deepEqual(now.labels, [null, null], 'no labels over it');
    await page.click('#predict-choice-a');
    await page.click('.predict .practice-check');
    await page.waitForFunction(() => document.querySelector('.predict-feedback').textContent !== '');
    assert.match((await shown(page)).feedback, /^✗ Not right\. Not A: A is shaded per fragment/);
    await page.click('.predict-reveal');
    await revealed(page);
    now = await shown(page);
    assert.match(now.answer, /^The answer\. C is shaded per vertex/);
    assert.equal(await page.$eval('.predict-reveal', (b) => b.disabled), true);
    assert.deepEqual(now.labels, ['per fragment', 'per vertex (Gouraud)']);
    assertUnchanged(now, 'per-vertex', 'revealed');
    await assertStepPicture(page, 'per-vertex', 'revealed');
    // A right answer after the reveal still gets its feedback.
    await page.click('#predict-choice-c');
    await page.click('.predict .practice-check');
    await page.waitForFunction(() => document.querySelector('.predict-feedback').className.includes('right'));
    await assertOneUndoBack(page, at('per-vertex') - 1);
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

test('presenting: each prediction step shows "Reveal (→)"; Page Down reveals, the next Page Down moves on, Page Up is never taken', async () => {
  for (const step of STEPS.filter((s) => s.activity === 'predict')) {
    const i = at(step.preset);
    const { page, errors } = await enter(step.preset, { query: '&present', keys: true });
    try {
      assert.equal(await page.$eval('.predict-reveal', (b) => b.textContent), 'Reveal (→)');
      assert.ok(await page.$eval('.predict-reveal .present-only', (s) => s.checkVisibility()), `${step.preset}: the (→) is shown`);
      assert.ok(await page.$eval('.predict-how', (p) => p.textContent.includes('Next (→) reveals') && p.checkVisibility()));
      await page.keyboard.press('PageDown');
      await revealed(page);
      const now = await shown(page);
      assert.match(now.counter, new RegExp(`^Step ${i + 1} of`), `${step.preset}: the reveal stays on the step`);
      assertUnchanged(now, step.preset, `${step.preset} revealed`);
      // The step's own picture is drawn (presentation mode's larger labels keep it from the reference image).
      const own = presetState(step.preset);
      assert.deepEqual(now.scene.terms, own.terms, `${step.preset}: the terms drawn`);
      assert.equal(now.scene.view.split, own.view.split, `${step.preset}: the split drawn`);
      assert.equal(Math.sign(now.scene.objects[0].frontFace), Math.sign(own.transform.scale.reduce((a, b) => a * b)), `${step.preset}: the mirror drawn`);
      if (own.view.split === 'normal-matrix') assert.deepEqual(now.labels, ['N = (M⁻¹)ᵀ', 'M (naive)'], 'the labels shown');
      if (i + 1 < STEPS.length) {
        await page.keyboard.press('PageDown');
        await page.waitForFunction((n) => document.getElementById('step-counter').textContent.startsWith(`Step ${n} `), {}, i + 2);
        assert.equal(await page.evaluate(() => document.getElementById('caption').classList.contains('predict-veiled')), false, 'the next step\'s caption is not veiled');
      }
      assert.deepEqual(errors, []);
    } finally {
      await page.close();
    }
  }
  // axe at a question in presentation mode, and Page Up there goes back at once.
  const { page } = await enter('naive-normals', { query: '&present', keys: true });
  try {
    await assertAxeClean(page, 'presenting, at the question');
    await page.keyboard.press('PageUp');
    await page.waitForFunction((n) => document.getElementById('step-counter').textContent.startsWith(`Step ${n} `), {}, at('naive-normals'));
  } finally {
    await page.close();
  }
});

test('outside presentation mode Next moves on from a question, which the box says; a step opened by a link shows its picture and offers to ask', async () => {
  const { page, errors } = await enter('naive-normals');
  try {
    assert.ok(await page.$eval('.predict-how', (p) => p.textContent.includes('Next moves on')));
    await page.click('#tour-next');
    await page.waitForFunction((n) => document.getElementById('step-counter').textContent.startsWith(`Step ${n} `), {}, at('naive-normals') + 2);
    await page.evaluate(() => window.demo.settled());
    assert.equal((await shown(page)).veiled, false);
    // A link to the step: the picture at once, the offer to ask.
    await page.evaluate(() => { location.hash = '#preset=mirrored'; });
    await page.waitForFunction(() => document.querySelector('.predict-ask'));
    await page.evaluate(() => window.demo.settled());
    assert.equal((await shown(page)).veiled, false);
    assert.ok((await shown(page)).scene.objects[0].frontFace < 0, 'the mirrored picture');
    await page.click('.predict-ask');
    await asked(page, at('mirrored'));
    assert.ok((await shown(page)).scene.objects[0].frontFace > 0, 'asked: the F before the mirror');
    assertUnchanged(await shown(page), 'mirrored', 'asked from a link');
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

test('"Practise this" opens the step\'s kind in Practice, and Practice\'s link goes back to the step', async () => {
  for (const [preset, kind] of [['high-shininess', 'highlight'], ['naive-normals', 'which-picture']]) {
    const { page, errors } = await enter(preset);
    try {
      await page.click('.predict-practise');
      await page.waitForFunction(() => window.demo.practice.on());
      await page.evaluate(() => window.demo.practice.ready());
      assert.equal((await page.evaluate(() => window.demo.practice.exercise())).kind, kind);
      const back = await page.$eval('.practice-back', (a) => [a.textContent, a.getAttribute('href')]);
      assert.deepEqual(back, [`Back to the step: ${STEPS[at(preset)].title}`, `#preset=${preset}`]);
      await page.click('.practice-back');
      await page.waitForFunction((n) => !window.demo.practice.on() && document.getElementById('step-counter').textContent === `Step ${n} of ${document.getElementById('step-counter').textContent.split(' of ')[1]}`, {}, at(preset) + 1);
      await page.evaluate(() => window.demo.settled());
      assert.deepEqual(await page.evaluate(() => window.demo.get()), presetState(preset));
      assert.deepEqual(errors, []);
    } finally {
      await page.close();
    }
  }
});

test('on a 375×667 phone: the question, its pictures and Reveal fit the width, are big enough to touch, and axe is clean', async () => {
  const i = at('mirrored');
  const { page, errors } = await openPage(session.browser, `${session.url}#preset=${STEPS[i + 1].preset}`, {
    before: (p) => p.setViewport({ width: 375, height: 667, deviceScaleFactor: 2, isMobile: true, hasTouch: true }),
  });
  try {
    await page.tap('#tour-previous');
    await asked(page, i);
    const boxes = await page.evaluate(() => ({
      width: document.documentElement.scrollWidth,
      parts: Array.from(document.querySelectorAll('.predict-reveal, .predict-practise, .predict .practice-choice, .predict .practice-check'),
        (el) => [el.className, el.getBoundingClientRect().toJSON()]),
    }));
    assert.ok(boxes.width <= 375, `the page is ${boxes.width} px wide`);
    assert.equal(boxes.parts.length, 6, 'Reveal, Practise this, three pictures and Check');
    for (const [name, box] of boxes.parts) {
      assert.ok(box.left >= 0 && box.right <= 375, `${name} ${box.left}–${box.right} is inside the width`);
      assert.ok(box.height >= 24 && box.width >= 24, `${name} is ${box.width}×${box.height}, big enough to touch`);
    }
    const results = await axeScan(page, { rules: { 'target-size': { enabled: true } } });
    assert.equal(results.violations.length, 0, results.violations.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`).join('; '));
    await page.tap('.predict-reveal');
    await revealed(page);
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});
