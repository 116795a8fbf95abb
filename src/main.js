// The browser shell: finds the page's elements, makes the WebGL2 context and the panels, and wires
// the events to the app (src/app/app.js), which holds all the behaviour. Also window.demo.
import { createApp } from './app/app.js';
import { historyKey, inspectorMove, pageKey, parseSizeQuery, pixelAt } from './app/input.js';
import { createGestures } from './app/gestures.js';
import { presetState } from './scene/presets.js';
import { stepOf } from './scene/tour.js';
import { FrameRenderer } from './render/frame-renderer.js';
import { nextTask } from './render/schedule.js';
import { LINE_SHADERS, PHONG_SHADERS } from './render/shaders.js';
import { createControls } from './ui/controls.js';
import { h, setHidden } from './ui/dom.js';
import { showFatal, showMessages } from './ui/messages.js';
import { createEquation } from './ui/equation.js';
import { createInspector } from './ui/inspector.js';
import { createLegend, createMatrixPanel, createStackPanel } from './ui/panels.js';
import { createPresentation } from './ui/presentation.js';
import { createSplitLabels } from './ui/split-labels.js';
import { createStepPanel } from './ui/step-panel.js';
import { createOverlayKey } from './ui/overlay-key.js';
import { createTour } from './ui/tour.js';
import { createPlayButtons } from './ui/play-button.js';
import { createMeshFile } from './ui/mesh-file.js';
import { attachPictureDrop, savePicture } from './ui/picture-file.js';
import { createEmbed, embedButton, embedSnippet, embedTitle, listenToHost, readEmbedQuery } from './ui/embed.js';
import './ui/embed.css';
import { answerRequest, readyMessage, replyOrigin } from './app/embed-messages.js';
import { isPracticeHash } from './practice/link.js';
import './ui/practice.css';
import { createThemeControl, currentTheme } from './ui/theme.js';

const byId = (id) => document.getElementById(id);
const canvas = /** @type {HTMLCanvasElement} */ (byId('view'));
const messageBox = byId('messages');
const legend = byId('legend');
createLegend(legend);

const { size: fixedSize, messages: sizeMessages } = parseSizeQuery(location.search);
// ?embed: the picture, its caption and at most one panel, for an iframe (src/ui/embed.js).
const embed = readEmbedQuery(location.search);
const startMessages = [...sizeMessages, ...embed.messages];

const gl = canvas.getContext('webgl2', {
  antialias: false,
  preserveDrawingBuffer: true,
  alpha: false,
  premultipliedAlpha: false,
});
const notices = [];
if (gl) {
  // WebGL2 requires highp in fragment shaders, but a driver that lies would draw wrong highlights silently.
  const highp = gl.getShaderPrecisionFormat(gl.FRAGMENT_SHADER, gl.HIGH_FLOAT);
  if (!highp || highp.precision < 23) {
    notices.push(`This GPU reports ${highp ? highp.precision : 'no'} bits of highp float precision in fragment shaders (23 are needed): highlights may be drawn wrong.`);
  }
}

// The inspector and the controls call the app, which is made below with them: by then it exists.
const inspector = createInspector(byId('inspector'), {
  readPixel: (x, y) => /** @type {FrameRenderer} */ (app.graphics).readPixel(x, y),
  subpixelBits: () => /** @type {FrameRenderer} */ (app.graphics).subpixelBits,
  marker: byId('marker'),
  redraw: () => app.redraw(),
  equation: byId('pixel-equation'),
});
// The OBJ file door: a button in the controls, and files dropped on the page.
const meshFile = createMeshFile({ update: (patch) => app.change(patch, { from: 'control' }), notify: (messages) => app.notify(messages) });
document.addEventListener('dragover', (event) => event.preventDefault());
document.addEventListener('drop', (event) => meshFile.drop(event));

// Play: K, and a button in the transform section (and in the tour's box for a step that plays).
const play = createPlayButtons(() => app.play());
// The controls and the equation and matrix panels are most of the page's DOM: they are built by the
// first panel pass, after the first frame is drawn (pixels first; the layout keeps their columns' size).
/**
 * A panel made on its first call, or when build() is called (the start builds each in a frame of its own).
 * @template T
 * @param {() => T} make
 * @param {string} method the one method the app calls
 * @returns {T & {build: () => void}}
 */
