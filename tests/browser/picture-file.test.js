// Save picture: the PNG carries the scene's link in an iTXt chunk, and dropping it on the page opens
// that scene with the same pixels; a PNG without the link, or a damaged one, gets a message.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { PNG } from 'pngjs';
import { openPage, readCanvasPixels, startSession } from './harness.js';
import { readTextChunk } from '../../src/core/png-link.js';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

/** Clicks "Save picture" and returns the downloaded bytes, caught at the anchor's click. */
async function savedPicture(page) {
  await page.evaluate(() => {
    window.savedPicture = new Promise((resolve) => {
      HTMLAnchorElement.prototype.click = function () {
        fetch(this.href).then((r) => r.arrayBuffer()).then((b) => resolve({ name: this.download, bytes: Array.from(new Uint8Array(b)) }));
      };
    });
  });
  await page.click('#save-picture');
  const { name, bytes } = await page.evaluate(() => window.savedPicture);
  return { name, bytes: new Uint8Array(bytes) };
}

/** Drops a file with these bytes on the page, as a drag from the desktop would. */
async function drop(page, bytes, name = 'picture.png') {
  await page.evaluate((data, fileName) => {
    const transfer = new DataTransfer();
    transfer.items.add(new File([new Uint8Array(data)], fileName, { type: 'image/png' }));
    document.getElementById('view').dispatchEvent(new DragEvent('drop', { dataTransfer: transfer, bubbles: true, cancelable: true }));
  }, Array.from(bytes), name);
}

test('the saved PNG carries the link; dropped back after another preset it restores the same scene and pixels', async () => {
  // One page: a page in a background tab draws no frames.
  const { page } = await openPage(session.browser, `${session.url}?size=256#preset=two-lights`);
  try {
    await page.evaluate(() => window.demo.set({ material: { shininess: 10 }, transform: { rotate: [10, 20, 30] } }));
    const saved = await page.evaluate(() => window.demo.get());
    const pixels = (await readCanvasPixels(page)).data;
    const { name, bytes } = await savedPicture(page);
    assert.match(name, /\.png$/);
    const link = readTextChunk(bytes);
    assert.equal(link, await page.evaluate(() => location.href), 'the link is the page\'s, written at once');
    assert.match(link, /shininess/);
    const picture = PNG.sync.read(Buffer.from(bytes));
    assert.deepEqual(picture.data, pixels, 'the saved picture is the canvas');

    await page.evaluate(() => { location.hash = '#preset=lecture'; });
    await page.waitForFunction(() => window.demo.get().lights.length === 1);
    await page.evaluate(() => window.demo.settled());
    await drop(page, bytes);
    await page.waitForFunction(() => window.demo.get().material.shininess === 10);
    await page.evaluate(() => window.demo.settled());
    assert.deepEqual(await page.evaluate(() => window.demo.get()), saved, 'the same state');
    assert.deepEqual((await readCanvasPixels(page)).data, pixels, 'the same pixels');
    assert.deepEqual(await page.evaluate(() => window.demo.messages()), []);
  } finally {
    await page.close();
  }
});

test('a PNG without the link, or a damaged one, gets a message and the scene stays', async () => {
  const { page } = await openPage(session.browser, `${session.url}?size=128#preset=high-shininess`);
  try {
    const state = await page.evaluate(() => window.demo.get());
    const plain = new Uint8Array(PNG.sync.write(Object.assign(new PNG({ width: 2, height: 2 }), { data: Buffer.alloc(16, 90) })));
    await drop(page, plain);
    await page.waitForFunction(() => window.demo.messages().some((m) => m.startsWith('picture:')));
    assert.match((await page.evaluate(() => window.demo.messages())).join('\n'), /picture: this PNG holds no scene link/);
    const { bytes } = await savedPicture(page);
    const damaged = bytes.slice();
    damaged[damaged.length - 20] ^= 0xff;
    await drop(page, damaged);
    await page.waitForFunction(() => window.demo.messages().some((m) => /CRC/.test(m)));
    assert.match((await page.evaluate(() => window.demo.messages())).join('\n'), /picture: the PNG is damaged .*; the scene is unchanged/);
    assert.deepEqual(await page.evaluate(() => window.demo.get()), state, 'the scene stays');
  } finally {
    await page.close();
  }
});

test('the saved PNG has the scene\'s background: the light theme\'s when the scene asks for it', async () => {
  const { page } = await openPage(session.browser, `${session.url}?size=64#v=1&preset=lecture&state={"background":"light"}`);
  try {
    const { bytes } = await savedPicture(page);
    const picture = PNG.sync.read(Buffer.from(bytes));
    assert.deepEqual([...picture.data.subarray(0, 4)], [217, 217, 217, 255], 'a corner is the light background, 0.85');
    assert.match(readTextChunk(bytes), /%22background%22:%22light%22/, 'and the link says so');
  } finally {
    await page.close();
  }
});
