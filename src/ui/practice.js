// The Practice view: exercises drawn from the lecture, generated from a seed and checked by the page
// (src/practice/: the kinds, the parser, the score). One kind at a time, as tabs; the exercise's
// link (#practice=<kind>&seed=<n>) is in the address bar, so an instructor can hand one to a class.
// Everything is local: the score stays in this browser's session storage.
import { copyLink, h, needed, setHidden } from './dom.js';
import { blockNode, createPictureQueue, lectureText } from './practice-blocks.js';
import { createAnswerForm } from './practice-forms.js';
import { PRACTICE_STEPS, practiceHash, readPracticeHash } from '../practice/link.js';
import { STEPS } from '../scene/tour.js';
import { freshSeed } from '../practice/random.js';
import { exerciseId, readScore, recordCheck, recordShown, scoreText, summary } from '../practice/score.js';
import { t } from '../i18n/i18n.js';

/**
 * @typedef {import('../practice/exercise.js').ExerciseKind} ExerciseKind
 * @typedef {import('../practice/exercise.js').Exercise} Exercise
 * @typedef {import('../practice/exercise.js').Answer} Answer
 * @typedef {import('../practice/exercise.js').Verdict} Verdict
 */

const SCORE_KEY = 'phong-practice-score';

/**
 * @param {HTMLElement} root the view's (empty) element
 * @param {object} options
 * @param {ExerciseKind[]} options.kinds
 * @param {(hash: string) => void} options.writeHash replaces the URL's hash (with the '#')
 * @param {Pick<Storage, 'getItem'|'setItem'>|null} options.storage where the score is kept (sessionStorage)
 * @param {() => string} options.link the address to copy
 */
