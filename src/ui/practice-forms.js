// The practice view's answer forms (src/practice/exercise.js Form): a grid of typed numbers, three
// channels, a choice of pictures, or a point in a picture. Each is a native form: Enter in a field or
// the Check button submits; the point is set with a click or, from the keyboard, with the arrow keys
// (Shift: 10 pixels) and Enter. What was typed reaches the checker as text (src/practice/parse.js reads it).
import { h, matrixSections } from './dom.js';
import { pictureCanvas } from './practice-blocks.js';
import { numberForms } from '../practice/parse.js';
import { decimalSeparator, t } from '../i18n/i18n.js';

/**
 * @typedef {import('../practice/exercise.js').Form} Form
 * @typedef {import('../practice/exercise.js').Answer} Answer
 * @typedef {import('./practice-blocks.js').Mark} Mark
 * @typedef {ReturnType<typeof import('./practice-blocks.js').createPictureQueue>} Pictures
 *
 * @typedef {object} AnswerForm
 * @property {HTMLFormElement} node
 * @property {() => void} focus puts the focus on the form's first control
 * @property {() => Mark[]} marks the answer's mark on a picture (the point form's), for the solution
 */

/**
 * Splits pasted text into numbers' texts: spaces, commas between numbers, semicolons, brackets and newlines
 * separate. In a comma locale a comma between digits is a decimal comma (0,5), and only a comma before a
 * space separates.
 */
const pastedCells = (/** @type {string} */ text) => text.replace(/[[\]()]/g, ' ')
  .split(decimalSeparator() === ',' ? /[\s;]+|,(?=\s|$)/ : /[\s;]+|,(?=\s|$)|,\s*/).filter((part) => part !== '');

/**
 * @param {Form} form
 * @param {{submit(answer: Answer): void, pictures: Pictures, id: string, buttons?: Node[]}} options id: a prefix for
 *   element ids; buttons: more buttons beside Check (Hint, Show the answer)
 * @returns {AnswerForm}
 */
