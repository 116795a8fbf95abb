// The presenter view as an instructor uses it: the audience window in presentation mode at a projector's
// 1920×1080 and the presenter window (?presenter) at a laptop's 1366×768, two pages of one browser context
// (one origin's BroadcastChannel). The clicker in either window moves both, a slider in the presenter
// moves the audience's scene, either window closed and opened again resumes where the other is, and the
// audience shows only the picture, the caption and the step's panel while the presenter is open. Every
// wait is for a state (the step counter, demo.get(), a class); the messages are counted, never timed.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { axeScan } from './axe.js';
import { openPage, startSession } from './harness.js';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

/** Counts the messages the page posts on its BroadcastChannels, by type, before any script of the page runs. */
const countMessages = (page) => page.evaluateOnNewDocument(() => {
  const sent = {};
  Object.defineProperty(window, 'presenterSent', { value: sent });
  const post = BroadcastChannel.prototype.postMessage;
  BroadcastChannel.prototype.postMessage = function count(data) {
    sent[data?.type] = (sent[data?.type] ?? 0) + 1;
    return post.call(this, data);
  };
});

/** @param {number} width @param {number} height */
const sized = (width, height) => async (page) => {
  await page.setViewport({ width, height, deviceScaleFactor: 1 });
  await countMessages(page);
};

const AUDIENCE = '?present#preset=lecture';
const PRESENTER = '?presenter#preset=lecture';
/** The audience window at a projector's size, and the presenter window at a laptop's, in one context. */
const openAudience = (hash = AUDIENCE, options = {}) =>
  openPage(session.browser, session.url + hash, { before: sized(1920, 1080), ...options });
const openPresenter = (hash = PRESENTER, options = {}) =>
  openPage(session.browser, session.url + hash, { before: sized(1366, 768), ...options });

/** @param {import('puppeteer').Page} page @param {number} n 1-based */
const atStep = (page, n) => page.waitForFunction((n) => document.getElementById('step-counter')?.textContent.startsWith(`Step ${n} of`), {}, n);
const state = (page) => page.evaluate(() => window.demo.settled().then(() => window.demo.get()));
/** Waits until `page` shows the state `other` shows. */
async function sameState(page, other) {
  const expected = JSON.stringify(await state(other));
  await page.waitForFunction((s) => JSON.stringify(window.demo.get()) === s, {}, expected);
  assert.equal(JSON.stringify(await state(page)), expected);
}
const audienceMode = (page, on) => page.waitForFunction((on) => document.documentElement.classList.contains('audience') === on, {}, on);
/** Waits until the audience shows the audience layout and the presenter has heard the audience's answer. */
async function connected(audience, presenter) {
  await audienceMode(audience, true);
  await presenter.waitForFunction(() => document.getElementById('presenter-status')?.textContent.startsWith('The audience window follows'));
}
const sentStates = (page) => page.evaluate(() => window.presenterSent.state ?? 0);
/** Whether each selector's element is seen (display and visibility), in order. */
const seen = (page, selectors) => page.evaluate((list) => list.map((s) =>
  document.querySelector(s)?.checkVisibility({ visibilityProperty: true }) ?? null), selectors);
/** Presses a key with the focus on the page itself, as a clicker does. */
async function press(page, key) {
  await page.evaluate(() => /** @type {HTMLElement} */ (document.activeElement)?.blur());
  await page.keyboard.press(key);
}

test('the clicker in either window moves both, once each, and a slider in the presenter moves the audience', async () => {
  const audience = await openAudience();
  const presenter = await openPresenter();
  try {
    await connected(audience.page, presenter.page);
    await atStep(presenter.page, 1);
    const before = [await sentStates(audience.page), await sentStates(presenter.page)];
    assert.deepEqual(before, [1, 0], 'the audience answered the presenter\'s hello; the presenter adopted it and sent nothing');

    await press(presenter.page, 'PageDown');
    await atStep(presenter.page, 2);
    await atStep(audience.page, 2);
    await sameState(audience.page, presenter.page);
    await sameState(presenter.page, audience.page);
    assert.deepEqual([await sentStates(audience.page), await sentStates(presenter.page)], [1, 1], 'one message for one press, none back');

    await press(audience.page, 'PageDown');
    await atStep(audience.page, 3);
    await atStep(presenter.page, 3);
    await sameState(presenter.page, audience.page);
    await sameState(audience.page, presenter.page);
    assert.deepEqual([await sentStates(audience.page), await sentStates(presenter.page)], [2, 1], 'one message for one press, none back');

    // The shininess slider, dragged with the mouse in the presenter window.
    const p = presenter.page;
    await p.evaluate(() => { document.getElementById('shininess').scrollIntoView({ block: 'center' }); });
    const box = await (await p.$('#shininess')).boundingBox();
    const shininess = (await state(p)).material.shininess;
    await p.mouse.move(box.x + box.width * 0.5, box.y + box.height / 2);
    await p.mouse.down();
    await p.mouse.move(box.x + box.width * 0.2, box.y + box.height / 2, { steps: 5 });
    await p.mouse.up();
    const dragged = await state(p);
    assert.notEqual(dragged.material.shininess, shininess, 'the drag changed the presenter\'s scene');
    await sameState(audience.page, p);
    await sameState(p, audience.page);
    await atStep(audience.page, 3);
    assert.equal(await sentStates(audience.page), 2, 'the audience sent nothing back for the drag');
    assert.deepEqual([...audience.errors, ...presenter.errors], []);
  } finally {
    await presenter.page.close();
    await audience.page.close();
  }
});

