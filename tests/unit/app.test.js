// The app without a page: a fake view records what each panel is told, a fake GPU records the scenes
// it is asked to draw, and animation frames run when the test says so.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { HISTORY_LIMIT, PLAY_MAX_STEP, PLAY_SPEED, URL_INTERVAL, contextLost, createApp, noWebGL2, turned } from '../../src/app/app.js';
import { presetState } from '../../src/scene/presets.js';
import { ShaderError } from '../../src/gl/program.js';
import { decodeHash } from '../../src/scene/url.js';
import { stepStatus } from '../../src/ui/step-status.js';
import { PRESETS } from '../../src/scene/presets.js';

/** A control's one value, as main.js wires the controls: its path is its undo group. */
const edit = (page, path, value) => page.app.change(value, { from: 'control', at: path, group: JSON.stringify(path) });

function fakePage({ hash = '', graphics = true, draw = () => {}, autoplay = true, tour = () => {} } = {}) {
  const log = { calls: [], hashes: [], messages: [], fatal: null, drawn: [], created: [], playing: [], tours: [] };
  const clock = { ms: 0 };
  const record = (name) => ({ [name === 'controls' ? 'sync' : 'update']: (...args) => log.calls.push([name, ...args]) });
  let lost = false;
  const frames = [];
  const tasks = [];
  const timers = [];
  const app = createApp({
    view: {
      controls: record('controls'),
      equation: record('equation'),
      matrices: record('matrices'),
      stack: record('stack'),
      inspector: record('inspector'),
      tour: { update: (state, preset, base) => { log.calls.push(['tour', preset, base]); log.tours.push(stepStatus(state, preset, base)); tour(); } },
      legend: (visible) => log.calls.push(['legend', visible]),
      splitLabels: (labels) => log.calls.push(['splitLabels', labels]),
      openStack: () => log.calls.push(['openStack']),
      messages: (messages) => log.messages.push(messages),
      fatal: (title, details) => { log.fatal = { title, details }; },
      playing: (on) => log.playing.push(on),
    },
    createGraphics: graphics ? (stats = { frames: 0, compiles: 0, meshBuilds: 0 }) => {
      log.created.push(stats);
      return {
        stats,
        isLost: () => lost,
        draw(scene) { draw(scene); log.drawn.push(scene); stats.frames++; },
      };
    } : null,
    viewport: () => [64, 48],
    writeHash: (text) => log.hashes.push(text),
    hash,
    requestFrame: (callback) => frames.push(callback),
    afterFrame: (callback) => tasks.push(callback),
    setTimer: (callback, ms) => timers.push({ callback, ms }),
    now: () => clock.ms,
    autoplay: () => autoplay,
  });
  return {
    app,
    log,
    clock,
    /** Runs the animation frames requested so far, then the tasks after them; returns how many frames ran. */
    flush() {
      const n = frames.length;
      frames.splice(0).forEach((f) => f());
      tasks.splice(0).forEach((t) => t());
      return n;
    },
    /** Runs the timers set so far (the URL writes); returns their delays. */
    tick() { return timers.splice(0).map(({ callback, ms }) => { callback(); return ms; }); },
    lose(value) { lost = value; },
    names: () => log.calls.map(([name]) => name),
  };
}

test('the first frame draws the linked scene at the canvas size before any panel, then the panels get the drawn scene', async () => {
  const page = fakePage({ hash: '#preset=two-lights' });
  assert.equal(page.app.state.mesh.kind, 'torus');
  assert.deepEqual(page.names(), [], 'no panel work (nor building) before the first frame');
  assert.equal(page.flush(), 1);
  await page.app.firstFrame;
  await page.app.ready;
  assert.deepEqual(page.log.calls.find(([n]) => n === 'tour'), ['tour', 'two-lights', 'two-lights'], 'the tour shows the step');
  assert.equal(page.log.drawn.length, 1);
  const [scene] = page.log.drawn;
  assert.deepEqual(scene.viewport, [64, 48]);
  assert.equal(page.app.scene, scene);
  for (const panel of ['matrices', 'stack', 'inspector']) {
    assert.equal(page.log.calls.find(([n]) => n === panel)[1], scene, `${panel} shows the drawn scene`);
  }
});

