// A lecture as the tour plays it: each step's scene opened once (its state, the preset it was made from,
// and that preset's name when the scene is the preset itself), its caption resolved, and which step a scene
// on the page belongs to. DOM-free: the tour's box (src/ui/tour.js), the step's status (src/ui/step-status.js)
// and node tests read the same steps.
import { PRESETS } from '../scene/presets.js';
import { decodeHash } from '../scene/url.js';
import { diffState } from '../scene/state.js';

/**
 * @typedef {import('./format.js').LectureData} LectureData
 * @typedef {import('./format.js').LectureStepData} LectureStepData
 * @typedef {import('../scene/state.js').State} State
 *
 * @typedef {object} PlayStepFields
 * @property {State} state the step's scene
 * @property {string} base the preset the scene was made from
 * @property {string|null} preset the preset's name when the scene is that preset as it is (its caption's
 *   actions and its play belong to the step), else null
 * @property {string} caption the step's caption, or its preset's when it has none
 * @property {number} index the step's place in the lecture, 0-based
 * @typedef {LectureStepData & PlayStepFields} PlayStep
 */

/**
 * The lecture's steps, ready to play. Each scene was checked when the lecture was read
 * (src/lecture/format.js), so it opens without a message.
 * @param {LectureData} lecture
 * @returns {PlayStep[]}
 */
export function playSteps(lecture) {
  return lecture.steps.map((step, index) => {
    const { state, preset, base } = decodeHash(step.scene);
    return { ...step, state, base, preset, caption: step.caption ?? PRESETS[base].caption, index };
  });
}

/** @param {State} a @param {State} b whether they are the same scene */
const same = (a, b) => Object.keys(diffState(a, b)).length === 0;

/**
 * Whether the page's scene is the step as it is.
 * @param {PlayStep} step
 * @param {State} state
 * @param {string|null} preset the preset shown unchanged (the app's), or null
 */
const isStep = (step, state, preset) => (step.preset !== null ? step.preset === preset : same(step.state, state));

/**
 * The step a scene belongs to: the current step while the scene is it, or was made from its preset (an edit
 * of the step); else the first step that is the scene; else the first made from the scene's preset; else the
 * current step (a scene from elsewhere, such as a preset this lecture does not show).
 * @param {PlayStep[]} steps
 * @param {{state: State, preset: string|null, base: string}} scene the app's
 * @param {number} current the step shown so far, or -1
 * @returns {number} 0-based; 0 for a lecture with no steps
 */
export function findStep(steps, { state, preset, base }, current) {
  const here = steps[current];
  if (here && here.base === base && isStep(here, state, preset)) return current;
  const exact = steps.findIndex((step) => step.base === base && isStep(step, state, preset));
  if (exact >= 0) return exact;
  if (here && here.base === base) return current;
  const made = steps.findIndex((step) => step.base === base);
  if (made >= 0) return made;
  return Math.max(0, Math.min(current, steps.length - 1));
}
