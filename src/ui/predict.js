// Predict, then reveal: the tour's 'predict' activity (src/ui/step-activity.js). Entering such a step
// through the tour, its box asks first (a point on the picture, a half of the split view, or one of a few
// pictures) while the picture is drawn so as not to give the answer away: a look over the state
// (app.setLook), the split view's labels neutral and the caption, which explains the answer, veiled.
// The answer is judged by the Practice kind's own check() (src/practice/predict.js builds the question
// from the step's scene) and shown in Practice's words; a right answer, or Reveal, shows the picture.
// In presentation mode the next Next (a clicker's Page Down) reveals, so a class can predict aloud;
// elsewhere Next moves on, as everywhere in the tour, and the box says so. A step opened by a link
// (its reference picture, a shared scene) shows the picture at once and offers to ask.
// The questions and Practice's pictures load with Practice's own code, when a prediction is first asked.
import './predict.css';
import { h, setHidden } from './dom.js';
import { predictionOf } from '../practice/predictions.js';
import { t } from '../i18n/i18n.js';

/**
 * @typedef {import('../scene/state.js').State} State
 * @typedef {import('../practice/exercise.js').Exercise} Exercise
 * @typedef {import('../practice/exercise.js').Answer} Answer
 * @typedef {import('../practice/predictions.js').Prediction} Prediction
 * @typedef {import('./step-activity.js').Activity} Activity
 * @typedef {(labels: [string, string]|null) => void} LabelSplit
 */

/** Practice's code and the questions, loaded once. */
const loadParts = () => Promise.all([
  import('../practice/predict.js'), import('./practice-blocks.js'), import('./practice-forms.js'), import('./practice.js'),
]).then(([questions, blocks, forms, practice]) => ({ questions, blocks, forms, practice }));
/** @type {ReturnType<typeof loadParts>|null} */
let parts = null;
const partsLoaded = () => (parts ??= loadParts());

/**
 * @param {object} page
 * @param {(look: ((state: State) => State)|null) => unknown} page.setLook what the picture draws of the state
 * @param {() => State} page.state the state shown now
 * @param {() => [number, number]} page.viewport the picture's pixels
 * @param {() => [number, number]|null} page.picked the point on the picture the inspector has (its pixels, y from the top)
 * @param {(x: number, y: number) => void} page.inspect puts the inspector's point there (the revealed highlight)
 * @param {() => boolean} page.presenting
 * @param {() => HTMLElement} page.caption the step's caption, which explains the answer
 * @param {() => void} page.leavingScene called before a link to Practice is followed (the scene's link is written)
 * @returns {{activity: Activity, labels(set: LabelSplit): LabelSplit, asking(): boolean}} the activity
 *   (it asks at once when the tour itself enters the step; a link shows the picture and offers to ask);
 *   labels: the split view's labels through the question's mask; asking: a question is up, not revealed
 */
