// The panel that carries a tour step's point (src/scene/tour.js' `panel`): the step names it on the
// page's root (data-step-panel), so presentation mode shows it beside the picture (src/style.css), and
// entering the step opens it and scrolls it into view inside its own column; the page itself never
// scrolls, so the picture stays where it is.
import { STEPS } from '../scene/tour.js';

/**
 * @param {HTMLElement} root the element that gets data-step-panel (the <html>)
 * @param {Record<import('../scene/tour.js').StepPanel, HTMLDetailsElement>} panels
 * @returns {{step(at: number): void, reveal(): void}} step: the tour shows step `at` (0-based);
 *   reveal: the panels show the step's scene, so the step's panel has its final place and size
 */
export function createStepPanel(root, panels) {
  let shown = -1;
  /** @type {HTMLDetailsElement|null} the panel to scroll into view once the panels are filled */
  let due = null;
  return {
    step(at) {
      if (at === shown) return;
      shown = at;
      const name = STEPS[at]?.panel;
      if (name) root.dataset.stepPanel = name; else delete root.dataset.stepPanel;
      if (!name) return;
      panels[name].open = true;
      due = panels[name];
    },
    reveal() {
      if (!due) return;
      const panel = due;
      due = null;
      const scroller = scrollerOf(panel);
      if (!scroller) return; // a phone's single column: the page scrolls, under the sticky picture
      if (scroller === panel) { panel.scrollTop = 0; return; }
      // As little as shows all of it, and never past its top (a tall panel's top goes to the column's top).
      const box = panel.getBoundingClientRect();
      const column = scroller.getBoundingClientRect();
      const top = box.top - column.top;
      const below = box.bottom - column.bottom;
      if (top < 0 || below > 0) scroller.scrollTop += top < 0 ? top : Math.min(top, below);
    },
  };
}

/** The element itself or its nearest ancestor that scrolls its content, short of the page. */
function scrollerOf(element) {
  for (let el = element; el && el !== document.body && el !== document.documentElement; el = el.parentElement) {
    if (/(auto|scroll)/.test(getComputedStyle(el).overflowY)) return el;
  }
  return null;
}
