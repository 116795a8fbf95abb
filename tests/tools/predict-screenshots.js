// Screenshots of the tour's prediction steps, entered through the tour as a class meets them: the
// question, then the revealed picture, at 1280×800, 375×667 and presenting at 1920×1080 and 1366×768:
//   node tests/tools/predict-screenshots.js [out-dir]       (SCHEME=light: the light theme)
// Each waits for the question to be built and the page to settle, never for time.
import path from 'node:path';
import { mkdirSync } from 'node:fs';
import { loaded, openPage, startSession } from '../browser/harness.js';
import { STEPS } from '../../src/scene/tour.js';

const [outDir = 'screenshots'] = process.argv.slice(2);
const SIZES = [[1280, 800, ''], [375, 667, ''], [1920, 1080, '?present'], [1366, 768, '?present']];
const scheme = process.env.SCHEME === 'light' ? 'light' : 'dark';
mkdirSync(outDir, { recursive: true });
const session = await startSession();
try {
  for (const [at, step] of STEPS.entries()) {
    if (step.activity !== 'predict') continue;
    for (const [width, height, query] of SIZES) {
      const before = (p) => p.setViewport({ width, height, deviceScaleFactor: 1 });
      // The step after, then Previous (the last step: the one before, then Next).
      const from = at + 1 < STEPS.length ? at + 1 : at - 1;
      const { page, errors } = await openPage(session.browser, `${session.url}${query}#preset=${STEPS[from].preset}`, { wait: false, before, scheme });
      await loaded(page);
      await page.evaluate((next) => document.getElementById(next ? 'tour-next' : 'tour-previous').click(), from < at);
      await page.waitForFunction(() => document.querySelector('.predict-area') && !document.querySelector('.predict-area').textContent.includes('Loading'));
      await page.evaluate(() => window.demo.settled());
      const name = `${step.preset}-${width}x${height}${scheme === 'light' ? '-light' : ''}`;
      await page.screenshot({ path: path.join(outDir, `${name}-ask.png`) });
      await page.click('.predict-reveal');
      await page.waitForFunction(() => document.querySelector('.predict-answer')?.textContent !== '');
      await page.evaluate(() => window.demo.settled());
      await page.screenshot({ path: path.join(outDir, `${name}-revealed.png`) });
      console.log(`${name}${errors.length ? `  errors: ${errors.join('; ')}` : ''}`);
      await page.close();
    }
  }
} finally {
  await session.close();
}
