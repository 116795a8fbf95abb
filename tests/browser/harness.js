// Shared set-up for the browser tests: finds a Chromium, starts the page on a Vite dev server at a
// free loopback port, and compares canvas screenshots with the committed reference images.
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { createServer as createHttpServer } from 'node:http';
import { createServer as createNetServer } from 'node:net';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import puppeteer from 'puppeteer';
import { createServer } from 'vite';
import pixelmatch from 'pixelmatch';
import { PNG } from 'pngjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
export const REFERENCE_DIR = path.join(ROOT, 'tests/reference');
export const OUTPUT_DIR = path.join(ROOT, 'test-output');
export const UPDATE = process.env.UPDATE_REFERENCES === '1';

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

const SYSTEM_BROWSERS = [
  '/usr/bin/chromium',
  '/usr/bin/chromium-browser',
  '/usr/bin/google-chrome',
  '/usr/bin/google-chrome-stable',
  '/Applications/Google Chrome.app/Contents/MacOS/Google Chrome',
  '/Applications/Chromium.app/Contents/MacOS/Chromium',
];

/**
 * PUPPETEER_EXECUTABLE_PATH if set, else a browser that puppeteer installed, else a system
 * Chromium or Chrome. Throws one message that says how to get one.
 * @returns {string}
 */
export function findBrowser() {
  const fromEnv = process.env.PUPPETEER_EXECUTABLE_PATH;
  if (fromEnv) {
    if (!existsSync(fromEnv)) throw new Error(`PUPPETEER_EXECUTABLE_PATH is ${fromEnv}, which does not exist`);
    return fromEnv;
  }
  let installed = null;
  try {
    installed = puppeteer.executablePath();
  } catch {
    // no browser in puppeteer's cache
  }
  const found = [installed, ...SYSTEM_BROWSERS].find((p) => p && existsSync(p));
  if (found) return found;
  throw new Error('No Chromium or Chrome found for the browser tests. On Debian or Ubuntu: ' +
    '`sudo apt-get install -y chromium`; elsewhere `npx puppeteer browsers install chrome`; ' +
    'or set PUPPETEER_EXECUTABLE_PATH to a Chrome or Chromium binary.');
}

export async function freePort() {
  return new Promise((resolve, reject) => {
    const server = createNetServer();
    server.once('error', reject);
    server.listen(0, '127.0.0.1', () => {
      const { port } = server.address();
      server.close(() => resolve(port));
    });
  });
}

/** A headless Chromium with deterministic software WebGL. */
export function launchBrowser() {
  return puppeteer.launch({ executablePath: findBrowser(), headless: true, args: LAUNCH_ARGS });
}

const CONTENT_TYPES = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css' };

/**
 * A plain file server on a free loopback port for a built folder, as a course site that serves plain
 * files would: `prefix` + a path inside `dir` (the prefix itself is index.html); anything else is 404.
 * @param {string} dir
 * @param {string} [prefix] the sub-path the site is served under, with both slashes
 * @returns {Promise<{origin: string, close: () => Promise<void>}>}
 */
export async function serveFolder(dir, prefix = '/') {
  const server = createHttpServer((request, response) => {
    const { pathname } = new URL(request.url, 'http://localhost');
    const relative = pathname.startsWith(prefix) ? pathname.slice(prefix.length) || 'index.html' : null;
    const file = relative && path.resolve(dir, relative);
    if (!file || !file.startsWith(dir)) return response.writeHead(404).end();
    try {
      response.writeHead(200, { 'content-type': CONTENT_TYPES[path.extname(file)] ?? 'application/octet-stream' }).end(readFileSync(file));
    } catch {
      response.writeHead(404).end();
    }
  });
  await new Promise((resolve) => { server.listen(0, '127.0.0.1', resolve); });
  return {
    origin: `http://127.0.0.1:${/** @type {import('node:net').AddressInfo} */ (server.address()).port}`,
    close: () => new Promise((resolve) => { server.close(() => resolve()); }),
  };
}

/**
 * Starts a Vite dev server and a headless Chromium.
 * @returns {Promise<{url: string, browser: import('puppeteer').Browser, close: () => Promise<void>}>}
 */
export async function startSession() {
  const port = await freePort();
  const server = await createServer({
    root: ROOT,
    configFile: path.join(ROOT, 'vite.config.js'),
    logLevel: 'error',
    server: { host: '127.0.0.1', port, strictPort: true, hmr: false },
  });
  await server.listen();
  const browser = await launchBrowser();
  return {
    url: `http://127.0.0.1:${port}/`,
    browser,
    async close() {
      await browser.close();
      await server.close();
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
  await /** @type {any} */ (page)._client().send('Emulation.setEmulatedMedia', { media: type ?? '', features: mediaFeatures(options) });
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

/** The canvas' drawing buffer through gl.readPixels, flipped to top-down rows like a PNG. */
export async function readCanvasPixels(page) {
  const { width, height, data } = await page.evaluate(() => {
    const canvas = document.getElementById('view');
    const gl = canvas.getContext('webgl2');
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
