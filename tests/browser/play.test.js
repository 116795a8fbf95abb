// Play on the page: the object-space-normals step turns the torus on its own, one frame per animation
// frame, writing no URL while it turns; the Play button and K pause and play; a hidden tab draws
// nothing; a reader who asked for reduced motion gets a still step. Frames are counted, never timed.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { presetState } from '../../src/scene/presets.js';
import { openPage, readCanvasPixels, startSession } from './harness.js';

const STEP = 'object-space-normals';
const ROTATE = presetState(STEP).transform.rotate;

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

/**
 * The page's frame counter at each of `n` animation frames after the next one, and the URL writes
 * (history.replaceState calls) made meanwhile.
 */
function countFrames(page, n) {
  return page.evaluate((count) => new Promise((resolve) => {
    const writes = [];
    const replace = history.replaceState;
    history.replaceState = function (...args) { writes.push(String(args[2])); return replace.apply(this, args); };
    const seen = [];
    const step = () => {
      seen.push(window.demo.stats().frames);
      if (seen.length > count) {
        history.replaceState = replace;
        resolve({ seen, writes });
      } else requestAnimationFrame(step);
    };
    requestAnimationFrame(step);
  }), n);
}

const deltas = (seen) => seen.slice(1).map((f, i) => f - seen[i]);
/**
 * Play's frames counted per animation frame need each frame drawn in its animation frame: on the page's
 * own canvas (the fallback). In the render worker a frame counts when it comes back, whenever the worker
 * finishes it; the last test counts what play asks of the worker there.
 */
const onThePage = (page) => page.evaluateOnNewDocument(() => { delete window.OffscreenCanvas; });
/** Play's two buttons: the controls' (always there) and the tour box's (shown in a step that plays, or while playing). */
const playButton = (page) => page.evaluate(() => ['play', 'tour-play'].map((id) => {
  const b = document.getElementById(id);
  return { text: b.textContent, pressed: b.getAttribute('aria-pressed'), shown: b.checkVisibility() };
}));
const buttons = (text, pressed) => [{ text, pressed, shown: true }, { text, pressed, shown: true }];

test('the step that plays turns the torus: one frame per animation frame, no URL write, the step still named', async () => {
  const { page, errors } = await openPage(session.browser, `${session.url}?size=128#preset=${STEP}`, { motion: true, before: onThePage });
  await page.waitForFunction(() => window.demo.playing());
  assert.deepEqual(await playButton(page), buttons('❚❚ Pause', 'true'));
  const before = await readCanvasPixels(page);
  const { seen, writes } = await countFrames(page, 20);
  assert.deepEqual(deltas(seen), Array(20).fill(1), 'one frame drawn in every animation frame');
  assert.deepEqual(writes, [], 'no URL write while it turns');
  const state = await page.evaluate(() => window.demo.get());
  assert.equal(state.transform.rotate[0], ROTATE[0]);
  assert.notEqual(state.transform.rotate[1], ROTATE[1], 'rotate y has moved');
  // The torus has moved on the canvas (its lighting does not follow it: that is the step's point).
  const now = await readCanvasPixels(page);
  let moved = 0;
  for (let i = 0; i < now.data.length; i += 4) if (now.data[i] !== before.data[i] || now.data[i + 1] !== before.data[i + 1]) moved++;
  assert.ok(moved > 100, `${moved} pixels changed`);
  assert.equal(await page.$eval('#step-counter', (el) => el.textContent.includes('(changed)')), false, 'the step is still named');
  await page.evaluate(() => window.dispatchEvent(new Event('pagehide')));
  assert.equal(await page.evaluate(() => location.hash), `#preset=${STEP}`, 'its link is still the step');
  assert.deepEqual(errors, []);
  await page.close();
});

