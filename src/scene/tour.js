// The guided tour: every preset once, in the lecture's order (../shared/LECTURE.md), grouped in the
// lecture's sections. Its steps are a lecture document (src/scene/tour.json, in the format of
// src/lecture/format.js, which the page plays like any lecture); this module reads the tour's presets,
// titles and sections from it for what numbers and lists the tour: links (#step=3, src/scene/link-format.js
// keeps each format's numbering), the preset menu, Practice's way back to a step. A step is its preset, so a
// link names the step by the preset's name (#preset=diffuse-only), which survives a reordering.
// The built-in tour speaks the reader's language: its document stays the English original (the golden
// lecture), and each step's title, notes and section are messages (src/locales/<language>/tour.ftl) named
// by the step's preset, read when they are shown (tourText), never when this module is imported.
import TOUR from './tour.json' with { type: 'json' };
import { t } from '../i18n/i18n.js';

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
 * A section's title as an id's part: 'The lighting equation' → 'the-lighting-equation'.
 * @param {string} title the document's (English) section title
 */
export const sectionSlug = (title) => title.toLowerCase().replace(/[^a-z0-9]+/g, '-').replace(/^-|-$/g, '');

/**
 * A built-in step's text in the reader's language: the one place the tour's words are picked.
 * @param {{preset: string, section?: string}} step the document's step, by its preset (and section's title)
 * @param {'title'|'notes'|'section'} field
 * @returns {string}
 */
export function tourText(step, field) {
  if (field === 'section') return step.section ? t(`tour-section-${sectionSlug(step.section)}`) : '';
  return t(`tour-${step.preset}-${field}`);
}

/**
 * Makes an object's text fields read the reader's language each time they are read (getters over
 * tourText), so code that reads `step.title` shows the message without knowing of it.
 * @template {object} T
 * @param {T} target
 * @param {{preset: string, section?: string}} step
 * @param {('title'|'notes'|'section')[]} fields
 * @returns {T}
 */
export function speakTour(target, step, fields) {
  for (const field of fields) {
    Object.defineProperty(target, field, { get: () => tourText(step, field), enumerable: true, configurable: true });
  }
  return target;
}

/**
 * A step of the document as a tour step: its scene is a preset's name (`v=3&preset=<name>`).
 * @param {{scene: string, title: string, values?: string[], panel?: string, activity?: string}} s
 * @returns {TourStep}
 */
const tourStep = (s) => {
  const preset = /** @type {string} */ (new URLSearchParams(s.scene).get('preset'));
  const step = /** @type {TourStep} */ (speakTour({ preset, title: '', values: s.values ?? [] }, { preset }, ['title']));
  if (s.panel) step.panel = /** @type {StepPanel} */ (s.panel);
  if (s.activity) step.activity = /** @type {StepActivity} */ (s.activity);
  return step;
};

/**
 * A section of the tour: its title read in the reader's language.
 * @param {string} source the document's (English) section title
 * @returns {TourSection}
 */
const tourSection = (source) => {
  const section = /** @type {TourSection} */ ({ title: '', steps: [] });
  Object.defineProperty(section, 'title', { get: () => tourText({ preset: '', section: source }, 'section'), enumerable: true });
  return section;
};

/** @type {TourSection[]} the steps, in runs of one section each */
export const TOUR_SECTIONS = [];
let sectionSource = /** @type {string|null} */ (null);
for (const s of TOUR.steps) {
  if (sectionSource !== (s.section ?? '') || TOUR_SECTIONS.length === 0) TOUR_SECTIONS.push(tourSection(sectionSource = s.section ?? ''));
  /** @type {TourSection} */ (TOUR_SECTIONS.at(-1)).steps.push(tourStep(s));
}

/** Every step in order. */
export const STEPS = TOUR_SECTIONS.flatMap((section) => section.steps);

/** The one line under the first step that says how to use the page, with a keyboard and a mouse. */
export const HINT = () => t('tour-hint');

/** The same on a touch screen, where there are no keys to press: taps, drags and pinches. */
export const TOUCH_HINT = () => t('tour-hint-touch');

/** Where the hint speaks of touch: a coarse pointer (a finger) or a phone-narrow screen. */
export const TOUCH_MEDIA = '(pointer: coarse), (max-width: 600px)';

/**
 * The hint for the device the page is on.
 * @param {boolean} touch whether TOUCH_MEDIA matches
 */
export const hintFor = (touch) => (touch ? TOUCH_HINT() : HINT());

/**
 * The index (0-based) of the step that shows a preset, or -1.
 * @param {string|null} preset
 */
export const stepOf = (preset) => STEPS.findIndex((s) => s.preset === preset);
