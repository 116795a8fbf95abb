// Practice in the reader's language: a generated exercise's words are German under setLanguage('de'),
// typed numbers take a decimal comma there (and a point still), the errors show the forms as a German
// reader writes them, and the exercise's link is the same in every language.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { SOURCE, setLanguage } from '../../src/i18n/i18n.js';
import { parseNumber } from '../../src/practice/parse.js';
import { decimal, exact, numberList } from '../../src/practice/format.js';
import { practiceHash } from '../../src/practice/link.js';
import { scoreText } from '../../src/practice/score.js';
import { KINDS, kindById } from '../../src/practice/kinds.js';

/** Runs `body` in a language, then back to English (the other tests' language). */
const inLanguage = (code, body) => {
  setLanguage(code);
  try { return body(); } finally { setLanguage(SOURCE); }
};

test('a generated exercise\'s prompt, hints and title are German under setLanguage(\'de\'), and the same seed draws the same numbers', () => {
  const english = kindById('inverse').generate(4);
  const german = inLanguage('de', () => kindById('inverse').generate(4));
  assert.match(english.prompt[0].text, /Type M⁻¹, the matrix that undoes it/);
  assert.match(german.prompt[0].text, /Gib M⁻¹ ein, die Matrix, die sie rückgängig macht/);
  assert.doesNotMatch(german.prompt[0].text, /Type|the matrix/);
  assert.equal(german.title, 'Inverse');
  assert.notEqual(german.hints[0], english.hints[0]);
  assert.deepEqual(german.key, english.key, 'the language changes the words, never the exercise');
  assert.deepEqual(german.prompt[1], english.prompt[1], 'M\'s entries (exact numbers) are the same in both');
  const normal = inLanguage('de', () => kindById('normal-matrix').generate(12));
  assert.match(normal.prompt[0].text, /^M ist der obere linke 3×3-Block einer Modelview-Matrix/);
  assert.match(normal.prompt[0].text, /1\/2, 0,5 und −1/, 'the decimal in the prompt has a comma');
  assert.equal(inLanguage('es', () => kindById('normal-matrix').title), 'Calcula N');
});

test('every kind\'s tab title is read in the page\'s language when it is asked for', () => {
  const english = KINDS.map((k) => k.title);
  const german = inLanguage('de', () => KINDS.map((k) => k.title));
  assert.equal(german.length, english.length);
  assert.notDeepEqual(german, english);
  assert.deepEqual(KINDS.map((k) => k.title), english, 'back in English');
});

test('in German a typed "0,5" is 0.5, "0.5" still is, and a comma works in a fraction; the errors show "0,25"', () => {
  inLanguage('de', () => {
    assert.deepEqual(parseNumber('0,5'), { value: 0.5 });
    assert.deepEqual(parseNumber('0.5'), { value: 0.5 });
    assert.deepEqual(parseNumber('−0,25'), { value: -0.25 });
    assert.deepEqual(parseNumber('1,5/3'), { value: 0.5 });
    const { error } = parseNumber('abc', 'Zeile 2, Spalte 3');
    assert.match(error, /^Zeile 2, Spalte 3: „abc“ ist keine Zahl/);
    assert.match(error, /0,25/);
    assert.doesNotMatch(error, /0\.25/);
    assert.match(parseNumber('').error, /^Die Antwort ist leer: Gib eine Dezimalzahl \(0,25\)/);
  });
  assert.match(parseNumber('abc').error, /a decimal such as 0\.25, a fraction such as 1\/4/, 'English keeps its point');
  assert.deepEqual(parseNumber('0,5'), { value: 0.5 }, 'a lone comma is read in English too');
});

test('a German answer with decimal commas is checked as the English one is', () => {
  const exercise = kindById('inverse').generate(4);
  const { inverse } = exercise.key;
  // Seed 4 is a rotation by 60°: its inverse has 1/2 and √3/2, typed as 0,5 and 0,866.
  const cells = (comma) => inverse.map((row) => row.map((x) => (comma ? x.toFixed(3).replace('.', ',') : String(x))));
  assert.ok(cells(true).flat().includes('0,500') && cells(true).flat().includes('0,866'));
  const verdict = inLanguage('de', () => kindById('inverse').check(exercise, { type: 'matrix', cells: cells(true) }));
  assert.equal(verdict.right, true, verdict.message);
  assert.equal(verdict.errors, undefined);
});

test('numbers for a sentence take the locale\'s separator; a list with decimal commas is separated by semicolons', () => {
  assert.equal(decimal(0.125), '0.125');
  assert.equal(inLanguage('de', () => decimal(-0.125)), '−0,125');
  assert.equal(inLanguage('es', () => exact(0.123)), '0,123');
  assert.equal(inLanguage('de', () => exact(-0.5)), '−1/2', 'fractions stay fractions');
  assert.equal(inLanguage('de', () => numberList(['0,48', '0,6'])), '0,48; 0,6');
  assert.equal(inLanguage('de', () => numberList(['2', '−3'])), '2, −3');
});

test('the score has a plural by its count in each language', () => {
  assert.equal(scoreText({ tried: 1, right: 1, firstTry: 1 }), 'This session: 1 of 1 exercise right, 1 on the first try.');
  assert.equal(inLanguage('de', () => scoreText({ tried: 3, right: 2, firstTry: 1 })), 'In dieser Sitzung: 2 von 3 Aufgaben richtig, 1 davon beim ersten Versuch.');
  assert.equal(inLanguage('es', () => scoreText({ tried: 1, right: 0, firstTry: 0 })), 'En esta sesión has acertado 0 de 1 ejercicio, 0 al primer intento.');
});

test('an exercise\'s link is the same in every language', () => {
  const links = ['en', 'de', 'es'].map((code) => inLanguage(code, () => practiceHash('normal-matrix', 123456)));
  assert.deepEqual(links, Array(3).fill('#practice=normal-matrix&seed=123456'));
});

test('the tour\'s predictions ask, label and answer in the page\'s language', async () => {
  const { predictionOf } = await import('../../src/practice/predictions.js');
  const { choiceQuestion } = await import('../../src/practice/predict.js');
  assert.match(predictionOf('naive-normals').question, /Which half is lit wrongly\?$/);
  const german = inLanguage('de', () => ({ question: predictionOf('naive-normals').question, labels: predictionOf('naive-normals').labels, exercise: choiceQuestion('naive-normals') }));
  assert.match(german.question, /Welche Hälfte ist falsch beleuchtet\?$/);
  assert.deepEqual(german.labels, ['die eine Hälfte', 'die andere Hälfte']);
  assert.equal(german.exercise.form.label, 'Welche Hälfte ist falsch beleuchtet?');
  assert.deepEqual(german.exercise.form.options.map((o) => o.label), ['die linke Hälfte', 'die rechte Hälfte']);
  assert.match(Object.values(german.exercise.key.explanations).join(' '), /^Die (linke|rechte) Hälfte transformiert die Normalen/);
  const spanish = inLanguage('es', () => predictionOf('per-vertex').question);
  assert.match(spanish, /¿Qué imagen muestra la esfera sombreada por vértice\?$/);
});
