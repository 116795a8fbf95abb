// `npm run build` gives a static site that works from any sub-path and needs no network: build it,
// serve it under /course/phong/ from a plain file server, and compare with the dev server's picture.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { createServer } from 'node:http';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { build } from 'vite';
import { compareWithReference, launchBrowser, openPage, screenshotCanvas } from './harness.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const PREFIX = '/course/phong/';
const TYPES = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css' };

let outDir;
let server;
let browser;
let origin;

before(async () => {
  outDir = mkdtempSync(path.join(tmpdir(), 'phong-build-'));
  await build({ root: ROOT, logLevel: 'error', build: { outDir, emptyOutDir: true } });
  server = createServer((request, response) => {
    const { pathname } = new URL(request.url, 'http://localhost');
    const relative = pathname.startsWith(PREFIX) ? pathname.slice(PREFIX.length) || 'index.html' : null;
    const file = relative && path.resolve(outDir, relative);
    if (!file || !file.startsWith(outDir)) return response.writeHead(404).end();
    try {
      response.writeHead(200, { 'content-type': TYPES[path.extname(file)] ?? 'application/octet-stream' }).end(readFileSync(file));
    } catch {
      response.writeHead(404).end();
    }
  });
  await new Promise((resolve) => { server.listen(0, '127.0.0.1', resolve); });
  origin = `http://127.0.0.1:${server.address().port}`;
  browser = await launchBrowser();
});

after(async () => {
  await browser?.close();
  await new Promise((resolve) => { if (server) server.close(resolve); else resolve(); });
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