test('a control\'s out-of-range value is clamped and named like the URL\'s, with "control:" for "URL:"', async () => {
  const page = fakePage();
  page.flush();
  const done = edit(page, ['material', 'shininess'], 5000);
  assert.equal(page.app.state.material.shininess, 2048);
  page.flush();
  const fromUrl = decodeHash(`#state=${encodeURIComponent(JSON.stringify({ material: { shininess: 5000 } }))}`).messages;
  assert.deepEqual(fromUrl, ['URL: state.material.shininess: 5000 is outside 1 to 2048; clamped to 2048']);
  assert.deepEqual(page.log.messages.at(-1), fromUrl.map((m) => m.replace(/^URL: /, 'control: ')));
  assert.deepEqual(await done, { messages: ['state.material.shininess: 5000 is outside 1 to 2048; clamped to 2048'] });
  // A light's field among several lights keeps the others.
  page.app.change({ lights: [{}, { type: 'point' }] });
  edit(page, ['lights', 1, 'position'], [1, 2, 99]);
  assert.equal(page.app.state.lights.length, 2);
  assert.deepEqual(page.app.state.lights[1].position, [1, 2, 20]);
  assert.equal(page.app.state.lights[1].type, 'point');
});

test('many edits before a frame draw one frame, then refresh each panel once, after the frame', () => {
  const page = fakePage();
  page.flush();
  page.log.calls.length = 0;
  for (let i = 0; i < 20; i++) edit(page, ['material', 'shininess'], 10 + i);
  assert.deepEqual(page.names(), [], 'an input does no panel work before its frame');
  assert.equal(page.flush(), 1);
  assert.equal(page.log.drawn.length, 2);
  assert.equal(page.log.drawn[1].material.shininess, 29);
  assert.deepEqual(page.names().sort(), ['controls', 'equation', 'inspector', 'legend', 'matrices', 'splitLabels', 'stack', 'tour']);
  assert.equal(page.log.calls.find(([n]) => n === 'controls')[1].material.shininess, 29, 'the panels show the latest state');
});

test('the URL is written after the input, once for a burst, short, and at once when a link is asked for', () => {
  const page = fakePage();
  page.flush();
  for (let i = 0; i < 50; i++) edit(page, ['material', 'shininess'], 10 + i);
  page.flush();
  assert.deepEqual(page.log.hashes, [], 'no URL write in the input or its frame');
  assert.deepEqual(page.tick(), [URL_INTERVAL]);
  assert.deepEqual(page.log.hashes, ['#v=3&preset=lecture&state={%22material%22:{%22shininess%22:59}}']);
  assert.deepEqual(page.tick(), [], 'nothing more to write');
  page.app.loadPreset('mirrored');
  page.app.flushUrl();
  assert.equal(page.log.hashes.at(-1), '#v=3&preset=mirrored');
  edit(page, ['material', 'shininess'], 3);
  page.app.flushUrl();
  assert.equal(page.log.hashes.at(-1), '#v=3&preset=mirrored&state={%22material%22:{%22shininess%22:3}}');
  assert.equal(decodeHash(page.log.hashes.at(-1)).state.material.shininess, 3);
  page.flush();
  assert.deepEqual(page.log.calls.filter(([n]) => n === 'tour').at(-1), ['tour', null, 'mirrored'], 'a changed step');
});

test('a preset is shown as its tour step, unchanged; the bare URL as the first step', () => {
  const page = fakePage();
  page.flush();
  assert.deepEqual(page.log.calls.filter(([n]) => n === 'tour').at(-1), ['tour', 'lecture', 'lecture']);
  page.app.loadPreset('mirrored');
  page.flush();
  assert.deepEqual(page.log.calls.filter(([n]) => n === 'tour').at(-1), ['tour', 'mirrored', 'mirrored']);
});

test('a lost context keeps the state, draws nothing and says so; the restore rebuilds the GPU side with its counters', async () => {
  const page = fakePage();
  page.flush();
  page.lose(true);
  page.app.contextLost();
  assert.deepEqual(page.log.messages.at(-1), [contextLost()]);
  page.app.change({ material: { shininess: 48 } });
  page.flush();
  assert.equal(page.log.drawn.length, 1, 'nothing drawn while lost');
  page.lose(false);
  const restored = page.app.contextRestored();
  assert.deepEqual(page.log.messages.at(-1), []);
  page.flush();
  await restored;
  assert.equal(page.log.created.length, 2);
  assert.equal(page.log.created[1], page.log.created[0], 'the new GPU side continues the counters');
  assert.equal(page.log.drawn.at(-1).material.shininess, 48);
  assert.equal(page.app.stats().frames, 2);
});

