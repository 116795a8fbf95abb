// The controls people expect: a colour picker with an intensity, a number field beside every slider,
// reset (one control, or the whole step) and undo/redo across every kind of change.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { openPage, startSession } from './harness.js';
import { stepOf } from '../../src/scene/tour.js';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

async function withPage(hash, fn) {
  const { page, errors } = await openPage(session.browser, `${session.url}?size=256${hash}`);
  try {
    await page.evaluate(() => window.demo.settled());
    await fn(page);
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
}

const state = (page) => page.evaluate(() => window.demo.get());
const settled = (page) => page.evaluate(() => window.demo.settled());
/** Sets an input's value and sends its input event (a picker or a slider moved), then its change event. */
const setInput = (page, id, value, { change = true } = {}) => page.$eval(`#${id}`, (el, value, change) => {
  el.value = value;
  el.dispatchEvent(new Event('input', { bubbles: true }));
  if (change) el.dispatchEvent(new Event('change', { bubbles: true }));
  return window.demo.settled();
}, value, change);
/** Opens the "RGB" under a colour, as a person would: a click on its summary. */
const openRgb = async (page, id) => (await page.evaluateHandle((id) => document.getElementById(id).closest('details').querySelector('summary'), id)).click();
/** Types into a number field as a person does: select what is there, type, Enter. */
async function type(page, id, text) {
  await page.click(`#${id}`, { count: 3 });
  await page.keyboard.type(text);
  await page.keyboard.press('Enter');
  await settled(page);
}

test('the colour picker sets the hue at the colour\'s intensity; the intensity slider scales it; RGB sliders follow', () => withPage('', async (page) => {
  assert.equal(await page.$eval('#material-diffuse-picker', (el) => el.value), '#4980ff', 'the hue of (0.2, 0.35, 0.7)');
  assert.equal(await page.$eval('#material-diffuse-intensity-value', (el) => el.value), '0.70');
  await setInput(page, 'material-diffuse-picker', '#ff8000');
  assert.deepEqual((await state(page)).material.diffuse, [0.7, 0.3514, 0], '#ff8000 at intensity 0.7');
  await setInput(page, 'material-diffuse-intensity', '0.35');
  assert.deepEqual((await state(page)).material.diffuse, [0.35, 0.1757, 0]);
  assert.equal(await page.$eval('#material-diffuse-picker', (el) => el.value), '#ff8000', 'the hue stays');
  await setInput(page, 'material-diffuse-intensity', '0');
  await setInput(page, 'material-diffuse-intensity', '0.7');
  assert.deepEqual((await state(page)).material.diffuse, [0.7, 0.3514, 0], 'through black and back, the hue is kept');
  // The RGB sliders are one click away and show the same colour.
  await openRgb(page, 'material-diffuse-1');
  assert.equal(await page.$eval('#material-diffuse-1', (el) => el.checkVisibility()), true);
  assert.equal(await page.$eval('#material-diffuse-1-value', (el) => el.value), '0.35');
  await setInput(page, 'material-diffuse-2', '0.9');
  assert.deepEqual((await state(page)).material.diffuse, [0.7, 0.3514, 0.9]);
  assert.equal(await page.$eval('#material-diffuse-intensity-value', (el) => el.value), '0.90', 'the intensity is the largest component');
  assert.deepEqual(await page.evaluate(() => window.demo.messages()), []);
}));

test('a number field takes a typed value through validate(): "abc" and "1e309" keep the old value, "-5" is clamped, each with one message in the control\'s words', () => withPage('', async (page) => {
  const messages = () => page.evaluate(() => window.demo.messages());
  await type(page, 'shininess-value', 'abc');
  assert.deepEqual(await messages(), ['s (shininess): "abc" is not a number from 1 to 2048; kept 64. Type digits, with a dot for decimals (1.5).']);
  assert.equal((await state(page)).material.shininess, 64);
  assert.equal(await page.$eval('#shininess-value', (el) => el.value), '64.00', 'the field shows the value kept');
  await type(page, 'shininess-value', '1e309');
  assert.deepEqual(await messages(), ['s (shininess): Infinity is not a number from 1 to 2048; kept 64']);
  assert.equal((await state(page)).material.shininess, 64);
  // Out of range: validate() clamps, as it does for a link or a slider.
  await openRgb(page, 'material-ambient-0');
  await type(page, 'material-ambient-0-value', '-5');
  assert.deepEqual(await messages(), ['m_a (ambient), red: −5 is outside 0…1; set to 0']);
  assert.equal((await state(page)).material.ambient[0], 0);
  // g_a's red field and its intensity field: one message each, with the symbol, not one per channel.
  await openRgb(page, 'global-ambient-0');
  await type(page, 'global-ambient-0-value', '-5');
  assert.deepEqual(await messages(), ['g_a (global ambient), red: −5 is outside 0…1; set to 0']);
  assert.deepEqual((await state(page)).globalAmbient, [0, 0.05, 0.05]);
  await type(page, 'global-ambient-intensity-value', '-5');
  assert.deepEqual(await messages(), ['g_a (global ambient), intensity: −5 is outside 0…1; set to 0']);
  assert.deepEqual((await state(page)).globalAmbient, [0, 0, 0]);
  // A decimal comma is a decimal point; where the text still is no number, the message says to use a dot.
  await type(page, 'light-0-position-1-value', '1,5');
  assert.equal((await state(page)).lights[0].position[1], 1.5);
  assert.equal(await page.$eval('#light-0-position-1-value', (el) => el.value), '1.50');
  assert.deepEqual(await messages(), []);
  await type(page, 'light-0-position-1-value', '1.000,5');
  assert.deepEqual(await messages(), ['light 1 position, y: "1.000,5" is not a number from −20 to 20; kept 1.5. Type digits, with a dot for decimals (1.5).']);
  // A typed number is kept to the decimals the field shows, so the link and the field agree.
  await type(page, 'light-0-position-1-value', '-0.19403555987205384');
  assert.equal((await state(page)).lights[0].position[1], -0.19);
  // A good value applies; the shininess field is s itself, the slider log2 s.
  await type(page, 'shininess-value', '128');
  assert.equal((await state(page)).material.shininess, 128);
  assert.equal(await page.$eval('#shininess', (el) => el.value), '7');
  assert.deepEqual(await messages(), []);
  // A light's position: the slider covers ±5, the field the schema's ±20.
  assert.deepEqual(await page.$eval('#light-0-position-0', (el) => [el.min, el.max, el.step]), ['-5', '5', '0.01']);
  await type(page, 'light-0-position-0-value', '12');
  assert.equal((await state(page)).lights[0].position[0], 12);
  assert.equal(await page.$eval('#light-0-position-0-value', (el) => el.value), '12.00');
  // The arrows step the field; Ctrl+Z while typing is the field's own, not the page's.
  await page.focus('#shininess-value');
  await page.keyboard.press('ArrowUp');
  await settled(page);
  assert.equal((await state(page)).material.shininess, 129);
  const before = await state(page);
  await page.keyboard.type('5');
  await page.keyboard.down('Control');
  await page.keyboard.press('z');
  await page.keyboard.up('Control');
  await settled(page);
  assert.deepEqual(await state(page), before, 'Ctrl+Z in a number field does not undo the scene');
}));

test('reset puts one control back to the step\'s preset (button or double-click); Reset all the whole step', () => withPage('#preset=two-lights', async (page) => {
  const preset = await state(page);
  await page.evaluate(() => window.demo.set({
    material: { shininess: 5, diffuse: [1, 0, 0] }, transform: { rotate: [10, 20, 30] }, lights: [{}, { position: [3, 3, 3] }],
  }));
  await page.click('[aria-label="reset m_d diffuse"]');
  await settled(page);
  assert.deepEqual((await state(page)).material.diffuse, preset.material.diffuse);
  assert.equal((await state(page)).material.shininess, 5, 'only that control');
  await page.click('label[for="shininess"]', { count: 2 });
  await settled(page);
  assert.equal((await state(page)).material.shininess, preset.material.shininess, 'a double-click on the label');
  await page.click('#section-lights details.light:nth-of-type(2) > summary');
  await page.click('[aria-label="reset light 2 position"]');
  await settled(page);
  assert.deepEqual((await state(page)).lights[1].position, preset.lights[1].position);
  assert.notDeepEqual(await state(page), preset);
  await page.click('#reset-all');
  await settled(page);
  assert.deepEqual(await state(page), preset);
  await page.waitForFunction(() => !document.getElementById('step-counter').textContent.includes('changed'));
}));

test('undo and redo go back through 10 mixed changes exactly and forward again, by keys and buttons; the tour keys still work', () => withPage('', async (page) => {
  const states = [await state(page)];
  const record = async () => { await settled(page); states.push(await state(page)); };
  // 1: a slider drag: many input events, one change.
  for (const v of ['6.2', '6.4', '6.6', '6.8']) await setInput(page, 'shininess', v, { change: false });
  await page.$eval('#shininess', (el) => el.dispatchEvent(new Event('change', { bubbles: true })));
  await record();
  // 2: a drag with the mouse on the segments slider.
  const box = await (await page.$('#segments')).boundingBox();
  await page.mouse.move(box.x + box.width * 0.3, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.1, box.y + box.height / 2, { steps: 4 });
  await page.mouse.up();
  await record();
  await page.select('#preset', 'two-lights'); await record(); // 3: a preset
  await page.click('#term-ambient'); await record(); // 4: a checkbox
  await type(page, 'rotate-1-value', '45'); await record(); // 5: a typed number
  await setInput(page, 'global-ambient-picker', '#00ff00'); await record(); // 6: the picker
  await setInput(page, 'material-specular-intensity', '0.5'); await record(); // 7: an intensity
  await page.select('#mesh-kind', 'cube'); await record(); // 8: a menu
  await page.evaluate(() => window.demo.set({ camera: { yaw: 30 } })); await record(); // 9: set()
  await page.evaluate(() => { location.hash = '#preset=mirrored'; }); // 10: a link
  await page.waitForFunction(() => window.demo.get().mesh.kind === 'letter-f');
  await record();
  for (let i = 1; i < states.length; i++) assert.notDeepEqual(states[i], states[i - 1], `change ${i} changed the state`);

  await page.focus('#view');
  await page.evaluate(() => document.activeElement.blur());
  const press = async (...keys) => {
    for (const key of keys.slice(0, -1)) await page.keyboard.down(key);
    await page.keyboard.press(keys.at(-1));
    for (const key of keys.slice(0, -1).reverse()) await page.keyboard.up(key);
    await settled(page);
  };
  for (let i = states.length - 2; i >= 0; i--) {
    if (i === 4) await page.click('#undo'); else await press('Control', 'z');
    assert.deepEqual(await state(page), states[i], `undo to state ${i}`);
  }
  assert.equal(await page.$eval('#undo', (el) => el.disabled), true, 'nothing left to undo');
  for (let i = 1; i < states.length; i++) {
    if (i === 3) await page.click('#redo');
    else if (i % 2) await press('Control', 'Shift', 'Z');
    else await press('Control', 'y');
    assert.deepEqual(await state(page), states[i], `redo to state ${i}`);
  }
  assert.equal(await page.$eval('#redo', (el) => el.disabled), true);
  await page.evaluate(() => document.activeElement.blur());
  await press('ArrowRight');
  // The step after the linked one (mirrored): stepOf is 0-based, the counter 1-based.
  await page.waitForFunction((n) => document.getElementById('step-counter').textContent.startsWith(`Step ${n} `), {}, stepOf('mirrored') + 2);
}));

test('the tour\'s hint fits the device: keys on a desktop, taps and no key names on a phone (375×667, touch, a coarse pointer)', async () => {
  const hintOf = async (options) => {
    const { page, errors } = await openPage(session.browser, `${session.url}?size=256`, options);
    try {
      const shown = await page.evaluate(() => ({
        hint: document.getElementById('tour-hint').textContent,
        hidden: document.getElementById('tour-hint').hidden,
        coarse: window.matchMedia('(pointer: coarse)').matches,
      }));
      assert.deepEqual(errors, []);
      return shown;
    } finally {
      await page.close();
    }
  };
  const desktop = await hintOf({});
  assert.equal(desktop.coarse, false);
  assert.match(desktop.hint, /→ or Page Down.*click the picture.*P presents/);
  const PHONE = { width: 375, height: 667, deviceScaleFactor: 2, hasTouch: true, isMobile: true };
  const phone = await hintOf({ before: (p) => p.setViewport(PHONE) });
  assert.equal(phone.coarse, true, 'the emulated phone has a coarse pointer');
  assert.equal(phone.hidden, false);
  assert.match(phone.hint, /tap the picture/);
  assert.doesNotMatch(phone.hint, /→|←|Page ?(Down|Up)|\bP\b|\bkeys?\b|click|Enter|Esc/i);
});
