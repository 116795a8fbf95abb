// "Your lecture": the panel in Explore where an instructor builds a lecture of their own from the page's
// scenes (src/lecture/format.js is the document, src/lecture/edit.js its edits and their undo): add the
// scene on the page as a step, reorder the steps by drag or by keyboard, duplicate and delete them, write
// each step's title, caption and presenter notes, choose what the audience sees (the page shows the rules
// at once), play the lecture in the tour's box, save it to a file, open one (or drop it on the page), copy
// a link that carries it. The draft is kept in this browser's storage after every edit, so a reload or a
// crash loses nothing; storage that refuses it is said, never ignored.
//
// Captions and notes are plain text, with a row of the lecture's symbols (n̂ l̂ ĥ v̂ · ⁻¹ ᵀ Σ ° ≤) to insert,
// and not `$…$` typeset by KaTeX: a caption is read by screen readers and shown as text wherever it
// appears (the tour's box, embed mode, print, the presenter's window), and the page ships KaTeX's output,
// not KaTeX itself (docs/speed.md), so typesetting there would mean a second copy of KaTeX and a caption
// that says something different to a screen reader than it shows.
import { copyLink, h, setText } from './dom.js';
import { t, tAttr } from '../i18n/i18n.js';
import { BUILTIN_LECTURE } from '../lecture/builtin.js';
import { CONTROL_GROUPS, LECTURE_LIMITS, STEP_PANELS, bytesText, emptyLecture, readLecture, rulesAt, writeLecture } from '../lecture/format.js';
import {
  addStep, clearStepRules, createEditHistory, deleteStep, duplicateStep, moveStep, sceneStep, setLectureTitle, setRule,
  setStepField,
} from '../lecture/edit.js';
import { packLecture } from '../lecture/pack.js';
import './lecture-editor.css';

/**
 * @typedef {import('../lecture/format.js').LectureData} LectureData
 * @typedef {import('../lecture/format.js').ControlRules} ControlRules
 * @typedef {import('../lecture/edit.js').Edited} Edited
 * @typedef {import('../lecture/play.js').PlayStep} PlayStep
 *
 * @typedef {object} EditorPage what the editor asks of the page (main.js)
 * @property {{active(): {lecture: LectureData, source: string}, play(lecture: LectureData, source: any, query?: string|null): void,
 *   builtinTour(): void}} lectures the page's one owner of the lecture played (src/app/lectures.js)
 * @property {{readonly at: number, goTo(i: number): void, steps(): PlayStep[]}} tour the tour's box
 * @property {() => string} scene the scene on the page, as a link's hash without '#'
 * @property {(scene: string) => void} openScene shows a scene on the page
 * @property {() => string} link the page's link now (its hash the scene's)
 * @property {(messages: string[]) => void} report the page's messages
 * @property {{getItem(key: string): string|null, setItem(key: string, value: string): void}|null} storage
 * @property {string} draftKey where the draft is kept
 * @property {string} draftQuery ?lecture= for the draft
 * @property {() => void} rulesChanged the rules the page shows may have changed (rules() says which)
 */

/**
 * The lecture's symbols, each with its message: the words a screen reader says for its button
 * (lecture-symbol-<name>, its title; .aria-label, what the button does).
 */
export const SYMBOLS = /** @type {const} */ ([
  ['n̂', 'n-hat'], ['l̂', 'l-hat'], ['ĥ', 'h-hat'], ['v̂', 'v-hat'],
  ['·', 'dot'], ['⁻¹', 'inverse'], ['ᵀ', 'transpose'], ['Σ', 'sum'], ['°', 'degrees'], ['≤', 'at-most'],
]);

/** @param {string} group @returns {string} its label: the control section's title or the panel's name */
export const groupLabel = (group) => (CONTROL_GROUPS.includes(group) ? t(`lecture-group-${group}`) : group);

/** Whether a file is a lecture's (by its name or type). @param {{name: string, type: string}} file */
export const isLectureFile = (file) => /\.json$/i.test(file.name) || file.type === 'application/json';

