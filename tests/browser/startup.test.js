// The staged start, counted in the browser (src/app/startup.js): which animation frame each piece of the
// page's DOM is added in. A script installed before the page loads numbers the frames (a
// requestAnimationFrame loop) and a MutationObserver notes, for every node added to a control section or
// into one of the equation's formulas (a formula's KaTeX is one mutation of its span), the frame it came in. Counted, never timed.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { openPage, startSession } from './harness.js';
import { PANEL_SECTIONS } from '../../src/ui/control-table.js';
import { ALL_TEX } from '../../src/ui/equation-source.js';

let session;
before(async () => { session = await startSession(); });
after(async () => { await session?.close(); });

/** Loads the page with the frame log installed; resolves with the log once demo.ready has resolved. */
async function startLog(url) {
  const { page, errors } = await openPage(session.browser, url, {
    wait: false,
    before: (p) => p.evaluateOnNewDocument(() => {
      const log = { frame: 0, added: [] };
      window.startLog = log;
      const tick = () => { log.frame++; requestAnimationFrame(tick); };
      requestAnimationFrame(tick);
      new MutationObserver((records) => {
        for (const record of records) {
          if (!record.addedNodes.length) continue;
          const target = record.target instanceof Element ? record.target : record.target.parentElement;
          if (!target) continue; // the document itself
          const section = target.closest('#controls .section');
          if (section) log.added.push({ where: section.id, frame: log.frame });
          else if (target.matches('#equation .eq-math')) log.added.push({ where: 'formula', frame: log.frame });
        }
      }).observe(document, { childList: true, subtree: true });
    }),
  });
  await page.waitForFunction(() => window.demo);
  const log = await page.evaluate(() => window.demo.ready.then(() => ({
    ...window.startLog,
    sections: document.querySelectorAll('#controls .section').length,
    filledSections: [...document.querySelectorAll('#controls .section')].filter((s) => s.children.length > 1).length,
    formulas: [...document.querySelectorAll('#equation .eq-math')].filter((el) => el.childNodes.length > 0).length,
  })));
  return { page, errors, log };
}

/** The frames each place got nodes in. */
const framesOf = (added) => {
  const frames = {};
  for (const { where, frame } of added) (frames[where] ??= new Set()).add(frame);
  return frames;
};

test('the start builds the controls a section per frame, and typesets the equation over several frames', async () => {
  for (const url of [session.url, `${session.url}#preset=two-lights`]) {
    const { page, errors, log } = await startLog(url);
    const sections = Object.keys(PANEL_SECTIONS).map((key) => `section-${key}`);
    assert.equal(log.filledSections, sections.length, `${url}: every section is built by demo.ready`);
    assert.equal(log.formulas, ALL_TEX.length, `${url}: every formula is typeset by demo.ready`);
    const frames = framesOf(log.added);
    for (const id of sections) {
      assert.equal(frames[id]?.size, 1, `${url}: ${id} is built in one frame: ${[...frames[id] ?? []]}`);
    }
    // No two sections share a frame: a phone's thread is held for one section at a time.
    const sectionFrames = sections.map((id) => [...frames[id]][0]);
    assert.equal(new Set(sectionFrames).size, sections.length, `${url}: the sections' frames ${sectionFrames}`);
    // Each formula's KaTeX goes in with one mutation of its span: at most a third of them in any one frame.
    const perFrame = {};
    for (const { where, frame } of log.added) if (where === 'formula') perFrame[frame] = (perFrame[frame] ?? 0) + 1;
    assert.ok(Math.max(...Object.values(perFrame)) <= Math.ceil(ALL_TEX.length / 3), `${url}: formulas typeset per frame ${JSON.stringify(perFrame)}`);
    for (const frame of frames.formula) {
      assert.ok(!sectionFrames.includes(frame), `${url}: frame ${frame} typesets formulas and builds a section`);
    }
    assert.deepEqual(errors, []);
    await page.close();
  }
});
