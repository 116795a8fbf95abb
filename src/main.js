// The browser shell: finds the page's elements, makes the WebGL2 context and the panels, and wires the
// events to the parts that hold the behaviour: the app (src/app/app.js), the Explore/Practice router
// (src/app/router.js), the staged start (src/app/startup.js) and the keys (src/app/keys.js). Also
// window.demo. The render worker is started first of all (src/render/worker-start.js).
import { started, workerName } from './render/worker-start.js';
import './ui/embed.css';
import './ui/practice.css';
import './ui/print.css';
import './ui/qr-code.css';
import './ui/presenter.css';
import { createApp, noWebGL2 } from './app/app.js';
import { t, tAttr } from './i18n/i18n.js';
import { answerRequest, readyMessage, replyOrigin } from './app/embed-messages.js';
import { connectPresenter } from './app/presenter-sync.js';
import { createGestures } from './app/gestures.js';
import { parseSizeQuery, pixelAt } from './app/input.js';
import { createKeys } from './app/keys.js';
import { DRAFT, DRAFT_KEY, createLectures, lectureQuery, openLectureQuery } from './app/lectures.js';
import { readLecture } from './lecture/format.js';
import { createRouter } from './app/router.js';
import { PUBLIC_ADDRESS_KEY, readPublicAddress, shareAddress } from './app/share-address.js';
import { createStartup, lazy } from './app/startup.js';
import { isPracticeHash } from './practice/link.js';
import { createRenderHome } from './render/worker-graphics.js';
import { fileMesh } from './scene/meshes.js';
import { nextTask } from './render/schedule.js';
import { presetState } from './scene/presets.js';
import { createControlRules } from './ui/control-rules.js';
import { createControls } from './ui/controls.js';
import { h, setHidden } from './ui/dom.js';
import { createEmbed, embedButton, embedSnippet, embedTitle, listenToHost, readEmbedQuery } from './ui/embed.js';
import { createEquation } from './ui/equation.js';
import { createInspector } from './ui/inspector.js';
import { createLectureEditor } from './ui/lecture-editor.js';
import { rulesAt } from './lecture/format.js';
import { encodeHash } from './scene/url.js';
import { createMeshFile } from './ui/mesh-file.js';
import { showFatal, showMessages } from './ui/messages.js';
import { createOverlayKey } from './ui/overlay-key.js';
import { createPictureDescription } from './ui/picture-description.js';
import { describePicture } from './reference/describe.js';
import { SceneBuilder } from './scene/scene.js';
import { createLegend, createMatrixPanel, createStackPanel } from './ui/panels.js';
import { attachPictureDrop, savePicture } from './ui/picture-file.js';
import { createPlayButtons } from './ui/play-button.js';
import { createPredict } from './ui/predict.js';
import { createPresentation } from './ui/presentation.js';
import { createPresenter } from './ui/presenter.js';
import { createPrintView } from './ui/print.js';
import { createQrCode } from './ui/qr-code.js';
import { createSplitLabels } from './ui/split-labels.js';
import { createStagesActivity } from './ui/stages.js';
import { createStepPanel } from './ui/step-panel.js';
import { createLanguageMenu, localize, startLanguage, withoutLanguage } from './ui/language.js';
import { createThemeControl, currentTheme } from './ui/theme.js';
import { createTour } from './ui/tour.js';

/** @typedef {ReturnType<typeof createApp>} App */

/** @param {string} id @returns {HTMLElement} */
const byId = (id) => /** @type {HTMLElement} */ (document.getElementById(id));
/** @param {string} id @returns {HTMLDetailsElement} */
const details = (id) => /** @type {HTMLDetailsElement} */ (byId(id));
const root = document.documentElement;
const canvas = /** @type {HTMLCanvasElement} */ (byId('view'));
const picture = /** @type {HTMLElement} */ (canvas.parentElement);
const layout = /** @type {HTMLElement} */ (document.querySelector('main.layout'));
const messageBox = byId('messages');
const legend = byId('legend');
const exploreLink = /** @type {HTMLAnchorElement} */ (byId('explore-link'));
const practiceLink = byId('practice-link');
/** @param {'localStorage'|'sessionStorage'} name @returns {Storage|null} null where storage is refused */
const storage = (name) => { try { return window[name]; } catch { return null; } };