export function createAnswerForm(form, { submit, pictures, id, buttons = [] }) {
  const check = h('button', { type: 'submit', class: 'practice-check' }, t('practice-check'));
  /** @type {() => Answer} */
  let read = () => ({ type: 'choice', id: '' });
  /** @type {HTMLElement[]} */
  let body = [];
  /** @type {() => HTMLElement|null} */
  let first = () => check;
  let marks = () => /** @type {Mark[]} */ ([]);

  if (form.type === 'matrix') {
    const n = form.size;
    const name = form.label.split(' ')[0] || t('practice-parse-answer');
    const cells = Array.from({ length: n }, (_, r) => Array.from({ length: n }, (_, c) => h('input', {
      type: 'text', inputMode: 'text', autocomplete: 'off', spellcheck: false, size: 5, class: 'practice-cell',
      id: `${id}-${r}-${c}`, 'aria-label': t('practice-cell-label', { name, row: r + 1, column: c + 1 }),
    })));
    // Nine numbers pasted into one cell (a matrix copied from notes) fill the grid from there.
    cells.flat().forEach((cell, at, all) => cell.addEventListener('paste', (event) => {
      const parts = pastedCells(event.clipboardData?.getData('text') ?? '');
      if (parts.length < 2 || parts.length > all.length - at) return;
      event.preventDefault();
      parts.forEach((/** @type {string} */ part, /** @type {number} */ k) => { all[at + k].value = part; });
    }));
    read = () => ({ type: 'matrix', cells: cells.map((row) => row.map((cell) => cell.value)) });
    first = () => cells[0][0];
    body = [
      h('table', { class: 'matrix matrix-input', 'aria-label': form.label },
        ...matrixSections(cells)),
      h('p', { class: 'hint' }, t('practice-cells-hint', { forms: numberForms(), count: n * n })),
    ];
    if (form.shortcuts?.length) {
      body.push(h('p', { class: 'practice-shortcuts', role: 'group', 'aria-label': t('practice-shortcuts') },
        `${t('practice-shortcuts-lead')} `,
        ...form.shortcuts.map((s) => h('button', { type: 'button', onclick: () => submit({ type: 'shortcut', id: s.id }) }, s.label))));
    }
  } else if (form.type === 'rgb') {
    const channels = ['red', 'green', 'blue'].map((channel) => h('input', {
      type: 'text', inputMode: 'text', autocomplete: 'off', spellcheck: false, size: 6, class: 'practice-cell',
      id: `${id}-${channel}`,
    }));
    const scale = h('select', { id: `${id}-scale` },
      h('option', { value: '1' }, t('practice-scale-1')), h('option', { value: '255' }, t('practice-scale-255')));
    read = () => ({ type: 'rgb', channels: channels.map((c) => c.value), scale: scale.value === '255' ? 255 : 1 });
    first = () => channels[0];
    body = [
      h('p', { class: 'practice-rgb' },
        ...['red', 'green', 'blue'].flatMap((channel, i) => [h('label', { for: channels[i].id }, `${t(`practice-rgb-${channel}`)} `), channels[i], ' ']),
        h('label', { for: scale.id }, `${t('practice-scale')} `), scale),
      h('p', { class: 'hint' }, t('practice-channels-hint', { forms: numberForms() })),
    ];
  } else if (form.type === 'choice') {
    const name = `${id}-choice`;
    const radios = form.options.map((option) => h('input', { type: 'radio', name, value: option.id, id: `${name}-${option.id}` }));
    read = () => ({ type: 'choice', id: radios.find((r) => r.checked)?.value ?? '' });
    first = () => radios[0];
    body = [h('div', { class: 'practice-choices' }, ...form.options.map((option, i) => h('label', { class: 'practice-choice', for: radios[i].id },
      pictureCanvas(pictures, option.picture, t('practice-picture', { name: option.label })),
      h('span', {}, radios[i], ` ${option.label}`))))];
  } else if (form.type === 'point') {
    const size = form.picture.size;
    /** @type {{x: number, y: number}|null} */
    let point = null;
    const where = h('p', { class: 'hint', 'aria-live': 'polite' }, t('practice-point-how'));
    const canvas = pictureCanvas(pictures, form.picture, t('practice-point-picture', { label: form.label }));
    canvas.tabIndex = 0;
    canvas.setAttribute('aria-keyshortcuts', 'ArrowUp ArrowDown ArrowLeft ArrowRight Enter');
    const show = () => {
      pictures.draw(canvas, form.picture, marks());
      if (!point) return;
      where.textContent = t('practice-point-at', { x: point.x, y: point.y, size });
    };
    marks = () => (point ? [{ ...point, label: t('practice-point-mark'), kind: 'answer' }] : []);
    canvas.addEventListener('click', (event) => {
      const rect = canvas.getBoundingClientRect();
      const x = Math.floor(((event.clientX - rect.left) / rect.width) * size);
      const y = Math.floor(((event.clientY - rect.top) / rect.height) * size);
      point = { x: Math.min(size - 1, Math.max(0, x)), y: Math.min(size - 1, Math.max(0, y)) };
      show();
      submit(read());
    });
    canvas.addEventListener('keydown', (event) => {
      const step = event.shiftKey ? 10 : 1;
      const move = { ArrowLeft: [-step, 0], ArrowRight: [step, 0], ArrowUp: [0, -step], ArrowDown: [0, step] }[event.key];
      if (event.key === 'Enter' || event.key === ' ') {
        event.preventDefault();
        submit(read());
        return;
      }
      if (!move) return;
      event.preventDefault();
      const from = point ?? { x: size >> 1, y: size >> 1 };
      point = { x: Math.min(size - 1, Math.max(0, from.x + move[0])), y: Math.min(size - 1, Math.max(0, from.y + move[1])) };
      show();
    });
    read = () => ({ type: 'point', x: point?.x ?? NaN, y: point?.y ?? NaN });
    first = () => canvas;
    body = [h('div', { class: 'practice-point' }, canvas), where];
  }

  const node = h('form', { class: 'practice-form', 'aria-label': form.label, onsubmit: (/** @type {SubmitEvent} */ event) => { event.preventDefault(); submit(read()); } },
    h('p', { class: 'practice-form-label' }, form.label), ...body, h('p', { class: 'practice-buttons' }, check, ...buttons));
  return { node, focus: () => first()?.focus(), marks: () => marks() };
}