test('no WebGL2: the fatal message, and ready rejects; a shader error: its summary and log, and no more frames', async () => {
  const none = fakePage({ graphics: false });
  assert.deepEqual(none.log.fatal, { title: noWebGL2()[0], details: noWebGL2()[1] });
  await assert.rejects(none.app.ready);

  const broken = fakePage({ draw: () => { throw new ShaderError('The shader x failed to compile.', '1: log'); } });
  broken.flush();
  await assert.rejects(broken.app.ready, ShaderError);
  assert.deepEqual(broken.log.fatal, { title: 'The shader x failed to compile.', details: '1: log' });
  broken.app.change({ material: { shininess: 3 } }).catch(() => {});
  broken.flush();
  assert.equal(broken.log.drawn.length, 0);
});

test('the arm scene opens the stack listing once; the error view shows its legend', () => {
  const page = fakePage();
  page.app.change({ scene: 'arm' });
  page.flush();
  page.app.change({ arm: { base: 10 } });
  page.flush();
  assert.equal(page.names().filter((n) => n === 'openStack').length, 1);
  page.app.change({ view: { output: 'normal-error' } });
  page.flush();
  assert.deepEqual(page.log.calls.filter(([n]) => n === 'legend').at(-1), ['legend', true]);
});

test('a link opened just after a URL write of the older edit is loaded, and the URL is written again to follow it', () => {
  const page = fakePage();
  page.flush();
  edit(page, ['material', 'shininess'], 5);
  // The write of that edit lands between the new link's navigation and its hashchange event, so the
  // address bar shows the older state: main.js passes the event's own URL, and the app writes again.
  page.tick();
  page.app.openHash('#preset=mirrored');
  assert.equal(page.app.state.mesh.kind, 'letter-f');
  page.tick();
  assert.deepEqual(page.log.hashes, ['#v=3&preset=lecture&state={%22material%22:{%22shininess%22:5}}', '#v=3&preset=mirrored']);
});

test('undo and redo step through every kind of change, back to the exact states, and the URL follows', () => {
  const page = fakePage();
  page.flush();
  const states = [page.app.state];
  const changes = [
    () => edit(page, ['material', 'shininess'], 10),
    () => page.app.change({ terms: { specular: false } }),
    () => page.app.loadPreset('mirrored'),
    () => page.app.change({ lights: [{}, { type: 'point' }] }, { from: 'control' }),
    () => page.app.openHash('#preset=two-lights&state={"material":{"shininess":3}}'),
  ];
  for (const change of changes) {
    change();
    states.push(page.app.state);
  }
  assert.deepEqual(page.app.history, { undo: 5, redo: 0 });
  for (let i = states.length - 2; i >= 0; i--) {
    assert.equal(page.app.undo(), true);
    assert.deepEqual(page.app.state, states[i], `undo to state ${i}`);
  }
  assert.equal(page.app.undo(), false, 'nothing left to undo');
  page.flush();
  page.app.flushUrl();
  assert.equal(page.log.hashes.at(-1), '#v=3&preset=lecture', 'the URL follows an undo');
  assert.deepEqual(page.log.calls.filter(([n]) => n === 'controls').at(-1)[3], { undo: 0, redo: 5 }, 'the controls are told the counts');
  for (let i = 1; i < states.length; i++) {
    assert.equal(page.app.redo(), true);
    assert.deepEqual(page.app.state, states[i], `redo to state ${i}`);
  }
  assert.equal(page.app.redo(), false);
  page.app.undo();
  page.app.flushUrl();
  assert.equal(page.log.hashes.at(-1), '#v=3&preset=mirrored&state={%22lights%22:[{},{%22type%22:%22point%22}]}', 'undoing a link');
  assert.equal(page.app.state.lights.length, 2);
  edit(page, ['material', 'shininess'], 20);
  assert.deepEqual(page.app.history, { undo: 5, redo: 0 }, 'a new change drops the redo steps');
});

