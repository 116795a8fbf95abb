// What a screen reader is told while a reader steps through the first five steps of the tour with the
// keyboard, for the note:
//   node tests/tools/transcript.js [url] [--lang=xx] [--steps=5]
// Without a url it builds the site and serves it as the tests do (tests/browser/harness.js); with one
// (e.g. `npx vite preview`'s http://localhost:4173/) it opens that. At each step it prints the focused
// element's role and accessible name, the canvas' name and its description (what aria-describedby points
// at, as Chromium's accessibility tree computes it), and every text that reached a live region (polite or
// assertive: the picture's announcement, #messages, the tour's status) since the step before, in order.
// The tour is moved by its Next button, focused and pressed with Enter; each step waits for the page to
// settle and the picture's description to be made, never for time.
import { launchBrowser, loaded, openPage, startSession } from '../browser/harness.js';

const args = process.argv.slice(2);
const option = (name) => args.find((a) => a.startsWith(`--${name}=`))?.slice(name.length + 3) ?? null;
const target = args.find((a) => !a.startsWith('--')) ?? null;
const lang = option('lang');
const steps = Number(option('steps') ?? 5);

/** Records, in the page, every text a live region takes, from the first paint on. */
function recordLiveRegions() {
  /** @type {{region: string, politeness: string, text: string}[]} */
  const said = [];
  window.__liveSaid = said;
  const liveOf = (/** @type {Node|null} */ node) => {
    for (let el = node instanceof Element ? node : node?.parentElement; el; el = el.parentElement) {
      const live = el.getAttribute('aria-live');
      const role = el.getAttribute('role');
      if (live === 'off') return null;
      if (live || role === 'status' || role === 'alert' || role === 'log') {
        return { el, politeness: live ?? (role === 'alert' ? 'assertive' : 'polite') };
      }
    }
    return null;
  };
  const name = (/** @type {Element} */ el) => (el.id ? `#${el.id}` : `${el.tagName.toLowerCase()}.${[...el.classList].join('.')}`);
  const last = new Map();
  const observer = new MutationObserver((mutations) => {
    const touched = new Set();
    for (const m of mutations) {
      const live = liveOf(m.target);
      if (live) touched.add(live);
    }
    for (const { el, politeness } of touched) {
      const text = (el.textContent ?? '').replace(/\s+/g, ' ').trim();
      if (!text || last.get(el) === text || el.closest('[hidden]')) continue;
      last.set(el, text);
      said.push({ region: name(el), politeness, text });
    }
  });
  const start = () => observer.observe(document.documentElement, { childList: true, characterData: true, subtree: true });
  if (document.documentElement) start(); else document.addEventListener('DOMContentLoaded', start);
}

/** The accessible role and name of an element handle (Chromium's tree). */
async function accessible(page, handle) {
  const node = await page.accessibility.snapshot({ root: handle, interestingOnly: false });
  return node ? { role: node.role, name: node.name ?? '', description: node.description ?? '' } : null;
}

/** Waits until the page has drawn every change and the picture's description is made and current. */
async function settled(page) {
  await page.evaluate(() => window.demo.settled());
  await page.waitForFunction(() => !window.demo.describing?.()
    && document.getElementById('picture-description')?.dataset.described);
  await page.evaluate(() => window.demo.settled());
}

const session = target ? null : await startSession();
const browser = session ? null : await launchBrowser();
try {
  let url = target ?? /** @type {NonNullable<typeof session>} */ (session).url;
  if (lang) url += `${url.includes('?') ? '&' : '?'}lang=${encodeURIComponent(lang)}`;
  const { page, errors } = await openPage(session ? session.browser : /** @type {any} */ (browser), url, {
    wait: false, before: (p) => p.evaluateOnNewDocument(recordLiveRegions),
  });
  await loaded(page);
  await settled(page);
  console.log(`Transcript: ${url}${lang ? '' : ' (the browser\'s language)'}; <html lang="${await page.$eval('html', (h) => h.lang)}">`);
  await page.focus('#tour-next');
  let seen = 0;
  for (let step = 1; step <= steps; step++) {
    if (step > 1) {
      const counter = await page.$eval('#step-counter', (el) => el.textContent);
      await page.keyboard.press('Enter'); // the focused Next button
      await page.waitForFunction((before) => document.getElementById('step-counter').textContent !== before, {}, counter);
      await settled(page);
    }
    const focused = await accessible(page, await page.evaluateHandle(() => document.activeElement));
    const canvas = await accessible(page, await page.$('#view'));
    const said = await page.evaluate(() => window.__liveSaid.slice());
    console.log(`\n== ${await page.$eval('#step-counter', (el) => el.textContent)}`);
    console.log(`focus: ${focused?.role} "${focused?.name}"`);
    console.log(`canvas: ${canvas?.role} "${canvas?.name}"`);
    console.log(`canvas description: ${canvas?.description || '(none)'}`);
    const told = said.slice(seen);
    seen = said.length;
    console.log(told.length ? 'live regions, in order:' : 'live regions: (nothing said)');
    for (const { region, politeness, text } of told) console.log(`  [${politeness} ${region}] ${text}`);
  }
  if (errors.length) console.log(`\npage errors: ${errors.join('; ')}`);
  await page.close();
} finally {
  await session?.close();
  await browser?.close();
}