test('Pause (the button) stops the frames and writes the angle to the link; K plays again', async () => {
  const { page, errors } = await openPage(session.browser, `${session.url}?size=128#preset=${STEP}`, { motion: true, before: onThePage });
  await page.waitForFunction(() => window.demo.playing());
  await page.click('#play');
  assert.equal(await page.evaluate(() => window.demo.playing()), false);
  assert.deepEqual(await playButton(page), buttons('▶ Play', 'false'));
  await page.evaluate(() => window.demo.settled());
  const { seen } = await countFrames(page, 10);
  assert.deepEqual(deltas(seen), Array(10).fill(0), 'no frames while paused');
  const angle = (await page.evaluate(() => window.demo.get())).transform.rotate[1];
  await page.evaluate(() => window.dispatchEvent(new Event('pagehide')));
  const link = decodeURIComponent(await page.evaluate(() => location.hash));
  assert.match(link, new RegExp(`^#v=3&preset=${STEP}&state=`));
  assert.deepEqual(JSON.parse(link.split('&state=')[1]).transform.rotate, [ROTATE[0], angle, ROTATE[2]]);
  // K, with the focus on the page (not in a text field), plays again.
  await page.evaluate(() => /** @type {HTMLElement} */ (document.activeElement)?.blur());
  await page.keyboard.press('k');
  assert.equal(await page.evaluate(() => window.demo.playing()), true);
  assert.deepEqual(deltas((await countFrames(page, 5)).seen), Array(5).fill(1));
  assert.deepEqual(errors, []);
  await page.close();
});

/**
 * Minimizes or restores the page's window: what a reader does to hide it. (Chromium's headless shell gives
 * each page a window of its own, so a page brought to the front hides no other; minimizing hides it.)
 * @param {import('puppeteer').Page} page
 * @param {'minimized'|'normal'} windowState
 */
async function setWindow(page, windowState) {
  const cdp = await page.createCDPSession();
  const { windowId } = await cdp.send('Browser.getWindowForTarget');
  await cdp.send('Browser.setWindowBounds', { windowId, bounds: { windowState } });
  await cdp.detach();
}

test('a hidden page draws nothing while playing; it turns again when shown', async () => {
  const { page, errors } = await openPage(session.browser, `${session.url}?size=128#preset=${STEP}`, { motion: true, before: onThePage });
  await page.waitForFunction(() => window.demo.playing());
  const other = await session.browser.newPage();
  await setWindow(page, 'minimized');
  await page.waitForFunction(() => document.visibilityState === 'hidden');
  const hidden = await page.evaluate(() => window.demo.stats().frames);
  // Twenty animation frames of a visible page go by.
  await other.evaluate(() => new Promise((resolve) => {
    let n = 0;
    const step = () => { if (++n >= 20) resolve(); else requestAnimationFrame(step); };
    requestAnimationFrame(step);
  }));
  assert.equal(await page.evaluate(() => window.demo.stats().frames), hidden, 'no frame drawn while hidden');
  assert.equal(await page.evaluate(() => window.demo.playing()), true, 'still playing');
  await other.close();
  await setWindow(page, 'normal');
  await page.waitForFunction(() => document.visibilityState === 'visible');
  assert.deepEqual(deltas((await countFrames(page, 5)).seen), Array(5).fill(1), 'turning again');
  assert.deepEqual(errors, []);
  await page.close();
});

test('a reader who asked for reduced motion gets the step still, and Play still plays', async () => {
  const { page, errors } = await openPage(session.browser, `${session.url}?size=128#preset=${STEP}`, { before: onThePage });
  await page.evaluate(() => window.demo.settled());
  assert.equal(await page.evaluate(() => window.demo.playing()), false);
  assert.deepEqual(await playButton(page), buttons('▶ Play', 'false'));
  assert.deepEqual(deltas((await countFrames(page, 5)).seen), Array(5).fill(0));
  assert.deepEqual((await page.evaluate(() => window.demo.get())).transform.rotate, ROTATE);
  await page.click('#play');
  assert.deepEqual(deltas((await countFrames(page, 5)).seen), Array(5).fill(1));
  assert.deepEqual(errors, []);
  await page.close();
});

