// A lecture opened by a link, as a course site gives it: the golden lecture file beside the page opens the
// same steps and draws the same pictures (its scenes are golden links, with their recorded states and
// images); Page Down steps through it; a reload comes back to the step; a lecture packed in the link plays
// in the site, the single file and embed mode; and a ?lecture= that cannot be opened says why and plays the
// built-in tour, drawn. The lecture's texts are shown as text. Node checks the documents: tests/unit/lecture-format.test.js.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { compareWithReference, openPage, screenshotCanvas, startSession } from './harness.js';
import { readLecture } from '../../src/lecture/format.js';
import { packLecture } from '../../src/lecture/pack.js';
import { PRESETS, presetState } from '../../src/scene/presets.js';
import { validate } from '../../src/scene/state.js';
import { migrate } from '../../src/scene/link-format.js';

const GOLDEN = 'tests/golden/lectures/week-6.json';
const read = (/** @type {string} */ name) => readFileSync(new URL(`../golden/${name}`, import.meta.url), 'utf8');
const expected = JSON.parse(read('lectures/week-6.expected.json')).steps;
const links = JSON.parse(read('links.json')).links;
const recorded = (/** @type {string} */ image) => {
  const link = links.find((l) => l.image === image);
  return validate(migrate(link.state, Number(new URLSearchParams(link.hash.slice(1)).get('v') ?? 1)).raw).state;
};

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

/** The tour's box as the audience reads it. */
const box = (page) => page.evaluate(() => ({
  counter: document.getElementById('step-counter')?.textContent,
  title: document.getElementById('step-title')?.textContent,
  caption: document.getElementById('caption')?.textContent,
  captionElements: document.getElementById('caption')?.children.length,
  panel: document.documentElement.dataset.stepPanel ?? null,
  ran: window.__lectureScript ?? null,
}));

/** @param {import('puppeteer').Page} page @param {string} counter */
const atCounter = async (page, counter) => {
  await page.waitForFunction((text) => document.getElementById('step-counter')?.textContent === text, {}, counter);
  await page.evaluate(() => window.demo.settled());
};

