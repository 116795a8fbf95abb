// The picture described on the page: the canvas' accessible description names the sphere's lit and dark
// side and its highlight; a slider dragged with the mouse is announced once, after it is let go (the live
// region's mutations counted); a camera key, a held camera key and a light's slider moved by keys each
// announce what changed, once; a prediction's step describes only the picture it shows until revealed;
// the description and its announcements in German under ?lang=de; axe is clean with the description and
// an announcement shown, in both themes and in German.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { axeScan } from './axe.js';
import { openPage, startSession } from './harness.js';
import { QUIET_MS } from '../../src/ui/picture-description.js';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

/** Counts the live region's text changes from now on, in window.announcements. */
const countAnnouncements = (page) => page.evaluate(() => {
  const region = document.getElementById('picture-announcement');
  window.announcements = [];
  new MutationObserver(() => window.announcements.push(region.textContent))
    .observe(region, { childList: true, characterData: true, subtree: true });
});

/** Waits until every change is drawn and `count` announcements are made. */
const described = async (page, count) => {
  await page.evaluate(() => window.demo.settled());
  await page.waitForFunction((n) => window.announcements.length >= n, {}, count);
  return page.evaluate(() => window.announcements.slice());
};

/** Waits until every change is drawn and described: nothing is waiting for its quiet time. */
const quiet = async (page) => {
  await page.evaluate(() => window.demo.settled());
  await page.waitForFunction(() => !window.demo.describing()
    && document.getElementById('picture-description').dataset.described);
};

/** The canvas' accessible description, as the accessibility tree has it. */
const canvasDescription = async (page) => {
  const snapshot = await page.accessibility.snapshot({ root: await page.$('#view') });
  return snapshot?.description ?? '';
};

const openDescribed = async (hash = '', options = {}) => {
  const { page, errors } = await openPage(session.browser, `${session.url}${hash}`, options);
  await page.waitForFunction(() => document.getElementById('picture-description').dataset.described);
  return { page, errors };
};

test('the canvas\' description says where the sphere is lit and dark and where its highlight is', async () => {
  const { page, errors } = await openDescribed();
  const description = await canvasDescription(page);
  assert.match(description, /The picture shows a sphere\./);
  assert.match(description, /brightest toward the upper right/);
  assert.match(description, /lower left side faces away from the light/);
  assert.match(description, /a small bright spot toward its upper right, in the middle of the picture/);
  assert.equal(await page.$eval('#picture-announcement', (el) => el.textContent), '', 'opening the page announces nothing');
  assert.deepEqual(errors, []);
  await page.close();
});

test('a slider dragged with the mouse is announced once, after it is let go', async () => {
  const { page, errors } = await openDescribed();
  await page.$eval('#shininess', (el) => {
    for (let d = el.closest('details'); d; d = d.parentElement?.closest('details')) d.open = true;
    el.scrollIntoView({ block: 'center' });
  });
  await page.evaluate(() => window.demo.settled());
  await countAnnouncements(page);
  const box = await (await page.$('#shininess')).boundingBox();
  const y = box.y + box.height / 2;
  const from = await page.$eval('#shininess', (el) => (Number(el.value) - Number(el.min)) / (Number(el.max) - Number(el.min)));
  await page.mouse.move(box.x + box.width * from, y);
  await page.mouse.down();
  // Every move is a new state and a new frame: the drag takes as long as it takes, never announced meanwhile.
  for (let k = 1; k <= 12; k++) {
    await page.mouse.move(box.x + box.width * from * (1 - k / 12), y);
    await page.evaluate(() => window.demo.settled());
  }
  // The quiet time has passed with the slider still held (the region says so), and nothing was said.
  await page.waitForFunction(() => document.getElementById('picture-announcement').dataset.pending === 'held');
  assert.deepEqual(await page.evaluate(() => window.announcements), [], 'nothing is announced while the slider is held');
  await page.mouse.up();
  const said = await described(page, 1);
  assert.ok((await page.evaluate(() => window.demo.get().material.shininess)) < 2, 'the drag reached the slider\'s low end');
  assert.deepEqual(said, ['The highlight is now a broad sheen.']);
  assert.match(await canvasDescription(page), /The highlight is a broad sheen/);
  assert.deepEqual(errors, []);
  await page.close();
});

test('a camera key on the picture and a light\'s slider moved by keys say what changed', async () => {
  const { page, errors } = await openDescribed();
  await countAnnouncements(page);
  await page.focus('#view');
  await page.keyboard.press('a');
  const camera = await described(page, 1);
  assert.equal(camera.length, 1);
  assert.match(camera[0], /^The camera has moved: it looks from 5° to the (left|right) and 0° above\./);
  // The light's x to its lowest, by the slider's Home key: lit from the upper left now.
  await page.focus('#light-0-position-0');
  await page.keyboard.press('Home');
  const light = await described(page, 2);
  assert.equal(light.length, 2);
  assert.match(light[1], /The dark side is now the (right|lower right)\./);
  assert.deepEqual(errors, []);
  await page.close();
});

