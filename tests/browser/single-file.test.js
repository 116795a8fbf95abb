// `npm run build`'s single file, dist/phong-lighting.html: the whole page in one HTML file that works
// opened from disk (file://) and from a plain file server, and requests nothing but itself. And the
// multi-file build's index.html, which Chrome leaves blank from disk, says so and names the single file.
// Both builds are in the run's one folder, as `npm run build` puts them into dist/.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readFileSync, readdirSync, statSync } from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { createRequire } from 'node:module';
import katex from 'katex';
import { compareWithReference, openPage, screenshotCanvas, startSession } from './harness.js';
import { ALL_TEX } from '../../src/ui/equation-source.js';
import { KATEX_FONTS } from '../../vite.single.config.js';

const SINGLE = 'phong-lighting.html';
/**
 * Measured 599,666 bytes (KaTeX's 20 fonts as woff2 only, base64: 346 kB; JS 217 kB; CSS 35 kB), then 687,182
 * with Practice (its five kinds' generators, checkers and the words of their messages and solutions, 52 kB of
 * minified JS, and its view, 11 kB), then 693,760 with the light theme and the print stylesheet, 757,591 with
 * the tangent argument, the staged derivation and the predictions; then 543,705 with only the 6 KaTeX fonts
 * the equation uses (KATEX_FONTS, 134 kB in base64) instead of all 20; 549,822 with the render worker's
 * page side. Then 628,708 with an instructor's own lecture, which the single file plays and edits offline:
 * the lecture format, its player and the tour as a document with presenter notes (+21.5 kB), the room's QR
 * code with its encoder (+21.7 kB), the presenter view (+11.6 kB) and the editor (+24.0 kB), each measured
 * by building the single file at the commit before and after it. Then 1,005,101 with every language: the
 * message files of English, German and Spanish without their translators' comments (371.5 kB as JS strings:
 * 115.7, 129.2 and 126.7 kB), Fluent's runtime and the language menu (~5 kB net of the English strings
 * that left the code). ~10% headroom over that; all 20 KaTeX fonts inlined (+212 kB) still fail it.
 */
const MAX_BYTES = 1_100_000;

/** The run's build (dist/ under `npm test`), served at the root of a plain file server. */
let session;
let outDir;
let origin;
let browser;

before(async () => {
  session = await startSession();
  ({ dist: outDir, origin, browser } = session);
});

after(async () => { await session?.close(); });

