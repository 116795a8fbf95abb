// A lecture is a document that lasts: the built-in tour read from its file is today's tour step for step; the
// golden lecture files keep opening the same steps (their scenes are golden links, whose recorded states they
// must show); every bad document gets its message and what can be opened opens; a small lecture travels in a
// link; and a scene on the page is found among a lecture's steps. Pictures: tests/browser/lecture-link.test.js.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import {
  CONTROL_GROUPS, LECTURE_LIMITS, LECTURE_VERSION, emptyLecture, readLecture, rulesAt, writeLecture,
} from '../../src/lecture/format.js';
import { BUILTIN_LECTURE, BUILTIN_STEPS } from '../../src/lecture/builtin.js';
import { findStep, playSteps } from '../../src/lecture/play.js';
import { MAX_PACKED, packLecture, unpackLecture } from '../../src/lecture/pack.js';
import { DRAFT_KEY, openLectureQuery } from '../../src/app/lectures.js';
import { PANEL_SECTIONS } from '../../src/ui/control-table.js';
import { PRESETS, presetState } from '../../src/scene/presets.js';
import { validate } from '../../src/scene/state.js';
import { LINKS, migrate, numberingAt } from '../../src/scene/link-format.js';
import { SOURCE, setLanguage } from '../../src/i18n/i18n.js';