// The language first: everything below builds its words in it (src/ui/language.js).
const languageMessages = startLanguage({ search: location.search, storage: storage('localStorage'), browser: navigator.languages ?? [] });
localize(document);
createLanguageMenu(byId('language-switch'), {
  storage: storage('localStorage'), search: location.search,
  reload: (search) => location.replace(`${location.pathname}${search}${location.hash}`),
});

const { size: fixedSize, messages: sizeMessages } = parseSizeQuery(location.search);
// ?embed: the picture, its caption and at most one panel, for an iframe (src/ui/embed.js).
const embed = readEmbedQuery(location.search);

// The panels call the app from their events, and the app drives the panels: it is made once they
// exist (below) and they reach it through here; so does the tour's box, for presentation mode, which
// is made once the box holds its button. No event or frame comes before both are made.
const wired = /** @type {{app: App, presentation: ReturnType<typeof createPresentation>, router: ReturnType<typeof createRouter>}} */ ({});
/** @type {string[]} */
const notices = [];
// WebGL2 requires highp in fragment shaders, but a driver that lies would draw wrong highlights silently.
const checkHighp = (/** @type {number} */ precision) => {
  if (precision < 23) {
    notices.push(t('app-highp', { precision: precision || 0 }));
  }
};

// ?size=N draws N buffer pixels in N CSS pixels, whatever the screen.
const pixelRatio = () => (fixedSize ? 1 : window.devicePixelRatio || 1);
/**
 * The fallback: the engine on the page's own context (the render worker has no WebGL2), or null. Its code
 * is loaded only then: with the worker, the page's own script parses no renderer. The context is made once
 * it is here, so the prepare that clears it follows at once (a new WebGL canvas is black).
 * @returns {Promise<import('./render/engine.js').Graphics|null>}
 */
const pageGraphics = async () => {
  const [{ Engine }, { LINE_SHADERS, PHONG_SHADERS }] = await Promise.all([import('./render/engine.js'), import('./render/shaders.js')]);
  const gl = canvas.getContext('webgl2', {
    antialias: false,
    preserveDrawingBuffer: true,
    alpha: false,
    premultipliedAlpha: false,
  });
  if (!gl) return null;
  const highp = gl.getShaderPrecisionFormat(gl.FRAGMENT_SHADER, gl.HIGH_FLOAT);
  checkHighp(highp ? highp.precision : 0);
  // Context loss (a driver reset, too many contexts): keep the state, rebuild every GL resource on restore.
  canvas.addEventListener('webglcontextlost', (event) => {
    event.preventDefault(); // without this the browser never restores the context
    wired.app.contextLost();
  });
  canvas.addEventListener('webglcontextrestored', () => wired.app.contextRestored());
  const engine = new Engine(gl, { phong: PHONG_SHADERS, lines: LINE_SHADERS });
  return {
    draw: (scene, probe) => engine.frame(scene, { probe, pixelRatio: pixelRatio() }),
    isLost: () => engine.isLost(),
    prepare: (scene) => engine.prepare(scene),
    get stats() { return engine.stats; },
    restore: () => engine.restore(),
  };
};
// Where the engine draws: the render worker, or the page (src/render/worker-graphics.js). The canvas names
// its worker for tests (tests/browser/harness.js' inRenderer finds the worker by it).
if (!(started instanceof Error)) canvas.dataset.renderWorker = workerName;
const graphics = createRenderHome({
  startWorker: () => { if (started instanceof Error) throw started; return started; },
  canvas,
  pageGraphics,
  pixelRatio,
  fileMesh,
  noWebGL2: noWebGL2(),
  events: {
    ready: ({ highp }) => checkHighp(highp),
    lost: () => wired.app.contextLost(),
    restored: () => wired.app.contextRestored(),
  },
});

