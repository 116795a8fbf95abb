// The printed handout: with print media, after the page's beforeprint, the picture (as an
// image of the current frame), the step's caption, the equation and the matrices are on the paper, in
// black on white whatever the theme; the controls, the picture's tools, the inspector, the tour's buttons
// and the Explore/Practice links are not. afterprint gives the page back as it was; Chrome's own print
// path (page.pdf()) fires the same events and makes a PDF. Practice prints its exercise without its form.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import pixelmatch from 'pixelmatch';
import { PNG } from 'pngjs';
import { PIXEL_BUDGET, THRESHOLD, emulateMedia, openPage, readCanvasPixels, startSession } from './harness.js';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

// A dark theme's rules, as a theme sets them (on <html data-theme>, outweighing :root): the handout
// must still be black on white.
const DARK_THEME = `
  :root[data-theme="print-test-dark"] { --bg: #101820; --panel: #202830; --text: #f0f0f0; --muted: #c8c8c8; --accent: #9cf; }
  :root[data-theme="print-test-dark"] body { background: #101820; color: #f0f0f0; }`;

/** The page at the non-uniform scale step, changed after its first frame (so a stale picture shows). */
async function openChangedScene() {
  const opened = await openPage(session.browser, `${session.url}#preset=non-uniform-scale`);
  const { page } = opened;
  await page.addStyleTag({ content: DARK_THEME });
  await page.evaluate(() => { document.documentElement.dataset.theme = 'print-test-dark'; });
  await page.evaluate(() => window.demo.set({ material: { shininess: 20 } }));
  await page.evaluate(() => window.demo.settled());
  return opened;
}

/** Whether each selector's element has a box with an area (false: none, or a zero size). */
const shown = (page, selectors) => Promise.all(selectors.map(async (selector) => {
  const element = await page.$(selector);
  assert.ok(element, `${selector} is on the page`);
  // An image has its size once decoded (the print picture is a data: URL set at beforeprint); a busy
  // machine may measure it before that. decode() rejects for an image that cannot be drawn.
  await element.evaluate((el) => (el instanceof HTMLImageElement ? el.decode() : undefined));
  const box = await element.boundingBox();
  return [selector, Boolean(box && box.width > 0 && box.height > 0)];
}));

/** A computed 'rgb(…)' colour's contrast with white paper (WCAG's ratio: 21 for black, 1 for white). */
function contrastWithWhite(css) {
  const [r, g, b] = css.match(/[\d.]+/g).slice(0, 3).map((v) => {
    const c = Number(v) / 255;
    return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
  });
  return 1.05 / (0.2126 * r + 0.7152 * g + 0.0722 * b + 0.05);
}

/** The data URL's PNG. */
const decodeDataUrl = (url) => PNG.sync.read(Buffer.from(url.replace(/^data:image\/png;base64,/, ''), 'base64'));

/** How many pixels of two same-sized images differ, by the harness's threshold. */
function differing(a, b) {
  assert.deepEqual([a.width, a.height], [b.width, b.height], 'the two images have one size');
  return pixelmatch(a.data, b.data, null, a.width, a.height, { threshold: THRESHOLD });
}

/** Whether the notes (the tour's box first) start below the picture's image: one column, not two. */
const notesAfterPicture = (page) => page.evaluate(() =>
  document.getElementById('tour').getBoundingClientRect().top >= document.querySelector('.print-picture').getBoundingClientRect().bottom);

const PRINTED = ['.print-picture', '#step-title', '#caption', '#equation .eq', '#matrices table.matrix', '.print-link'];
const NOT_PRINTED = ['#controls', '.picture-tools', '#inspector-panel', '.tour-buttons', '#tour-previous', '#tour-next',
  '#present', 'nav.view-switch', '#theme-switch', '#theme', '#explore-link', '#practice-link', '#stack-panel'];

