// The whole lecture on one sheet: every tour step in presentation mode, screenshot at a projector's size and
// shrunk into a grid, for looking at the lecture as a hall sees it:
//   node tests/tools/lecture-sheet.js [out.png] [WIDTHxHEIGHT] [--steps dir]
// Defaults: docs/screenshots/lecture-1920x1080.png at 1920×1080; --steps also keeps each full-size step.
// Each step is reached by PageDown from the one before, as a clicker does (as many presses as the step before
// takes), and waits for the page to settle.
import path from 'node:path';
import { mkdirSync, writeFileSync } from 'node:fs';
import { PNG } from 'pngjs';
import { openPage, startSession } from '../browser/harness.js';
import { STEPS } from '../../src/scene/tour.js';

const args = process.argv.slice(2);
const stepsAt = args.indexOf('--steps');
const stepsDir = stepsAt >= 0 ? args.splice(stepsAt, 2)[1] : null;
const [out = 'docs/screenshots/lecture-1920x1080.png', size = '1920x1080'] = args;
const [width, height] = size.split('x').map(Number);
const COLUMNS = 3;
const SHRINK = 4; // each step at a quarter of its size: 480×270 for 1080p

/**
 * The image shrunk by an integer factor, each output pixel the mean of its block.
 * @param {PNG} png
 * @param {number} k
 */
function shrink(png, k) {
  const w = Math.floor(png.width / k);
  const h = Math.floor(png.height / k);
  const small = new PNG({ width: w, height: h });
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      for (let c = 0; c < 4; c++) {
        let sum = 0;
        for (let dy = 0; dy < k; dy++) for (let dx = 0; dx < k; dx++) sum += png.data[((y * k + dy) * png.width + x * k + dx) * 4 + c];
        small.data[(y * w + x) * 4 + c] = Math.round(sum / (k * k));
      }
    }
  }
  return small;
}

/**
 * Presses PageDown until the tour shows step n (1-based): a step with work of its own takes presses first.
 * @param {import('puppeteer').Page} page
 * @param {number} n
 */
async function pressUntil(page, n) {
  for (let presses = 1; presses <= 8; presses++) {
    await page.keyboard.press('PageDown');
    await page.evaluate(() => window.demo.settled());
    if (await page.$eval('#step-counter', (el, k) => el.textContent.startsWith(`Step ${k} `), n)) return;
  }
  throw new Error(`step ${n} not shown after 8 presses of PageDown`);
}

const session = await startSession();
try {
  const before = (p) => p.setViewport({ width, height, deviceScaleFactor: 1 });
  const { page, errors } = await openPage(session.browser, `${session.url}?present#step=1`, { before });
  const shots = [];
  for (let i = 0; i < STEPS.length; i++) {
    // A step with work of its own takes presses first (the derivation's stages, a prediction's reveal).
    if (i > 0) await pressUntil(page, i + 1);
    await page.waitForFunction((n) => document.getElementById('step-counter')?.textContent.startsWith(`Step ${n} `), {}, i + 1);
    await page.waitForFunction(() => {
      const c = document.getElementById('view');
      return c.width === Math.round(c.clientWidth * devicePixelRatio);
    });
    await page.evaluate(() => window.demo.settled());
    const shot = PNG.sync.read(Buffer.from(await page.screenshot({ type: 'png' })));
    if (stepsDir) {
      mkdirSync(stepsDir, { recursive: true });
      writeFileSync(path.join(stepsDir, `step-${String(i + 1).padStart(2, '0')}.png`), PNG.sync.write(shot));
    }
    shots.push(shrink(shot, SHRINK));
  }
  const [w, h] = [shots[0].width, shots[0].height];
  const gap = 6;
  const rows = Math.ceil(shots.length / COLUMNS);
  const sheet = new PNG({ width: COLUMNS * w + (COLUMNS + 1) * gap, height: rows * h + (rows + 1) * gap });
  sheet.data.fill(255);
  shots.forEach((shot, i) => {
    const x0 = gap + (i % COLUMNS) * (w + gap);
    const y0 = gap + Math.floor(i / COLUMNS) * (h + gap);
    for (let y = 0; y < h; y++) shot.data.copy(sheet.data, ((y0 + y) * sheet.width + x0) * 4, y * w * 4, (y + 1) * w * 4);
  });
  mkdirSync(path.dirname(out), { recursive: true });
  writeFileSync(out, PNG.sync.write(sheet));
  console.log(`${out}: ${shots.length} steps at ${width}×${height}${errors.length ? `; errors: ${errors.join('; ')}` : ''}`);
} finally {
  await session.close();
}
