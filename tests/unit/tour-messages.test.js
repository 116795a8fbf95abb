// The built-in tour in the reader's language: its English messages are tour.json's text word for word
// (the document stays the golden lecture, so the two cannot drift apart), the steps played read the
// reader's language when they are shown, and an instructor's lecture is played as its author wrote it.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { SOURCE, hasMessage, setLanguage, t } from '../../src/i18n/i18n.js';
import { STEPS, TOUR_LECTURE, TOUR_SECTIONS, hintFor, sectionSlug, tourText } from '../../src/scene/tour.js';
import { PRESETS, presetState } from '../../src/scene/presets.js';
import { BUILTIN_STEPS } from '../../src/lecture/builtin.js';
import { readLecture } from '../../src/lecture/format.js';
import { playSteps } from '../../src/lecture/play.js';
import { describeChanges, stepStatus } from '../../src/ui/step-status.js';
import { emptyPicture } from '../../src/scene/explain.js';
import { buildScene } from '../../src/scene/scene.js';
import { validate } from '../../src/scene/state.js';

const presetOf = (/** @type {{scene: string}} */ s) => /** @type {string} */ (new URLSearchParams(s.scene).get('preset'));
const english = readFileSync(new URL('../../src/locales/en/tour.ftl', import.meta.url), 'utf8');

/** Runs `body` in a language, and English again after it, whatever happens. */
function inLanguage(/** @type {string} */ code, /** @type {() => void} */ body) {
  setLanguage(code);
  try { body(); } finally { setLanguage(SOURCE); }
}

test('every English tour message is tour.json\'s text, word for word, and names one of its steps or sections', () => {
  for (const s of TOUR_LECTURE.steps) {
    const step = { preset: presetOf(s), section: s.section };
    assert.equal(tourText(step, 'title'), s.title, `${step.preset}: the title`);
    assert.equal(tourText(step, 'notes'), s.notes, `${step.preset}: the notes`);
    assert.equal(tourText(step, 'section'), s.section, `${step.preset}: the section`);
  }
  const presets = new Set(TOUR_LECTURE.steps.map(presetOf));
  const sections = new Set(TOUR_LECTURE.steps.map((s) => sectionSlug(s.section ?? '')));
  for (const [, id] of english.matchAll(/^(tour-[a-z0-9-]+) =/gm)) {
    const step = /^tour-(.+)-(title|notes)$/.exec(id);
    const section = /^tour-section-(.+)$/.exec(id);
    if (section) assert.ok(sections.has(section[1]), `${id}: no section of tour.json`);
    else if (step) assert.ok(presets.has(step[1]), `${id}: no step of tour.json`);
  }
  // The steps the page plays, in English, are the document's.
  BUILTIN_STEPS.forEach((step, i) => {
    const s = TOUR_LECTURE.steps[i];
    assert.deepEqual([step.title, step.notes, step.section], [s.title, s.notes, s.section], `step ${i + 1}`);
    assert.equal(step.caption, PRESETS[presetOf(s)].caption, `step ${i + 1}: its preset's caption`);
  });
});

test('in German and Spanish, the tour\'s steps, sections, captions and buttons are translated', () => {
  const first = { de: 'Die drei Anteile: ambient, diffus, spekular', es: 'Los tres términos: ambiental, difuso, especular' };
  for (const [code, title] of Object.entries(first)) {
    inLanguage(code, () => {
      assert.equal(BUILTIN_STEPS[0].title, title, `${code}: step 1's title`);
      assert.equal(STEPS[0].title, title, `${code}: the preset menu's step 1`);
      BUILTIN_STEPS.forEach((step, i) => {
        const s = TOUR_LECTURE.steps[i];
        assert.ok(hasMessage(`tour-${presetOf(s)}-title`, code) && hasMessage(`preset-${presetOf(s)}-caption`, code), `${code}: step ${i + 1}`);
        // A title that is only a formula (M = R1·S·R2, …) reads the same in every language.
        if (/[a-z]{3}/i.test(s.title)) assert.notEqual(step.title, s.title, `${code}: step ${i + 1}'s title is translated`);
        assert.notEqual(step.notes, s.notes, `${code}: step ${i + 1}'s notes are translated`);
        assert.notEqual(step.section, s.section, `${code}: step ${i + 1}'s section is translated`);
      });
      for (const section of TOUR_SECTIONS) assert.ok(!/^(The|Many|Transforming|Where|Shading)\b/.test(section.title), `${code}: ${section.title}`);
      assert.equal(stepStatus(presetState('lecture'), 'lecture', 'lecture').caption, t('preset-lecture-caption'));
      assert.doesNotMatch(t('preset-lecture-caption'), /The lecture's equation/, `${code}: the caption`);
      assert.doesNotMatch(hintFor(false), /Step through/, `${code}: the hint`);
      assert.doesNotMatch(PRESETS['translation-only'].actions?.[0].label ?? '', /Show/, `${code}: the caption's button`);
    });
  }
  assert.equal(BUILTIN_STEPS[0].title, TOUR_LECTURE.steps[0].title, 'English again');
});

test('an instructor\'s lecture is played as its author wrote it, in any language', () => {
  const raw = JSON.parse(readFileSync(new URL('../golden/lectures/week-6.json', import.meta.url), 'utf8'));
  inLanguage('de', () => {
    const steps = playSteps(/** @type {any} */ (readLecture(raw, { name: 'week-6.json' }).lecture));
    raw.steps.forEach((/** @type {any} */ s, /** @type {number} */ i) => {
      assert.equal(steps[i].title, s.title, `step ${i + 1}'s title`);
      if (s.caption) assert.equal(steps[i].caption, s.caption, `step ${i + 1}'s caption`);
      if (s.notes) assert.equal(steps[i].notes, s.notes, `step ${i + 1}'s notes`);
    });
  });
});

test('a change is a whole sentence in the reader\'s language, with its decimals written the locale\'s way', () => {
  const from = presetState('lecture');
  const state = validate({ globalAmbient: [0.25, 0.5, 0], lights: [{}, { type: 'point' }] }, from).state;
  assert.deepEqual(describeChanges(from, state), ['global ambient (0.05, 0.05, 0.05) → (0.25, 0.5, 0)', 'light 2 added']);
  inLanguage('de', () => {
    const changes = describeChanges(from, state);
    assert.match(changes[0], /\(0,05; 0,05; 0,05\) → \(0,25; 0,5; 0\)$/);
    assert.equal(changes[1], 'Licht 2 hinzugefügt');
  });
  inLanguage('es', () => assert.equal(describeChanges(from, state)[1], 'luz 2 añadida'));
});

test('the empty-picture messages are sentences in the reader\'s language, numbers included', () => {
  const behind = buildScene(validate({ transform: { translate: [0, 0, 9] } }).state, [64, 64]);
  assert.match(emptyPicture(behind)[0], /^Nothing to see: the object is behind the camera \(or nearer than its near plane, 0\.1 in front/);
  inLanguage('de', () => assert.match(emptyPicture(behind)[0], /^Nichts zu sehen: Das Objekt liegt hinter der Kamera .*0,1 vor dem Auge/));
  inLanguage('es', () => assert.match(emptyPicture(behind)[0], /^No hay nada que ver: el objeto está detrás de la cámara .*0,1 delante/));
  const dark = buildScene(validate({ lights: [], globalAmbient: [0.01, 0.02, 0.01] }).state, [64, 64]);
  inLanguage('de', () => assert.match(emptyPicture(dark)[0], /^Das Objekt ist fast schwarz: .*\(g_a \(0,01; 0,02; 0,01\), m_a/));
});
