// Practice on the page: a student opens it from the page or a link, answers by keyboard (wrong, then
// right), reads the feedback and the score; malformed answers get messages and count as no try; the
// pictures are the reference renderer's, pixel for pixel, and the same seed is the same exercise in
// node; Explore goes back to the scene as it was. The kinds' checkers are tested in tests/unit.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { PNG } from 'pngjs';
import { mat3, mat4 } from 'gl-matrix';
import { KINDS, kindById } from '../../src/practice/kinds.js';
import { renderPicture } from '../../src/practice/pictures.js';
import { parseNumber } from '../../src/practice/parse.js';
import { compareWithReference, openPage, startSession } from './harness.js';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

/** Opens the page at `hash` and waits for Practice with its pictures drawn. */
async function openPractice(hash) {
  const opened = await openPage(session.browser, session.url + hash);
  await opened.page.evaluate(() => window.demo.practice.ready());
  return opened;
}

const exerciseOf = (page) => page.evaluate(() => window.demo.practice.exercise());
const scoreOf = (page) => page.evaluate(() => window.demo.practice.score());
const feedbackOf = (page) => page.$eval('.practice-feedback', (el) => ({ className: el.className, text: el.textContent }));
/** The feedback of the next check: waits for the feedback's text to change from `before`. */
async function nextFeedback(page, before) {
  await page.waitForFunction((text) => {
    const el = document.querySelector('.practice-feedback');
    return el && el.textContent !== '' && el.textContent !== text;
  }, {}, before);
  return feedbackOf(page);
}
/** Presses Tab (Shift+Tab with `back`) until the focus is on `selector` (at most `limit` times). */
async function tabTo(page, selector, { back = false, limit = 30 } = {}) {
  for (let i = 0; i < limit; i++) {
    if (await page.evaluate((s) => document.activeElement?.matches(s), selector)) return;
    if (back) await page.keyboard.down('Shift');
    await page.keyboard.press('Tab');
    if (back) await page.keyboard.up('Shift');
  }
  assert.fail(`Tab never reached ${selector}`);
}
/** Types into the focused cell and the ones after it (Tab between), replacing what they held. */
async function typeCells(page, texts) {
  for (const [i, text] of texts.entries()) {
    await page.keyboard.down('Control');
    await page.keyboard.press('a');
    await page.keyboard.up('Control');
    await page.keyboard.press('Backspace');
    await page.keyboard.type(text);
    if (i < texts.length - 1) await page.keyboard.press('Tab');
  }
}
/** A canvas of the page as a PNG (its 2D pixels, exactly as drawn). */
const canvasPngs = (page, selector) => page.$$eval(selector, (canvases) => canvases.map((c) => ({
  width: c.width, height: c.height, data: Array.from(c.getContext('2d').getImageData(0, 0, c.width, c.height).data),
}))).then((images) => images.map(({ width, height, data }) => {
  const png = new PNG({ width, height });
  png.data.set(data);
  return png;
}));

/** The matrix block `name` of a prompt, read back as numbers, row by row. */
const matrixOf = (exercise, name) => exercise.prompt.find((b) => b.type === 'matrix' && b.label === name).rows
  .map((row) => row.map((cell) => parseNumber(cell).value));
/** M⁻¹ with gl-matrix (3×3 or 4×4), from M row by row; the result row by row. */
function inverseOf(rows) {
  const n = rows.length;
  const m = n === 3 ? mat3 : mat4;
  const columnMajor = rows[0].flatMap((_, c) => rows.map((row) => row[c]));
  const out = m.invert(m.create(), /** @type {any} */ (m.fromValues)(...columnMajor));
  return rows.map((_, r) => rows.map((__, c) => out[c * n + r]));
}
/** (M⁻¹)ᵀ, row by row. */
const inverseTranspose = (rows) => inverseOf(rows)[0].map((_, c) => inverseOf(rows).map((row) => row[c]));
const decimals = (rows, k = 1) => rows.flat().map((x) => String(Math.round(k * x * 1e4) / 1e4));

