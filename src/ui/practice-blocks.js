// The practice view's blocks (src/practice/exercise.js): text, matrices, vectors and pictures, drawn
// from an exercise's plain data. Pictures are drawn by the float64 reference renderer, one per task
// after the text is on screen, so a new exercise shows its words at once.
import { h, matrixSections, needed } from './dom.js';
import { renderPicture } from '../practice/pictures.js';
import { numberList } from '../practice/format.js';
import { t } from '../i18n/i18n.js';

/**
 * @typedef {import('../practice/exercise.js').Block} Block
 * @typedef {import('../practice/exercise.js').PictureSpec} PictureSpec
 * @typedef {{x: number, y: number, label: string, kind?: 'truth'|'answer'}} Mark
 */

/**
 * The exercises' plain text with the lecture's sub- and superscripts: `l_a,1`, `p_eye`, `l_{d,i}` and
 * `(ĥ·n̂)^s` show as l<sub>a,1</sub>, p<sub>eye</sub>, l<sub>d,i</sub> and (ĥ·n̂)<sup>s</sup>.
 * Text stays text (nothing is parsed as HTML).
 * @param {string} text
 * @returns {DocumentFragment}
 */
export function lectureText(text) {
  const fragment = document.createDocumentFragment();
  const pattern = /([_^])(?:\{([^}]*)\}|([A-Za-z0-9]+(?:,[A-Za-z0-9]+)?))/g;
  let at = 0;
  for (const match of String(text).matchAll(pattern)) {
    fragment.append(text.slice(at, match.index), h(match[1] === '_' ? 'sub' : 'sup', {}, match[2] ?? match[3]));
    at = match.index + match[0].length;
  }
  fragment.append(text.slice(at));
  return fragment;
}
const label = lectureText;

/**
 * A matrix given row by row, as a table with its name, so a screen reader reads its rows and columns.
 * @param {string} name
 * @param {string[][]} rows
 */
export function matrixFigure(name, rows) {
  return h('figure', { class: 'practice-matrix' },
    h('figcaption', {}, label(name)),
    h('table', { class: 'matrix', 'aria-label': t('practice-matrix-label', { name, rows: rows.length, columns: rows[0]?.length ?? 0 }) },
      ...matrixSections(rows)));
}

/**
 * Draws pictures one per task; the same spec is drawn once (its pixels are kept).
 * @returns {{draw(canvas: HTMLCanvasElement, spec: PictureSpec, marks?: Mark[]): void, idle(): Promise<void>}}
 */
export function createPictureQueue() {
  /** @type {Map<string, ImageData>} */
  const drawn = new Map();
  /** @type {Array<() => void>} */
  const queue = [];
  let idle = Promise.resolve();
  let finish = () => {};
  const channel = new MessageChannel();
  channel.port1.onmessage = () => {
    const job = queue.shift();
    if (job) job();
    if (queue.length > 0) channel.port2.postMessage(null);
    else finish();
  };
  return {
    draw(canvas, spec, marks = []) {
      canvas.width = canvas.height = spec.size;
      if (queue.length === 0) idle = new Promise((resolve) => { finish = resolve; });
      queue.push(() => {
        if (!canvas.isConnected) return; // a newer exercise replaced it
        const key = JSON.stringify({ ...spec, marks: undefined });
        let pixels = drawn.get(key);
        if (!pixels) {
          const image = renderPicture(spec);
          pixels = new ImageData(new Uint8ClampedArray(image.rgba), image.width, image.height);
          if (drawn.size > 24) drawn.clear();
          drawn.set(key, pixels);
        }
        const context = needed(canvas.getContext('2d'), 'a 2D context for a Practice picture');
        context.putImageData(pixels, 0, 0);
        drawMarks(context, [...(spec.marks ?? []), ...marks], spec.size);
        canvas.dataset.drawn = 'true';
      });
      if (queue.length === 1) channel.port2.postMessage(null);
    },
    idle: () => idle,
  };
}

/**
 * Rings at points of a picture: the truth solid, an answer dashed, each with a dark outline so it
 * shows on a lit and on a dark part of the picture.
 * @param {CanvasRenderingContext2D} context
 * @param {Mark[]} marks
 * @param {number} size
 */
function drawMarks(context, marks, size) {
  const radius = Math.max(4, size * 0.035);
  for (const { x, y, kind } of marks) {
    for (const [width, colour] of [[4, '#000'], [2, kind === 'answer' ? '#ffcf70' : '#7fffa0']]) {
      context.beginPath();
      context.setLineDash(kind === 'answer' ? [3, 3] : []);
      context.lineWidth = /** @type {number} */ (width);
      context.strokeStyle = /** @type {string} */ (colour);
      context.arc(x + 0.5, y + 0.5, radius, 0, 2 * Math.PI);
      context.stroke();
    }
  }
  context.setLineDash([]);
}

/**
 * A picture's canvas, drawn by the queue.
 * @param {ReturnType<typeof createPictureQueue>} pictures
 * @param {PictureSpec} spec
 * @param {string} name what a screen reader hears
 * @param {Mark[]} [marks]
 */
export function pictureCanvas(pictures, spec, name, marks) {
  const canvas = h('canvas', { class: 'practice-picture', role: 'img', 'aria-label': name });
  pictures.draw(canvas, spec, marks);
  return canvas;
}

/**
 * @param {Block} block
 * @param {ReturnType<typeof createPictureQueue>} pictures
 * @param {Mark[]} [marks] drawn over a picture block
 * @returns {Node}
 */
export function blockNode(block, pictures, marks) {
  switch (block?.type) {
    case 'matrix': return matrixFigure(block.label, block.rows);
    case 'vector':
      // A scalar (s) without parentheses.
      return h('p', { class: 'practice-vector' }, label(block.label),
        block.values.length === 1 ? ` = ${block.values[0]}` : ` = (${numberList(block.values)})`);
    case 'picture':
      return h('figure', { class: 'practice-figure' },
        pictureCanvas(pictures, block.picture, block.label, marks), h('figcaption', {}, block.label));
    case 'text': return h('p', {}, lectureText(block.text));
    default: return h('p', {}, String(/** @type {any} */ (block)?.text ?? ''));
  }
}
