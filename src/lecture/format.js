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
import { formatNumber, t } from '../i18n/i18n.js';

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
export const emptyLecture = (title = t('lecture-default-title')) => ({ format: LECTURE_FORMAT, version: LECTURE_VERSION, title, controls: noRules(), steps: [] });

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

/** A size in bytes, in kB or MB, in the reader's locale. @param {number} n */
export const bytesText = (n) => (n >= 1e6 ? t('lecture-size-mb', { size: formatNumber(n / 1e6, 1) }) : t('lecture-size-kb', { size: Math.ceil(n / 1e3) }));

/** @param {unknown} value @returns {value is Record<string, unknown>} */
const isRecord = (value) => typeof value === 'object' && value !== null && !Array.isArray(value);

/**
 * Reads a lecture document. Never throws: what is wrong becomes a message, a bad step is left out, a bad
 * field takes its default, and a document that is no lecture at all (not JSON, another format, a newer
 * version) gives null with the reason.
 * @param {unknown} input the file's text, or JSON already parsed
 * @param {{name?: string, table?: LectureTable}} [options] name: what the messages call the document (a
 *   file's name, a link), in the reader's language; table: the format's version and migrations (tests make others)
 * @returns {{lecture: LectureData|null, messages: string[]}}
 */
export function readLecture(input, { name = t('lecture-name-default'), table = TABLE } = {}) {
  /** @type {string[]} */
  const messages = [];
  const say = (/** @type {string} */ message) => messages.push(t('lecture-read-about', { name, message }));
  /** @param {string} id @param {import('../i18n/i18n.js').Args} [args] */
  const none = (id, args) => { say(t(id, args)); return { lecture: null, messages }; };

  let raw = input;
  if (typeof input === 'string') {
    if (input.length > LECTURE_LIMITS.bytes) return none('lecture-read-too-big', { size: bytesText(input.length), limit: bytesText(LECTURE_LIMITS.bytes) });
    try {
      raw = JSON.parse(input);
    } catch (error) {
      return none('lecture-read-not-json', { error: /** @type {Error} */ (error).message.slice(0, 120) });
    }
  }
  if (!isRecord(raw) || raw.format !== LECTURE_FORMAT) {
    return none('lecture-read-not-lecture', { format: LECTURE_FORMAT });
  }
  const version = raw.version;
  if (typeof version !== 'number' || !Number.isInteger(version) || version < 1) {
    return none('lecture-read-bad-version', { version: String(JSON.stringify(version)?.slice(0, 40)), newest: String(table.version) });
  }
  if (version > table.version) {
    return none('lecture-read-newer', { version: String(version), newest: String(table.version) });
  }
  for (let k = version; k < table.version; k++) {
    const migrated = table.migrations[k - 1](raw);
    raw = migrated.raw;
    for (const message of migrated.messages) say(message);
  }
  const doc = /** @type {Record<string, unknown>} */ (raw);

  for (const key of Object.keys(doc)) {
    if (!['format', 'version', 'title', 'controls', 'steps'].includes(key)) say(t('lecture-read-unknown-field', { field: key.slice(0, 40) }));
  }
  const title = text(doc.title, 'title', LECTURE_LIMITS.title, say) ?? t('lecture-untitled');
  const controls = rules(doc.controls, 'controls', say) ?? noRules();
  if (!Array.isArray(doc.steps)) return none('lecture-read-no-steps');
  let rawSteps = doc.steps;
  if (rawSteps.length > LECTURE_LIMITS.steps) {
    say(t('lecture-read-too-many-steps', { count: rawSteps.length, limit: String(LECTURE_LIMITS.steps) }));
    rawSteps = rawSteps.slice(0, LECTURE_LIMITS.steps);
  }
  /** @type {LectureStepData[]} */
  const steps = [];
  rawSteps.forEach((rawStep, i) => {
    // A bad step is named by its number and, when it has one, its title (the author's words, as written).
    const title = isRecord(rawStep) && typeof rawStep.title === 'string' ? rawStep.title.replace(CONTROL_CHARACTERS, '').slice(0, 40) : null;
    const step = readStep(rawStep, (message) => say(title === null
      ? t('lecture-read-step-untitled', { number: i + 1, message })
      : t('lecture-read-step', { number: i + 1, title, message })));
    if (step) steps.push(step);
  });
  if (steps.length === 0 && rawSteps.length > 0) return none('lecture-read-no-step-opened');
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
    say(t('lecture-read-not-text', { field, kind: typeof value }));
    return undefined;
  }
  const clean = value.replace(CONTROL_CHARACTERS, '');
  if (clean.length <= max) return clean;
  say(t('lecture-read-text-too-long', { field, length: clean.length, max }));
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
    say(t('lecture-read-rules-not-object', { field }));
    return undefined;
  }
  /** @param {'hidden'|'locked'} kind */
  const list = (kind) => {
    const entries = value[kind] ?? [];
    if (!Array.isArray(entries)) {
      say(t('lecture-read-rules-not-list', { field: `${field}.${kind}` }));
      return [];
    }
    /** @type {string[]} */
    const known = [];
    for (const entry of entries) {
      if (typeof entry === 'string' && CONTROL_GROUPS.includes(entry)) { if (!known.includes(entry)) known.push(entry); }
      else say(t('lecture-read-rules-unknown-group', { field: `${field}.${kind}`, group: String(entry).slice(0, 40), groups: CONTROL_GROUPS.join(', ') }));
    }
    return known;
  };
  for (const key of Object.keys(value)) if (key !== 'hidden' && key !== 'locked') say(t('lecture-read-unknown-subfield', { field, key: key.slice(0, 40) }));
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
    say(t('lecture-read-step-not-object'));
    return null;
  }
  if (typeof raw.scene !== 'string' || raw.scene.trim() === '') {
    say(t('lecture-read-scene-missing'));
    return null;
  }
  const scene = raw.scene.trim().replace(/^#/, '');
  // Each problem alone: the step is left out, not opened as a link would be (at step 1, say).
  const opened = decodeHash(scene, undefined, { problems: true });
  if (opened.messages.length > 0) {
    say(t('lecture-read-scene-bad', { reason: opened.messages.map((m) => m.replace(/^URL: /, '')).join('; ') }));
    return null;
  }
  for (const key of Object.keys(raw)) {
    if (!['scene', 'title', 'caption', 'notes', 'section', 'panel', 'values', 'activity', 'controls'].includes(key)) say(t('lecture-read-unknown-field', { field: key.slice(0, 40) }));
  }
  /** @type {LectureStepData} */
  const step = { scene, title: text(raw.title, 'title', LECTURE_LIMITS.title, say) ?? '', notes: text(raw.notes, 'notes', LECTURE_LIMITS.notes, say) ?? '' };
  if (step.title.trim() === '') {
    step.title = t('lecture-untitled-step');
    say(t('lecture-read-title-missing', { title: step.title }));
  }
  const caption = text(raw.caption, 'caption', LECTURE_LIMITS.caption, say);
  if (caption !== undefined) step.caption = caption;
  const section = text(raw.section, 'section', LECTURE_LIMITS.title, say);
  if (section !== undefined && section.trim() !== '') step.section = section;
  if (raw.panel !== undefined) {
    if (STEP_PANELS.includes(/** @type {string} */ (raw.panel))) step.panel = /** @type {StepPanel} */ (raw.panel);
    else say(t('lecture-read-bad-panel', { panel: String(raw.panel).slice(0, 40), panels: STEP_PANELS.join(', ') }));
  }
  if (raw.values !== undefined) {
    const values = Array.isArray(raw.values) ? raw.values : [];
    const known = values.filter((path) => typeof path === 'string' && schemaAt(path.split('.')) !== undefined);
    if (!Array.isArray(raw.values) || known.length < values.length) say(t('lecture-read-bad-values'));
    if (known.length > 0) step.values = known;
  }
  if (raw.activity !== undefined) {
    const activity = /** @type {string} */ (raw.activity);
    if (!STEP_ACTIVITIES.includes(activity)) say(t('lecture-read-bad-activity', { activity: String(activity).slice(0, 40), activities: STEP_ACTIVITIES.join(', ') }));
    else if (activity === 'predict' && (opened.preset === null || !predictionOf(opened.preset))) say(t('lecture-read-predict-unknown'));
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
