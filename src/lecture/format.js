// A lecture as data: the document an instructor saves, opens, links to and presents. Steps in order, each a
// scene (a link's hash, so a step opens what its link opens, for as long as links last), a title, a caption,
// presenter notes, the panel that carries its point, and which controls the audience sees. The built-in tour
// is the first such document (src/scene/tour.json). Reading never throws and never trusts: every field is
// checked, a bad step is named by its number and field and left out while the others open, and every text
// stays text (the page writes it with textContent, never as HTML). DOM-free, so node tests read lectures as
// the page does.
//
// Versions: `version` is the document's format. A change of the format is a new version with a migration
// from the previous one's plain JSON (LECTURE_MIGRATIONS), so a lecture saved today opens the same steps
// later, as tests/golden/lectures/ checks. A step's scene carries its own link format (v= in its hash).
import { decodeHash } from '../scene/url.js';
import { schemaAt } from '../scene/state.js';
import { predictionOf } from '../practice/predictions.js';

/** What the document says it is, so a stray JSON file is told apart from a lecture. */
export const LECTURE_FORMAT = 'phong-lecture';

/** The format the page writes. */
export const LECTURE_VERSION = 1;

/**
 * What a lecture may hide or lock: the control panel's sections (src/ui/control-table.js PANEL_SECTIONS,
 * which tests/unit/lecture-format.test.js holds equal to these) and the page's panels.
 */
export const CONTROL_GROUPS = Object.freeze(['scene', 'object', 'normals', 'transform', 'camera', 'material', 'ambient', 'lights',
  'equation', 'matrices', 'stack', 'inspector']);

/** The panels a step may name as the one that carries its point. */
export const STEP_PANELS = Object.freeze(['matrices', 'stack', 'inspector']);

/** What a step may do in the tour's box before Next leaves it (src/ui/step-activity.js). */
export const STEP_ACTIVITIES = Object.freeze(['stages', 'predict']);

/**
 * The limits of a document. A lecture of a semester is a few hundred steps and a few hundred kB; more is a
 * mistake (a wrong file) that would only slow the page down.
 */
export const LECTURE_LIMITS = Object.freeze({ bytes: 1_000_000, steps: 500, title: 200, caption: 2000, notes: 20000 });

/**
 * @typedef {{hidden: string[], locked: string[]}} ControlRules keys of CONTROL_GROUPS; a group both hidden
 *   and locked is hidden
 * @typedef {import('../scene/tour.js').StepPanel} StepPanel
 * @typedef {import('../scene/tour.js').StepActivity} StepActivity
 *
 * @typedef {object} LectureStepData one step, as the document holds it
 * @property {string} scene a link's hash without '#' (src/scene/url.js), e.g. 'v=3&preset=diffuse-only'
 * @property {string} title
 * @property {string} [caption] plain text; absent, the caption of the scene's preset
 * @property {string} notes the presenter's notes, plain text ('' for none)
 * @property {string} [section] the title of the part of the lecture the step belongs to
 * @property {StepPanel} [panel] the panel that carries the step's point
 * @property {string[]} [values] state paths presentation mode shows in large type
 * @property {StepActivity} [activity]
 * @property {ControlRules} [controls] this step's rules, in place of the lecture's (whole, not merged)
 *
 * @typedef {object} LectureData
 * @property {typeof LECTURE_FORMAT} format
 * @property {number} version
 * @property {string} title
 * @property {ControlRules} controls the rules of every step that has none of its own
 * @property {LectureStepData[]} steps
 *
 * A step from one version's plain JSON to the next, with a message for what has no equivalent any more.
 * @typedef {(raw: any) => {raw: any, messages: string[]}} LectureMigration
 * @typedef {{version: number, migrations: LectureMigration[]}} LectureTable migrations[k - 1]: k to k + 1
 */

/** @type {LectureMigration[]} */
export const LECTURE_MIGRATIONS = [];

/** @type {LectureTable} */
const TABLE = { version: LECTURE_VERSION, migrations: LECTURE_MIGRATIONS };

/** @returns {ControlRules} */
const noRules = () => ({ hidden: [], locked: [] });

/**
 * A lecture with no steps yet.
 * @param {string} [title]
 * @returns {LectureData}
 */
export const emptyLecture = (title = 'My lecture') => ({ format: LECTURE_FORMAT, version: LECTURE_VERSION, title, controls: noRules(), steps: [] });

/**
 * The rules in force at a step: its own, or the lecture's.
 * @param {LectureData} lecture
 * @param {number} at the step, 0-based
 * @returns {ControlRules}
 */
export const rulesAt = (lecture, at) => lecture.steps[at]?.controls ?? lecture.controls;

/** Control characters other than tab and newline: nothing a caption means, and invisible in a field. */
// eslint-disable-next-line no-control-regex
const CONTROL_CHARACTERS = /[\u0000-\u0008\u000B-\u001F\u007F]/g;

/** A number with a thousands separator, as the messages say sizes. @param {number} n */
const count = (n) => n.toLocaleString('en-US');

