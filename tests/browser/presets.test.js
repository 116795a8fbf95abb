// Every preset at 512×512 against its reference image (tests/reference/<preset>.png), and the pictures
// whose point rests on the background (the lecture, the ambient-only disc, the diffuse term's black side,
// the error view's 0° colour) on the light theme's background too (tests/reference/light-<preset>.png).
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { PRESETS } from '../../src/scene/presets.js';
import { compareWithReference, inRenderer, openPage, screenshotCanvas, startSession } from './harness.js';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

for (const name of Object.keys(PRESETS)) {
  test(`preset ${name} matches its reference image`, async () => {
    const { page, errors } = await openPage(session.browser, `${session.url}?size=512#preset=${name}`);
    try {
      const result = compareWithReference(name, await screenshotCanvas(page));
      assert.ok(result.ok, `${name}: ${result.report}`);
      const glError = await inRenderer(page, (gl) => gl.getError());
      assert.equal(glError, 0, 'gl.getError()');
      assert.deepEqual(errors, [], 'console errors');
      assert.deepEqual(await page.evaluate(() => window.demo.messages()), [], 'page messages');
    } finally {
      await page.close();
    }
  });
}

for (const name of ['lecture', 'ambient-only', 'diffuse-only', 'normal-error']) {
  test(`preset ${name} on the light background matches its reference image`, async () => {
    const { page, errors } = await openPage(session.browser, `${session.url}?size=512#v=1&preset=${name}&state={"background":"light"}`);
    try {
      assert.deepEqual((await page.evaluate(() => window.demo.scene())).background, [0.85, 0.85, 0.85, 1]);
      const result = compareWithReference(`light-${name}`, await screenshotCanvas(page));
      assert.ok(result.ok, `${name}: ${result.report}`);
      assert.deepEqual(errors, [], 'console errors');
      assert.deepEqual(await page.evaluate(() => window.demo.messages()), [], 'page messages');
    } finally {
      await page.close();
    }
  });
}
