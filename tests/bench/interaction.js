// npm run bench:interaction: the time from a real input to the pixels that show it, on the BUILT page,
// beside a one-slider three.js page (tests/bench/peer.html) driven the same way (a benchmark: it asserts
// nothing). Both are built with Vite into a temporary folder and served by a plain file server on
// 127.0.0.1. Puppeteer sends real input through CDP (key presses on a focused slider, a mouse drag across
// it); in the page, a capture-phase listener on the slider takes the key or pointer event's timeStamp,
// waits until window.demo.stats().frames has grown (checked after each animation frame, from a
// setTimeout(0) queued in a requestAnimationFrame callback, so after that frame's callbacks have run),
// then reads one pixel of the canvas with gl.readPixels (which waits for the GPU) and takes
// performance.now(). Page and peer cases alternate, so the machine's load falls on both alike. Also:
// the floor (the same driver with a key that changes nothing: one animation frame and the pixel read),
// navigation to the first frame, and the size of the built JavaScript. Prints a markdown table and
// writes it to bench-output/interaction.md.
//
// BENCH_INPUTS (40), BENCH_WARMUP (5) and BENCH_LOADS (7) change the counts.
import { mkdirSync, mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { createServer } from 'node:http';
import { loadavg, tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';
import { build } from 'vite';
import { launchBrowser } from '../browser/harness.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const OUT = path.join(ROOT, 'bench-output');
const INPUTS = Number(process.env.BENCH_INPUTS ?? 40);
const WARMUP = Number(process.env.BENCH_WARMUP ?? 5);
const LOADS = Number(process.env.BENCH_LOADS ?? 7);
const VIEWPORT = { width: 1280, height: 800, deviceScaleFactor: 1 };
/** How long one input may take to reach the screen before the run fails: a guard, never a pacing. */
const GUARD_MS = 60_000;
const TYPES = {
  '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css', '.svg': 'image/svg+xml',
  '.woff2': 'font/woff2', '.woff': 'font/woff', '.ttf': 'font/ttf',
};

/** n enabled directional lights around the viewer, dimmed so that their sum stays below 1 (as bench.js). */
function lights(n) {
  return Array.from({ length: n }, (_, i) => {
    const a = (2 * Math.PI * i) / n;
    const k = Math.min(1, 1.2 / n);
    return {
      type: 'directional', enabled: true, position: [Math.cos(a) + 0.5, Math.sin(a) + 0.5, 1.5],
      diffuse: [0.8 * k, 0.8 * k, 0.8 * k], specular: [k, k, k], ambient: [0.2 / n, 0.2 / n, 0.2 / n],
    };
  });
}

// peer: the same mesh and lights on the three.js page (peer.js), so each row compares like with like.
const SCENES = [
  { name: 'default', patch: null, peer: { segments: 64, lights: 1 } },
  { name: '8 lights', patch: { lights: lights(8) }, peer: { segments: 64, lights: 8 } },
  { name: '256 segments', patch: { mesh: { segments: 256 } }, peer: { segments: 256, lights: 1 } },
];
// The peer has one slider, #shininess: every input drives that one there.
const INPUT_KINDS = [
  { name: 'keys, shininess', kind: 'keys', slider: 'shininess' },
  { name: 'keys, light x', kind: 'keys', slider: 'light-0-position-0' },
  { name: 'drag, shininess', kind: 'drag', slider: 'shininess' },
];

// ---- In the browser ----

/**
 * Runs in the page (the teaching page or the peer): listens on the sliders and measures every input.
 * Each input gives one result: from the key or pointer event's timeStamp (the input event's own if
 * there was none) to the performance.now() after the frame that shows it and a 1-pixel readPixels.
 * @param {string[]} ids the sliders to listen on (those that exist)
 */
function installProbe(ids) {
  const canvas = /** @type {HTMLCanvasElement} */ (document.getElementById('view'));
  const gl = canvas.getContext('webgl2'); // the context the page made
  const pixel = new Uint8Array(4);
  const frames = () => window.demo.stats().frames;
  // After the next animation frame's callbacks (the page's draw among them) have run.
  const afterFrame = () => new Promise((resolve) => { requestAnimationFrame(() => setTimeout(resolve, 0)); });
  let raw = null; // the latest key or pointer event on a slider
  let floor = false; // floor mode: a keydown is measured through one frame, with nothing drawn
  let inflight = 0;
  const done = [];
  const waiters = [];
  const idle = [];

  function deliver(result) {
    if (waiters.length) waiters.shift()(result);
    else done.push(result);
  }
  async function measure(t0, source, frames0, tInput) {
    inflight++;
    try {
      const drawn = () => frames0 === null || frames() > frames0; // null: the floor, nothing to draw
      do await afterFrame(); while (!drawn());
      gl.readPixels(gl.drawingBufferWidth >> 1, gl.drawingBufferHeight >> 1, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
      const t1 = performance.now();
      deliver({ ms: t1 - t0, fromInputEvent: tInput === null ? null : t1 - tInput, source, drawn: frames() - (frames0 ?? frames()) });
    } finally {
      inflight--;
      if (!inflight) idle.splice(0).forEach((resolve) => resolve());
    }
  }
  const onRaw = (event) => {
    raw = { type: event.type, t: event.timeStamp };
    if (floor && event.type === 'keydown') measure(event.timeStamp, 'keydown', null, null);
  };
  const onInput = (event) => {
    if (floor) return;
    const from = raw;
    raw = null;
    measure(from ? from.t : event.timeStamp, from ? from.type : 'input', frames(), event.timeStamp);
  };
  for (const id of ids) {
    const slider = document.getElementById(id);
    if (!slider) continue;
    for (const type of ['keydown', 'pointerdown', 'pointermove']) slider.addEventListener(type, onRaw, { capture: true });
    slider.addEventListener('input', onInput, { capture: true });
  }
  window.__probe = {
    /** The next input's result (the oldest one not yet taken). */
    next(guardMs) {
      if (done.length) return Promise.resolve(done.shift());
      return new Promise((resolve, reject) => {
        const waiter = (result) => { clearTimeout(guard); resolve(result); };
        const guard = setTimeout(() => {
          waiters.splice(waiters.indexOf(waiter), 1);
          reject(new Error(`no frame within ${guardMs} ms of the input (did the input change the slider?)`));
        }, guardMs);
        waiters.push(waiter);
      });
    },
    /** Waits for a frame and for every measurement in flight, and drops their results. */
    async settle(guardMs) {
      await afterFrame();
      if (inflight) {
        await new Promise((resolve, reject) => {
          const guard = setTimeout(() => reject(new Error(`a frame still not drawn after ${guardMs} ms`)), guardMs);
          idle.push(() => { clearTimeout(guard); resolve(); });
        });
      }
      return done.splice(0).length;
    },
    floor(on) { floor = on; },
    value: (id) => {
      const slider = /** @type {HTMLInputElement} */ (document.getElementById(id));
      return { value: Number(slider.value), min: Number(slider.min), max: Number(slider.max) };
    },
  };
}

/** Runs before the page's scripts: notes performance.now() when window.demo.ready resolves. */
function firstFrameHook() {
  let demo;
  Object.defineProperty(window, 'demo', {
    configurable: true,
    enumerable: true,
    get: () => demo,
    set(value) {
      demo = value;
      // The first frame on the canvas: demo.firstFrame on the page (before its panels are built), the
      // first render on the peer (its ready); and, on the page, everything shown (demo.ready).
      Promise.resolve(value?.firstFrame ?? value?.ready).then(() => { window.__firstFrame ??= performance.now(); }, () => {});
      Promise.resolve(value?.ready).then(() => { window.__ready ??= performance.now(); }, () => {});
    },
  });
}

// ---- In node ----

async function newTab(browser) {
  const tab = await browser.newPage();
  await tab.setViewport(VIEWPORT);
  const errors = [];
  tab.on('pageerror', (error) => errors.push(String(error)));
  tab.on('console', (msg) => { if (msg.type() === 'error') errors.push(msg.text()); });
  tab.errors = errors;
  return tab;
}

/** The teaching page with one scene, the inspector off or on, and the probe installed. */
async function openSite(browser, url, scene, inspect) {
  const tab = await newTab(browser);
  await tab.goto(url, { waitUntil: 'load' });
  await tab.waitForFunction(() => window.demo, { timeout: GUARD_MS });
  await tab.evaluate(() => window.demo.ready);
  if (scene.patch) await tab.evaluate((patch) => window.demo.set(patch), scene.patch);
  if (inspect) {
    const box = await (await tab.$('#view')).boundingBox();
    await tab.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
    await tab.waitForFunction(() => window.demo.inspected() != null, { timeout: GUARD_MS });
  }
  await tab.evaluate(installProbe, ['shininess', 'light-0-position-0']);
  return tab;
}

async function openPeer(browser, url) {
  const tab = await newTab(browser);
  await tab.goto(url, { waitUntil: 'load' });
  await tab.waitForFunction(() => window.demo, { timeout: GUARD_MS });
  await tab.evaluate(() => window.demo.ready);
  await tab.evaluate(installProbe, ['shininess']);
  return tab;
}

const next = (tab) => tab.evaluate((ms) => window.__probe.next(ms), GUARD_MS);
const settle = (tab) => tab.evaluate((ms) => window.__probe.settle(ms), GUARD_MS);

/**
 * Sends `count` inputs of one kind to a slider and returns each one's result.
 * keys: ArrowRight and ArrowLeft alternately. drag: Home (the thumb to the left end, if not there),
 * mouse down on the thumb, then `count` moves across the slider, then mouse up.
 * floor: Shift, which changes nothing.
 */
async function drive(tab, kind, slider, count) {
  await tab.bringToFront();
  await tab.focus(`#${slider}`);
  await settle(tab);
  const results = [];
  if (kind === 'keys' || kind === 'floor') {
    await tab.evaluate((on) => window.__probe.floor(on), kind === 'floor');
    const { value, max } = await tab.evaluate((id) => window.__probe.value(id), slider);
    const keys = value >= max ? ['ArrowLeft', 'ArrowRight'] : ['ArrowRight', 'ArrowLeft'];
    for (let i = 0; i < count; i++) {
      await tab.keyboard.press(kind === 'floor' ? 'Shift' : keys[i % 2]);
      results.push(await next(tab));
    }
    await tab.evaluate(() => window.__probe.floor(false));
  } else {
    const handle = await tab.$(`#${slider}`);
    await handle.evaluate((el) => el.scrollIntoView({ block: 'nearest' }));
    await tab.keyboard.press('Home');
    await settle(tab);
    const box = await handle.boundingBox();
    const y = box.y + box.height / 2;
    // Down on the thumb at the left end; the moves stay 20 px inside both ends, past the half-thumb where
    // the value is pinned at min or max, so that every move changes the value and draws a frame.
    await tab.mouse.move(box.x + 2, y);
    await tab.mouse.down();
    await settle(tab);
    const [x0, x1] = [box.x + 20, box.x + box.width - 20];
    for (let i = 0; i < count; i++) {
      await tab.mouse.move(x0 + ((x1 - x0) * i) / (count - 1), y);
      results.push(await next(tab));
    }
    await tab.mouse.up();
  }
  await settle(tab);
  return results;
}

const sorted = (xs) => [...xs].sort((a, b) => a - b);
function median(xs) {
  const s = sorted(xs);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
}
/** The nearest-rank 95th percentile. */
const p95 = (xs) => sorted(xs)[Math.max(0, Math.ceil(0.95 * xs.length) - 1)];
const summary = (results) => {
  const kept = results.slice(WARMUP);
  const ms = kept.map((r) => r.ms);
  const gaps = kept.filter((r) => r.fromInputEvent !== null).map((r) => r.ms - r.fromInputEvent);
  return { median: median(ms), p95: p95(ms), n: ms.length, gap: gaps.length ? median(gaps) : null, drawn: kept.map((r) => r.drawn) };
};

/**
 * Navigation to the first frame, in a fresh tab: performance.now() when window.demo.firstFrame resolves
 * (the peer has no such promise: its ready, after its first render), and when window.demo.ready does.
 */
async function firstFrame(browser, url) {
  const tab = await newTab(browser);
  try {
    await tab.evaluateOnNewDocument(firstFrameHook);
    await tab.goto(url, { waitUntil: 'load' });
    await tab.waitForFunction(() => window.__firstFrame && window.__ready, { timeout: GUARD_MS });
    return await tab.evaluate(() => ({ frame: window.__firstFrame, ready: window.__ready }));
  } finally {
    await tab.close();
  }
}

/** The .js files under a folder: relative name, raw bytes and gzip bytes (node's zlib, default level). */
function jsSizes(dir) {
  return readdirSync(dir, { recursive: true })
    .filter((name) => name.endsWith('.js'))
    .sort()
    .map((name) => {
      const bytes = readFileSync(path.join(dir, name));
      return { name, raw: bytes.length, gzip: gzipSync(bytes).length };
    });
}

async function buildAll(tmp) {
  const site = path.join(tmp, 'site');
  const peer = path.join(tmp, 'peer');
  // The page exactly as `npm run build` makes it; the peer in a build of its own, so the page's bundle
  // (and its size below) is what ships, and both are minified production builds.
  await build({ root: ROOT, logLevel: 'error', build: { outDir: site, emptyOutDir: true } });
  await build({
    root: ROOT, logLevel: 'error',
    build: { outDir: peer, emptyOutDir: true, rolldownOptions: { input: path.join(ROOT, 'tests/bench/peer.html') } },
  });
  return { site, peer };
}

/** A plain file server: /site/… from the page's build, /peer/… from the peer's. */
async function serve(dirs) {
  const server = createServer((request, response) => {
    const { pathname } = new URL(request.url, 'http://localhost');
    const [, mount, ...rest] = pathname.split('/');
    const dir = dirs[mount];
    const file = dir && path.resolve(dir, rest.join('/') || 'index.html');
    if (!file || !file.startsWith(dir)) return response.writeHead(404).end();
    try {
      response.writeHead(200, { 'content-type': TYPES[path.extname(file)] ?? 'application/octet-stream' }).end(readFileSync(file));
    } catch {
      response.writeHead(404).end();
    }
  });
  await new Promise((resolve) => { server.listen(0, '127.0.0.1', resolve); });
  return { server, origin: `http://127.0.0.1:${server.address().port}` };
}

async function main() {
  const tmp = mkdtempSync(path.join(tmpdir(), 'phong-interaction-'));
  let server = null;
  let browser = null;
  try {
    const dirs = await buildAll(tmp);
    ({ server } = await serve(dirs));
    const origin = `http://127.0.0.1:${server.address().port}`;
    const siteUrl = `${origin}/site/index.html#preset=lecture`;
    const peerUrl = `${origin}/peer/tests/bench/peer.html`;
    browser = await launchBrowser();
    const load = [loadavg()[0]];
    const errors = [];
    const collect = (tab) => errors.push(...tab.errors.map((e) => `${tab.url()}: ${e}`));

    // Navigation to the first frame: one warm-up load each, then page and peer alternately.
    const first = { site: [], peer: [] };
    for (let i = 0; i <= LOADS; i++) {
      const [a, b] = i % 2 ? ['peer', 'site'] : ['site', 'peer'];
      for (const which of [a, b]) {
        const t = await firstFrame(browser, which === 'site' ? siteUrl : peerUrl);
        if (i > 0) first[which].push(t);
      }
    }

    // The cases: each page case beside a peer run of the same input, alternating which goes first.
    const rows = [];
    let canvas = null;
    let order = 0;
    for (const scene of SCENES) {
      for (const inspect of [false, true]) {
        const site = await openSite(browser, siteUrl, scene, inspect);
        canvas ??= await site.evaluate(() => { const c = document.getElementById('view'); return [c.width, c.height]; });
        for (const input of INPUT_KINDS) {
          // The peer at the page's canvas size, with the case's mesh and lights.
          const peer = await openPeer(browser, `${peerUrl}?size=${canvas[0]}&segments=${scene.peer.segments}&lights=${scene.peer.lights}`);
          const runs = {};
          const jobs = [
            ['site', () => drive(site, input.kind, input.slider, WARMUP + INPUTS)],
            ['peer', () => drive(peer, input.kind, 'shininess', WARMUP + INPUTS)],
          ];
          if (order++ % 2) jobs.reverse();
          for (const [which, job] of jobs) runs[which] = summary(await job());
          collect(peer);
          await peer.close();
          rows.push({ case: `${scene.name}${inspect ? ', pixel selected' : ''}`, input: input.name, ...runs });
          console.log(`${rows.at(-1).case} | ${input.name}: ${runs.site.median.toFixed(1)} ms (peer ${runs.peer.median.toFixed(1)} ms)`);
        }
        collect(site);
        await site.close();
      }
    }

    // The floor: the same driver, a key that changes nothing; one animation frame and the pixel read.
    const floorSite = await openSite(browser, siteUrl, SCENES[0], false);
    const floorPeer = await openPeer(browser, `${peerUrl}?size=${canvas[0]}`);
    const floor = {
      site: summary(await drive(floorSite, 'floor', 'shininess', WARMUP + INPUTS)),
      peer: summary(await drive(floorPeer, 'floor', 'shininess', WARMUP + INPUTS)),
    };
    collect(floorSite);
    collect(floorPeer);
    load.push(loadavg()[0]);

    report({ rows, floor, first, canvas, load, errors, sizes: { site: jsSizes(dirs.site), peer: jsSizes(dirs.peer) } });
  } finally {
    await browser?.close();
    await new Promise((resolve) => { if (server) server.close(resolve); else resolve(); });
    rmSync(tmp, { recursive: true, force: true });
  }
}

function report({ rows, floor, first, canvas, load, errors, sizes }) {
  const frames = { site: first.site.map((t) => t.frame), peer: first.peer.map((t) => t.frame) };
  const f = (x, d = 1) => (Number.isFinite(x) ? x.toFixed(d) : '–');
  const kb = (bytes) => `${(bytes / 1024).toFixed(1)} KiB`;
  const total = (list, key) => list.reduce((sum, s) => sum + s[key], 0);
  const line = (name, input, a, b) =>
    `| ${name} | ${input} | ${f(a.median)} | ${f(a.p95)} | ${f(b.median)} | ${f(b.p95)} | ${f(a.median / b.median, 2)} | ${f(a.p95 / b.p95, 2)} |`;
  const extraFrames = rows.flatMap((r) => [...r.site.drawn, ...r.peer.drawn]).filter((d) => d !== 1).length;
  const gaps = rows.map((r) => r.site.gap).filter((g) => g !== null);
  const lines = [
    `Input to new pixels, built page (${VIEWPORT.width}×${VIEWPORT.height} viewport, canvas ${canvas.join('×')}) against a one-slider three.js page (MeshPhongMaterial) at the same canvas size with each case's mesh and directional lights.`,
    `Headless Chromium, SwiftShader. Per case ${INPUTS} inputs after ${WARMUP} warm-up inputs; page and peer runs alternate. Load average ${load.map((l) => l.toFixed(1)).join(' → ')}.`,
    'Time: the key or pointer event\'s timeStamp → the frame counter has grown (checked after each animation frame) → a 1-pixel gl.readPixels → performance.now().',
    'The peer has one slider (shininess): every row\'s peer columns drive that slider, with the row\'s kind of input.',
    '',
    '| case | input | median ms | p95 ms | peer median | peer p95 | median / peer | p95 / peer |',
    '| --- | --- | --- | --- | --- | --- | --- | --- |',
    ...rows.map((r) => line(r.case, r.input, r.site, r.peer)),
    line('floor (idle page)', 'Shift key: 1 animation frame + pixel read', floor.site, floor.peer),
    '',
    `Navigation → first frame (performance.now() at window.demo.firstFrame; the peer's at its first render), median of ${LOADS} loads after one warm-up: page ${f(median(frames.site), 0)} ms, peer ${f(median(frames.peer), 0)} ms (page loads ${frames.site.map((t) => f(t, 0)).join(', ')}; peer ${frames.peer.map((t) => f(t, 0)).join(', ')}). Page with every panel shown (window.demo.ready): ${f(median(first.site.map((t) => t.ready)), 0)} ms.`,
    `Page JS (built): ${sizes.site.map((s) => `${s.name} ${kb(s.raw)} (gzip ${kb(s.gzip)})`).join('; ')}; total ${kb(total(sizes.site, 'raw'))}, gzip ${kb(total(sizes.site, 'gzip'))}`,
    `Peer JS (built): total ${kb(total(sizes.peer, 'raw'))}, gzip ${kb(total(sizes.peer, 'gzip'))}`,
    `Median gap between the key/pointer event and the slider's input event (page): ${f(median(gaps), 2)} ms. Inputs that drew other than one frame: ${extraFrames}.`,
  ];
  if (errors.length) lines.push('', 'Errors in the pages:', ...errors.map((e) => `- ${e}`));
  console.log(`\n${lines.join('\n')}`);
  mkdirSync(OUT, { recursive: true });
  writeFileSync(path.join(OUT, 'interaction.md'), `${lines.join('\n')}\n`);
  console.log(`\nwrote ${path.join(OUT, 'interaction.md')}`);
}

await main();
