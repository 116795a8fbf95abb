// The browser shell: finds the page's elements, makes the WebGL2 context and the panels, and wires
// the events to the app (src/app/app.js), which holds all the behaviour. Also window.demo.
import { createApp } from './app/app.js';
import { inspectorMove, pageKey, parseSizeQuery, pixelAt } from './app/input.js';
import { FrameRenderer } from './render/frame-renderer.js';
import { LINE_SHADERS, PHONG_SHADERS } from './render/shaders.js';
import { createControls } from './ui/controls.js';
import { showFatal, showMessages } from './ui/messages.js';
import { createEquation } from './ui/equation.js';
import { createInspector } from './ui/inspector.js';
import { createLegend, createMatrixPanel, createStackPanel } from './ui/panels.js';
import { createPresentation } from './ui/presentation.js';
import { createTour } from './ui/tour.js';
import { attachPictureDrop, savePicture } from './ui/picture-file.js';

const byId = (id) => document.getElementById(id);
const canvas = /** @type {HTMLCanvasElement} */ (byId('view'));
const messageBox = byId('messages');
const legend = byId('legend');
createLegend(legend);

const { size: fixedSize, messages: startMessages } = parseSizeQuery(location.search);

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
});
const controls = createControls(byId('controls'), {
  getState: () => app.state,
  edit: (path, value) => app.edit(path, value),
  update: (patch) => app.update(patch),
  loadPreset: (name) => app.loadPreset(name),
  link: () => { app.flushUrl(); return location.href; },
});

const tour = createTour(byId('tour'), {
  loadPreset: (name) => app.loadPreset(name),
  present: () => presentation.toggle(true),
});
const presentation = createPresentation({
  root: document.documentElement,
  button: /** @type {HTMLButtonElement} */ (byId('present')),
  location,
  history,
});

if (fixedSize) {
  canvas.width = canvas.height = fixedSize;
  canvas.style.width = canvas.style.height = `${fixedSize}px`;
  canvas.parentElement.classList.add('fixed-size');
}

const app = createApp({
  view: {
    controls,
    equation: createEquation(byId('equation')),
    matrices: createMatrixPanel(byId('matrices')),
    stack: createStackPanel(byId('stack')),
    inspector,
    tour,
    legend: (visible) => { if (legend.hidden === visible) legend.hidden = !visible; },
    openStack: () => { /** @type {HTMLDetailsElement} */ (byId('stack-panel')).open = true; },
    messages: (messages) => showMessages(messageBox, messages),
    fatal: (title, details) => showFatal(byId('fatal'), title, details),
  },
  createGraphics: gl ? (stats) => new FrameRenderer(gl, { phong: PHONG_SHADERS, lines: LINE_SHADERS }, stats) : null,
  viewport: () => [canvas.width, canvas.height],
  writeHash: (hash) => history.replaceState(null, '', hash),
  hash: location.hash,
  startMessages,
  notices,
  overlay: (scene) => inspector.overlay(scene),
});

canvas.addEventListener('click', (event) => {
  if (!app.scene) return;
  inspector.select(...pixelAt(event, canvas.getBoundingClientRect(), [canvas.width, canvas.height]));
});
// The tour's keys and presentation mode's, wherever the focus is unless the focused element uses the key.
document.addEventListener('keydown', (event) => {
  if (event.defaultPrevented) return;
  const action = pageKey(event, /** @type {HTMLElement|null} */ (document.activeElement));
  if (!action || (action === 'leave' && !presentation.on)) return;
  event.preventDefault();
  if (action === 'next') tour.go(1);
  else if (action === 'previous') tour.go(-1);
  else if (action === 'present') presentation.toggle(true);
  else presentation.leave();
});
canvas.addEventListener('keydown', (event) => {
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
window.addEventListener('hashchange', (event) => app.openHash(new URL(event.newURL).hash));
// The URL is written a few times a second at most; write the latest change before the page goes away.
window.addEventListener('pagehide', () => app.flushUrl());
document.addEventListener('visibilitychange', () => { if (document.hidden) app.flushUrl(); });

// The drawing buffer follows the canvas' laid-out size (unless ?size fixes it).
if (!fixedSize) {
  const resize = () => {
    const ratio = window.devicePixelRatio || 1;
    const width = Math.max(1, Math.round(canvas.clientWidth * ratio));
    const height = Math.max(1, Math.round(canvas.clientHeight * ratio));
    if (canvas.width === width && canvas.height === height) return false;
    canvas.width = width;
    canvas.height = height;
    return true;
  };
  resize();
  new ResizeObserver(() => { if (resize()) app.resized(); }).observe(canvas);
}

// Save the picture with its link in the PNG; a dropped picture opens its link like a pasted one.
byId('save-picture').addEventListener('click', () => {
  app.flushUrl();
  savePicture(canvas, location.href, 'phong-scene.png')
    .catch((error) => app.report([`picture: could not save the picture (${error.message})`]));
});
attachPictureDrop(document, { open: (hash) => app.openHash(hash), report: (messages) => app.report(messages) });

/** The automation hook for tests and benchmarks; see README.md. */
window.demo = {
  ready: app.ready,
  get: () => structuredClone(app.state),
  set: (patch) => app.set(patch),
  settled: () => app.settled(),
  scene: () => structuredClone(app.scene),
  stats: () => {
    const { lookups, visited } = inspector.stats();
    return { ...app.stats(), inspectorLookups: lookups, inspectorTriangles: visited };
  },
  messages: () => Array.from(messageBox.children, (li) => li.textContent),
  /** What the pixel inspector shows: the pixel, the GPU's and the reference's colours, the equation's numbers. */
  inspected: () => inspector.result(),
};
