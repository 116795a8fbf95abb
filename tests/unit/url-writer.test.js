// The URL writer on its own: when it writes (a timer the test runs, or a flush) and what.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { URL_INTERVAL, createUrlWriter } from '../../src/app/url-writer.js';
import { presetState } from '../../src/scene/presets.js';

function fakeUrl() {
  const written = [];
  const timers = [];
  let shown = { state: presetState('lecture'), preset: 'lecture', base: 'lecture' };
  const url = createUrlWriter({
    writeHash: (hash) => written.push(hash),
    shown: () => shown,
    setTimer: (callback, ms) => timers.push({ callback, ms }),
  });
  const tick = () => timers.splice(0).map(({ callback, ms }) => { callback(); return ms; });
  return { url, written, timers, tick, show: (next) => { shown = next; } };
}

test('a burst of changes is one timer and one write, of the scene shown when it fires', () => {
  const page = fakeUrl();
  for (let i = 0; i < 20; i++) page.url.later();
  assert.deepEqual(page.written, [], 'nothing written on the change itself');
  page.show({ state: presetState('mirrored'), preset: 'mirrored', base: 'mirrored' });
  assert.deepEqual(page.tick(), [URL_INTERVAL]);
  assert.deepEqual(page.written, ['#v=3&preset=mirrored']);
  assert.deepEqual(page.tick(), [], 'no timer left');
});

test('flush writes at once what is due and nothing when nothing is; the timer then writes nothing more', () => {
  const page = fakeUrl();
  page.url.flush();
  assert.deepEqual(page.written, [], 'nothing due');
  page.url.later();
  page.url.flush();
  assert.deepEqual(page.written, ['#v=3&preset=lecture']);
  page.tick();
  assert.deepEqual(page.written, ['#v=3&preset=lecture'], 'the pending timer finds nothing due');
  page.url.later();
  assert.equal(page.timers.length, 1, 'a new change after the flush sets a new timer');
});
