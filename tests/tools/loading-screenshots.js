// The built page as a phone shows it while it loads: three screenshots from Chromium's own filmstrip (a
// performance trace with screenshots, JPEGs at the trace's scale), at 375×667 with the CPU slowed 4× (as
// Lighthouse's phone), served from dist/ (npm run build first):
//   node tests/tools/loading-screenshots.js [out-dir] [hash]
// Writes <out-dir>/loading-375x667.png: the first paint with content, the first paint after the picture was
// drawn and the first after the panels were shown, side by side, with when each happened after the page was
// requested. Waits for the page's own promises and frames, never for time.
import { mkdirSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { launchBrowser, openPage, serveFolder } from '../browser/harness.js';

const [outDir = 'docs/screenshots', target = ''] = process.argv.slice(2);
mkdirSync(outDir, { recursive: true });
const dist = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../../dist');
const site = await serveFolder(dist);
const browser = await launchBrowser();
const session = { browser, url: `${site.origin}/` };
try {
  // A first load, so the traced one is not the browser's first start.
  const warm = await openPage(session.browser, session.url + target);
  await warm.page.close();
  const { page } = await openPage(session.browser, 'about:blank', { wait: false });
  await page.setViewport({ width: 375, height: 667, deviceScaleFactor: 1 });
  await (await page.createCDPSession()).send('Emulation.setCPUThrottlingRate', { rate: 4 });
  await page.evaluateOnNewDocument(() => {
    window.__marks = {};
    addEventListener('DOMContentLoaded', () => {
      // User-timing marks are in the trace, on its clock.
      window.demo?.firstFrame.then(() => { performance.mark('first-frame'); }, () => {});
      window.demo?.filled.then(() => { performance.mark('filled'); window.__marks.filled = true; });
    });
  });
  await page.tracing.start({ screenshots: true, categories: ['devtools.timeline', 'disabled-by-default-devtools.screenshot', 'loading', 'blink.user_timing'] });
  await page.goto(session.url + target, { waitUntil: 'load' });
  await page.waitForFunction(() => window.__marks.filled !== undefined);
  // Ten frames more, so the screenshot of the frame that showed the panels is in the trace.
  await page.evaluate(() => new Promise((resolve) => {
    let frames = 10;
    const next = () => (--frames ? requestAnimationFrame(next) : resolve(undefined));
    requestAnimationFrame(next);
  }));
  const trace = JSON.parse(Buffer.from(await page.tracing.stop()).toString('utf8'));
  if (process.env.DEBUG_TRACE) writeFileSync(process.env.DEBUG_TRACE, JSON.stringify(trace));
  const events = trace.traceEvents;
  const first = (name) => events.filter((e) => e.name === name).sort((a, b) => a.ts - b.ts)[0];
  const start = first('navigationStart') ?? first('fetchStart') ?? first('ResourceSendRequest');
  const shots = events.filter((e) => e.name === 'Screenshot').sort((a, b) => a.ts - b.ts);
  const frames = [];
  for (const [name, label, event] of [['first-paint', 'first paint', first('firstContentfulPaint')],
    ['first-frame', 'the picture drawn', first('first-frame')], ['panels', 'the panels shown', first('filled')]]) {
    const shot = shots.find((e) => e.ts >= event.ts) ?? shots.at(-1);
    const ms = (event.ts - start.ts) / 1000;
    frames.push({ label: `${label}: ${(ms / 1000).toFixed(2)} s`, jpeg: shot.args.snapshot });
    console.log(`${name}: ${ms.toFixed(0)} ms after the request (the screenshot ${((shot.ts - event.ts) / 1000).toFixed(0)} ms later)`);
  }
  // The three side by side with their times, as one PNG (the trace's screenshots are JPEGs at its scale).
  const strip = await browser.newPage();
  await strip.setViewport({ width: 1000, height: 600, deviceScaleFactor: 1 });
  await strip.setContent(`<body style="margin:0;padding:10px;display:flex;gap:12px;font:14px system-ui,sans-serif;background:#fff">${
    frames.map((f) => `<figure style="margin:0"><img style="display:block;border:1px solid #999" src="data:image/jpeg;base64,${f.jpeg}">` +
      `<figcaption style="margin-top:4px">${f.label}</figcaption></figure>`).join('')}</body>`);
  await strip.evaluate(() => Promise.all([...document.images].map((img) => img.decode())));
  const file = path.join(outDir, 'loading-375x667.png');
  await strip.screenshot({ path: file, clip: await strip.evaluate(() => {
    const r = document.body.getBoundingClientRect();
    return { x: 0, y: 0, width: Math.ceil(Math.max(...[...document.querySelectorAll('figure')].map((f) => f.getBoundingClientRect().right)) + 10), height: Math.ceil(r.height) };
  }) });
  console.log(`wrote ${file}`);
  await page.close();
} finally {
  await browser.close();
  await site.close();
}
