// The Explore/Practice router without a page: the address bar, the views and the app are fakes that
// record what they are told; the Practice view's code "loads" when the test says so.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { createRouter } from '../../src/app/router.js';
import { isPracticeHash } from '../../src/practice/link.js';

const PRACTICE = '#practice=normal-matrix&seed=7';
const SCENE = '#v=2&preset=mirrored';

function fakePage(hash, { fails = false } = {}) {
  const log = { shown: [], urls: [], scenes: [], writes: 0, reports: [], opened: [], closed: 0, focused: 0, made: 0 };
  const loads = [];
  const view = {
    open: (h) => log.opened.push(h),
    close: () => { log.closed++; },
    focus: () => { log.focused++; },
    drawn: () => Promise.resolve(),
  };
  const router = createRouter({
    hash,
    isPractice: isPracticeHash,
    loadPractice: () => new Promise((resolve, reject) => {
      loads.push(() => (fails ? reject(new Error('offline')) : resolve(() => { log.made++; return view; })));
    }),
    show: (practicing, exploreHref) => log.shown.push([practicing ? 'practice' : 'explore', exploreHref]),
    replaceUrl: (h) => log.urls.push(h),
    openScene: (h) => log.scenes.push(h),
    writeScene: () => { log.writes++; },
    report: (messages) => log.reports.push(...messages),
  });
  /** Lets the Practice code loaded so far arrive, and the router's promises settle. */
  const load = async () => { loads.splice(0).forEach((arrive) => arrive()); await router.opened(); };
  return { router, log, load };
}

test('a scene link opens Explore and is the scene\'s; a practice link opens Practice, with no scene link yet', async () => {
  const explore = fakePage(SCENE);
  explore.router.start();
  assert.equal(explore.router.sceneHash, SCENE, 'the app starts from the link');
  assert.equal(explore.router.on, false);
  assert.deepEqual(explore.log.shown, [], 'Explore is the page as it is');

  const practice = fakePage(PRACTICE);
  assert.equal(practice.router.sceneHash, '', 'the app starts from the first step');
  practice.router.start();
  assert.equal(practice.router.on, true);
  assert.deepEqual(practice.log.shown, [['practice', '#']], 'Explore\'s link goes to the bare page');
  await practice.load();
  assert.deepEqual(practice.log.opened, [PRACTICE]);
  assert.equal(practice.log.focused, 0, 'a page opened at Practice keeps the focus where the browser put it');
});

test('the scene\'s link goes to the address bar in Explore, and to the Explore link while Practice holds it', async () => {
  const page = fakePage(SCENE);
  page.router.writeScene('#v=2&preset=lecture');
  assert.deepEqual(page.log.urls, ['#v=2&preset=lecture']);
  page.router.leavingScene();
  assert.equal(page.log.writes, 1, 'following the Practice link writes the scene\'s link first');
  page.router.hashChanged(PRACTICE, '#v=2&preset=lecture');
  await page.load();
  assert.equal(page.log.focused, 1, 'a followed link moves the focus to the exercise');
  page.router.leavingScene();
  assert.equal(page.log.writes, 1, 'not while Practice is open');
  page.router.writeScene('#v=2&preset=two-lights');
  assert.deepEqual(page.log.urls, ['#v=2&preset=lecture'], 'the address keeps the exercise');
  assert.deepEqual(page.log.shown.at(-1), ['practice', '#v=2&preset=two-lights']);
  assert.equal(page.router.sceneHash, '#v=2&preset=two-lights');
});

test('back to the scene from Practice: the scene is not opened again, and the address gets its latest link', async () => {
  const page = fakePage(SCENE);
  page.router.hashChanged(PRACTICE, SCENE);
  await page.load();
  page.router.writeScene('#v=2&preset=lecture'); // a change written while Practice was open
  page.router.hashChanged(SCENE, PRACTICE); // Back
  assert.equal(page.router.on, false);
  assert.equal(page.log.closed, 1);
  assert.deepEqual(page.log.shown.at(-1), ['explore', '#v=2&preset=lecture']);
  assert.deepEqual(page.log.scenes, [], 'the scene keeps its state');
  assert.deepEqual(page.log.urls, ['#v=2&preset=lecture'], 'the address is the scene\'s latest link');

  page.router.hashChanged(PRACTICE, '#v=2&preset=lecture');
  await page.load();
  page.router.hashChanged('#v=2&preset=lecture', PRACTICE); // the Explore link
  assert.deepEqual(page.log.scenes, []);
  assert.deepEqual(page.log.urls, ['#v=2&preset=lecture'], 'already the scene\'s link: no write');
  assert.equal(page.log.made, 1, 'the Practice view is made once');
});

test('another link from Practice, or any link in Explore, opens its scene', async () => {
  const page = fakePage(SCENE);
  page.router.hashChanged('#v=2&preset=two-lights', SCENE);
  assert.deepEqual(page.log.scenes, ['#v=2&preset=two-lights']);
  page.router.hashChanged(PRACTICE, '#v=2&preset=two-lights');
  await page.load();
  page.router.hashChanged('#v=2&preset=lecture', PRACTICE);
  assert.equal(page.router.on, false);
  assert.deepEqual(page.log.scenes, ['#v=2&preset=two-lights', '#v=2&preset=lecture']);
  assert.deepEqual(page.log.urls, []);
});

test('leaving Practice before its code arrives opens no exercise; code that fails to load goes back to Explore with a message', async () => {
  const page = fakePage(SCENE);
  page.router.hashChanged(PRACTICE, SCENE);
  page.router.hashChanged(SCENE, PRACTICE);
  await page.load();
  assert.deepEqual(page.log.opened, [], 'the reader left before it loaded');
  assert.equal(page.router.on, false);

  const offline = fakePage(PRACTICE, { fails: true });
  offline.router.start();
  await offline.load();
  assert.equal(offline.router.on, false);
  assert.deepEqual(offline.log.shown.at(-1), ['explore', '#']);
  assert.deepEqual(offline.log.reports, ['practice: the exercises could not be loaded (offline)']);
});

test('Practice remembers the address it was opened from: Back to it is back to the scene, whose latest link it gets', async () => {
  const page = fakePage(SCENE);
  page.router.hashChanged('#v=2&preset=two-lights', SCENE); // a pasted link
  page.router.hashChanged(PRACTICE, '#v=2&preset=two-lights');
  await page.load();
  assert.deepEqual(page.log.shown.at(-1), ['practice', '#v=2&preset=two-lights'], 'Explore goes back to where Practice was opened');
  page.router.writeScene('#v=2&preset=lecture');
  page.router.hashChanged('#v=2&preset=two-lights', PRACTICE); // Back
  assert.deepEqual(page.log.scenes, ['#v=2&preset=two-lights'], 'only the pasted link opened a scene');
  assert.deepEqual(page.log.urls, ['#v=2&preset=lecture']);
});
