// The staged start without a page: animation frames and tasks are queues the test runs one at a time,
// and every piece of work says when it ran.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { createStartup, lazy } from '../../src/app/startup.js';

/**
 * @param {(log: string[]) => (() => unknown)[]} [makeBuilds] the staged builds, given the log
 */
function fakePage(makeBuilds = (log) => ['controls', 'equation', 'matrices'].map((name) => () => log.push(`build ${name}`))) {
  /** @type {string[]} */
  const log = [];
  const frames = [];
  const tasks = [];
  const startup = createStartup({
    requestAnimationFrame: (callback) => frames.push(callback),
    nextTask: (callback) => tasks.push(callback),
    builds: makeBuilds(log),
  });
  const settle = () => new Promise((resolve) => { setImmediate(resolve); });
  return {
    startup,
    log,
    /** Runs one animation frame (the frames requested so far), then lets the promises settle. */
    async frame() { log.push('frame'); frames.splice(0).forEach((f) => f()); await settle(); },
    /** Runs the tasks posted so far, then lets the promises settle. */
    async task() { tasks.splice(0).forEach((t) => t()); await settle(); },
    settle,
  };
}

test('the first frame waits one frame more; every later one is the next frame', async () => {
  const page = fakePage();
  page.startup.requestFrame(() => page.log.push('first draw'));
  await page.frame();
  assert.deepEqual(page.log, ['frame'], 'the page paints first');
  await page.frame();
  assert.deepEqual(page.log, ['frame', 'frame', 'first draw']);
  page.startup.requestFrame(() => page.log.push('second draw'));
  await page.frame();
  assert.deepEqual(page.log.slice(3), ['frame', 'second draw']);
});

test('after the first frame each piece is built in a frame of its own, then the first panel pass; later passes follow their frame', async () => {
  const page = fakePage();
  page.startup.afterFrame(() => page.log.push('panel pass'));
  await page.settle();
  assert.deepEqual(page.log, [], 'nothing built in the frame itself');
  for (let i = 0; i < 4; i++) {
    await page.frame();
    await page.task();
  }
  assert.deepEqual(page.log, ['frame', 'build controls', 'frame', 'build equation', 'frame', 'build matrices', 'frame', 'panel pass']);
  page.log.length = 0;
  page.startup.afterFrame(() => page.log.push('panel pass'));
  await page.task();
  assert.deepEqual(page.log, ['panel pass'], 'the task after the frame, with nothing built');
});

test('a build\'s own pieces (a panel\'s sections) are built after it, each in a frame of its own, before the next build', async () => {
  const page = fakePage((log) => [
    () => { log.push('build controls'); return ['scene', 'object', 'lights'].map((name) => () => { log.push(`section ${name}`); }); },
    () => { log.push('build equation'); },
  ]);
  page.startup.afterFrame(() => page.log.push('panel pass'));
  for (let i = 0; i < 6; i++) {
    await page.frame();
    await page.task();
  }
  assert.deepEqual(page.log, ['frame', 'build controls', 'frame', 'section scene', 'frame', 'section object', 'frame', 'section lights',
    'frame', 'build equation', 'frame', 'panel pass']);
});

test('a build that throws still leaves the first panel pass to run (it builds the piece again)', async () => {
  const page = fakePage((log) => [() => { throw new Error('no room'); }, () => log.push('never')]);
  page.startup.afterFrame(() => page.log.push('panel pass'));
  for (let i = 0; i < 3; i++) {
    await page.frame();
    await page.task();
  }
  assert.deepEqual(page.log.filter((entry) => entry !== 'frame'), ['panel pass']);
});

test('filled waits for ready, then a frame, then the fonts, and comes even when the page cannot draw', async () => {
  for (const drawn of [true, false]) {
    const page = fakePage();
    let ready = () => {};
    let fontsIn = () => {};
    const readyPromise = new Promise((resolve, reject) => { ready = drawn ? resolve : () => reject(new Error('no WebGL2')); });
    const fonts = new Promise((resolve) => { fontsIn = resolve; });
    let asked = false;
    const filled = page.startup.filled(readyPromise, () => { asked = true; return fonts; }).then(() => page.log.push('filled'));
    await page.frame();
    await page.task();
    assert.deepEqual(page.log, ['frame'], 'not before ready');
    ready();
    await page.settle();
    assert.equal(asked, false, 'the fonts are asked for after the frame has laid the panels out');
    await page.frame();
    assert.equal(asked, false);
    await page.task();
    assert.equal(asked, true);
    assert.deepEqual(page.log, ['frame', 'frame'], 'not before the fonts');
    fontsIn();
    await filled;
    assert.deepEqual(page.log, ['frame', 'frame', 'filled'], drawn ? 'drawn' : 'the page knows it cannot draw');
  }
  const none = fakePage();
  const filled = none.startup.filled(Promise.resolve(), () => undefined);
  await none.settle();
  await none.frame();
  await none.task();
  await filled; // a browser without document.fonts
});

test('a lazy panel is made on its first call or by build(), once, and its method gets the arguments', () => {
  let made = 0;
  const calls = [];
  const panel = lazy(() => {
    made++;
    return { seen: 'panel', update(...args) { calls.push([this.seen, ...args]); } };
  }, 'update');
  assert.equal(made, 0);
  panel.update(1, 2);
  panel.build();
  panel.update(3);
  assert.equal(made, 1);
  assert.deepEqual(calls, [['panel', 1, 2], ['panel', 3]]);
});
