// The editor's edits of a lecture and their history: each edit gives a document the page opens as it is,
// a refused edit leaves the document as it was and says why, and undo and redo walk the edits back and forth.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import {
  addStep, clearStepRules, createEditHistory, deleteStep, duplicateStep, moveStep, sceneStep, setLectureTitle,
  setRule, setRules, setStepField,
} from '../../src/lecture/edit.js';
import { LECTURE_LIMITS, emptyLecture, readLecture, rulesAt, writeLecture } from '../../src/lecture/format.js';

/** A lecture of the steps' titles, each a preset's scene. @param {string[]} presets */
const lectureOf = (...presets) => {
  let lecture = emptyLecture('Week 3');
  for (const preset of presets) lecture = addStep(lecture, sceneStep(`v=3&preset=${preset}`, { title: preset })).lecture;
  return lecture;
};
const titles = (/** @type {any} */ lecture) => lecture.steps.map((/** @type {any} */ s) => s.title);
/** The document as the page reads it back from its file: the same, and without a message. */
const opensAsIs = (/** @type {any} */ lecture) => {
  const read = readLecture(writeLecture(lecture));
  assert.deepEqual(read.messages, []);
  assert.deepEqual(read.lecture, lecture);
};

test('a step is added from a scene at its place, and the document opens as it is', () => {
  const lecture = lectureOf('lecture', 'diffuse-only');
  const added = addStep(lecture, sceneStep('#v=3&preset=two-lights&state={"material":{"shininess":12}}', { title: 'Two lights, dull', caption: 'Look.' }), 1);
  assert.deepEqual(added.messages, []);
  assert.deepEqual(titles(added.lecture), ['lecture', 'Two lights, dull', 'diffuse-only']);
  assert.equal(added.lecture.steps[1].scene, 'v=3&preset=two-lights&state={"material":{"shininess":12}}', 'the hash without its #');
  assert.equal(added.lecture.steps[1].caption, 'Look.');
  assert.deepEqual(titles(lecture), ['lecture', 'diffuse-only'], 'the old document is unchanged');
  opensAsIs(added.lecture);
  assert.deepEqual(titles(addStep(lecture, sceneStep('v=3&preset=lecture', { title: 'end' }), 99).lecture), ['lecture', 'diffuse-only', 'end']);
  assert.deepEqual(titles(addStep(lecture, sceneStep('v=3&preset=lecture', { title: 'start' }), -4).lecture), ['start', 'lecture', 'diffuse-only']);
});

test('a step whose scene the page cannot open is refused, with the reason, and nothing is lost', () => {
  const lecture = lectureOf('lecture');
  const added = addStep(lecture, sceneStep('v=3&preset=no-such-preset', { title: 'bad' }));
  assert.equal(added.lecture, lecture);
  assert.match(added.messages.join(' '), /step 2 \("bad"\): scene: .*no-such-preset/);
  const set = setStepField(lecture, 0, 'scene', 'v=3&preset=lecture&state={"material":{"shininess":"x"}}');
  assert.equal(set.lecture, lecture);
  assert.match(set.messages.join(' '), /shininess/);
  assert.match(set.messages.at(-1), /keeps its scene/);
});

test('duplicate copies a step right after it; delete removes one; both name a step that is not there', () => {
  const lecture = lectureOf('lecture', 'diffuse-only', 'two-lights');
  const copied = duplicateStep(lecture, 1).lecture;
  assert.deepEqual(titles(copied), ['lecture', 'diffuse-only', 'diffuse-only', 'two-lights']);
  assert.notEqual(copied.steps[1], copied.steps[2], 'a copy, not the same object');
  assert.deepEqual(titles(deleteStep(lecture, 0).lecture), ['diffuse-only', 'two-lights']);
  assert.deepEqual(titles(deleteStep(deleteStep(deleteStep(lecture, 0).lecture, 0).lecture, 0).lecture), []);
  for (const edit of [duplicateStep(lecture, 3), deleteStep(lecture, -1), moveStep(lecture, 5, 0), setStepField(lecture, 3, 'title', 'x')]) {
    assert.equal(edit.lecture, lecture);
    assert.match(edit.messages[0], /there is no step/);
  }
});

