// The room's QR code, as a hall meets it: a step in presentation mode at 1920×1080, Q, the code read back
// from a screenshot by a decoder (jsQR) as a phone would, that link opened in a page of its own, a
// clicker's PageDown while the code is shown; the single file from disk, which says why it has no code
// until a public address is saved and then carries the scene onto it; bad public addresses; the keyboard,
// embed mode and axe in both themes with the dialog open.
//
// The run's file server is on 127.0.0.1, which phones cannot reach (and the page says so): a page that
// phones could reach is served here under a name of its own (HALL), its requests answered from the run's
// server, so the page's own address is one the code may carry.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import jsQR from 'jsqr';
import { PNG } from 'pngjs';
import { axeScan } from './axe.js';
import { SUB_PATH, loaded, openPage, startSession } from './harness.js';
import { DRAFT_KEY } from '../../src/app/lectures.js';
import { emptyLecture, writeLecture } from '../../src/lecture/format.js';

const HALL = 'https://hall.example';
const HALL_PAGE = `${HALL}${SUB_PATH}`;

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

/**
 * An openPage `before` hook: the window's size, and HALL's requests answered by the run's server (the
 * page, its scripts, the render worker).
 * @param {{width?: number, height?: number}} [size]
 */
const hallPage = ({ width = 1920, height = 1080 } = {}) => async (page) => {
  await page.setViewport({ width, height, deviceScaleFactor: 1 });
  await page.setRequestInterception(true);
  page.on('request', async (request) => {
    const url = request.url();
    if (!url.startsWith(HALL)) { request.continue(); return; }
    const served = await fetch(session.origin + new URL(url).pathname);
    request.respond({
      status: served.status, contentType: served.headers.get('content-type') ?? 'application/octet-stream',
      body: Buffer.from(await served.arrayBuffer()),
    });
  });
};

/** The page's link as a phone should open it: the same address without `present` in the query. */
const withoutPresent = (href) => {
  const url = new URL(href);
  const query = url.search.slice(1).split('&').filter((part) => part && part.split('=')[0] !== 'present');
  return `${url.origin}${url.pathname}${query.length ? `?${query.join('&')}` : ''}${url.hash}`;
};

/** Waits for the dialog to show a code and returns the address it says it carries. */
const shownCode = (page) => page.waitForFunction(() => {
  const dialog = document.getElementById('qr-dialog');
  return dialog?.open && dialog.querySelector('svg.qr-code') && dialog.dataset.address;
}).then((handle) => handle.jsonValue());

/** The window as a phone's camera sees it: a screenshot, decoded by jsQR. */
async function decodeScreen(page) {
  const png = PNG.sync.read(Buffer.from(await page.screenshot({ type: 'png' })));
  const found = jsQR(new Uint8ClampedArray(png.data.buffer, png.data.byteOffset, png.data.length), png.width, png.height);
  assert.ok(found, 'a QR code is found in the screenshot');
  return found.data;
}

/** The code's size on screen: its side in CSS pixels and device pixels per module. */
const codeSize = (page) => page.$eval('#qr-dialog svg.qr-code', (svg) => ({
  side: svg.getBoundingClientRect().height, modules: Number(svg.dataset.modules), perModule: Number(svg.dataset.modulePixels),
}));

/** Opens `link` in a page of its own and returns its state and whether it presents. */
async function openLink(link) {
  const { page, errors } = await openPage(session.browser, link, { before: hallPage({ width: 390, height: 844 }) });
  try {
    return {
      state: await page.evaluate(() => window.demo.get()),
      presenting: await page.evaluate(() => document.documentElement.classList.contains('presenting')),
      errors,
    };
  } finally {
    await page.close();
  }
}