/** The exact link to the current scene: the URL written first. */
// A link carries no language (?lang= is this reader's): the same link opens in each reader's own.
const link = () => { wired.app.flushUrl(); return withoutLanguage(location.href); };

createLegend(legend);
// Theme: the menu beside the links (index.html's inline script set the theme before the first paint); a
// bad ?theme goes to the page's messages; a new theme is drawn again (the scene's background follows it).
const theme = createThemeControl(byId('theme-switch'), {
  root, search: location.search, media: window.matchMedia('(prefers-color-scheme: light)'),
  storage: storage('localStorage'), onChange: () => wired.app.redraw(),
});
const inspector = createInspector(byId('inspector'), {
  marker: byId('marker'),
  redraw: () => wired.app.redraw(),
  equation: byId('pixel-equation'),
});
// The OBJ file door: a button in the controls, and files dropped on the page.
const meshFile = createMeshFile({
  update: (patch) => wired.app.change(patch, { from: 'control' }),
  notify: (messages) => wired.app.notify(messages),
});
// Play: K, and a button in the transform section (and in the tour's box for a step that plays).
const play = createPlayButtons(() => wired.app.play());
// Orbit, zoom and the lights' handles on the canvas (src/app/gestures.js); double-click, 0 or Home, or
// the Reset view button put the camera back where the step's preset has it.
const resetView = () => {
  const { camera } = /** @type {import('./scene/state.js').State} */ (presetState(wired.app.base));
  return wired.app.change({ camera }, { from: 'control' });
};
// What the lecture lets the audience see and touch (src/ui/control-rules.js): a locked camera or lights also
// ignore the picture's gestures.
const controlRules = createControlRules({
  controls: byId('controls'),
  panels: {
    equation: /** @type {HTMLElement} */ (document.querySelector('section.equation')),
    matrices: details('matrices-panel'), stack: details('stack-panel'), inspector: details('inspector-panel'),
  },
});
/** The rules of the lecture's step on the page, or the editor's while it shows them; set once both exist. */
let applyRules = () => {};
const gestures = createGestures({
  getState: () => wired.app.state,
  getScene: () => wired.app.scene,
  // One gesture (a drag, a pinch, a burst of wheel turns) is one undo step; letting go ends it.
  update: (patch) => (controlRules.allows(patch) ? wired.app.change(patch, { from: 'control', group: 'canvas' }) : undefined),
  resetView,
  rect: () => canvas.getBoundingClientRect(),
  size: () => [canvas.width, canvas.height],
});
// Save the picture with its link in the PNG (beside "Copy link"); a dropped picture opens its link like a pasted one.
const savePictureButton = () => h('button', {
  type: 'button', id: 'save-picture', class: 'save-picture',
  title: tAttr('app-save-picture', 'title'),
  onclick: () => {
    savePicture(canvas, link(), 'phong-scene.png')
      .catch((error) => wired.app.report([t('app-save-picture-failed', { error: error.message })]));
  },
}, t('app-save-picture'));
// The room's QR code of the scene's link (src/ui/qr-code.js, src/app/share-address.js): Q, and a button beside
// Leave in presentation mode (placed below) and one in the controls. Not in embed mode, whose host page shares its own address.
const qrCode = embed.on ? null : createQrCode({
  address: (publicAddress) => shareAddress(link(), publicAddress),
  readPublicAddress, storage: storage('localStorage'), storageKey: PUBLIC_ADDRESS_KEY,
});
// The controls and the equation and matrix panels are most of the page's DOM: the start builds them
// after the first frame is drawn (pixels first; the layout keeps their columns' size).
const controls = lazy(() => createControls(byId('controls'), {
  getState: () => wired.app.state,
  // A control's edits of one path join one undo step until endEdit (a slider let go).
  edit: (path, value, words) => wired.app.change(value, { from: 'control', at: path, group: JSON.stringify(path), words }),
  update: (patch) => wired.app.change(patch, { from: 'control' }),
  loadPreset: (name) => wired.app.loadPreset(name),
  link,
  resetView,
  endEdit: () => wired.app.endEdit(),
  reset: (path) => wired.app.reset(path),
  resetAll: () => wired.app.resetAll(),
  undo: () => wired.app.undo(),
  redo: () => wired.app.redo(),
  slots: {
    'mesh-file': meshFile.nodes,
    play: () => [play.button('play')],
    // Beside "Copy link": the picture with the same link inside it.
    'save-picture': () => [savePictureButton()],
    // An <iframe> of this scene in embed mode, to paste into a slide; then the room's QR code, here too so the
    // public address can be set before the lecture.
    embed: () => [...embedButton(() => embedSnippet(link(), embedTitle(wired.app.base))), ...(qrCode ? [qrCode.button('qr-open')] : [])],
  },
}), 'sync');
const equation = lazy(() => createEquation(byId('equation')), 'update');
const matrices = lazy(() => createMatrixPanel(byId('matrices')), 'update');
const stack = lazy(() => createStackPanel(byId('stack')), 'update');
// The look a step sets is also what the picture's description describes (below), never the answer it hides.
/** @type {((state: import('./scene/state.js').State) => import('./scene/state.js').State)|null} */
let pictureLook = null;
const setLook = (/** @type {typeof pictureLook} */ look) => { pictureLook = look; return wired.app.setLook(look); };
// The derivation's stages, a step's activity: what the picture draws at each is the app's look.
const stages = createStagesActivity({
  setLook, base: () => wired.app.base, state: () => wired.app.state, panelNote: byId('matrices-stage'),
});
// Predict, then reveal (a step's activity): the question's picture is a look over the state; the point
// it asks for is the inspector's; the split view's labels go through its mask.
const predict = createPredict({
  setLook,
  state: () => wired.app.state,
  viewport: () => [canvas.width, canvas.height],
  picked: () => /** @type {[number, number]|null} */ (inspector.result()?.pixel ?? null),
  inspect: (x, y) => inspector.select(x, y),
  presenting: () => wired.presentation.on,
  caption: () => byId('caption'), // made by the tour's box, below
  leavingScene: () => wired.router.leavingScene(),
});
const tour = createTour(byId('tour'), {
  loadPreset: (name) => wired.app.loadPreset(name),
  openScene: (scene) => wired.app.openHash(`#${scene}`),
  update: (patch) => wired.app.change(patch, { from: 'control' }),
  present: () => wired.presentation.toggle(true),
  playButton: play.button('tour-play'),
  playing: () => play.on,
  // An embedded step has no tour box to hold an activity: it shows the step's whole M, and its picture at once.
  activities: embed.on ? {} : { stages, predict: predict.activity },
});
// The lecture the tour plays (src/app/lectures.js): the built-in tour, or the one ?lecture= names, which the
// URL's query keeps naming while it plays, so a reload, a shared link and the presenter's window open it too.
/** @param {string|null} value ?lecture='s value, or null to drop it */
const writeLectureQuery = (value) => {
  const search = new URLSearchParams(location.search);
  if (value === null) search.delete('lecture'); else search.set('lecture', value);
  const text = search.toString().replace(/(^|&)(present|presenter)=(?=&|$)/g, '$1$2');
  history.replaceState(history.state, '', `${location.pathname}${text ? `?${text}` : ''}${location.hash}`);
};
const lectures = createLectures({
  onChange: (active) => {
    tour.play(active.steps);
    if (active.query !== lectureQuery(location.search)) writeLectureQuery(active.query);
    wired.app?.redraw();
  },
});
// Presentation mode's button is in the tour's box.
wired.presentation = createPresentation({
  root, button: /** @type {HTMLButtonElement} */ (byId('present')), location, history,
});
const { presentation } = wired;
if (qrCode) byId('leave-presentation').after(qrCode.button('qr-open-present', { short: true, tool: true }));
// The presenter view (src/ui/presenter.js): a second window kept in step with this one, with the notes,
// the next step and a clock (?presenter); here, its button in the tour's box and N. Not in an iframe.
const presenter = embed.on ? null : createPresenter({
  root, tour, app: () => wired.app, tourBox: byId('tour'), connect: connectPresenter, link, notify: (messages) => wired.app.notify(messages),
  // Both windows play one lecture: the other window's, read through the same checks as a file, when it differs.
  lecture: {
    active: () => lectures.active(),
    adopt: (data, source) => {
      const { lecture } = readLecture(data, { name: t('lecture-name-other-window') });
      if (!lecture) return false;
      lectures.play(lecture, /** @type {import('./app/lectures.js').LectureSource} */ (source), source === 'draft' ? DRAFT : null);
      return true;
    },
  },
});
if (embed.on) {
  createEmbed({
    root,
    layout,
    panel: embed.panel,
    panels: {
      caption: byId('caption'), legend, inspector: byId('inspector-panel'), matrices: byId('matrices-panel'),
      equation: /** @type {HTMLElement} */ (document.querySelector('section.equation')),
    },
    href: link,
  });
}

