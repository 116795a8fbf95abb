// The key on the picture: which colour is which line (src/scene/overlay-key.js says what a frame
// draws), in the picture's lower-right corner, and each axis' letter at its tip, moved every frame so
// it follows an orbit. Real text in the canvas' positioned box, placed in fractions of the picture, so
// it is crisp at any size, follows any resize and is read by screen readers like the page's other text.
import { tAttr } from '../i18n/i18n.js';
import { h, setHidden } from './dom.js';
import { axisLabels, keyEntries } from '../scene/overlay-key.js';
import './overlay-key.css';

/** CSS px: the narrowest picture the key is shown on. */
const MIN_KEY_PICTURE = 280;
const css = (/** @type {readonly number[]} */ c) => `rgb(${c.map((x) => Math.round(x * 255)).join(' ')})`;

/**
 * @param {HTMLElement} box the canvas' positioned box
 * @returns {{update: (scene: import('../scene/scene.js').Scene, arrows?: {origin: number[], direction: number[]}[]|null) => void}}
 *   update: called with each frame's scene and the inspector's arrows drawn in it
 */
export function createOverlayKey(box) {
  const key = h('div', { class: 'overlay-key', id: 'overlay-key', role: 'group', 'aria-label': tAttr('controls-overlay-key', 'aria-label') });
  const list = h('ul', {});
  key.append(list);
  const letters = h('div', { class: 'axis-labels', 'aria-label': tAttr('controls-axis-letters', 'aria-label'), role: 'group' });
  key.hidden = letters.hidden = true;
  box.insertBefore(letters, box.querySelector('.fatal'));
  box.insertBefore(key, box.querySelector('.fatal'));
  // On a picture too small to spare its corner (an embed, ?size=160) the key would cover it: it hides
  // there (the controls' legends still say the colours), and the letters stay.
  new ResizeObserver(([entry]) => key.classList.toggle('too-small', entry.contentRect.width < MIN_KEY_PICTURE)).observe(box);
  let shownKey = '';
  /** @type {HTMLElement[]} */
  const pool = [];
  return {
    update(scene, arrows = null) {
      const entries = keyEntries(scene, arrows);
      const signature = JSON.stringify(entries);
      if (signature !== shownKey) {
        shownKey = signature;
        list.replaceChildren(...entries.map(({ id, swatches, text, named, dashed }) => h('li', { 'data-key': id },
          ...swatches.flatMap(({ name, color }) => [h('span', {
            class: dashed ? 'key-line dashed' : 'key-line', style: `--line: ${css(color)}`, 'aria-hidden': 'true',
          }), named ? `${name} ` : '']), `${named ? '' : ' '}${text}`)));
        setHidden(key, entries.length === 0);
      }
      const labels = axisLabels(scene);
      while (pool.length < labels.length) pool.push(letters.appendChild(h('span', { class: 'axis-label' })));
      labels.forEach(({ text, set, left, top, color }, i) => {
        const el = pool[i];
        if (el.textContent !== text) el.textContent = text;
        if (el.dataset.set !== set) el.dataset.set = set;
        const style = `left: ${(left * 100).toFixed(2)}%; top: ${(top * 100).toFixed(2)}%; color: ${css(color)}`;
        if (el.getAttribute('style') !== style) el.setAttribute('style', style);
        if (el.hidden) el.hidden = false;
      });
      for (let i = labels.length; i < pool.length; i++) if (!pool[i].hidden) pool[i].hidden = true;
      setHidden(letters, labels.length === 0);
    },
  };
}
