// The browser shell: wires the URL, the controls, the state, the renderer and window.demo together.
// Everything it calls is testable without it; it holds no logic of its own beyond the wiring.
import { validate } from './scene/state.js';
import { PRESETS, presetState } from './scene/presets.js';
import { decodeHash, encodeHash } from './scene/url.js';
import { SceneBuilder } from './scene/scene.js';
import { Renderer } from './render/renderer.js';
import { PHONG_SHADERS } from './render/shaders.js';
import { FrameScheduler } from './render/schedule.js';
import { ShaderError } from './gl/program.js';
import { createControls } from './ui/controls.js';
import { showFatal, showMessages } from './ui/messages.js';

const canvas = document.getElementById('view');
const fatalBox = document.getElementById('fatal');
const messageBox = document.getElementById('messages');
const caption = document.getElementById('caption');

// ?size=N fixes the drawing buffer at N×N pixels whatever the device pixel ratio (tests, screenshots).
const query = new URLSearchParams(location.search);
const fixedSize = parseSize(query.get('size'));
const startMessages = [];
if (query.has('size') && !fixedSize) startMessages.push(`URL: size: expected a whole number of pixels from 16 to 4096, got "${query.get('size').slice(0, 20)}"; the canvas follows the window`);

let { state, messages: hashMessages, preset } = decodeHash(location.hash);
let lastScene = null;
const sceneBuilder = new SceneBuilder();
let broken = false; // a fatal error is on screen: draw nothing more

const controls = createControls(document.getElementById('controls'), {
  getState: () => state,
  update: (mutate) => {
    const draft = structuredClone(state);
    mutate(draft);
    apply(draft, null);
  },
  loadPreset: (name) => apply(presetState(name), name),
});

const gl = canvas.getContext('webgl2', {
  antialias: false,
  preserveDrawingBuffer: true,
  alpha: false,
  premultipliedAlpha: false,
});
const shaders = PHONG_SHADERS;
let renderer = gl ? new Renderer(gl, shaders) : null;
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
    renderer = new Renderer(gl, shaders, renderer.stats);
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
  } catch (error) {
    broken = true;
    if (error instanceof ShaderError) showFatal(fatalBox, error.summary, error.details);
    else showFatal(fatalBox, `Drawing failed: ${error.message}`);
    throw error;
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
};
