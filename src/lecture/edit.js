// The edits an instructor makes to a lecture, as pure functions from a document to a new one, and the
// editor's history of them (undo and redo). Every result goes through readLecture's own checks, so the
// editor can never hold a document the page would refuse to open: an edit that would break a limit is
// refused with the reason, a text over its limit is cut as reading it would cut it. DOM-free, so node
// tests drive every edit as the page's editor makes it (src/ui/lecture-editor.js).
import { createUndo } from '../core/undo.js';
import { LECTURE_LIMITS, STEP_PANELS, readLecture, writeLecture } from './format.js';
import { t } from '../i18n/i18n.js';

/**
 * A message about the lecture being edited, in the reader's language.
 * @param {string} id @param {import('../i18n/i18n.js').Args} [args]
 */
const about = (id, args) => t('lecture-read-about', { name: t('lecture-name-edit'), message: t(id, args) });

/**
 * @typedef {import('./format.js').LectureData} LectureData
 * @typedef {import('./format.js').LectureStepData} LectureStepData
 * @typedef {import('./format.js').ControlRules} ControlRules
 * @typedef {{lecture: LectureData, messages: string[]}} Edited the new document (the old one when the edit
 *   was refused) and what was changed or refused, in words
 * @typedef {'title'|'caption'|'notes'|'section'|'panel'|'scene'} StepField the fields the editor edits in place
 */

/** The fields of a step that are plain text, and what the messages call them. */
export const STEP_FIELDS = Object.freeze(['title', 'caption', 'notes', 'section', 'panel', 'scene']);

/**
 * The document after an edit, as the page would read it back; the old one, with the reason, if reading it
 * would leave out a step or refuse it whole (an edit must never lose a step).
 * @param {LectureData} before
 * @param {LectureData} after
 * @param {string} [refused] the message's id that says what a refused edit leaves as it was
 * @returns {Edited}
 */
function checked(before, after, refused = 'lecture-edit-not-made') {
  const text = writeLecture(after);
  if (text.length > LECTURE_LIMITS.bytes) {
    return { lecture: before, messages: [about('lecture-edit-too-big', { max: LECTURE_LIMITS.bytes })] };
  }
  const read = readLecture(text, { name: t('lecture-name-edit') });
  if (!read.lecture || read.lecture.steps.length !== after.steps.length) {
    return { lecture: before, messages: [...read.messages, about(refused)] };
  }
  return { lecture: read.lecture, messages: read.messages };
}

/** @param {LectureData} lecture @param {number} i @returns {string[]} a message when i is no step */
const noStep = (lecture, i) => (Number.isInteger(i) && i >= 0 && i < lecture.steps.length ? [] : [about('lecture-edit-no-step', { number: i + 1 })]);

/**
 * Adds a step at a place.
 * @param {LectureData} lecture
 * @param {LectureStepData} step
 * @param {number} at its place, 0-based (clamped to the lecture: at its end when past it)
 * @returns {Edited}
 */
export function addStep(lecture, step, at = lecture.steps.length) {
  if (lecture.steps.length >= LECTURE_LIMITS.steps) {
    return { lecture, messages: [about('lecture-edit-too-many', { max: String(LECTURE_LIMITS.steps) })] };
  }
  const place = Math.max(0, Math.min(lecture.steps.length, Math.trunc(at) || 0));
  const steps = lecture.steps.slice();
  steps.splice(place, 0, step);
  return checked(lecture, { ...lecture, steps });
}

/**
 * A new step that shows a scene.
 * @param {string} scene a link's hash (with or without '#')
 * @param {{title?: string, caption?: string, notes?: string, section?: string}} [texts]
 * @returns {LectureStepData}
 */