if (fixedSize) {
  canvas.width = canvas.height = fixedSize;
  canvas.style.width = canvas.style.height = `${fixedSize}px`;
  picture.classList.add('fixed-size');
}
// The drawing buffer at the canvas' laid-out size before the app starts: the first frame's shaders and the
// background it clears to at once (app.js prepare) are for that buffer; a ResizeObserver keeps it so.
const resizeCanvas = () => {
  const ratio = window.devicePixelRatio || 1;
  const width = Math.max(1, Math.round(canvas.clientWidth * ratio));
  const height = Math.max(1, Math.round(canvas.clientHeight * ratio));
  if (canvas.width === width && canvas.height === height) return false;
  canvas.width = width;
  canvas.height = height;
  return true;
};
if (!fixedSize) resizeCanvas();

// The panel that carries the step's point: shown beside the picture when presenting, opened under the
// tour's box otherwise, with the caption kept in sight once the panels show the step's scene.
const stepPanel = createStepPanel(root, {
  matrices: details('matrices-panel'), stack: details('stack-panel'), inspector: details('inspector-panel'),
}, { tour: byId('tour'), after: messageBox }, () => tour.steps());
const overlayKey = createOverlayKey(picture);
// The picture in words (src/ui/picture-description.js): the canvas' description, and a polite announcement
// of what a change did once it has settled; a pointer held down (a drag) is one change, told when let go.
// What it describes is what the picture shows: the state through a step's look, and the split's labels as
// the picture wears them (a prediction hides them until it is answered).
const describeBuilder = new SceneBuilder();
const pictureDescription = createPictureDescription({
  description: byId('picture-description'),
  region: byId('picture-announcement'),
  describe: (state, labels) => describePicture(state, { builder: describeBuilder, labels }),
  schedule: (callback, ms) => { const timer = setTimeout(callback, ms); return () => clearTimeout(timer); },
});
/** @type {[string, string]|null} */
let shownLabels = null;
const describeShown = () => {
  if (wired.app) pictureDescription.drawn(pictureLook ? pictureLook(wired.app.state) : wired.app.state, shownLabels);
};
document.addEventListener('pointerdown', () => pictureDescription.hold(true), true);
for (const type of ['pointerup', 'pointercancel']) document.addEventListener(type, () => pictureDescription.hold(false), true);
const showSplitLabels = createSplitLabels(picture);
const splitLabels = predict.labels((labels) => { shownLabels = labels; showSplitLabels(labels); describeShown(); });

