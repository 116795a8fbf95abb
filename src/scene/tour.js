// The guided tour: every preset once, in the lecture's order (../shared/LECTURE.md), grouped in the
// lecture's sections. Its steps are a lecture document (src/scene/tour.json, in the format of
// src/lecture/format.js, which the page plays like any lecture); this module reads the tour's presets,
// titles and sections from it for what numbers and lists the tour: links (#step=3, src/scene/link-format.js
// keeps each format's numbering), the preset menu, Practice's way back to a step. A step is its preset, so a
// link names the step by the preset's name (#preset=diffuse-only), which survives a reordering.
import TOUR from './tour.json' with { type: 'json' };

/**
 * One step: the preset it loads, a short title, the values that matter for it (state paths that
 * presentation mode shows in large type beside the picture), and the panel that carries the step's
 * point when its caption points at one (presentation mode shows it beside the picture; the normal
 * layout opens it under the tour's box).
 * A step may also have work of its own in the tour's box (src/ui/step-activity.js), which Next and
 * Previous go through before they leave the step: 'stages' applies M one factor at a time; 'predict'
 * asks for a prediction before it shows the picture.
 * @typedef {'matrices'|'stack'|'inspector'} StepPanel
 * @typedef {'stages'|'predict'} StepActivity
 * @typedef {{preset: string, title: string, values: string[], panel?: StepPanel, activity?: StepActivity}} TourStep
 * @typedef {{title: string, steps: TourStep[]}} TourSection
 */

/** The tour's document as written (tests/unit/lecture-format.test.js reads it with readLecture, message-free). */
export const TOUR_LECTURE = TOUR;

/**
 * A step of the document as a tour step: its scene is a preset's name (`v=3&preset=<name>`).
 * @param {{scene: string, title: string, values?: string[], panel?: string, activity?: string}} s
 * @returns {TourStep}
 */
const tourStep = (s) => {
  const preset = /** @type {string} */ (new URLSearchParams(s.scene).get('preset'));
  const step = /** @type {TourStep} */ ({ preset, title: s.title, values: s.values ?? [] });
  if (s.panel) step.panel = /** @type {StepPanel} */ (s.panel);
  if (s.activity) step.activity = /** @type {StepActivity} */ (s.activity);
  return step;
};

/** @type {TourSection[]} the steps, in runs of one section each */
export const TOUR_SECTIONS = TOUR.steps.reduce((/** @type {TourSection[]} */ sections, s) => {
  const last = sections.at(-1);
  if (last && last.title === s.section) last.steps.push(tourStep(s));
  else sections.push({ title: s.section ?? '', steps: [tourStep(s)] });
  return sections;
}, []);

/** Every step in order. */
export const STEPS = TOUR_SECTIONS.flatMap((section) => section.steps);

/** The one line under the first step that says how to use the page, with a keyboard and a mouse. */
export const HINT = 'Step through the lecture with Next (→ or Page Down); drag the sliders; click the picture to inspect a pixel; P presents.';

/** The same on a touch screen, where there are no keys to press: taps, drags and pinches. */
export const TOUCH_HINT = 'Step through the lecture with Next; drag the sliders; tap the picture to inspect a pixel, drag on it to turn the view, pinch to zoom; Present shows the picture large.';

/** Where the hint speaks of touch: a coarse pointer (a finger) or a phone-narrow screen. */
export const TOUCH_MEDIA = '(pointer: coarse), (max-width: 600px)';

/**
 * The hint for the device the page is on.
 * @param {boolean} touch whether TOUCH_MEDIA matches
 */
export const hintFor = (touch) => (touch ? TOUCH_HINT : HINT);

/**
 * The index (0-based) of the step that shows a preset, or -1.
 * @param {string|null} preset
 */
export const stepOf = (preset) => STEPS.findIndex((s) => s.preset === preset);
