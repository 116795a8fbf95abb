// The picture's description in words (src/ui/describe-text.js, its messages in
// src/locales/*/describe.ftl) and when it is told (src/ui/picture-description.js): the sentences for the
// presets in English, German and Spanish, a split's halves, what a prediction's picture lets be told,
// what a change says, and that a burst of changes is described once it settles, driven by a fake timer.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { PRESETS, presetState } from '../../src/scene/presets.js';
import { validate } from '../../src/scene/state.js';
import { PREDICTIONS } from '../../src/practice/predictions.js';
import { describePicture } from '../../src/reference/describe.js';
import { changeSentences, describeSentences } from '../../src/ui/describe-text.js';
import { hasMessage, setLanguage, t } from '../../src/i18n/i18n.js';
import { QUIET_MS, createPictureDescription } from '../../src/ui/picture-description.js';

const lecture = presetState('lecture');
const with_ = (patch) => validate(patch, lecture).state;

test('the messages are Fluent\'s: numbers in the locale, a select\'s default variant, every sentence in German and Spanish', () => {
  const facts = describePicture(with_({ transform: { scale: [1.5, 1, 1] } }));
  try {
    assert.ok(describeSentences(facts).includes('It is stretched to 1.5 times its length along x.'));
    setLanguage('de');
    const german = describeSentences(facts);
    assert.ok(german.includes('Entlang der x-Achse ist es auf das 1,5-Fache seiner Länge gestreckt.'), german.join(' '));
    assert.equal(german[0], 'Das Bild zeigt eine Kugel.');
    assert.equal(t('describe-object', { mesh: 'zzz' }), 'Das Bild zeigt das Modell aus deiner Datei.');
    setLanguage('es');
    const spanish = describeSentences(facts);
    assert.ok(spanish.includes('El objeto está estirado a 1,5 veces su longitud a lo largo del eje x.'), spanish.join(' '));
    assert.match(spanish.join(' '), /un pequeño punto brillante en su parte superior derecha, a la derecha de la imagen\./);
  } finally {
    setLanguage('en');
  }
});

test('every message the code asks for exists, in every language', () => {
  const source = ['src/ui/describe-text.js', 'src/ui/picture-description.js']
    .map((file) => readFileSync(new URL(`../../${file}`, import.meta.url), 'utf8')).join('\n');
  const literal = new Set([...source.matchAll(/'((?:describe|change)-[a-z-]+)'/g)].map((m) => m[1]));
  assert.ok(literal.size > 20);
  for (const code of ['en', 'de', 'es']) {
    for (const id of literal) assert.ok(hasMessage(id, code), `${code}: the code asks for ${id}, which has no message`);
  }
});

test('every preset is described in whole sentences, with no argument left unfilled', () => {
  for (const name of Object.keys(PRESETS)) {
    const sentences = describeSentences(describePicture(presetState(name)));
    assert.ok(sentences.length >= 2, name);
    for (const sentence of sentences) {
      assert.match(sentence, /^[A-Z].*[.:]$/s, `${name}: "${sentence}"`);
      assert.doesNotMatch(sentence, /[{}$]|undefined|NaN/, `${name}: "${sentence}"`);
    }
  }
});

test('the lecture\'s sphere in words: lit toward the upper right, dark at the lower left, a small spot toward its upper right', () => {
  assert.deepEqual(describeSentences(describePicture(lecture)), [
    'The picture shows a sphere.',
    'It is brightest toward the upper right.',
    'Its lower left side faces away from the light and is dark.',
    'The highlight is a small bright spot toward its upper right, in the middle of the picture.',
  ]);
});

test('a change says what moved; the same picture says nothing; another object is described whole', () => {
  const before = describePicture(lecture);
  assert.deepEqual(changeSentences(before, describePicture(with_({ lights: [{ position: [-3, 3, 2] }] }))), [
    'The highlight moved on the object: it is now toward its upper left.',
    'The dark side is now the lower right.',
  ]);
  assert.deepEqual(changeSentences(before, describePicture(with_({ material: { diffuse: [0.3, 0.4, 0.7] } }))), []);
  const turned = changeSentences(before, describePicture(with_({ camera: { yaw: -40 } })));
  assert.equal(turned[0], 'The camera has moved: it looks from 40° to the left and 0° above.');
  assert.ok(turned.includes('The highlight moved to the right.'), turned.join(' '));
  const cube = changeSentences(before, describePicture(with_({ mesh: { kind: 'cube' } })));
  assert.equal(cube[0], 'The picture shows a cube.');
  assert.deepEqual(changeSentences(before, describePicture(with_({ terms: { specular: false } }))), ['The highlight is gone.']);
});