const lazy = (make, method) => {
  let panel = null;
  const build = () => (panel ??= make());
  return /** @type {T & {build: () => void}} */ (/** @type {unknown} */ ({ [method]: (...args) => build()[method](...args), build }));
};
/** A task after the current one (render/schedule.js). */
const inNextTask = nextTask();
/** A task after the next frame is rendered (its style and layout done): posted in its animation frame. */
const afterNextFrame = () => new Promise((resolve) => {
  requestAnimationFrame(() => inNextTask(() => resolve(undefined)));
});
// Save the picture with its link in the PNG (beside "Copy link"); a dropped picture opens its link like a pasted one.
const savePictureButton = () => h('button', {
  type: 'button', id: 'save-picture', class: 'save-picture',
  title: 'A PNG of the picture whose metadata holds this scene\'s link: drop it on the page to open the scene again',
  onclick: () => {
    app.flushUrl();
    savePicture(canvas, location.href, 'phong-scene.png')
      .catch((error) => app.report([`picture: could not save the picture (${error.message})`]));
  },
}, 'Save picture (PNG)');
const controls = lazy(() => createControls(byId('controls'), {
  getState: () => app.state,
  edit: (path, value, words) => app.change(value, { from: 'control', at: path, group: JSON.stringify(path), words }),
  update: (patch) => app.change(patch, { from: 'control' }),
  loadPreset: (name) => app.loadPreset(name),
  link: () => { app.flushUrl(); return location.href; },
  resetView: () => resetView(),
  // Undo, redo and resets (the controls work).
  endEdit: () => app.endEdit(),
  reset: (path) => app.reset(path),
  resetAll: () => app.resetAll(),
  undo: () => app.undo(),
  redo: () => app.redo(),
  slots: {
    'mesh-file': meshFile.nodes,
    play: () => [play.button('play')],
    // Beside "Copy link": the picture with the same link inside it.
    'save-picture': () => [savePictureButton()],
    // An <iframe> of this scene in embed mode, to paste into a slide.
    embed: () => embedButton(() => { app.flushUrl(); return embedSnippet(location.href, embedTitle(app.base)); }),
  },
}), 'sync');

const tour = createTour(byId('tour'), {
  loadPreset: (name) => app.loadPreset(name),
  update: (patch) => app.change(patch, { from: 'control' }),
  present: () => presentation.toggle(true),
  playButton: play.button('tour-play'),
  playing: () => play.on,
});
const presentation = createPresentation({
  root: document.documentElement,
  button: /** @type {HTMLButtonElement} */ (byId('present')),
  location,
  history,
});

if (embed.on) {
  createEmbed({
    root: document.documentElement,
    layout: document.querySelector('main.layout'),
    panel: embed.panel,
    panels: {
      caption: byId('caption'), legend, inspector: byId('inspector-panel'), matrices: byId('matrices-panel'),
      equation: document.querySelector('section.equation'),
    },
    href: () => { app.flushUrl(); return location.href; },
  });
}

if (fixedSize) {
  canvas.width = canvas.height = fixedSize;
  canvas.style.width = canvas.style.height = `${fixedSize}px`;
  canvas.parentElement.classList.add('fixed-size');
}

// The Practice view (src/ui/practice.js), loaded when first opened: #practice in the URL, or the
// Practice link beside the title. While it is open the scene keeps its state but not the URL.
const layout = /** @type {HTMLElement} */ (document.querySelector('main.layout'));
const practiceRoot = byId('practice');
const exploreLink = /** @type {HTMLAnchorElement} */ (byId('explore-link'));
const practiceLink = byId('practice-link');
/** @type {ReturnType<typeof import('./ui/practice.js').createPractice>|null} */
let practice = null;
let practiceOn = false;
/** @type {Promise<void>} the practice view's latest opening, with its pictures drawn */
let practiceOpened = Promise.resolve();
/** The scene's link: where Explore goes back to (the scene keeps its state while Practice is open). */
let sceneHash = isPracticeHash(location.hash) ? '' : location.hash;
/** The address Practice was opened from: going Back to it is going back to the scene too. */
let enteredFrom = sceneHash;
const loadPractice = () => Promise.all([import('./ui/practice.js'), import('./practice/kinds.js')]);
const showView = (practicing) => {
  practiceOn = practicing;
  setHidden(layout, practicing);
  if (!practicing) practice?.close();
  exploreLink.href = sceneHash || '#';
  for (const [link, on] of [[exploreLink, !practicing], [practiceLink, practicing]]) {
    if (on) link.setAttribute('aria-current', 'page');
    else link.removeAttribute('aria-current');
  }
};
/**
 * @param {string} hash a practice link
 * @param {boolean} focus move the focus to the exercise (the reader followed a link to it)
 */