test('in a step that does not play, the tour\'s box shows Play only while the object turns', async () => {
  const { page, errors } = await openPage(session.browser, `${session.url}?size=128#preset=lecture`, { motion: true });
  await page.evaluate(() => window.demo.settled());
  assert.equal(await page.evaluate(() => window.demo.playing()), false, 'the first step stays still');
  assert.deepEqual((await playButton(page)).map((b) => b.shown), [true, false]);
  await page.keyboard.press('k');
  assert.deepEqual(await playButton(page), buttons('❚❚ Pause', 'true'));
  await page.click('#tour-play');
  assert.deepEqual((await playButton(page)).map((b) => [b.text, b.shown]), [['▶ Play', true], ['▶ Play', false]]);
  assert.deepEqual(errors, []);
  await page.close();
});

test('the step that plays writes no turned state while it turns, reached by Next from the step before or directly; Pause writes it', async () => {
  for (const reach of ['by Next', 'directly']) {
    const first = reach === 'by Next' ? 'eye-coordinates' : STEP;
    const { page, errors } = await openPage(session.browser, `${session.url}?size=128#preset=${first}`, { motion: true });
    await page.evaluate(() => window.demo.settled());
    // Every URL write from here on (history.replaceState calls), in order.
    await page.evaluate(() => {
      window.__writes = [];
      const replace = history.replaceState;
      history.replaceState = function (...args) { window.__writes.push(String(args[2])); return replace.apply(this, args); };
    });
    if (reach === 'by Next') await page.click('#tour-next');
    await page.waitForFunction(() => window.demo.playing());
    // Half a second of play at least (15° at 30° a second), well past the URL's write interval.
    await page.waitForFunction((y) => window.demo.get().transform.rotate[1] - y >= 15, {}, ROTATE[1]);
    const writes = await page.evaluate(() => window.__writes.map((w) => new URL(w, location.href).hash));
    assert.deepEqual(writes, reach === 'by Next' ? [`#v=3&preset=${STEP}`] : [], `${reach}: only the step's own link, before it turns`);
    await page.click('#tour-play');
    await page.evaluate(() => window.demo.settled());
    const angle = (await page.evaluate(() => window.demo.get())).transform.rotate[1];
    await page.waitForFunction(() => location.hash.includes('&state='));
    const link = decodeURIComponent(await page.evaluate(() => location.hash));
    assert.equal(JSON.parse(link.split('&state=')[1]).transform.rotate[1], angle, `${reach}: Pause writes the angle`);
    assert.deepEqual(errors, []);
    await page.close();
  }
});

test('playing in the render worker: never more frames than animation frames, none piled up, and the torus turns', async () => {
  const { page, errors } = await openPage(session.browser, `${session.url}?size=128#preset=${STEP}`, { motion: true });
  await page.waitForFunction(() => window.demo.playing());
  assert.equal(await page.evaluate(() => window.demo.renderer), 'worker');
  const before = await readCanvasPixels(page);
  const { seen, writes } = await countFrames(page, 20);
  const drawn = seen.at(-1) - seen[0];
  // At most one frame in flight: over 20 animation frames, at most the 20 asked for and the one in flight.
  assert.ok(drawn >= 1 && drawn <= 21, `${drawn} frames in 20 animation frames`);
  assert.deepEqual(writes, [], 'no URL write while it turns');
  await page.click('#play');
  await page.evaluate(() => window.demo.settled());
  const paused = await page.evaluate(() => window.demo.stats().frames);
  assert.deepEqual(deltas((await countFrames(page, 10)).seen), Array(10).fill(0), 'no frames while paused, none left in a queue');
  assert.equal(await page.evaluate(() => window.demo.stats().frames), paused);
  const now = await readCanvasPixels(page);
  let moved = 0;
  for (let i = 0; i < now.data.length; i += 4) if (now.data[i] !== before.data[i] || now.data[i + 1] !== before.data[i + 1]) moved++;
  assert.ok(moved > 100, `${moved} pixels changed`);
  assert.deepEqual(errors, []);
  await page.close();
});