/** A size in bytes, in kB or MB. @param {number} n */
export const bytesText = (n) => (n >= 1e6 ? `${(n / 1e6).toFixed(1)} MB` : `${Math.ceil(n / 1e3)} kB`);

/** @param {unknown} value @returns {value is Record<string, unknown>} */
const isRecord = (value) => typeof value === 'object' && value !== null && !Array.isArray(value);

/**
 * Reads a lecture document. Never throws: what is wrong becomes a message, a bad step is left out, a bad
 * field takes its default, and a document that is no lecture at all (not JSON, another format, a newer
 * version) gives null with the reason.
 * @param {unknown} input the file's text, or JSON already parsed
 * @param {{name?: string, table?: LectureTable}} [options] name: what the messages call the document (a
 *   file's name, a link); table: the format's version and migrations (tests make others)
 * @returns {{lecture: LectureData|null, messages: string[]}}
 */
export function readLecture(input, { name = 'the lecture', table = TABLE } = {}) {
  /** @type {string[]} */
  const messages = [];
  const say = (/** @type {string} */ text) => messages.push(`${name}: ${text}`);
  const none = (/** @type {string} */ text) => { say(text); return { lecture: null, messages }; };

  let raw = input;
  if (typeof input === 'string') {
    if (input.length > LECTURE_LIMITS.bytes) return none(`is ${bytesText(input.length)}, over the limit of ${bytesText(LECTURE_LIMITS.bytes)} for a lecture; not opened`);
    try {
      raw = JSON.parse(input);
    } catch (error) {
      return none(`is not JSON (${/** @type {Error} */ (error).message.slice(0, 120)}); not opened. A lecture is the .json file that "Save lecture" writes.`);
    }
  }
  if (!isRecord(raw) || raw.format !== LECTURE_FORMAT) {
    return none(`is not a lecture (a lecture file says "format": "${LECTURE_FORMAT}"); not opened`);
  }
  const version = raw.version;
  if (typeof version !== 'number' || !Number.isInteger(version) || version < 1) {
    return none(`"version": ${JSON.stringify(version)?.slice(0, 40)} is not a version of the lecture format (1 to ${table.version}); not opened`);
  }
  if (version > table.version) {
    return none(`was written by a newer version of this page (lecture format ${version}; this page reads formats 1 to ${table.version}); not opened. Open it in the page it was made with, or update this one.`);
  }
  for (let k = version; k < table.version; k++) {
    const migrated = table.migrations[k - 1](raw);
    raw = migrated.raw;
    messages.push(...migrated.messages.map((m) => `${name}: ${m}`));
  }
  const doc = /** @type {Record<string, unknown>} */ (raw);

  for (const key of Object.keys(doc)) {
    if (!['format', 'version', 'title', 'controls', 'steps'].includes(key)) say(`unknown field "${key.slice(0, 40)}" ignored`);
  }
  const title = text(doc.title, 'title', LECTURE_LIMITS.title, say) ?? 'A lecture';
  const controls = rules(doc.controls, 'controls', say) ?? noRules();
  if (!Array.isArray(doc.steps)) return none('has no "steps" list; not opened');
  let rawSteps = doc.steps;
  if (rawSteps.length > LECTURE_LIMITS.steps) {
    say(`has ${count(rawSteps.length)} steps, over the limit of ${LECTURE_LIMITS.steps}; opened the first ${LECTURE_LIMITS.steps}`);
    rawSteps = rawSteps.slice(0, LECTURE_LIMITS.steps);
  }
  /** @type {LectureStepData[]} */
  const steps = [];
  rawSteps.forEach((rawStep, i) => {
    const label = isRecord(rawStep) && typeof rawStep.title === 'string' ? ` ("${rawStep.title.replace(CONTROL_CHARACTERS, '').slice(0, 40)}")` : '';
    const step = readStep(rawStep, (m) => say(`step ${i + 1}${label}: ${m}`));
    if (step) steps.push(step);
  });
  if (steps.length === 0 && rawSteps.length > 0) return none('has no step that could be opened');
  return { lecture: { format: LECTURE_FORMAT, version: table.version, title, controls, steps }, messages };
}

/**
 * A text field: a string, without control characters, at most `max` characters (cut, with a message).
 * @param {unknown} value
 * @param {string} field
 * @param {number} max
 * @param {(m: string) => void} say
 * @returns {string|undefined} undefined when absent or not a string
 */
function text(value, field, max, say) {
  if (value === undefined) return undefined;
  if (typeof value !== 'string') {
    say(`${field}: not a text (${typeof value}); ignored`);
    return undefined;
  }
  const clean = value.replace(CONTROL_CHARACTERS, '');
  if (clean.length <= max) return clean;
  say(`${field}: ${count(clean.length)} characters, over the limit of ${count(max)}; cut there`);
  return clean.slice(0, max);
}

/**
 * Control rules: known groups only, each once; a group both hidden and locked is hidden.
 * @param {unknown} value
 * @param {string} field
 * @param {(m: string) => void} say
 * @returns {ControlRules|undefined}
 */
