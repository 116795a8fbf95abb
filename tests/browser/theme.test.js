// The light and the dark theme: the system's colour scheme picks one before the first paint,
// ?theme=light|dark and the Theme menu beside the title override it, the menu's choice survives a
// reload (localStorage) and System follows the system's setting live; embed and presentation mode in
// the light theme pass axe. Each test runs in a browser context of its own, so no stored choice leaks
// from one test to the next. Every wait is for a state, never for time.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { axeScan } from './axe.js';
import { loaded, mediaFeatures, openPage, screenshotCanvas, startSession } from './harness.js';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

/** The page's background (--bg) in each theme, as getComputedStyle writes it. */
const BACKGROUND = { dark: 'rgb(22, 24, 27)', light: 'rgb(238, 240, 243)' };
const KEY = 'phong-theme';

/**
 * Opens the page in a fresh browser context (its own localStorage) and waits for its first frame.
 * @param {string} target query and hash
 * @param {{scheme?: 'light'|'dark', before?: (page) => Promise<void>}} [options]
 */
async function open(target, options = {}) {
  const context = await session.newContext();
  const opened = await openPage(context, session.url + target, options);
  return { ...opened, close: () => context.close() };
}

/** The theme on the page, the body's computed background, the menu's value and the stored choice. */
const shown = (page) => page.evaluate((key) => ({
  theme: document.documentElement.dataset.theme,
  background: getComputedStyle(document.body).backgroundColor,
  menu: /** @type {HTMLSelectElement|null} */ (document.getElementById('theme'))?.value ?? null,
  stored: localStorage.getItem(key),
}), KEY);

/** What the page would show in `theme` with the menu at `menu` and `stored` in localStorage. */
const expected = (theme, menu, stored = null) => ({ theme, background: BACKGROUND[theme], menu, stored });

/** Frames drawn so far: a change of theme draws the picture again (its background follows the theme). */
const frames = (page) => page.evaluate(() => window.demo.stats().frames);

/** Tells the page the system's scheme changed, as a reader switching their system to dark or light. */
const systemScheme = (page, scheme) => page.emulateMediaFeatures(mediaFeatures({ scheme }));

/** The menu picks `value` as a reader would (a change event), then waits for the page to settle. */
async function pick(page, value) {
  await page.select('#theme', value);
  await page.evaluate(() => window.demo.settled());
}

for (const scheme of /** @type {const} */ (['dark', 'light'])) {
  test(`a system that prefers ${scheme} gets the ${scheme} theme before the page's first paint`, async () => {
    // Recorded from the document's start: the theme when it is first set (and whether <body> exists
    // yet), and the theme and background at the first animation frame, which comes before the first paint.
    const record = (page) => page.evaluateOnNewDocument(() => {
      const seen = /** @type {any} */ (window).themeSeen = { set: null, frame: null };
      new MutationObserver((changes, observer) => {
        if (!document.documentElement?.dataset.theme) return;
        seen.set = { theme: document.documentElement.dataset.theme, body: !!document.body };
        observer.disconnect();
      }).observe(document, { subtree: true, childList: true, attributes: true, attributeFilter: ['data-theme'] });
      requestAnimationFrame(() => {
        const background = document.body && getComputedStyle(document.body).backgroundColor;
        seen.frame = { theme: document.documentElement.dataset.theme, background };
      });
    });
    const { page, errors, close } = await open('', { scheme, before: record });
    try {
      const seen = await page.evaluate(() => /** @type {any} */ (window).themeSeen);
      assert.deepEqual(seen.set, { theme: scheme, body: false }, 'set in the <head>, before there is a body to paint');
      assert.deepEqual(seen.frame, { theme: scheme, background: BACKGROUND[scheme] }, 'the first frame\'s theme and background');
      assert.deepEqual(await shown(page), expected(scheme, 'system'));
      assert.deepEqual(await page.evaluate(() => window.demo.messages()), []);
      assert.deepEqual(errors, []);
    } finally {
      await close();
    }
  });
}

test('?theme=light under a dark system and ?theme=dark under a light one win; neither is stored', async () => {
  for (const [scheme, theme] of /** @type {const} */ ([['dark', 'light'], ['light', 'dark']])) {
    const { page, errors, close } = await open(`?theme=${theme}#preset=lecture`, { scheme });
    try {
      assert.deepEqual(await shown(page), expected(theme, theme), `?theme=${theme} under ${scheme}`);
      assert.deepEqual(await page.evaluate(() => window.demo.messages()), []);
      assert.deepEqual(errors, []);
    } finally {
      await close();
    }
  }
});

