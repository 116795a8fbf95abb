// The start-up's main-thread tasks, as a phone would block on them: built pages loaded at 412×823 (device scale
// 1.75) until demo.filled and two frames more, from a Chromium trace of the renderer's main thread; the folders
// in turn in one browser, alternating which goes first, after one warm-up load:
//   npx vite build --outDir /tmp/a --emptyOutDir && node tests/tools/startup-blocking.js /tmp/a [/tmp/b ...]
// Prints medians of RUNS (5) loads: style and layout, the longest task, the tasks over 12 ms, and Σ max(0, 4·t − 50)
// over the tasks t: Lighthouse's phone runs the CPU 4× slower and counts what a task holds past 50 ms. For
// comparing builds measured in the same run; the times are this machine's.
import path from 'node:path';
import { launchBrowser, serveFolder } from '../browser/harness.js';

const dirs = process.argv.slice(2);
if (!dirs.length) throw new Error('usage: node tests/tools/startup-blocking.js <built folder> [<built folder> ...]');
const RUNS = Number(process.env.RUNS ?? 5);
const HASH = process.env.HASH ?? '#preset=lecture';
const sites = await Promise.all(dirs.map((dir) => serveFolder(path.resolve(dir))));
const browser = await launchBrowser();
/** @type {Record<string, number>[][]} */
const loads = dirs.map(() => []);
try {
  await load(sites[0].origin, false); // the GPU process and the caches, once
  for (let run = 0; run < RUNS; run++) {
    const order = [...dirs.keys()];
    if (run % 2) order.reverse();
    for (const k of order) loads[k].push(/** @type {Record<string, number>} */ (await load(sites[k].origin, true)));
  }
} finally {
  await browser.close();
  await Promise.all(sites.map((site) => site.close()));
}
const median = (/** @type {number[]} */ xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const keys = ['style', 'layout', 'longest', 'over12', 'blocking', 'filled'];
console.log(`412×823, ${HASH}: ms, median of ${RUNS} loads (over12: tasks over 12 ms; blocking: Σ max(0, 4·task − 50); filled: demo.filled)`);
console.log(['folder', ...keys].join('\t'));
dirs.forEach((dir, k) => console.log([dir, ...keys.map((key) => median(loads[k].map((l) => l[key])).toFixed(key === 'over12' ? 0 : 1))].join('\t')));

/**
 * One load, traced or not.
 * @param {string} origin
 * @param {boolean} traced
 */
async function load(origin, traced) {
  const page = await browser.newPage();
  try {
    await page.setViewport({ width: 412, height: 823, deviceScaleFactor: 1.75 });
    if (traced) await page.tracing.start({ categories: ['devtools.timeline', 'disabled-by-default-devtools.timeline'] });
    await page.goto(`${origin}/${HASH}`);
    await page.waitForFunction(() => window.demo);
    const filled = await page.evaluate(() => window.demo.filled.then(() => {
      const at = performance.now();
      return new Promise((resolve) => { requestAnimationFrame(() => requestAnimationFrame(() => resolve(at))); });
    }));
    if (!traced) return null;
    const { traceEvents } = JSON.parse(Buffer.from(await page.tracing.stop()).toString());
    // The page's renderer main thread: of the CrRendererMain threads, the one with the most events.
    const threads = traceEvents.filter((e) => e.name === 'thread_name' && e.args?.name === 'CrRendererMain');
    const count = (t) => traceEvents.filter((e) => e.pid === t.pid && e.tid === t.tid).length;
    const main = threads.reduce((best, t) => (count(t) > count(best) ? t : best));
    const events = traceEvents.filter((e) => e.pid === main.pid && e.tid === main.tid && e.ph === 'X' && e.dur);
    const tasks = events.filter((e) => e.name === 'RunTask').map((e) => e.dur / 1000);
    const sum = (/** @type {string} */ name) => events.filter((e) => e.name === name).reduce((total, e) => total + e.dur / 1000, 0);
    return {
      style: sum('UpdateLayoutTree'),
      layout: sum('Layout'),
      longest: Math.max(...tasks),
      over12: tasks.filter((t) => t > 12).length,
      blocking: tasks.reduce((total, t) => total + Math.max(0, 4 * t - 50), 0),
      filled,
    };
  } finally {
    await page.close();
  }
}
