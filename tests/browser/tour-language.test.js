// The tour in the reader's language: under ?lang=es the built-in tour's box shows the Spanish title and
// caption of each step, and Next moves on in Spanish; a lecture an instructor wrote (?lecture=) is shown
// as its author wrote it, in English under ?lang=de, with only the page's own words (the counter, the
// buttons) in German; a screen reader is told each new step's number and title, in Spanish. The messages
// themselves are checked in node: tests/unit/tour-messages.test.js.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { openPage, startSession } from './harness.js';
import { SOURCE, setLanguage } from '../../src/i18n/i18n.js';
import { BUILTIN_STEPS } from '../../src/lecture/builtin.js';

const GOLDEN = 'tests/golden/lectures/week-6.json';
const week6 = JSON.parse(readFileSync(new URL('../golden/lectures/week-6.json', import.meta.url), 'utf8'));

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

/** The tour's box as the audience reads it. */
const box = (page) => page.evaluate(() => ({
  counter: document.getElementById('step-counter')?.textContent,
  section: document.querySelector('#tour .tour-section')?.textContent,
  title: document.getElementById('step-title')?.textContent,
  caption: document.getElementById('caption')?.textContent,
  next: document.getElementById('tour-next')?.textContent,
}));

/** What the built-in tour's steps say in a language, as node's messages have them. */
function stepsIn(/** @type {string} */ code, /** @type {number} */ count) {
  setLanguage(code);
  try {
    return BUILTIN_STEPS.slice(0, count).map((s) => ({ title: s.title, caption: s.caption, section: s.section }));
  } finally { setLanguage(SOURCE); }
}

test('?lang=es: the tour\'s box shows step 1\'s Spanish title and caption, and after Next step 2\'s', async () => {
  const spanish = stepsIn('es', 2);
  assert.equal(spanish[0].title, 'Los tres términos: ambiental, difuso, especular');
  const { page, errors } = await openPage(session.browser, `${session.url}?size=160&lang=es`);
  try {
    let shown = await box(page);
    assert.equal(shown.title, spanish[0].title);
    assert.equal(shown.caption, spanish[0].caption);
    assert.equal(shown.section, spanish[0].section);
    assert.equal(shown.counter, `Paso 1 de ${BUILTIN_STEPS.length}`);
    assert.equal(shown.next, 'Siguiente →');
    await page.click('#tour-next');
    await page.waitForFunction(() => document.getElementById('step-counter')?.textContent?.startsWith('Paso 2 '));
    await page.evaluate(() => window.demo.settled());
    shown = await box(page);
    assert.equal(shown.title, spanish[1].title);
    assert.equal(shown.caption, spanish[1].caption);
    assert.notEqual(shown.title, BUILTIN_STEPS[1].title, 'not the English title');
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

test('?lang=es: a new step\'s number and title are said once in the status region, not as the page opens or on a change', async () => {
  const spanish = stepsIn('es', 2);
  const { page, errors } = await openPage(session.browser, `${session.url}?size=160&lang=es`);
  try {
    const said = () => page.evaluate(() => window.said.slice());
    await page.evaluate(() => {
      const region = document.getElementById('step-announcement');
      window.said = [];
      new MutationObserver(() => window.said.push(region.textContent))
        .observe(region, { childList: true, characterData: true, subtree: true });
    });
    assert.equal(await page.$eval('#step-announcement', (el) => `${el.getAttribute('role')} "${el.textContent}"`), 'status ""', 'nothing said as the page opens');
    await page.click('#tour-next');
    await page.waitForFunction(() => window.said.length > 0);
    await page.evaluate(() => window.demo.settled());
    assert.deepEqual(await said(), [`Paso 2 de ${BUILTIN_STEPS.length}: ${spanish[1].title}`]);
    // A change within the step (the counter says "changed") is not a new step.
    await page.evaluate(() => window.demo.set({ material: { shininess: 8 } }));
    await page.waitForFunction(() => document.getElementById('tour-reset') && !document.getElementById('tour-reset').hidden);
    await page.evaluate(() => window.demo.settled());
    assert.equal((await said()).length, 1, 'a change in the step says nothing here');
    await page.click('#tour-previous');
    await page.waitForFunction(() => window.said.length > 1);
    await page.evaluate(() => window.demo.settled());
    assert.deepEqual((await said()).slice(1), [`Paso 1 de ${BUILTIN_STEPS.length}: ${spanish[0].title}`]);
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

test('?lecture= under ?lang=de: the instructor\'s lecture keeps its own English title and caption', async () => {
  const { page, errors } = await openPage(session.browser, `${session.url}?size=160&lang=de&lecture=${GOLDEN}`);
  try {
    await page.waitForFunction((title) => document.getElementById('step-title')?.textContent === title, {}, week6.steps[0].title);
    const shown = await box(page);
    assert.equal(shown.title, week6.steps[0].title);
    assert.equal(shown.caption, week6.steps[0].caption);
    assert.equal(shown.counter, `Schritt 1 von ${week6.steps.length}`, 'the page\'s own words are German');
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});
