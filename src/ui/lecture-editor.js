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
import { PANEL_SECTIONS } from './control-table.js';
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

/** The lecture's symbols, with the words a screen reader says for each button. */
export const SYMBOLS = /** @type {const} */ ([
  ['n̂', 'n hat, the normal'], ['l̂', 'l hat, toward the light'], ['ĥ', 'h hat, the half vector'], ['v̂', 'v hat, toward the eye'],
  ['·', 'dot'], ['⁻¹', 'inverse, superscript minus one'], ['ᵀ', 'transpose, superscript T'], ['Σ', 'sum, sigma'], ['°', 'degrees'], ['≤', 'at most'],
]);

/** The panels' names, as the rules' labels say them. */
const PANEL_NAMES = { equation: 'The equation panel', matrices: 'Matrices panel', stack: 'Matrix stack panel', inspector: 'Pixel inspector' };

/** @param {string} group @returns {string} its label: the control section's title or the panel's name */
export const groupLabel = (group) => /** @type {Record<string, string>} */ ({ ...PANEL_SECTIONS, ...PANEL_NAMES })[group] ?? group;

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
    const read = readLecture(kept, { name: 'the lecture kept in this browser' });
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
    setText(count, n ? ` (${n} step${n === 1 ? '' : 's'})` : '');
  }

  /** Says something in the editor's live region and, if asked, in the page's messages. @param {string} text */
  function say(text, { page: alsoPage = false } = {}) {
    if (view) setText(view.status, text);
    if (alsoPage) page.report([text]);
  }

  /** Keeps the draft in this browser; a refusal is said, once, until storage works again. */
  function keep() {
    try {
      if (!page.storage) throw new Error('this browser gives the page no storage');
      page.storage.setItem(page.draftKey, writeLecture(draft()));
      storageFailed = false;
    } catch (error) {
      if (storageFailed) return;
      storageFailed = true;
      say(`lecture: this browser refused to keep the draft (${/** @type {Error} */ (error).message.slice(0, 120)}): save the lecture to a file before you leave the page, or it is lost`, { page: true });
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
      if (draft().steps.length === 0) say('The lecture has no steps: the tour shows the built-in tour.');
      else if (draft().steps[at]?.scene !== shown) page.tour.goTo(Math.min(at, draft().steps.length - 1));
    }
    render(focus);
    page.rulesChanged();
  }

  function undo() {
    if (history.undo()) { say('Undone.'); changed(); } else say('Nothing to undo.');
  }
  function redo() {
    if (history.redo()) { say('Redone.'); changed(); } else say('Nothing to redo.');
  }

  /** The step the page's scene came from in the lecture played: its words, to start the new step's. */
  function sceneWords() {
    const step = page.tour.steps()[page.tour.at];
    return step ? { title: step.title, caption: step.caption, section: step.section } : {};
  }

  function addScene() {
    const at = selected + 1;
    commit(addStep(draft(), sceneStep(page.scene(), sceneWords()), at), { select: at, announce: `Added the scene as step ${at + 1}.` });
    view?.title.focus();
    view?.title.select();
  }

  /** @param {number} from @param {number} to */
  function move(from, to) {
    if (to < 0 || to >= draft().steps.length || to === from) return;
    commit(moveStep(draft(), from, to), { select: to, focus: to, announce: `Step ${from + 1} moved to ${to + 1}.` });
  }

  /** @param {number} i */
  function remove(i) {
    const title = draft().steps[i]?.title ?? '';
    commit(deleteStep(draft(), i), { select: Math.min(i, draft().steps.length - 2), focus: null, announce: `Deleted step ${i + 1} ("${title.slice(0, 60)}"): Undo brings it back.` });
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
    if (draft().steps.length === 0) { say('The lecture has no steps yet: add the scene on the page as a step first.'); return; }
    page.lectures.play(draft(), 'draft', page.draftQuery);
    page.tour.goTo(0);
    say(`Playing "${draft().title}" in the tour's box: Next and Previous (or Page Down and Page Up) step through it.`);
    page.rulesChanged();
  }

  function builtin() {
    page.lectures.builtinTour();
    say('The tour\'s box plays the built-in tour again; your lecture stays here.');
    page.rulesChanged();
  }

  function save() {
    const url = URL.createObjectURL(new Blob([writeLecture(draft())], { type: 'application/json' }));
    const anchor = Object.assign(document.createElement('a'), { href: url, download: fileName(draft().title) });
    anchor.click();
    // Revoked later, not at once: some browsers start the download after click() returns.
    setTimeout(() => URL.revokeObjectURL(url), 60_000);
    say(`Saved as ${anchor.download}: put it beside the page and open it with ?lecture=${anchor.download}, or open it here with "Open lecture…".`);
  }

  /**
   * Opens a lecture's file: it becomes the draft (the one it replaces is one Undo away) and plays.
   * @param {File} file
   */
  async function openFile(file) {
    const name = `the file "${file.name.slice(0, 80)}"`;
    if (file.size > LECTURE_LIMITS.bytes) {
      say(`${name}: is ${bytesText(file.size)}, over the limit of ${bytesText(LECTURE_LIMITS.bytes)} for a lecture; not read, not opened`, { page: true });
      return;
    }
    let text;
    try { text = await file.text(); } catch (error) {
      say(`${name}: could not be read (${/** @type {Error} */ (error).message}); not opened`, { page: true });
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
    const opened = `Opened ${file.name.slice(0, 80)} (${read.lecture.steps.length} step${read.lecture.steps.length === 1 ? '' : 's'})${replaced ? '; your previous lecture is one Undo away (in "Your lecture")' : ''}.`;
    say([...read.messages, opened].join(' '));
    page.report([...read.messages, opened]);
  }

  async function copyLectureLink() {
    if (!view) return;
    if (draft().steps.length === 0) { say('The lecture has no steps yet: there is nothing to link to.'); return; }
    const packed = await packLecture(draft());
    if (packed === null) {
      say(`This lecture is too long for a link. Save it ("Save lecture"), put ${fileName(draft().title)} beside the page and share the page's address with ?lecture=${fileName(draft().title)}.`);
      return;
    }
    const url = new URL(page.link());
    url.searchParams.set('lecture', packed);
    url.searchParams.delete('present');
    url.searchParams.delete('presenter');
    await copyLink(url.href, view.status);
    if (view.status.textContent === 'Link copied.') say(`Link copied: it carries the lecture itself (${url.href.length} characters) and opens at the scene on the page.`);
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
    const add = h('button', { type: 'button', id: 'lecture-add', onclick: addScene }, 'Add this scene as a step');
    const fileInput = /** @type {HTMLInputElement} */ (h('input', { type: 'file', id: 'lecture-file', accept: '.json,application/json', hidden: true, 'aria-label': 'Lecture file to open' }));
    fileInput.addEventListener('change', () => {
      const [file] = fileInput.files ?? [];
      if (file) openFile(file);
      fileInput.value = ''; // the same file again is a new change
    });
    const undoButton = h('button', { type: 'button', id: 'lecture-undo', 'aria-keyshortcuts': 'Control+Z', title: 'Undo the last edit of the lecture (Ctrl+Z in this panel)', onclick: undo }, '↶ Undo');
    const redoButton = h('button', { type: 'button', id: 'lecture-redo', 'aria-keyshortcuts': 'Control+Shift+Z', title: 'Redo (Ctrl+Shift+Z in this panel)', onclick: redo }, '↷ Redo');
    const list = h('ol', { id: 'lecture-steps', class: 'lecture-steps', 'aria-label': 'The lecture\'s steps (Alt+↑ and Alt+↓ move the focused step)' });
    const empty = h('p', { class: 'hint', id: 'lecture-empty' }, 'No steps yet: choose a scene (the step menu, the sliders) and add it, or start from the built-in tour.');

    // The selected step's words.
    const legend = h('legend', {});
    const title = /** @type {HTMLInputElement} */ (h('input', { id: 'lecture-step-title', type: 'text', maxLength: LECTURE_LIMITS.title }));
    const caption = /** @type {HTMLTextAreaElement} */ (h('textarea', { id: 'lecture-caption', rows: 3, maxLength: LECTURE_LIMITS.caption }));
    const notes = /** @type {HTMLTextAreaElement} */ (h('textarea', { id: 'lecture-notes', rows: 4, maxLength: LECTURE_LIMITS.notes }));
    const section = /** @type {HTMLInputElement} */ (h('input', { id: 'lecture-section', type: 'text', maxLength: LECTURE_LIMITS.title }));
    const panel = /** @type {HTMLSelectElement} */ (h('select', { id: 'lecture-panel' },
      h('option', { value: '' }, 'none'), ...STEP_PANELS.map((p) => h('option', { value: p }, groupLabel(p)))));
    /** @type {HTMLInputElement|HTMLTextAreaElement} the text field the symbols go into */
    let lastField = caption;
    const symbols = h('div', { class: 'lecture-symbols', role: 'group', 'aria-label': 'Insert a symbol at the caret' },
      ...SYMBOLS.map(([sym, words]) => h('button', {
        type: 'button', class: 'lecture-symbol', 'aria-label': `Insert ${words}`, title: words,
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
      commit(setStepField(draft(), selected, 'scene', page.scene()), { announce: `Step ${selected + 1} now shows the scene on the page.` });
    } }, 'Use the scene on the page');
    const field = (/** @type {string} */ id, /** @type {string} */ label, /** @type {Node} */ input, /** @type {string} */ hint = '') =>
      h('div', { class: 'lecture-field' }, h('label', { for: id }, label), hint ? h('span', { class: 'hint' }, ` ${hint}`) : null, input);
    const stepBox = h('fieldset', { id: 'lecture-step', class: 'lecture-step' }, legend,
      field('lecture-step-title', 'Title', title),
      field('lecture-caption', 'Caption', caption, '(what the audience reads; empty: the preset\'s own)'),
      symbols,
      field('lecture-notes', 'Presenter notes', notes, '(only in the presenter\'s window)'),
      field('lecture-section', 'Section', section),
      field('lecture-panel', 'Panel that carries the point', panel),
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
        if (name === 'title' && input.value.trim() === '') { input.value = draft().steps[selected]?.title ?? ''; say('A step needs a title: it is called "Untitled step" until you give it one.'); }
      });
      input.addEventListener('focus', () => { if (input !== panel) lastField = /** @type {HTMLInputElement} */ (input); });
    }
    lectureTitle.addEventListener('input', () => commit(setLectureTitle(draft(), lectureTitle.value), { group: 'lecture title' }));
    lectureTitle.addEventListener('change', () => history.endGroup());

    // What the audience sees: per group, shown, hidden or locked, for the lecture or the selected step.
    const scopeLecture = /** @type {HTMLInputElement} */ (h('input', { type: 'radio', name: 'lecture-rules-scope', id: 'lecture-rules-all', checked: true }));
    const scopeStep = /** @type {HTMLInputElement} */ (h('input', { type: 'radio', name: 'lecture-rules-scope', id: 'lecture-rules-step' }));
    const followLecture = h('button', { type: 'button', id: 'lecture-rules-follow', onclick: () => {
      if (selected >= 0) commit(clearStepRules(draft(), selected), { announce: `Step ${selected + 1} follows the lecture's rules.` });
    } }, 'This step follows the lecture\'s rules');
    const ruleSelects = CONTROL_GROUPS.map((group) => {
      const select = /** @type {HTMLSelectElement} */ (h('select', { id: `lecture-rule-${group}`, 'data-group': group },
        h('option', { value: 'shown' }, 'Shown'), h('option', { value: 'hidden' }, 'Hidden'), h('option', { value: 'locked' }, 'Locked')));
      select.addEventListener('change', () => {
        const step = scopeStep.checked && selected >= 0 ? selected : null;
        commit(setRule(draft(), step, group, /** @type {'shown'|'hidden'|'locked'} */ (select.value)));
      });
      return select;
    });
    for (const radio of [scopeLecture, scopeStep]) radio.addEventListener('change', () => { render(); page.rulesChanged(); });
    const scopeNote = h('p', { class: 'hint', id: 'lecture-rules-note' });
    const rules = /** @type {HTMLDetailsElement} */ (h('details', { id: 'lecture-rules', class: 'lecture-rules' },
      h('summary', {}, 'What the audience sees'),
      h('p', { class: 'hint' }, 'While this part is open the page shows these rules, so you see what the audience will.'),
      h('fieldset', { class: 'lecture-scope' }, h('legend', {}, 'Rules for'),
        h('label', {}, scopeLecture, ' the whole lecture'), ' ', h('label', {}, scopeStep, ' the selected step only')),
      scopeNote,
      h('div', { class: 'lecture-rule-grid' }, ...CONTROL_GROUPS.flatMap((group, i) => [h('label', { for: `lecture-rule-${group}` }, groupLabel(group)), ruleSelects[i]])),
      h('div', { class: 'lecture-row' }, followLecture)));
    rules.addEventListener('toggle', () => page.rulesChanged());

    const row = (/** @type {(Node|string)[]} */ ...nodes) => h('div', { class: 'lecture-row' }, ...nodes);
    root.append(h('div', { class: 'lecture-body' },
      h('p', { class: 'hint' }, 'A lecture of your own: the scenes in your order, with your words. It is kept in this browser as you work; save it to keep it anywhere.'),
      h('div', { class: 'lecture-field' }, h('label', { for: 'lecture-title' }, 'Lecture title'), lectureTitle),
      row(add, h('button', { type: 'button', id: 'lecture-from-tour', onclick: () => {
        commit({ lecture: structuredClone(BUILTIN_LECTURE), messages: [] }, { select: 0, announce: `Copied the built-in tour's ${BUILTIN_LECTURE.steps.length} steps: Undo brings back the lecture before.` });
      } }, 'Start from the built-in tour'), h('button', { type: 'button', id: 'lecture-new', onclick: () => {
        commit({ lecture: emptyLecture(), messages: [] }, { select: -1, announce: 'A new empty lecture: Undo brings back the one before.' });
      } }, 'New empty lecture')),
      row(undoButton, redoButton, h('button', { type: 'button', id: 'lecture-play', onclick: play }, 'Play this lecture'),
        h('button', { type: 'button', id: 'lecture-builtin', onclick: builtin }, 'Back to the built-in tour')),
      row(h('button', { type: 'button', id: 'lecture-save', onclick: save }, 'Save lecture'),
        h('button', { type: 'button', id: 'lecture-open', onclick: () => fileInput.click() }, 'Open lecture…'), fileInput,
        h('button', { type: 'button', id: 'lecture-link', onclick: () => { copyLectureLink(); } }, 'Copy lecture link')),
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
      setText(view.legend, `Step ${selected + 1}: its words`);
      for (const [input, value] of /** @type {[HTMLInputElement|HTMLTextAreaElement|HTMLSelectElement, string][]} */ ([
        [view.title, step.title], [view.caption, step.caption ?? ''], [view.notes, step.notes], [view.section, step.section ?? ''], [view.panel, step.panel ?? ''],
      ])) if (input !== active && input.value !== value) input.value = value;
    }
    const stepScope = view.scopeStep.checked && step;
    const rules = stepScope ? rulesAt(lecture, selected) : lecture.controls;
    setText(view.scopeNote, !stepScope ? 'Every step without rules of its own.'
      : step.controls ? `Step ${selected + 1} has rules of its own.` : `Step ${selected + 1} follows the lecture's rules; a change gives it its own.`);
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
    /** @type {(part: string, text: string, name: string, onclick: () => void, disabled?: boolean) => HTMLButtonElement} */
    const button = (part, text, name, onclick, disabled = false) =>
      h('button', { type: 'button', class: `lecture-${part}`, 'data-part': part, 'aria-label': `${name} step ${i + 1}`, title: name, disabled, onclick: (/** @type {Event} */ e) => { e.stopPropagation(); onclick(); } }, text);
    const li = h('li', {
      tabIndex: 0, 'data-index': String(i), 'data-part': 'item', class: 'lecture-item', 'aria-current': i === selected ? 'true' : null,
      'aria-label': `Step ${label}${i === selected ? ', selected' : ''}`,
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
    h('span', { class: 'lecture-grip', 'aria-hidden': 'true', title: 'Drag to move' }, '⠿'),
    h('span', { class: 'lecture-item-title' }, label),
    h('span', { class: 'lecture-item-buttons' },
      button('open', 'Open', 'Show', () => openStep(i)),
      button('up', '↑', 'Move up', () => move(i, i - 1), i === 0),
      button('down', '↓', 'Move down', () => move(i, i + 1), i === n - 1),
      button('duplicate', 'Duplicate', 'Duplicate', () => commit(duplicateStep(draft(), i), { select: i + 1, focus: i + 1, announce: `Step ${i + 1} duplicated as step ${i + 2}.` })),
      button('delete', 'Delete', 'Delete', () => remove(i))));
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
