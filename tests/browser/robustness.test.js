// The page under a hostile browser: a lost and restored WebGL context, window and canvas resizes, a
// GPU that reports no highp float in fragment shaders, and links damaged on their way (cut, or padded).
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { beforeRenderWorker, inRenderer, openPage, screenshotCanvas, startSession } from './harness.js';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

const frames = (page) => page.evaluate(() => window.demo.stats().frames);
const animationFrames = (page, n) => page.evaluate((n) => new Promise((resolve) => {
  let left = n;
  const step = () => (--left > 0 ? requestAnimationFrame(step) : resolve());
  requestAnimationFrame(step);
}), n);

test('after WebGL context loss and restore the page rebuilds its resources and draws the same picture', async () => {
  const { page, errors } = await openPage(session.browser, `${session.url}?size=512#preset=two-lights`);
  try {
    const before = await screenshotCanvas(page);
    const compiles = (await page.evaluate(() => window.demo.stats())).compiles;
    // The renderer's own context (the render worker's): its loss reaches the page as a message.
    await inRenderer(page, (gl) => {
      globalThis.lose = gl.getExtension('WEBGL_lose_context');
      globalThis.lose.loseContext();
    });
    await page.waitForFunction(() => window.demo.messages().some((m) => /context was lost/.test(m)));
    assert.equal(await inRenderer(page, (gl) => gl.isContextLost()), true);
    assert.match((await page.evaluate(() => window.demo.messages())).join('\n'), /context was lost/);
    // A change while the context is lost is kept, and drawn once the context is back.
    await page.evaluate(() => window.demo.set({ material: { shininess: 48 } }));
    const n = await frames(page);
    await inRenderer(page, () => globalThis.lose.restoreContext());
    await page.waitForFunction((n) => window.demo.stats().frames > n, {}, n);
    const after = await screenshotCanvas(page);
    assert.ok(after.data.equals(before.data), 'the same pixels as before the loss');
    assert.ok((await page.evaluate(() => window.demo.stats())).compiles > compiles, 'the programs were compiled again');
    assert.deepEqual(await page.evaluate(() => window.demo.messages()), []);
    assert.equal(await inRenderer(page, (gl) => gl.getError()), 0);
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

async function settle(page) {
  await animationFrames(page, 3);
  return frames(page);
}

async function checkAspect(page) {
  const { scene, width, height } = await page.evaluate(() => {
    const canvas = document.getElementById('view');
    return { scene: window.demo.scene(), width: canvas.clientWidth, height: canvas.clientHeight };
  });
  assert.deepEqual(scene.viewport, [width, height], 'the drawing buffer follows the canvas size');
  // A perspective matrix has P[5] / P[0] = width / height.
  const aspect = scene.projection[5] / scene.projection[0];
  assert.ok(Math.abs(aspect - width / height) < 1e-6, `aspect ${aspect} for ${width}×${height}`);
}

test('resizing the window or the canvas keeps the aspect ratio right and redraws once', async () => {
  const { page } = await openPage(session.browser, `${session.url}#preset=lecture`);
  try {
    const idle = await settle(page);
    await checkAspect(page);

    await page.setViewport({ width: 900, height: 700, deviceScaleFactor: 1 });
    await page.waitForFunction((n) => window.demo.stats().frames > n, {}, idle);
    assert.equal(await settle(page), idle + 1, 'one frame for a window resize');
    await checkAspect(page);

    await page.evaluate(() => { document.getElementById('view').style.aspectRatio = '2 / 1'; });
    await page.waitForFunction((n) => window.demo.stats().frames > n, {}, idle + 1);
    assert.equal(await settle(page), idle + 2, 'one frame for a canvas resize');
    await checkAspect(page);
    const { viewport } = await page.evaluate(() => window.demo.scene());
    assert.ok(Math.abs(viewport[0] / viewport[1] - 2) < 0.01, `${viewport}: twice as wide as high`);
  } finally {
    await page.close();
  }
});

test('a GPU without highp fragment floats gets a message on the page instead of silently wrong highlights', async () => {
  const { page } = await openPage(session.browser, `${session.url}?size=256`, {
    // Where the renderer's context is made: the render worker (and the page, for the fallback).
    before: async (p) => {
      const lowHighp = () => {
        const original = WebGL2RenderingContext.prototype.getShaderPrecisionFormat;
        WebGL2RenderingContext.prototype.getShaderPrecisionFormat = function (shader, type) {
          const format = original.call(this, shader, type);
          if (shader !== this.FRAGMENT_SHADER || type !== this.HIGH_FLOAT) return format;
          return { rangeMin: 15, rangeMax: 15, precision: 10 };
        };
      };
      await beforeRenderWorker(p, lowHighp);
      await p.evaluateOnNewDocument(lowHighp);
    },
  });
  try {
    assert.equal(await page.evaluate(() => window.demo.renderer), 'worker');
    assert.match((await page.evaluate(() => window.demo.messages())).join('\n'), /10 bits of highp float precision/);
    await page.evaluate(() => window.demo.set({ material: { shininess: 10 } }));
    assert.match((await page.evaluate(() => window.demo.messages())).join('\n'), /highp/, 'the warning stays');
  } finally {
    await page.close();
  }
});

test('a link cut inside a %-escape, as pasted from an e-mail, opens its step and says the state was cut off', async () => {
  const open = async (hash) => {
    const { page, errors } = await openPage(session.browser, `${session.url}?size=128${hash}`);
    try {
      return {
        counter: await page.$eval('#step-counter', (el) => el.textContent),
        caption: await page.$eval('#caption', (el) => el.textContent),
        messages: await page.evaluate(() => window.demo.messages()),
        errors,
      };
    } finally {
      await page.close();
    }
  };
  const cut = await open('#v=1&preset=two-lights&state={%22camera%2');
  assert.equal(cut.counter, 'Step 7 of 23', 'the readable preset is kept, unchanged');
  assert.equal(cut.messages.length, 1, JSON.stringify(cut.messages));
  assert.match(cut.messages[0], /^URL: state: could not be read: the link was cut off inside it .*'two-lights' step/);
  assert.deepEqual(cut.errors, []);
  // A field this page does not know changes nothing: the step is not "(changed)", and the message says so.
  const unknown = await open('#v=1&preset=two-lights&state={%22colour%22:%22red%22}');
  assert.equal(unknown.counter, 'Step 7 of 23');
  assert.doesNotMatch(unknown.caption, /You changed this step/);
  assert.deepEqual(unknown.messages, ["URL: state: unknown field 'colour' ignored"]);
});