/** A fake clock: schedule() queues, run() fires what is due. */
function fakeTimer() {
  let now = 0;
  const queue = [];
  return {
    schedule(callback, ms) {
      const entry = { at: now + ms, callback, live: true };
      queue.push(entry);
      return () => { entry.live = false; };
    },
    advance(ms) {
      now += ms;
      for (const entry of queue.filter((e) => e.live && e.at <= now)) { entry.live = false; entry.callback(); }
    },
  };
}

function describer() {
  const timer = fakeTimer();
  const description = { textContent: '' };
  const region = { textContent: '', dataset: {} };
  let calls = 0;
  const live = createPictureDescription({
    description, region, schedule: timer.schedule, describe: (state) => { calls++; return describePicture(state); },
  });
  return { live, timer, description, region, calls: () => calls };
}

test('the first picture is described, not announced; a burst of changes is described once, after it settles', () => {
  const { live, timer, description, region, calls } = describer();
  live.drawn(lecture);
  timer.advance(QUIET_MS);
  assert.match(description.textContent, /^The picture shows a sphere\./);
  assert.equal(live.stats.announcements, 0);
  // A light dragged by keys, one state per frame, to the upper left.
  for (let k = 0; k <= 20; k++) {
    live.drawn(with_({ lights: [{ position: [1 - 0.2 * k, 1 + 0.1 * k, 1] }] }));
    timer.advance(16);
  }
  assert.equal(calls(), 1, 'nothing is described while the changes come');
  timer.advance(QUIET_MS);
  assert.equal(calls(), 2);
  assert.equal(live.stats.announcements, 1);
  assert.equal(region.textContent, 'The highlight moved on the object: it is now toward its upper left. The dark side is now the lower right.');
  live.drawn(with_({ lights: [{ position: [-3, 3, 3] }] }));
  live.drawn(with_({ lights: [{ position: [-3, 3, 3] }] }));
  timer.advance(QUIET_MS);
  assert.equal(calls(), 3, 'a redraw of the same state is not a change');
});

test('while a pointer is down nothing is described; letting go describes the state it rests on, once', () => {
  const { live, timer, region, calls } = describer();
  live.drawn(lecture);
  timer.advance(QUIET_MS);
  live.hold(true);
  for (let k = 0; k < 5; k++) {
    live.drawn(with_({ material: { shininess: 64 - 12 * k } }));
    timer.advance(2 * QUIET_MS); // a slow drag: longer than the quiet time between moves
  }
  live.drawn(with_({ material: { shininess: 1 } }));
  timer.advance(2 * QUIET_MS);
  assert.equal(calls(), 1);
  assert.equal(region.dataset.pending, 'held');
  live.hold(false);
  timer.advance(QUIET_MS);
  assert.equal(calls(), 2);
  assert.equal(live.stats.announcements, 1);
  assert.equal(region.textContent, 'The highlight is now a broad sheen.');
});

test('a change undone before it settles is not described', () => {
  const { live, timer, calls } = describer();
  live.drawn(lecture);
  timer.advance(QUIET_MS);
  live.drawn(with_({ lights: [{ position: [-3, 3, 2] }] }));
  live.drawn(lecture);
  timer.advance(QUIET_MS);
  assert.equal(calls(), 1);
  assert.equal(live.stats.announcements, 0);
});

test('a description that fails says so instead of keeping the old one', () => {
  const timer = fakeTimer();
  const description = { textContent: 'old' };
  const live = createPictureDescription({
    description, region: { textContent: '', dataset: {} }, schedule: timer.schedule, describe: () => { throw new Error('broken'); },
  });
  live.drawn(lecture);
  timer.advance(QUIET_MS);
  assert.equal(description.textContent, 'The picture could not be described.');
});

test('a split view is described half by half, each under its label; a change says which half it is in', () => {
  const state = presetState('naive-normals');
  const sentences = describeSentences(describePicture(state));
  const left = sentences.indexOf('The left half shows N = (M⁻¹)ᵀ.');
  const right = sentences.indexOf('The right half shows M (naive).');
  assert.ok(left > 0 && right > left + 1, sentences.join(' '));
  for (const half of [sentences.slice(left + 1, right), sentences.slice(right + 1)]) {
    assert.ok(half.some((s) => s.startsWith('The highlight is')), half.join(' '));
    assert.ok(half.some((s) => s.includes('faces away from the light')), half.join(' '));
  }
  const moved = changeSentences(describePicture(state), describePicture(validate({ lights: [{ position: [-3, 3, 2] }] }, state).state));
  assert.equal(moved[0], 'In the left half:');
  assert.ok(moved.includes('In the right half:'), moved.join(' '));
});