test('move puts a step at its new place, both ways, and clamps a place past the ends', () => {
  const four = lectureOf('lecture', 'diffuse-only', 'two-lights', 'ambient-only');
  assert.deepEqual(titles(moveStep(four, 2, 1).lecture), ['lecture', 'two-lights', 'diffuse-only', 'ambient-only']);
  assert.deepEqual(titles(moveStep(four, 0, 3).lecture), ['diffuse-only', 'two-lights', 'ambient-only', 'lecture']);
  assert.deepEqual(titles(moveStep(four, 3, 0).lecture), ['ambient-only', 'lecture', 'diffuse-only', 'two-lights']);
  assert.deepEqual(titles(moveStep(four, 1, 40).lecture), ['lecture', 'two-lights', 'ambient-only', 'diffuse-only']);
  assert.equal(moveStep(four, 2, 2).lecture, four, 'no move, no new document');
});

test('a step\'s fields are set in place; an empty caption, section or panel goes back to none', () => {
  let lecture = lectureOf('lecture');
  lecture = setStepField(lecture, 0, 'caption', 'I = I_a + I_d + I_s at every point').lecture;
  lecture = setStepField(lecture, 0, 'notes', 'Ask the room first.').lecture;
  lecture = setStepField(lecture, 0, 'section', 'Part 1').lecture;
  lecture = setStepField(lecture, 0, 'panel', 'matrices').lecture;
  lecture = setStepField(lecture, 0, 'title', 'The three terms').lecture;
  assert.deepEqual(lecture.steps[0], {
    scene: 'v=3&preset=lecture', title: 'The three terms', caption: 'I = I_a + I_d + I_s at every point', notes: 'Ask the room first.',
    section: 'Part 1', panel: 'matrices',
  });
  opensAsIs(lecture);
  for (const field of /** @type {const} */ (['caption', 'section', 'panel'])) {
    assert.equal(field in setStepField(lecture, 0, field, '').lecture.steps[0], false, field);
  }
  const panel = setStepField(lecture, 0, 'panel', 'equation');
  assert.equal(panel.lecture, lecture);
  assert.match(panel.messages[0], /not a panel/);
  assert.match(setStepField(lecture, 0, /** @type {any} */ ('values'), 'x').messages[0], /no field "values"/);
  assert.equal(setLectureTitle(lecture, 'Week 4').lecture.title, 'Week 4');
});

test('text is kept as text: markup and script are only characters, and control characters go as reading drops them', () => {
  const markup = '<img src=x onerror="alert(1)"> n̂·l̂ ≤ 1';
  const lecture = setStepField(lectureOf('lecture'), 0, 'caption', `${markup}\u0007`).lecture;
  assert.equal(lecture.steps[0].caption, markup);
});

test('the limits: a text over its limit is cut with a message, a lecture of the most steps takes no more', () => {
  const lecture = lectureOf('lecture');
  const long = setStepField(lecture, 0, 'caption', 'x'.repeat(LECTURE_LIMITS.caption + 5));
  assert.equal(long.lecture.steps[0].caption.length, LECTURE_LIMITS.caption);
  assert.match(long.messages[0], /caption: 2,005 characters, over the limit of 2,000; cut there/);
  assert.equal(setStepField(lecture, 0, 'notes', 'n'.repeat(LECTURE_LIMITS.notes + 1)).lecture.steps[0].notes.length, LECTURE_LIMITS.notes);
  assert.equal(setLectureTitle(lecture, 't'.repeat(LECTURE_LIMITS.title * 2)).lecture.title.length, LECTURE_LIMITS.title);
  const emptied = setStepField(lecture, 0, 'title', '');
  assert.equal(emptied.lecture.steps[0].title, 'Untitled step');

  const full = { ...lecture, steps: Array.from({ length: LECTURE_LIMITS.steps }, (_, i) => sceneStep('v=3&preset=lecture', { title: `s${i}` })) };
  const more = addStep(full, sceneStep('v=3&preset=lecture'));
  assert.equal(more.lecture, full);
  assert.match(more.messages[0], /at most 500 steps; no step added/);
  assert.equal(duplicateStep(full, 0).lecture, full);

  const heavy = { ...lecture, steps: Array.from({ length: 60 }, (_, i) => sceneStep('v=3&preset=lecture', { title: `s${i}`, notes: 'n'.repeat(LECTURE_LIMITS.notes - 10) })) };
  const over = addStep(heavy, sceneStep('v=3&preset=lecture', { notes: 'n'.repeat(LECTURE_LIMITS.notes - 10) }));
  assert.equal(over.lecture, heavy, 'a document over the byte limit is not made');
  assert.match(over.messages[0], /longer than the 1,000,000 characters/);
});

