// The browser shell: wires the URL, the controls, the state, the renderer and window.demo together.
// Everything it calls is testable without it; it holds no logic of its own beyond the wiring.
import { patchAt, validate } from './scene/state.js';
import { PRESETS, presetState } from './scene/presets.js';
import { decodeHash, encodeHash } from './scene/url.js';
import { SceneBuilder } from './scene/scene.js';
import { Renderer } from './render/renderer.js';
import { LINE_SHADERS, PHONG_SHADERS } from './render/shaders.js';
import { LineRenderer } from './render/lines.js';
import { FrameScheduler } from './render/schedule.js';
import { ShaderError } from './gl/program.js';
import { createControls } from './ui/controls.js';
import { showFatal, showMessages } from './ui/messages.js';
import { createEquation } from './ui/equation.js';
import { createInspector } from './ui/inspector.js';
import { createLegend, createMatrixPanel, createStackPanel } from './ui/panels.js';

const canvas = document.getElementById('view');
const fatalBox = document.getElementById('fatal');
const messageBox = document.getElementById('messages');
const caption = document.getElementById('caption');
const legend = document.getElementById('legend');
const equation = createEquation(document.getElementById('equation'));
const matrices = createMatrixPanel(document.getElementById('matrices'));
const stack = createStackPanel(document.getElementById('stack'));
createLegend(legend);

// ?size=N fixes the drawing buffer at N×N pixels whatever the device pixel ratio (tests, screenshots).
const query = new URLSearchParams(location.search);
const fixedSize = parseSize(query.get('size'));
const startMessages = [];
if (query.has('size') && !fixedSize) startMessages.push(`URL: size: expected a whole number of pixels from 16 to 4096, got "${query.get('size').slice(0, 20)}"; the canvas follows the window`);

let { state, messages: hashMessages, preset } = decodeHash(location.hash);
let lastScene = null;
let shownScene = null; // state.scene when the panels were last refreshed
const sceneBuilder = new SceneBuilder();
let broken = false; // a fatal error is on screen: draw nothing more

// A control's change is a patch like any other input's: validated, its messages shown ("control: ...").
const fromControl = (patch) => {
  const result = validate(patch, state);
  apply(result.state, null, result.messages.map((m) => `control: ${m}`));
};
const controls = createControls(document.getElementById('controls'), {
  edit: (path, value) => fromControl(patchAt(state, path, value)),
  update: fromControl,
  loadPreset: (name) => apply(presetState(name), name),
});

const gl = canvas.getContext('webgl2', {
  antialias: false,
  preserveDrawingBuffer: true,
  alpha: false,
  premultipliedAlpha: false,
});
let renderer = gl ? new Renderer(gl, PHONG_SHADERS) : null;
let lines = gl ? new LineRenderer(gl, LINE_SHADERS) : null;
const inspector = createInspector(document.getElementById('inspector'), {
  readPixel(x, y) {
    const out = new Uint8Array(4);
    gl.readPixels(x, canvas.height - 1 - y, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, out); // preserveDrawingBuffer keeps the frame
    return Array.from(out);
  },
  subpixelBits: () => gl.getParameter(gl.SUBPIXEL_BITS),
  marker: document.getElementById('marker'),
});
canvas.addEventListener('click', (event) => {
  if (!lastScene) return;
  const rect = canvas.getBoundingClientRect();
  const x = Math.floor(((event.clientX - rect.left) / rect.width) * canvas.width);
  const y = Math.floor(((event.clientY - rect.top) / rect.height) * canvas.height);
  inspector.select(Math.min(Math.max(x, 0), canvas.width - 1), Math.min(Math.max(y, 0), canvas.height - 1));
});
canvas.addEventListener('keydown', (event) => {
  const step = event.shiftKey ? 10 : 1;
  const moves = { ArrowLeft: [-step, 0], ArrowRight: [step, 0], ArrowUp: [0, -step], ArrowDown: [0, step], Enter: [0, 0], ' ': [0, 0] };
  if (!moves[event.key]) return;
  event.preventDefault();
  inspector.move(...moves[event.key]);
});
const scheduler = new FrameScheduler(drawFrame);
/** Standing warnings about this browser, shown above the messages of the latest change. */
const notices = [];

