// The built page's start-up on the main thread: every task over 25 ms from a Chromium trace of one load
// (after a warm-up load, so the GPU process is already running: a cold one adds 100–600 ms of context
// creation to the module's task here), with the largest events inside it, and the first contentful paint:
//   npm run build && node tests/tools/startup-tasks.js [width height] [hash] [--cold]
// --cold traces the browser's first load instead (a new GPU process, as a student's first visit has).
// For reading where start-up time goes (the WebGL context, the first frame's shader waits, the builds and
// their layouts); times are this machine's, unthrottled, and move from run to run: compare runs side by side.
import { readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { launchBrowser, loaded, mediaFeatures, serveFolder } from '../browser/harness.js';

const cold = process.argv.includes('--cold');
const [width = '375', height = '667', target = ''] = process.argv.slice(2).filter((arg) => arg !== '--cold');
const dist = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../../dist');
const site = await serveFolder(dist);
const browser = await launchBrowser();
const file = path.join(tmpdir(), `startup-trace-${process.pid}.json`);
try {
  const page = await browser.newPage();
  await page.setViewport({ width: Number(width), height: Number(height), deviceScaleFactor: 1 });
  await page.emulateMediaFeatures(mediaFeatures());
  const load = async () => {
    await page.goto(`${site.origin}/${target}`, { waitUntil: 'load' });
    await loaded(page);
  };
  if (!cold) await load();
  await page.tracing.start({ path: file, categories: ['devtools.timeline', 'disabled-by-default-devtools.timeline', 'loading', 'gpu'] });
  await load();
  await page.tracing.stop();
  const { traceEvents } = JSON.parse(readFileSync(file, 'utf8'));
  // The traced load's request for the page itself, sent from its renderer's main thread (the trace also
  // holds the warm-up page's unload).
  const url = `${site.origin}/${target}`.replace(/#.*/, '');
  const start = traceEvents.filter((e) => e.name === 'ResourceSendRequest' && e.args?.data?.url === url).sort((a, b) => b.ts - a.ts)[0];
  const main = { pid: start.pid, tid: start.tid };
  const paint = traceEvents.filter((e) => e.name === 'firstContentfulPaint' && e.pid === main.pid && e.ts > start.ts)[0];
  const onMain = traceEvents.filter((e) => e.pid === main.pid && e.tid === main.tid && e.dur);
  console.log(`${width}×${height} ${target || '(first step)'}${cold ? ', the browser\'s first load' : ''}: first contentful paint ${paint ? `${((paint.ts - start.ts) / 1000).toFixed(0)} ms after the request` : 'not in the trace'}`);
  for (const task of onMain.filter((e) => e.name === 'RunTask' && e.dur > 25000 && e.ts >= start.ts).sort((a, b) => a.ts - b.ts)) {
    const inside = onMain.filter((e) => e !== task && e.name !== 'RunTask' && e.ts >= task.ts && e.ts < task.ts + task.dur && e.dur > 3000)
      .map((e) => `${e.name}${e.args?.data?.functionName ? ` ${e.args.data.functionName}` : ''} ${(e.dur / 1000).toFixed(0)}`);
    console.log(`${((task.ts - start.ts) / 1000).toFixed(0).padStart(6)} ms  ${(task.dur / 1000).toFixed(0).padStart(4)} ms  ${[...new Set(inside)].slice(0, 6).join(' | ')}`);
  }
} finally {
  rmSync(file, { force: true });
  await browser.close();
  await site.close();
}