export function createPractice(root, { kinds, writeHash, storage, link }) {
  const ids = kinds.map((k) => k.id);
  const pictures = createPictureQueue();
  let score = readScore(safely(() => storage?.getItem(SCORE_KEY)) ?? null);
  /** @type {ExerciseKind} */
  let kind = kinds[0];
  /** @type {Exercise|null} */
  let exercise = null;
  let hints = 0;
  let finished = false;
  /** @type {ReturnType<typeof createAnswerForm>|null} */
  let form = null;

  const tabs = kinds.map((k) => h('button', {
    type: 'button', role: 'tab', id: `practice-tab-${k.id}`, 'aria-controls': 'practice-exercise',
    onclick: () => { if (k !== kind) show(k.id, freshSeed()); },
  }, k.title));
  const tablist = h('div', { class: 'practice-kinds', role: 'tablist', 'aria-label': t('practice-kinds') }, ...tabs);
  // Tabs as the ARIA pattern has them: one tab stop; the arrow keys, Home and End move between kinds.
  tablist.addEventListener('keydown', (event) => {
    const at = tabs.indexOf(/** @type {HTMLButtonElement} */ (event.target));
    const to = { ArrowRight: at + 1, ArrowLeft: at - 1, Home: 0, End: tabs.length - 1 }[event.key];
    if (at < 0 || to === undefined) return;
    event.preventDefault();
    const next = tabs[(to + tabs.length) % tabs.length];
    next.focus();
    next.click();
    next.focus();
  });
  const messages = h('ul', { class: 'messages', role: 'status', 'aria-live': 'polite', hidden: true });
  const panel = h('section', { id: 'practice-exercise', class: 'practice-exercise', role: 'tabpanel' });
  const scoreLine = h('p', { class: 'practice-score', 'aria-live': 'polite' });
  root.append(
    h('div', { class: 'practice-head' },
      h('h2', { id: 'practice-title' }, t('practice-heading')),
      h('p', { class: 'hint' }, t('practice-intro'))),
    tablist, messages, panel, scoreLine);

  const saveScore = (/** @type {typeof score} */ next) => {
    score = next;
    safely(() => storage?.setItem(SCORE_KEY, JSON.stringify(score)));
    scoreLine.textContent = scoreText(summary(score));
  };
  scoreLine.textContent = scoreText(summary(score));

  /**
   * Shows the exercise of kind `id` drawn from `seed`.
   * @param {string} id
   * @param {number} seed
   * @param {string[]} [notes] what the link said that could not be used
   */
  function show(id, seed, notes = []) {
    kind = kinds.find((k) => k.id === id) ?? kinds[0];
    exercise = kind.generate(seed);
    hints = 0;
    finished = false;
    writeHash(practiceHash(kind.id, seed));
    messages.replaceChildren(...notes.map((m) => h('li', {}, m)));
    setHidden(messages, notes.length === 0);
    tabs.forEach((tab, i) => {
      const on = kinds[i] === kind;
      tab.setAttribute('aria-selected', String(on));
      tab.tabIndex = on ? 0 : -1;
    });
    panel.setAttribute('aria-labelledby', `practice-tab-${kind.id}`);
    render();
  }

  const heading = () => /** @type {HTMLElement|null} */ (panel.querySelector('h3'));
  /**
   * @typedef {{hintButton: HTMLButtonElement, showButton: HTMLButtonElement, feedback: HTMLElement,
   *   hintList: HTMLElement, solution: HTMLElement}} Parts
   */
  /** @type {Parts|null} the parts of the exercise that change after it is drawn (what was typed is never redrawn) */
  let parts = null;
  /** The drawn exercise's parts: everything below but render() runs once an exercise is drawn. */
  const drawn = () => needed(parts, 'the exercise\'s parts (drawn by render())');

  const hintLabel = (/** @type {Exercise} */ current) => (hints >= current.hints.length ? t('practice-hints-none') : t('practice-hint-button', { count: current.hints.length - hints }));

  function render() {
    const current = /** @type {Exercise} */ (exercise);
    const copied = h('span', { class: 'hint', 'aria-live': 'polite' });
    const hintButton = h('button', { type: 'button', class: 'practice-hint', onclick: () => showHint() }, hintLabel(current));
    const showButton = h('button', { type: 'button', class: 'practice-show', onclick: () => showAnswer() }, t('practice-show'));
    form = createAnswerForm(current.form, { submit: answer, pictures, id: `practice-${current.kind}`, buttons: [hintButton, showButton] });
    parts = {
      hintButton, showButton,
      feedback: h('div', { class: 'practice-feedback', role: 'status', 'aria-live': 'polite' }),
      hintList: h('ol', { class: 'practice-hints', 'aria-label': t('practice-hints') }),
      solution: h('section', { class: 'practice-solution', 'aria-label': t('practice-solution'), hidden: true }),
    };
    panel.replaceChildren(
      h('h3', { tabIndex: -1 }, current.title),
      h('p', { class: 'practice-meta' }, `${t('practice-practises', { practises: current.practises })} `,
        h('span', { class: 'practice-seed' }, `${t('practice-seed', { seed: String(current.seed) })} `),
        h('button', { type: 'button', onclick: () => show(kind.id, freshSeed()) }, t('practice-new')), ' ',
        h('button', { type: 'button', onclick: () => copyLink(link(), copied) }, t('practice-copy-link')), ' ', copied, ...backLink(current.kind)),
      h('div', { class: 'practice-prompt' }, ...current.prompt.map((block) => blockNode(block, pictures))),
      form.node, parts.feedback, parts.hintList, parts.solution);
  }

  /** The solution under the exercise (with the reader's point on a picture, for the highlight). */
  function finish() {
    const current = /** @type {Exercise} */ (exercise);
    finished = true;
    const { solution, showButton } = drawn();
    const answerForm = needed(form, 'the exercise\'s answer form');
    solution.replaceChildren(h('h4', { tabIndex: -1 }, t('practice-solution')),
      ...current.solution.map((block) => blockNode(block, pictures, answerForm.marks())));
    setHidden(solution, false);
    showButton.disabled = true;
  }

  /** The answer without a right answer first: the exercise counts as tried, not right. */
  function showAnswer() {
    if (finished) return;
    const current = /** @type {Exercise} */ (exercise);
    saveScore(recordShown(score, exerciseId(current.kind, current.seed)));
    finish();
    /** @type {HTMLElement} */ (drawn().solution.firstChild).focus();
  }

  /** The next hint, read out: the focus goes to it (the list is not a live region, so it is not read twice). */
  function showHint() {
    const current = /** @type {Exercise} */ (exercise);
    if (hints >= current.hints.length) return;
    hints += 1;
    const item = h('li', { tabIndex: -1 }, lectureText(current.hints[hints - 1]));
    const { hintList, hintButton } = drawn();
    hintList.append(item);
    hintButton.textContent = hintLabel(current);
    hintButton.disabled = hints >= current.hints.length;
    item.focus();
  }

  /** @param {Answer} given */
  function answer(given) {
    const current = /** @type {Exercise} */ (exercise);
    /** @type {Verdict} */
    let verdict;
    try {
      verdict = kind.check(current, given);
    } catch (error) {
      // The kinds never throw (their tests say so); if one did, the student still gets words, not a stack.
      verdict = { right: false, message: t('practice-check-failed'), errors: [String(/** @type {{message?: unknown}|null} */ (error)?.message ?? error)] };
    }
    if (!verdict.errors?.length) saveScore(recordCheck(score, exerciseId(current.kind, current.seed), verdict.right));
    const outcome = verdict.errors?.length ? 'unread' : verdict.right ? 'right' : 'wrong';
    const { feedback } = drawn();
    feedback.className = `practice-feedback ${outcome}`;
    feedback.replaceChildren(...verdictNodes(verdict));
    // The focus stays where it was (a cell, Check): the feedback is a live region and is read out.
    if (verdict.right && !finished) finish();
  }

  return {
    /**
     * Opens the view at a practice link.
     * @param {string} hash
     */
    open(hash) {
      const { kind: id, seed, messages: notes } = readPracticeHash(hash, ids);
      setHidden(root, false);
      if (exercise && seed !== null && id === exercise.kind && seed === exercise.seed && notes.length === 0) return;
      show(id, seed ?? freshSeed(), notes);
    },
    close() { setHidden(root, true); },
    /** Moves the focus to the exercise's title (after the reader followed the Practice link). */
    focus() { heading()?.focus(); },
    get on() { return !root.hidden; },
    /** @returns {Exercise|null} */
    exercise: () => (exercise ? structuredClone(exercise) : null),
    /** Resolves once the exercise's pictures are drawn. */
    drawn: () => pictures.idle(),
    score: () => summary(score),
  };
}

