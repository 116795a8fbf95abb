// The page does not jump while it loads. Every `layout-shift` performance entry from the
// navigation until the first frame is drawn and the panels are filled and shown (window.demo.filled),
// at a phone's size (with the CPU slowed 4×, as Lighthouse's phone) and a laptop's, sums to at most 0.1
// (Lighthouse's "good"). Waits for states: the page's promise, then one rendered frame after it, so a
// shift in the frame that shows the panels is reported before the entries are read.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { openPage, startSession } from './harness.js';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

/** Lighthouse's threshold for a good cumulative layout shift. */
const GOOD_CLS = 0.1;

/** Records every layout shift from the start of the document, with what moved. */
function recordShifts() {
  window.__layoutShifts = [];
  const describe = (node) => {
    if (!node) return '?';
    if (node.nodeType !== 1) return node.parentElement ? `text in ${describe(node.parentElement)}` : node.nodeName;
    return `${node.tagName.toLowerCase()}${node.id ? `#${node.id}` : ''}${node.classList.length ? `.${[...node.classList].join('.')}` : ''}`;
  };
  const observer = new PerformanceObserver((list) => {
    for (const entry of list.getEntries()) {
      window.__layoutShifts.push({
        value: entry.value,
        at: Math.round(entry.startTime),
        recentInput: entry.hadRecentInput,
        moved: entry.sources.map((s) => `${describe(s.node)} y ${Math.round(s.previousRect.y)}→${Math.round(s.currentRect.y)}, ` +
          `height ${Math.round(s.previousRect.height)}→${Math.round(s.currentRect.height)}`),
      });
    }
  });
  observer.observe({ type: 'layout-shift', buffered: true });
  window.__takeShifts = () => {
    for (const entry of observer.takeRecords()) {
      window.__layoutShifts.push({ value: entry.value, at: Math.round(entry.startTime), moved: [] });
    }
    return window.__layoutShifts;
  };
}

const CASES = [
  { width: 375, height: 667, cpu: 4, target: '' },
  { width: 375, height: 667, cpu: 4, target: '#preset=two-lights&state=not-a-state' }, // a message in the notes
  { width: 1280, height: 800, cpu: 1, target: '' },
  { width: 1280, height: 800, cpu: 1, target: '#preset=non-uniform-scale' },
];

for (const { width, height, cpu, target } of CASES) {
  test(`${width}×${height}${cpu > 1 ? ` (CPU ${cpu}× slower)` : ''} ${target || 'the first step'}: layout shifts while loading sum to ≤ ${GOOD_CLS}`, async () => {
    const { page, errors } = await openPage(session.browser, session.url + target, {
      wait: false,
      before: async (p) => {
        await p.setViewport({ width, height, deviceScaleFactor: 1 });
        if (cpu > 1) await (await p.createCDPSession()).send('Emulation.setCPUThrottlingRate', { rate: cpu });
        await p.evaluateOnNewDocument(recordShifts);
      },
    });
    try {
      await page.waitForFunction(() => window.demo);
      await page.evaluate(() => window.demo.filled);
      assert.equal(await page.evaluate(() => document.documentElement.classList.contains('filling')), false, 'the panels are shown');
      // The frame that shows the panels: its shifts are reported after it is rendered.
      await page.evaluate(() => new Promise((resolve) => { requestAnimationFrame(() => setTimeout(resolve)); }));
      const shifts = await page.evaluate(() => window.__takeShifts());
      const total = shifts.reduce((sum, s) => sum + s.value, 0);
      const report = shifts.map((s) => `${s.value.toFixed(4)} at ${s.at} ms: ${s.moved.join('; ')}`).join('\n  ');
      console.log(`${width}×${height} ${target || '(first step)'}: ${shifts.length} shifts, sum ${total.toFixed(4)}${report ? `\n  ${report}` : ''}`);
      assert.ok(total <= GOOD_CLS, `the layout shifts sum to ${total.toFixed(3)}:\n  ${report}`);
      assert.deepEqual(errors, []);
    } finally {
      await page.close();
    }
  });
}

test('before the first frame the canvas already shows the scene\'s background, not a new WebGL canvas\' black', async () => {
  const { page, errors } = await openPage(session.browser, session.url, {
    wait: false,
    before: (p) => p.evaluateOnNewDocument(() => {
      // When main.js publishes window.demo (the end of its first task, before any animation frame):
      // the frames drawn so far and the pixel at the canvas' centre.
      let demo;
      Object.defineProperty(window, 'demo', {
        configurable: true,
        get: () => demo,
        set(value) {
          demo = value;
          const canvas = /** @type {HTMLCanvasElement} */ (document.getElementById('view'));
          let pixel;
          if (value.renderer === 'main') {
            // The page draws on its own canvas: what its drawing buffer holds.
            const gl = canvas.getContext('webgl2');
            pixel = new Uint8Array(4);
            gl.readPixels(canvas.width >> 1, canvas.height >> 1, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
          } else {
            // The render worker draws: until its first frame comes the canvas is transparent, and its own
            // background shows.
            pixel = getComputedStyle(canvas).backgroundColor.match(/\d+/g).map(Number).concat(255).slice(0, 4);
          }
          window.__beforeFirstFrame = { frames: value.stats().frames, pixel: Array.from(pixel) };
        },
      });
    }),
  });
  try {
    await page.waitForFunction(() => window.__beforeFirstFrame);
    const { frames, pixel } = await page.evaluate(() => window.__beforeFirstFrame);
    assert.equal(frames, 0, 'no frame drawn yet');
    const expected = Math.round((await page.evaluate(() => window.demo.firstFrame.then(() => window.demo.scene().background[0]))) * 255);
    assert.deepEqual(pixel, [expected, expected, expected, 255], 'the background\'s grey');
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});