test('a drag (many edits of one path) is one undo step until endEdit; another path, or nothing changed, is not', () => {
  const page = fakePage();
  for (let i = 0; i < 30; i++) edit(page, ['material', 'shininess'], 10 + i);
  assert.deepEqual(page.app.history, { undo: 1, redo: 0 });
  page.app.endEdit();
  edit(page, ['material', 'shininess'], 50);
  edit(page, ['material', 'diffuse', 0], 0.5);
  edit(page, ['material', 'diffuse', 0], 0.6);
  assert.deepEqual(page.app.history, { undo: 3, redo: 0 });
  page.app.change({});
  edit(page, ['material', 'diffuse', 0], 0.6);
  assert.deepEqual(page.app.history, { undo: 3, redo: 0 }, 'a change that changes nothing is no step');
  page.app.undo();
  assert.equal(page.app.state.material.diffuse[0], 0.2);
  assert.equal(page.app.state.material.shininess, 50);
  page.app.undo();
  page.app.undo();
  assert.equal(page.app.state.material.shininess, 64);
});

test('a canvas drag (many grouped updates) is one undo step until endEdit; ungrouped updates are one each', () => {
  const page = fakePage();
  for (let i = 1; i <= 40; i++) page.app.change({ camera: { yaw: i } }, { from: 'control', group: 'canvas' });
  assert.deepEqual(page.app.history, { undo: 1, redo: 0 });
  page.app.endEdit();
  page.app.change({ camera: { yaw: 50 } }, { from: 'control', group: 'canvas' });
  page.app.change({ camera: { pitch: 5 } }, { from: 'control' });
  page.app.change({ camera: { pitch: 6 } }, { from: 'control' });
  assert.deepEqual(page.app.history, { undo: 4, redo: 0 });
  page.app.undo();
  page.app.undo();
  page.app.undo();
  assert.equal(page.app.state.camera.yaw, 40);
  page.app.undo();
  assert.equal(page.app.state.camera.yaw, 0);
});

test('the history keeps the latest HISTORY_LIMIT steps', () => {
  const page = fakePage();
  for (let i = 0; i < HISTORY_LIMIT + 20; i++) page.app.change({ material: { shininess: 1 + i } });
  assert.deepEqual(page.app.history, { undo: HISTORY_LIMIT, redo: 0 });
  while (page.app.undo());
  assert.equal(page.app.state.material.shininess, 20, 'the oldest 20 steps are gone');
});

test('reset sets one control back to the current step\'s preset, a light the preset lacks to the defaults', () => {
  const page = fakePage({ hash: '#preset=two-lights' });
  const preset = page.app.state;
  page.app.change({ material: { shininess: 5, diffuse: [1, 0, 0] }, lights: [{}, { position: [3, 3, 3] }, { type: 'point' }] });
  page.app.reset(['material', 'diffuse']);
  assert.deepEqual(page.app.state.material.diffuse, preset.material.diffuse);
  assert.equal(page.app.state.material.shininess, 5, 'the others stay');
  page.app.reset(['lights', 1, 'position']);
  assert.deepEqual(page.app.state.lights[1].position, preset.lights[1].position);
  page.app.reset(['lights', 2, 'type']);
  assert.equal(page.app.state.lights[2].type, 'directional');
  page.app.undo();
  assert.equal(page.app.state.lights[2].type, 'point', 'a reset is a step to undo');
});

// Play: one frame per animation frame while playing, turned by the time between frames; none once paused.
const ROTATE = presetState('object-space-normals').transform.rotate;
/** Runs `n` animation frames 16 ms apart; returns how many frames each flush ran. */
function frames(page, n, ms = 16) {
  return Array.from({ length: n }, () => { page.clock.ms += ms; return page.flush(); });
}

test('turned() moves rotate y and keeps it in [-180, 180), leaving the state it was given alone', () => {
  const state = presetState('object-space-normals');
  assert.deepEqual(turned(state, 30).transform.rotate, [ROTATE[0], 30, ROTATE[2]]);
  assert.equal(turned(turned(state, 170), 20).transform.rotate[1], -170);
  assert.equal(turned(state, -190).transform.rotate[1], 170);
  assert.deepEqual(state.transform.rotate, ROTATE, 'not mutated');
});

