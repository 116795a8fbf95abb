// Screenshots of each Practice kind with its feedback, for looking at (and for docs/screenshots):
//   node tests/tools/practice-screenshots.js [out-dir] [seed]
// For each kind: the exercise at the seed (7 by default), answered with a common mistake (the wrong
// answer's feedback names it), then "Show the answer". Writes <out-dir>/practice-<kind>.png at 1280 px
// wide and as tall as the exercise. Waits for the pictures and the feedback, never for time.
import path from 'node:path';
import { mkdirSync } from 'node:fs';
import { openPage, startSession } from '../browser/harness.js';

const [outDir = 'screenshots', seedText = '7'] = process.argv.slice(2);
mkdirSync(outDir, { recursive: true });
const fmt = (x) => String(Math.round(x * 1e4) / 1e4);

/** Each kind's common mistake, typed or clicked as a student would (from the exercise's key). */
const MISTAKES = {
  'normal-matrix': (page, e) => typeCells(page, e.key.inverse.flat().map(fmt)),
  'which-picture': (page, e) => page.click(`.practice-choice input[value="${Object.keys(e.key.normals).find((k) => k !== e.key.right)}"]`),
  'light-pixel': (page, e) => typeCells(page, e.key.mistakes[0].rgb.map(fmt)),
  highlight: async (page, e) => {
    const box = await (await page.$('.practice-point canvas')).boundingBox();
    const k = box.width / e.form.picture.size;
    await page.mouse.click(box.x + e.key.diffuse.x * k, box.y + e.key.diffuse.y * k);
  },
  inverse: (page, e) => typeCells(page, e.key.M.flat().map(fmt)),
};

async function typeCells(page, texts) {
  const cells = await page.$$('.practice-cell');
  for (const [i, cell] of cells.entries()) await cell.evaluate((input, text) => { input.value = text; }, texts[i] ?? '');
}

const session = await startSession();
try {
  for (const [kind, mistake] of Object.entries(MISTAKES)) {
    const before = (p) => p.setViewport({ width: 1280, height: 800, deviceScaleFactor: 1 });
    const { page, errors } = await openPage(session.browser, `${session.url}#practice=${kind}&seed=${seedText}`, { before });
    await page.evaluate(() => window.demo.practice.ready());
    const exercise = await page.evaluate(() => window.demo.practice.exercise());
    await mistake(page, exercise);
    if (kind !== 'highlight') await page.click('.practice-check');
    await page.waitForSelector('.practice-feedback > p');
    await page.click('.practice-show');
    await page.evaluate(() => window.demo.practice.ready());
    // As tall as the exercise, so the feedback and the answer are in the picture.
    const height = await page.evaluate(() => document.getElementById('practice').scrollHeight + 60);
    await page.setViewport({ width: 1280, height, deviceScaleFactor: 1 });
    await page.evaluate(() => window.demo.practice.ready());
    const file = path.join(outDir, `practice-${kind}.png`);
    await page.screenshot({ path: file });
    const feedback = await page.$eval('.practice-feedback', (el) => el.textContent);
    console.log(`${file}  ${feedback.slice(0, 110)}…${errors.length ? `  errors: ${errors.join('; ')}` : ''}`);
    await page.close();
  }
} finally {
  await session.close();
}
