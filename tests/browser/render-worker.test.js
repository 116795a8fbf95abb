// Where the picture is drawn: the render worker (src/render/render-worker.js), whose frames the page's
// canvas shows as ImageBitmaps, or, where the worker cannot draw, the page itself on its own canvas.
// Both draw the same reference picture.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { beforeRenderWorker, compareWithReference, expectShaderErrorBox, openPage, readCanvasPixels, screenshotCanvas, startSession } from './harness.js';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

const url = () => `${session.url}?size=512#preset=two-lights`;

/** Opens the page, checks where it drew and that it drew the preset's reference picture, with nothing alarming said. */
async function drawsTheReference(renderer, before) {
  const { page, errors } = await openPage(session.browser, url(), { before });
  try {
    assert.equal(await page.evaluate(() => window.demo.renderer), renderer);
    const result = compareWithReference('two-lights', await screenshotCanvas(page), { as: `two-lights-${renderer}`, update: false });
    assert.ok(result.ok, result.report);
    assert.deepEqual(await page.evaluate(() => window.demo.messages()), [], 'no page messages');
    assert.deepEqual(errors, [], 'no console errors');
    return page;
  } catch (error) {
    await page.close();
    throw error;
  }
}

test('the page renders in the render worker: the worker\'s context drew the frame the canvas shows', async () => {
  const page = await drawsTheReference('worker', (p) => beforeRenderWorker(p, () => {
    // Each frame's drawing buffer, read in the worker just before it is handed to the page.
    const transfer = OffscreenCanvas.prototype.transferToImageBitmap;
    OffscreenCanvas.prototype.transferToImageBitmap = function read() {
      const gl = /** @type {WebGL2RenderingContext} */ (self.renderContext);
      const pixels = new Uint8Array(gl.drawingBufferWidth * gl.drawingBufferHeight * 4);
      gl.readPixels(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
      self.lastFrame = { width: gl.drawingBufferWidth, height: gl.drawingBufferHeight, pixels: Array.from(pixels) };
      return transfer.call(this);
    };
  }));
  try {
    assert.equal(await page.evaluate(() => document.getElementById('view').getContext('webgl2')), null,
      'the page made no WebGL context of its own (its canvas shows bitmaps)');
    const shown = await readCanvasPixels(page);
    let drawn = null;
    for (const worker of page.workers()) drawn ??= await worker.evaluate(() => self.lastFrame ?? null);
    assert.ok(drawn, 'a frame was drawn in the worker');
    assert.deepEqual([drawn.width, drawn.height], [shown.width, shown.height]);
    let differing = 0;
    const rowBytes = drawn.width * 4;
    for (let y = 0; y < drawn.height; y++) {
      const from = (drawn.height - 1 - y) * rowBytes; // readPixels' rows go up
      for (let i = 0; i < rowBytes; i++) if (shown.data[y * rowBytes + i] !== drawn.pixels[from + i]) differing++;
    }
    assert.equal(differing, 0, 'the canvas shows the worker\'s drawing buffer, byte for byte');
  } finally {
    await page.close();
  }
});

test('without OffscreenCanvas on the page, the page draws the same picture itself, on its own canvas', async () => {
  const page = await drawsTheReference('main', (p) => p.evaluateOnNewDocument(() => { delete window.OffscreenCanvas; }));
  await page.close();
});

test('a render worker without WebGL2: the page draws the same picture itself, on its own canvas', async () => {
  const page = await drawsTheReference('main', (p) => beforeRenderWorker(p, null, 'postMessage({ type: \'noWebGL2\' });'));
  await page.close();
});

test('a shader that fails to compile in the worker shows its name and the log with line numbers on the page', async () => {
  const { page } = await openPage(session.browser, url(), {
    wait: false,
    before: (p) => beforeRenderWorker(p, () => {
      // The Phong fragment shader, broken as the driver compiles it.
      const shaderSource = WebGL2RenderingContext.prototype.shaderSource;
      WebGL2RenderingContext.prototype.shaderSource = function broken(shader, source) {
        const phong = this.getShaderParameter(shader, this.SHADER_TYPE) === this.FRAGMENT_SHADER && /u_lightPosEye/.test(source);
        return shaderSource.call(this, shader, phong ? source.replace(/void main\(\)\s*\{/, '$& undefined_function();') : source);
      };
    }),
  });
  try {
    await expectShaderErrorBox(page);
    assert.equal(await page.evaluate(() => window.demo.renderer), 'worker');
  } finally {
    await page.close();
  }
});
