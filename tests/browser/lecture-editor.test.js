// "Your lecture", used as an instructor uses it, through the page only (clicks, keys, the preset menu, a
// file input, a download): a lecture of five steps built, written, ruled, reordered, undone, saved, kept over
// a reload, opened from its file, played step by step and presented with the presenter window beside it;
// the files that must not open, each with its
// message; axe over the editor in both themes.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { axeScan } from './axe.js';
import { loaded, openPage, startSession } from './harness.js';
import { readLecture } from '../../src/lecture/format.js';

let session;
let dir;
before(async () => {
  session = await startSession();
  dir = mkdtempSync(path.join(tmpdir(), 'lecture-editor-'));
});
after(async () => {
  await session?.close();
  if (dir) rmSync(dir, { recursive: true, force: true });
});

const SCRIPT_CAPTION = 'Look <img src=x onerror="window.ran = true"> at n̂·l̂';

/** Opens the editor's panel and waits for its body. */
async function openEditor(page) {
  await page.click('#lecture-editor > summary');
  await page.waitForSelector('#lecture-add', { visible: true });
}

/** The titles in the editor's list, as shown. */
const listed = (page) => page.$$eval('#lecture-steps .lecture-item-title', (els) => els.map((el) => el.textContent));

/** Chooses a step in the preset menu, as a person does, and waits for its frame. */
async function choosePreset(page, name) {
  await page.select('#preset', name);
  await page.waitForFunction(() => new URLSearchParams(location.hash.slice(1)).get('preset') !== null);
  await page.evaluate(() => window.demo.settled());
}

/** Types into a field of the selected step, replacing what it held, and leaves it. */
async function write(page, selector, text) {
  await page.click(selector, { count: 3 });
  await page.keyboard.down('Control');
  await page.keyboard.press('a');
  await page.keyboard.up('Control');
  await page.keyboard.press('Backspace');
  await page.type(selector, text);
  await page.keyboard.press('Tab');
}

/** Waits for an element's text, and says what it showed instead if it never comes. */
async function waitForText(page, selector, text) {
  try {
    await page.waitForFunction((sel, want) => document.querySelector(sel)?.textContent === want, {}, selector, text);
  } catch {
    assert.equal(await page.$eval(selector, (el) => el.textContent), text, selector);
  }
}

/** Selects step i (0-based) in the list by a click on its title. */
async function selectStep(page, i) {
  await page.click(`#lecture-steps li:nth-child(${i + 1}) .lecture-item-title`);
  await page.waitForFunction((n) => document.querySelector('#lecture-step legend')?.textContent === `Step ${n}: its words`, {}, i + 1);
}