/** A file name from the lecture's title: 'Week 3: lighting' → 'week-3-lighting.json'. @param {string} title */
export const fileName = (title) => `${title.toLowerCase().normalize('NFKD').replace(/[^a-z0-9]+/g, '-').replace(/^-+|-+$/g, '').slice(0, 60) || 'lecture'}.json`;

/**
 * @param {HTMLDetailsElement} root the panel's <details>, holding its <summary>
 * @param {EditorPage} page
 */
export function createLectureEditor(root, page) {
  // The draft this browser keeps: shown in the editor, played only when asked (or by ?lecture=draft).
  /** @type {string[]} what was wrong with the kept draft, said when the editor is opened */
  let startMessages = [];
  let initial = emptyLecture();
  const kept = readStorage();
  if (kept !== null) {
    const read = readLecture(kept, { name: t('lecture-name-kept') });
    if (read.lecture) initial = read.lecture;
    startMessages = read.messages;
  }
  const history = createEditHistory(initial);
  let selected = initial.steps.length > 0 ? 0 : -1;
  let storageFailed = false;

  const count = h('span', { class: 'lecture-count' });
  root.querySelector('summary')?.append(count);
  /** @type {ReturnType<typeof build>|null} the panel's body, built when it is first opened */
  let view = null;
  root.addEventListener('toggle', () => {
    if (root.open && !view) {
      view = build();
      render();
      if (startMessages.length) say(startMessages.join(' '));
    }
    page.rulesChanged();
  });

  /** @returns {string|null} */
  function readStorage() {
    try { return page.storage?.getItem(page.draftKey) ?? null; } catch { return null; }
  }

  const draft = () => history.current;
  const playing = () => page.lectures.active().source === 'draft';
  showCount();

  function showCount() {
    const n = draft().steps.length;
    setText(count, n ? ` ${t('lecture-count', { count: n })}` : '');
  }

  /** Says something in the editor's live region and, if asked, in the page's messages. @param {string} text */
  function say(text, { page: alsoPage = false } = {}) {
    if (view) setText(view.status, text);
    if (alsoPage) page.report([text]);
  }

  /** Keeps the draft in this browser; a refusal is said, once, until storage works again. */
  function keep() {
    try {
      if (!page.storage) throw new Error(t('lecture-no-storage'));
      page.storage.setItem(page.draftKey, writeLecture(draft()));
      storageFailed = false;
    } catch (error) {
      if (storageFailed) return;
      storageFailed = true;
      say(t('lecture-storage-refused', { reason: /** @type {Error} */ (error).message.slice(0, 120) }), { page: true });
    }
  }

  /**
   * Makes an edit's result the draft: one undo step (or part of the open group), kept, shown, and played
   * at once if the draft is playing.
   * @param {Edited} edited
   * @param {{group?: string|null, select?: number, focus?: number|null, announce?: string}} [how]
   */
  function commit(edited, { group = null, select, focus = null, announce } = {}) {
    if (edited.messages.length) say(edited.messages.join(' '), { page: true });
    else if (announce) say(announce);
    if (!history.apply(edited.lecture, { group })) return;
    if (select !== undefined) selected = select;
    changed(focus);
  }

  /** The draft changed (an edit, undo, redo). @param {number|null} [focus] the step whose item takes the focus */
  function changed(focus = null) {
    selected = Math.min(Math.max(selected, draft().steps.length > 0 ? 0 : -1), draft().steps.length - 1);
    keep();
    showCount();
    if (playing()) {
      // The tour's box shows the edit at once; the page opens the step again only if its scene changed
      // (a move, a delete, a new scene), so typing a caption leaves the scene on the page as it is.
      const at = page.tour.at;
      const shown = page.lectures.active().lecture.steps[at]?.scene;
      page.lectures.play(draft(), 'draft', page.draftQuery);
      if (draft().steps.length === 0) say(t('lecture-playing-empty'));
      else if (draft().steps[at]?.scene !== shown) page.tour.goTo(Math.min(at, draft().steps.length - 1));
    }
    render(focus);
    page.rulesChanged();
  }

  function undo() {
    if (history.undo()) { say(t('lecture-undone')); changed(); } else say(t('lecture-nothing-to-undo'));
  }
  function redo() {
    if (history.redo()) { say(t('lecture-redone')); changed(); } else say(t('lecture-nothing-to-redo'));
  }

  /** The step the page's scene came from in the lecture played: its words, to start the new step's. */
  function sceneWords() {
    const step = page.tour.steps()[page.tour.at];
    return step ? { title: step.title, caption: step.caption, section: step.section } : {};
  }

  function addScene() {
    const at = selected + 1;
    commit(addStep(draft(), sceneStep(page.scene(), sceneWords()), at), { select: at, announce: t('lecture-added', { number: at + 1 }) });
    view?.title.focus();
    view?.title.select();
  }

  /** @param {number} from @param {number} to */
  function move(from, to) {
    if (to < 0 || to >= draft().steps.length || to === from) return;
    commit(moveStep(draft(), from, to), { select: to, focus: to, announce: t('lecture-moved', { from: from + 1, to: to + 1 }) });
  }

  /** @param {number} i */
  function remove(i) {
    const title = draft().steps[i]?.title ?? '';
    commit(deleteStep(draft(), i), { select: Math.min(i, draft().steps.length - 2), focus: null, announce: t('lecture-deleted', { number: i + 1, title: title.slice(0, 60) }) });
    const items = view?.list.children;
    if (items && items.length) /** @type {HTMLElement} */ (items[Math.min(i, items.length - 1)]).focus();
    else view?.add.focus();
  }

  /** Shows step i on the page: in the tour if the draft plays, else its scene. @param {number} i */
  function openStep(i) {
    selected = i;
    if (playing()) page.tour.goTo(i);
    else page.openScene(draft().steps[i].scene);
    render(i);
    page.rulesChanged();
  }

  function play() {
    if (draft().steps.length === 0) { say(t('lecture-play-empty')); return; }
    page.lectures.play(draft(), 'draft', page.draftQuery);
    page.tour.goTo(0);
    say(t('lecture-playing', { title: draft().title }));
    page.rulesChanged();
  }

  function builtin() {
    page.lectures.builtinTour();
    say(t('lecture-builtin-again'));
    page.rulesChanged();
  }

  function save() {
    const url = URL.createObjectURL(new Blob([writeLecture(draft())], { type: 'application/json' }));
    const anchor = Object.assign(document.createElement('a'), { href: url, download: fileName(draft().title) });
    anchor.click();
    // Revoked later, not at once: some browsers start the download after click() returns.
    setTimeout(() => URL.revokeObjectURL(url), 60_000);
    say(t('lecture-saved', { file: anchor.download }));
  }

  /**
   * Opens a lecture's file: it becomes the draft (the one it replaces is one Undo away) and plays.
   * @param {File} file
   */
  async function openFile(file) {
    const name = t('lecture-name-file', { name: file.name.slice(0, 80) });
    if (file.size > LECTURE_LIMITS.bytes) {
      const message = t('lecture-file-too-big', { size: bytesText(file.size), limit: bytesText(LECTURE_LIMITS.bytes) });
      say(t('lecture-read-about', { name, message }), { page: true });
      return;
    }
    let text;
    try { text = await file.text(); } catch (error) {
      say(t('lecture-read-about', { name, message: t('lecture-file-unreadable', { error: /** @type {Error} */ (error).message }) }), { page: true });
      return;
    }
    const read = readLecture(text, { name });
    if (!read.lecture) { say(read.messages.join(' '), { page: true }); return; }
    const replaced = draft().steps.length > 0;
    history.apply(read.lecture);
    selected = 0;
    changed();
    page.lectures.play(draft(), 'draft', page.draftQuery);
    page.tour.goTo(0);
    page.rulesChanged();
    const opened = t('lecture-opened', { file: file.name.slice(0, 80), count: read.lecture.steps.length, replaced: replaced ? 'yes' : 'no' });
    say([...read.messages, opened].join(' '));
    page.report([...read.messages, opened]);
  }

  async function copyLectureLink() {
    if (!view) return;
    if (draft().steps.length === 0) { say(t('lecture-link-empty')); return; }
    const packed = await packLecture(draft());
    if (packed === null) {
      say(t('lecture-link-too-long', { file: fileName(draft().title) }));
      return;
    }
    const url = new URL(page.link());
    url.searchParams.set('lecture', packed);
    url.searchParams.delete('present');
    url.searchParams.delete('presenter');
    try {
      await navigator.clipboard.writeText(url.href);
      say(t('lecture-link-copied', { length: url.href.length }));
    } catch {
      await copyLink(url.href, view.status); // the page's own words for a clipboard that is not there
    }
  }

  /** @returns {ControlRules|null} the rules the page shows while the editor's rules are open, or null */
  function previewRules() {
    if (!view || !root.open || !view.rules.open) return null;
    return view.scopeStep.checked && selected >= 0 ? rulesAt(draft(), selected) : draft().controls;
  }

  /** The panel's body. */
  function build() {
    const status = h('p', { id: 'lecture-status', class: 'hint lecture-status', role: 'status' });
    const lectureTitle = /** @type {HTMLInputElement} */ (h('input', { id: 'lecture-title', type: 'text', maxLength: LECTURE_LIMITS.title }));
    const add = h('button', { type: 'button', id: 'lecture-add', onclick: addScene }, t('lecture-add'));
    const fileInput = /** @type {HTMLInputElement} */ (h('input', { type: 'file', id: 'lecture-file', accept: '.json,application/json', hidden: true, 'aria-label': tAttr('lecture-file', 'aria-label') }));
    fileInput.addEventListener('change', () => {
      const [file] = fileInput.files ?? [];
      if (file) openFile(file);
      fileInput.value = ''; // the same file again is a new change
    });
    const undoButton = h('button', { type: 'button', id: 'lecture-undo', 'aria-keyshortcuts': 'Control+Z', title: tAttr('lecture-undo', 'title'), onclick: undo }, t('lecture-undo'));
    const redoButton = h('button', { type: 'button', id: 'lecture-redo', 'aria-keyshortcuts': 'Control+Shift+Z', title: tAttr('lecture-redo', 'title'), onclick: redo }, t('lecture-redo'));
    const list = h('ol', { id: 'lecture-steps', class: 'lecture-steps', 'aria-label': tAttr('lecture-steps', 'aria-label') });
    const empty = h('p', { class: 'hint', id: 'lecture-empty' }, t('lecture-empty'));

    // The selected step's words.
    const legend = h('legend', {});
    const title = /** @type {HTMLInputElement} */ (h('input', { id: 'lecture-step-title', type: 'text', maxLength: LECTURE_LIMITS.title }));
    const caption = /** @type {HTMLTextAreaElement} */ (h('textarea', { id: 'lecture-caption', rows: 3, maxLength: LECTURE_LIMITS.caption }));
    const notes = /** @type {HTMLTextAreaElement} */ (h('textarea', { id: 'lecture-notes', rows: 4, maxLength: LECTURE_LIMITS.notes }));
    const section = /** @type {HTMLInputElement} */ (h('input', { id: 'lecture-section', type: 'text', maxLength: LECTURE_LIMITS.title }));
    const panel = /** @type {HTMLSelectElement} */ (h('select', { id: 'lecture-panel' },
      h('option', { value: '' }, t('lecture-panel-none')), ...STEP_PANELS.map((p) => h('option', { value: p }, groupLabel(p)))));
    /** @type {HTMLInputElement|HTMLTextAreaElement} the text field the symbols go into */
    let lastField = caption;
    const symbols = h('div', { class: 'lecture-symbols', role: 'group', 'aria-label': tAttr('lecture-symbols', 'aria-label') },
      ...SYMBOLS.map(([sym, name]) => h('button', {
        type: 'button', class: 'lecture-symbol', 'aria-label': tAttr(`lecture-symbol-${name}`, 'aria-label'), title: t(`lecture-symbol-${name}`),
        onclick: () => insert(sym),
      }, sym)));
    /** @param {string} sym */
    const insert = (sym) => {
      const field = lastField;
      const start = field.selectionStart ?? field.value.length;
      const end = field.selectionEnd ?? start;
      field.focus();
      field.setRangeText(sym, start, end, 'end');
      field.dispatchEvent(new Event('input', { bubbles: true }));
    };
    const useScene = h('button', { type: 'button', id: 'lecture-use-scene', onclick: () => {
      if (selected < 0) return;
      commit(setStepField(draft(), selected, 'scene', page.scene()), { announce: t('lecture-used-scene', { number: selected + 1 }) });
    } }, t('lecture-use-scene'));
    const field = (/** @type {string} */ id, /** @type {string} */ label, /** @type {Node} */ input, /** @type {string} */ hint = '') =>
      h('div', { class: 'lecture-field' }, h('label', { for: id }, label), hint ? h('span', { class: 'hint' }, ` ${hint}`) : null, input);
    const stepBox = h('fieldset', { id: 'lecture-step', class: 'lecture-step' }, legend,
      field('lecture-step-title', t('lecture-field-title'), title),
      field('lecture-caption', t('lecture-field-caption'), caption, t('lecture-field-caption-hint')),
      symbols,
      field('lecture-notes', t('lecture-field-notes'), notes, t('lecture-field-notes-hint')),
      field('lecture-section', t('lecture-field-section'), section),
      field('lecture-panel', t('lecture-field-panel'), panel),
      h('div', { class: 'lecture-row' }, useScene));

    /** @type {[HTMLInputElement|HTMLTextAreaElement|HTMLSelectElement, import('../lecture/edit.js').StepField][]} */
    const fields = [[title, 'title'], [caption, 'caption'], [notes, 'notes'], [section, 'section'], [panel, 'panel']];
    for (const [input, name] of fields) {
      input.addEventListener('input', () => {
        if (selected < 0) return;
        const edited = setStepField(draft(), selected, name, input.value);
        // A title emptied to be typed again is "Untitled step" in the document, said only if left so (below).
        const retyping = name === 'title' && input.value.trim() === '';
        commit(retyping ? { ...edited, messages: [] } : edited, { group: `${name} ${selected}` });
      });
      input.addEventListener('change', () => {
        history.endGroup();
        if (name === 'title' && input.value.trim() === '') { input.value = draft().steps[selected]?.title ?? ''; say(t('lecture-title-needed', { title: t('lecture-untitled-step') })); }
      });
      input.addEventListener('focus', () => { if (input !== panel) lastField = /** @type {HTMLInputElement} */ (input); });
    }
    lectureTitle.addEventListener('input', () => commit(setLectureTitle(draft(), lectureTitle.value), { group: 'lecture title' }));
    lectureTitle.addEventListener('change', () => history.endGroup());

    // What the audience sees: per group, shown, hidden or locked, for the lecture or the selected step.
    const scopeLecture = /** @type {HTMLInputElement} */ (h('input', { type: 'radio', name: 'lecture-rules-scope', id: 'lecture-rules-all', checked: true }));
    const scopeStep = /** @type {HTMLInputElement} */ (h('input', { type: 'radio', name: 'lecture-rules-scope', id: 'lecture-rules-step' }));
    const followLecture = h('button', { type: 'button', id: 'lecture-rules-follow', onclick: () => {
      if (selected >= 0) commit(clearStepRules(draft(), selected), { announce: t('lecture-follows-rules', { number: selected + 1 }) });
    } }, t('lecture-rules-follow'));
    const ruleSelects = CONTROL_GROUPS.map((group) => {
      const select = /** @type {HTMLSelectElement} */ (h('select', { id: `lecture-rule-${group}`, 'data-group': group },
        h('option', { value: 'shown' }, t('lecture-rule-shown')), h('option', { value: 'hidden' }, t('lecture-rule-hidden')),
        h('option', { value: 'locked' }, t('lecture-rule-locked'))));
      select.addEventListener('change', () => {
        const step = scopeStep.checked && selected >= 0 ? selected : null;
        commit(setRule(draft(), step, group, /** @type {'shown'|'hidden'|'locked'} */ (select.value)));
      });
      return select;
    });
    for (const radio of [scopeLecture, scopeStep]) radio.addEventListener('change', () => { render(); page.rulesChanged(); });
    const scopeNote = h('p', { class: 'hint', id: 'lecture-rules-note' });
    const rules = /** @type {HTMLDetailsElement} */ (h('details', { id: 'lecture-rules', class: 'lecture-rules' },
      h('summary', {}, t('lecture-rules')),
      h('p', { class: 'hint' }, t('lecture-rules-hint')),
      h('fieldset', { class: 'lecture-scope' }, h('legend', {}, t('lecture-rules-for')),
        h('label', {}, scopeLecture, ` ${t('lecture-rules-all')}`), ' ', h('label', {}, scopeStep, ` ${t('lecture-rules-step')}`)),
      scopeNote,
      h('div', { class: 'lecture-rule-grid' }, ...CONTROL_GROUPS.flatMap((group, i) => [h('label', { for: `lecture-rule-${group}` }, groupLabel(group)), ruleSelects[i]])),
      h('div', { class: 'lecture-row' }, followLecture)));
    rules.addEventListener('toggle', () => page.rulesChanged());

    const row = (/** @type {(Node|string)[]} */ ...nodes) => h('div', { class: 'lecture-row' }, ...nodes);
    root.append(h('div', { class: 'lecture-body' },
      h('p', { class: 'hint' }, t('lecture-intro')),
      h('div', { class: 'lecture-field' }, h('label', { for: 'lecture-title' }, t('lecture-title')), lectureTitle),
      row(add, h('button', { type: 'button', id: 'lecture-from-tour', onclick: () => {
        commit({ lecture: structuredClone(BUILTIN_LECTURE), messages: [] }, { select: 0, announce: t('lecture-copied-tour', { count: BUILTIN_LECTURE.steps.length }) });
      } }, t('lecture-from-tour')), h('button', { type: 'button', id: 'lecture-new', onclick: () => {
        commit({ lecture: emptyLecture(), messages: [] }, { select: -1, announce: t('lecture-new-done') });
      } }, t('lecture-new'))),
      row(undoButton, redoButton, h('button', { type: 'button', id: 'lecture-play', onclick: play }, t('lecture-play')),
        h('button', { type: 'button', id: 'lecture-builtin', onclick: builtin }, t('lecture-builtin'))),
      row(h('button', { type: 'button', id: 'lecture-save', onclick: save }, t('lecture-save')),
        h('button', { type: 'button', id: 'lecture-open', onclick: () => fileInput.click() }, t('lecture-open')), fileInput,
        h('button', { type: 'button', id: 'lecture-link', onclick: () => { copyLectureLink(); } }, t('lecture-link'))),
      status, empty, list, stepBox, rules));

    // Ctrl+Z and Ctrl+Shift+Z in the panel are the lecture's; a text field keeps its own undo of its text.
    root.addEventListener('keydown', (event) => {
      if (!(event.ctrlKey || event.metaKey) || event.altKey || event.key.toLowerCase() !== 'z') return;
      const target = /** @type {HTMLElement} */ (event.target);
      if (target.tagName === 'TEXTAREA' || (target.tagName === 'INPUT' && /** @type {HTMLInputElement} */ (target).type === 'text')) return;
      event.preventDefault();
      if (event.shiftKey) redo(); else undo();
    });
    dragging(list);
    return {
      status, lectureTitle, add, undoButton, redoButton, list, empty, legend, title, caption, notes, section, panel, stepBox,
      scopeStep, scopeNote, followLecture, ruleSelects, rules,
    };
  }

  /**
   * Reorder by drag: a pointer down on a step's grip, moved over the list, shows where the step would go
   * (a line between two steps) and lets go there. Pointer events, so a finger drags as a mouse does.
   * @param {HTMLElement} list
   */
  function dragging(list) {
    /** @type {{from: number, to: number, id: number}|null} */
    let drag = null;
    const items = () => /** @type {HTMLElement[]} */ ([...list.children]);
    /** The place a pointer at y would put the dragged step, 0-based in the list as it is. @param {number} y */
    const placeAt = (y) => {
      const boxes = items().map((li) => li.getBoundingClientRect());
      const gap = boxes.findIndex((box) => y < box.top + box.height / 2);
      return gap === -1 ? boxes.length : gap;
    };
    const mark = (/** @type {number} */ gap) => items().forEach((li, i) => {
      li.classList.toggle('drop-before', i === gap);
      li.classList.toggle('drop-after', gap === items().length && i === items().length - 1);
    });
    list.addEventListener('pointerdown', (event) => {
      const grip = /** @type {HTMLElement} */ (event.target).closest('.lecture-grip');
      if (!grip || event.button !== 0) return;
      event.preventDefault();
      const from = Number(/** @type {HTMLElement} */ (grip.closest('li')).dataset.index);
      drag = { from, to: from, id: event.pointerId };
      grip.setPointerCapture(event.pointerId);
      list.classList.add('dragging');
    });
    list.addEventListener('pointermove', (event) => {
      if (!drag || event.pointerId !== drag.id) return;
      const gap = placeAt(event.clientY);
      mark(gap);
      // A gap right before or after the step itself leaves it where it is.
      drag.to = gap > drag.from ? gap - 1 : gap;
    });
    const end = (/** @type {PointerEvent} */ event, /** @type {boolean} */ drop) => {
      if (!drag || event.pointerId !== drag.id) return;
      const { from, to } = drag;
      drag = null;
      mark(-1);
      list.classList.remove('dragging');
      if (drop) move(from, to);
    };
    list.addEventListener('pointerup', (event) => end(event, true));
    list.addEventListener('pointercancel', (event) => end(event, false));
  }

  /** The list and the selected step's fields from the draft. @param {number|null} [focus] */
  function render(focus = null) {
    if (!view) return;
    const lecture = draft();
    const active = document.activeElement;
    if (active !== view.lectureTitle) view.lectureTitle.value = lecture.title;
    view.undoButton.disabled = history.counts.undo === 0;
    view.redoButton.disabled = history.counts.redo === 0;
    view.empty.hidden = lecture.steps.length > 0;
    const focusedIndex = focus ?? (active instanceof HTMLElement && active.closest('#lecture-steps li') ? Number(active.closest('li')?.dataset.index) : null);
    const focusedPart = active instanceof HTMLElement && active.closest('#lecture-steps li') ? active.dataset.part ?? 'item' : 'item';
    view.list.replaceChildren(...lecture.steps.map((step, i) => item(step, i, lecture.steps.length)));
    if (focusedIndex !== null && view.list.children[focusedIndex]) {
      const li = /** @type {HTMLElement} */ (view.list.children[focusedIndex]);
      /** @type {HTMLElement} */ (li.querySelector(`[data-part="${focusedPart}"]:not(:disabled)`) ?? li).focus();
    }
    const step = lecture.steps[selected];
    view.stepBox.hidden = !step;
    if (step) {
      setText(view.legend, t('lecture-step-words', { number: selected + 1 }));
      for (const [input, value] of /** @type {[HTMLInputElement|HTMLTextAreaElement|HTMLSelectElement, string][]} */ ([
        [view.title, step.title], [view.caption, step.caption ?? ''], [view.notes, step.notes], [view.section, step.section ?? ''], [view.panel, step.panel ?? ''],
      ])) if (input !== active && input.value !== value) input.value = value;
    }
    const stepScope = view.scopeStep.checked && step;
    const rules = stepScope ? rulesAt(lecture, selected) : lecture.controls;
    setText(view.scopeNote, !stepScope ? t('lecture-scope-all')
      : t(step.controls ? 'lecture-scope-own' : 'lecture-scope-follows', { number: selected + 1 }));
    view.followLecture.hidden = !(stepScope && step.controls);
    view.scopeStep.disabled = !step;
    for (const select of view.ruleSelects) {
      const group = /** @type {string} */ (select.dataset.group);
      const rule = rules.hidden.includes(group) ? 'hidden' : rules.locked.includes(group) ? 'locked' : 'shown';
      if (select.value !== rule) select.value = rule;
    }
  }

  /**
   * One step in the list: its number and title, selectable; its grip to drag; its buttons.
   * @param {import('../lecture/format.js').LectureStepData} step
   * @param {number} i
   * @param {number} n the number of steps
   */
  function item(step, i, n) {
    const label = `${i + 1}. ${step.title}`;
    // Each button's message: its text (↑ and ↓ are the arrows themselves), its title and its aria-label.
    /** @type {(part: string, text: string|null, onclick: () => void, disabled?: boolean) => HTMLButtonElement} */
    const button = (part, text, onclick, disabled = false) => h('button', {
      type: 'button', class: `lecture-${part}`, 'data-part': part, 'aria-label': tAttr(`lecture-item-${part}`, 'aria-label', { number: i + 1 }),
      title: tAttr(`lecture-item-${part}`, 'title'), disabled, onclick: (/** @type {Event} */ e) => { e.stopPropagation(); onclick(); },
    }, text ?? t(`lecture-item-${part}`));
    const li = h('li', {
      tabIndex: 0, 'data-index': String(i), 'data-part': 'item', class: 'lecture-item', 'aria-current': i === selected ? 'true' : null,
      'aria-label': t('lecture-item', { number: i + 1, title: step.title, selected: i === selected ? 'yes' : 'no' }),
      onclick: () => { if (selected !== i) { selected = i; render(i); page.rulesChanged(); } },
      onkeydown: (/** @type {KeyboardEvent} */ event) => {
        if (event.target !== li) return;
        if (event.altKey && (event.key === 'ArrowUp' || event.key === 'ArrowDown')) {
          event.preventDefault();
          move(i, i + (event.key === 'ArrowUp' ? -1 : 1));
        } else if (!event.altKey && !event.ctrlKey && (event.key === 'ArrowUp' || event.key === 'ArrowDown')) {
          event.preventDefault();
          const next = /** @type {HTMLElement|null} */ (event.key === 'ArrowUp' ? li.previousElementSibling : li.nextElementSibling);
          next?.focus();
        } else if (event.key === 'Enter') {
          event.preventDefault();
          openStep(i);
        } else if (event.key === 'Delete') {
          event.preventDefault();
          remove(i);
        } else if (event.key === ' ') {
          event.preventDefault();
          selected = i;
          render(i);
          page.rulesChanged();
        }
      },
    },
    h('span', { class: 'lecture-grip', 'aria-hidden': 'true', title: t('lecture-grip') }, '⠿'),
    h('span', { class: 'lecture-item-title' }, label),
    h('span', { class: 'lecture-item-buttons' },
      button('open', null, () => openStep(i)),
      button('up', '↑', () => move(i, i - 1), i === 0),
      button('down', '↓', () => move(i, i + 1), i === n - 1),
      button('duplicate', null, () => commit(duplicateStep(draft(), i), {
        select: i + 1, focus: i + 1, announce: t('lecture-duplicated', { number: i + 1, copy: i + 2 }),
      })),
      button('delete', null, () => remove(i))));
    return li;
  }

  return {
    /** @returns {LectureData} the draft */
    draft,
    /** @returns {ControlRules|null} the rules the page shows while the editor's rules are open */
    previewRules,
    /** The tour moved to another step: while the draft plays, the editor selects it. @param {number} at */
    followStep(at) {
      if (!playing() || at === selected || !view) return;
      selected = Math.min(at, draft().steps.length - 1);
      render();
    },
    /** Handles a dropped lecture file; false for any other drop. @param {DragEvent} event */
    drop(event) {
      const file = event.dataTransfer?.files?.[0];
      if (!file || !isLectureFile(file)) return false;
      event.preventDefault();
      openFile(file);
      return true;
    },
    openFile,
  };
}