test('the golden lecture beside the page opens its steps, their scenes and their pictures; Page Down walks it', async () => {
  const { page, errors } = await openPage(session.browser, `${session.url}?size=160&lecture=${GOLDEN}`);
  try {
    const failures = [];
    for (const [i, want] of expected.entries()) {
      if (i > 0) await page.keyboard.press('PageDown');
      await atCounter(page, `Step ${i + 1} of ${expected.length}`);
      const shown = await box(page);
      const where = `step ${i + 1}`;
      assert.equal(shown.title, want.title, where);
      const state = await page.evaluate(() => window.demo.get());
      assert.deepEqual(state, want.link ? recorded(want.link) : presetState(want.preset), where);
      assert.equal(shown.caption, want.caption ?? PRESETS[want.preset ?? 'phong-specular'].caption, where);
      assert.equal(shown.captionElements, 0, `${where}: the caption is text, not markup`);
      assert.equal(shown.ran, null, `${where}: nothing in a caption runs`);
      assert.equal(shown.panel, want.panel, where);
      if (want.link) {
        const result = compareWithReference(want.link, await screenshotCanvas(page), { update: false });
        if (!result.ok) failures.push(`${where} (${want.link}): ${result.report}`);
      }
    }
    assert.deepEqual(failures, []);
    assert.equal(new URL(page.url()).searchParams.get('lecture'), GOLDEN, 'the address still names the lecture');

    // A reload (or the link copied now) comes back to the step the scene is.
    await page.keyboard.press('PageUp');
    await page.keyboard.press('PageUp');
    await page.keyboard.press('PageUp');
    await atCounter(page, `Step 3 of ${expected.length}`);
    await page.evaluate(() => window.demo.settled());
    await page.waitForFunction(() => location.hash.includes('preset=matrix-stack'));
    await page.reload({ waitUntil: 'load' });
    await page.evaluate(() => window.demo.ready);
    await atCounter(page, `Step 3 of ${expected.length}`);
    assert.equal((await box(page)).title, expected[2].title);
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

test('a lecture packed in the link plays in the site, in the single file from disk and in embed mode', async () => {
  const { lecture } = readLecture(read('lectures/week-6.json'));
  const packed = await packLecture(/** @type {any} */ (lecture));
  const single = pathToFileURL(path.join(session.dist, 'phong-lighting.html')).href;
  for (const url of [`${session.url}?size=160&lecture=${packed}`, `${single}?size=160&lecture=${packed}`]) {
    const { page, errors } = await openPage(session.browser, url);
    try {
      await atCounter(page, `Step 1 of ${expected.length}`);
      assert.equal((await box(page)).title, expected[0].title, url.slice(0, 40));
      assert.deepEqual(await page.evaluate(() => window.demo.get()), recorded(expected[0].link));
      const result = compareWithReference(expected[0].link, await screenshotCanvas(page), { update: false });
      assert.ok(result.ok, result.report);
      await page.keyboard.press('PageDown');
      await atCounter(page, `Step 2 of ${expected.length}`);
      assert.equal((await box(page)).caption, expected[1].caption);
      assert.deepEqual(errors, []);
    } finally {
      await page.close();
    }
  }
  // Embedded in a slide: the step's picture and its caption from the lecture; the host opens step 3 by number.
  // The host is a page of the course site (about:blank cannot frame an http page: Chromium shows its error page).
  const { page, errors } = await openPage(session.browser, `${session.url}tests/golden/links.json`, { wait: false });
  try {
    await page.setContent(`<iframe id="phong" src="${session.url}?embed&lecture=${packed}" width="640" height="360"></iframe>`);
    const frame = await (await page.$('#phong')).contentFrame();
    await frame.waitForFunction((caption) => document.getElementById('caption')?.textContent === caption, {}, expected[0].caption);
    assert.deepEqual(await frame.evaluate(() => window.demo.get()), recorded(expected[0].link));
    const reply = await page.evaluate(() => new Promise((resolve) => {
      window.addEventListener('message', (event) => { if (event.data?.id === 'to-3') resolve(event.data); });
      document.getElementById('phong').contentWindow.postMessage({ type: 'phong:step', id: 'to-3', step: 3 }, '*');
    }));
    assert.deepEqual(reply, { type: 'phong:result', id: 'to-3', messages: [] });
    assert.equal(await frame.evaluate(() => document.getElementById('caption').textContent), expected[2].caption);
    assert.deepEqual(await frame.evaluate(() => window.demo.get()), recorded(expected[2].link));
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

test('a ?lecture= that cannot be opened says why, plays the built-in tour and draws it', async () => {
  const cases = [
    ['tests/golden/lectures/week-99.json', 'URL: lecture: the lecture "tests/golden/lectures/week-99.json" was not found (HTTP 404); showed the built-in tour', true],
    ['tests/golden/links.json', 'URL: lecture: the lecture "tests/golden/links.json": is not a lecture (a lecture file says "format": "phong-lecture"); not opened', false],
    ['tests/browser/fixtures/embed-host.html', /^URL: lecture: the lecture "tests\/browser\/fixtures\/embed-host.html": is not JSON/, false],
    ['https://example.com/week.json', /is not an address beside the page/, false],
    ['z:Zm9vYmFy', 'the lecture in the link: could not be read (was the link cut off or changed?); not opened. Ask for the link again, or for the lecture\'s file.', false],
    ['draft', /no lecture is being edited in this browser/, false],
  ];
  for (const [value, message, fetched404] of cases) {
    const { page, errors } = await openPage(session.browser, `${session.url}?size=512&lecture=${encodeURIComponent(value)}#preset=mirrored`);
    try {
      await page.waitForFunction(() => window.demo.messages().length > 0);
      const messages = await page.evaluate(() => window.demo.messages());
      if (typeof message === 'string') assert.ok(messages.includes(message), `${value}: ${messages.join(' | ')}`);
      else assert.ok(messages.some((m) => message.test(m)), `${value}: ${messages.join(' | ')}`);
      // The built-in tour, at the link's scene, drawn as its reference.
      assert.match((await box(page)).counter, /^Step \d+ of 23$/, value);
      assert.deepEqual(await page.evaluate(() => window.demo.get()), presetState('mirrored'), value);
      const result = compareWithReference('mirrored', await screenshotCanvas(page), { update: false });
      assert.ok(result.ok, `${value}: ${result.report}`);
      assert.equal(new URL(page.url()).searchParams.get('lecture'), null, `${value}: the address no longer names it`);
      // A 404 is the browser's own console line; anything else is an error of the page.
      assert.deepEqual(errors.filter((e) => !(fetched404 && /404/.test(e))), [], value);
    } finally {
      await page.close();
    }
  }
});