const read = (/** @type {string} */ name) => readFileSync(new URL(`../golden/${name}`, import.meta.url), 'utf8');
const todaysTour = JSON.parse(read('tour-steps.json'));
const links = JSON.parse(read('links.json')).links;
const formatOf = (/** @type {string} */ hash) => Number(new URLSearchParams(hash.replace(/^#/, '')).get('v') ?? 1);
/** A golden link's recorded state, in today's shape (tests/unit/links.test.js). */
const recorded = (/** @type {string} */ image) => {
  const link = links.find((l) => l.image === image);
  return validate(migrate(link.state, formatOf(link.hash)).raw).state;
};

/** A lecture document of `steps`, as a file would hold it. */
const doc = (steps, extra = {}) => JSON.stringify({ format: 'phong-lecture', version: 1, title: 'T', controls: { hidden: [], locked: [] }, steps, ...extra });
const step = (scene = 'v=3&preset=lecture', extra = {}) => ({ scene, title: 'A step', notes: '', ...extra });

test('the built-in tour, read from its file like any lecture, is the tour step for step', () => {
  const { lecture, messages } = readLecture(readFileSync(new URL('../../src/scene/tour.json', import.meta.url), 'utf8'));
  assert.deepEqual(messages, []);
  assert.deepEqual(lecture, BUILTIN_LECTURE);
  assert.equal(BUILTIN_STEPS.length, todaysTour.length);
  todaysTour.forEach((was, i) => {
    const now = BUILTIN_STEPS[i];
    const shown = { section: now.section, preset: now.preset, title: now.title, caption: now.caption };
    assert.deepEqual({ ...shown, values: now.values ?? [], panel: now.panel ?? null, activity: now.activity ?? null }, was, `step ${i + 1}`);
    assert.deepEqual(now.state, presetState(was.preset), `step ${i + 1}'s scene is its preset`);
    assert.ok(now.notes.length > 40, `step ${i + 1} has presenter notes`);
  });
});

test('a lecture may hide or lock each section of the controls and each panel', () => {
  for (const key of Object.keys(PANEL_SECTIONS)) assert.ok(CONTROL_GROUPS.includes(key), key);
  for (const key of ['equation', 'matrices', 'stack', 'inspector']) assert.ok(CONTROL_GROUPS.includes(key), key);
});

test('the golden lecture opens the same steps: titles, captions, rules and the golden links\' recorded scenes', () => {
  const expected = JSON.parse(read('lectures/week-6.expected.json')).steps;
  const { lecture, messages } = readLecture(read('lectures/week-6.json'));
  assert.deepEqual(messages, []);
  const steps = playSteps(/** @type {any} */ (lecture));
  assert.equal(steps.length, expected.length);
  expected.forEach((want, i) => {
    const got = steps[i];
    assert.equal(got.title, want.title, `step ${i + 1}`);
    assert.equal(got.caption, want.caption ?? PRESETS[want.preset ?? got.base].caption, `step ${i + 1}`);
    assert.deepEqual(got.state, want.link ? recorded(want.link) : presetState(want.preset), `step ${i + 1}`);
    assert.deepEqual(rulesAt(/** @type {any} */ (lecture), i), { hidden: want.hidden, locked: want.locked }, `step ${i + 1}`);
    assert.equal(got.panel ?? null, want.panel, `step ${i + 1}`);
  });
});

test('a saved copy of the built-in tour opens today\'s 23 steps', () => {
  const { lecture, messages } = readLecture(read('lectures/tour-copy.json'));
  assert.deepEqual(messages, []);
  assert.deepEqual(playSteps(/** @type {any} */ (lecture)).map((s) => [s.preset, s.title]), todaysTour.map((s) => [s.preset, s.title]));
});

test('a lecture is written as it is read: the file round-trips', () => {
  const text = read('lectures/week-6.json');
  const { lecture } = readLecture(text);
  assert.equal(writeLecture(/** @type {any} */ (lecture)), text);
  assert.deepEqual(readLecture(writeLecture(emptyLecture('Empty'))), { lecture: emptyLecture('Empty'), messages: [] });
});

test('a file that is no lecture is not opened, and says why', () => {
  const cases = [
    ['{"format": "phong-lecture", "version": 1, "steps": [', /is not JSON/],
    ['<html>not a lecture</html>', /is not JSON/],
    ['{"steps": []}', /is not a lecture/],
    ['[1, 2]', /is not a lecture/],
    [doc([], { version: 2 }), /newer version of this page \(lecture format 2; this page reads formats 1 to 1\)/],
    [doc([], { version: 0 }), /"version": 0 is not a version/],
    [doc([], { version: '1' }), /"version": "1" is not a version/],
    [JSON.stringify({ format: 'phong-lecture', version: 1 }), /has no "steps" list/],
    [doc([step('v=3&preset=nope')]), /step 1 \("A step"\): scene: preset: unknown preset "nope"; left out.*no step that could be opened/s],
  ];
  for (const [text, message] of cases) {
    const { lecture, messages } = readLecture(/** @type {string} */ (text), { name: 'week.json' });
    assert.equal(lecture, null, String(text).slice(0, 60));
    assert.match(messages.join(' '), /** @type {RegExp} */ (message), String(text).slice(0, 60));
    assert.ok(messages.every((m) => m.startsWith('week.json: ')), 'every message names the file');
  }
});

test('a lecture of 10 MB is refused by its size, before it is parsed', () => {
  const huge = doc([step()]).replace('"T"', `"${'x'.repeat(10_000_000)}"`);
  const { lecture, messages } = readLecture(huge);
  assert.equal(lecture, null);
  assert.deepEqual(messages, ['the lecture: is 10.0 MB, over the limit of 1.0 MB for a lecture; not opened']);
});

test('a lecture of 5,000 steps opens its first 500, and says so', () => {
  const steps = Array.from({ length: 5000 }, (_, i) => ({ scene: 'v=3&preset=lecture', title: `Step ${i + 1}`, notes: '' }));
  const { lecture, messages } = readLecture(JSON.stringify({ format: 'phong-lecture', version: 1, title: 'Long', steps }));
  assert.equal(lecture?.steps.length, LECTURE_LIMITS.steps);
  assert.equal(lecture?.steps.at(-1)?.title, `Step ${LECTURE_LIMITS.steps}`);
  assert.deepEqual(messages, [`the lecture: has 5,000 steps, over the limit of ${LECTURE_LIMITS.steps}; opened the first ${LECTURE_LIMITS.steps}`]);
});

test('a bad step is named by its number and field and left out; the other steps open', () => {
  const { lecture, messages } = readLecture(doc([
    step('v=3&preset=lecture', { title: 'First' }),
    step('v=3&preset=lecture&state={"material":{"shininess":', { title: 'Cut off' }),
    { title: 'No scene' },
    'a string',
    step('v=3&preset=mirrored', { title: 'Last', panel: 'sidebar', values: ['material.shininess', 'no.such'], activity: 'dance', controls: { hidden: ['lights', 'menu'], locked: ['lights', 'camera'] } }),
  ]));
  assert.deepEqual(lecture?.steps.map((s) => s.title), ['First', 'Last']);
  assert.deepEqual(messages, [
    'the lecture: step 2 ("Cut off"): scene: state: not valid JSON (was the link cut off?); left out',
    'the lecture: step 3 ("No scene"): scene: missing (a step\'s scene is a link\'s hash, such as "v=3&preset=lecture"); left out',
    'the lecture: step 4: not an object; left out',
    'the lecture: step 5 ("Last"): panel: "sidebar" is not a panel (matrices, stack, inspector); ignored',
    'the lecture: step 5 ("Last"): values: only paths of the scene\'s state (such as "material.shininess") are shown; ignored the others',
    'the lecture: step 5 ("Last"): activity: "dance" is not an activity (stages, predict); ignored',
    `the lecture: step 5 ("Last"): controls.hidden: "menu" is not one of the page's controls (${CONTROL_GROUPS.join(', ')}); ignored`,
  ]);
  const last = lecture?.steps[1];
  assert.deepEqual(last?.values, ['material.shininess']);
  assert.equal(last?.panel, undefined);
  assert.deepEqual(last?.controls, { hidden: ['lights'], locked: ['camera'] }, 'hidden wins over locked');
});

test('texts stay texts: HTML is kept as written (the page shows it as text), control characters go, long ones are cut', () => {
  const html = '<img src=x onerror="alert(1)"><script>alert(2)</script>';
  const { lecture, messages } = readLecture(doc([step('v=3&preset=lecture', {
    title: `Bell\u0007 ${html}`, caption: html, notes: 'n'.repeat(LECTURE_LIMITS.notes + 5), extra: 1,
  })]));
  assert.equal(lecture?.steps[0].caption, html);
  assert.equal(lecture?.steps[0].title, `Bell ${html}`);
  assert.equal(lecture?.steps[0].notes.length, LECTURE_LIMITS.notes);
  assert.deepEqual(messages, [
    'the lecture: step 1 ("Bell <img src=x onerror="alert(1)"><scri"): unknown field "extra" ignored',
    `the lecture: step 1 ("Bell <img src=x onerror="alert(1)"><scri"): notes: 20,005 characters, over the limit of 20,000; cut there`,
  ]);
  const predict = readLecture(doc([step('v=3&preset=lecture&state={"material":{"shininess":9}}', { activity: 'predict' })]));
  assert.equal(predict.lecture?.steps[0].activity, undefined, 'a prediction belongs to its preset as it is');
});

test('a bad step is named by its number and title in the reader\'s language: German under setLanguage(\'de\')', (t) => {
  t.after(() => setLanguage(SOURCE));
  setLanguage('de');
  const { lecture, messages } = readLecture(doc([step(), step('v=3&preset=lecture', { title: 'Glanzlicht', panel: 'nowhere' }), { title: 'Ohne Szene' },
    step('v=3&preset=lecture', { notes: 'n'.repeat(LECTURE_LIMITS.notes + 5) })]), { name: 'woche.json' });
  assert.equal(lecture?.steps.length, 3, 'the step without a scene is left out, the others open');
  assert.deepEqual(messages, [
    'woche.json: Schritt 2 („Glanzlicht“): panel: "nowhere" ist kein Panel (matrices, stack, inspector); ignoriert',
    'woche.json: Schritt 3 („Ohne Szene“): scene: fehlt (die Szene eines Schritts ist der Hash eines Links, etwa "v=3&preset=lecture"); weggelassen',
    'woche.json: Schritt 4 („A step“): notes: 20.005 Zeichen, mehr als die erlaubten 20.000; dort abgeschnitten',
  ]);
  assert.deepEqual(readLecture('{', { name: 'woche.json' }).messages.map((m) => m.replace(/\(.*\)/, '(…)')),
    ['woche.json: ist kein JSON (…); nicht geöffnet. Eine Vorlesung ist die .json-Datei, die „Vorlesung speichern“ schreibt.']);
  assert.match(readLecture('x'.repeat(LECTURE_LIMITS.bytes + 1)).messages[0], /^die Vorlesung: ist 1,0 MB groß/, 'sizes with the decimal comma');
  setLanguage('es');
  assert.match(readLecture(doc([{ title: 'Sin escena' }])).messages[0], /^la clase: paso 1 \(«Sin escena»\): scene: falta/);
});

test('a step whose scene a link would open differently is left out, and its message says only the problem, in each language', (t) => {
  t.after(() => setLanguage(SOURCE));
  const bad = doc([step(), step('v=3&preset=nope', { title: 'Unknown' }), step('v=3&step=99', { title: 'Far' }), step('v=3&preset=lecture&state=%7B', { title: 'Cut' })]);
  const steps = numberingAt(3, LINKS).length; // the tour's steps, as a v=3 link counts them
  const expected = {
    en: [
      'the lecture: step 2 ("Unknown"): scene: preset: unknown preset "nope"; left out',
      `the lecture: step 3 ("Far"): scene: step: "99" is not a step of the tour (1 to ${steps}); left out`,
      'the lecture: step 4 ("Cut"): scene: state: not valid JSON (was the link cut off?); left out',
    ],
    de: [
      'die Vorlesung: Schritt 2 („Unknown“): scene: preset: unbekanntes Preset „nope“; weggelassen',
      `die Vorlesung: Schritt 3 („Far“): scene: step: „99“ ist kein Schritt der Tour (1 bis ${steps}); weggelassen`,
      'die Vorlesung: Schritt 4 („Cut“): scene: state: kein gültiges JSON (wurde der Link abgeschnitten?); weggelassen',
    ],
    es: [
      'la clase: paso 2 («Unknown»): scene: preset: preset desconocido «nope»; se omitió',
      `la clase: paso 3 («Far»): scene: step: «99» no es un paso del recorrido (del 1 al ${steps}); se omitió`,
      'la clase: paso 4 («Cut»): scene: state: no es JSON válido (¿se cortó el enlace?); se omitió',
    ],
  };
  for (const [code, messages] of Object.entries(expected)) {
    setLanguage(code);
    const read = readLecture(bad);
    assert.equal(read.lecture?.steps.length, 1, `${code}: the three bad steps are left out`);
    assert.deepEqual(read.messages.slice(0, 3), messages, code);
  }
});

test('an older format is migrated to the page\'s, with a message for what has no equivalent', () => {
  // A page of format 2 renamed a step's "notes" to "speaker" and dropped the lecture's "controls": a format-1
  // file opens in it with its notes carried over.
  const table = {
    version: 2,
    migrations: [(raw) => ({ raw: { ...raw, steps: raw.steps.map(({ notes, ...s }) => ({ ...s, notes: `speaker: ${notes}` })) }, messages: ['format 1: notes read as the speaker\'s'] })],
  };
  const { lecture, messages } = readLecture(doc([step('v=3&preset=lecture', { notes: 'hello' })]), { table });
  assert.equal(lecture?.version, 2);
  assert.equal(lecture?.steps[0].notes, 'speaker: hello');
  assert.deepEqual(messages, ['the lecture: format 1: notes read as the speaker\'s']);
  assert.equal(LECTURE_VERSION, 1, 'a new format adds its migration here');
});

test('a small lecture travels in the link; one cut or too long says why', async () => {
  const { lecture } = readLecture(read('lectures/week-6.json'));
  const packed = await packLecture(/** @type {any} */ (lecture));
  assert.ok(packed && packed.startsWith('z:') && packed.length <= MAX_PACKED);
  assert.match(packed, /^z:[A-Za-z0-9_-]+$/, 'a URL query holds it as it is');
  assert.deepEqual(await unpackLecture(packed), { lecture, messages: [] });
  for (const bad of [packed.slice(0, 40), `${packed.slice(0, -3)}!!`, 'z:']) {
    const opened = await unpackLecture(bad);
    assert.equal(opened.lecture, null);
    assert.match(opened.messages[0], /could not be read \(was the link cut off or changed\?\)/);
  }
  // A semester's worth of distinct notes does not fit in a link.
  const long = { ...emptyLecture(), steps: Array.from({ length: 200 }, (_, i) => ({ scene: 'v=3&preset=lecture', title: `Step ${i}`, notes: `${i} ${Math.sin(i)} ${Math.cos(i * 7)}` })) };
  assert.equal(await packLecture(long), null);
});

test('a scene is found among the steps: the current step first, then the step it is, then its preset\'s', () => {
  const { lecture } = readLecture(doc([
    step('v=3&preset=lecture', { title: 'Bare' }),
    step('v=3&preset=lecture&state={"material":{"shininess":12}}', { title: 'Dull' }),
    step('v=3&preset=lecture&state={"material":{"shininess":200}}', { title: 'Sharp' }),
    step('v=3&preset=mirrored', { title: 'Mirror' }),
    step('v=3&preset=lecture&state={"material":{"shininess":12}}', { title: 'Dull again' }),
  ]));
  const steps = playSteps(/** @type {any} */ (lecture));
  const scene = (shininess, base = 'lecture') => ({ state: validate({ material: { shininess } }, presetState(base)).state, preset: null, base });
  assert.equal(findStep(steps, { state: presetState('lecture'), preset: 'lecture', base: 'lecture' }, -1), 0);
  assert.equal(findStep(steps, scene(12), -1), 1, 'the step the scene is');
  assert.equal(findStep(steps, scene(12), 4), 4, 'of two steps that are the scene, the one shown');
  assert.equal(findStep(steps, scene(200), 1), 2, 'the step the scene is, though another was shown');
  assert.equal(findStep(steps, scene(50), 2), 2, 'an edit of the current step stays on it');
  assert.equal(findStep(steps, scene(50), -1), 0, 'an edit found by its preset');
  assert.equal(findStep(steps, scene(50, 'mirrored'), 0), 3);
  assert.equal(findStep(steps, { state: presetState('two-lights'), preset: 'two-lights', base: 'two-lights' }, 2), 2, 'a scene from elsewhere stays on the step');
});

test('?lecture= opens a .json beside the page, the draft, or says why not', async () => {
  const file = read('lectures/week-6.json');
  /** A fake fetch: the page's folder holds week-6.json. */
  const fetch = async (url) => {
    const { pathname } = new URL(url);
    if (pathname === '/course/lectures/week-6.json') return { ok: true, status: 200, headers: { get: () => String(file.length) }, text: async () => file };
    if (pathname === '/course/big.json') return { ok: true, status: 200, headers: { get: () => '10000000' }, text: async () => { throw new Error('read'); } };
    if (pathname === '/course/notes.json') return { ok: true, status: 200, headers: { get: () => null }, text: async () => 'not json' };
    return { ok: false, status: 404, headers: { get: () => null }, text: async () => '' };
  };
  const href = 'https://teach.example.edu/course/index.html?lecture=x#preset=lecture';
  const storage = { getItem: (key) => (key === DRAFT_KEY ? file : null) };
  const open = (value, doors = {}) => openLectureQuery(value, { fetch, href, storage, ...doors });

  const opened = await open('lectures/week-6.json');
  assert.deepEqual([opened.lecture?.steps.length, opened.source, opened.messages], [6, 'url', []]);
  assert.deepEqual((await open('draft')).lecture, opened.lecture);
  const cases = [
    ['lectures/week-7.json', {}, 'URL: lecture: the lecture "lectures/week-7.json" was not found (HTTP 404); showed the built-in tour'],
    ['big.json', {}, 'URL: lecture: the lecture "big.json" is 10.0 MB, over the limit of 1.0 MB for a lecture; showed the built-in tour'],
    ['https://evil.example/l.json', {}, 'URL: lecture: the lecture "https://evil.example/l.json" is not an address beside the page: ?lecture= takes a relative address such as lectures/week3.json (or a lecture packed in the link); showed the built-in tour'],
    ['//evil.example/l.json', {}, /is not an address beside the page/],
    ['', {}, /is empty/],
    ['lectures/week-6.json', { href: 'file:///home/t/phong-lighting.html?lecture=lectures/week-6.json' }, /cannot be fetched by a page opened from a file: open it with "Open lecture" instead/],
    ['draft', { storage: { getItem: () => null } }, /no lecture is being edited in this browser/],
    ['draft', { storage: null }, /no lecture is being edited in this browser/],
    ['lectures/week-6.json', { fetch: async () => { throw new TypeError('Failed to fetch'); } }, /could not be fetched \(Failed to fetch\)/],
  ];
  for (const [value, doors, message] of cases) {
    const result = await open(value, doors);
    assert.equal(result.lecture, null, value);
    if (typeof message === 'string') assert.deepEqual(result.messages, [message]);
    else assert.match(result.messages.join(' '), message, value);
  }
  const notJson = await open('notes.json');
  assert.equal(notJson.lecture, null);
  assert.match(notJson.messages[0], /^URL: lecture: the lecture "notes.json": is not JSON/);
  assert.equal(notJson.messages.at(-1), 'URL: lecture: showed the built-in tour');
});
