// The built-in tour as a lecture: its document (src/scene/tour.json) read like any other, so the page plays
// the tour and an instructor's lecture through one path. The document is the English original; the steps
// played read their title, notes, section and caption in the reader's language (src/scene/tour.js'
// tourText, the presets' captions), each time they are read. An instructor's lecture is played as its
// author wrote it.
import { TOUR_LECTURE, speakTour } from '../scene/tour.js';
import { PRESETS } from '../scene/presets.js';
import { readLecture } from './format.js';
import { playSteps } from './play.js';

/** @type {import('./format.js').LectureData} */
export const BUILTIN_LECTURE = /** @type {import('./format.js').LectureData} */ (readLecture(TOUR_LECTURE, { name: 'the built-in tour' }).lecture);

/** The built-in tour's steps, ready to play, in the reader's language. */
export const BUILTIN_STEPS = playSteps(BUILTIN_LECTURE).map((step) => {
  const spoken = speakTour(step, { preset: step.base, section: step.section }, ['title', 'notes', 'section']);
  Object.defineProperty(spoken, 'caption', { get: () => PRESETS[step.base].caption, enumerable: true, configurable: true });
  return spoken;
});