export function createPredict(page) {
  let entry = 0; // which entering of a step the box belongs to: a late load for an old one is dropped
  let asking = false;
  /** @type {[string, string]|null} the split's labels as the frame gave them */
  let labels = null;
  /** @type {[string, string]|null|undefined} the labels shown instead while asking (undefined: the frame's) */
  let mask;
  /** @type {LabelSplit} */
  let setLabels = () => {};
  const showLabels = () => setLabels(mask === undefined ? labels : labels && mask);

  /** @type {{prediction: Prediction, box: HTMLElement, preset: string}|null} */
  let current = null;
  /** @type {{reveal(): void}|null} the question shown now */
  let question = null;

  const veil = (/** @type {boolean} */ on) => {
    const caption = page.caption();
    caption.classList.toggle('predict-veiled', on);
    if (on) caption.setAttribute('aria-hidden', 'true');
    else caption.removeAttribute('aria-hidden');
    // aria-hidden does not keep a caption out of a description that names it (the canvas'): drop it there.
    for (const el of document.querySelectorAll(on ? `[aria-describedby~="${caption.id}"]` : '[data-veiled-describedby]')) {
      if (on) el.setAttribute('data-veiled-describedby', el.getAttribute('aria-describedby') ?? '');
      const ids = on ? (el.getAttribute('aria-describedby') ?? '').split(/\s+/).filter((id) => id !== caption.id) : [el.getAttribute('data-veiled-describedby') ?? ''];
      el.setAttribute('aria-describedby', ids.join(' '));
      if (!on) el.removeAttribute('data-veiled-describedby');
    }
  };

  /** The picture, the labels and the caption as the step has them. */
  const unmask = () => {
    if (asking) page.setLook(null);
    asking = false;
    mask = undefined;
    showLabels();
    veil(false);
  };

  /** "Practise this": the kind's exercises in Practice. */
  const practiseLink = (/** @type {Prediction} */ prediction) => h('a', {
    class: 'predict-practise', href: `#practice=${prediction.kind}`, onclick: () => page.leavingScene(),
  }, t('predict-practise'));

  /** A step opened by a link: its picture at once, and the offer to ask. */
  function offer() {
    const { prediction, box } = /** @type {NonNullable<typeof current>} */ (current);
    box.replaceChildren(h('p', { class: 'predict-offer' },
      h('button', { type: 'button', class: 'predict-ask', onclick: () => ask(true) }, t('predict-ask')),
      h('span', { class: 'hint' }, t('predict-ask-hint')), practiseLink(prediction)));
  }

  /**
   * Asks the step's question: the picture before the reveal, then the question once Practice's code is in.
   * @param {boolean} focus whether the question takes the focus (asked for by a button)
   */
  function ask(focus) {
    const { prediction, box, preset } = /** @type {NonNullable<typeof current>} */ (current);
    asking = true;
    page.setLook(prediction.look);
    mask = prediction.labels;
    showLabels();
    veil(true);
    const at = entry;
    const feedback = h('div', { class: 'practice-feedback predict-feedback', role: 'status', 'aria-live': 'polite' });
    const answer = h('div', { class: 'predict-answer', 'aria-live': 'polite' });
    const reveal = h('button', { type: 'button', class: 'predict-reveal' },
      t('predict-reveal'), h('span', { class: 'present-only' }, ' (→)'));
    const how = h('p', { class: 'hint predict-how' },
      h('span', { class: 'present-only' }, t('predict-how-presenting')),
      h('span', { class: 'working-only' }, t('predict-how')));
    const words = h('p', { class: 'predict-question' }, prediction.question);
    const area = h('div', { class: 'predict-area' }, h('p', { class: 'hint' }, t('predict-loading')));
    const section = h('section', { class: 'predict', 'aria-labelledby': 'predict-heading' },
      h('h3', { id: 'predict-heading', class: 'predict-title', tabIndex: -1 }, t('predict-title')),
      words,
      // Reveal before the answer's controls: on a projector it stays in sight above the pictures.
      h('p', { class: 'predict-buttons' }, reveal, practiseLink(prediction)),
      area, feedback, how, answer);
    box.replaceChildren(section);
    const heading = /** @type {HTMLElement} */ (box.querySelector('#predict-heading'));
    if (focus) heading.focus();

    /** @type {Exercise|null} the question as judged: built when it is answered, for a point */
    let exercise = null;
    /** @type {Awaited<ReturnType<typeof loadParts>>|null} */
    let loaded = null;
    let revealed = false;

    const showAnswer = () => {
      if (!loaded) return;
      const { questions } = loaded;
      let text;
      /** @type {(Node|string)[]} */
      let more = [];
      if (prediction.ask === 'point') {
        const built = questions.highlightQuestion(page.state(), page.viewport());
        text = 'errors' in built ? built.errors[0] : questions.answerText(built);
        if (!('errors' in built)) {
          const { x, y } = built.key.max;
          more = [' ', h('button', { type: 'button', class: 'predict-inspect', onclick: () => page.inspect(Math.floor(x), Math.floor(y)) }, t('predict-inspect'))];
        }
      } else {
        text = exercise ? questions.answerText(exercise) : '';
      }
      answer.replaceChildren(h('p', {}, h('strong', {}, `${t('predict-answer')} `), loaded.blocks.lectureText(text), ...more),
        h('p', { class: 'hint working-only' }, t('predict-caption-why')));
    };

    const doReveal = () => {
      if (revealed || at !== entry) return;
      revealed = true;
      unmask();
      reveal.disabled = true;
      section.classList.add('revealed');
      setHidden(how, true);
      showAnswer();
    };
    reveal.addEventListener('click', doReveal);
    question = { reveal: doReveal };

    /** @param {Answer} given */
    const judged = (given) => {
      if (!loaded || at !== entry) return;
      const { questions, practice } = loaded;
      let verdict;
      if (prediction.ask === 'point') {
        const built = questions.highlightQuestion(page.state(), page.viewport());
        verdict = 'errors' in built ? { right: false, message: built.errors[0], errors: built.errors } : questions.judge(built, given);
      } else {
        verdict = questions.judge(/** @type {Exercise} */ (exercise), given);
      }
      const outcome = verdict.errors?.length ? 'unread' : verdict.right ? 'right' : 'wrong';
      feedback.className = `practice-feedback predict-feedback ${outcome}`;
      feedback.replaceChildren(...practice.verdictNodes(verdict, t('predict-again')));
      if (verdict.right) doReveal();
    };

    partsLoaded().then((ready) => {
      if (at !== entry) return;
      loaded = ready;
      const { questions, blocks, forms } = ready;
      words.replaceChildren(blocks.lectureText(prediction.question)); // s as an exponent, as Practice writes it
      if (prediction.ask === 'point') {
        const where = h('p', { class: 'hint' }, t('predict-point-how'));
        const check = h('button', { type: 'button', class: 'predict-check', onclick: () => {
          const point = page.picked();
          // The inspector's pixel, at its centre: the kind measures from pixel centres.
          judged(point ? { type: 'point', x: point[0] + 0.5, y: point[1] + 0.5 } : { type: 'point', x: NaN, y: NaN });
        } }, t('predict-check-point'));
        area.replaceChildren(where, h('p', { class: 'predict-buttons' }, check));
      } else if (prediction.ask === 'half') {
        exercise = questions.choiceQuestion(preset, page.state());
        const form = /** @type {import('../practice/exercise.js').ChoiceForm} */ (/** @type {Exercise} */ (exercise).form);
        area.replaceChildren(h('p', { class: 'predict-buttons predict-halves', role: 'group', 'aria-label': form.label },
          ...form.options.map((o) => h('button', { type: 'button', class: 'predict-half', onclick: () => judged({ type: 'choice', id: o.id }) },
            `${o.label[0].toUpperCase()}${o.label.slice(1)}`))));
      } else {
        exercise = questions.choiceQuestion(preset);
        const pictures = blocks.createPictureQueue();
        const form = forms.createAnswerForm(/** @type {Exercise} */ (exercise).form, { submit: judged, pictures, id: 'predict' });
        area.replaceChildren(form.node);
      }
      if (revealed) showAnswer();
    }, () => {
      if (at === entry) area.replaceChildren(h('p', {}, t('predict-load-failed')));
    });
  }

  /** @type {Activity} */
  const activity = {
    enter(step, box, byTour) {
      entry += 1;
      question = null;
      const prediction = predictionOf(step.preset);
      if (!prediction) {
        setHidden(box, true);
        current = null;
        return;
      }
      current = { prediction, box, preset: step.preset };
      if (byTour) ask(false);
      else offer();
    },
    beat(delta) {
      // Presenting, the next press is the instructor's reveal; a reveal takes one press only.
      if (delta > 0 && asking && question && page.presenting()) {
        question.reveal();
        return true;
      }
      return false;
    },
    leave() {
      entry += 1;
      unmask();
      current = null;
      question = null;
    },
  };

  return {
    activity,
    labels(set) {
      setLabels = set;
      return (next) => {
        labels = next;
        showLabels();
      };
    },
    asking: () => asking,
  };
}