test('a step that plays starts after its first frame and draws one frame per animation frame, turned by the time', async () => {
  const page = fakePage({ hash: '#preset=object-space-normals' });
  assert.equal(page.flush(), 1);
  assert.deepEqual(page.app.state.transform.rotate, ROTATE, 'the first frame draws the preset');
  await page.app.ready;
  assert.equal(page.app.playing, true);
  assert.deepEqual(page.log.playing, [true]);
  assert.deepEqual(frames(page, 10), Array(10).fill(1), 'one frame per animation frame');
  assert.equal(page.log.drawn.length, 11);
  // The first playing frame starts the clock; each later one turns by 16 ms of PLAY_SPEED.
  assert.ok(Math.abs(page.app.state.transform.rotate[1] - 9 * 0.016 * PLAY_SPEED) < 1e-9, String(page.app.state.transform.rotate[1]));
  assert.deepEqual(page.tick(), [], 'no URL write while it turns');
  assert.deepEqual(page.app.history, { undo: 0, redo: 0 }, 'no undo step per frame');
  assert.deepEqual(page.log.calls.filter(([n]) => n === 'tour').at(-1), ['tour', 'object-space-normals', 'object-space-normals'], 'the step stays named');
  // A stall (a hidden tab, a busy machine) turns by PLAY_MAX_STEP at most.
  const before = page.app.state.transform.rotate[1];
  frames(page, 1, 5000);
  assert.ok(Math.abs(page.app.state.transform.rotate[1] - before - PLAY_MAX_STEP * PLAY_SPEED) < 1e-9);
});

test('pausing draws no more frames; the turn is one undo step, the step a changed one with its link written', async () => {
  const page = fakePage({ hash: '#preset=object-space-normals' });
  page.flush();
  await page.app.ready;
  frames(page, 5);
  page.app.play(false);
  assert.equal(page.app.playing, false);
  assert.deepEqual(frames(page, 3), [1, 0, 0], 'the pause\'s own frame, then none');
  const angle = page.app.state.transform.rotate[1];
  assert.ok(angle > 0);
  assert.deepEqual(page.app.history, { undo: 1, redo: 0 });
  assert.deepEqual(page.tick(), [URL_INTERVAL]);
  assert.equal(decodeHash(page.log.hashes.at(-1)).state.transform.rotate[1], angle, 'the link holds the angle it stopped at');
  assert.deepEqual(page.log.calls.filter(([n]) => n === 'tour').at(-1), ['tour', null, 'object-space-normals'], 'a changed step');
  page.app.undo();
  assert.deepEqual(page.app.state.transform.rotate, ROTATE, 'undo goes back to where the turn began');
  page.flush();
  assert.deepEqual(page.log.calls.filter(([n]) => n === 'tour').at(-1), ['tour', 'object-space-normals', 'object-space-normals']);
  assert.deepEqual(frames(page, 2), [0, 0], 'undo does not play again');
});

test('an edit while playing: the turn so far is one undo step, the edit the next, and the object goes on turning', async () => {
  const page = fakePage({ hash: '#preset=object-space-normals' });
  page.flush();
  await page.app.ready;
  frames(page, 4);
  const angle = page.app.state.transform.rotate[1];
  edit(page, ['material', 'shininess'], 3);
  assert.deepEqual(page.app.history, { undo: 2, redo: 0 });
  assert.deepEqual(frames(page, 3), [1, 1, 1], 'still playing');
  assert.ok(page.app.state.transform.rotate[1] > angle);
  assert.equal(page.app.state.material.shininess, 3);
  page.app.play(false);
  assert.deepEqual(page.app.history, { undo: 3, redo: 0 }, 'the turn after the edit is a step of its own');
  page.app.undo();
  assert.equal(page.app.state.transform.rotate[1], angle);
  assert.equal(page.app.state.material.shininess, 3);
  page.app.undo();
  assert.equal(page.app.state.material.shininess, presetState('object-space-normals').material.shininess);
});

test('another step stops play, a step that plays starts it, and with reduced motion no step starts on its own', async () => {
  const page = fakePage({ hash: '#preset=object-space-normals' });
  page.flush();
  await page.app.ready;
  page.app.loadPreset('mirrored');
  assert.equal(page.app.playing, false);
  assert.deepEqual(frames(page, 3), [1, 0, 0]);
  page.app.loadPreset('object-space-normals');
  assert.equal(page.app.playing, true);
  assert.deepEqual(page.app.state.transform.rotate, ROTATE, 'from the preset\'s own angle');
  page.app.openHash('#preset=lecture');
  assert.equal(page.app.playing, false);

  const still = fakePage({ hash: '#preset=object-space-normals', autoplay: false });
  still.flush();
  await still.app.ready;
  assert.equal(still.app.playing, false);
  assert.deepEqual(frames(still, 3), [0, 0, 0], 'no frames: nothing moves');
  still.app.play();
  assert.equal(still.app.playing, true, 'Play still works');
  assert.deepEqual(frames(still, 3), [1, 1, 1]);
  still.app.play();
  assert.equal(still.app.playing, false, 'play() toggles');
});