const withoutHash = (url) => url.replace(/#.*$/, '');

/**
 * Opens a page with every request recorded. Requests that `allow` refuses are aborted: for the single
 * file, everything but its own document and data: URLs (the inlined fonts), so a file that still
 * needed something beside it could not draw. `others()` lists the requests so far other than those two kinds;
 * `warned()` says whether the page ever showed the file:// warning box.
 * @param {string} url
 * @param {{wait?: boolean, allow?: (requested: string) => boolean}} [options]
 */
async function openRecorded(url, { wait = true, allow } = {}) {
  const requests = [];
  const pageErrors = [];
  const own = (requested) => withoutHash(requested) === withoutHash(url) || requested.startsWith('data:');
  const { page, errors } = await openPage(browser, url, {
    wait,
    before: async (p) => {
      p.on('pageerror', (error) => pageErrors.push(String(error)));
      // Whether the file:// warning box was ever in the page, even for a moment (it removes itself
      // once a module script has run).
      await p.evaluateOnNewDocument(() => {
        new MutationObserver(() => {
          if (document.getElementById('file-warning')) window.fileWarningSeen = true;
        }).observe(document, { childList: true, subtree: true });
      });
      await p.setRequestInterception(true);
      p.on('request', (request) => {
        requests.push(request.url());
        if ((allow ?? own)(request.url())) request.continue();
        else request.abort();
      });
    },
  });
  const warned = () => page.evaluate(() => window.fileWarningSeen === true);
  return { page, errors, pageErrors, requests, others: () => requests.filter((requested) => !own(requested)), warned };
}

/** The single file's page: drawn like the reference, no messages, no warning box, KaTeX's fonts loaded. */
async function checkSinglePage({ page, errors, warned }, as) {
  const result = compareWithReference('lecture', await screenshotCanvas(page), { as, update: false });
  assert.ok(result.ok, result.report);
  assert.deepEqual(errors, [], 'console errors and page errors');
  assert.deepEqual(await page.evaluate(() => window.demo.messages()), [], 'page messages');
  assert.equal(await warned(), false, 'no file:// warning in the single file');
  const fonts = await page.evaluate(async () => {
    await document.fonts.ready;
    return [...document.fonts].filter((face) => face.status === 'loaded').map((face) => face.family);
  });
  for (const family of ['KaTeX_Main', 'KaTeX_Math']) assert.ok(fonts.includes(family), `${family} loaded (loaded: ${fonts.join(', ')})`);
}

test('the single file opened from disk draws the lecture picture and requests nothing but itself', async () => {
  const url = `${pathToFileURL(path.join(outDir, SINGLE)).href}?size=512#preset=lecture`;
  const opened = await openRecorded(url);
  const { page, requests, others } = opened;
  try {
    await checkSinglePage(opened, 'single-file-lecture');
    assert.deepEqual(others(), [], 'requests other than the file itself and data: URLs');
    assert.ok(requests.some((requested) => requested.startsWith('data:font/woff2')), 'the fonts come from data: URLs');
  } finally {
    await page.close();
  }
});

test('the single file from a plain file server works the same and requests nothing but itself', async () => {
  const opened = await openRecorded(`${origin}/${SINGLE}?size=512#preset=lecture`);
  const { page, others } = opened;
  try {
    await checkSinglePage(opened, 'single-file-http-lecture');
    assert.deepEqual(others(), [], 'requests other than the file itself and data: URLs');
  } finally {
    await page.close();
  }
});

test(`the single file is one file under ${MAX_BYTES} bytes, with KaTeX's fonts as woff2 only, beside the multi-file build`, () => {
  const file = path.join(outDir, SINGLE);
  const { size } = statSync(file);
  assert.ok(size < MAX_BYTES, `${SINGLE} is ${size} bytes, over ${MAX_BYTES}`);
  const html = readFileSync(file, 'utf8');
  assert.doesNotMatch(html, /<script[^>]*\ssrc=|<link[^>]*rel="?stylesheet/, 'no external script or stylesheet');
  const formats = html.match(/format\("[^"]*"\)/g) ?? [];
  assert.equal(formats.length, KATEX_FONTS.length, `KaTeX's @font-face sources are inlined, one per font the equation uses (${formats.length} found)`);
  assert.deepEqual([...new Set(formats)], ['format("woff2")'], 'only woff2 font sources');
  assert.doesNotMatch(html, /url\((?!data:)[^)]*\.(?:woff2?|ttf)\)/, 'no font by URL');
  // The second build did not empty the folder: the multi-file build is still there.
  assert.ok(existsSync(path.join(outDir, 'index.html')), 'index.html of the multi-file build');
  assert.ok(readdirSync(path.join(outDir, 'assets')).some((name) => name.endsWith('.js')), 'the multi-file build\'s assets');
});

/** Each KaTeX @font-face's font file (without extension), by its family, weight and style. */
function katexFaces() {
  const css = readFileSync(createRequire(import.meta.url).resolve('katex/dist/katex.min.css'), 'utf8');
  return new Map((css.match(/@font-face\s*\{[^}]*\}/g) ?? []).map((face) => {
    const value = (name) => new RegExp(`${name}:([^;}]+)`).exec(face)?.[1].trim().replace(/^"(.*)"$/, '$1'); // a family may be quoted
    return [`${value('font-family')} ${value('font-weight')} ${value('font-style')}`, /([\w-]+)\.woff2/.exec(face)?.[1]];
  }));
}

test('the single file keeps exactly the KaTeX fonts that the page\'s typeset pieces load, every piece shown at once', async () => {
  // Every piece KaTeX typesets for the page (the build's ALL_TEX, typeset as vite.config.js does), all in
  // sight on the multi-file page, which has all 20 faces: the faces the browser loads are the ones used.
  const html = ALL_TEX.map((tex) => katex.renderToString(tex, { displayMode: false, throwOnError: true })).join(' ');
  const { page, errors } = await openPage(session.browser, `${session.url}?size=128#preset=lecture`);
  try {
    const loaded = await page.evaluate(async (pieces) => {
      const all = document.createElement('div');
      all.innerHTML = pieces;
      document.body.prepend(all);
      await document.fonts.ready;
      return [...document.fonts].filter((face) => face.status === 'loaded').map((face) => `${face.family} ${face.weight} ${face.style}`);
    }, html);
    const faces = katexFaces();
    assert.equal(faces.size, 20, 'KaTeX\'s CSS has its 20 faces');
    const used = [...new Set(loaded.map((face) => faces.get(face) ?? face))].sort();
    assert.deepEqual(used, [...KATEX_FONTS].sort(), 'the fonts the typeset pieces load');
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

test('the multi-file index.html opened from disk says to open phong-lighting.html, with no page error', async () => {
  // Chrome itself blocks the module script (and the stylesheet, which Vite marks crossorigin): nothing is aborted here.
  const { page, pageErrors, warned } = await openRecorded(pathToFileURL(path.join(outDir, 'index.html')).href, { wait: false, allow: () => true });
  try {
    // openPage returns after the load event: by then the module script has failed and the box has stayed.
    const box = await page.waitForSelector('#file-warning[role="alert"]', { visible: true });
    const { text, width, height } = await box.evaluate((element) => {
      const { width: w, height: h } = element.getBoundingClientRect();
      return { text: element.textContent, width: w, height: h };
    });
    assert.match(text, /phong-lighting\.html/);
    assert.match(text, /npm run preview/);
    assert.match(text, /^This page cannot run from a file on disk: the browser blocks its script\. Open phong-lighting\.html/);
    assert.ok(width > 100 && height > 20, `the box has a size (${width}×${height})`);
    assert.equal(await page.evaluate(() => document.querySelector('#file-warning a')?.getAttribute('href')), SINGLE);
    assert.equal(await warned(), true, 'the observer that the other tests rely on saw the box');
    assert.deepEqual(pageErrors, [], 'page errors');
  } finally {
    await page.close();
  }
});

test('the multi-file index.html opened from disk with ?lang=de says it in German, from embed.ftl', async () => {
  const url = `${pathToFileURL(path.join(outDir, 'index.html')).href}?lang=de`;
  const { page, pageErrors } = await openRecorded(url, { wait: false, allow: () => true });
  try {
    const box = await page.waitForSelector('#file-warning[role="alert"]', { visible: true });
    const { text, strong, lang } = await box.evaluate((element) => ({
      text: element.textContent, strong: element.querySelector('strong')?.textContent, lang: document.documentElement.lang,
    }));
    assert.equal(strong, 'Diese Seite kann nicht als Datei von der Festplatte laufen:');
    assert.match(text, /Der Browser blockiert ihr Skript\. Öffne stattdessen phong-lighting\.html \(die einzelne Datei daneben\)/);
    assert.match(text, /z\. B\. mit npm run preview\.$/);
    assert.equal(lang, 'de');
    assert.equal(await page.evaluate(() => document.querySelector('#file-warning a')?.getAttribute('href')), SINGLE);
    assert.equal(await page.evaluate(() => document.querySelector('#file-warning code')?.textContent), 'npm run preview');
    assert.deepEqual(pageErrors, [], 'page errors');
  } finally {
    await page.close();
  }
});

test('the multi-file index.html over http draws and shows no file:// warning', async () => {
  const { page, errors, others, warned } = await openRecorded(`${origin}/index.html?size=512#preset=lecture`, { allow: () => true });
  try {
    assert.equal(await warned(), false, 'the warning box never appeared');
    assert.deepEqual(errors, []);
    assert.deepEqual(others().filter((requested) => !requested.startsWith(`${origin}/`)), [], 'requests stay on the server');
  } finally {
    await page.close();
  }
});
