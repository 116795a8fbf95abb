// The derivation in stages (the tour step derivation-stages, src/ui/stages.js): the picture after each
// factor of M = R1·S·R2 against the float64 reference renderer's of the same stage; the stages stepped by
// their buttons and by the tour's keys (a clicker's Page Down builds them, then moves on); a stage is no
// edit (the step unchanged, no undo step, no URL write); axe clean at a middle stage; the buttons fit a
// phone and presentation mode.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { presetState } from '../../src/scene/presets.js';
import { validate } from '../../src/scene/state.js';
import { buildScene } from '../../src/scene/scene.js';
import { STEPS } from '../../src/scene/tour.js';
import { axeScan } from './axe.js';
import { openPage, readCanvasPixels, startSession } from './harness.js';
import { compareImage, describeResult, openTarget } from './oracle.js';

const STEP = 'derivation-stages';
const AT = STEPS.findIndex((s) => s.preset === STEP) + 1; // 1-based, as the counter says
const OF = `of ${STEPS.length}`;

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

const settled = (page) => page.evaluate(() => window.demo.settled());
/** The stage shown (0-based): the pressed stage button's, or null without the stages. */
const stageShown = (page) => page.evaluate(() => {
  const pressed = document.querySelectorAll('#step-activity:not([hidden]) .stage-button[aria-pressed="true"]');
  return pressed.length === 1 ? Number(/** @type {HTMLElement} */ (pressed[0]).dataset.stage) : null;
});
const counter = (page) => page.$eval('#step-counter', (el) => el.textContent);
const stageText = (page) => page.$eval('#stage-text', (el) => el.textContent);
/** Waits for the tour to show stage k of the step, drawn. */
async function atStage(page, k) {
  await page.waitForFunction((n) => document.querySelector(`.stage-button[data-stage="${n}"]`)?.getAttribute('aria-pressed') === 'true', {}, k);
  await settled(page);
}
/** Waits for the tour to show step n (1-based), drawn. */
async function atStep(page, n) {
  await page.waitForFunction((k) => document.getElementById('step-counter').textContent.startsWith(`Step ${k} of`), {}, n);
  await settled(page);
}

/**
 * The state each stage draws, written out here: stage 0 no factor, 1 the preRotate sliders (R2), 2 and
 * the scale (S·R2), 3 the whole transform.
 */
function stageState(state, k) {
  const { transform } = state;
  const patch = [
    { rotate: [0, 0, 0], scale: [1, 1, 1], preRotate: [0, 0, 0] },
    { rotate: [0, 0, 0], scale: [1, 1, 1] },
    { rotate: [0, 0, 0] },
    {},
  ][k];
  const { state: staged, messages } = validate({ transform: { ...transform, ...patch } }, state);
  assert.deepEqual(messages, []);
  return staged;
}

test('the picture after each factor of M = R1·S·R2 is the float64 reference renderer\'s of that stage, and the state stays the step\'s', async () => {
  const target = await openTarget(session.browser, session.url, 512);
  const { page } = target;
  try {
    await page.select('#preset', STEP);
    await atStep(page, AT);
    assert.equal(await stageShown(page), 0, 'the step starts from the object as modelled');
    // The line overlays are not part of the reference picture (tests/browser/lines.test.js covers them);
    // turning them off is an edit of the step, which keeps its stage.
    await page.evaluate(() => window.demo.set({ view: { normals: false } }));
    await settled(page);
    assert.equal(await stageShown(page), 0, 'an edit keeps the stage');
    const state = await page.evaluate(() => window.demo.get());
    assert.deepEqual(state, { ...presetState(STEP), view: { ...presetState(STEP).view, normals: false } });
    const drawn = [];
    for (const k of [0, 1, 2, 3]) {
      await page.click(`.stage-button[data-stage="${k}"]`);
      await atStage(page, k);
      const scene = await page.evaluate(() => window.demo.scene());
      const expected = buildScene(stageState(state, k), scene.viewport);
      assert.deepEqual(scene.objects[0].modelView, expected.objects[0].modelView, `stage ${k}: MV is V·T·(the factors so far)`);
      assert.deepEqual(scene.objects[0].normalMatrix, expected.objects[0].normalMatrix, `stage ${k}: N from that MV`);
      const pixels = (await readCanvasPixels(page)).data;
      const result = compareImage(pixels, expected, { subpixelBits: target.subpixelBits, name: `stages-${k}` });
      assert.ok(result.ok, `stage ${k}: ${describeResult(result)}`);
      assert.deepEqual(await page.evaluate(() => window.demo.get()), state, `stage ${k}: the state is not the stage`);
      drawn.push(Buffer.from(pixels).toString('base64'));
    }
    assert.equal(new Set(drawn).size, 4, 'each stage is a picture of its own');
    assert.deepEqual(target.errors, []);
  } finally {
    await page.close();
  }
});

