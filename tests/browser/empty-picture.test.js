// An empty or black picture explains itself: each case puts its message in the page's status list,
// from a link and after a change, and a scene with something to see has none.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { openPage, screenshotCanvas, startSession } from './harness.js';
import { BACKGROUND } from '../../src/scene/scene.js';

let session;
let page;
let errors;
before(async () => {
  session = await startSession();
  ({ page, errors } = await openPage(session.browser, `${session.url}?size=128`));
});
after(async () => { await session?.close(); });

const CASES = {
  'behind the camera': [{ transform: { translate: [0, 0, 5] } }, /^Nothing to see: the object is behind the camera.*translate T/],
  'around the camera': [{ transform: { translate: [0, 0, 3.5] } }, /^Nothing to see: the object is around the camera/],
  'outside the view': [{ transform: { translate: [-5, 0, 0] } }, /^Nothing to see: the object is outside the view/],
  'squashed to a line': [{ transform: { scale: [0, 1, 0] } }, /^Nothing to see: a scale of 0 on two axes squashes the object to a line/],
  'every light off and no ambient': [{ lights: [{ enabled: false }], globalAmbient: [0, 0, 0] }, /^The object is black: .*no light is on/],
};

/** The page's status list as a reader sees it: shown or hidden, and its items' text. */
const statusList = () => page.$eval('#messages[role=status]', (ul) => ({ hidden: ul.hidden, items: Array.from(ul.children, (li) => li.textContent) }));
const background8 = BACKGROUND.slice(0, 3).map((c) => Math.round(c * 255));

/** Whether every pixel of the canvas is the background, or every pixel that is not is black. */
async function picture() {
  const { data } = await screenshotCanvas(page);
  let covered = 0, lit = 0;
  for (let i = 0; i < data.length; i += 4) {
    const rgb = [data[i], data[i + 1], data[i + 2]];
    if (rgb.every((v, c) => v === background8[c])) continue;
    covered++;
    if (rgb.some((v) => v > 0)) lit++;
  }
  return { covered, lit };
}

test('a scene with something to see shows no message', async () => {
  await page.evaluate(() => window.demo.settled());
  assert.deepEqual(await statusList(), { hidden: true, items: [] });
  assert.ok((await picture()).lit > 0);
});

for (const [name, [patch, message]] of Object.entries(CASES)) {
  test(`${name}: the page says why the picture is empty, and the message goes when the scene is back`, async () => {
    const start = await page.evaluate(() => window.demo.get());
    await page.evaluate((p) => window.demo.set(p), patch);
    const shown = await statusList();
    assert.equal(shown.hidden, false);
    assert.equal(shown.items.length, 1, JSON.stringify(shown.items));
    assert.match(shown.items[0], message);
    const drawn = await picture();
    assert.ok(drawn.covered === 0 || drawn.lit === 0, `the canvas agrees: ${JSON.stringify(drawn)}`);
    // Back to the scene before: the message is gone.
    await page.evaluate((s) => window.demo.set(s), start);
    assert.deepEqual(await statusList(), { hidden: true, items: [] });
  });
}

/** Types into a number field as a person does: select what is there, type, Enter. */
async function type(id, text) {
  await page.click(`#${id}`, { count: 3 });
  await page.keyboard.type(text);
  await page.keyboard.press('Enter');
  await page.evaluate(() => window.demo.settled());
}

test('a typed scale x of 0 (and −0): the disc is seen edge-on, and the page says so and how to see it', async () => {
  const start = await page.evaluate(() => window.demo.get());
  for (const typed of ['0', '-0']) {
    await type('scale-0-value', typed);
    assert.equal((await page.evaluate(() => window.demo.get())).transform.scale[0], 0, typed);
    const shown = await statusList();
    assert.equal(shown.items.length, 1, JSON.stringify(shown.items));
    assert.match(shown.items[0], /^Nothing to see: a scale of 0 flattens the object into a plane .*edge-on.*rotate R/, typed);
    assert.equal((await picture()).covered, 0, 'the canvas is the background alone');
  }
  // Turned, the flat disc shows and the message goes.
  await type('rotate-1-value', '30');
  assert.deepEqual(await statusList(), { hidden: true, items: [] });
  assert.ok((await picture()).covered > 0);
  await page.evaluate((s) => window.demo.set(s), start);
});

test('step 7 with both lights switched off: the torus is nearly black, and the page says which control brings light back', async () => {
  await page.select('#preset', 'two-lights');
  await page.evaluate(() => window.demo.settled());
  for (const i of [0, 1]) {
    await page.$eval(`#light-${i}-enabled`, (el) => el.closest('details').setAttribute('open', ''));
    await page.click(`#light-${i}-enabled`);
    await page.evaluate(() => window.demo.settled());
  }
  const { lights } = await page.evaluate(() => window.demo.get());
  assert.deepEqual(lights.map((l) => l.enabled), [false, false]);
  const shown = await statusList();
  assert.equal(shown.items.length, 1, JSON.stringify(shown.items));
  assert.match(shown.items[0], /^The object is nearly black: .*no light is on.*Turn a light on/);
  // The eye agrees: no channel of any pixel reaches 0.03 (8 of 255).
  const { data } = await screenshotCanvas(page);
  let covered = 0, brightest = 0;
  for (let i = 0; i < data.length; i += 4) {
    if ([0, 1, 2].every((c) => data[i + c] === background8[c])) continue;
    covered++;
    brightest = Math.max(brightest, data[i], data[i + 1], data[i + 2]);
  }
  assert.ok(covered > 0 && brightest < 8, `${covered} pixels drawn, the brightest channel ${brightest}`);
  // One light back on: the message goes.
  await page.click('#light-0-enabled');
  await page.evaluate(() => window.demo.settled());
  assert.deepEqual(await statusList(), { hidden: true, items: [] });
});

test('a link to an empty picture shows its message with the first frame', async () => {
  const hash = `#${new URLSearchParams({ state: JSON.stringify(CASES['squashed to a line'][0]) })}`;
  const opened = await openPage(session.browser, `${session.url}?size=128${hash}`);
  try {
    await opened.page.evaluate(() => window.demo.settled());
    const items = await opened.page.evaluate(() => window.demo.messages());
    assert.equal(items.length, 1);
    assert.match(items[0], CASES['squashed to a line'][1]);
    assert.deepEqual(opened.errors, []);
  } finally {
    await opened.page.close();
  }
  assert.deepEqual(errors, []);
});