function rules(value, field, say) {
  if (value === undefined) return undefined;
  if (!isRecord(value)) {
    say(`${field}: not an object with "hidden" and "locked" lists; ignored`);
    return undefined;
  }
  /** @param {'hidden'|'locked'} kind */
  const list = (kind) => {
    const entries = value[kind] ?? [];
    if (!Array.isArray(entries)) {
      say(`${field}.${kind}: not a list; ignored`);
      return [];
    }
    /** @type {string[]} */
    const known = [];
    for (const entry of entries) {
      if (typeof entry === 'string' && CONTROL_GROUPS.includes(entry)) { if (!known.includes(entry)) known.push(entry); }
      else say(`${field}.${kind}: "${String(entry).slice(0, 40)}" is not one of the page's controls (${CONTROL_GROUPS.join(', ')}); ignored`);
    }
    return known;
  };
  for (const key of Object.keys(value)) if (key !== 'hidden' && key !== 'locked') say(`${field}: unknown field "${key.slice(0, 40)}" ignored`);
  const hidden = list('hidden');
  return { hidden, locked: list('locked').filter((key) => !hidden.includes(key)) };
}

/**
 * One step, or null when its scene cannot be opened as written (the message says why).
 * @param {unknown} raw
 * @param {(m: string) => void} say
 * @returns {LectureStepData|null}
 */
function readStep(raw, say) {
  if (!isRecord(raw)) {
    say('not an object; left out');
    return null;
  }
  if (typeof raw.scene !== 'string' || raw.scene.trim() === '') {
    say('scene: missing (a step\'s scene is a link\'s hash, such as "v=3&preset=lecture"); left out');
    return null;
  }
  const scene = raw.scene.trim().replace(/^#/, '');
  const opened = decodeHash(scene);
  if (opened.messages.length > 0) {
    say(`scene: ${opened.messages.map((m) => m.replace(/^URL: /, '').replace(/; (loaded|showed) .*$/, '')).join('; ')}; left out`);
    return null;
  }
  for (const key of Object.keys(raw)) {
    if (!['scene', 'title', 'caption', 'notes', 'section', 'panel', 'values', 'activity', 'controls'].includes(key)) say(`unknown field "${key.slice(0, 40)}" ignored`);
  }
  /** @type {LectureStepData} */
  const step = { scene, title: text(raw.title, 'title', LECTURE_LIMITS.title, say) ?? '', notes: text(raw.notes, 'notes', LECTURE_LIMITS.notes, say) ?? '' };
  if (step.title.trim() === '') {
    step.title = 'Untitled step';
    say('title: missing; called it "Untitled step"');
  }
  const caption = text(raw.caption, 'caption', LECTURE_LIMITS.caption, say);
  if (caption !== undefined) step.caption = caption;
  const section = text(raw.section, 'section', LECTURE_LIMITS.title, say);
  if (section !== undefined && section.trim() !== '') step.section = section;
  if (raw.panel !== undefined) {
    if (STEP_PANELS.includes(/** @type {string} */ (raw.panel))) step.panel = /** @type {StepPanel} */ (raw.panel);
    else say(`panel: "${String(raw.panel).slice(0, 40)}" is not a panel (${STEP_PANELS.join(', ')}); ignored`);
  }
  if (raw.values !== undefined) {
    const values = Array.isArray(raw.values) ? raw.values : [];
    const known = values.filter((path) => typeof path === 'string' && schemaAt(path.split('.')) !== undefined);
    if (!Array.isArray(raw.values) || known.length < values.length) say('values: only paths of the scene\'s state (such as "material.shininess") are shown; ignored the others');
    if (known.length > 0) step.values = known;
  }
  if (raw.activity !== undefined) {
    const activity = /** @type {string} */ (raw.activity);
    if (!STEP_ACTIVITIES.includes(activity)) say(`activity: "${String(activity).slice(0, 40)}" is not an activity (${STEP_ACTIVITIES.join(', ')}); ignored`);
    else if (activity === 'predict' && (opened.preset === null || !predictionOf(opened.preset))) say('activity: "predict" asks about a step of the built-in tour, shown as its preset has it; ignored');
    else step.activity = /** @type {StepActivity} */ (activity);
  }
  const controls = rules(raw.controls, 'controls', say);
  if (controls) step.controls = controls;
  return step;
}

/**
 * The document as the page saves it: pretty JSON, fields in a fixed order, so a saved lecture reads
 * well and diffs well in a course's repository.
 * @param {LectureData} lecture
 * @returns {string}
 */
export function writeLecture(lecture) {
  const steps = lecture.steps.map((s) => ({
    scene: s.scene,
    title: s.title,
    ...(s.caption !== undefined ? { caption: s.caption } : {}),
    notes: s.notes,
    ...(s.section !== undefined ? { section: s.section } : {}),
    ...(s.panel !== undefined ? { panel: s.panel } : {}),
    ...(s.values !== undefined ? { values: s.values } : {}),
    ...(s.activity !== undefined ? { activity: s.activity } : {}),
    ...(s.controls !== undefined ? { controls: s.controls } : {}),
  }));
  return `${JSON.stringify({ format: LECTURE_FORMAT, version: LECTURE_VERSION, title: lecture.title, controls: lecture.controls, steps }, null, 2)}\n`;
}
