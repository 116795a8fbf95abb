// The panel that carries a tour step's point (src/scene/tour.js' `panel`): the step names it on the
// page's root (data-step-panel), so presentation mode shows it beside the picture (src/style.css), and
// entering the step opens it and places it right under the tour's box, so the caption and the panel
// are read together. A notes panel (the matrices, the stack listing) moves there in the DOM (and back
// to its place when the step is left), so the reading and focus order follow what is seen; the
// inspector stays under the picture. The caption is never scrolled away: entering a step scrolls its
// column back to the tour's box if it is out of sight; the page itself never scrolls, so the picture
// stays where it is.

/**
 * @param {HTMLElement} root the element that gets data-step-panel (the <html>)
 * @param {Record<import('../scene/tour.js').StepPanel, HTMLDetailsElement>} panels
 * @param {{tour: HTMLElement, after: HTMLElement}} place tour: the tour's box, kept in sight; after: the
 *   element a notes panel is placed after (the messages under the tour's box)
 * @param {() => {panel?: import('../scene/tour.js').StepPanel}[]} steps the lecture's steps, as played
 * @returns {{step(at: number): void, reveal(): void}} step: the tour shows step `at` (0-based);
 *   reveal: the panels show the step's scene, so the step's panel has its final place and size
 */
export function createStepPanel(root, panels, { tour, after }, steps) {
  const column = after.parentElement;
  /** Where each notes panel lives when no step names it: a marker left in its place. */
  const homes = new Map();
  for (const panel of Object.values(panels)) {
    if (panel.parentElement !== column) continue;
    const home = document.createComment(`${panel.id}'s place`);
    panel.before(home);
    homes.set(panel, home);
  }
  let shown = -1;
  /** @type {HTMLDetailsElement|null} the panel placed under the tour for the current step */
  let placed = null;
  let due = false;
  return {
    step(at) {
      if (at === shown) return;
      shown = at;
      due = true;
      const name = steps()[at]?.panel;
      if (name) root.dataset.stepPanel = name; else delete root.dataset.stepPanel;
      const panel = name ? panels[name] : null;
      if (placed && placed !== panel) homes.get(placed).after(placed);
      placed = null;
      if (!panel) return;
      panel.open = true;
      if (homes.has(panel)) {
        if (after.nextElementSibling !== panel) after.after(panel);
        placed = panel;
      }
    },
    reveal() {
      if (!due) return;
      due = false;
      const scroller = scrollerOf(tour);
      if (!scroller) return; // a phone's single column: the page scrolls, under the sticky picture
      const box = tour.getBoundingClientRect();
      const view = scroller.getBoundingClientRect();
      if (box.top < view.top || box.top >= view.bottom) scroller.scrollTop += box.top - view.top;
    },
  };
}

/**
 * The element itself or its nearest ancestor that scrolls its content, short of the page.
 * @param {HTMLElement} element
 * @returns {HTMLElement|null}
 */
function scrollerOf(element) {
  /** @type {HTMLElement|null} */
  let el = element;
  for (; el && el !== document.body && el !== document.documentElement; el = el.parentElement) {
    if (/(auto|scroll)/.test(getComputedStyle(el).overflowY)) return el;
  }
  return null;
}