test('a step that plays writes its own link before it turns and nothing while it turns, however it was reached', async () => {
  for (const reach of ['by the tour', 'directly']) {
    const page = fakePage({ hash: reach === 'directly' ? '#preset=object-space-normals' : '#preset=eye-coordinates' });
    page.flush();
    await page.app.ready;
    if (reach === 'by the tour') page.app.loadPreset('object-space-normals');
    const written = page.log.hashes.length;
    for (let i = 0; i < 5; i++) {
      frames(page, 10);
      page.tick(); // the URL timers set so far run between the frames
    }
    assert.ok(page.app.state.transform.rotate[1] !== ROTATE[1], 'it turned');
    const expected = reach === 'directly' ? [] : ['#v=3&preset=object-space-normals'];
    assert.deepEqual(page.log.hashes, expected, `${reach}: the step's link, never a turned state`);
    assert.equal(page.log.hashes.length, written, `${reach}: no write while it turns`);
    page.app.play(false);
    page.tick();
    assert.equal(decodeHash(page.log.hashes.at(-1)).state.transform.rotate[1], page.app.state.transform.rotate[1], `${reach}: Pause writes the angle`);
  }
});

test('an orbit, a zoom or a slider keeps the step\'s caption and says how; a view reset makes the step unchanged again', () => {
  const name = 'normals-are-directions';
  const page = fakePage({ hash: `#preset=${name}` });
  page.flush();
  const shown = () => page.log.tours.at(-1);
  const camera = presetState(name).camera;
  for (const [patch, changes] of [
    [{ camera: { yaw: camera.yaw + 40 } }, ['camera moved']],
    [{ camera: { yaw: camera.yaw, distance: camera.distance + 2 } }, ['camera zoomed']],
    [{ camera: { distance: camera.distance }, material: { shininess: 12 } }, ['shininess 64 → 12']],
  ]) {
    page.app.change(patch, { from: 'control', group: 'canvas' });
    page.flush();
    assert.equal(shown().caption, PRESETS[name].caption, 'the caption stays');
    assert.equal(shown().changed, true);
    assert.deepEqual(shown().changes, changes);
  }
  page.app.change({ material: { shininess: 64 } }, { from: 'control' });
  page.app.change({ camera: { yaw: camera.yaw + 10 } }, { from: 'control', group: 'canvas' });
  page.flush();
  assert.equal(shown().changed, true);
  page.app.change({ camera }, { from: 'control' }); // what a double-click on the picture does
  page.flush();
  assert.deepEqual(page.log.calls.filter(([n]) => n === 'tour').at(-1), ['tour', name, name], 'the step is named again');
  assert.equal(shown().changed, false);
  page.app.flushUrl();
  assert.equal(page.log.hashes.at(-1), `#v=3&preset=${name}`, 'and its link is the step\'s');
});

test('a caption\'s action is not a change of the step: the caption stays, and the link says what is shown', () => {
  const name = 'uniform-scale';
  const page = fakePage({ hash: `#preset=${name}` });
  page.flush();
  const [action] = page.log.tours.at(-1).actions;
  assert.equal(action.label, 'Show the normal error');
  page.app.change(action.patch, { from: 'control' });
  page.flush();
  const status = page.log.tours.at(-1);
  assert.equal(page.app.state.view.output, 'normal-error');
  assert.equal(status.changed, false);
  assert.equal(status.caption, PRESETS[name].caption);
  assert.equal(status.actions[0].label, 'Show the lit picture');
  page.app.flushUrl();
  assert.equal(decodeHash(page.log.hashes.at(-1)).state.view.output, 'normal-error', 'the link holds the error view');
  page.app.change(status.actions[0].patch, { from: 'control' });
  page.flush();
  assert.deepEqual(page.log.calls.filter(([n]) => n === 'tour').at(-1), ['tour', name, name], 'back at the preset');
  const linked = fakePage({ hash: '#v=3&preset=uniform-scale&state={"view":{"output":"normal-error"}}' });
  linked.flush();
  assert.deepEqual(linked.log.calls.filter(([n]) => n === 'tour').at(-1), ['tour', name, name], 'its link opens the step, unchanged');
});

/** Lets every promise callback queued so far run (the fake frames and tasks run only when flushed). */
const drain = () => new Promise((resolve) => { setImmediate(resolve); });

