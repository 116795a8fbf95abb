// Shared set-up for the browser tests. One test run (tests/run.js, `npm test`) builds the site once, serves
// dist/ once from a plain file server (the artefact students get), starts one pinned Chromium, and hands
// them to every test file through PHONG_TEST_RUN; each file gets a browser context of its own on that
// browser, so files run side by side without sharing storage or permissions. A file run on its own
// (`node --test tests/browser/x.test.js`) starts all of that for itself. It also compares canvas
// screenshots with the committed reference images.
import { createWriteStream, existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { createServer as createHttpServer } from 'node:http';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import assert from 'node:assert/strict';
import puppeteer from 'puppeteer';
import pixelmatch from 'pixelmatch';
import { PNG } from 'pngjs';
import { canRunPinned, pinnedBrowser, recordedBrowser, BROWSER_FILE } from './pinned-browser.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
export const REFERENCE_DIR = path.join(ROOT, 'tests/reference');
export const OUTPUT_DIR = path.join(ROOT, 'test-output');
export const UPDATE = process.env.UPDATE_REFERENCES === '1';
const FIXTURES = path.join(ROOT, 'tests/browser/fixtures');
const GOLDEN = path.join(ROOT, 'tests/golden');

/** The sub-path the built site is also served under, as a course site would (relative URLs must hold). */
export const SUB_PATH = '/course/phong/';

/** pixelmatch's per-pixel colour threshold, and the share of pixels allowed to differ. */
export const THRESHOLD = 0.01;
export const PIXEL_BUDGET = 0.001;

// Deterministic software WebGL (SwiftShader) in headless Chromium (also the audit's: tests/tools/audit.js).
export const LAUNCH_ARGS = [
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--force-color-profile=srgb',
  '--hide-scrollbars',
  '--disable-background-networking',
  '--disable-component-update',
  '--no-first-run',
  '--no-sandbox', // the test machines run as root, where Chromium's sandbox cannot start
];

/**
 * The browser the tests use: PUPPETEER_EXECUTABLE_PATH if set (a local Chrome where the pinned binary
 * cannot run: macOS, Windows, Linux on ARM), else the pinned Chromium from npm (tests/browser/pinned-browser.js).
 * @returns {Promise<{executablePath: string, env: Record<string, string>, pinned: boolean}>}
 */
export async function findBrowser() {
  const fromEnv = process.env.PUPPETEER_EXECUTABLE_PATH;
  if (fromEnv) {
    if (!existsSync(fromEnv)) throw new Error(`PUPPETEER_EXECUTABLE_PATH is ${fromEnv}, which does not exist`);
    return { executablePath: fromEnv, env: {}, pinned: false };
  }
  if (canRunPinned()) return { ...(await pinnedBrowser()), pinned: true };
  throw new Error(`The pinned Chromium (@sparticuz/chromium) runs on Linux x86-64 only; this is ${process.platform} ${process.arch}. ` +
    'Set PUPPETEER_EXECUTABLE_PATH to a local Chrome or Chromium (docs/testing.md says what may differ).');
}

/**
 * A headless Chromium with deterministic software WebGL.
 * @param {{log?: string}} [options] `log`: a file that receives everything the browser writes to stderr
 */
export async function launchBrowser({ log } = {}) {
  const { executablePath, env, pinned } = await findBrowser();
  // The pinned binary is Chromium's headless shell, which takes the old headless switch.
  const browser = await puppeteer.launch({ executablePath, headless: pinned ? 'shell' : true, args: LAUNCH_ARGS, env: { ...process.env, ...env } });
  if (log) {
    mkdirSync(path.dirname(log), { recursive: true });
    browser.process()?.stderr?.pipe(createWriteStream(log));
  }
  return browser;
}

/**
 * Says how this browser differs from the one the reference images were made with, or null when it is the same.
 * @param {string} version what `browser.version()` gave
 * @returns {string|null}
 */
export function browserMismatch(version) {
  const recorded = recordedBrowser();
  if (version === recorded) return null;
  return `The reference images were made with ${recorded} (${path.relative(ROOT, BROWSER_FILE)}), but this run uses ${version}. ` +
    'Another version\'s SwiftShader may round some pixels differently, so picture tests may fail for that reason alone. ' +
    'Use the pinned browser (`npm ci`, and leave PUPPETEER_EXECUTABLE_PATH unset, on Linux x86-64); ' +
    'or set ANY_BROWSER=1 to run anyway; or, to move the references to this browser on purpose, `npm run test:update` ' +
    '(it rewrites the images and that file: look at every image it changes).';
}

const CONTENT_TYPES = {
  '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css', '.json': 'application/json',
  '.png': 'image/png', '.svg': 'image/svg+xml', '.woff2': 'font/woff2', '.woff': 'font/woff', '.ttf': 'font/ttf',
};

/**
 * A plain file server on a free loopback port, as a course site that serves plain files would. Each mount is
 * a URL prefix (with both slashes) and a folder; the prefix itself is the folder's index.html, the longest
 * prefix wins, and anything else is 404.
 * @param {Record<string, string>} mounts prefix → folder
 * @returns {Promise<{origin: string, close: () => Promise<void>}>}
 */
export async function serveFolders(mounts) {
  const prefixes = Object.keys(mounts).sort((a, b) => b.length - a.length);
  const server = createHttpServer((request, response) => {
    const { pathname } = new URL(request.url ?? '/', 'http://localhost');
    const prefix = prefixes.find((p) => pathname.startsWith(p));
    const dir = prefix && path.resolve(mounts[prefix]);
    const file = dir && path.resolve(dir, decodeURIComponent(pathname.slice(prefix.length)) || 'index.html');
    if (!file || !file.startsWith(dir)) return response.writeHead(404).end();
    // Headers only once the file is read: a missing file (an <img src=x> in a caption) is a 404, not a
    // second writeHead that throws and takes the run's server down.
    let body;
    try {
      body = readFileSync(file);
    } catch {
      return response.writeHead(404).end();
    }
    return response.writeHead(200, { 'content-type': CONTENT_TYPES[path.extname(file)] ?? 'application/octet-stream' }).end(body);
  });
  await new Promise((resolve) => { server.listen(0, '127.0.0.1', () => resolve(undefined)); });
  return {
    origin: `http://127.0.0.1:${/** @type {import('node:net').AddressInfo} */ (server.address()).port}`,
    close: () => new Promise((resolve) => { server.closeAllConnections(); server.close(() => resolve()); }),
  };
}

/**
 * One built folder under one prefix (see serveFolders).
 * @param {string} dir
 * @param {string} [prefix]
 */
export const serveFolder = (dir, prefix = '/') => serveFolders({ [prefix]: dir });

/**
 * `npm run build` into `dist`: the multi-file site, then the single file beside it.
 * @param {string} dist
 */
export async function buildSite(dist) {
  const { build } = await import('vite');
  await build({ root: ROOT, logLevel: 'error', build: { outDir: dist, emptyOutDir: true } });
  await build({ root: ROOT, configFile: path.join(ROOT, 'vite.single.config.js'), logLevel: 'error', build: { outDir: dist, emptyOutDir: false } });
}

/** A Vite dev server on a free loopback port, serving the sources as they are. */
async function startDevServer() {
  const { createServer } = await import('vite');
  const server = await createServer({
    root: ROOT,
    configFile: path.join(ROOT, 'vite.config.js'),
    logLevel: 'error',
    server: { host: '127.0.0.1', port: 0, hmr: false },
  });
  await server.listen();
  const address = /** @type {import('node:net').AddressInfo} */ (server.httpServer?.address());
  return { url: `http://127.0.0.1:${address.port}/`, close: () => server.close() };
}

/**
 * What one test run shares: the built site in `dist` served at / and at SUB_PATH (and the test fixtures at
 * /tests/browser/fixtures/ and the golden files at /tests/golden/, beside the page as a course's files
 * are), a Vite dev server of the sources when `source` is set, and one browser.
 * The browser is started first and handed to `checkBrowser`, so a run under the wrong browser stops before
 * it builds anything (the check throws; the browser is closed).
 * @param {{dist?: string, source?: boolean, log?: string,
 *   checkBrowser?: (browser: import('puppeteer').Browser) => Promise<void>}} [options] `dist`: build into this
 *   folder (default: a new temporary one, removed at close); `log`: the browser's stderr goes to this file
 */
export async function startRun({ dist, source = false, log, checkBrowser } = {}) {
  const browser = await launchBrowser({ log });
  try {
    await checkBrowser?.(browser);
  } catch (error) {
    await browser.close();
    throw error;
  }
  const own = !dist;
  const out = dist ?? mkdtempSync(path.join(tmpdir(), 'phong-dist-'));
  await buildSite(out);
  const site = await serveFolders({ '/': out, [SUB_PATH]: out, '/tests/browser/fixtures/': FIXTURES, '/tests/golden/': GOLDEN });
  const dev = source ? await startDevServer() : null;
  return {
    browser,
    description: { ws: browser.wsEndpoint(), origin: site.origin, sourceUrl: dev?.url ?? null, dist: out },
    async close() {
      await browser.close();
      await dev?.close();
      await site.close();
      if (own) rmSync(out, { recursive: true, force: true });
    },
  };
}

/**
 * @typedef {object} Session what a test file works with
 * @property {string} url the built page (dist/index.html), at the server's root
 * @property {string} origin the file server's origin (dist/ at /, and at SUB_PATH)
 * @property {string} dist the built folder
 * @property {string|null} sourceUrl the dev server's page, when the file asked for `source`
 * @property {import('puppeteer').BrowserContext} browser this file's own browser context
 * @property {() => Promise<import('puppeteer').BrowserContext>} newContext another context, for a fresh profile
 * @property {() => Promise<void>} close
 */

/**
 * The test file's session: a browser context of its own on the run's browser, with the run's built page.
 * A file that needs the sources as they are (to import a module into the page, or to intercept a shader file,
 * which the build inlines) passes `source` with its reason, and gets `sourceUrl` from a Vite dev server.
 * @param {{source?: string}} [options]
 * @returns {Promise<Session>}
 */
export async function startSession({ source } = {}) {
  const shared = process.env.PHONG_TEST_RUN;
  const run = shared ? null : await startRun({
    source: Boolean(source),
    checkBrowser: async (browser) => {
      const mismatch = browserMismatch(await browser.version());
      if (mismatch && !UPDATE) console.warn(`Warning: ${mismatch}`);
    },
  });
  const { ws, origin, sourceUrl, dist } = run ? run.description : JSON.parse(/** @type {string} */ (shared));
  const browser = run ? run.browser : await puppeteer.connect({ browserWSEndpoint: ws, defaultViewport: { width: 800, height: 600 } });
  const contexts = [await browser.createBrowserContext()];
  return {
    url: `${origin}/`,
    origin,
    dist,
    sourceUrl: source ? sourceUrl : null,
    browser: contexts[0],
    async newContext() {
      const context = await browser.createBrowserContext();
      contexts.push(context);
      return context;
    },
    async close() {
      for (const context of contexts) await context.close().catch(() => {});
      if (run) await run.close();
      else await browser.disconnect();
    },
  };
}

/**
 * The media features a test page is opened with: reduced motion unless `motion`, and the colour scheme.
 * @param {{motion?: boolean, scheme?: 'light'|'dark'}} [options]
 * @returns {{name: string, value: string}[]}
 */
export const mediaFeatures = ({ motion = false, scheme = 'dark' } = {}) => [
  { name: 'prefers-reduced-motion', value: motion ? 'no-preference' : 'reduce' },
  { name: 'prefers-color-scheme', value: scheme },
];

/**
 * Emulates a media type ('print', or null for the screen) keeping the media features openPage set:
 * puppeteer's emulateMediaType and emulateMediaFeatures each send CDP's setEmulatedMedia with only their
 * own half, and Chrome clears the other (a print emulated that way has the light scheme of headless
 * Chrome, and the page's theme follows it). This sends both, on the page's own CDP session.
 * @param {import('puppeteer').Page} page
 * @param {string|null} type
 * @param {{motion?: boolean, scheme?: 'light'|'dark'}} [options] as openPage's
 */
export async function emulateMedia(page, type, options) {
  const send = (media) => /** @type {any} */ (page)._client().send('Emulation.setEmulatedMedia', { media, features: mediaFeatures(options) });
  // The command is answered before the page's renderer has taken the new media: on a busy machine a
  // measurement right after it was made with screen styles, once with matchMedia already saying print,
  // and once the styles had not taken it 30 s later. So: wait until the page reports it, in matchMedia
  // and in its styles (print.css sets --media), polled on a timer (a starved page may draw no frame
  // to poll on); if it has not after 10 s, ask again, from the other media, once.
  const taken = (timeout) => page.waitForFunction((print) => window.matchMedia('print').matches === print
    && (getComputedStyle(document.documentElement).getPropertyValue('--media').trim() === 'print') === print,
  { polling: 100, timeout }, type === 'print');
  await send(type ?? '');
  try {
    await taken(10_000).catch(async () => {
      await send(type ? '' : 'print');
      await send(type ?? '');
      await taken(20_000);
    });
  } catch (error) {
    // What the page had when it did not take the media: its media as it reports it, and its stylesheets.
    const state = await page.evaluate(() => JSON.stringify({
      print: window.matchMedia('print').matches,
      media: getComputedStyle(document.documentElement).getPropertyValue('--media'),
      visibility: document.visibilityState,
      sheets: Array.from(document.styleSheets, (sheet) => {
        let rules = -1;
        try { rules = sheet.cssRules.length; } catch { /* not readable */ }
        return `${sheet.href ?? 'inline'} (${rules} rules)`;
      }),
    })).catch((e) => `unreadable: ${e}`);
    throw new Error(`emulateMedia(${type}): the page did not take it: ${state}`, { cause: error });
  }
}

/**
 * Opens the page and waits for its first frame. Collects console errors and page errors.
 * The page is told that the reader prefers reduced motion unless `motion` is set, so a step that
 * plays by default (Play) stays still and its picture can be compared; tests of Play ask for motion.
 * It is told that the reader prefers a dark colour scheme unless `scheme` says 'light', so the page
 * opens in its dark theme as every reference image was made (headless Chrome would say light);
 * tests of the light theme ask for `scheme: 'light'`. (A later page.emulateMediaFeatures call replaces
 * both: pass it mediaFeatures({...}).)
 * @param {import('puppeteer').Browser|import('puppeteer').BrowserContext} browser
 * @param {string} url
 * @param {{wait?: boolean, motion?: boolean, scheme?: 'light'|'dark', before?: (page) => Promise<void>}} [options]
 */
export async function openPage(browser, url, { wait = true, motion = false, scheme = 'dark', before } = {}) {
  const page = await browser.newPage();
  await page.setViewport({ width: 1280, height: 900, deviceScaleFactor: 1 });
  await page.emulateMediaFeatures(mediaFeatures({ motion, scheme }));
  const errors = [];
  page.on('console', (msg) => { if (msg.type() === 'error') errors.push(msg.text()); });
  page.on('pageerror', (error) => errors.push(String(error)));
  if (before) await before(page);
  await page.goto(url, { waitUntil: 'load' });
  if (wait) await loaded(page);
  return { page, errors };
}

/**
 * Waits for a page just navigated to: the first frame and the panels' pass (demo.ready, which rejects without
 * WebGL2), then the panels shown (demo.filled: they are invisible while the page loads).
 * @param {import('puppeteer').Page} page
 */
export async function loaded(page) {
  await page.waitForFunction(() => window.demo);
  await page.evaluate(() => window.demo.ready.then(() => window.demo.filled));
}

/** The canvas as a decoded PNG, through the browser's own screenshot path. */
export async function screenshotCanvas(page) {
  const canvas = await page.$('#view');
  const buffer = await canvas.screenshot({ type: 'png' });
  return PNG.sync.read(Buffer.from(buffer));
}

/**
 * Runs `fn(gl, ...args)` where the page's renderer lives: in the render worker (src/render/render-worker.js,
 * whose context is `self.renderContext`) when `demo.renderer` is 'worker', else in the page, on the canvas'
 * own webgl2 context (the fallback). `fn` is sent as its source: it may use only its arguments.
 * @template T
 * @param {import('puppeteer').Page} page
 * @param {(gl: WebGL2RenderingContext, ...args: any[]) => T} fn
 * @param {...any} args plain JSON
 * @returns {Promise<Awaited<T>>}
 */
export async function inRenderer(page, fn, ...args) {
  const source = fn.toString();
  const worker = await renderWorker(page);
  if (worker) return worker.evaluate((source, args) => new Function(`return (${source})`)()(self.renderContext, ...args), source, args);
  return page.evaluate((source, args) => new Function(`return (${source})`)()(document.getElementById('view').getContext('webgl2'), ...args),
    source, args);
}

/**
 * The render worker that draws a page's (or an iframe's) canvas, puppeteer's WebWorker; null when the
 * page draws itself (demo.renderer 'main'). The canvas names its worker (data-render-worker = self.name).
 * @param {import('puppeteer').Page|import('puppeteer').Frame} target
 */
export async function renderWorker(target) {
  const { where, name } = await target.evaluate(() => ({
    where: window.demo?.renderer ?? null, name: document.getElementById('view').dataset.renderWorker ?? null,
  }));
  if (where !== 'worker') return null;
  const page = 'workers' in target ? target : target.page();
  for (const worker of page.workers()) {
    if (await worker.evaluate(() => self.name) === name) return worker;
  }
  throw new Error(`the render worker ${name} is not among the page's workers (${page.workers().map((w) => w.url()).join(', ')})`);
}

/**
 * Runs `fn` in the render worker before its own script (as evaluateOnNewDocument does for the page): the
 * worker's script is fetched by the test and served with `fn` in front of it. For an openPage `before`
 * hook; `fn` is sent as its source (it may use nothing but the worker's globals). Without `fn`, the worker
 * is replaced by `body` (a worker that says something else than the real one).
 * @param {import('puppeteer').Page} page
 * @param {(() => void)|null} fn
 * @param {string} [body] the worker's whole script instead of its own
 */
export async function beforeRenderWorker(page, fn, body) {
  await page.setRequestInterception(true);
  page.on('request', async (request) => {
    if (request.isInterceptResolutionHandled()) return;
    if (!/render-worker[^/]*\.js/.test(new URL(request.url()).pathname)) { request.continue(); return; }
    const script = body ?? `(${fn})();\n${await (await fetch(request.url())).text()}`;
    request.respond({ status: 200, contentType: 'text/javascript', body: script });
  });
}

/**
 * The canvas' picture as a PNG (top-down rows): on the page's own context (the fallback) its drawing
 * buffer through gl.readPixels; with the render worker, the frame the worker drew as the canvas holds it
 * (its ImageBitmap, read through a 2D canvas: the worker's buffer is handed over with each frame, so
 * readPixels there finds it empty). Either way without the DOM drawn over the canvas (the inspector's marker).
 * @param {import('puppeteer').Page|import('puppeteer').Frame} page
 */
export async function readCanvasPixels(page) {
  if (await renderWorker(page)) {
    const { width, height, data } = await page.evaluate(() => {
      const canvas = /** @type {HTMLCanvasElement} */ (document.getElementById('view'));
      const copy = new OffscreenCanvas(canvas.width, canvas.height);
      const context = /** @type {OffscreenCanvasRenderingContext2D} */ (copy.getContext('2d'));
      context.drawImage(canvas, 0, 0);
      return { width: canvas.width, height: canvas.height, data: Array.from(context.getImageData(0, 0, canvas.width, canvas.height).data) };
    });
    const png = new PNG({ width, height });
    png.data.set(data);
    return png;
  }
  const { width, height, data } = await inRenderer(page, (gl) => {
    const w = gl.drawingBufferWidth;
    const h = gl.drawingBufferHeight;
    const pixels = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
    return { width: w, height: h, data: Array.from(pixels) };
  });
  const png = new PNG({ width, height });
  const rowBytes = width * 4;
  for (let y = 0; y < height; y++) {
    const src = (height - 1 - y) * rowBytes;
    for (let i = 0; i < rowBytes; i++) png.data[y * rowBytes + i] = data[src + i];
  }
  return png;
}

function writePng(file, png) {
  mkdirSync(path.dirname(file), { recursive: true });
  writeFileSync(file, PNG.sync.write(png));
  return file;
}

/**
 * Compares an image with tests/reference/<name>.png (or writes it, under `npm run test:update`).
 * On a mismatch writes actual, expected and diff PNGs to test-output/ and names them in the result.
 * @param {string} name reference name
 * @param {PNG} actual
 * @param {{as?: string, update?: boolean}} [options] `as` names the output files (default: name);
 *   `update: false` compares even under test:update (for images that are not the reference's source)
 * @returns {{ok: boolean, differing: number, budget: number, report: string}}
 */
export function compareWithReference(name, actual, { as = name, update = UPDATE } = {}) {
  const referenceFile = path.join(REFERENCE_DIR, `${name}.png`);
  if (update) {
    writePng(referenceFile, actual);
    return { ok: true, differing: 0, budget: 0, report: `wrote ${referenceFile}` };
  }
  if (!existsSync(referenceFile)) {
    const file = writePng(path.join(OUTPUT_DIR, `${as}.actual.png`), actual);
    return { ok: false, differing: -1, budget: 0, report: `no reference image ${referenceFile}; the actual image is at ${file} (npm run test:update writes references)` };
  }
  const expected = PNG.sync.read(readFileSync(referenceFile));
  const { width, height } = expected;
  const budget = Math.floor(PIXEL_BUDGET * width * height);
  if (actual.width !== width || actual.height !== height) {
    const file = writePng(path.join(OUTPUT_DIR, `${as}.actual.png`), actual);
    return { ok: false, differing: -1, budget, report: `size ${actual.width}×${actual.height} differs from the reference's ${width}×${height}; actual: ${file}` };
  }
  const diff = new PNG({ width, height });
  const differing = pixelmatch(actual.data, expected.data, diff.data, width, height, { threshold: THRESHOLD });
  if (differing <= budget) return { ok: true, differing, budget, report: `${differing} pixels differ (budget ${budget})` };
  const files = [
    writePng(path.join(OUTPUT_DIR, `${as}.actual.png`), actual),
    writePng(path.join(OUTPUT_DIR, `${as}.expected.png`), expected),
    writePng(path.join(OUTPUT_DIR, `${as}.diff.png`), diff),
  ];
  return { ok: false, differing, budget, report: `${differing} pixels differ, over the budget of ${budget}:\n  ${files.join('\n  ')}` };
}

/**
 * Waits for the fatal box of a Phong fragment shader broken with `undefined_function()`, and checks what it
 * says: the shader's name, the compiler's log and the source with line numbers.
 * @param {import('puppeteer').Page} page
 */
export async function expectShaderErrorBox(page) {
  await page.waitForSelector('#fatal:not([hidden])');
  const text = await page.$eval('#fatal', (el) => el.textContent);
  assert.match(text, /The shader shaders\/phong\.frag failed to compile/);
  assert.match(text, /ERROR/);
  assert.match(text, /\b1: #version 300 es/);
  assert.match(text, /undefined_function/);
}