test('presentation mode at 1920×1080: Q shows the step\'s link without present, it opens the same state, and PageDown redraws it', async () => {
  const { page, errors } = await openPage(session.browser, `${HALL_PAGE}?present#step=4`, { before: hallPage() });
  try {
    await page.evaluate(() => window.demo.settled());
    // A changed scene: the link carries the change, not only the step's preset.
    await page.evaluate(() => window.demo.set({ material: { shininess: 9 }, camera: { yaw: 25 } }));
    await page.keyboard.press('q');
    const carried = await shownCode(page);
    const href = await page.evaluate(() => location.href);
    assert.match(href, /\?present#/, 'the page presents');
    assert.match(href, /state=/, 'the link holds the change');
    assert.equal(carried, withoutPresent(href));
    assert.equal(await decodeScreen(page), withoutPresent(href), 'the code read from the screen');
    assert.equal(await page.$eval('#qr-address', (el) => el.textContent), withoutPresent(href), 'the address under the code');
    // As large as the window allows: most of its height, whole device pixels per module.
    const size = await codeSize(page);
    assert.ok(size.side >= 0.85 * 1080, `the code is ${size.side} px high`);
    assert.ok(Number.isInteger(size.perModule) && size.perModule >= 15, `${size.perModule} px per module`);
    assert.equal(size.side, size.modules * size.perModule);

    const state = await page.evaluate(() => window.demo.get());
    const opened = await openLink(carried);
    assert.deepEqual(opened.state, state, 'the decoded link opens the same state');
    assert.equal(opened.presenting, false, 'a phone opens the scene, not presentation mode');
    assert.deepEqual(opened.errors, []);

    // A clicker's PageDown while the code is shown: the next step's code.
    const counter = await page.$eval('#step-counter', (el) => el.textContent);
    await page.keyboard.press('PageDown');
    await page.waitForFunction((before) => document.getElementById('step-counter').textContent !== before, {}, counter);
    await page.evaluate(() => window.demo.settled());
    await page.waitForFunction((old) => document.getElementById('qr-dialog').dataset.address !== old, {}, carried);
    const next = await page.evaluate(() => location.href);
    assert.notEqual(next, href);
    assert.equal(await page.$eval('#qr-dialog', (el) => el.open), true, 'the dialog stays open');
    assert.equal(await decodeScreen(page), withoutPresent(next), 'the new step\'s code');
    assert.deepEqual((await openLink(withoutPresent(next))).state, await page.evaluate(() => window.demo.get()));

    // Escape closes the code, and presentation mode stays on.
    await page.keyboard.press('Escape');
    await page.waitForFunction(() => !document.getElementById('qr-dialog').open);
    assert.equal(await page.evaluate(() => document.documentElement.classList.contains('presenting')), true);
    assert.equal(await page.evaluate(() => location.search), '?present');
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

test('by keyboard: "QR code (Q)" beside Leave opens it with the focus on Close, Q closes it; the controls have one outside presentation mode', async () => {
  const { page, errors } = await openPage(session.browser, `${HALL_PAGE}?present#preset=teapot`, { before: hallPage({ width: 1366, height: 768 }) });
  try {
    const button = await page.$('#qr-open-present');
    assert.ok(button, 'the button beside Leave');
    assert.equal(await page.$eval('#qr-open-present', (el) => el.previousElementSibling?.id), 'leave-presentation');
    assert.equal(await page.$eval('#qr-open-present', (el) => el.checkVisibility()), true);
    assert.equal(await page.$eval('#qr-open-present', (el) => el.getAttribute('aria-keyshortcuts')), 'Q');
    await button.focus();
    await page.keyboard.press('Enter');
    const carried = await shownCode(page);
    assert.equal(await page.evaluate(() => document.activeElement?.id), 'qr-close', 'the focus is on Close');
    assert.equal(await page.evaluate(() => document.querySelector('#qr-dialog svg').getAttribute('role')), 'img');
    // Copy: the address the code carries (not the page's own, which presents), on the clipboard.
    await session.browser.overridePermissions(HALL, ['clipboard-read', 'clipboard-write', 'clipboard-sanitized-write']);
    await page.click('#qr-copy');
    await page.waitForFunction(() => document.querySelector('#qr-dialog [role="status"]').textContent === 'Address copied.');
    assert.equal(await page.evaluate(() => navigator.clipboard.readText()), carried);
    await page.focus('#qr-close');
    await page.keyboard.press('q');
    await page.waitForFunction(() => !document.getElementById('qr-dialog').open);
    assert.equal(await page.evaluate(() => document.activeElement?.id), 'qr-open-present', 'the focus comes back');

    await page.keyboard.press('Escape'); // leaves presentation mode
    await page.waitForFunction(() => !document.documentElement.classList.contains('presenting'));
    assert.equal(await page.$eval('#qr-open-present', (el) => el.checkVisibility()), false, 'beside Leave only when presenting');
    assert.equal(await page.$eval('#qr-open', (el) => el.checkVisibility()), true, 'in the controls');
    await page.click('#qr-open');
    assert.equal(await shownCode(page), withoutPresent(await page.evaluate(() => location.href)));
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

test('the single file from disk says why it has no code, refuses bad public addresses, and carries the scene onto a saved one', async () => {
  const file = pathToFileURL(path.join(session.dist, 'phong-lighting.html')).href;
  const hash = '#v=3&preset=two-lights&state={%22material%22:{%22shininess%22:40}}';
  const { page, errors } = await openPage(session.browser, `${file}?present${hash}`, { before: hallPage() });
  try {
    await page.evaluate(() => window.demo.settled());
    await page.keyboard.press('q');
    await page.waitForFunction(() => document.getElementById('qr-dialog')?.open && !document.getElementById('qr-reason').hidden);
    assert.equal(await page.$eval('#qr-reason', (el) => el.textContent),
      'This page runs from file: (a file on this computer); set the public address of the published page to get a code.');
    assert.equal(await page.$('#qr-dialog svg'), null, 'no code');
    assert.equal(await page.$eval('#qr-address', (el) => el.checkVisibility()), false, 'no address to copy');

    // Bad addresses: a message each, nothing kept, still no code.
    const type = async (text) => {
      await page.click('#qr-public', { count: 3 });
      await page.keyboard.press('Backspace');
      if (text) await page.keyboard.type(text);
      await page.keyboard.press('Enter');
    };
    for (const [typed, message] of [
      ['ftp://course.example/phong/', /^public address: "ftp:\/\/course\.example\/phong\/" is a ftp: address, not a web page's/],
      ['course.example/phong', /is not a web address; give the published page's, starting with https:\/\//],
      ['http://localhost:5173/', /phones cannot open "http:\/\/localhost:5173\/" \(it is localhost, this computer's own address\)/],
    ]) {
      await type(typed);
      await page.waitForFunction(() => document.getElementById('qr-public-message').textContent !== '');
      assert.match(await page.$eval('#qr-public-message', (el) => el.textContent), message, typed);
      assert.equal(await page.$eval('#qr-public', (el) => el.getAttribute('aria-invalid')), 'true');
      assert.equal(await page.evaluate(() => localStorage.getItem('phong.share.address')), null, `${typed} is not kept`);
      assert.equal(await page.$('#qr-dialog svg'), null);
      await page.evaluate(() => { document.getElementById('qr-public-message').textContent = ''; });
    }

    // A public address, saved with Enter: the code carries it with the scene's query and hash.
    await type(HALL_PAGE);
    const carried = await shownCode(page);
    const { hash: written, search } = new URL(await page.evaluate(() => location.href));
    assert.equal(search, '?present');
    assert.equal(carried, `${HALL_PAGE}${written}`);
    assert.equal(await decodeScreen(page), `${HALL_PAGE}${written}`, 'the code read from the screen');
    assert.equal(await page.$eval('#qr-reason', (el) => el.hidden), true);
    assert.match(await page.$eval('#qr-notes', (el) => el.textContent), /runs from file: .*: the code carries the public address/);
    assert.equal(await page.evaluate(() => localStorage.getItem('phong.share.address')), HALL_PAGE);
    assert.equal(await page.$eval('#qr-public', (el) => el.getAttribute('aria-invalid')), 'false');
    const opened = await openLink(carried);
    assert.deepEqual(opened.state, await page.evaluate(() => window.demo.get()), 'the published page opens the same state');

    // Kept in this browser: the file opened again shows the code at once.
    await page.reload({ waitUntil: 'load' });
    await loaded(page);
    await page.keyboard.press('q');
    assert.equal(await shownCode(page), `${HALL_PAGE}${written}`);
    assert.equal(await page.$eval('#qr-public', (el) => el.value), HALL_PAGE);
    // Emptied, it is forgotten and the reason is back.
    await type('');
    await page.waitForFunction(() => !document.getElementById('qr-reason').hidden);
    assert.equal(await page.evaluate(() => localStorage.getItem('phong.share.address')), null);
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

test('a draft lecture is left out of the code, which says so', async () => {
  // A lecture is being edited in this browser: ?lecture=draft plays it.
  const draft = writeLecture({ ...emptyLecture('Draft'), steps: [{ scene: 'v=3&preset=lecture', title: 'One', notes: '' }] });
  const before = async (p) => {
    await hallPage()(p);
    await p.evaluateOnNewDocument((key, text) => localStorage.setItem(key, text), DRAFT_KEY, draft);
  };
  const { page } = await openPage(session.browser, `${HALL_PAGE}?present&lecture=draft#v=3&preset=teapot`, { before });
  try {
    await page.keyboard.press('q');
    const carried = await shownCode(page);
    assert.equal(carried, `${HALL_PAGE}#v=3&preset=teapot`);
    assert.equal(await decodeScreen(page), carried);
    assert.match(await page.$eval('#qr-notes', (el) => el.textContent), /lives only in this browser: the code opens this scene alone/);
  } finally {
    await page.close();
  }
});

test('embed mode has no QR code: no button, and Q does nothing', async () => {
  const { page, errors } = await openPage(session.browser, `${HALL_PAGE}?embed#preset=teapot`, { before: hallPage({ width: 640, height: 480 }) });
  try {
    await page.focus('#view');
    await page.keyboard.press('q');
    await page.evaluate(() => window.demo.settled());
    assert.equal(await page.$('#qr-dialog'), null);
    assert.equal(await page.$('.qr-open'), null);
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

for (const scheme of /** @type {const} */ (['dark', 'light'])) {
  test(`axe finds no violations with the QR dialog open, a message shown, and with no code, in the ${scheme} theme`, async () => {
    const { page } = await openPage(session.browser, `${HALL_PAGE}?present#preset=teapot`, { before: hallPage(), scheme });
    try {
      await page.keyboard.press('q');
      await shownCode(page);
      await page.type('#qr-public', 'nope');
      await page.keyboard.press('Enter');
      await page.waitForFunction(() => document.getElementById('qr-public-message').textContent !== '');
      assert.equal(await page.evaluate(() => document.documentElement.dataset.theme), scheme);
      const results = await axeScan(page, { rules: { 'target-size': { enabled: true } } });
      assert.deepEqual(results.violations.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`), []);
      assert.ok(results.passes.some((rule) => rule.id === 'color-contrast'), 'axe checked the colours\' contrast');
    } finally {
      await page.close();
    }
    // No code: the run's own server is 127.0.0.1, and the reason stands where the code would.
    const { page: local } = await openPage(session.browser, `${session.url}?present#preset=teapot`, { scheme });
    try {
      await local.keyboard.press('q');
      await local.waitForFunction(() => document.getElementById('qr-dialog')?.open && !document.getElementById('qr-reason').hidden);
      const results = await axeScan(local, { rules: { 'target-size': { enabled: true } } });
      assert.deepEqual(results.violations.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`), []);
    } finally {
      await local.close();
    }
  });
}
