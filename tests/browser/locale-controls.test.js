// The controls in a comma locale: under ?lang=de a typed "0,5" is 0.5, the fields and the sliders' spoken
// values show a decimal comma, and the link the scene writes is the same, character for character, as
// the one English writes for the same state (a link carries no language and no locale's numbers).
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { openPage, startSession } from './harness.js';
import { decodeHash } from '../../src/scene/url.js';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

const settled = (page) => page.evaluate(() => window.demo.settled());
/** Types into a number field as a person does: select what is there, type, Enter. */
async function type(page, id, text) {
  await page.click(`#${id}`, { count: 3 });
  await page.keyboard.type(text);
  await page.keyboard.press('Enter');
  await settled(page);
}

/** The page's hash once the URL holds `done(state)` (the URL is written after the input, off its path). */
async function hashWhen(page, done) {
  for (let tries = 0; tries < 100; tries++) {
    const hash = await page.evaluate(() => location.hash);
    const decoded = decodeHash(hash);
    if (decoded.state && done(decoded.state)) return hash;
    await new Promise((resolve) => { setTimeout(resolve, 50); });
  }
  assert.fail('the URL never held the typed value');
}

/**
 * Opens the page in a language, types a light's height and the camera's distance, and gives what the
 * page then shows and links.
 * @param {string} lang
 * @param {{height: string, distance: string}} typed
 */
async function typedIn(lang, typed) {
  const { page, errors } = await openPage(session.browser, `${session.url}?size=256&lang=${lang}#preset=lecture`);
  try {
    await settled(page);
    await type(page, 'light-0-position-1-value', typed.height);
    await type(page, 'camera-distance-value', typed.distance);
    const state = await page.evaluate(() => window.demo.get());
    const hash = await hashWhen(page, (s) => s.lights[0].position[1] === 0.5 && s.camera.distance === 4.25);
    const shown = await page.evaluate(() => ({
      lang: document.documentElement.lang,
      height: /** @type {HTMLInputElement} */ (document.getElementById('light-0-position-1-value')).value,
      distance: /** @type {HTMLInputElement} */ (document.getElementById('camera-distance-value')).value,
      diffuse: /** @type {HTMLInputElement} */ (document.getElementById('material-diffuse-intensity-value')).value,
      spoken: document.getElementById('camera-distance')?.getAttribute('aria-valuetext'),
      label: document.querySelector('label[for="camera-distance"]')?.textContent,
    }));
    assert.deepEqual(errors, []);
    return { state, hash, shown };
  } finally {
    await page.close();
  }
}

test('German: "0,5" typed is 0.5, the fields show a decimal comma, and the link is English\'s to the character', async () => {
  const de = await typedIn('de', { height: '0,5', distance: '4,25' });
  assert.equal(de.shown.lang, 'de');
  assert.equal(de.state.lights[0].position[1], 0.5, 'the state took 0,5 as 0.5');
  assert.equal(de.state.camera.distance, 4.25);
  assert.equal(de.shown.height, '0,50', 'the field shows the value with a decimal comma');
  assert.equal(de.shown.distance, '4,25');
  assert.match(de.shown.diffuse, /^\d,\d\d$/, 'a colour\'s intensity field shows a decimal comma');
  assert.equal(de.shown.spoken, '4,25', 'the slider says its value with a decimal comma');
  assert.equal(de.shown.label, 'Abstand', 'the label is German');

  const en = await typedIn('en', { height: '0.5', distance: '4.25' });
  assert.equal(en.state.lights[0].position[1], 0.5);
  assert.equal(en.shown.height, '0.50');
  assert.equal(en.shown.spoken, '4.25');
  assert.deepEqual(de.state, en.state, 'the same state');
  assert.equal(de.hash, en.hash, 'the same link in both languages');
  assert.match(decodeURIComponent(de.hash), /"distance":4\.25\b/, 'the link\'s numbers keep their point');
});