function openPractice(hash, focus) {
  showView(true);
  practiceOpened = loadPractice().then(([{ createPractice }, { KINDS }]) => {
    practice ??= createPractice(practiceRoot, {
      kinds: KINDS,
      writeHash: (next) => history.replaceState(null, '', next),
      storage: (() => { try { return window.sessionStorage; } catch { return null; } })(),
      link: () => location.href,
    });
    if (!practiceOn) return undefined; // the reader left before it loaded
    practice.open(hash);
    if (focus) practice.focus();
    return practice.drawn();
  }).catch((error) => {
    showView(false);
    app.report([`practice: the exercises could not be loaded (${error.message})`]);
  });
}
// The scene's link is written before the Practice link is followed, so Explore comes back to it.
practiceLink.addEventListener('click', () => { if (!practiceOn) app.flushUrl(); });

// Theme (issue 17): the menu beside the links (index.html's inline script set the theme before the first
// paint); a bad ?theme goes to the page's messages; a new theme is drawn again (the scene's background follows it).
startMessages.push(...createThemeControl(byId('theme-switch'), {
  root: document.documentElement, search: location.search, media: window.matchMedia('(prefers-color-scheme: light)'),
  storage: (() => { try { return window.localStorage; } catch { return null; } })(), onChange: () => app.redraw(),
}).messages);

const equation = lazy(() => createEquation(byId('equation')), 'update');
const matrices = lazy(() => createMatrixPanel(byId('matrices')), 'update');
const stack = lazy(() => createStackPanel(byId('stack')), 'update');
// After the first frame the panels are built one per frame, each laid out in its own frame, and then the
// first panel pass fills them: a phone's main thread is never held for all of it at once, so a touch
// during loading waits for one piece, not the whole page (Lighthouse's total blocking time). Later
// panel passes run in the task after their frame.
const firstBuilds = [() => controls.build(), () => equation.build(), () => { matrices.build(); stack.build(); }];
const afterFrame = (callback) => {
  const steps = firstBuilds.splice(0);
  if (!steps.length) {
    inNextTask(callback);
    return;
  }
  // A build that throws is built again by the panel pass, whose failure the page reports.
  steps.reduce((done, step) => done.then(() => { step(); return afterNextFrame(); }), afterNextFrame())
    .catch(() => {}).then(callback);
};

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

// The first frame waits one frame more: the page's first paint (the title, the tour's box, the picture's
// square) is not held back by the first draw, and the GPU compiles that draw's shaders meanwhile (app.js
// prepares them). Every later frame is the next animation frame.
let firstRequest = true;
const requestFrame = (callback) => {
  if (firstRequest) requestAnimationFrame(() => requestAnimationFrame(callback));
  else requestAnimationFrame(callback);
  firstRequest = false;
};

// The panel that carries the step's point: shown beside the picture when presenting, opened under the
// tour's box otherwise, with the caption kept in sight once the panels show the step's scene.
const stepPanel = createStepPanel(document.documentElement, {
  matrices: /** @type {HTMLDetailsElement} */ (byId('matrices-panel')),
  stack: /** @type {HTMLDetailsElement} */ (byId('stack-panel')),
  inspector: /** @type {HTMLDetailsElement} */ (byId('inspector-panel')),
}, { tour: byId('tour'), after: messageBox });

const overlayKey = createOverlayKey(/** @type {HTMLElement} */ (canvas.parentElement));
const app = createApp({
  afterFrame,
  requestFrame,
  view: {
    controls,
    equation,
    matrices,
    stack: { update: (scene) => { stack.update(scene); stepPanel.reveal(); } },
    inspector,
    tour: {
      ...tour,
      update: (state, preset, base) => { tour.update(state, preset, base); stepPanel.step(Math.max(0, stepOf(base))); },
    },
    legend: (visible) => setHidden(legend, !visible),
    splitLabels: createSplitLabels(/** @type {HTMLElement} */ (canvas.parentElement)),
    openStack: () => { /** @type {HTMLDetailsElement} */ (byId('stack-panel')).open = true; },
    messages: (messages) => showMessages(messageBox, messages),
    playing: (on) => { play.playing(on); tour.playing(on); },
    fatal: (title, details) => showFatal(byId('fatal'), title, details),
  },
  createGraphics: gl ? (stats) => new FrameRenderer(gl, { phong: PHONG_SHADERS, lines: LINE_SHADERS }, stats, {
    // ?size=N draws N buffer pixels in N CSS pixels, whatever the screen.
    pixelRatio: () => (fixedSize ? 1 : window.devicePixelRatio || 1),
  }) : null,
  viewport: () => [canvas.width, canvas.height],
  // While Practice is open the address bar holds the exercise's link, not the scene's.
  // While Practice is open the address bar holds the exercise's link: the scene's goes to Explore's link.
  writeHash: (hash) => {
    if (!practiceOn) history.replaceState(null, '', hash);
    else exploreLink.href = sceneHash = hash;
  },
  hash: sceneHash,
  startMessages,
  notices,
  // Each frame's key on the picture and axis letters follow what that frame draws, arrows included.
  overlay: (scene) => {
    const drawn = inspector.overlay(scene);
    overlayKey.update(scene, drawn?.arrows);
    return drawn;
  },
  // The canvas' background follows the page's theme unless the scene fixes it (data-theme: src/ui/theme.js).
  theme: () => currentTheme(),
  // A step that plays by default stays still for a reader who asked for reduced motion (Play still works).
  autoplay: () => !window.matchMedia('(prefers-reduced-motion: reduce)').matches,
});