test('rules: the lecture\'s, a step\'s own in their place, one group at a time, and a step back to the lecture\'s', () => {
  let lecture = lectureOf('lecture', 'diffuse-only');
  lecture = setRule(lecture, null, 'camera', 'locked').lecture;
  lecture = setRule(lecture, null, 'material', 'hidden').lecture;
  assert.deepEqual(lecture.controls, { hidden: ['material'], locked: ['camera'] });
  assert.deepEqual(rulesAt(lecture, 1), { hidden: ['material'], locked: ['camera'] });
  lecture = setRule(lecture, 1, 'lights', 'hidden').lecture;
  assert.deepEqual(lecture.steps[1].controls, { hidden: ['material', 'lights'], locked: ['camera'] }, 'starts from the lecture\'s');
  lecture = setRule(lecture, 1, 'camera', 'shown').lecture;
  assert.deepEqual(rulesAt(lecture, 1), { hidden: ['material', 'lights'], locked: [] });
  assert.deepEqual(rulesAt(lecture, 0), { hidden: ['material'], locked: ['camera'] }, 'the other step keeps the lecture\'s');
  lecture = setRule(lecture, null, 'camera', 'hidden').lecture;
  assert.deepEqual(lecture.controls, { hidden: ['material', 'camera'], locked: [] }, 'a group is in one list');
  opensAsIs(lecture);
  assert.equal('controls' in clearStepRules(lecture, 1).lecture.steps[1], false);
  const unknown = setRules(lecture, null, { hidden: ['sliders'], locked: [] });
  assert.deepEqual(unknown.lecture.controls, { hidden: [], locked: [] });
  assert.match(unknown.messages[0], /"sliders" is not one of the page's controls/);
});

test('history: each edit is one undo step; redo goes forward; a new edit drops what was undone', () => {
  const history = createEditHistory(lectureOf('lecture'));
  const first = history.current;
  history.apply(addStep(history.current, sceneStep('v=3&preset=diffuse-only', { title: 'b' })).lecture);
  history.apply(addStep(history.current, sceneStep('v=3&preset=two-lights', { title: 'c' })).lecture);
  assert.deepEqual(history.counts, { undo: 2, redo: 0 });
  assert.equal(history.undo(), true);
  assert.deepEqual(titles(history.current), ['lecture', 'b']);
  assert.equal(history.undo(), true);
  assert.equal(history.current, first);
  assert.equal(history.undo(), false, 'nothing more to undo');
  assert.equal(history.redo(), true);
  assert.deepEqual(titles(history.current), ['lecture', 'b']);
  history.apply(deleteStep(history.current, 0).lecture);
  assert.deepEqual(history.counts, { undo: 2, redo: 0 });
  assert.equal(history.redo(), false);
  assert.equal(history.apply(history.current), false, 'the same document is no edit');
});

test('history: typing in one field joins one undo step until the field is left', () => {
  const history = createEditHistory(lectureOf('lecture'));
  for (const text of ['L', 'Lo', 'Loo', 'Look']) history.apply(setStepField(history.current, 0, 'caption', text).lecture, { group: 'caption 0' });
  history.apply(setStepField(history.current, 0, 'notes', 'n').lecture, { group: 'notes 0' });
  history.apply(setStepField(history.current, 0, 'notes', 'no').lecture, { group: 'notes 0' });
  history.endGroup();
  history.apply(setStepField(history.current, 0, 'notes', 'now').lecture, { group: 'notes 0' });
  assert.deepEqual(history.counts, { undo: 3, redo: 0 });
  history.undo();
  assert.equal(history.current.steps[0].notes, 'no');
  history.undo();
  assert.equal(history.current.steps[0].notes, '');
  assert.equal(history.current.steps[0].caption, 'Look');
  history.undo();
  assert.equal(history.current.steps[0].caption, undefined);
});

test('history keeps at most its limit of undo steps', () => {
  const history = createEditHistory(lectureOf('lecture'), { limit: 3 });
  for (const title of ['a', 'b', 'c', 'd', 'e']) history.apply(setLectureTitle(history.current, title).lecture);
  assert.deepEqual(history.counts, { undo: 3, redo: 0 });
  while (history.undo());
  assert.equal(history.current.title, 'b');
});
