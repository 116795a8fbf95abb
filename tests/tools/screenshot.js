// Screenshots of the whole page at the sizes people use, for looking at the layout:
//   node tests/tools/screenshot.js [out-dir] [hash-or-query ...]
// Writes <out-dir>/<width>x<height>[-<n>].png for 1280×800, 375×667 and 1920×1080 (SIZES overrides,
// e.g. SIZES=1366x768,1024x768); PREFIX goes before each name (PREFIX=de- gives de-1280x800.png). Each
// waits for the canvas' drawing buffer to match its laid-out size and for the page to settle, never for time.
import path from 'node:path';
import { mkdirSync } from 'node:fs';
import { loaded, openPage, startSession } from '../browser/harness.js';

const [outDir = 'screenshots', ...targets] = process.argv.slice(2);
const sizes = (process.env.SIZES ?? '1280x800,375x667,1920x1080').split(',').map((s) => s.split('x').map(Number));
mkdirSync(outDir, { recursive: true });
const session = await startSession();
try {
  for (const [index, target] of (targets.length ? targets : ['']).entries()) {
    for (const [width, height] of sizes) {
      const before = (p) => p.setViewport({ width, height, deviceScaleFactor: 1 });
      const { page, errors } = await openPage(session.browser, session.url + target, { wait: false, before });
      await loaded(page);
      await page.waitForFunction(() => {
        const c = document.getElementById('view');
        return c.width === Math.round(c.clientWidth * devicePixelRatio);
      });
      await page.evaluate(() => window.demo.settled());
      const file = path.join(outDir, `${process.env.PREFIX ?? ''}${width}x${height}${targets.length > 1 ? `-${index}` : ''}.png`);
      await page.screenshot({ path: file });
      const scroll = await page.evaluate(() => [document.documentElement.scrollWidth, document.documentElement.scrollHeight]);
      console.log(`${file}  page ${scroll.join('×')}${errors.length ? `  errors: ${errors.join('; ')}` : ''}`);
      await page.close();
    }
  }
} finally {
  await session.close();
}