test('the same seed gives the same exercise in the browser and in node', async () => {
  const { page, errors } = await openPage(session.browser, session.url);
  try {
    for (const kind of KINDS) {
      for (const seed of [1, 4242, 999999]) {
        const inBrowser = await page.evaluate((k, s) => window.demo.practice.generate(k, s), kind.id, seed);
        assert.deepEqual(inBrowser, JSON.parse(JSON.stringify(kind.generate(seed))), `${kind.id}, seed ${seed}`);
      }
    }
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

test('Practice by keyboard: open it from the page, answer wrong, then right, and see the score', async () => {
  const { page, errors } = await openPage(session.browser, `${session.url}#preset=lecture`);
  try {
    await page.evaluate(() => window.demo.set({ material: { shininess: 20 } })); // an edit that Ctrl+Z would undo
    const stateBefore = await page.evaluate(() => window.demo.get());
    await page.focus('#practice-link');
    await page.keyboard.press('Enter');
    await page.waitForFunction(() => window.demo.practice.on());
    await page.evaluate(() => window.demo.practice.ready());
    assert.match(await page.evaluate(() => location.hash), /^#practice=normal-matrix&seed=\d{1,6}$/);
    assert.equal(await page.evaluate(() => document.activeElement.textContent), 'Compute N', 'the focus is on the exercise');
    assert.equal(await page.$eval('#practice-link', (a) => a.getAttribute('aria-current')), 'page');
    assert.equal(await page.$eval('main.layout', (m) => m.hidden), true);

    const exercise = await exerciseOf(page);
    const M = matrixOf(exercise, 'M');
    await tabTo(page, '.practice-cell');
    // A common mistake that is wrong whatever M is (N = M is right for a uniform scale): M⁻¹.
    await typeCells(page, decimals(inverseOf(M)));
    await page.keyboard.press('Enter');
    let feedback = await nextFeedback(page, '');
    assert.match(feedback.className, /\bwrong\b/);
    assert.match(feedback.text, /✗ Not right\. That is M⁻¹ — N is its transpose/);
    assert.deepEqual(await scoreOf(page), { tried: 1, right: 0, firstTry: 0 });
    assert.equal(await page.$eval('.practice-solution', (s) => s.hidden), true, 'a wrong answer does not give the answer away');

    // The page's keys rest in Practice: the arrows and PageDown do not move the tour, P does not present, K
    // does not play, Ctrl+Z does not undo (the focus on the exercise's title, where they would act otherwise).
    await page.focus('#practice-exercise h3');
    for (const key of ['ArrowRight', 'PageDown', 'p', 'k']) await page.keyboard.press(key);
    await page.keyboard.down('Control');
    await page.keyboard.press('z');
    await page.keyboard.up('Control');
    assert.deepEqual(await page.evaluate(() => window.demo.get()), stateBefore);
    assert.equal(await page.evaluate(() => window.demo.playing() || document.documentElement.classList.contains('presenting')), false);

    // A hint on request: it takes the focus, so a screen reader reads it.
    await tabTo(page, '.practice-hint');
    await page.keyboard.press('Enter');
    assert.equal(await page.evaluate(() => document.activeElement.textContent), exercise.hints[0]);
    assert.match(await page.$eval('.practice-hint', (b) => b.textContent), new RegExp(`Hint \\(${exercise.hints.length - 1} left\\)`));
    await page.focus('.practice-check');

    // Right: twice (M⁻¹)ᵀ, computed here with gl-matrix, typed over the first answer.
    await tabTo(page, '[aria-label="N row 1, column 1"]', { back: true });
    await typeCells(page, decimals(inverseTranspose(M), 2));
    await page.keyboard.press('Enter');
    feedback = await nextFeedback(page, feedback.text);
    assert.match(feedback.className, /\bright\b/);
    assert.match(feedback.text, /✓ Right\. Your N is 2·\(M⁻¹\)ᵀ/);
    assert.equal(await page.$eval('.practice-solution', (s) => s.hidden), false, 'the answer, step by step');
    assert.deepEqual(await scoreOf(page), { tried: 1, right: 1, firstTry: 0 });
    assert.match(await page.$eval('.practice-score', (p) => p.textContent), /1 of 1 exercise right, 0 on the first try/);

    // The score stays for the session (sessionStorage): a reload keeps it.
    await page.reload({ waitUntil: 'load' });
    await page.waitForFunction(() => window.demo?.practice.on());
    await page.evaluate(() => window.demo.practice.ready());
    assert.deepEqual(await scoreOf(page), { tried: 1, right: 1, firstTry: 0 });

    // The kinds are tabs: the arrow keys move between them, and the link follows.
    await page.focus('[role=tab][aria-selected=true]');
    await page.keyboard.press('ArrowRight');
    await page.waitForFunction(() => location.hash.startsWith('#practice=which-picture&seed='));
    assert.equal(await page.evaluate(() => document.activeElement.id), 'practice-tab-which-picture');
    await page.keyboard.press('End');
    await page.waitForFunction(() => location.hash.startsWith('#practice=inverse&seed='));
    assert.equal(await page.$eval('#practice-tab-inverse', (t) => t.getAttribute('aria-selected')), 'true');
    assert.equal((await exerciseOf(page)).kind, 'inverse');
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

test('malformed typed answers each get a message naming the cell, and count as no try', async () => {
  const { page, errors } = await openPractice('#practice=normal-matrix&seed=11');
  try {
    const nine = ['1', '0', '0', '0', '1/2', '0', '0', '0', '2'];
    const cases = [
      ['nothing typed', Array(9).fill(''), /Row 1, column 1 is empty/],
      ['"abc"', ['abc', ...nine.slice(1)], /Row 1, column 1: "abc" is not a number/],
      ['"1//2"', [...nine.slice(0, 4), '1//2', ...nine.slice(5)], /Row 2, column 2: "1\/\/2" is not a number/],
      ['1e309', [...nine.slice(0, 8), '1e309'], /Row 3, column 3: "1e309" is too large/],
      ['nine numbers with one missing', [...nine.slice(0, 5), '', ...nine.slice(6)], /Row 2, column 3 is empty/],
    ];
    let text = '';
    for (const [name, cells, message] of cases) {
      await page.$$eval('.practice-cell', (inputs, values) => inputs.forEach((input, i) => { input.value = values[i]; }), cells);
      await page.click('.practice-check');
      const feedback = await nextFeedback(page, text);
      text = feedback.text;
      assert.match(feedback.className, /\bunread\b/, name);
      assert.match(feedback.text, /Could not read the answer\./, name);
      assert.match(feedback.text, message, name);
    }
    assert.deepEqual(await scoreOf(page), { tried: 0, right: 0, firstTry: 0 }, 'an answer that could not be read is not a try');

    // The other forms: a channel, and a point never chosen.
    await page.goto(`${session.url}#practice=light-pixel&seed=11`);
    await page.waitForFunction(() => window.demo?.practice.on());
    await page.evaluate(() => window.demo.practice.ready());
    await page.$$eval('.practice-cell', (inputs) => inputs.forEach((input, i) => { input.value = ['0.5', 'abc', ''][i]; }));
    await page.click('.practice-check');
    const channels = await nextFeedback(page, '');
    assert.match(channels.text, /green/i);
    assert.match(channels.text, /blue/i);
    await page.goto(`${session.url}#practice=highlight&seed=11`);
    await page.waitForFunction(() => window.demo?.practice.on());
    await page.evaluate(() => window.demo.practice.ready());
    await page.click('.practice-check');
    assert.match((await nextFeedback(page, '')).className, /\bunread\b/);
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

test('a practice link opens one exercise; a bad one says why and opens another', async () => {
  const { page, errors } = await openPractice('#practice=inverse&seed=4242');
  try {
    const exercise = await exerciseOf(page);
    assert.equal(exercise.kind, 'inverse');
    assert.equal(exercise.seed, 4242);
    assert.deepEqual(exercise, JSON.parse(JSON.stringify(kindById('inverse').generate(4242))));
    assert.equal(await page.evaluate(() => location.hash), '#practice=inverse&seed=4242', 'the link stays as it was');
    assert.match(await page.$eval('.practice-seed', (s) => s.textContent), /Exercise 4242/);

    await page.goto(`${session.url}#practice=nope&seed=abc&x=1`);
    await page.waitForFunction(() => window.demo?.practice.on());
    await page.evaluate(() => window.demo.practice.ready());
    const messages = await page.$$eval('#practice .messages li', (items) => items.map((li) => li.textContent));
    assert.equal(messages.length, 3, messages.join('\n'));
    assert.match(messages.join('\n'), /no exercise kind "nope"; opened 'normal-matrix'/);
    assert.match(messages.join('\n'), /seed "abc" is not a whole number from 1 to 999999; drew a new exercise/);
    assert.match(messages.join('\n'), /unknown parameter 'x' ignored/);
    const fallback = await exerciseOf(page);
    assert.equal(fallback.kind, 'normal-matrix');
    assert.equal(await page.evaluate(() => location.hash), `#practice=normal-matrix&seed=${fallback.seed}`, 'the link now names what is shown');
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

test('Explore goes back to the scene as it was, and Back returns to the exercise', async () => {
  const { page, errors } = await openPage(session.browser, `${session.url}#preset=mirrored`);
  try {
    await page.evaluate(() => window.demo.set({ material: { shininess: 9 } }));
    const state = await page.evaluate(() => window.demo.get());
    await page.click('#practice-link');
    await page.waitForFunction(() => window.demo.practice.on());
    await page.evaluate(() => window.demo.practice.ready());
    const exerciseHash = await page.evaluate(() => location.hash);
    await page.click('#explore-link');
    await page.waitForFunction(() => !window.demo.practice.on());
    await page.evaluate(() => window.demo.settled());
    assert.equal(await page.evaluate(() => location.hash), '#v=3&preset=mirrored&state={%22material%22:{%22shininess%22:9}}');
    assert.deepEqual(await page.evaluate(() => window.demo.get()), state);
    assert.equal(await page.$eval('main.layout', (m) => m.hidden), false);
    assert.equal(await page.$eval('#practice', (m) => m.hidden), true);
    assert.equal(await page.$eval('#explore-link', (a) => a.getAttribute('aria-current')), 'page');
    await page.goBack();
    await page.waitForFunction(() => window.demo.practice.on());
    assert.equal(await page.evaluate(() => location.hash), exerciseHash);
    await page.goBack();
    await page.waitForFunction(() => !window.demo.practice.on());
    assert.deepEqual(await page.evaluate(() => window.demo.get()), state);
    // A scene change whose link is not written yet, then a practice link: the link the reader followed stays
    // in the address bar (the scene's URL write waits until Practice is left), even when the page is hidden.
    await page.evaluate(() => window.demo.set({ material: { shininess: 10 } }));
    await page.evaluate(() => { location.hash = '#practice=inverse&seed=5'; });
    await page.waitForFunction(() => window.demo.practice.on());
    await page.evaluate(() => window.demo.practice.ready());
    await page.evaluate(() => window.dispatchEvent(new Event('pagehide')));
    assert.equal(await page.evaluate(() => location.hash), '#practice=inverse&seed=5');
    assert.match(await page.$eval('#explore-link', (a) => a.getAttribute('href')), /%22shininess%22:10/, 'Explore leads to the latest scene');
    await page.goBack();
    await page.waitForFunction(() => !window.demo.practice.on());
    // Back to the scene: its state as it was left, and the address says so.
    assert.equal(await page.evaluate(() => window.demo.get().material.shininess), 10);
    assert.equal(await page.evaluate(() => location.hash), '#v=3&preset=mirrored&state={%22material%22:{%22shininess%22:10}}');
    // Back in Explore, the tour's keys work again.
    await page.focus('#view');
    await page.keyboard.press('PageDown');
    await page.waitForFunction(() => !location.hash.includes('mirrored'));
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

test('which picture is right? The pictures are the reference renderer\'s and match their reference images', async () => {
  // Seed 3: a teapot stretched and turned, drawn with M, with N and with object-space normals (looked at).
  const { page, errors } = await openPractice('#practice=which-picture&seed=3');
  try {
    const exercise = await exerciseOf(page);
    const options = exercise.form.options;
    const shown = await canvasPngs(page, '.practice-choice canvas');
    assert.equal(shown.length, options.length);
    for (const [i, option] of options.entries()) {
      const expected = renderPicture(option.picture);
      assert.ok(Buffer.from(expected.rgba).equals(shown[i].data), `picture ${option.label}: the page's pixels are node's`);
      const result = compareWithReference(`practice-which-picture-3-${option.label}`, shown[i]);
      assert.ok(result.ok, result.report);
    }
    // Pick the right one with the keyboard: the arrows move through the radio group, Space picks.
    const right = options.findIndex((o) => o.picture.normals === 'correct');
    await page.focus('.practice-choice input');
    for (let i = 0; i < right; i++) await page.keyboard.press('ArrowRight');
    await page.keyboard.press('Space');
    await tabTo(page, '.practice-check');
    await page.keyboard.press('Enter');
    const feedback = await nextFeedback(page, '');
    assert.match(feedback.className, /\bright\b/);
    // The answer shows each picture's normal-error view.
    await page.evaluate(() => window.demo.practice.ready());
    const errorViews = await page.$$eval('.practice-solution canvas', (cs) => cs.length);
    assert.equal(errorViews, options.length);
    const views = await canvasPngs(page, '.practice-solution canvas');
    for (const [i, view] of views.entries()) {
      const result = compareWithReference(`practice-which-picture-3-error-${i + 1}`, view);
      assert.ok(result.ok, result.report);
    }
    assert.deepEqual(await scoreOf(page), { tried: 1, right: 1, firstTry: 1 });
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

test('predict the highlight with the arrow keys; a click on the diffuse maximum is wrong', async () => {
  const { page, errors } = await openPractice('#practice=highlight&seed=7');
  try {
    const exercise = await exerciseOf(page);
    const picture = exercise.form.picture;
    // Where the highlight is, found here: the brightest pixel of the specular term alone.
    const terms = { ambient: false, diffuse: false, specular: true };
    const specularOnly = renderPicture({ ...picture, state: { ...picture.state, terms } });
    const brightest = (image) => {
      let best = 0;
      for (let i = 1; i < image.width * image.height; i++) {
        const sum = (k) => image.rgba[4 * k] + image.rgba[4 * k + 1] + image.rgba[4 * k + 2];
        if (sum(i) > sum(best)) best = i;
      }
      return { x: best % image.width, y: Math.floor(best / image.width) };
    };
    const target = brightest(specularOnly);
    // First the mistake: the brightest point of the picture as shown (ambient + diffuse) faces the light.
    const lit = brightest(renderPicture(picture));
    const box = await (await page.$('.practice-point canvas')).boundingBox();
    const scale = box.width / picture.size;
    await page.mouse.click(box.x + (lit.x + 0.5) * scale, box.y + (lit.y + 0.5) * scale);
    let feedback = await nextFeedback(page, '');
    assert.match(feedback.className, /\bwrong\b/);
    assert.match(feedback.text, /diffuse maximum/);
    // The point the page took from the click (a mouse event's position is whole CSS pixels: within a pixel of it).
    const pointText = () => page.$eval('.practice-point + .hint', (p) => p.textContent);
    const [, x, y] = /Your point: x (\d+), y (\d+) /.exec(await pointText()).map(Number);
    assert.ok(Math.abs(x - lit.x) <= 1 && Math.abs(y - lit.y) <= 1, `clicked (${lit.x}, ${lit.y}), took (${x}, ${y})`);

    // Then the keyboard, from the point clicked: Shift+arrows by 10 pixels and arrows by 1 to the target, and Enter.
    await page.focus('.practice-point canvas');
    const moves = [[target.x - x, 'ArrowRight', 'ArrowLeft'], [target.y - y, 'ArrowDown', 'ArrowUp']];
    for (const [delta, forward, backward] of moves) {
      const key = delta >= 0 ? forward : backward;
      for (let i = 0; i < Math.floor(Math.abs(delta) / 10); i++) {
        await page.keyboard.down('Shift');
        await page.keyboard.press(key);
        await page.keyboard.up('Shift');
      }
      for (let i = 0; i < Math.abs(delta) % 10; i++) await page.keyboard.press(key);
    }
    assert.match(await pointText(), new RegExp(`Your point: x ${target.x}, y ${target.y} `));
    await page.keyboard.press('Enter');
    feedback = await nextFeedback(page, feedback.text);
    assert.match(feedback.className, /\bright\b/, feedback.text);
    assert.match(feedback.text, /px from the maximum/);
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

test('light a pixel and invert a matrix, typed by keyboard, on the page', async () => {
  const { page, errors } = await openPractice('#practice=light-pixel&seed=5');
  try {
    // The key is the float64 equation's (tests/unit/practice-light-pixel.test.js recomputes it by hand);
    // here the page's round trip: typed on 0–255, read, checked, answered.
    const { key } = await exerciseOf(page);
    await tabTo(page, '.practice-cell');
    await typeCells(page, key.rgb.map((x) => String(Math.round(255 * x))));
    await page.keyboard.press('Tab');
    await page.keyboard.press('End'); // the scale's last option: 0 to 255
    await tabTo(page, '.practice-check');
    await page.keyboard.press('Enter');
    const feedback = await nextFeedback(page, '');
    assert.match(feedback.className, /\bright\b/, feedback.text);

    await page.goto(`${session.url}#practice=inverse&seed=12`);
    await page.waitForFunction(() => window.demo?.practice.on());
    await page.evaluate(() => window.demo.practice.ready());
    const exercise = await exerciseOf(page);
    const M = matrixOf(exercise, 'M');
    assert.equal(M.length, exercise.form.size);
    const inverse = inverseOf(M);
    // Pasted into the first cell, the numbers fill the grid (a matrix copied from notes).
    await page.$eval('.practice-cell', (cell, text) => {
      const data = new DataTransfer();
      data.setData('text', text);
      cell.dispatchEvent(new ClipboardEvent('paste', { clipboardData: data, bubbles: true, cancelable: true }));
    }, `[${decimals(inverse).join(', ')}]`);
    assert.deepEqual(await page.$$eval('.practice-cell', (cells) => cells.map((c) => c.value)), decimals(inverse));
    await page.focus('.practice-cell');
    await page.keyboard.press('Enter');
    assert.match((await nextFeedback(page, '')).className, /\bright\b/);
    assert.deepEqual(await scoreOf(page), { tried: 2, right: 2, firstTry: 2 });
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

test('in German (?lang=de) Practice speaks German, an answer typed with decimal commas is right, and the link is ?lang=en\'s', async () => {
  /** The link "Copy link" copies, caught on its way to the clipboard. */
  const copied = async (page) => {
    await page.evaluate(() => {
      window.copiedLink = null;
      Object.defineProperty(navigator, 'clipboard', { configurable: true, value: { writeText: async (text) => { window.copiedLink = text; } } });
      document.querySelectorAll('.practice-meta button')[1].click();
    });
    await page.waitForFunction(() => window.copiedLink !== null);
    return page.evaluate(() => window.copiedLink);
  };
  const hash = '#practice=inverse&seed=4'; // a rotation by 60°: M⁻¹ has 1/2 and √3/2
  const { page, errors } = await openPractice(`?lang=de${hash}`);
  const english = await openPractice(`?lang=en${hash}`);
  try {
    assert.equal(await page.evaluate(() => document.documentElement.lang), 'de');
    assert.equal(await page.$eval('#practice-title', (el) => el.textContent), 'Üben');
    const exercise = await exerciseOf(page);
    assert.match(exercise.prompt[0].text, /^M ist eine Drehung um die [xyz]-Achse\. Gib M⁻¹ ein/);
    assert.equal(await page.$eval('[role=tab][aria-selected=true]', (tab) => tab.textContent), 'Inverse');

    // A malformed cell: the message names the forms as a German reader writes them.
    await tabTo(page, '.practice-cell');
    await typeCells(page, ['abc']);
    await page.keyboard.press('Enter');
    let feedback = await nextFeedback(page, '');
    assert.match(feedback.className, /\bunread\b/);
    assert.match(feedback.text, /Zeile 1, Spalte 1: „abc“ ist keine Zahl; gib eine Dezimalzahl \(0,25\)/);

    // M⁻¹ typed to 3 decimals with a decimal comma: 0,500 and 0,866.
    const typed = exercise.key.inverse.flat().map((x) => x.toFixed(3).replace('.', ','));
    assert.ok(typed.includes('0,866') && typed.includes('0,500'), typed.join(' '));
    await page.focus('.practice-cell');
    await typeCells(page, typed);
    await page.keyboard.press('Enter');
    feedback = await nextFeedback(page, feedback.text);
    assert.match(feedback.className, /\bright\b/, feedback.text);
    assert.match(feedback.text, /^✓ Richtig\. M⁻¹ = R\(/);
    assert.match(await page.$eval('.practice-score', (p) => p.textContent), /^In dieser Sitzung: 1 von 1 Aufgabe richtig/);

    // The same exercise, the same link, in both languages; no language in it.
    assert.equal(await page.evaluate(() => location.hash), hash);
    assert.equal(await english.page.evaluate(() => location.hash), hash);
    assert.deepEqual((await exerciseOf(english.page)).key, exercise.key);
    const link = await copied(page);
    assert.equal(link, await copied(english.page));
    assert.equal(link, `${session.url}${hash}`);
    assert.deepEqual(errors, []);
    assert.deepEqual(english.errors, []);
  } finally {
    await page.close();
    await english.page.close();
  }
});