test('a look a step sets from the panel pass is drawn before ready and settled resolve, and is no edit', async () => {
  // The tour's box is filled in the panel pass, after the frame: a step entered there sets its look then.
  const shininess = 7;
  let looks = 0;
  const page = fakePage({
    hash: '#preset=derivation-stages',
    tour: () => { if (looks++ === 0) page.app.setLook((s) => ({ ...s, material: { ...s.material, shininess } })); },
  });
  let ready = false;
  page.app.ready.then(() => { ready = true; });
  page.flush();
  await drain();
  assert.equal(page.log.drawn.length, 1, 'the step\'s first frame, then the panel pass that sets the look');
  assert.equal(ready, false, 'ready waits for the look\'s frame');
  page.flush();
  await drain();
  assert.equal(page.log.drawn.at(-1).material.shininess, shininess, 'the look is drawn');
  assert.equal(ready, true);

  // The same for settled(): an edit, whose panel pass sets a new look.
  looks = 0;
  let settled = false;
  page.app.change({ material: { specular: [0.5, 0.5, 0.5] } });
  page.app.settled().then(() => { settled = true; });
  page.flush();
  await drain();
  assert.equal(settled, false, 'settled waits for the look\'s frame');
  page.flush();
  await drain();
  assert.equal(settled, true);
  assert.equal(page.app.state.material.shininess, presetState('derivation-stages').material.shininess, 'the state is not the look');
  assert.deepEqual(page.app.history, { undo: 1, redo: 0 }, 'only the edit is an undo step');
});

test('a frame drawn elsewhere: the panels and the inspector follow once it is back, and changes meanwhile make one frame', async () => {
  const calls = [];
  const record = (name) => ({ [name === 'controls' ? 'sync' : 'update']: () => calls.push(name) });
  const frames = [];
  const tasks = [];
  /** @type {{scene: any, probe: any, resolve: (drawn: any) => void}[]} */
  const inFlight = [];
  const drawnLookups = [];
  const app = createApp({
    view: {
      controls: record('controls'), equation: record('equation'), matrices: record('matrices'), stack: record('stack'),
      inspector: record('inspector'), tour: record('tour'), legend: () => {}, splitLabels: () => {}, openStack: () => {},
      messages: () => {}, fatal: () => {}, playing: () => {},
    },
    createGraphics: () => ({
      stats: { frames: 0, compiles: 0, meshBuilds: 0 },
      isLost: () => false,
      draw: (scene, probe) => new Promise((resolve) => { inFlight.push({ scene, probe, resolve }); }),
    }),
    viewport: () => [64, 48],
    writeHash: () => {},
    hash: '',
    requestFrame: (callback) => frames.push(callback),
    afterFrame: (callback) => tasks.push(callback),
    setTimer: () => {},
    probe: () => [3, 4],
    drawn: (scene, lookup) => drawnLookups.push([scene.material.shininess, lookup]),
  });
  const run = async () => {
    frames.splice(0).forEach((f) => f());
    await new Promise((resolve) => { setImmediate(resolve); });
    tasks.splice(0).forEach((t) => t());
  };
  await run();
  assert.equal(inFlight.length, 1, 'the first frame is sent');
  assert.deepEqual(inFlight[0].probe, [3, 4], 'with the inspected pixel');
  assert.ok(!calls.includes('matrices'), 'no scene panel before the frame is back');
  let firstDone = false;
  app.firstFrame.then(() => { firstDone = true; });
  app.change({ material: { shininess: 10 } });
  app.change({ material: { shininess: 20 } });
  await run();
  assert.equal(inFlight.length, 1, 'at most one frame in flight');
  assert.equal(firstDone, false);
  inFlight[0].resolve({ lookup: { x: 3, y: 4 } });
  await run();
  assert.equal(firstDone, true);
  const first = presetState('lecture').material.shininess; // the first frame's, the default link's
  assert.deepEqual(drawnLookups, [[first, { x: 3, y: 4 }]], 'the inspector gets what the frame found');
  assert.ok(calls.includes('matrices'), 'and the panels follow it');
  assert.equal(inFlight.length, 2, 'the changes meanwhile: one frame');
  assert.equal(inFlight[1].scene.material.shininess, 20, 'of the latest state');
  inFlight[1].resolve({ lookup: null });
  await run();
  await app.settled();
  assert.equal(inFlight.length, 2);
});