test('an instructor builds a lecture of five steps, saves it, reloads, opens the file, plays it and presents it with the presenter window', async () => {
  const context = await session.newContext();
  const { page, errors } = await openPage(context, `${session.url}#preset=lecture`);
  try {
    await page.setViewport({ width: 1280, height: 800 });
    const downloads = path.join(dir, 'downloads');
    const cdp = await context.browser().target().createCDPSession();
    await cdp.send('Browser.setDownloadBehavior', { behavior: 'allow', downloadPath: downloads, browserContextId: context.id, eventsEnabled: true });
    await openEditor(page);

    // Five steps: four presets from the menu, one scene changed by keys on a slider.
    for (const preset of ['ambient-only', 'diffuse-only', 'two-lights']) {
      await choosePreset(page, preset);
      await page.click('#lecture-add');
    }
    await choosePreset(page, 'specular-only');
    await page.focus('#shininess');
    for (let k = 0; k < 3; k++) await page.keyboard.press('ArrowLeft');
    await page.evaluate(() => window.demo.settled());
    const changedShininess = await page.evaluate(() => window.demo.get().material.shininess);
    assert.ok(changedShininess < 64, `the slider changed the scene (s = ${changedShininess})`);
    await page.click('#lecture-add');
    await choosePreset(page, 'normals-are-directions');
    await page.click('#lecture-add');
    assert.deepEqual(await listed(page), ['1. Ambient alone', '2. Diffuse alone', '3. The sum over lights', '4. Specular alone', '5. Normals are directions'],
      'each step takes its title from the scene\'s step');

    // Words: a title, captions (one with markup in it) and notes.
    await selectStep(page, 3);
    await write(page, '#lecture-step-title', 'A duller highlight');
    await write(page, '#lecture-caption', SCRIPT_CAPTION);
    await write(page, '#lecture-notes', 'Ask what s does before moving it.');
    await selectStep(page, 0);
    await write(page, '#lecture-caption', 'Only the ambient term: no shape at all.');
    await page.click('#lecture-notes');
    await page.click('.lecture-symbol[aria-label^="Insert n hat"]');
    await page.type('#lecture-notes', ' is not used here.');
    await page.keyboard.press('Tab');
    assert.equal(await page.$eval('#lecture-notes', (el) => el.value), 'n̂ is not used here.', 'a symbol goes in at the caret');

    // Rules for the whole lecture: two groups hidden and one locked, shown on the page at once.
    await page.click('#lecture-rules > summary');
    await page.select('#lecture-rule-material', 'hidden');
    await page.select('#lecture-rule-matrices', 'hidden');
    await page.select('#lecture-rule-camera', 'locked');
    await page.waitForFunction(() => document.getElementById('section-material').hidden && document.getElementById('matrices-panel').hidden);
    assert.equal(await page.$eval('#camera-distance', (el) => el.disabled), true, 'a locked group\'s inputs are disabled');
    assert.match(await page.$eval('#section-camera', (el) => el.textContent), /Locked in this step of the lecture/);
    await page.click('#lecture-rules > summary');
    // Closed, the page shows the rules of the lecture played: the built-in tour's, which hide nothing.
    await page.waitForFunction(() => !document.getElementById('section-material').hidden);
    assert.equal(await page.$eval('#camera-distance', (el) => el.disabled), false);

    // Reorder: the last step up by keyboard, the first one down by drag.
    await page.focus('#lecture-steps li:nth-child(5)');
    await page.keyboard.down('Alt');
    await page.keyboard.press('ArrowUp');
    await page.keyboard.up('Alt');
    await page.waitForFunction(() => document.getElementById('lecture-status').textContent === 'Step 5 moved to 4.');
    assert.equal(await page.evaluate(() => document.activeElement.dataset.index), '3', 'the moved step keeps the focus');
    await page.$eval('#lecture-steps', (el) => el.scrollIntoView({ block: 'start' }));
    const grip = await (await page.$('#lecture-steps li:nth-child(1) .lecture-grip')).boundingBox();
    const second = await (await page.$('#lecture-steps li:nth-child(2)')).boundingBox();
    await page.mouse.move(grip.x + grip.width / 2, grip.y + grip.height / 2);
    await page.mouse.down();
    await page.mouse.move(grip.x + grip.width / 2, second.y + second.height * 0.8, { steps: 4 });
    assert.equal(await page.$eval('#lecture-steps li:nth-child(3)', (el) => el.classList.contains('drop-before')), true, 'the drop place is shown');
    await page.mouse.up();
    const order = ['1. Diffuse alone', '2. Ambient alone', '3. The sum over lights', '4. Normals are directions', '5. A duller highlight'];
    assert.deepEqual(await listed(page), order);
    assert.equal(await page.$eval('#lecture-status', (el) => el.textContent), 'Step 1 moved to 2.');

    // Undo and redo in the editor: the lecture's, not the scene's.
    const scene = await page.evaluate(() => window.demo.get());
    await page.focus('#lecture-steps li:nth-child(1)');
    await page.keyboard.down('Control');
    await page.keyboard.press('z');
    await page.keyboard.up('Control');
    assert.deepEqual(await listed(page), ['1. Ambient alone', '2. Diffuse alone', '3. The sum over lights', '4. Normals are directions', '5. A duller highlight']);
    await page.keyboard.down('Control');
    await page.keyboard.down('Shift');
    await page.keyboard.press('z');
    await page.keyboard.up('Shift');
    await page.keyboard.up('Control');
    assert.deepEqual(await listed(page), order);
    await page.click('#lecture-undo');
    await page.click('#lecture-redo');
    assert.deepEqual(await listed(page), order);
    await page.evaluate(() => window.demo.settled());
    assert.deepEqual(await page.evaluate(() => window.demo.get()), scene, 'the scene\'s own undo was not used');

    // Save: the download is the document.
    const saved = new Promise((resolve) => { cdp.on('Browser.downloadProgress', (e) => { if (e.state === 'completed') resolve(e); }); });
    await page.click('#lecture-save');
    await saved;
    const [file] = readdirSync(downloads);
    assert.equal(file, 'my-lecture.json');
    const text = readFileSync(path.join(downloads, file), 'utf8');
    const read = readLecture(text);
    assert.deepEqual(read.messages, []);
    assert.deepEqual(read.lecture.steps.map((s) => s.title), order.map((t) => t.replace(/^\d\. /, '')));
    assert.deepEqual(read.lecture.controls, { hidden: ['material', 'matrices'], locked: ['camera'] });
    assert.match(read.lecture.steps[4].scene, /preset=specular-only&state=.*shininess/);

    // A reload keeps the draft, shown in the editor, not played.
    await page.reload({ waitUntil: 'load' });
    await loaded(page);
    assert.match(await page.$eval('#lecture-editor > summary', (el) => el.textContent), /\(5 steps\)/);
    assert.match(await page.$eval('#step-counter', (el) => el.textContent), /of 23/, 'the built-in tour still plays');
    await openEditor(page);
    assert.deepEqual(await listed(page), order);

    // Open the saved file over a new empty lecture: it plays, and the one it replaced is one Undo away.
    await page.click('#lecture-new');
    await choosePreset(page, 'lecture');
    await page.click('#lecture-add');
    await (await page.$('#lecture-file')).uploadFile(path.join(downloads, file));
    await page.waitForFunction(() => window.demo.messages().some((m) => /^Opened my-lecture\.json \(5 steps\); your previous lecture is one Undo away/.test(m)));
    assert.equal(new URL(page.url()).searchParams.get('lecture'), 'draft', 'the draft plays, and a reload would play it again');

    // Play it: every step with PageDown, its title, its caption as text, its rules.
    await page.click('#lecture-editor > summary'); // closed: the page is the audience's
    await page.evaluate(() => document.activeElement?.blur());
    const captions = ['', 'Only the ambient term: no shape at all.', '', '', SCRIPT_CAPTION];
    for (let i = 0; i < 5; i++) {
      if (i > 0) await page.keyboard.press('PageDown');
      await page.waitForFunction((n) => document.getElementById('step-counter').textContent.startsWith(`Step ${n} of 5`), {}, i + 1);
      await page.evaluate(() => window.demo.settled());
      assert.equal(await page.$eval('#step-title', (el) => el.textContent), order[i].replace(/^\d\. /, ''));
      if (captions[i]) assert.equal(await page.$eval('#caption', (el) => el.textContent), captions[i]);
      const rules = await page.evaluate(() => ({
        material: document.getElementById('section-material').hidden,
        matrices: document.getElementById('matrices-panel').hidden,
        lights: document.getElementById('section-lights').hidden,
        camera: document.getElementById('camera-distance').disabled,
        cameraShown: !document.getElementById('section-camera').hidden,
      }));
      assert.deepEqual(rules, { material: true, matrices: true, lights: false, camera: true, cameraShown: true }, `step ${i + 1}'s rules`);
    }
    assert.equal(await page.$('#caption img'), null, 'the markup is text');
    assert.equal(await page.evaluate(() => window.ran), undefined, 'and nothing ran');
    assert.equal(await page.evaluate(() => window.demo.get().material.shininess), changedShininess, 'the changed scene plays as it was added');

    // A locked camera ignores the picture's keys too.
    const camera = await page.evaluate(() => window.demo.get().camera);
    await page.focus('#view');
    await page.keyboard.press('d');
    await page.keyboard.press('+');
    await page.evaluate(() => window.demo.settled());
    assert.deepEqual(await page.evaluate(() => window.demo.get().camera), camera);

    // Present it with the presenter window open: Page Down from either window moves both, and the
    // presenter window shows the step's notes and the next step.
    await page.evaluate(() => document.activeElement?.blur());
    for (let k = 0; k < 4; k++) await page.keyboard.press('PageUp');
    await page.waitForFunction(() => document.getElementById('step-counter').textContent.startsWith('Step 1 of 5'));
    await page.keyboard.press('p');
    await page.waitForFunction(() => document.documentElement.classList.contains('presenting'));
    const popup = context.waitForTarget((t) => t.url().includes('?presenter'));
    await page.keyboard.press('n');
    const presenter = await (await popup).page();
    await loaded(presenter);
    await page.waitForFunction(() => document.documentElement.classList.contains('audience'));
    /** Both windows at step n (1-based), on the same scene. */
    const bothAt = async (n) => {
      for (const p of [page, presenter]) {
        await p.waitForFunction((k) => document.getElementById('step-counter').textContent.startsWith(`Step ${k} of 5`), {}, n);
        await p.evaluate(() => window.demo.settled());
      }
      assert.deepEqual(await presenter.evaluate(() => window.demo.get()), await page.evaluate(() => window.demo.get()), `step ${n}: one scene`);
      assert.equal(await presenter.$eval('#presenter-next-title', (el) => el.textContent), n < 5 ? order[n] : 'This is the last step.');
    };
    await bothAt(1);
    await presenter.keyboard.press('PageDown');
    await bothAt(2);
    assert.equal(await presenter.$eval('#presenter-notes-text', (el) => el.textContent), 'n̂ is not used here.', 'the step\'s notes, written in the editor');
    await page.keyboard.press('PageDown');
    await bothAt(3);
    await presenter.keyboard.press('PageDown');
    await presenter.keyboard.press('PageDown');
    await bothAt(5);
    assert.equal(await presenter.$eval('#presenter-notes-text', (el) => el.textContent), 'Ask what s does before moving it.');
    assert.equal(await page.$('#presenter-notes-text'), null, 'the audience never sees the notes');
    await presenter.close();
    await page.waitForFunction(() => !document.documentElement.classList.contains('audience'));
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
    await context.close();
  }
});