export function sceneStep(scene, { title = t('lecture-new-step'), caption, notes = '', section } = {}) {
  /** @type {LectureStepData} */
  const step = { scene: scene.replace(/^#/, ''), title, notes };
  if (caption !== undefined) step.caption = caption;
  if (section !== undefined && section !== '') step.section = section;
  return step;
}

/**
 * A copy of step i, right after it.
 * @param {LectureData} lecture
 * @param {number} i
 * @returns {Edited}
 */
export function duplicateStep(lecture, i) {
  const missing = noStep(lecture, i);
  if (missing.length) return { lecture, messages: missing };
  return addStep(lecture, structuredClone(lecture.steps[i]), i + 1);
}

/**
 * Removes step i.
 * @param {LectureData} lecture
 * @param {number} i
 * @returns {Edited}
 */
export function deleteStep(lecture, i) {
  const missing = noStep(lecture, i);
  if (missing.length) return { lecture, messages: missing };
  return checked(lecture, { ...lecture, steps: lecture.steps.filter((_, k) => k !== i) });
}

/**
 * Moves step `from` to place `to` (both 0-based; `to` is its place afterwards, clamped to the lecture).
 * @param {LectureData} lecture
 * @param {number} from
 * @param {number} to
 * @returns {Edited}
 */
export function moveStep(lecture, from, to) {
  const missing = noStep(lecture, from);
  if (missing.length) return { lecture, messages: missing };
  const place = Math.max(0, Math.min(lecture.steps.length - 1, Math.trunc(to) || 0));
  if (place === from) return { lecture, messages: [] };
  const steps = lecture.steps.slice();
  const [step] = steps.splice(from, 1);
  steps.splice(place, 0, step);
  return checked(lecture, { ...lecture, steps });
}

/**
 * Sets one field of step i. An empty caption, section or panel removes the field (the caption is then
 * the preset's own); a scene the page cannot open is refused with the reason.
 * @param {LectureData} lecture
 * @param {number} i
 * @param {StepField} field
 * @param {string} value
 * @returns {Edited}
 */
export function setStepField(lecture, i, field, value) {
  const missing = noStep(lecture, i);
  if (missing.length) return { lecture, messages: missing };
  if (!STEP_FIELDS.includes(field)) return { lecture, messages: [about('lecture-edit-no-field', { field: String(field).slice(0, 40) })] };
  if (typeof value !== 'string') return { lecture, messages: [about('lecture-edit-not-text', { number: i + 1, field })] };
  if (field === 'panel' && value !== '' && !STEP_PANELS.includes(value)) {
    return { lecture, messages: [about('lecture-edit-bad-panel', { number: i + 1, panel: value.slice(0, 40), panels: STEP_PANELS.join(', ') })] };
  }
  const step = { ...lecture.steps[i] };
  const optional = field === 'caption' || field === 'section' || field === 'panel';
  if (optional && value === '') delete step[field];
  else /** @type {Record<string, unknown>} */ (step)[field] = field === 'scene' ? value.replace(/^#/, '') : value;
  const steps = lecture.steps.slice();
  steps[i] = step;
  // A scene the page cannot open is refused, and the step keeps the one it had.
  return checked(lecture, { ...lecture, steps }, field === 'scene' ? 'lecture-edit-keeps-scene' : undefined);
}

/**
 * Sets the lecture's title.
 * @param {LectureData} lecture
 * @param {string} title
 * @returns {Edited}
 */
export function setLectureTitle(lecture, title) {
  if (typeof title !== 'string') return { lecture, messages: [about('lecture-edit-title-not-text')] };
  return checked(lecture, { ...lecture, title });
}

/**
 * Sets the rules of the lecture (i null) or of step i (which then no longer follows the lecture's).
 * Unknown groups are left out with a message, and a group both hidden and locked is hidden, as reading does.
 * @param {LectureData} lecture
 * @param {number|null} i
 * @param {ControlRules} rules
 * @returns {Edited}
 */
export function setRules(lecture, i, rules) {
  const copy = { hidden: [...rules.hidden], locked: [...rules.locked] };
  if (i === null) return checked(lecture, { ...lecture, controls: copy });
  const missing = noStep(lecture, i);
  if (missing.length) return { lecture, messages: missing };
  const steps = lecture.steps.slice();
  steps[i] = { ...steps[i], controls: copy };
  return checked(lecture, { ...lecture, steps });
}

/**
 * One group's rule, in the lecture or in step i: shown, hidden or locked. A step that had no rules of its
 * own starts from the lecture's.
 * @param {LectureData} lecture
 * @param {number|null} i
 * @param {string} group a key of CONTROL_GROUPS
 * @param {'shown'|'hidden'|'locked'} rule
 * @returns {Edited}
 */
export function setRule(lecture, i, group, rule) {
  const now = i === null ? lecture.controls : (lecture.steps[i]?.controls ?? lecture.controls);
  const hidden = now.hidden.filter((g) => g !== group);
  const locked = now.locked.filter((g) => g !== group);
  if (rule === 'hidden') hidden.push(group);
  else if (rule === 'locked') locked.push(group);
  return setRules(lecture, i, { hidden, locked });
}

/**
 * Step i follows the lecture's rules again.
 * @param {LectureData} lecture
 * @param {number} i
 * @returns {Edited}
 */
export function clearStepRules(lecture, i) {
  const missing = noStep(lecture, i);
  if (missing.length) return { lecture, messages: missing };
  const step = { ...lecture.steps[i] };
  delete step.controls;
  const steps = lecture.steps.slice();
  steps[i] = step;
  return checked(lecture, { ...lecture, steps });
}

/** How many edits Undo can go back. */
export const EDIT_HISTORY_LIMIT = 200;

/**
 * The editor's history: each edit one undo step, except edits of one group (the typing in one field),
 * which join one step until the group ends (the field is left).
 * @param {LectureData} initial
 * @param {{limit?: number}} [options]
 */
export function createEditHistory(initial, { limit = EDIT_HISTORY_LIMIT } = {}) {
  let current = initial;
  /** @type {ReturnType<typeof createUndo<LectureData>>} */
  const steps = createUndo(limit);
  /** @param {LectureData|null} to @returns {boolean} */
  const go = (to) => {
    steps.endGroup();
    if (!to) return false;
    current = to;
    return true;
  };
  return {
    /** @returns {LectureData} the document now */
    get current() { return current; },
    /** @returns {{undo: number, redo: number}} how many steps there are to undo and to redo */
    get counts() { return steps.counts; },
    /**
     * Makes `next` the document: a new undo step, or part of the open one when `group` is the open group's.
     * @param {LectureData} next
     * @param {{group?: string|null}} [options]
     * @returns {boolean} whether anything changed
     */
    apply(next, { group = null } = {}) {
      if (next === current) return false;
      steps.record(current, group);
      current = next;
      return true;
    },
    /** The open group ends: the next edit is a new undo step. */
    endGroup: () => steps.endGroup(),
    /** @returns {boolean} whether there was an edit to undo */
    undo: () => go(steps.undo(current)),
    /** @returns {boolean} whether there was an edit to redo */
    redo: () => go(steps.redo(current)),
  };
}