// The Practice view (src/ui/practice.js), loaded when first opened: #practice in the URL, or the
// Practice link beside the title.
const loadPractice = () => Promise.all([import('./ui/practice.js'), import('./practice/kinds.js')]);
const router = wired.router = createRouter({
  hash: location.hash,
  isPractice: isPracticeHash,
  loadPractice: () => loadPractice().then(([{ createPractice }, { KINDS }]) => () => createPractice(byId('practice'), {
    kinds: KINDS,
    writeHash: (next) => history.replaceState(null, '', next),
    storage: storage('sessionStorage'),
    link: () => withoutLanguage(location.href),
  })),
  show: (practicing, exploreHref) => {
    setHidden(layout, practicing);
    exploreLink.href = exploreHref;
    for (const [element, on] of /** @type {[HTMLElement, boolean][]} */ ([[exploreLink, !practicing], [practiceLink, practicing]])) {
      if (on) element.setAttribute('aria-current', 'page');
      else element.removeAttribute('aria-current');
    }
  },
  replaceUrl: (hash) => history.replaceState(null, '', hash || location.pathname + location.search),
  openScene: (hash) => wired.app.openHash(hash),
  writeScene: () => wired.app.flushUrl(),
  report: (messages) => wired.app.report(messages),
});

const startup = createStartup({
  requestAnimationFrame: (callback) => requestAnimationFrame(callback),
  nextTask: nextTask(),
  builds: [() => controls.build().pieces, () => equation.build().pieces, () => {
    // Filled with the drawn scene here, in a frame of its own, so the first panel pass finds it shown.
    if (wired.app.scene) matrices.update(wired.app.scene);
    else matrices.build();
    stack.build();
  }],
});