if (!gl) {
  broken = true;
  showFatal(fatalBox, 'This page needs WebGL2, and this browser did not provide it.',
    'Use a current Chrome, Edge, Firefox or Safari, and check that hardware acceleration (or WebGL) is not turned off in its settings.');
} else {
  // WebGL2 requires highp in fragment shaders, but a driver that lies would draw wrong highlights silently.
  const highp = gl.getShaderPrecisionFormat(gl.FRAGMENT_SHADER, gl.HIGH_FLOAT);
  if (!highp || highp.precision < 23) {
    notices.push(`This GPU reports ${highp ? highp.precision : 'no'} bits of highp float precision in fragment shaders (23 are needed): highlights may be drawn wrong.`);
  }
  // Context loss (a driver reset, too many contexts): keep the state, rebuild every GL resource on restore.
  const lost = 'The WebGL context was lost; the picture comes back when the browser restores it.';
  canvas.addEventListener('webglcontextlost', (event) => {
    event.preventDefault(); // without this the browser never restores the context
    if (!notices.includes(lost)) notices.push(lost);
    refresh([]);
  });
  canvas.addEventListener('webglcontextrestored', () => {
    if (notices.includes(lost)) notices.splice(notices.indexOf(lost), 1);
    renderer = new Renderer(gl, PHONG_SHADERS, renderer.stats);
    lines = new LineRenderer(gl, LINE_SHADERS, lines.stats);
    refresh([]);
    scheduler.request();
  });
}

function parseSize(text) {
  if (text === null || !/^\d{1,4}$/.test(text)) return null;
  const n = Number(text);
  return n >= 16 && n <= 4096 ? n : null;
}

function resize() {
  if (fixedSize) {
    canvas.width = canvas.height = fixedSize;
    canvas.style.width = canvas.style.height = `${fixedSize}px`;
    return;
  }
  const ratio = window.devicePixelRatio || 1;
  const width = Math.max(1, Math.round(canvas.clientWidth * ratio));
  const height = Math.max(1, Math.round(canvas.clientHeight * ratio));
  if (canvas.width !== width || canvas.height !== height) {
    canvas.width = width;
    canvas.height = height;
    return true;
  }
  return false;
}

function drawFrame() {
  if (broken || gl.isContextLost()) return;
  try {
    lastScene = sceneBuilder.build(state, [canvas.width, canvas.height]);
    renderer.draw(lastScene);
    drawOverlays(lastScene);
    matrices.update(lastScene);
    stack.update(lastScene);
    inspector.update(lastScene);
  } catch (error) {
    broken = true;
    if (error instanceof ShaderError) showFatal(fatalBox, error.summary, error.details);
    else showFatal(fatalBox, `Drawing failed: ${error.message}`);
    throw error;
  }
}

/** The teaching overlays on top of the shaded picture: normal vectors and coordinate axes. */
function drawOverlays(scene) {
  if (scene.view.normals) lines.drawNormals(scene, scene.objects);
  if (scene.view.axes) {
    scene.objects.forEach((object, i) => lines.drawAxes(scene, { object: object.modelView, world: i === 0 ? scene.viewMatrix : null, eye: i === 0 }));
  }
}

/** Makes `next` (already valid) the state, updates the page and the URL, and schedules one frame. */
function apply(next, presetName, messages = []) {
  state = next;
  preset = presetName;
  history.replaceState(null, '', `#${presetName ? `preset=${presetName}` : encodeHash(state)}`);
  refresh(messages);
  return scheduler.request();
}

function refresh(messages) {
  controls.sync(state, preset);
  equation.update(state);
  // The arm scene is about the stack: open its listing when the scene appears.
  if (state.scene === 'arm' && shownScene !== 'arm') document.getElementById('stack-panel').open = true;
  shownScene = state.scene;
  legend.hidden = state.view.output !== 'normal-error';
  caption.textContent = preset ? PRESETS[preset].caption : 'A custom scene: copy the link to share it exactly.';
  showMessages(messageBox, [...notices, ...messages]);
}

window.addEventListener('hashchange', () => {
  const decoded = decodeHash(location.hash);
  state = decoded.state;
  preset = decoded.preset;
  refresh(decoded.messages);
  scheduler.request();
});

if (fixedSize) resize();
else {
  new ResizeObserver(() => { if (resize()) scheduler.request(); }).observe(canvas);
  resize();
}
refresh([...startMessages, ...hashMessages]);
const ready = broken ? Promise.reject(new Error('no WebGL2')) : scheduler.request();
ready.catch(() => {}); // the fatal box already says what went wrong

/** The automation hook for tests and benchmarks; see README.md. */
window.demo = {
  ready,
  get: () => structuredClone(state),
  set(patch) {
    const result = validate(patch, state);
    return apply(result.state, null, result.messages).then(() => ({ messages: result.messages }));
  },
  scene: () => structuredClone(lastScene),
  stats: () => ({ ...renderer?.stats, ...sceneBuilder.stats }),
  messages: () => Array.from(messageBox.children, (li) => li.textContent),
  /** What the pixel inspector shows: the pixel, the GPU's and the reference's colours, the equation's numbers. */
  inspected: () => inspector.result(),
};
