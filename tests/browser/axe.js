// axe-core's rules over a page, run inside the page itself.
//
// @axe-core/puppeteer is not used: before it injects axe it gives each frame one second of wall
// clock to answer `document.readyState`, and throws "Page/Frame is not ready" when a busy machine
// keeps the page's main thread longer than that. Our pages hold no iframes, so one axe.run in the
// top document sees everything, and puppeteer's own evaluate waits for the page however long it takes.
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';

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