// When the render worker draws, a change's frame is sent to it at once (in a task after the change), not
// at the next animation frame: its picture then comes back, with the panels after it, before that frame,
// and one frame shows the slider, the picture and the numbers together. At most one frame is sent per
// animation frame (a burst of changes between two is one frame), and play turns at the display's rate.
const frameTask = nextTask();
let sentThisFrame = false;
/** @param {() => void} callback */
const sendFrame = (callback) => {
  if (graphics.renderer !== 'worker' || wired.app?.playing || sentThisFrame) { startup.requestFrame(callback); return; }
  sentThisFrame = true;
  requestAnimationFrame(() => { sentThisFrame = false; });
  frameTask(callback);
};

/** @type {[import('./scene/state.js').State, string|null, string]|null} what the tour's box last showed */
let tourShown = null;
/** The tour's box, the step's panel, its stages and its rules, for the scene the panels show. */
const showTour = (/** @type {[import('./scene/state.js').State, string|null, string]} */ ...shown) => {
  tourShown = shown;
  stepPanel.step(tour.update(...shown));
  stages.update();
  qrCode?.follow();
  presenter?.update();
  applyRules();
};
wired.app = createApp({
  afterFrame: startup.afterFrame,
  requestFrame: sendFrame,
  view: {
    controls,
    equation,
    matrices,
    stack: { update: (scene) => { stack.update(scene); stepPanel.reveal(); } },
    inspector,
    tour: {
      update: (state, preset, base) => showTour(state, preset, base),
    },
    legend: (visible) => setHidden(legend, !visible),
    splitLabels,
    openStack: () => { details('stack-panel').open = true; },
    messages: (messages) => showMessages(messageBox, messages),
    playing: (on) => { play.playing(on); tour.playing(on); presenter?.playing(on); },
    fatal: (title, details) => showFatal(byId('fatal'), title, details),
  },
  createGraphics: () => graphics,
  viewport: () => [canvas.width, canvas.height],
  // While Practice is open the address bar holds the exercise's link: the scene's goes to Explore's link.
  writeHash: (hash) => router.writeScene(hash),
  hash: router.sceneHash,
  startMessages: [...languageMessages, ...sizeMessages, ...embed.messages, ...theme.messages],
  notices,
  probe: (scene) => inspector.probe(scene),
  // Each frame's key on the picture and axis letters follow what that frame draws, arrows included.
  drawn: (scene, lookup) => {
    inspector.drawn(scene, lookup);
    overlayKey.update(scene, lookup?.arrows ?? undefined);
    describeShown();
  },
  // The canvas' background follows the page's theme unless the scene fixes it (data-theme: src/ui/theme.js).
  theme: () => currentTheme(),
  // A step that plays by default stays still for a reader who asked for reduced motion (Play still works).
  autoplay: () => !window.matchMedia('(prefers-reduced-motion: reduce)').matches,
});
const app = wired.app;