test('Page Down builds the stages, then moves on; Page Up takes them back: never an edit, an undo step or a URL write', async () => {
  const before = STEPS[AT - 2].preset;
  const { page, errors } = await openPage(session.browser, `${session.url}#preset=${before}`);
  try {
    await page.keyboard.press('ArrowRight');
    await atStep(page, AT);
    assert.equal(await stageShown(page), 0);
    assert.equal(await counter(page), `Step ${AT} ${OF}`);
    // The step's own link, written once; from here every URL write is counted.
    await page.waitForFunction((name) => location.hash === `#v=3&preset=${name}`, {}, STEP);
    await page.evaluate(() => {
      window.__writes = [];
      const replace = history.replaceState;
      history.replaceState = function (...args) { window.__writes.push(String(args[2])); return replace.apply(this, args); };
    });
    const undoBefore = await page.$eval('#undo', (el) => el.disabled);
    for (const k of [1, 2, 3]) {
      await page.keyboard.press('PageDown');
      await atStage(page, k);
      assert.equal(await counter(page), `Step ${AT} ${OF}`, `stage ${k}: the step, unchanged`);
      assert.match(await stageText(page), new RegExp(`^Stage ${k + 1} of 4: M = ${['', 'R2', 'S·R2', 'R1·S·R2'][k]}`));
    }
    for (const k of [2, 1]) {
      await page.keyboard.press('PageUp');
      await atStage(page, k);
      assert.equal(await counter(page), `Step ${AT} ${OF}`);
    }
    await page.keyboard.press('ArrowLeft');
    await atStage(page, 0);
    await page.keyboard.press('ArrowRight');
    await atStage(page, 1);
    assert.deepEqual(await page.evaluate(() => window.demo.get()), presetState(STEP), 'the state is the step\'s');
    assert.equal(await page.$eval('#undo', (el) => el.disabled), undoBefore, 'no undo step');
    // A write still due would happen now, as when the page is left.
    await page.evaluate(() => window.dispatchEvent(new Event('pagehide')));
    assert.deepEqual(await page.evaluate(() => window.__writes), [], 'no URL write');
    assert.equal(await page.evaluate(() => location.hash), `#v=3&preset=${STEP}`);
    // One undo goes back to the step before: the stages added no step to undo.
    await page.keyboard.down('Control');
    await page.keyboard.press('z');
    await page.keyboard.up('Control');
    await atStep(page, AT - 1);
    assert.equal(await stageShown(page), null, 'the stages leave with their step');
    assert.deepEqual((await page.evaluate(() => window.demo.scene())).objects[0].modelView,
      buildScene(presetState(before), [1, 1]).objects[0].modelView, 'the step before draws its own M');
    await page.keyboard.press('PageDown');
    await atStep(page, AT);
    assert.equal(await stageShown(page), 0, 'entered again, the stages start again');
    for (const k of [1, 2, 3]) {
      await page.keyboard.press('PageDown');
      await atStage(page, k);
    }
    await page.keyboard.press('PageDown');
    await atStep(page, AT + 1);
    assert.equal(await stageShown(page), null);
    // The next step asks first (a prediction step): it draws its F before the mirror, the scale's x
    // made positive, and no stage of the derivation.
    assert.equal(STEPS[AT].preset, 'mirrored', 'the step after the derivation');
    const next = presetState(STEPS[AT].preset);
    const unmirrored = validate({ transform: { scale: next.transform.scale.map(Math.abs) } }, next).state;
    assert.deepEqual((await page.evaluate(() => window.demo.scene())).objects[0].modelView,
      buildScene(unmirrored, [1, 1]).objects[0].modelView, 'the next step draws its own M, not a stage of it');
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

test('Next into the step draws its first stage in the step\'s first frame: no frame of the whole M before it', async () => {
  const before = STEPS[AT - 2].preset;
  const { page, errors } = await openPage(session.browser, `${session.url}#preset=${before}`);
  try {
    await settled(page);
    // Every frame's M, as the frame drew it: the look must be in place before the step's first frame.
    const frames = await page.evaluate(() => window.demo.stats().frames);
    await page.click('#tour-next');
    await atStep(page, AT);
    await atStage(page, 0);
    const drawn = (await page.evaluate(() => window.demo.stats().frames)) - frames;
    const scene = await page.evaluate(() => window.demo.scene());
    assert.deepEqual(scene.objects[0].modelView, buildScene(stageState(presetState(STEP), 0), scene.viewport).objects[0].modelView, 'stage 1 drawn');
    assert.equal(drawn, 1, 'one frame: the step\'s first stage, with none of the whole M before it');
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

test('the stage buttons, Previous and Next stage; an edit keeps the stage and its words follow; Reset starts again; the matrices panel says the stage', async () => {
  const { page, errors } = await openPage(session.browser, `${session.url}#preset=${STEP}`);
  try {
    await atStage(page, 0);
    const state = () => page.evaluate(() => window.demo.get());
    assert.equal(await page.$eval('#stage-text', (el) => el.getAttribute('aria-live')), 'polite');
    assert.equal(await page.$eval('#stage-previous', (el) => el.disabled), true, 'no stage before the first');
    await page.click('#stage-next');
    await atStage(page, 1);
    assert.equal(await page.$eval('#stage-previous', (el) => el.disabled), false);
    // The panel's tables show this stage's factors; its note says why S is the identity there.
    await page.waitForFunction(() => document.getElementById('matrices-stage').textContent.startsWith('Stage 2 of 4'));
    assert.equal(await page.$eval('#matrices-stage', (el) => el.hidden), false);
    const S = await page.$eval('#matrices table[aria-label="S"]', (el) => Array.from(el.querySelectorAll('tbody td'), (td) => Number(td.textContent)));
    assert.deepEqual(S, [1, 0, 0, 0, 1, 0, 0, 0, 1], 'S is not applied yet');
    await page.click('.stage-button[data-stage="3"]');
    await atStage(page, 3);
    assert.equal(await page.$eval('#stage-next', (el) => el.disabled), true, 'no stage after the last');
    assert.equal(await page.$eval('#matrices-stage', (el) => el.hidden), true, 'the last stage is the whole M: nothing to explain');
    await page.click('#stage-previous');
    await atStage(page, 2);
    // The buttons by keyboard: Enter on the focused button, Space on a stage's own.
    await page.focus('#stage-previous');
    await page.keyboard.press('Enter');
    await atStage(page, 1);
    await page.focus('.stage-button[data-stage="2"]');
    await page.keyboard.press('Space');
    await atStage(page, 2);
    assert.match(await stageText(page), /S = diag\(1, 0\.45, 0\.7\)/);

    await page.evaluate(() => window.demo.set({ transform: { scale: [1, 0.5, 0.7] } }));
    await settled(page);
    assert.equal(await stageShown(page), 2, 'the edit keeps the stage');
    assert.match(await counter(page), /\(changed\)/);
    assert.match(await stageText(page), /S = diag\(1, 0\.5, 0\.7\).*S⁻¹ = diag\(1, 2, 1\.43\)/, 'the words follow the sliders');
    assert.equal((await page.evaluate(() => window.demo.scene())).objects[0].modelView[5].toFixed(3),
      (0.5 * Math.cos((40 * Math.PI) / 180)).toFixed(3), 'the picture draws the edited S at this stage');
    // A scale of 0: S⁻¹ does not exist, and the words say what the page does instead.
    await page.evaluate(() => window.demo.set({ transform: { scale: [1, 0.5, 0] } }));
    await settled(page);
    assert.match(await stageText(page), /S⁻¹ does not exist.*cofactor/);
    assert.doesNotMatch(await page.evaluate(() => document.body.innerText), /\b(NaN|undefined|null|Infinity)\b/);

    await page.click('#tour-reset');
    await atStep(page, AT);
    await atStage(page, 0);
    assert.deepEqual(await state(), presetState(STEP));
    assert.equal(await counter(page), `Step ${AT} ${OF}`);
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

test('embedded, where there is no tour box to build them with, the step shows its whole M', async () => {
  const { page, errors } = await openPage(session.browser, `${session.url}?embed=matrices#preset=${STEP}`);
  try {
    await settled(page);
    const scene = await page.evaluate(() => window.demo.scene());
    assert.deepEqual(scene.objects[0].modelView, buildScene(presetState(STEP), scene.viewport).objects[0].modelView);
    assert.equal(await page.$$eval('.stage-button', (els) => els.filter((el) => el.checkVisibility()).length), 0, 'no stage buttons');
    assert.equal(await page.$eval('#matrices-stage', (el) => el.checkVisibility()), false, 'no stage note in the panel');
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

for (const scheme of /** @type {const} */ (['dark', 'light'])) {
  test(`axe finds no violations at a middle stage, ${scheme} theme`, async () => {
    const { page, errors } = await openPage(session.browser, `${session.url}#preset=${STEP}`, { scheme });
    try {
      await page.click('.stage-button[data-stage="2"]');
      await atStage(page, 2);
      await page.evaluate(() => { for (const d of document.querySelectorAll('details')) d.open = true; });
      await settled(page);
      const results = await axeScan(page, { rules: { 'target-size': { enabled: true } } });
      assert.deepEqual(results.violations.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`), []);
      assert.ok(results.passes.some((rule) => rule.id === 'color-contrast'), 'axe checked the colours\' contrast');
      assert.deepEqual(errors, []);
    } finally {
      await page.close();
    }
  });
}

for (const [width, height, query] of [[375, 667, ''], [1920, 1080, '?present'], [1366, 768, '?present'], [1024, 768, '?present']]) {
  test(`at ${width}×${height}${query} the stage buttons fit side by side in the tour's box at every stage${query ? ', with the matrices panel in the window' : ''}`, async () => {
    const { page, errors } = await openPage(session.browser, `${session.url}${query}#preset=${STEP}`, {
      before: (p) => p.setViewport({ width, height, deviceScaleFactor: 1 }),
    });
    try {
      for (const k of [0, 1, 2, 3]) {
        const where = `stage ${k}`;
        await page.click(`.stage-button[data-stage="${k}"]`);
        await atStage(page, k);
        const boxes = await page.evaluate(() => {
          const rect = (el) => el.getBoundingClientRect().toJSON();
          return {
            tour: rect(document.getElementById('tour')),
            panel: rect(document.getElementById('matrices-panel')),
            scrolled: [scrollX, scrollY],
            buttons: Array.from(document.querySelectorAll('.stage-button, .stage-step'), (el) => ({
              text: el.textContent, visible: el.checkVisibility(), box: rect(el),
              clipped: el.scrollWidth > el.clientWidth + 1 || el.scrollHeight > el.clientHeight + 1,
            })),
          };
        });
        const shown = boxes.buttons.filter((b) => b.visible);
        assert.ok(shown.length >= 4, `${where}: ${shown.length} buttons shown`);
        for (const b of shown) {
          assert.ok(b.box.left >= boxes.tour.left - 1 && b.box.right <= boxes.tour.right + 1, `${where}: "${b.text}" ${JSON.stringify(b.box)} inside the tour's box`);
          assert.ok(b.box.right <= width && b.box.width >= 24 && b.box.height >= 24, `${where}: "${b.text}" in the window, big enough to touch`);
          assert.equal(b.clipped, false, `${where}: "${b.text}" is not cut off`);
        }
        for (const [i, a] of shown.entries()) {
          for (const b of shown.slice(i + 1)) {
            const apart = a.box.right <= b.box.left + 0.5 || b.box.right <= a.box.left + 0.5 ||
              a.box.bottom <= b.box.top + 0.5 || b.box.bottom <= a.box.top + 0.5;
            assert.ok(apart, `${where}: "${a.text}" and "${b.text}" do not overlap`);
          }
        }
        if (query) {
          const rows = new Set(shown.filter((b) => b.text.match(/^(Object|R2|S·R2|R1·S·R2)/)).map((b) => Math.round(b.box.top)));
          assert.equal(rows.size, 1, `${where}: presenting, the four stages are one row`);
          // The step's panel beside the picture, whole, as tests/browser/rehearsal.test.js asks of every step.
          const { panel } = boxes;
          assert.ok(panel.top >= 0 && panel.bottom <= height + 1 && panel.right <= width + 1, `${where}: the matrices panel ${JSON.stringify(panel)} is in the window`);
          assert.deepEqual(boxes.scrolled, [0, 0], `${where}: the page does not scroll`);
        }
      }
      assert.deepEqual(errors, []);
    } finally {
      await page.close();
    }
  });
}