test('before a prediction is revealed the description tells only the picture shown: no hidden highlight, no hidden label', () => {
  // The highlight question: the picture is drawn without its specular term, so no highlight is told.
  const shininess = PREDICTIONS['high-shininess'];
  const asked = describeSentences(describePicture(shininess.look(presetState('high-shininess'))));
  assert.ok(asked.includes('There is no highlight.'), asked.join(' '));
  assert.ok(!asked.some((s) => s.startsWith('The highlight is')), asked.join(' '));
  // Which half is lit wrongly: the halves' labels are hidden on the picture, and in the words.
  const naive = presetState('naive-normals');
  const masked = describeSentences(describePicture(naive, { labels: PREDICTIONS['naive-normals'].labels }));
  assert.ok(masked.includes('The left half:') && masked.includes('The right half:'), masked.join(' '));
  assert.doesNotMatch(masked.join(' '), /naive|M⁻¹/);
  // The mirrored F: the picture before the mirror is not said to be mirrored.
  const mirrored = describeSentences(describePicture(PREDICTIONS.mirrored.look(presetState('mirrored'))));
  assert.ok(!mirrored.some((s) => s.startsWith('It is mirrored')), mirrored.join(' '));
  assert.ok(describeSentences(describePicture(presetState('mirrored'))).some((s) => s.startsWith('It is mirrored')));
});

test('a zoom says the camera moved closer or away; a reset says it is back in front', () => {
  const before = describePicture(lecture);
  const closer = describePicture(with_({ camera: { distance: lecture.camera.distance * 0.8 } }));
  assert.deepEqual(changeSentences(before, closer), ['The camera moved closer: the object looks bigger.']);
  assert.deepEqual(changeSentences(closer, before), ['The camera moved away: the object looks smaller.']);
  const turned = describePicture(with_({ camera: { yaw: 20 } }));
  assert.equal(changeSentences(turned, before)[0], 'The camera is back in front: it looks at the object straight on.');
});

test('the description and its announcements in German: places, sides and numbers as a German reader says them', () => {
  try {
    setLanguage('de');
    assert.deepEqual(describeSentences(describePicture(lecture)), [
      'Das Bild zeigt eine Kugel.',
      'Am hellsten ist es oben rechts.',
      'Die Seite unten links ist vom Licht abgewandt und dunkel.',
      'Das Glanzlicht ist ein kleiner heller Fleck oben rechts auf dem Objekt, in der Bildmitte.',
    ]);
    assert.deepEqual(changeSentences(describePicture(lecture), describePicture(with_({ lights: [{ position: [-3, 3, 2] }] }))), [
      'Das Glanzlicht ist auf dem Objekt gewandert: Jetzt liegt es oben links auf dem Objekt.',
      'Jetzt ist die Seite unten rechts dunkel.',
    ]);
    setLanguage('es');
    assert.deepEqual(describeSentences(describePicture(lecture)).slice(1), [
      'La zona más iluminada está arriba a la derecha.',
      'Su lado inferior izquierdo está de espaldas a la luz y queda oscuro.',
      'El brillo especular es un pequeño punto brillante en su parte superior derecha, en el centro de la imagen.',
    ]);
  } finally {
    setLanguage('en');
  }
});

test('a change of the light\'s kind tells the light\'s sentences, and the highlight\'s once', () => {
  const before = describePicture(lecture);
  const flat = describePicture(with_({ terms: { diffuse: false, specular: false } }));
  assert.deepEqual(changeSentences(before, flat), ['The highlight is gone.', 'No light adds diffuse light, so the object has one flat colour.']);
  const specularOnly = describePicture(with_({ terms: { diffuse: false } }));
  const back = changeSentences(flat, specularOnly);
  assert.equal(back.filter((s) => /highlight/i.test(s)).length, 1, back.join(' '));
  // Flat to shaded: where it is brightest as well as its dark side.
  const shaded = describePicture(with_({ terms: { specular: false } }));
  assert.deepEqual(changeSentences(flat, shaded), ['It is brightest toward the upper right.', 'Its lower left side faces away from the light and is dark.']);
});
