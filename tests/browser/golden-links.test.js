// The golden links (tests/golden/links.json) on the page: each changed link, opened as a pasted link is,
// shows its recorded state and draws its recorded picture. Never updated by `npm run test:update`: a
// golden picture is written only where none exists yet, under ADD_GOLDEN=1 (for a link just added to the
// file); an existing one is only ever compared. tests/unit/links.test.js checks the states in node.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readFileSync } from 'node:fs';
import path from 'node:path';
import { REFERENCE_DIR, compareWithReference, openPage, screenshotCanvas, startSession } from './harness.js';
import { validate } from '../../src/scene/state.js';
import { migrate } from '../../src/scene/link-format.js';

const golden = JSON.parse(readFileSync(new URL('../golden/links.json', import.meta.url), 'utf8'));
const drawn = golden.links.filter((link) => link.image);

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

test('every golden link shows its recorded scene and draws its recorded picture', async () => {
  const { page, errors } = await openPage(session.browser, `${session.url}?size=160${drawn[0].hash}`);
  try {
    const failures = [];
    for (const [i, link] of drawn.entries()) {
      // The first one is opened with the page; the others as a pasted link (a hash change).
      if (i > 0) {
        await page.evaluate((hash) => new Promise((resolve) => {
          window.addEventListener('hashchange', () => resolve(), { once: true });
          location.hash = hash;
        }), link.hash);
      }
      await page.evaluate(() => window.demo.settled());
      // The recorded state in today's shape (tests/unit/links.test.js says why).
      const format = Number(new URLSearchParams(link.hash.slice(1)).get('v') ?? 1);
      assert.deepEqual(await page.evaluate(() => window.demo.get()), validate(migrate(link.state, format).raw).state, link.name);
      const add = process.env.ADD_GOLDEN === '1' && !existsSync(path.join(REFERENCE_DIR, `${link.image}.png`));
      const result = compareWithReference(link.image, await screenshotCanvas(page), { update: add });
      if (!result.ok) failures.push(`${link.name} (${link.hash}): ${result.report}`);
    }
    assert.deepEqual(failures, []);
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});
