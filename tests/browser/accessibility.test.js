// Accessibility, as a keyboard or screen-reader user meets the page: axe-core's rules over the page
// with every panel open in several setups, in the dark and the light theme, the sliders' names and values in the accessibility tree,
// the skip links at the top of the controls, and every control reached and worked with the keyboard.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { axeTests, openEverything, selectCentrePixel } from './axe.js';
import { openPage, startSession } from './harness.js';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

// Every setup in both themes, in English (the other languages: tests/browser/axe-<language>.test.js).
axeTests(() => session, 'en');

/** The accessibility tree's node of one element: its role, computed name and value. */
const axNode = async (page, selector) => page.accessibility.snapshot({ root: await page.$(selector), interestingOnly: false });
const settled = (page) => page.evaluate(() => window.demo.settled());
test('each slider\'s accessible name says its group, and the shininess slider says s = 64, not its log2', async () => {
  const { page, errors } = await openPage(session.browser, session.url);
  try {
    await page.evaluate(() => { for (const d of document.querySelectorAll('details.rgb')) d.open = true; }); // the RGB sliders
    await settled(page);
    const names = {
      '#scale-0': 'scale S, x', '#translate-1': 'translate T, y', '#rotate-2': 'rotate R, z',
      '#light-0-position-2': 'light 1 position, z', '#material-diffuse-0': 'm_d diffuse, red', '#shininess': 's shininess',
    };
    for (const [selector, name] of Object.entries(names)) {
      const node = await axNode(page, selector);
      assert.deepEqual([node.role, node.name], ['slider', name], selector);
    }
    const valueText = (selector) => page.$eval(selector, (el) => el.getAttribute('aria-valuetext'));
    const shown = (selector) => page.$eval(`${selector}-value`, (el) => el.value);
    assert.equal(await page.$eval('#shininess', (el) => el.value), '6', 'the slider is at log2 64');
    assert.equal(await valueText('#shininess'), 's = 64');
    assert.equal(await valueText('#rotate-0'), '0 degrees');
    // It follows the slider as it moves: in the input event itself (recorded by a listener that runs
    // after the page's), before any frame, and it is then the number shown.
    await page.$eval('#shininess', (el) => el.addEventListener('input', () => { el.dataset.saidOnInput = el.getAttribute('aria-valuetext'); }));
    await page.focus('#shininess');
    for (const key of ['PageUp', 'ArrowRight', 'ArrowRight', 'End']) {
      await page.keyboard.press(key);
      await settled(page);
      const { shininess } = (await page.evaluate(() => window.demo.get())).material;
      assert.equal(await valueText('#shininess'), `s = ${Number(await shown('#shininess'))}`, `after ${key}: the number shown`);
      assert.equal(await page.$eval('#shininess', (el) => el.dataset.saidOnInput), await valueText('#shininess'), `after ${key}: said in the input event`);
      assert.ok(Math.abs(shininess - Number(await shown('#shininess'))) < 0.5, `after ${key}: s = ${shininess}`);
    }
    assert.equal(await valueText('#shininess'), 's = 2048');
    // Every slider says the number shown beside it.
    const mismatched = await page.$$eval('input[type=range]', (inputs) => inputs
      .filter((el) => !el.getAttribute('aria-valuetext')?.includes(String(Number(el.nextElementSibling.value))))
      .map((el) => `${el.id}: ${el.getAttribute('aria-valuetext')} beside ${el.nextElementSibling.value}`));
    assert.deepEqual(mismatched, []);
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

/** A short description of the focused element, for messages. */
const focused = (page) => page.evaluate(() => {
  const el = document.activeElement;
  return `${el.tagName.toLowerCase()}${el.id ? `#${el.id}` : ''} "${(el.getAttribute('aria-label') ?? el.textContent).trim().slice(0, 30)}"`;
});

/** Presses Tab until `selector` has the focus; returns the number of presses (at most `limit`). */
async function tabTo(page, selector, limit = 200) {
  for (let presses = 1; presses <= limit; presses++) {
    await page.keyboard.press('Tab');
    if (await page.evaluate((s) => document.activeElement.matches(s), selector)) return presses;
  }
  assert.fail(`${selector} not reached in ${limit} Tab presses (the focus is on ${await focused(page)})`);
}

test('the skip links take the keyboard to the material and light controls in a few presses, opening a closed section', async () => {
  const { page, errors } = await openPage(session.browser, session.url);
  try {
    await settled(page);
    const hash = await page.evaluate(() => location.hash);
    // Material closed: the link opens it, and the focus lands in it.
    await page.evaluate(() => { document.getElementById('section-material').open = false; });
    await page.focus('.skip-links a[href="#section-material"]');
    await page.keyboard.press('Enter');
    assert.equal(await page.$eval('#section-material', (el) => el.open), true, 'the link opens the section');
    assert.ok(await page.evaluate(() => document.getElementById('section-material').contains(document.activeElement)),
      `the focus is in the material section, not on ${await focused(page)}`);
    assert.equal(await page.evaluate(() => location.hash), hash, 'the URL still holds the scene');
    // From the top of the controls: to the link, Enter, then the first material slider.
    const top = await page.$eval('#controls', (el) => el.querySelector('a, button, input, select, summary').outerHTML);
    assert.match(top, /skip-links|section-/, 'the skip links come first in the controls');
    await page.focus('#controls .skip-links a');
    let presses = await page.evaluate(() => [...document.querySelectorAll('#controls .skip-links a')]
      .findIndex((a) => a.getAttribute('href') === '#section-material'));
    await page.keyboard.press('Enter');
    presses += await tabTo(page, '#material-ambient-picker');
    assert.ok(presses <= 3, `${presses} Tab presses from the top of the controls to m_a's picker through the skip link`);
    await page.focus('#controls .skip-links a');
    const without = await tabTo(page, '#material-ambient-picker');
    assert.ok(without > 20, `${without} presses without the skip link: the link is the short way`);
    // The lights' link: the next Tab is in the lights.
    await page.focus('.skip-links a[href="#section-lights"]');
    await page.keyboard.press('Enter');
    await tabTo(page, '#section-lights *', 1);
    assert.deepEqual(await page.evaluate(() => window.demo.messages()), []);
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

// What the keyboard can focus, in the page's order, and each element's own key for a change and its undo.
const FOCUSABLE = 'a[href], button, input, select, summary, [tabindex]:not([tabindex="-1"])';

test('Tab reaches every control in the page\'s order, and leaves nowhere trapped', async () => {
  const { page, errors } = await openPage(session.browser, `${session.url}#preset=two-lights`);
  try {
    await openEverything(page);
    await selectCentrePixel(page);
    const expected = await page.$$eval(FOCUSABLE, (els) => els
      .filter((el) => !el.disabled && el.checkVisibility())
      .map((el, i) => { el.dataset.tabOrder = String(i); return i; }));
    await page.focus('[data-tab-order="0"]');
    const reached = [0];
    for (let i = 0; i < expected.length + 3 && (reached.length < 2 || reached.at(-1) !== 0); i++) {
      await page.keyboard.press('Tab');
      const order = await page.evaluate(() => document.activeElement.dataset.tabOrder);
      if (order !== undefined) reached.push(Number(order));
    }
    assert.ok(expected.length > 80, `${expected.length} focusable elements`);
    assert.deepEqual(reached, [...expected, 0], 'each focusable element once, in order, then back to the first');
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

test('every control works from the keyboard: each slider, select and switch changes the scene, and the opposite key undoes it', async () => {
  const { page, errors } = await openPage(session.browser, `${session.url}#preset=matrix-stack`);
  const state = () => page.evaluate(() => JSON.stringify(window.demo.get()));
  try {
    await settled(page);
    const ids = await page.$$eval('#controls input, #controls select', (els) => els.filter((el) => el.checkVisibility()).map((el) => el.id));
    assert.ok(ids.length > 50, `${ids.length} controls`);
    for (const id of ids) {
      const keys = await page.$eval(`#${id}`, (el) => {
        if (el instanceof HTMLSelectElement) {
          const enabled = [...el.options].filter((o) => !o.disabled);
          return enabled.at(-1).selected ? ['ArrowUp', 'ArrowDown'] : ['ArrowDown', 'ArrowUp'];
        }
        if (el.type === 'checkbox') return ['Space', 'Space'];
        if (el.type === 'color') return null; // its keys open the browser's picker; its hue is the RGB sliders'
        if (el.type === 'text') { // a number field steps with the up and down arrows; its slider is just before it
          return Number(el.value) >= Number(el.previousElementSibling.max) ? ['ArrowDown', 'ArrowUp'] : ['ArrowUp', 'ArrowDown'];
        }
        return Number(el.value) >= Number(el.max) ? ['ArrowLeft', 'ArrowRight'] : ['ArrowRight', 'ArrowLeft'];
      });
      if (!keys) continue;
      const before = await state();
      await page.focus(`#${id}`);
      await page.keyboard.press(keys[0]);
      await settled(page);
      assert.notEqual(await state(), before, `#${id}: ${keys[0]} changes nothing`);
      await page.keyboard.press(keys[1]);
      await settled(page);
      assert.equal(await state(), before, `#${id}: ${keys[1]} does not undo ${keys[0]}`);
    }
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

test('the buttons, the panels\' summaries and the canvas work from the keyboard, and removing a light keeps the focus in the lights', async () => {
  const { page, errors } = await openPage(session.browser, session.url);
  const lights = () => page.evaluate(() => window.demo.get().lights.length);
  try {
    await settled(page);
    await page.focus('#controls button:not([aria-label])'); // Copy link
    await page.keyboard.press('Enter');
    await page.waitForFunction(() => document.querySelector('#controls [role=status]').textContent !== '');
    const addLight = await page.evaluateHandle(() => [...document.querySelectorAll('#controls button')].find((b) => b.textContent === 'Add a light'));
    await addLight.focus();
    await page.keyboard.press('Enter');
    await settled(page);
    assert.equal(await lights(), 2, 'Enter on "Add a light"');
    // The new light's section is closed: open it with Enter on its summary, then Tab to its Remove.
    await page.focus('#section-lights details.light:nth-of-type(2) > summary');
    await page.keyboard.press('Enter');
    await tabTo(page, '[aria-label="Remove light 2"]', 3);
    await page.keyboard.press('Space');
    await settled(page);
    assert.equal(await lights(), 1, 'Space on "Remove light 2"');
    assert.ok(await page.evaluate(() => document.getElementById('section-lights').contains(document.activeElement)),
      `after removing a light the focus is in the lights, not on ${await focused(page)}`);
    for (const id of ['inspector-panel', 'matrices-panel', 'stack-panel', 'section-camera']) {
      const open = () => page.$eval(`#${id}`, (el) => el.open);
      const was = await open();
      await page.focus(`#${id} > summary`);
      await page.keyboard.press('Enter');
      assert.equal(await open(), !was, `Enter on #${id}'s summary`);
      await page.keyboard.press('Space');
      assert.equal(await open(), was, `Space on #${id}'s summary`);
    }
    await page.focus('#view');
    await page.keyboard.press('ArrowRight');
    await page.waitForFunction(() => window.demo.inspected()?.pixel);
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});