// Orbit, zoom and the lights' handles on the canvas (src/app/gestures.js); double-click, 0 or Home, or
// the Reset view button put the camera back where the step's preset has it.
const resetView = () => app.change({ camera: presetState(app.base).camera }, { from: 'control' });
const gestures = createGestures({
  getState: () => app.state,
  getScene: () => app.scene,
  // One gesture (a drag, a pinch, a burst of wheel turns) is one undo step; letting go ends it.
  update: (patch) => app.change(patch, { from: 'control', group: 'canvas' }),
  resetView,
  rect: () => canvas.getBoundingClientRect(),
  size: () => [canvas.width, canvas.height],
});
canvas.addEventListener('pointerdown', (event) => {
  if (event.button !== 0 || !gestures.down(event)) return;
  canvas.setPointerCapture(event.pointerId);
});
canvas.addEventListener('pointermove', (event) => gestures.move(event));
const inspectAt = (event) => inspector.select(...pixelAt(event, canvas.getBoundingClientRect(), [canvas.width, canvas.height]));
canvas.addEventListener('pointerup', (event) => { app.endEdit(); if (gestures.up(event) && app.scene) inspectAt(event); });
canvas.addEventListener('pointercancel', (event) => { app.endEdit(); gestures.up(event, true); });
canvas.addEventListener('lostpointercapture', (event) => gestures.up(event, true));
canvas.addEventListener('wheel', (event) => { event.preventDefault(); gestures.wheel(event); }, { passive: false });
canvas.addEventListener('dblclick', resetView);
canvas.addEventListener('keydown', (event) => { if (gestures.key(event)) event.preventDefault(); });
canvas.addEventListener('click', (event) => {
  if (app.scene && gestures.clickInspects()) inspectAt(event);
});
// How the focus reached the focused element, and whether a pointer was used since: a slider dragged with a
// mouse keeps the focus, as does one tabbed into before a finger orbits the picture, and the clicker's
// PageDown that follows is the tour's; a slider reached by Tab, and only used by keys since, keeps it.
let pointing = false;
/** @type {'keyboard'|'pointer'} */
let focusedBy = 'keyboard';
document.addEventListener('pointerdown', () => { pointing = true; focusedBy = 'pointer'; }, true);
document.addEventListener('keydown', () => { pointing = false; }, true);
document.addEventListener('focusin', () => { focusedBy = pointing ? 'pointer' : 'keyboard'; });
// The tour's keys and presentation mode's, wherever the focus is unless the focused element uses the key.
document.addEventListener('keydown', (event) => {
  if (event.defaultPrevented || practiceOn) return;
  const action = pageKey(event, /** @type {HTMLElement|null} */ (document.activeElement), focusedBy);
  if (!action || (action === 'leave' && !presentation.on)) return;
  event.preventDefault();
  if (action === 'next') tour.go(1);
  else if (action === 'previous') tour.go(-1);
  else if (action === 'reset') tour.reset();
  else if (action === 'present') { if (!embed.on) presentation.toggle(true); }
  else if (action === 'play') app.play();
  else presentation.leave();
});
// Undo and redo (the controls work): Ctrl+Z, Ctrl+Shift+Z, Ctrl+Y; a text field keeps its own undo.
document.addEventListener('keydown', (event) => {
  const action = event.defaultPrevented || practiceOn ? null : historyKey(event, /** @type {HTMLElement|null} */ (document.activeElement));
  if (!action) return;
  event.preventDefault();
  app[action]();
});
canvas.addEventListener('keydown', (event) => {
  // Escape on the canvas lets go of the inspected pixel (and its arrows); in presentation mode it leaves.
  if (event.key === 'Escape' && !presentation.on) { event.preventDefault(); inspector.clear(); return; }
  const move = inspectorMove(event);
  if (!move) return;
  event.preventDefault();
  inspector.move(...move);
});
if (gl) {
  // Context loss (a driver reset, too many contexts): keep the state, rebuild every GL resource on restore.
  canvas.addEventListener('webglcontextlost', (event) => {
    event.preventDefault(); // without this the browser never restores the context
    app.contextLost();
  });
  canvas.addEventListener('webglcontextrestored', () => app.contextRestored());
}
// The event's own URL: a URL write of the previous change may have replaced location.hash since.
// A practice link opens Practice; any other closes it, and opens its scene unless it is the scene's own.
window.addEventListener('hashchange', (event) => {
  const hash = new URL(event.newURL).hash;
  if (isPracticeHash(hash)) {
    if (!practiceOn) sceneHash = enteredFrom = new URL(event.oldURL).hash;
    openPractice(hash, true);
    return;
  }
  const back = practiceOn && (hash === sceneHash || hash === enteredFrom);
  if (practiceOn) showView(false);
  // Back to the scene: the address is its latest link (a change written while Practice was open).
  if (back && hash !== sceneHash) history.replaceState(null, '', sceneHash || location.pathname + location.search);
  if (!back) app.openHash(hash);
});
if (isPracticeHash(location.hash)) openPractice(location.hash, false);
// The URL is written a few times a second at most; write the latest change before the page goes away.
window.addEventListener('pagehide', () => app.flushUrl());
document.addEventListener('visibilitychange', () => { if (document.hidden) app.flushUrl(); });