// "Your lecture" (src/ui/lecture-editor.js): the draft, kept in this browser, played as ?lecture=draft.
const editor = createLectureEditor(details('lecture-editor'), {
  lectures,
  tour,
  scene: () => encodeHash(app.state, app.base),
  openScene: (scene) => app.openHash(`#${scene}`),
  link,
  // After the frame of what the editor opened, so that change's messages do not replace these.
  report: (messages) => { app.settled().then(() => app.report(messages)); },
  storage: storage('localStorage'),
  draftKey: DRAFT_KEY,
  draftQuery: DRAFT,
  rulesChanged: () => applyRules(),
});
/** @type {import('./lecture/format.js').ControlRules} */
const NO_RULES = { hidden: [], locked: [] };
applyRules = () => {
  editor.followStep(tour.at);
  controlRules.apply(editor.previewRules() ?? (lectures.builtin ? NO_RULES : rulesAt(lectures.active().lecture, tour.at)));
};
// Another lecture, or the draft edited while it plays: the box shows its step now, with no change of the scene.
lectures.onChange(() => { if (tourShown) showTour(...tourShown); else applyRules(); });

// The lecture ?lecture= names, once it is fetched or unpacked (the page shows the link's scene meanwhile).
const lectureAsked = lectureQuery(location.search);
if (lectureAsked !== null) {
  openLectureQuery(lectureAsked, { fetch: (url) => fetch(url), href: location.href, storage: storage('localStorage') })
    .then(({ lecture, source, messages }) => {
      if (lecture) {
        lectures.play(lecture, source, lectureAsked);
        // A link with a scene opens that scene, in its step; the lecture's address alone opens its first step.
        if (!router.sceneHash || router.sceneHash === '#') tour.goTo(0);
      } else {
        writeLectureQuery(null);
      }
      if (messages.length > 0) app.settled().then(() => app.report(messages));
    });
}

const keys = createKeys({
  cameraKey: (event) => gestures.key(event),
  inspector,
  tour: presenter?.keys ?? tour,
  presenterView: () => presenter?.open(),
  presenting: () => presentation.on,
  present: () => { if (!embed.on) presentation.toggle(true); },
  qr: () => qrCode?.toggle(),
  leave: () => presentation.leave(),
  play: () => app.play(),
  undo: () => app.undo(),
  redo: () => app.redo(),
  practicing: () => router.on,
});

const inspectAt = (/** @type {PointerEvent|MouseEvent} */ event) => {
  inspector.select(...pixelAt(event, canvas.getBoundingClientRect(), [canvas.width, canvas.height]));
};
canvas.addEventListener('pointerdown', (event) => {
  if (event.button !== 0 || !gestures.down(event)) return;
  canvas.setPointerCapture(event.pointerId);
});
canvas.addEventListener('pointermove', (event) => gestures.move(event));
canvas.addEventListener('pointerup', (event) => { app.endEdit(); if (gestures.up(event) && app.scene) inspectAt(event); });
canvas.addEventListener('pointercancel', (event) => { app.endEdit(); gestures.up(event, true); });
canvas.addEventListener('lostpointercapture', (event) => gestures.up(event, true));
canvas.addEventListener('wheel', (event) => { event.preventDefault(); gestures.wheel(event); }, { passive: false });
canvas.addEventListener('dblclick', resetView);
canvas.addEventListener('click', (event) => {
  if (app.scene && gestures.clickInspects()) inspectAt(event);
});
document.addEventListener('pointerdown', () => keys.pointerDown(), true);
document.addEventListener('focusin', () => keys.focusIn());
// After the focused element's own handlers, so a key it used goes no further.
document.addEventListener('keydown', (event) => {
  keys.keyDown(event, /** @type {HTMLElement|null} */ (document.activeElement), event.target === canvas);
});
// The drawing buffer follows the canvas' laid-out size (unless ?size fixes it).
if (!fixedSize) new ResizeObserver(() => { if (resizeCanvas()) app.redraw(); }).observe(canvas);