test('the printed page is a handout: the current picture, its caption, the equation and the matrices on white, no controls', async () => {
  const { page, errors } = await openChangedScene();
  try {
    // The reader closed the matrices, then changed the scale: the closed panel has not shown it.
    await page.evaluate(() => { document.getElementById('matrices-panel').open = false; });
    await page.evaluate(() => window.demo.set({ transform: { scale: [2, 0.6, 1] } }));
    await page.evaluate(() => window.demo.settled());

    // What the browser does before it prints; the matrices must be written by then, not in a later task.
    const matricesAtPrint = await page.evaluate(() => {
      window.dispatchEvent(new Event('beforeprint'));
      return document.getElementById('matrices').textContent;
    });
    assert.match(matricesAtPrint, /S = diag\(2\.000, 0\.600, 1\.000\)/, 'the matrices show the scene being printed');
    const frame = await readCanvasPixels(page);
    await emulateMedia(page, 'print');

    for (const [selector, visible] of await shown(page, PRINTED)) assert.ok(visible, `${selector} is printed`);
    for (const selector of NOT_PRINTED) {
      assert.equal(await page.$eval(selector, (el) => el.getBoundingClientRect().height), 0, `${selector} takes no room`);
      assert.equal(await (await page.$(selector)).boundingBox(), null, `${selector} is not printed`);
    }
    assert.equal(await page.$eval('#view', (el) => getComputedStyle(el).visibility), 'hidden', 'the canvas gives way to its image');
    // Laid out for print, the canvas keeps its drawing buffer (a new size would clear it until a frame is drawn).
    await page.evaluate(() => new Promise((resolve) => { requestAnimationFrame(() => requestAnimationFrame(resolve)); }));
    assert.deepEqual(await page.$eval('#view', (el) => [el.width, el.height]), [frame.width, frame.height], 'the canvas is not resized for print');
    // Nothing is clipped to the screen's height (Chrome prints past a 100vh body, other browsers stop
    // at it): the body holds the whole handout, longer than the window, and does not hide what overflows.
    const body = await page.evaluate(() => ({
      height: document.body.getBoundingClientRect().height, window: window.innerHeight, overflow: getComputedStyle(document.body).overflowY,
    }));
    assert.ok(body.height > body.window, `the body runs on past the window's height (${body.height} px, window ${body.window})`);
    assert.equal(body.overflow, 'visible');
    assert.ok(await notesAfterPicture(page), 'the notes come after the picture, not beside it');

    // Black on white, whatever the theme says.
    const colours = await page.evaluate(() => {
      const style = (selector) => getComputedStyle(document.querySelector(selector));
      return {
        backgrounds: ['html', 'body', '#tour', '#matrices-panel'].map((s) => [s, style(s).backgroundColor]),
        texts: ['body', '#step-title', '#caption', '.tour-head', '.equation h2', '#equation .eq-line', '#equation .katex', '#equation span.eq-term.eq-on',
          '#matrices-panel > summary', '#matrices td', '#matrices figcaption'].map((s) => [s, style(s).color]),
        borders: [['table.matrix', style('#matrices table.matrix').borderLeftColor]],
      };
    });
    for (const [selector, colour] of colours.backgrounds) {
      assert.ok(['rgb(255, 255, 255)', 'rgba(0, 0, 0, 0)'].includes(colour), `${selector}'s background is white or clear (${colour})`);
    }
    assert.equal(colours.backgrounds[1][1], 'rgb(255, 255, 255)', 'the page is white');
    for (const [selector, colour] of [...colours.texts, ...colours.borders]) {
      assert.ok(contrastWithWhite(colour) >= 7, `${selector} is dark on the paper (${colour}: ${contrastWithWhite(colour).toFixed(1)}:1)`);
    }

    // The image is the frame on the canvas: the scene as changed, not an earlier frame.
    const { src, alt } = await page.$eval('.print-picture', (img) => ({ src: img.src, alt: img.alt }));
    assert.match(alt, /^The picture: A non-uniform scale needs N\. /);
    const picture = decodeDataUrl(src);
    const budget = Math.floor(PIXEL_BUDGET * frame.width * frame.height);
    const off = differing(picture, frame);
    assert.ok(off <= budget, `the printed picture is the canvas' frame: ${off} pixels differ (budget ${budget})`);

    // After printing: the canvas again, the image and the link gone, the matrices closed as the reader left them.
    await page.evaluate(() => window.dispatchEvent(new Event('afterprint')));
    await emulateMedia(page, null);
    // The screen's layout comes back in the next rendering step, and with it any resize of the drawing
    // buffer (a ResizeObserver callback, which asks for a frame): two animation frames, the buffer at the
    // canvas' laid-out size, then the page settled.
    await page.evaluate(() => new Promise((resolve) => { requestAnimationFrame(() => requestAnimationFrame(() => resolve())); }));
    await page.waitForFunction(() => {
      const c = /** @type {HTMLCanvasElement} */ (document.getElementById('view'));
      return c.width === Math.max(1, Math.round(c.clientWidth * devicePixelRatio));
    });
    await page.evaluate(() => window.demo.settled());
    assert.equal(await page.$$eval('.print-only', (els) => els.length), 0, 'the print view\'s elements are gone');
    assert.equal(await page.$eval('#matrices-panel', (el) => el.open), false, 'the matrices are closed again');
    const [[, canvasShown]] = await shown(page, ['#view']);
    assert.ok(canvasShown, 'the canvas is on the screen');
    assert.equal(await page.$eval('#view', (el) => getComputedStyle(el).visibility), 'visible');
    const after = await readCanvasPixels(page);
    const afterwards = differing(after, frame);
    assert.ok(afterwards <= budget, `the canvas still shows the scene: ${afterwards} pixels differ (budget ${budget})`);
    for (const [selector, visible] of await shown(page, ['#controls', '#inspector-panel', '#tour-next'])) assert.ok(visible, `${selector} is back`);
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

test('printed from presentation mode, the page is the same handout', async () => {
  const { page, errors } = await openPage(session.browser, `${session.url}?present#preset=non-uniform-scale`);
  try {
    assert.ok(await page.evaluate(() => document.documentElement.classList.contains('presenting')));
    await page.evaluate(() => window.dispatchEvent(new Event('beforeprint')));
    await emulateMedia(page, 'print');
    for (const [selector, visible] of await shown(page, [...PRINTED, 'header h1', '.equation h2'])) assert.ok(visible, `${selector} is printed`);
    for (const selector of [...NOT_PRINTED, '#step-values']) assert.equal(await (await page.$(selector)).boundingBox(), null, `${selector} is not printed`);
    assert.ok(await notesAfterPicture(page), 'the notes come after the picture, not beside it');
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

test('the normal-error view prints its colour legend, and an open matrix stack prints', async () => {
  const { page, errors } = await openChangedScene();
  try {
    await page.evaluate(() => window.demo.set({ view: { output: 'normal-error' } }));
    await page.evaluate(() => window.demo.settled());
    await page.evaluate(() => { document.getElementById('stack-panel').open = true; });
    await page.evaluate(() => window.dispatchEvent(new Event('beforeprint')));
    await emulateMedia(page, 'print');
    for (const [selector, visible] of await shown(page, ['#legend .ramp', '#stack ol.stack', '.print-picture'])) {
      assert.ok(visible, `${selector} is printed`);
    }
    // The ramp is a background: printed as it is, even where the reader's printer settings leave backgrounds out.
    assert.equal(await page.$eval('#legend .ramp', (el) => getComputedStyle(el).printColorAdjust), 'exact');
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

test('Chrome\'s print path (page.pdf) fires beforeprint and afterprint and makes a PDF of the handout', async () => {
  const { page, errors } = await openChangedScene();
  try {
    await page.evaluate(() => {
      window.printEvents = [];
      for (const type of ['beforeprint', 'afterprint']) {
        window.addEventListener(type, () => window.printEvents.push(`${type} ${document.querySelectorAll('.print-picture').length}`));
      }
      window.addEventListener('beforeprint', () => { window.printedPicture = document.querySelector('.print-picture')?.src; });
    });
    const pdf = Buffer.from(await page.pdf({ format: 'A4' }));
    assert.equal(pdf.subarray(0, 5).toString('latin1'), '%PDF-');
    assert.ok(pdf.length > 20_000, `the PDF holds the picture (${pdf.length} bytes)`);
    const text = pdf.toString('latin1');
    assert.ok(/\/Subtype\s*\/Image/.test(text), 'the PDF has an image in it');
    assert.ok((text.match(/\/Type\s*\/Page\b/g) ?? []).length >= 1, 'the PDF has pages');
    // The page's listener ran before the test's (1 image while printing) and after printing it was gone.
    assert.deepEqual(await page.evaluate(() => window.printEvents), ['beforeprint 1', 'afterprint 0']);
    // What Chrome printed is the frame on the canvas.
    const frame = await readCanvasPixels(page);
    const off = differing(decodeDataUrl(await page.evaluate(() => window.printedPicture)), frame);
    assert.ok(off <= Math.floor(PIXEL_BUDGET * frame.width * frame.height), `the printed picture is the canvas' frame (${off} pixels differ)`);
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

test('Practice prints its exercise and pictures without the tabs, the buttons or the answer\'s fields', async () => {
  for (const hash of ['#practice=which-picture&seed=3', '#practice=normal-matrix&seed=11']) {
    const { page, errors } = await openPage(session.browser, session.url + hash);
    try {
      await page.evaluate(() => window.demo.practice.ready());
      await page.evaluate(() => window.dispatchEvent(new Event('beforeprint')));
      await emulateMedia(page, 'print');
      for (const [selector, visible] of await shown(page, ['#practice-title', '.practice-exercise h3', '.practice-prompt'])) {
        assert.ok(visible, `${hash}: ${selector} is printed`);
      }
      if (hash.includes('which-picture')) {
        const pictures = await shown(page, ['.practice-choice:nth-child(1) .practice-picture', '.practice-choice:nth-child(3) .practice-picture']);
        for (const [selector, visible] of pictures) assert.ok(visible, `${hash}: ${selector} is printed`);
      }
      const controls = await page.$$eval('#practice button, #practice input, #practice select, .view-switch a',
        (els) => els.map((el) => [el.outerHTML.slice(0, 60), el.getBoundingClientRect().height]).filter(([, height]) => height > 0));
      // (Should this fail again on a busy machine: was the print media still in effect when it measured?)
      const media = await page.evaluate(() => `matchMedia print: ${window.matchMedia('print').matches}, --media: "${getComputedStyle(document.documentElement).getPropertyValue('--media').trim()}"`);
      assert.deepEqual(controls, [], `${hash}: no button or field is printed (${media}; page errors: ${errors.join('; ') || 'none'})`);
      assert.equal(await (await page.$('main.layout')).boundingBox(), null, `${hash}: the lecture page is not printed`);
      assert.equal(await page.evaluate(() => getComputedStyle(document.body).backgroundColor), 'rgb(255, 255, 255)');
      assert.deepEqual(errors, []);
    } finally {
      await page.close();
    }
  }
});