test('a bad ?theme shows the system\'s theme and says so in the page\'s messages', async () => {
  for (const [scheme, value] of /** @type {const} */ ([['light', 'x'], ['dark', 'Light'], ['light', '']])) {
    const { page, errors, close } = await open(`?theme=${value}`, { scheme });
    try {
      assert.deepEqual(await shown(page), expected(scheme, 'system'), `?theme=${value} under ${scheme}`);
      assert.deepEqual(await page.evaluate(() => window.demo.messages()),
        [`URL: theme: "${value}" is not light or dark; showing the ${scheme} theme`]);
      assert.deepEqual(errors, []);
    } finally {
      await close();
    }
  }
});

test('the menu overrides the system, survives a reload, and System follows the system\'s setting again, live', async () => {
  const { page, errors, close } = await open('#preset=lecture', { scheme: 'dark' });
  try {
    assert.deepEqual(await shown(page), expected('dark', 'system'));
    // Light under a dark system: shown at once, drawn again, stored.
    let drawn = await frames(page);
    await pick(page, 'light');
    assert.deepEqual(await shown(page), expected('light', 'light', 'light'));
    assert.ok(await frames(page) > drawn, 'the picture is drawn again in the new theme');
    // A reload keeps it, before the first paint as on a first visit; the URL still wins over it.
    await page.reload({ waitUntil: 'load' });
    await loaded(page);
    assert.deepEqual(await shown(page), expected('light', 'light', 'light'), 'after a reload');
    await page.goto(`${session.url}?theme=dark#preset=lecture`, { waitUntil: 'load' });
    await loaded(page);
    assert.deepEqual(await shown(page), expected('dark', 'dark', 'light'), '?theme=dark over the stored light');
    await page.goto(`${session.url}#preset=lecture`, { waitUntil: 'load' });
    await loaded(page);
    // A chosen theme ignores the system's changes.
    await systemScheme(page, 'light');
    await systemScheme(page, 'dark');
    assert.deepEqual(await shown(page), expected('light', 'light', 'light'), 'Light stays while the system changes');
    // System: the choice is forgotten, the system's dark comes back, and its changes are followed.
    await pick(page, 'system');
    assert.deepEqual(await shown(page), expected('dark', 'system'));
    drawn = await frames(page);
    await systemScheme(page, 'light');
    await page.waitForFunction(() => document.documentElement.dataset.theme === 'light');
    await page.evaluate(() => window.demo.settled());
    assert.deepEqual(await shown(page), expected('light', 'system'), 'the system turned light');
    assert.ok(await frames(page) > drawn, 'drawn again when the system changes the theme');
    // Dark under a light system, then the system goes dark and light again: Dark stays.
    await pick(page, 'dark');
    await systemScheme(page, 'dark');
    await systemScheme(page, 'light');
    assert.deepEqual(await shown(page), expected('dark', 'dark', 'dark'));
    assert.deepEqual(await page.evaluate(() => window.demo.messages()), []);
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});

test('the Theme menu is reached with Tab after the Practice link, named "Theme", and picks by arrow keys', async () => {
  const { page, errors, close } = await open('#preset=lecture', { scheme: 'dark' });
  try {
    const step = () => page.evaluate(() => document.getElementById('step-counter').textContent);
    const before = await step();
    await page.focus('#practice-link');
    await page.keyboard.press('Tab');
    assert.equal(await page.evaluate(() => document.activeElement.id), 'theme', 'the next stop after the Practice link');
    const node = await page.accessibility.snapshot({ root: await page.$('#theme'), interestingOnly: false });
    assert.deepEqual([node.role, node.name], ['combobox', 'Theme']);
    await page.keyboard.press('ArrowDown');
    await page.evaluate(() => window.demo.settled());
    assert.deepEqual(await shown(page), expected('light', 'light', 'light'), 'ArrowDown: System → Light');
    await page.keyboard.press('ArrowDown');
    await page.evaluate(() => window.demo.settled());
    assert.deepEqual(await shown(page), expected('dark', 'dark', 'dark'), 'ArrowDown: Light → Dark');
    await page.keyboard.press('Home');
    await page.evaluate(() => window.demo.settled());
    assert.deepEqual(await shown(page), expected('dark', 'system'), 'Home: System (the system is dark)');
    assert.equal(await step(), before, 'the menu\'s keys do not step the tour');
    assert.deepEqual(errors, []);
  } finally {
    await close();
  }
});

// A sandboxed frame throws on localStorage itself; a browser that refuses to store throws on its methods.
const REFUSALS = {
  'on reading window.localStorage': () => {
    Object.defineProperty(window, 'localStorage', { get() { throw new DOMException('The document is sandboxed', 'SecurityError'); } });
  },
  'on each call': () => {
    for (const method of ['getItem', 'setItem', 'removeItem']) {
      Storage.prototype[method] = () => { throw new DOMException('Storage is disabled', 'SecurityError'); };
    }
  },
};
for (const [when, refuse] of Object.entries(REFUSALS)) {
  test(`where storage is refused ${when}, the system decides and the menu still works for the page`, async () => {
    const { page, errors, close } = await open('#preset=lecture', { scheme: 'light', before: (p) => p.evaluateOnNewDocument(refuse) });
    try {
      const theme = () => page.evaluate(() => [document.documentElement.dataset.theme, document.getElementById('theme').value]);
      assert.deepEqual(await theme(), ['light', 'system']);
      await pick(page, 'dark');
      assert.deepEqual(await theme(), ['dark', 'dark']);
      await pick(page, 'system');
      assert.deepEqual(await theme(), ['light', 'system']);
      assert.deepEqual(errors, []);
    } finally {
      await close();
    }
  });
}

// Embed and presentation mode hide the title's line (and the menu with it); ?theme still picks the theme.
const MODES = [
  { name: 'embed mode', target: '?embed=equation&theme=light#preset=non-uniform-scale', shows: '#caption' },
  { name: 'presentation mode', target: '?present&theme=light#preset=non-uniform-scale', shows: '#step-values dt' },
];
for (const { name, target, shows } of MODES) {
  test(`${name} in the light theme under a dark system: light page and panels, no menu, and axe finds no violations`, async () => {
    const { page, errors, close } = await open(target, { scheme: 'dark' });
    try {
      await page.evaluate(() => window.demo.settled());
      await page.waitForSelector(shows, { visible: true });
      const seen = await page.evaluate(() => ({
        theme: document.documentElement.dataset.theme,
        page: getComputedStyle(document.body).backgroundColor,
        tour: getComputedStyle(document.querySelector(document.documentElement.classList.contains('embedded') ? '#caption' : '#tour')).backgroundColor,
        menu: document.getElementById('theme').checkVisibility(),
      }));
      assert.deepEqual(seen, { theme: 'light', page: BACKGROUND.light, tour: 'rgb(255, 255, 255)', menu: false });
      const results = await axeScan(page);
      const described = results.violations.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`);
      assert.deepEqual(described, [], 'axe violations');
      assert.ok(results.passes.some((rule) => rule.id === 'color-contrast'), 'axe checked the colours\' contrast');
      assert.deepEqual(await page.evaluate(() => window.demo.messages()), []);
      assert.deepEqual(errors, []);
    } finally {
      await close();
    }
  });
}

test('the scene\'s background follows the theme unless the scene fixes it, in the GPU\'s pixels too', async () => {
  const corner = async (page) => {
    await page.evaluate(() => window.demo.settled());
    const shot = await screenshotCanvas(page);
    return [...shot.data.subarray(0, 3)];
  };
  const { page, errors } = await openPage(session.browser, `${session.url}?size=64#preset=lecture`, { scheme: 'light' });
  try {
    assert.deepEqual((await page.evaluate(() => window.demo.scene())).background, [0.85, 0.85, 0.85, 1]);
    assert.deepEqual(await corner(page), [217, 217, 217], 'the light theme\'s background');
    await pick(page, 'dark');
    assert.deepEqual(await corner(page), [102, 102, 102], 'the dark theme\'s, when the reader picks dark');
    await page.evaluate(() => window.demo.set({ background: 'light' }));
    assert.deepEqual(await corner(page), [217, 217, 217], 'a scene that asks for the light one keeps it in the dark theme');
    assert.match(await page.evaluate(() => { window.dispatchEvent(new Event('pagehide')); return location.hash; }), /%22background%22:%22light%22/);
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});
