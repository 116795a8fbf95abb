// axe-core's rules over a page, run inside the page itself.
//
// @axe-core/puppeteer is not used: before it injects axe it gives each frame one second of wall
// clock to answer `document.readyState`, and throws "Page/Frame is not ready" when a busy machine
// keeps the page's main thread longer than that. Our pages hold no iframes, so one axe.run in the
// top document sees everything, and puppeteer's own evaluate waits for the page however long it takes.
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { openPage } from './harness.js';

const AXE_SOURCE = readFileSync(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');

/**
 * Every axe rule the options enable, over the page's whole document.
 * @param {import('puppeteer').Page} page
 * @param {object} [options] axe.run's options, e.g. `{ rules: { 'target-size': { enabled: true } } }`
 * @returns {Promise<import('axe-core').AxeResults>}
 */
export async function axeScan(page, options = {}) {
  if (!(await page.evaluate(() => 'axe' in window))) await page.evaluate(AXE_SOURCE);
  return page.evaluate((opts) => /** @type {any} */ (window).axe.run(document, opts), options);
}

/** Opens every <details> on the page (sections, lights, panels) and waits for the panels to fill. */
export async function openEverything(page) {
  await page.evaluate(() => { for (const d of document.querySelectorAll('details')) d.open = true; });
  await page.evaluate(() => window.demo.settled());
}

/** Selects the canvas' centre pixel with a click, as a person would, and waits for the inspector to show it. */
export async function selectCentrePixel(page) {
  const box = await (await page.$('#view')).boundingBox();
  await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
  await page.waitForFunction(() => window.demo.inspected()?.pixel);
  await page.evaluate(() => window.demo.settled());
}

/**
 * The states the page is scanned in: `hash` opens it, `prepare` brings it to the state, and `shows`
 * is a selector that must then be visible, so a scan never passes over a panel that failed to appear.
 * One line each; add a setup here to scan another state of the page.
 */
const SETUPS = [
  { name: 'the default page, every panel open, a pixel selected', hash: '', shows: '#inspector table',
    prepare: async (page) => { await openEverything(page); await selectCentrePixel(page); } },
  { name: 'matrix-stack: the arm and the stack listing', hash: '#preset=matrix-stack', shows: '#stack li', prepare: openEverything },
  { name: 'normal-error: its legend', hash: '#preset=normal-error', shows: '#legend:not([hidden])', prepare: openEverything },
  { name: 'two-lights: both lights open', hash: '#preset=two-lights', shows: '#light-1-position-0', prepare: openEverything },
  { name: 'in the tour: the next step, then changed (Reset shown)', hash: '#step=3', shows: '#tour-reset',
    prepare: async (page) => {
      const counter = await page.$eval('#step-counter', (el) => el.textContent);
      await page.click('#tour-next');
      // Step 4: the counter says another step (in any language), and the URL names step 4's preset.
      await page.waitForFunction((shown) => document.getElementById('step-counter').textContent !== shown, {}, counter);
      await page.evaluate(() => window.demo.set({ material: { shininess: 9 } }));
      await openEverything(page);
    } },
  // Practice, each kind with a hint, a checked (empty, so unread) answer, and the answer shown.
  ...['normal-matrix', 'which-picture', 'light-pixel', 'highlight', 'inverse'].map((kind) => ({
    name: `practice: ${kind}, a hint, an answer checked and the answer shown`, hash: `#practice=${kind}&seed=7`,
    shows: '.practice-solution:not([hidden]) h4',
    prepare: async (page) => {
      await page.evaluate(() => window.demo.practice.ready());
      await page.click('.practice-hint');
      await page.click('.practice-check');
      await page.waitForSelector('.practice-feedback > p');
      await page.click('.practice-show');
      await page.evaluate(() => window.demo.practice.ready());
    },
  })),
  { name: 'presentation mode', hash: '?present#preset=non-uniform-scale', shows: '#step-values dt', prepare: (page) => page.evaluate(() => window.demo.settled()) },
];

const TARGET_SIZE = 'target-size';
const TD_HEADERS = 'td-has-header';

/** One line per violation: its rule, what it asks, and the elements that break it. */
const describeViolations = (violations) => violations.map((v) =>
  `${v.id} (${v.impact}): ${v.help}\n    ${v.nodes.map((n) => n.target.join(' ')).join('\n    ')}`).join('\n');

/**
 * The scans: every setup in both themes (the system's colour scheme picks the theme), every rule, colour
 * contrast included, in one language of the page.
 * @param {() => {browser: import('puppeteer').Browser, url: string}} session the test file's session, once started
 * @param {string} language ?lang= (English: no query)
 */
export function axeTests(session, language) {
  const opened = (hash) => (language === 'en' ? hash : hash.startsWith('?') ? `?lang=${language}&${hash.slice(1)}` : `?lang=${language}${hash}`);
  for (const scheme of /** @type {const} */ (['dark', 'light'])) for (const setup of SETUPS) {
  test(`axe finds no accessibility violations in ${language}, the ${scheme} theme: ${setup.name}`, async () => {
    const { page, errors } = await openPage(session().browser, session().url + opened(setup.hash), { scheme });
    try {
      await setup.prepare(page);
      await page.waitForSelector(setup.shows, { visible: true });
      assert.equal(await page.evaluate(() => document.documentElement.dataset.theme), scheme, 'the theme scanned');
      assert.equal(await page.evaluate(() => document.documentElement.lang), language, 'the language scanned');
      // Every default rule, and two that axe leaves off by default (Lighthouse runs both): WCAG 2.2's
      // target size, and a header for every cell of a data table larger than 3×3 (the 4×4 matrices).
      const rules = { [TARGET_SIZE]: { enabled: true }, [TD_HEADERS]: { enabled: true } };
      const results = await axeScan(page, { rules });
      assert.equal(results.violations.length, 0, `axe violations:\n${describeViolations(results.violations)}`);
      const ran = (id) => [...results.passes, ...results.incomplete, ...results.inapplicable].some((rule) => rule.id === id);
      assert.ok(ran(TARGET_SIZE) && ran(TD_HEADERS), 'axe ran the target-size and td-has-header rules');
      if (setup.name.startsWith('the default page')) {
        assert.ok(results.passes.some((rule) => rule.id === TD_HEADERS), 'the 4×4 matrices were checked for headers');
      }
      assert.ok(results.passes.some((rule) => rule.id === 'color-contrast'), 'axe checked the colours\' contrast');
      console.log(`${language}, ${scheme}, ${setup.name}: ${results.passes.length} rules pass`);
      assert.deepEqual(errors, []);
    } finally {
      await page.close();
    }
  });
}
}
