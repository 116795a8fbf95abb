import { test } from 'node:test';
import assert from 'node:assert/strict';
import { FrameScheduler } from '../../src/render/schedule.js';

function fakeFrames() {
  const queue = [];
  return { queue, request: (cb) => queue.push(cb), flush: () => queue.splice(0).forEach((cb) => cb(0)) };
}

test('a burst of requests draws one frame, and every request resolves after it', async () => {
  const frames = fakeFrames();
  let drawn = 0;
  const scheduler = new FrameScheduler(() => drawn++, frames.request);
  const promises = [scheduler.request(), scheduler.request(), scheduler.request()];
  assert.equal(frames.queue.length, 1);
  assert.equal(drawn, 0, 'nothing is drawn before the animation frame');
  frames.flush();
  await Promise.all(promises);
  assert.equal(drawn, 1);
});

test('an idle scheduler draws nothing; a later request draws a new frame', async () => {
  const frames = fakeFrames();
  let drawn = 0;
  const scheduler = new FrameScheduler(() => drawn++, frames.request);
  assert.equal(frames.queue.length, 0);
  const first = scheduler.request();
  frames.flush();
  await first;
  const second = scheduler.request();
  frames.flush();
  await second;
  assert.equal(drawn, 2);
});

test('a frame that throws rejects its promise', async () => {
  const frames = fakeFrames();
  const scheduler = new FrameScheduler(() => { throw new Error('boom'); }, frames.request);
  const p = scheduler.request();
  frames.flush();
  await assert.rejects(p, /boom/);
});

test('a frame drawn elsewhere resolves when it is back; requests meanwhile coalesce into one frame of the latest state', async () => {
  const frames = fakeFrames();
  const drawn = [];
  /** @type {(() => void)[]} */
  const back = [];
  let state = 0;
  const scheduler = new FrameScheduler(() => {
    drawn.push(state);
    return new Promise((resolve) => { back.push(resolve); });
  }, frames.request);
  let firstDone = false;
  const first = scheduler.request().then(() => { firstDone = true; });
  frames.flush();
  assert.deepEqual(drawn, [0], 'the first frame is sent');
  await Promise.resolve();
  assert.equal(firstDone, false, 'and not drawn until it is back');
  const later = [];
  for (state = 1; state <= 5; state++) {
    later.push(scheduler.request());
    frames.flush(); // its animation frame comes while the first is in flight
  }
  state = 5;
  assert.deepEqual(drawn, [0], 'at most one frame in flight');
  back.shift()();
  await first;
  assert.deepEqual(drawn, [0, 5], 'the next frame draws the latest state, once');
  back.shift()();
  await Promise.all(later);
  assert.deepEqual(drawn, [0, 5]);
  assert.equal(scheduler.inFlight, null);
});
