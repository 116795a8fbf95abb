// A tour step's own work, in the tour's box (src/scene/tour.js' `activity`): the stages of a derivation
// stepped through one factor at a time, a prediction asked before the picture is shown. Next and
// Previous (their buttons, the arrow keys, a clicker's Page Down and Page Up) go to the step's activity
// first, as a slide's builds take the clicker's presses before the next slide: a press the activity
// uses (a stage, a reveal) stays on the step. Entering a step, or resetting it, starts its activity
// afresh; an edit of the step's scene does not.
import { setHidden } from './dom.js';

/**
 * One kind of activity, made once by main.js and entered for each step that names it.
 * @typedef {object} Activity
 * @property {(step: import('../scene/tour.js').TourStep, box: HTMLElement, byTour: boolean) => void} enter the
 *   tour shows the step from its start: build the activity into `box` (empty and shown); byTour: the tour
 *   itself moved there (Next, Previous, Reset), not a link or the step menu
 * @property {(delta: number) => boolean} beat Next (1) or Previous (−1) was pressed: true if the activity
 *   used the press (the tour then stays on the step)
 * @property {() => void} leave the tour left the step: undo whatever the activity holds outside its box
 */

/**
 * @param {HTMLElement} box the element in the tour's box that holds the current step's activity
 * @param {Partial<Record<import('../scene/tour.js').StepActivity, Activity>>} kinds
 * @param {() => import('../lecture/play.js').PlayStep[]} steps the lecture's steps, as played
 */
export function createStepActivities(box, kinds, steps) {
  /** @type {Activity|null} */
  let current = null;
  let shown = -1;

  /** @param {number} at @param {boolean} byTour */
  const enter = (at, byTour) => {
    current?.leave();
    box.replaceChildren();
    const step = steps()[at];
    const name = step?.activity;
    current = (name && kinds[name]) || null;
    setHidden(box, !current);
    shown = at;
    // An activity reads the step as the tour's: a step made from a preset and changed is its preset's.
    if (current && step) current.enter({ preset: step.preset ?? step.base, title: step.title, values: step.values ?? [] }, box, byTour);
  };

  return {
    /**
     * The tour shows step `at` (0-based): a step entered anew starts its activity.
     * @param {number} at
     * @param {boolean} [byTour] whether the tour's own Next or Previous moved there
     */
    step(at, byTour = false) {
      if (at !== shown) enter(at, byTour);
    },
    /** Another lecture is played: the step shown is left, and the next one shown is entered anew. */
    reset() {
      current?.leave();
      current = null;
      box.replaceChildren();
      setHidden(box, true);
      shown = -1;
    },
    /** The current step was reset (its preset loaded again) from the tour: its activity starts again too. */
    restart() {
      if (shown >= 0) enter(shown, true);
    },
    /**
     * Next or Previous: whether the step's activity used it.
     * @param {number} delta 1 or −1
     */
    beat(delta) {
      return current?.beat(delta) ?? false;
    },
  };
}