test('a camera key held down (repeated presses) is announced once, after the camera stops', async (t) => {
  const { page, errors } = await openDescribed();
  await quiet(page);
  const before = Number(await page.$eval('#picture-description', (el) => el.dataset.described));
  await countAnnouncements(page);
  await page.focus('#view');
  // A key's auto-repeat: each press in a frame of its own, as a held key's are, each a new state.
  const stamps = [];
  for (let k = 0; k < 6; k++) {
    await page.keyboard.press('d');
    await page.evaluate(() => new Promise((resolve) => { requestAnimationFrame(() => requestAnimationFrame(resolve)); }));
    stamps.push(await page.evaluate(() => performance.now()));
  }
  const gap = Math.max(...stamps.slice(1).map((s, i) => s - stamps[i]));
  if (gap >= QUIET_MS) { // the machine drew slower than a held key repeats: this run cannot tell
    t.skip(`a press took ${Math.round(gap)} ms to draw, longer than the quiet time`);
    await page.close();
    return;
  }
  await quiet(page);
  const said = await page.evaluate(() => window.announcements.slice());
  assert.equal(said.length, 1, said.join(' | '));
  assert.match(said[0], /^The camera has moved: it looks from 30° to the (left|right) and 0° above\./);
  assert.equal(Number(await page.$eval('#picture-description', (el) => el.dataset.described)), before + 1, 'the burst is described once');
  // A zoom by keys says the camera came closer; 0 says it is back in front.
  await page.keyboard.press('+');
  assert.deepEqual((await described(page, 2)).slice(1), ['The camera moved closer: the object looks bigger.']);
  await page.keyboard.press('0');
  const back = await described(page, 3);
  assert.match(back[2], /^The camera is back in front: it looks at the object straight on\./);
  assert.deepEqual(errors, []);
  await page.close();
});

test('a prediction\'s step describes only the picture it shows, and the reveal tells what appeared', async () => {
  const steps = (await import('../../src/scene/tour.js')).STEPS;
  const i = steps.findIndex((s) => s.preset === 'high-shininess');
  const { page, errors } = await openDescribed(`#preset=${steps[i + 1].preset}`);
  await quiet(page);
  await page.click('#tour-previous');
  await page.waitForFunction(() => document.querySelector('.predict-reveal'));
  await quiet(page);
  await countAnnouncements(page);
  const asked = await canvasDescription(page);
  assert.match(asked, /There is no highlight\./, 'the picture is drawn without its specular term');
  assert.doesNotMatch(asked, /The highlight is/, asked);
  // The caption, which explains the answer, is veiled: the canvas' description does not read it either.
  const caption = await page.$eval('#caption', (el) => el.textContent.trim());
  assert.ok(caption.length > 0);
  assert.ok(!asked.includes(caption), `the veiled caption is read: ${asked}`);
  await page.click('.predict-reveal');
  const said = await described(page, 1);
  assert.match(said[0], /^A highlight appeared /);
  const revealed = await canvasDescription(page);
  assert.match(revealed, /The highlight is a small bright spot/);
  assert.ok(revealed.includes(caption), 'revealed, the caption is read again');
  assert.deepEqual(errors, []);
  await page.close();
});

test('under ?lang=de the description and a camera key\'s announcement are German', async () => {
  const { page, errors } = await openDescribed('?lang=de');
  const description = await canvasDescription(page);
  assert.match(description, /Das Bild zeigt eine Kugel\. Am hellsten ist es oben rechts\. Die Seite unten links ist vom Licht abgewandt und dunkel\./);
  assert.match(description, /ein kleiner heller Fleck oben rechts auf dem Objekt, in der Bildmitte\./);
  await quiet(page);
  await countAnnouncements(page);
  await page.focus('#view');
  await page.keyboard.press('a');
  const [said] = await described(page, 1);
  assert.match(said, /^Die Kamera hat sich bewegt: Sie blickt aus 5° von (links|rechts) und 0° von oben\./);
  const { violations } = await axeScan(page);
  assert.deepEqual(violations.map((v) => `${v.id}: ${v.nodes.map((n) => n.target).join(' ')}`), []);
  assert.deepEqual(errors, []);
  await page.close();
});

for (const scheme of /** @type {const} */ (['dark', 'light'])) {
  test(`axe finds nothing with the description and an announcement, ${scheme} theme`, async () => {
    const { page, errors } = await openDescribed('', { scheme });
    await countAnnouncements(page);
    await page.focus('#view');
    await page.keyboard.press('w');
    await described(page, 1);
    const { violations } = await axeScan(page);
    assert.deepEqual(violations.map((v) => `${v.id}: ${v.nodes.map((n) => n.target).join(' ')}`), []);
    assert.deepEqual(errors, []);
    await page.close();
  });
}
