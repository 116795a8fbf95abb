// Where the main thread's time goes per slider input, from a Chromium trace: ArrowRight and ArrowLeft in turn on
// the focused #shininess of built pages at 1280×800, each waited for with demo.settled(), and the renderer main
// thread's task time (wall: Performance.getMetrics' TaskDuration; cpu: the thread's own time in its tasks), Paint,
// PrePaint, Layout, style, hit test, script and commit summed per input; median of the rounds:
//   npx vite build --outDir /tmp/a --emptyOutDir && node tests/tools/input-trace.js /tmp/a [/tmp/b ...]
// Several folders (two builds of different commits) are measured in turn in one browser, alternating which
// goes first, so a busy machine weighs on each alike. INPUTS (40), ROUNDS (3), HASH (#preset=lecture) and
// INSPECT=1 (a pixel selected first) change the run. For reading where paint and layout go; timings are this
// machine's and move from run to run: compare folders measured in the same run.
import path from 'node:path';
import { launchBrowser, serveFolder } from '../browser/harness.js';

const dirs = process.argv.slice(2);
if (!dirs.length) throw new Error('usage: node tests/tools/input-trace.js <built folder> [<built folder> ...]');
const INPUTS = Number(process.env.INPUTS ?? 40);
const ROUNDS = Number(process.env.ROUNDS ?? 3);
const HASH = process.env.HASH ?? '#preset=lecture';
const INSPECT = process.env.INSPECT === '1';
/** The renderer main thread's events summed per input (trace names). */
const EVENTS = { paint: 'Paint', prePaint: 'PrePaint', layout: 'Layout', style: 'UpdateLayoutTree', hitTest: 'LayoutView::HitTest', script: 'FunctionCall', commit: 'Commit' };

const sites = await Promise.all(dirs.map((dir) => serveFolder(path.resolve(dir))));
const browser = await launchBrowser();
/** @type {Record<string, number>[][]} per folder, per round */
const rounds = dirs.map(() => []);
try {
  for (let round = 0; round < ROUNDS; round++) {
    const order = [...dirs.keys()];
    if (round % 2) order.reverse();
    for (const k of order) rounds[k].push(await measure(sites[k].origin));
  }
} finally {
  await browser.close();
  await Promise.all(sites.map((site) => site.close()));
}
const median = (/** @type {number[]} */ xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const keys = ['task', 'cpu', 'layouts', ...Object.keys(EVENTS)];
console.log(`${INPUTS} inputs on #shininess, ${HASH}${INSPECT ? ', a pixel selected' : ''}: ms per input, median of ${ROUNDS} (each round)`);
console.log(['folder', ...keys].join('\t'));
dirs.forEach((dir, k) => console.log([dir, ...keys.map((key) => `${median(rounds[k].map((r) => r[key])).toFixed(2)} (${rounds[k].map((r) => r[key].toFixed(1)).join(', ')})`)].join('\t')));

/**
 * One page, one round of inputs.
 * @param {string} origin
 */
async function measure(origin) {
  const page = await browser.newPage();
  try {
    await page.setViewport({ width: 1280, height: 800, deviceScaleFactor: 1 });
    await page.goto(`${origin}/${HASH}`);
    await page.waitForFunction(() => window.demo);
    await page.evaluate(() => window.demo.ready.then(() => window.demo.filled));
    if (INSPECT) {
      const box = await (await page.$('#view'))?.boundingBox();
      if (!box) throw new Error('no #view on the page');
      await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
      await page.waitForFunction(() => window.demo.inspected() != null);
    }
    await page.focus('#shininess');
    const press = async (/** @type {number} */ i) => {
      await page.keyboard.press(i % 2 ? 'ArrowLeft' : 'ArrowRight');
      await page.evaluate(() => window.demo.settled());
    };
    for (let i = 0; i < 4; i++) await press(i); // warm-up
    const cdp = await page.createCDPSession();
    await cdp.send('Performance.enable');
    const metrics = async () => Object.fromEntries((await cdp.send('Performance.getMetrics')).metrics.map((m) => [m.name, m.value]));
    await page.tracing.start({ categories: ['devtools.timeline', 'disabled-by-default-devtools.timeline', 'blink'] });
    const before = await metrics();
    for (let i = 0; i < INPUTS; i++) await press(i);
    const after = await metrics();
    const { traceEvents } = JSON.parse(Buffer.from(await page.tracing.stop()).toString());
    // The page's renderer main thread: of the CrRendererMain threads, the one with the most events.
    const threads = traceEvents.filter((e) => e.name === 'thread_name' && e.args?.name === 'CrRendererMain');
    const count = (t) => traceEvents.filter((e) => e.pid === t.pid && e.tid === t.tid).length;
    const main = threads.reduce((best, t) => (count(t) > count(best) ? t : best));
    /** @type {Record<string, number>} */
    const result = {
      task: ((after.TaskDuration - before.TaskDuration) * 1000) / INPUTS,
      layouts: (after.LayoutCount - before.LayoutCount) / INPUTS,
    };
    // The thread's own CPU time in its tasks: unlike wall time, it does not grow while other processes have the cores.
    result.cpu = traceEvents.filter((e) => e.pid === main.pid && e.tid === main.tid && e.ph === 'X' && e.name === 'RunTask')
      .reduce((sum, e) => sum + (e.tdur ?? 0) / 1000, 0) / INPUTS;
    for (const [key, name] of Object.entries(EVENTS)) {
      result[key] = traceEvents.filter((e) => e.pid === main.pid && e.tid === main.tid && e.ph === 'X' && e.name === name)
        .reduce((sum, e) => sum + e.dur / 1000, 0) / INPUTS;
    }
    return result;
  } finally {
    await page.close();
  }
}
