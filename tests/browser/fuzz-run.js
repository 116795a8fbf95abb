// Seeded fuzzing: random scenes with extreme, degenerate and invalid values, set through the URL and
// through window.demo.set. Every one must draw a finite picture that matches the float64 reference, and
// every invalid value must be named in a message on the page, with a valid state left behind.
// The 200 default scenes are split over fuzz.test.js and fuzz-more.test.js, so that a test run draws the
// two halves at once (each is one file of the run, in a browser context of its own). FUZZ_STATES raises
// the count for a longer soak and FUZZ_SEED picks the first seed; either runs exactly those scenes in
// fuzz.test.js, and none in fuzz-more.test.js.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { emptyPicture } from '../../src/scene/explain.js';
import { validate } from '../../src/scene/state.js';
import { encodeSpecial, fuzzPatch } from '../support/fuzz-state.js';
import { startSession } from './harness.js';
import { compareCanvas, describeResult, openTarget } from './oracle.js';

const ASKED = process.env.FUZZ_STATES !== undefined || process.env.FUZZ_SEED !== undefined;
const COUNT = Number(process.env.FUZZ_STATES ?? 200);
const FIRST_SEED = Number(process.env.FUZZ_SEED ?? 1000);

/**
 * The seeds of one part: the first or the second half of the default scenes, or all the asked-for ones in
 * part 0 (and none in part 1).
 * @param {0|1} part
 * @returns {{first: number, count: number}}
 */
export function seedsOf(part) {
  if (ASKED) return { first: FIRST_SEED, count: part === 0 ? COUNT : 0 };
  const half = Math.ceil(COUNT / 2);
  return part === 0 ? { first: FIRST_SEED, count: half } : { first: FIRST_SEED + half, count: COUNT - half };
}

/** The page's state is valid, and every invalid value was named. */
function checkOutcome(state, messages, invalid, where) {
  const problems = [];
  const stillInvalid = validate(state).messages;
  if (stillInvalid.length) problems.push(`${where}: the page kept an invalid state: ${stillInvalid[0]}`);
  const text = messages.join('\n');
  // Only the first 20 messages are listed; the rest are counted.
  if (!/more problems$/.test(text)) {
    for (const fragment of invalid) if (!text.includes(fragment)) problems.push(`${where}: no message names ${fragment}`);
  }
  return problems;
}

/**
 * Registers the fuzz test of one part of the seeds (seedsOf).
 * @param {0|1} part
 */
export function fuzzScenes(part) {
  const { first, count } = seedsOf(part);
  const name = `${count} fuzzed scenes (seeds ${first} to ${first + count - 1}) through the URL and window.demo.set draw finite, correct pictures and name every bad value`;
  if (count === 0) {
    test('fuzzed scenes: the asked-for seeds (FUZZ_SEED, FUZZ_STATES) run in fuzz.test.js', { skip: 'asked-for seeds run in fuzz.test.js' }, () => {});
    return;
  }
  let session;
  let target;
  before(async () => {
    session = await startSession();
    target = await openTarget(session.browser, session.url, 256);
  });
  after(async () => { await session?.close(); });

  test(name, async () => {
    const { page } = target;
    const failures = [];
    for (let seed = first; seed < first + count; seed++) {
      const { patch, invalid } = fuzzPatch(seed);
      const replay = `FUZZ_SEED=${seed} FUZZ_STATES=1`;

      // Through the URL: JSON has no NaN or Infinity, so they arrive as null (still invalid).
      const frames = await page.evaluate(() => window.demo.stats().frames);
      const hash = `#${new URLSearchParams({ state: JSON.stringify(patch) })}`;
      await page.evaluate((h) => { location.hash = h; }, hash);
      await page.waitForFunction((n) => window.demo.stats().frames > n, {}, frames);
      await page.evaluate(() => window.demo.settled()); // the messages show after the frame
      const viaUrl = await page.evaluate(() => ({ state: window.demo.get(), messages: window.demo.messages() }));
      const problems = checkOutcome(viaUrl.state, viaUrl.messages, invalid, 'URL');
      let result = await compareCanvas(target, `fuzz-${seed}-url`);
      if (!result.ok) problems.push(`URL: ${describeResult(result)}`);

      // Through window.demo.set, with real NaN, ±Infinity and -0.
      const viaSet = await page.evaluate(async (json) => {
        const special = { __NaN__: NaN, __Infinity__: Infinity, '__-Infinity__': -Infinity, '__-0__': -0 };
        const patch = JSON.parse(json, (key, v) => (typeof v === 'string' && v in special ? special[v] : v));
        const { messages } = await window.demo.set(patch);
        return { state: window.demo.get(), messages, shown: window.demo.messages(), scene: window.demo.scene() };
      }, encodeSpecial(patch));
      problems.push(...checkOutcome(viaSet.state, viaSet.messages, invalid, 'set'));
      // The page shows set()'s messages, then why the picture is empty if it is (a fuzzed scene may be).
      const expected = [...viaSet.messages, ...emptyPicture(viaSet.scene)];
      if (viaSet.shown.join('\n') !== expected.join('\n')) problems.push(`set: the page shows ${JSON.stringify(viaSet.shown)}, not ${JSON.stringify(expected)}`);
      result = await compareCanvas(target, `fuzz-${seed}-set`);
      if (!result.ok) problems.push(`set: ${describeResult(result)}`);

      if (problems.length) failures.push(`seed ${seed} (replay: ${replay}):\n    ${problems.join('\n    ')}`);
    }
    assert.deepEqual(failures, []);
    assert.deepEqual(target.errors, [], 'console errors');
  });
}