// The event's own URLs: a URL write of the previous change may have replaced location.hash since.
window.addEventListener('hashchange', (event) => router.hashChanged(new URL(event.newURL).hash, new URL(event.oldURL).hash));
// The scene's link is written before the Practice link is followed, so Explore comes back to it.
practiceLink.addEventListener('click', () => router.leavingScene());
router.start();
// The URL is written a few times a second at most; write the latest change before the page goes away.
window.addEventListener('pagehide', () => app.flushUrl());
document.addEventListener('visibilitychange', () => { if (document.hidden) app.flushUrl(); });

document.addEventListener('dragover', (event) => event.preventDefault());
// A dropped file goes to its door by its name and type: a lecture (.json), a picture (.png, its own
// listener below), else a mesh (.obj).
document.addEventListener('drop', (event) => { if (!editor.drop(event)) meshFile.drop(event); });
attachPictureDrop(document, { open: (hash) => app.openHash(hash), report: (messages) => app.report(messages) });

// The host page of an iframe drives the scene with postMessage (src/app/embed-messages.js has the
// protocol): the same patches as window.demo.set, through validate(); the page says when it is ready.
const hostDoor = {
  set: (/** @type {unknown} */ patch) => app.change(patch),
  get: () => app.state,
  preset: (/** @type {string} */ name) => app.loadPreset(name),
  step: (/** @type {number} */ at) => { tour.goTo(at); return app.settled(); },
  steps: () => tour.steps().length,
};
if (listenToHost(window, (data) => answerRequest(data, hostDoor), replyOrigin)) {
  app.ready.then(() => window.parent.postMessage(readyMessage(), '*'), () => {});
}

// Print: the handout (src/ui/print.css); the picture as an image, the matrices open, the scene's link.
createPrintView({
  canvas,
  describe: () => t('app-print-picture', { title: byId('step-title').textContent ?? '', caption: byId('caption').textContent ?? '' }),
  link,
  open: [details('matrices-panel')],
});

// Loaded: the panels appear at once in their final fonts (src/app/startup.js).
const filled = startup.filled(app.ready, () => document.fonts?.ready).then(() => { root.classList.remove('filling'); });

/** The automation hook for tests and benchmarks; see docs/maintaining.md. Its set() is the app's change(). */
window.demo = {
  ready: app.ready,
  firstFrame: app.firstFrame,
  /** Resolves once the panels are filled and shown in their fonts: the page's layout after loading. */
  filled,
  get: () => structuredClone(app.state),
  set: (patch) => app.change(patch),
  /** Starts or stops turning the object (toggles without an argument); playing() says whether it turns. */
  play: (on) => app.play(on),
  playing: () => app.playing,
  settled: () => app.settled(),
  /** Whether a drawn picture still waits for its quiet time to be described (src/ui/picture-description.js). */
  describing: () => pictureDescription.waiting(),
  scene: () => structuredClone(app.scene),
  stats: () => app.stats(),
  /** Where the renderer's engine draws: 'worker' (the render worker) or 'main' (the page); null before that is known. */
  get renderer() { return graphics.renderer; },
  messages: () => Array.from(messageBox.children, (li) => li.textContent),
  /** What the pixel inspector shows: the pixel, the GPU's and the reference's colours, the equation's numbers. */
  inspected: () => inspector.result(),
  /** The Practice view: whether it is open, its exercise (plain JSON), its score, and any exercise by seed. */
  practice: {
    on: () => router.on,
    /** Resolves once the view is open with its exercise's pictures drawn. */
    ready: () => router.opened().then(() => router.practice?.drawn()),
    exercise: () => router.practice?.exercise() ?? null,
    score: () => router.practice?.score() ?? null,
    generate: (kind, seed) => loadPractice().then(([, { kindById }]) => kindById(kind).generate(seed)),
  },
};