/**
 * The link back to the tour's step of a kind ("Back to the step: …"), or nothing.
 * @param {string} kind
 */
function backLink(kind) {
  const preset = Object.hasOwn(PRACTICE_STEPS, kind) ? PRACTICE_STEPS[kind] : null;
  const step = STEPS.find((s) => s.preset === preset);
  return step ? [' ', h('a', { class: 'practice-back', href: `#preset=${step.preset}` }, t('practice-back', { step: step.title }))] : [];
}

/**
 * A verdict as Practice shows it: right or wrong in bold, then why (the tour's predictions show theirs so too).
 * @param {Verdict} verdict
 * @param {string} [again] what to do after a wrong answer
 */
export function verdictNodes(verdict, again = t('practice-again')) {
  if (verdict.errors?.length) {
    return [h('p', {}, h('strong', {}, `${t('practice-unread')} `), lectureText(verdict.message)),
      h('ul', {}, ...verdict.errors.map((e) => h('li', {}, e)))];
  }
  return [h('p', {}, h('strong', {}, `${verdict.right ? t('practice-right') : t('practice-wrong')} `), lectureText(verdict.message),
    verdict.right ? '' : ` ${again}`)];
}

/**
 * @template T
 * @param {() => T} read
 * @returns {T|undefined} undefined where storage is refused (a sandboxed frame, private modes)
 */
function safely(read) {
  try {
    return read();
  } catch {
    return undefined;
  }
}
