// npm run bench:interaction: what a person feels when a slider moves, on the BUILT page, beside a one-slider
// three.js page (tests/bench/peer.html) driven the same way and, when asked, an older commit of the page
// (a benchmark: it asserts nothing). Every page is built with Vite into a temporary folder and served by a
// plain file server on 127.0.0.1. Puppeteer sends real input through CDP (key presses on a focused slider,
// a mouse drag across it). Two figures per input:
// - input to pixels: in the page, a capture-phase listener on the slider takes the key or pointer event's
//   timeStamp, waits until window.demo.stats().frames has grown (checked after each animation frame, from
//   a setTimeout(0) queued in a requestAnimationFrame callback, so after that frame's callbacks have run),
//   then copies one pixel of the canvas into a 1×1 2D canvas (drawImage + getImageData, which waits for
//   the canvas' content, drawn by WebGL on the page or shown as a worker's ImageBitmap) and takes
//   performance.now(): the same wait and read on every page, whatever its design;
// - main-thread work: Chromium's counters of the renderer's main thread (CDP Performance.getMetrics) over
//   the counted inputs, per input, less the same tab's floor; a worker's busy time comes from a trace.
// The floor is the same driver with a key that changes nothing (one animation frame and the pixel read).
// The pages take turns going first from case to case, so the machine's load falls on all alike. Also:
// navigation to the first frame, and the size of the built JavaScript. Prints markdown tables and writes
// them to bench-output/interaction.md.
//
//   node tests/bench/interaction.js [--baseline <git rev>]     (or BENCH_BASELINE=<rev>; default: none)
// The baseline is checked out in a temporary git worktree and built by its own config (baseline.js).
// BENCH_INPUTS (40), BENCH_WARMUP (5), BENCH_LOADS (7) and BENCH_TRACE_INPUTS (20: the traced inputs per
// case on a page with a worker; 0 skips the trace) change the counts; BENCH_SCENES (default,8 lights,256
// segments) runs some of the scenes.
import { mkdirSync, mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { createServer } from 'node:http';
import { loadavg, tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';
import { build } from 'vite';
import { launchBrowser } from '../browser/harness.js';
import { baselineRev, buildBaseline } from './baseline.js';
import { threadBusy } from './trace-threads.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const OUT = path.join(ROOT, 'bench-output');
const INPUTS = Number(process.env.BENCH_INPUTS ?? 40);
const WARMUP = Number(process.env.BENCH_WARMUP ?? 5);
const LOADS = Number(process.env.BENCH_LOADS ?? 7);
const TRACE_INPUTS = Number(process.env.BENCH_TRACE_INPUTS ?? 20);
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
const ALL_SCENES = [
  { name: 'default', patch: null, peer: { segments: 64, lights: 1 } },
  { name: '8 lights', patch: { lights: lights(8) }, peer: { segments: 64, lights: 8 } },
  { name: '256 segments', patch: { mesh: { segments: 256 } }, peer: { segments: 256, lights: 1 } },
];
const SCENES = sceneList(process.env.BENCH_SCENES);

/** The scenes BENCH_SCENES names (comma-separated), every scene without it; an unknown name stops the run. */
function sceneList(names) {
  if (!names) return ALL_SCENES;
  return names.split(',').map((name) => {
    const scene = ALL_SCENES.find((s) => s.name === name.trim());
    if (!scene) throw new Error(`BENCH_SCENES: no scene "${name}" (the scenes: ${ALL_SCENES.map((s) => s.name).join(', ')})`);
    return scene;
  });
}
// The peer has one slider, #shininess: every input drives that one there.
const INPUT_KINDS = [
  { name: 'keys, shininess', kind: 'keys', slider: 'shininess' },
  { name: 'keys, light x', kind: 'keys', slider: 'light-0-position-0' },
  { name: 'drag, shininess', kind: 'drag', slider: 'shininess' },
];

// ---- In the browser ----

/**
 * Runs in the page (the teaching page, its baseline or the peer): listens on the sliders and measures
 * every input. Each input gives one result: from the key or pointer event's timeStamp (the input event's
 * own if there was none) to the performance.now() after the frame that shows it and a one-pixel read.
 * "Shown" is the same for every design: window.demo.stats().frames has grown (a page that draws in a
 * worker counts the frames it has put on the canvas), then one pixel of the page's canvas is copied into
 * a 1×1 2D canvas (drawImage, then getImageData), which waits for the canvas' content whether a WebGL
 * context on the page or an ImageBitmap from a worker made it.
 * @param {string[]} ids the sliders to listen on (those that exist)
 */
function installProbe(ids) {
  const canvas = /** @type {HTMLCanvasElement} */ (document.getElementById('view'));
  const copy = document.createElement('canvas');
  copy.width = 1;
  copy.height = 1;
  // A CPU-backed 2D canvas: drawImage copies the pixel now, not in a later GPU task.
  const ctx = /** @type {CanvasRenderingContext2D} */ (copy.getContext('2d', { willReadFrequently: true }));
  const frames = () => window.demo.stats().frames;
  // After the next animation frame's callbacks (the page's draw among them) have run.
  const afterFrame = () => new Promise((resolve) => { requestAnimationFrame(() => setTimeout(resolve, 0)); });
  let raw = null; // the latest key or pointer event on a slider
  let floor = false; // floor mode: a keydown is measured through one frame, with nothing drawn
  let inflight = 0;
  let read = true; // off while main-thread work is counted: a read waits for the GPU on the main thread
  let blank = 0; // pixels read as transparent black: a canvas the probe could not see
  const done = [];
  const waiters = [];
  const idle = [];

  function readPixel() {
    ctx.clearRect(0, 0, 1, 1);
    ctx.drawImage(canvas, canvas.width >> 1, canvas.height >> 1, 1, 1, 0, 0, 1, 1);
    const [r, g, b, a] = ctx.getImageData(0, 0, 1, 1).data;
    if (r + g + b + a === 0) blank++;
  }
  function deliver(result) {
    if (waiters.length) waiters.shift()(result);
    else done.push(result);
  }
  async function measure(t0, source, frames0, tInput) {
    inflight++;
    try {
      const drawn = () => frames0 === null || frames() > frames0; // null: the floor, nothing to draw
      do await afterFrame(); while (!drawn());
      if (read) readPixel();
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
    blank: () => blank,
    read(on) { read = on; },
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

/** The teaching page (current or baseline) with one scene, the inspector off or on, and the probe installed. */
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
 * `counted` brackets the inputs that count: `start()` runs before input number `from` is sent and `end()`
 * once the last one is on the canvas, so a counter read in both sees those inputs and their frames only
 * (the previous input's panel pass may fall inside, as the last one's falls outside).
 * @param {{from: number, start: () => Promise<void>, end: () => Promise<void>}} [counted]
 */
async function drive(tab, kind, slider, count, counted = null) {
  await tab.bringToFront();
  await tab.focus(`#${slider}`);
  await settle(tab);
  const results = [];
  const mark = async (i) => { if (counted && i === counted.from) await counted.start(); };
  if (kind === 'keys' || kind === 'floor') {
    await tab.evaluate((on) => window.__probe.floor(on), kind === 'floor');
    const { value, max } = await tab.evaluate((id) => window.__probe.value(id), slider);
    const keys = value >= max ? ['ArrowLeft', 'ArrowRight'] : ['ArrowRight', 'ArrowLeft'];
    for (let i = 0; i < count; i++) {
      await mark(i);
      await tab.keyboard.press(kind === 'floor' ? 'Shift' : keys[i % 2]);
      results.push(await next(tab));
    }
    await counted?.end();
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
      await mark(i);
      await tab.mouse.move(x0 + ((x1 - x0) * i) / (count - 1), y);
      results.push(await next(tab));
    }
    await counted?.end();
    await tab.mouse.up();
  }
  await settle(tab);
  return results;
}

// Chromium's own counters of the renderer's main thread (CDP Performance.getMetrics, in seconds).
// TaskDuration is every task the main thread ran; Script, Layout and RecalcStyle are parts of it.
// A worker's time is in none of them: it is taken from a trace (traceWorkers below).
const METRICS = ['TaskDuration', 'ScriptDuration', 'LayoutDuration', 'RecalcStyleDuration', 'LayoutCount'];

/**
 * drive() without the pixel read (which would make the main thread wait for the GPU), with the main
 * thread's counters read before the first counted input and after the last: the results and the work
 * per counted input (ms; LayoutCount as a count).
 */
async function driveCounted(tab, kind, slider) {
  tab.cdp ??= await tab.createCDPSession();
  await tab.cdp.send('Performance.enable');
  await tab.evaluate(() => window.__probe.read(false));
  const read = async () => Object.fromEntries((await tab.cdp.send('Performance.getMetrics')).metrics.map((m) => [m.name, m.value]));
  let m0 = null;
  let m1 = null;
  const results = await drive(tab, kind, slider, WARMUP + INPUTS, {
    from: WARMUP, start: async () => { m0 = await read(); }, end: async () => { m1 = await read(); },
  });
  await tab.evaluate(() => window.__probe.read(true));
  const work = Object.fromEntries(METRICS.map((k) => [k, ((m1[k] - m0[k]) * (k.endsWith('Count') ? 1 : 1000)) / INPUTS]));
  return { results, work };
}

/** The floor of one tab, counted once: the idle driver's main-thread work per input. */
async function floorOf(tab) {
  tab.floor ??= await driveCounted(tab, 'floor', 'shininess');
  return tab.floor;
}

/**
 * The busy time per input of the tab's main thread and of its dedicated workers in a trace of TRACE_INPUTS
 * inputs, between two user-timing marks around them (trace-threads.js). Only for a tab that has a worker.
 */
async function traceWorkers(tab, kind, slider) {
  if (!tab.workers().length || !TRACE_INPUTS) return null;
  await tab.evaluate(() => window.__probe.read(false));
  await tab.tracing.start({ categories: ['toplevel', 'devtools.timeline', 'blink.user_timing'] });
  let buffer;
  try {
    await drive(tab, kind, slider, TRACE_INPUTS, {
      from: 0,
      start: () => tab.evaluate(() => { performance.mark('bench-inputs-start'); }),
      end: () => tab.evaluate(() => { performance.mark('bench-inputs-end'); }),
    });
  } finally {
    buffer = await tab.tracing.stop();
    await tab.evaluate(() => window.__probe.read(true));
  }
  const busy = threadBusy(JSON.parse(Buffer.from(buffer).toString()).traceEvents, 'bench-inputs-start', 'bench-inputs-end');
  return busy && { main: busy.main / TRACE_INPUTS, workers: busy.workers / TRACE_INPUTS, threads: busy.workerThreads };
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

async function buildAll(tmp, rev) {
  const dirs = { site: path.join(tmp, 'site'), peer: path.join(tmp, 'peer') };
  // The page exactly as `npm run build` makes it; the peer in a build of its own, so the page's bundle
  // (and its size below) is what ships, and both are minified production builds.
  await build({ root: ROOT, logLevel: 'error', build: { outDir: dirs.site, emptyOutDir: true } });
  await build({
    root: ROOT, logLevel: 'error',
    build: { outDir: dirs.peer, emptyOutDir: true, rolldownOptions: { input: path.join(ROOT, 'tests/bench/peer.html') } },
  });
  let baseline = null;
  if (rev) {
    dirs.base = path.join(tmp, 'base');
    baseline = buildBaseline(rev, dirs.base);
  }
  return { dirs, baseline };
}

/** A plain file server: /site/… from the page's build, /base/… from the baseline's, /peer/… from the peer's. */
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

/** jobs turned by `k` places: which page goes first moves on by one with every case. */
const rotate = (jobs, k) => [...jobs.slice(k % jobs.length), ...jobs.slice(0, k % jobs.length)];

async function main() {
  const rev = baselineRev(process.argv.slice(2));
  const tmp = mkdtempSync(path.join(tmpdir(), 'phong-interaction-'));
  let server = null;
  let browser = null;
  try {
    const { dirs, baseline } = await buildAll(tmp, rev);
    ({ server } = await serve(dirs));
    const origin = `http://127.0.0.1:${server.address().port}`;
    const url = { site: `${origin}/site/index.html#preset=lecture`, peer: `${origin}/peer/tests/bench/peer.html` };
    if (baseline) url.base = `${origin}/base/index.html#preset=lecture`;
    const pages = Object.keys(url); // site, peer[, base]: the order of the first case
    const sites = pages.filter((p) => p !== 'peer');
    browser = await launchBrowser();
    const load = [loadavg()[0]];
    const errors = [];
    const blank = Object.fromEntries(pages.map((p) => [p, 0]));
    const close = async (which, tab) => {
      blank[which] += await tab.evaluate(() => window.__probe?.blank() ?? 0);
      errors.push(...tab.errors.map((e) => `${tab.url()}: ${e}`));
      await tab.close();
    };

    // Navigation to the first frame: one warm-up load each, then the pages in turn, the first moving on.
    const first = Object.fromEntries(pages.map((p) => [p, []]));
    for (let i = 0; i <= LOADS; i++) {
      for (const which of rotate(pages, i)) {
        const t = await firstFrame(browser, url[which]);
        if (i > 0) first[which].push(t);
      }
    }

    // The cases: each page case beside a peer run of the same input, the order turning from case to case.
    const rows = [];
    const renderer = {};
    let canvas = null;
    let order = 0;
    for (const scene of SCENES) {
      for (const inspect of [false, true]) {
        const tabs = {};
        for (const which of sites) {
          tabs[which] = await openSite(browser, url[which], scene, inspect);
          renderer[which] ??= await tabs[which].evaluate(() => String(window.demo.renderer ?? 'main (no demo.renderer)'));
        }
        canvas ??= await tabs.site.evaluate(() => { const c = document.getElementById('view'); return [c.width, c.height]; });
        for (const input of INPUT_KINDS) {
          // The peer at the page's canvas size, with the case's mesh and lights.
          tabs.peer = await openPeer(browser, `${url.peer}?size=${canvas[0]}&segments=${scene.peer.segments}&lights=${scene.peer.lights}`);
          const runs = {};
          for (const which of rotate(pages, order++)) {
            const slider = which === 'peer' ? 'shininess' : input.slider;
            const timed = summary(await drive(tabs[which], input.kind, slider, WARMUP + INPUTS));
            const floor = await floorOf(tabs[which]);
            const { work } = await driveCounted(tabs[which], input.kind, slider);
            const workers = await traceWorkers(tabs[which], input.kind, slider);
            runs[which] = { ...timed, work, floor: floor.work, workers };
          }
          await close('peer', tabs.peer);
          const row = { case: `${scene.name}${inspect ? ', pixel selected' : ''}`, input: input.name, runs };
          rows.push(row);
          console.log(`${row.case} | ${input.name}: ${pages.map((p) => `${p} ${runs[p].median.toFixed(1)} ms, ` +
            `${(runs[p].work.TaskDuration - runs[p].floor.TaskDuration).toFixed(1)} ms main thread`).join('; ')}`);
        }
        for (const which of sites) await close(which, tabs[which]);
      }
    }

    // The floor's own timing: the idle driver on the default scene, one animation frame and the pixel read.
    const floor = {};
    for (const which of rotate(pages, order)) {
      const tab = which === 'peer' ? await openPeer(browser, `${url.peer}?size=${canvas[0]}`) : await openSite(browser, url[which], SCENES[0], false);
      floor[which] = summary(await drive(tab, 'floor', 'shininess', WARMUP + INPUTS));
      await close(which, tab);
    }
    load.push(loadavg()[0]);

    const sizes = Object.fromEntries(pages.map((p) => [p, jsSizes(dirs[p])]));
    report({ pages, baseline, rows, floor, first, canvas, load, errors, sizes, renderer, blank });
  } finally {
    await browser?.close();
    await new Promise((resolve) => { if (server) server.close(resolve); else resolve(); });
    rmSync(tmp, { recursive: true, force: true });
  }
}

function report({ pages, baseline, rows, floor, first, canvas, load, errors, sizes, renderer, blank }) {
  const shown = ['site', 'base', 'peer'].filter((p) => pages.includes(p));
  const mine = shown.filter((p) => p !== 'peer'); // the pages held against the peer
  const label = {
    site: 'current', base: baseline ? `baseline ${baseline.commit.slice(0, 7)}` : '', peer: 'peer',
  };
  const f = (x, d = 1) => (Number.isFinite(x) ? x.toFixed(d) : '–');
  const kb = (bytes) => `${(bytes / 1024).toFixed(1)} KiB`;
  const total = (list, key) => list.reduce((sum, s) => sum + s[key], 0);
  const cells = (values) => `| ${values.join(' | ')} |`;
  const rule = (n) => cells(Array(n).fill('---'));

  // Input to pixels.
  const timeHead = ['case', 'input', ...shown.flatMap((p) => [`${label[p]} median`, `${label[p]} p95`]),
    ...mine.map((p) => `${label[p]} / peer (median, p95)`)];
  const timeLine = (name, input, runs) => cells([name, input, ...shown.flatMap((p) => [f(runs[p].median), f(runs[p].p95)]),
    ...mine.map((p) => `${f(runs[p].median / runs.peer.median, 2)}, ${f(runs[p].p95 / runs.peer.p95, 2)}`)]);

  // Main-thread work per input, less the same tab's floor.
  const net = (run, key) => run.work[key] - run.floor[key];
  const workCell = (run, less = true) => {
    const v = (key) => (less ? net(run, key) : run.work[key]);
    const other = v('TaskDuration') - v('ScriptDuration') - v('LayoutDuration') - v('RecalcStyleDuration');
    return `${f(v('TaskDuration'))} (script ${f(v('ScriptDuration'))}, layout ${f(v('LayoutDuration'))} ×${f(v('LayoutCount'))}, ` +
      `style ${f(v('RecalcStyleDuration'))}, other ${f(other)})`;
  };
  // A peer whose work is within the counters' noise of its floor has no ratio to give.
  const ratio = (a, b) => (b > 0.05 ? f(a / b, 2) : '–');
  const workHead = ['case', 'input', ...shown.map((p) => `${label[p]} ms`), ...mine.map((p) => `${label[p]} / peer`)];
  const workLine = (r) => cells([r.case, r.input, ...shown.map((p) => workCell(r.runs[p])),
    ...mine.map((p) => ratio(net(r.runs[p], 'TaskDuration'), net(r.runs.peer, 'TaskDuration')))]);
  const traced = rows.flatMap((r) => shown.filter((p) => r.runs[p].workers).map((p) => ({ r, p, t: r.runs[p].workers })));

  const frames = Object.fromEntries(shown.map((p) => [p, first[p].map((t) => t.frame)]));
  const extraFrames = rows.flatMap((r) => shown.flatMap((p) => r.runs[p].drawn)).filter((d) => d !== 1).length;
  const gaps = rows.map((r) => r.runs.site.gap).filter((g) => g !== null);
  const lines = [
    `Input to new pixels and main-thread work per input, built pages (${VIEWPORT.width}×${VIEWPORT.height} viewport, canvas ${canvas.join('×')}): ` +
    `the current checkout${baseline ? `, the baseline ${baseline.commit.slice(0, 7)} ("${baseline.subject}")` : ''} and a one-slider three.js ` +
    'page (MeshPhongMaterial) at the same canvas size with each case\'s mesh and directional lights.',
    `Headless Chromium, SwiftShader. Per case ${INPUTS} inputs after ${WARMUP} warm-up inputs on each page; the page that goes first turns ` +
    `from case to case. Load average ${load.map((l) => l.toFixed(1)).join(' → ')}. ` +
    `Renderer: ${mine.map((p) => `${label[p]} ${renderer[p]}`).join(', ')}.`,
    '',
    '### Input to new pixels (ms)',
    '',
    'Time: the key or pointer event\'s timeStamp → window.demo.stats().frames has grown (checked after each animation frame) → one ' +
    'pixel of the canvas copied into a 1×1 2D canvas (drawImage, getImageData) → performance.now(). The same read on every page, ' +
    'whether it draws with WebGL on the page or shows a worker\'s ImageBitmap. The peer has one slider (shininess): every row\'s ' +
    'peer columns drive that slider, with the row\'s kind of input.',
    '',
    cells(timeHead),
    rule(timeHead.length),
    ...rows.map((r) => timeLine(r.case, r.input, r.runs)),
    timeLine('floor (idle page)', 'Shift key: 1 animation frame + pixel read', floor),
    '',
    '### Main-thread work per slider input (ms)',
    '',
    `Chromium's own counters of the renderer's main thread (CDP Performance.getMetrics: TaskDuration, and of it ScriptDuration, ` +
    `LayoutDuration with the number of layouts, RecalcStyleDuration; other: the rest of the tasks, paint, commit and the ` +
    `like), read before the first and after the last of the ${INPUTS} ` +
    'counted inputs, divided by the inputs, less the same tab\'s floor (the same driver with Shift, which changes nothing: the ' +
    'idle frame, the probe and the driver\'s own commands). TaskDuration is the main thread only: a worker\'s time is not in it ' +
    `(it is in the worker table below, where a page has one). Target: at most 1.5× the peer's.`,
    '',
    cells(workHead),
    rule(workHead.length),
    ...rows.map(workLine),
    cells(['floor (subtracted above)', 'Shift key, per tab: median over the tabs', ...shown.map((p) => workCell({ work: medianWork(rows, p) }, false)),
      ...mine.map(() => '')]),
    '',
  ];
  if (traced.length) {
    lines.push(
      '### Worker threads per slider input (ms)',
      '',
      `A trace of ${TRACE_INPUTS} more inputs of each case on a page with a dedicated worker (categories toplevel, devtools.timeline): ` +
      'the time each thread of its renderer process was busy between the first input and the last frame, divided by the inputs ' +
      '(nothing subtracted; the main thread of the same trace beside it, for scale).',
      '',
      cells(['case', 'input', 'page', 'workers ms', 'main thread ms (trace)']),
      rule(5),
      ...traced.map(({ r, p, t }) => cells([r.case, r.input, label[p], `${f(t.workers)} (${t.threads} thread${t.threads === 1 ? '' : 's'})`, f(t.main)])),
      '',
    );
  } else {
    lines.push('No page had a dedicated worker: all its work is in the main-thread table.', '');
  }
  lines.push(
    `Navigation → first frame (performance.now() at window.demo.firstFrame; the peer's at its first render), median of ${LOADS} loads ` +
    `after one warm-up: ${shown.map((p) => `${label[p]} ${f(median(frames[p]), 0)} ms (${frames[p].map((t) => f(t, 0)).join(', ')})`).join('; ')}. ` +
    `With every panel shown (window.demo.ready): ${mine.map((p) => `${label[p]} ${f(median(first[p].map((t) => t.ready)), 0)} ms`).join(', ')}.`,
    ...mine.map((p) => `${label[p]} JS (built): ${sizes[p].map((s) => `${s.name} ${kb(s.raw)} (gzip ${kb(s.gzip)})`).join('; ')}; ` +
      `total ${kb(total(sizes[p], 'raw'))}, gzip ${kb(total(sizes[p], 'gzip'))}`),
    `Peer JS (built): total ${kb(total(sizes.peer, 'raw'))}, gzip ${kb(total(sizes.peer, 'gzip'))}`,
    `Median gap between the key/pointer event and the slider's input event (current): ${f(median(gaps), 2)} ms. ` +
    `Inputs that drew other than one frame: ${extraFrames}. Probe pixels read as transparent black (a canvas the probe could not ` +
    `see): ${shown.map((p) => `${label[p]} ${blank[p]}`).join(', ')}.`,
  );
  if (errors.length) lines.push('', 'Errors in the pages:', ...errors.map((e) => `- ${e}`));
  console.log(`\n${lines.join('\n')}`);
  mkdirSync(OUT, { recursive: true });
  writeFileSync(path.join(OUT, 'interaction.md'), `${lines.join('\n')}\n`);
  console.log(`\nwrote ${path.join(OUT, 'interaction.md')}`);
}

/** The median of each counter over the floors of one page's tabs (every row carries its tab's floor). */
function medianWork(rows, page) {
  return Object.fromEntries(METRICS.map((k) => [k, median(rows.map((r) => r.runs[page].floor[k]))]));
}

await main();
