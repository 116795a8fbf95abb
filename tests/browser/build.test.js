// `npm run build` gives a static site that works from any sub-path and needs no network: build it,
// serve it under /course/phong/ from a plain file server, and compare with the dev server's picture.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { build } from 'vite';
import { compareWithReference, launchBrowser, openPage, screenshotCanvas, serveFolder } from './harness.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const PREFIX = '/course/phong/';

let outDir;
/** @type {(() => Promise<void>)|undefined} */
let stopServer;
let browser;
let origin;

before(async () => {
  outDir = mkdtempSync(path.join(tmpdir(), 'phong-build-'));
  await build({ root: ROOT, logLevel: 'error', build: { outDir, emptyOutDir: true } });
  ({ origin, close: stopServer } = await serveFolder(outDir, PREFIX));
  browser = await launchBrowser();
});

after(async () => {
  await browser?.close();
  await stopServer?.();
  if (outDir) rmSync(outDir, { recursive: true, force: true });
});

test('the built site works from a sub-path, loads nothing from elsewhere, and draws the same picture', async () => {
  const requests = [];
  const { page, errors } = await openPage(browser, `${origin}${PREFIX}index.html?size=512#preset=lecture`, {
    before: async (p) => p.on('request', (r) => requests.push(r.url())),
  });
  try {
    assert.deepEqual(errors, []);
    const foreign = requests.filter((url) => !url.startsWith(`${origin}${PREFIX}`) && !url.startsWith('data:'));
    assert.deepEqual(foreign, [], 'every request stays under the sub-path');
    const result = compareWithReference('lecture', await screenshotCanvas(page), { as: 'build-lecture', update: false });
    assert.ok(result.ok, result.report);
  } finally {
    await page.close();
  }
});
