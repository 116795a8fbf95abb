// The built-in tour as a lecture: its document (src/scene/tour.json) read like any other, so the page plays
// the tour and an instructor's lecture through one path.
import { TOUR_LECTURE } from '../scene/tour.js';
import { readLecture } from './format.js';
import { playSteps } from './play.js';

/** @type {import('./format.js').LectureData} */
export const BUILTIN_LECTURE = /** @type {import('./format.js').LectureData} */ (readLecture(TOUR_LECTURE, { name: 'the built-in tour' }).lecture);

/** The built-in tour's steps, ready to play. */
export const BUILTIN_STEPS = playSteps(BUILTIN_LECTURE);
