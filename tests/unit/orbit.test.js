import { test } from 'node:test';
import assert from 'node:assert/strict';
import { DEGREES_PER_PIXEL, MAX_WHEEL_PIXELS, WHEEL_PIXELS_PER_DOUBLING, cameraKey, orbit, pinchZoom, wheelZoom, zoom } from '../../src/app/orbit.js';
import { pageKey } from '../../src/app/input.js';
import { validate } from '../../src/scene/state.js';

test('a drag right turns the object right (yaw falls), a drag down raises the eye (pitch rises)', () => {
  assert.deepEqual(orbit({ yaw: 10, pitch: 0 }, 40, 20), { yaw: 10 - 40 * DEGREES_PER_PIXEL, pitch: 20 * DEGREES_PER_PIXEL });
});

test('yaw wraps around, pitch stops at ±85°', () => {
  assert.equal(orbit({ yaw: 170, pitch: 0 }, -40, 0).yaw, -170);
  assert.equal(orbit({ yaw: -170, pitch: 0 }, 40, 0).yaw, 170);
  assert.equal(orbit({ yaw: 0, pitch: 80 }, 0, 1000).pitch, 85);
  assert.equal(orbit({ yaw: 0, pitch: -80 }, 0, -1000).pitch, -85);
});

test('a NaN drag moves nothing', () => {
  assert.deepEqual(orbit({ yaw: 5, pitch: 6 }, NaN, Infinity), { yaw: 5, pitch: 6 });
});

test('the wheel doubles the distance per WHEEL_PIXELS_PER_DOUBLING pixels, in lines and pages too', () => {
  assert.equal(wheelZoom(4, { deltaY: WHEEL_PIXELS_PER_DOUBLING / 2 }), 4 * Math.SQRT2);
  assert.equal(wheelZoom(4, { deltaY: -WHEEL_PIXELS_PER_DOUBLING / 4 }), 4 * 2 ** -0.25);
  assert.equal(wheelZoom(4, { deltaY: 5, deltaMode: 1 }), wheelZoom(4, { deltaY: 80 }));
});

test('a huge wheel delta moves one capped step, and the distance stays within 1.5 to 20', () => {
  assert.equal(wheelZoom(4, { deltaY: 1e9 }), 4 * 2 ** (MAX_WHEEL_PIXELS / WHEEL_PIXELS_PER_DOUBLING));
  assert.equal(wheelZoom(18, { deltaY: 1e9 }), 20);
  assert.equal(wheelZoom(1.6, { deltaY: -1e9 }), 1.5);
  assert.equal(wheelZoom(4, { deltaY: NaN }), 4);
  assert.equal(zoom(4, 0), 4);
  assert.equal(zoom(4, -2), 4);
});

test('fingers twice as far apart halve the distance', () => {
  assert.equal(pinchZoom(4, 100, 200), 2);
  assert.equal(pinchZoom(4, 100, 50), 8);
  assert.equal(pinchZoom(4, 0, 50), 4);
});

test('camera keys: W/A/S/D orbit, + and − zoom, 0 and Home reset; arrows and modified keys are not theirs', () => {
  const pixels = 5 / DEGREES_PER_PIXEL;
  assert.deepEqual(cameraKey({ key: 'a' }), { orbit: [-pixels, 0] });
  assert.deepEqual(cameraKey({ key: 'D' }), { orbit: [pixels, 0] });
  assert.deepEqual(cameraKey({ key: 'W', shiftKey: true }), { orbit: [0, -3 * pixels] });
  assert.deepEqual(cameraKey({ key: 's' }), { orbit: [0, pixels] });
  assert.ok(cameraKey({ key: '+' }).zoom < 1);
  assert.ok(cameraKey({ key: '-' }).zoom > 1);
  assert.deepEqual(cameraKey({ key: '0' }), { reset: true });
  assert.deepEqual(cameraKey({ key: 'Home' }), { reset: true });
  for (const key of ['ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown', 'Enter', ' ', 'p']) assert.equal(cameraKey({ key }), null, key);
  assert.equal(cameraKey({ key: 'd', ctrlKey: true }), null);
  // None of them is a tour key, so the tour keeps working with the canvas focused.
  for (const key of ['w', 'a', 's', 'd', '+', '-', '0', 'Home']) assert.equal(pageKey({ key }, { tagName: 'CANVAS' }), null, key);
});

test('a link with a NaN or out-of-range distance keeps or clamps it, with a message', () => {
  const nan = validate({ camera: { distance: NaN } });
  assert.equal(nan.state.camera.distance, 4);
  assert.match(nan.messages[0], /state\.camera\.distance: expected a number from 1\.5 to 20, got NaN; kept 4/);
  const far = validate({ camera: { distance: 1e6 } });
  assert.equal(far.state.camera.distance, 20);
  assert.match(far.messages[0], /clamped to 20/);
});