test('a step\'s activity takes a press in both windows: the derivation\'s stages follow the clicker', async () => {
  const hash = '#preset=derivation-stages';
  const audience = await openAudience(`?present${hash}`);
  const presenter = await openPresenter(`?presenter${hash}`);
  try {
    await connected(audience.page, presenter.page);
    const modelView = (page) => page.evaluate(() => window.demo.settled().then(() => window.demo.scene().objects[0].modelView));
    const first = await modelView(presenter.page);
    await press(presenter.page, 'PageDown');
    await presenter.page.waitForFunction((m) => JSON.stringify(window.demo.scene().objects[0].modelView) !== m, {}, JSON.stringify(first));
    const staged = await modelView(presenter.page);
    await audience.page.waitForFunction((m) => JSON.stringify(window.demo.scene().objects[0].modelView) === m, {}, JSON.stringify(staged));
    assert.deepEqual(await modelView(audience.page), staged, 'the audience shows the presenter\'s stage');
    const counter = await presenter.page.$eval('#step-counter', (el) => el.textContent);
    assert.equal(await audience.page.$eval('#step-counter', (el) => el.textContent), counter, 'still the same step in both');
  } finally {
    await presenter.page.close();
    await audience.page.close();
  }
});

test('closing either window and opening it again resumes at the other\'s step; the audience shows everything again alone', async () => {
  let audience = await openAudience('?present#preset=rotate-scale-rotate');
  let presenter = await openPresenter();
  try {
    await connected(audience.page, presenter.page);
    await atStep(presenter.page, 16);
    // While the presenter is open: the picture, the caption and the step's panel (the matrices), nothing else.
    const parts = ['#view', '#caption', '#matrices-panel', '.equation', '#tour-next', '#step-values', '#presenter-open'];
    assert.deepEqual(await seen(audience.page, parts), [true, true, true, false, false, false, false]);
    assert.deepEqual(await seen(presenter.page, ['#view', '#controls', '#presenter-notes-text', '#presenter-next-title', '#presenter-elapsed']),
      [true, true, true, true, true], 'the presenter: the picture, the controls, the notes, the next step, the clock');
    assert.match(await presenter.page.$eval('#presenter-next-title', (el) => el.textContent), /^17\. One factor at a time/);

    await presenter.page.close();
    await audienceMode(audience.page, false);
    assert.deepEqual(await seen(audience.page, parts), [true, true, true, false, true, true, true], 'alone: presentation mode as it is');
    await press(audience.page, 'PageDown');
    await atStep(audience.page, 17);

    presenter = await openPresenter(); // its own link says step 1
    await atStep(presenter.page, 17);
    await sameState(presenter.page, audience.page);
    await audienceMode(audience.page, true);

    await audience.page.close();
    await presenter.page.waitForFunction(() => document.getElementById('presenter-status').textContent.startsWith('No audience'));
    await press(presenter.page, 'PageDown');
    await press(presenter.page, 'PageDown'); // the stages activity takes presses first; then the next step
    await presenter.page.evaluate(() => window.demo.settled());
    const at = await presenter.page.$eval('#step-counter', (el) => el.textContent.match(/^Step (\d+)/)[1]);

    audience = await openAudience(); // its own link says step 1
    await atStep(audience.page, Number(at));
    await sameState(audience.page, presenter.page);
    await audienceMode(audience.page, true);
    assert.deepEqual([...audience.errors, ...presenter.errors], []);
  } finally {
    await presenter.page.close();
    await audience.page.close();
  }
});

test('the Presenter view button and N open the presenter window on this step; it says the last step is last', async () => {
  const { page } = await openAudience('?present#preset=flattened');
  const opened = [];
  try {
    for (const how of ['button', 'key']) {
      const target = session.browser.waitForTarget((t) => t.url().includes('?presenter'));
      await page.bringToFront();
      if (how === 'button') await page.click('#presenter-open');
      else await press(page, 'n');
      const popup = await (await target).page();
      opened.push(popup);
      const url = new URL(popup.url());
      assert.equal(url.search, '?presenter', `${how}: the presenter query, and not presentation mode`);
      assert.match(url.hash, /^#(v=3&)?preset=flattened$/, `${how}: this step`);
      await popup.close();
    }
    await page.close(); // alone, the presenter window keeps its own step
    const last = await openPresenter('?presenter#preset=per-vertex');
    opened.push(last.page);
    await last.page.waitForFunction(() => document.getElementById('presenter-next-title')?.textContent === 'This is the last step.');
    assert.equal(await last.page.$eval('#presenter-next', (el) => el.disabled), true);
  } finally {
    for (const p of [...opened, page]) if (!p.isClosed()) await p.close();
  }
});

for (const scheme of /** @type {const} */ (['dark', 'light'])) {
  test(`axe finds no accessibility violations in the presenter window and the audience window, ${scheme} theme`, async () => {
    const audience = await openAudience('?present#preset=matrix-stack', { scheme });
    const presenter = await openPresenter('?presenter#preset=matrix-stack', { scheme });
    try {
      await audienceMode(audience.page, true);
      for (const page of [presenter.page, audience.page]) {
        await page.evaluate(() => window.demo.settled());
        assert.equal(await page.evaluate(() => document.documentElement.dataset.theme), scheme);
        const results = await axeScan(page, { rules: { 'target-size': { enabled: true } } });
        assert.deepEqual(results.violations.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`), []);
      }
    } finally {
      await presenter.page.close();
      await audience.page.close();
    }
  });
}
