// Every preset at 512×512 against its reference image (tests/reference/<preset>.png).
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { PRESETS } from '../../src/scene/presets.js';
import { compareWithReference, openPage, screenshotCanvas, startSession } from './harness.js';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

for (const name of Object.keys(PRESETS)) {
  test(`preset ${name} matches its reference image`, async () => {
    const { page, errors } = await openPage(session.browser, `${session.url}?size=512#preset=${name}`);
    try {
      const result = compareWithReference(name, await screenshotCanvas(page));
      assert.ok(result.ok, `${name}: ${result.report}`);
      const glError = await page.evaluate(() => document.getElementById('view').getContext('webgl2').getError());
      assert.equal(glError, 0, 'gl.getError()');
      assert.deepEqual(errors, [], 'console errors');
      assert.deepEqual(await page.evaluate(() => window.demo.messages()), [], 'page messages');
    } finally {
      await page.close();
    }
  });
}