// The drawing buffer follows the canvas' laid-out size (unless ?size fixes it).
if (!fixedSize) new ResizeObserver(() => { if (resizeCanvas()) app.redraw(); }).observe(canvas);

// The host page of an iframe drives the scene with postMessage (src/app/embed-messages.js has the
// protocol): the same patches as window.demo.set, through validate(); the page says when it is ready.
const hostDoor = {
  set: (patch) => app.change(patch),
  get: () => app.state,
  preset: (name) => app.loadPreset(name),
};
if (listenToHost(window, (data) => answerRequest(data, hostDoor), replyOrigin)) {
  app.ready.then(() => window.parent.postMessage(readyMessage(), '*'), () => {});
}

attachPictureDrop(document, { open: (hash) => app.openHash(hash), report: (messages) => app.report(messages) });

// Print (issue 17): the handout (src/ui/print.css); the picture as an image, the matrices open, the scene's link.
import './ui/print.css';
import { createPrintView } from './ui/print.js';
createPrintView({
  canvas,
  describe: () => `The picture: ${byId('step-title').textContent}. ${byId('caption').textContent}`,
  link: () => { app.flushUrl(); return location.href; },
  open: [/** @type {HTMLDetailsElement} */ (byId('matrices-panel'))],
});

// Loaded: the first frame is drawn and the panels filled (or the page knows it cannot draw), then the next
// frame has laid them out (which asks for the fonts their text needs: KaTeX's arrive after the equation is
// built) and those fonts are in. Then the panels appear at once in their final fonts: nothing a reader
// sees moved. Waiting for the frame rather than forcing a layout keeps that layout out of the panels' task.
const filled = app.ready.catch(() => {}).then(afterNextFrame).then(() => document.fonts?.ready).catch(() => {})
  .then(() => { document.documentElement.classList.remove('filling'); });

/** The automation hook for tests and benchmarks; see README.md. */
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
  scene: () => structuredClone(app.scene),
  stats: () => {
    const { lookups, visited } = inspector.stats();
    return { ...app.stats(), inspectorLookups: lookups, inspectorTriangles: visited };
  },
  messages: () => Array.from(messageBox.children, (li) => li.textContent),
  /** What the pixel inspector shows: the pixel, the GPU's and the reference's colours, the equation's numbers. */
  inspected: () => inspector.result(),
  /** The Practice view: whether it is open, its exercise (plain JSON), its score, and any exercise by seed. */
  practice: {
    on: () => practiceOn,
    /** Resolves once the view is open with its exercise's pictures drawn. */
    ready: () => practiceOpened.then(() => practice?.drawn()),
    exercise: () => practice?.exercise() ?? null,
    score: () => practice?.score() ?? null,
    generate: (kind, seed) => loadPractice().then(([, { kindById }]) => kindById(kind).generate(seed)),
  },
};
