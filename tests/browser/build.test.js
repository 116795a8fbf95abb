// The built site (what `npm run build` writes to dist/, and what every other browser test runs against)
// works from any sub-path and needs no network: served under /course/phong/ from a plain file server, it
// requests nothing outside that path and draws the reference picture.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { SUB_PATH, compareWithReference, openPage, screenshotCanvas, startSession } from './harness.js';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

test('the built site works from a sub-path, loads nothing from elsewhere, and draws the same picture', async () => {
  const requests = [];
  const base = `${session.origin}${SUB_PATH}`;
  const { page, errors } = await openPage(session.browser, `${base}index.html?size=512#preset=lecture`, {
    before: async (p) => p.on('request', (r) => requests.push(r.url())),
  });
  try {
    assert.deepEqual(errors, []);
    const foreign = requests.filter((url) => !url.startsWith(base) && !url.startsWith('data:'));
    assert.deepEqual(foreign, [], 'every request stays under the sub-path');
    const result = compareWithReference('lecture', await screenshotCanvas(page), { as: 'build-lecture', update: false });
    assert.ok(result.ok, result.report);
  } finally {
    await page.close();
  }
});
