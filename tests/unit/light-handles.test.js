import { test } from 'node:test';
import assert from 'node:assert/strict';
import { HANDLE_RADIUS, TOUCH_GRAB_PIXELS, dragLight, eyeToPixel, handleAt, handleSegments, lightHandles } from '../../src/scene/light-handles.js';
import { buildScene } from '../../src/scene/scene.js';
import { validate } from '../../src/scene/state.js';

const unit = (v) => { const n = Math.hypot(...v); return v.map((x) => x / n); };
const close = (a, b, eps, what) => a.forEach((v, i) => assert.ok(Math.abs(v - b[i]) < eps, `${what}: ${a} against ${b}`));

const state = validate({
  camera: { yaw: 30, pitch: 20, distance: 5 },
  lights: [{ position: [1, 1, 1] }, { enabled: false }, { type: 'point', position: [-1, 0.5, 2], diffuse: [1, 0, 0] }],
}).state;
const scene = buildScene(state, [400, 400]);

test('a directional light\'s handle is HANDLE_RADIUS along its direction; a point light\'s at its position', () => {
  const [sun, lamp] = lightHandles(scene, state.lights);
  assert.equal(sun.index, 0);
  assert.equal(lamp.index, 2, 'the disabled light has no handle; the index is the light\'s in state.lights');
  const V = scene.viewMatrix;
  const toEye = (p, w) => [0, 1, 2].map((r) => V[r] * p[0] + V[4 + r] * p[1] + V[8 + r] * p[2] + w * V[12 + r]);
  close(sun.eye, toEye(unit([1, 1, 1]).map((v) => v * HANDLE_RADIUS), 1), 1e-6, 'sun');
  close(lamp.eye, toEye([-1, 0.5, 2], 1), 1e-6, 'lamp');
  assert.deepEqual(lamp.color, [1, 0, 0]);
  assert.deepEqual(eyeToPixel(scene, [0, 0, -1]), [200, 200], 'the line of sight is the centre');
});

test('dragging a directional handle to where another direction\'s handle would be turns the light to it', () => {
  const [sun] = lightHandles(scene, state.lights);
  for (const target of [[0, 1, 0.2], [-0.6, 0.3, 1], [0.5, -0.5, 1]]) {
    const there = lightHandles(buildScene(validate({ ...state, lights: [{ position: target }] }).state, [400, 400]))[0];
    const moved = dragLight(scene, sun, there.pixel, [1, 1, 1]);
    close(moved, unit(target).map((v) => v * Math.sqrt(3)), 1e-6, `toward ${target}`);
  }
});

test('a handle grabbed behind the object stays on the sphere\'s far side', () => {
  const behind = validate({ lights: [{ position: [0.2, 0.3, -1] }] }).state;
  const back = buildScene(behind, [400, 400]);
  const [handle] = lightHandles(back);
  const moved = dragLight(back, handle, [handle.pixel[0] + 10, handle.pixel[1]], [0.2, 0.3, -1]);
  assert.ok(moved[2] < 0, `still behind: ${moved}`);
});

test('a point light dragged by (dx, dy) pixels moves in the plane facing the camera', () => {
  const base = validate({ lights: [{ type: 'point', position: [0.5, 0.5, 1] }] }).state; // camera on +z at 4
  const front = buildScene(base, [400, 400]);
  const [lamp] = lightHandles(front);
  const moved = dragLight(front, lamp, [lamp.pixel[0] + 40, lamp.pixel[1] - 20], [0.5, 0.5, 1]);
  // At depth 3, one pixel is 2·3·tan(22.5°)/400 units.
  const perPixel = (2 * 3 * Math.tan(Math.PI / 8)) / 400;
  close(moved, [0.5 + 40 * perPixel, 0.5 + 20 * perPixel, 1], 1e-6, 'in the plane z = 1');
});

test('a press within GRAB_PIXELS of a handle grabs it, the nearest first', () => {
  const handles = lightHandles(scene, state.lights);
  const [x, y] = handles[1].pixel;
  assert.equal(handleAt(handles, [x + 6, y + 6])?.index, 2);
  assert.equal(handleAt(handles, [x + 12, y]), null);
  assert.equal(handleAt(handles, [x + 12, y], 2)?.index, 2, 'the distance is in CSS pixels');
  assert.equal(handleAt(handles, [x + 20, y], 1, TOUCH_GRAB_PIXELS)?.index, 2, 'a finger grabs from farther');
  assert.equal(handleAt(handles, [x + 23, y], 1, TOUCH_GRAB_PIXELS), null);
});

test('the arrow ends at its handle and the disc is round about its light', () => {
  const handles = lightHandles(scene, state.lights);
  const segments = handleSegments(scene, handles);
  assert.equal(segments.length, 3 + 14);
  close(segments[0].to, handles[0].eye, 1e-12, 'the shaft ends at the handle');
  const radii = segments.slice(3, 15).map((s) => Math.hypot(s.from[0] - handles[1].eye[0], s.from[1] - handles[1].eye[1]));
  radii.forEach((r) => assert.ok(Math.abs(r - radii[0]) < 1e-12));
});