/** A file for the file input. @param {string} name @param {string|Buffer} content */
const fileOf = (name, content) => {
  const file = path.join(dir, name);
  writeFileSync(file, content);
  return file;
};

const step = (scene, title) => ({ scene, title, notes: '' });

test('files that do not open, or open in part, each say why in the page\'s messages', async () => {
  const context = await session.newContext();
  const { page, errors } = await openPage(context, `${session.url}#preset=lecture`);
  try {
    await openEditor(page);
    const doc = (steps, more = {}) => JSON.stringify({ format: 'phong-lecture', version: 1, title: 'T', controls: { hidden: [], locked: [] }, steps, ...more });
    const cases = [
      { name: 'notes.json', content: 'not { json', message: /^the file "notes\.json": is not JSON .*not opened/ },
      { name: 'newer.json', content: doc([step('v=3&preset=lecture', 'a')], { version: 9 }), message: /^the file "newer\.json": was written by a newer version of this page \(lecture format 9/ },
      { name: 'huge.json', content: Buffer.alloc(10 * 1024 * 1024, 32), message: /^the file "huge\.json": is 10\.5 MB, over the limit of 1\.0 MB for a lecture; not read, not opened/ },
      { name: 'many.json', content: doc(Array.from({ length: 5000 }, (_, i) => step('v=3&preset=lecture', `s${i}`))), message: /has 5,000 steps, over the limit of 500; opened the first 500/,
        steps: 500 },
      { name: 'bad-step.json', content: doc([step('v=3&preset=lecture', 'one'), step('v=3&preset=nothing-like-it', 'two'), step('v=3&preset=diffuse-only', 'three')]),
        message: /^the file "bad-step\.json": step 2 \("two"\): scene: .*nothing-like-it.*left out/, steps: 2 },
    ];
    for (const { name, content, message, steps } of cases) {
      await (await page.$('#lecture-file')).uploadFile(fileOf(name, content));
      await page.waitForFunction((source) => window.demo.messages().some((m) => new RegExp(source).test(m)), {}, message.source);
      if (steps) {
        await page.waitForFunction((n) => document.getElementById('step-counter').textContent === `Step 1 of ${n}`, {}, steps);
        assert.equal(await page.$$eval('#lecture-steps li', (els) => els.length), steps, `${name}: the steps that open are the draft`);
      }
    }
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
    await context.close();
  }
});

test('a .json file dropped on the page opens as a lecture, not as a mesh', async () => {
  const context = await session.newContext();
  const { page } = await openPage(context, `${session.url}#preset=lecture`);
  try {
    const text = JSON.stringify({ format: 'phong-lecture', version: 1, title: 'Dropped', controls: { hidden: ['lights'], locked: [] },
      steps: [step('v=3&preset=two-lights', 'Two, dropped'), step('v=3&preset=lecture', 'One')] });
    await page.evaluate((content) => {
      const transfer = new DataTransfer();
      transfer.items.add(new File([content], 'week.json', { type: 'application/json' }));
      document.getElementById('view').dispatchEvent(new DragEvent('drop', { dataTransfer: transfer, bubbles: true, cancelable: true }));
    }, text);
    await page.waitForFunction(() => document.getElementById('step-title').textContent === 'Two, dropped');
    await page.waitForFunction(() => document.getElementById('section-lights').hidden);
    assert.notEqual(await page.evaluate(() => window.demo.get().mesh.kind), 'file', 'the mesh door was not used');
    assert.ok((await page.evaluate(() => window.demo.messages())).some((m) => m.startsWith('Opened week.json (2 steps)')));
  } finally {
    await page.close();
    await context.close();
  }
});

test('a copied lecture link carries the lecture; edits show in the tour\'s box while it plays; a long one says to save it', async () => {
  const context = await session.newContext();
  await context.overridePermissions(session.url.replace(/\/$/, ''), ['clipboard-read', 'clipboard-write', 'clipboard-sanitized-write']);
  const { page, errors } = await openPage(context, `${session.url}#preset=lecture`);
  try {
    await openEditor(page);
    await choosePreset(page, 'two-lights');
    await page.click('#lecture-add');
    await choosePreset(page, 'diffuse-only');
    await page.click('#lecture-add');
    await page.click('#lecture-play');
    await waitForText(page, '#step-counter', 'Step 1 of 2');
    await selectStep(page, 0);
    await write(page, '#lecture-caption', 'Typed while it plays');
    await waitForText(page, '#caption', 'Typed while it plays');

    await page.click('#lecture-link');
    await page.waitForFunction(() => /^(Link copied|Copy the address|This lecture)/.test(document.getElementById('lecture-status').textContent));
    assert.match(await page.$eval('#lecture-status', (el) => el.textContent), /^Link copied: it carries the lecture itself/);
    const link = await page.evaluate(() => navigator.clipboard.readText());
    assert.match(new URL(link).searchParams.get('lecture'), /^z:/);
    const { page: other } = await openPage(context, link);
    try {
      assert.equal(await other.$eval('#step-counter', (el) => el.textContent), 'Step 1 of 2');
      assert.equal(await other.$eval('#step-title', (el) => el.textContent), 'The sum over lights');
      assert.equal(await other.$eval('#caption', (el) => el.textContent), 'Typed while it plays');
    } finally {
      await other.close();
    }

    await page.click('#lecture-from-tour');
    await page.click('#lecture-link');
    await page.waitForFunction(() => /^This lecture is too long for a link\. Save it .*\?lecture=more-lighting/.test(document.getElementById('lecture-status').textContent));
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
    await context.close();
  }
});

test('a browser that refuses to keep the draft says so at the first edit, and the lecture goes on', async () => {
  const context = await session.newContext();
  const refuse = (page) => page.evaluateOnNewDocument(() => {
    const keep = Storage.prototype.setItem;
    Storage.prototype.setItem = function (key, value) {
      if (key === 'phong.lecture.draft') throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
      return keep.call(this, key, value);
    };
  });
  const { page } = await openPage(context, `${session.url}#preset=lecture`, { before: refuse });
  try {
    await openEditor(page);
    await page.click('#lecture-add');
    await page.waitForFunction(() => window.demo.messages().some((m) => /^lecture: this browser refused to keep the draft \(The quota has been exceeded\.\): save the lecture to a file/.test(m)));
    assert.deepEqual(await listed(page), ['1. The three terms: ambient, diffuse, specular'], 'the edit is made');
  } finally {
    await page.close();
    await context.close();
  }
});

for (const scheme of /** @type {const} */ (['dark', 'light'])) {
  test(`axe finds nothing in the editor, a step and its rules open, in the ${scheme} theme`, async () => {
    const context = await session.newContext();
    const { page } = await openPage(context, `${session.url}#preset=diffuse-only`, { scheme });
    try {
      await openEditor(page);
      await page.click('#lecture-from-tour');
      await selectStep(page, 2);
      await page.click('#lecture-rules > summary');
      await page.click('#lecture-rules-step');
      await page.select('#lecture-rule-camera', 'locked');
      await page.waitForFunction(() => document.getElementById('camera-distance').disabled);
      await page.evaluate(() => window.demo.settled());
      const results = await axeScan(page, { rules: { 'target-size': { enabled: true } } });
      assert.deepEqual(results.violations.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`), []);
      assert.ok(results.passes.some((rule) => rule.id === 'label'), 'the fields were checked for labels');
    } finally {
      await page.close();
      await context.close();
    }
  });
}

test('?lang=es: the editor\'s buttons and messages are Spanish, and so is the presenter window it opens', async () => {
  const context = await session.newContext();
  const { page, errors } = await openPage(context, `${session.url}?lang=es#preset=lecture`);
  /** @type {import('puppeteer').Page|null} */
  let popup = null;
  try {
    await openEditor(page);
    const texts = (ids) => page.evaluate((list) => list.map((id) => document.getElementById(id)?.textContent), ids);
    assert.deepEqual(await texts(['lecture-add', 'lecture-from-tour', 'lecture-new', 'lecture-undo', 'lecture-redo', 'lecture-play',
      'lecture-builtin', 'lecture-save', 'lecture-open', 'lecture-link']), [
      'Añadir esta escena como paso', 'Empezar con el recorrido integrado', 'Nueva clase vacía', '↶ Deshacer', '↷ Rehacer',
      'Reproducir esta clase', 'Volver al recorrido integrado', 'Guardar clase', 'Abrir clase…', 'Copiar enlace de la clase']);
    assert.equal(await page.$eval('#lecture-undo', (el) => el.title), 'Deshacer el último cambio de la clase (Ctrl+Z en este panel)');
    assert.equal(await page.$eval('#lecture-rules > summary', (el) => el.textContent), 'Lo que ve el público');
    await page.click('#lecture-add');
    await waitForText(page, '#lecture-status', 'Escena añadida como paso 1.');
    await waitForText(page, '#lecture-step legend', 'Paso 1: sus textos');
    assert.equal(await page.$eval('#lecture-editor .lecture-count', (el) => el.textContent), ' (1 paso)');
    assert.equal(await page.$eval('#lecture-steps .lecture-delete', (el) => el.getAttribute('aria-label')), 'Eliminar el paso 1');
    assert.deepEqual(await page.$$eval('#lecture-rule-camera option', (els) => els.map((el) => [el.value, el.textContent])),
      [['shown', 'Visible'], ['hidden', 'Oculto'], ['locked', 'Bloqueado']], 'the options\' values stay the file\'s words');
    await page.evaluate(() => window.demo.settled());
    const axe = await axeScan(page, { rules: { 'target-size': { enabled: true } } });
    assert.deepEqual(axe.violations.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`), [], 'axe over the Spanish editor');

    // Presentation mode shows the presenter view's button, in Spanish; it opens the window.
    await page.evaluate(() => document.activeElement?.blur());
    await page.keyboard.press('p');
    await page.waitForFunction(() => document.documentElement.classList.contains('presenting'));
    assert.equal(await page.$eval('#presenter-open', (el) => el.textContent), 'Presentador (N)');
    assert.equal(await page.$eval('#qr-open-present', (el) => el.textContent), 'QR (Q)');
    const target = context.waitForTarget((t) => t.url().includes('?presenter'));
    await page.click('#presenter-open');
    popup = await (await target).page();
    await loaded(popup);
    assert.equal(new URL(popup.url()).searchParams.get('lang'), 'es', 'the window is told the opener\'s language');
    assert.deepEqual(await popup.evaluate(() => [document.documentElement.lang, document.documentElement.dir]), ['es', 'ltr']);
    assert.match(await popup.title(), /^Vista del presentador · /);
    await popup.waitForFunction(() => document.getElementById('presenter-status')?.textContent === 'La ventana del público sigue a esta.');
    const shown = await popup.evaluate(() => ['presenter-restart', 'presenter-notes-title', 'presenter-coming-title', 'presenter-previous', 'presenter-next']
      .map((id) => document.getElementById(id)?.textContent));
    assert.deepEqual(shown, ['Reiniciar el reloj', 'Notas', 'Paso siguiente', '← Anterior', 'Siguiente →']);
    assert.equal(await popup.$eval('#presenter-elapsed', (el) => el.getAttribute('aria-label')), 'Tiempo desde que empezó la clase');
    assert.deepEqual(errors, []);
  } finally {
    if (popup && !popup.isClosed()) await popup.close();
    await page.close();
    await context.close();
  }
});
