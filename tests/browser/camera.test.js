// The camera and the lights on the canvas: drag to orbit, wheel and pinch to zoom, reset, the keys, a
// click that still inspects; the lights' handles drawn where their lights project, and dragged.
// Real input throughout (puppeteer's mouse and keyboard, Chromium's touch events through CDP), and
// every picture after a gesture held to the float64 reference renderer.
import { after, before, beforeEach, test } from 'node:test';
import assert from 'node:assert/strict';
import { DEGREES_PER_PIXEL, WHEEL_PIXELS_PER_DOUBLING } from '../../src/app/orbit.js';
import { lightHandles } from '../../src/scene/light-handles.js';
import { presetState } from '../../src/scene/presets.js';
import { validate } from '../../src/scene/state.js';
import { compareWithReference, readCanvasPixels, startSession } from './harness.js';
import { compareCanvas, describeResult, letGoOfPixel, openTarget } from './oracle.js';

const SIZE = 256;
let session;
let target;
let page;
/** The canvas' top-left corner in CSS pixels (one CSS pixel is one buffer pixel at ?size and ratio 1). */
let origin;
before(async () => {
  session = await startSession();
  target = await openTarget(session.browser, session.url, SIZE);
  ({ page } = target);
  origin = await page.evaluate(() => {
    const { left, top } = document.getElementById('view').getBoundingClientRect();
    return [left, top];
  });
});
after(async () => { await session?.close(); });
beforeEach(async () => {
  // Let go of a pixel an earlier test inspected (its arrows would be in the picture), then the lecture.
  await letGoOfPixel(page);
  await page.evaluate((s) => window.demo.set(s), presetState('lecture'));
});

const state = () => page.evaluate(() => window.demo.get());
const settled = () => page.evaluate(() => window.demo.settled());
const at = (x, y) => [origin[0] + x, origin[1] + y];

/** A mouse drag from canvas pixel a to canvas pixel b, in several moves. */
async function drag([ax, ay], [bx, by]) {
  await page.mouse.move(...at(ax, ay));
  await page.mouse.down();
  await page.mouse.move(...at(bx, by), { steps: 6 });
  await page.mouse.up();
  await settled();
}

/** Touch points through CDP (several fingers at once), in canvas pixels. */
let client;
async function touch(type, points) {
  client ??= await page.createCDPSession();
  await client.send('Input.dispatchTouchEvent', {
    type, touchPoints: points.map(([x, y], id) => ({ x: origin[0] + x, y: origin[1] + y, id })),
  });
}

async function assertMatchesReference(name) {
  const result = await compareCanvas(target, name);
  assert.ok(result.ok, `${name}: ${describeResult(result)}`);
}

test('a drag orbits by DEGREES_PER_PIXEL per pixel, and the picture is the reference\'s for the new camera', async () => {
  await page.evaluate(() => window.demo.set({ mesh: { kind: 'torus' } }));
  await drag([128, 128], [168, 108]);
  const { camera } = await state();
  assert.deepEqual(camera, { yaw: -40 * DEGREES_PER_PIXEL, pitch: -20 * DEGREES_PER_PIXEL, distance: 4 });
  assert.equal(await page.evaluate(() => window.demo.inspected()), null, 'a drag is not a click: nothing inspected');
  // The page writes the URL a few times a second: ask for it now, then wait for it.
  await page.evaluate(() => window.dispatchEvent(new Event('pagehide')));
  await page.waitForFunction(() => /camera/.test(location.hash));
  await assertMatchesReference('camera-drag');
});

test('a click without a drag (or with a jiggle under 4 px) still inspects the pixel, and leaves the camera', async () => {
  // At a pixel's centre, wherever the canvas' top-left corner falls.
  await page.mouse.click(...at(100.5, 90.5));
  await settled();
  assert.deepEqual((await page.evaluate(() => window.demo.inspected())).pixel, [100, 90]);
  await drag([60.5, 70.5], [62.5, 72.5]);
  assert.deepEqual((await page.evaluate(() => window.demo.inspected())).pixel, [62, 72], 'the pixel it was let go on');
  assert.deepEqual((await state()).camera, { yaw: 0, pitch: 0, distance: 4 });
});

test('the wheel moves the eye out and in, within 1.5 to 20, and the picture follows', async () => {
  await page.mouse.move(...at(128, 128));
  await page.mouse.wheel({ deltaY: WHEEL_PIXELS_PER_DOUBLING / 2 });
  await page.waitForFunction(() => window.demo.get().camera.distance !== 4);
  await settled();
  assert.equal((await state()).camera.distance, 5.66, '4·√2, at the distance slider\'s 0.01');
  await assertMatchesReference('camera-wheel');
  for (let i = 0; i < 6; i++) await page.mouse.wheel({ deltaY: 1e7 });
  await page.waitForFunction(() => window.demo.get().camera.distance === 20);
  for (let i = 0; i < 8; i++) await page.mouse.wheel({ deltaY: -1e7 });
  await page.waitForFunction(() => window.demo.get().camera.distance === 1.5);
  await settled();
  assert.deepEqual(await page.evaluate(() => window.demo.messages()), []);
});

test('double-click and the Reset view button put the camera back where the step\'s preset has it', async () => {
  await page.evaluate(() => window.demo.set({ camera: { yaw: 33, pitch: -12, distance: 7 } }));
  await page.mouse.click(...at(128, 128), { clickCount: 2 });
  await page.waitForFunction(() => window.demo.get().camera.distance === 4);
  assert.deepEqual((await state()).camera, { yaw: 0, pitch: 0, distance: 4 });
  // The eye-coordinates step has its own camera: reset goes back to that one.
  await page.evaluate(() => { location.hash = '#preset=eye-coordinates'; });
  await page.waitForFunction(() => window.demo.get().camera.yaw === 50);
  await page.evaluate(() => window.demo.set({ camera: { yaw: -100, distance: 9 } }));
  await page.click('#reset-view');
  await page.waitForFunction(() => window.demo.get().camera.yaw === 50);
  assert.deepEqual((await state()).camera, presetState('eye-coordinates').camera);
  await page.evaluate(() => { location.hash = '#preset=lecture'; });
  await page.waitForFunction(() => window.demo.get().view.axes === false);
});

test('touch: one finger orbits, a tap inspects, two fingers pinch the distance', async () => {
  await touch('touchStart', [[128, 128]]);
  await touch('touchMove', [[148, 138]]);
  await touch('touchMove', [[108, 148]]);
  await touch('touchEnd', []);
  await settled();
  assert.deepEqual((await state()).camera, { yaw: 20 * DEGREES_PER_PIXEL, pitch: 20 * DEGREES_PER_PIXEL, distance: 4 });
  await page.evaluate(() => window.demo.set({ camera: { yaw: 0, pitch: 0 } }));
  await touch('touchStart', [[70.5, 80.5]]);
  await touch('touchEnd', []);
  await page.waitForFunction(() => window.demo.inspected()?.pixel[0] === 70);
  await letGoOfPixel(page); // its arrows would be in the picture compared below
  // Fingers from 40 px apart to 80 px apart: half the distance.
  await touch('touchStart', [[108, 128], [148, 128]]);
  await touch('touchMove', [[98, 128], [158, 128]]);
  await touch('touchMove', [[88, 128], [168, 128]]);
  await touch('touchEnd', []);
  await settled();
  assert.deepEqual((await state()).camera, { yaw: 0, pitch: 0, distance: 2 });
  await assertMatchesReference('camera-pinch');
});

test('a finger grabs a light\'s handle from farther than a mouse: 15 px off the point light, one finger moves it, not the camera', async () => {
  await page.evaluate((s) => window.demo.set(s), LIGHTS);
  const [, lamp] = await handles();
  const start = [lamp.pixel[0] + 15, lamp.pixel[1]];
  await touch('touchStart', [start]);
  await touch('touchMove', [[start[0] + 10, start[1] - 5]]);
  await touch('touchMove', [[start[0] + 20, start[1] - 10]]);
  await touch('touchEnd', []);
  await settled();
  const perPixel = (2 * 2.5 * Math.tan(Math.PI / 8)) / SIZE;
  const [, point] = (await state()).lights;
  const expected = [-0.6 + 20 * perPixel, -0.5 + 10 * perPixel, 1.5];
  // Kept at the position sliders' 0.01 (each expected value is more than 0.002 from a rounding boundary).
  assert.deepEqual(point.position, expected.map((v) => Number(v.toFixed(2))), `${point.position} against ${expected}`);
  assert.deepEqual((await state()).camera, LIGHTS.camera, 'the finger on the handle does not orbit');
  // The same press with a mouse is too far from the handle: it orbits.
  await page.evaluate((s) => window.demo.set(s), LIGHTS);
  await drag(start, [start[0] + 20, start[1] - 10]);
  assert.notDeepEqual((await state()).camera, LIGHTS.camera, 'a mouse 15 px away orbits');
  assert.deepEqual((await state()).lights[1].position, LIGHTS.lights[1].position);
  assert.deepEqual(target.errors, []);
});

test('keys on the focused canvas: D and W orbit, + and − zoom, 0 resets; the arrows still move the inspected pixel', async () => {
  await page.focus('#view');
  await page.keyboard.press('d');
  await page.keyboard.press('w');
  await page.keyboard.press('+');
  await settled();
  assert.deepEqual((await state()).camera, { yaw: -5, pitch: -5, distance: 3.2 });
  await page.keyboard.press('-');
  await page.keyboard.press('-');
  await settled();
  assert.equal((await state()).camera.distance, 5);
  await page.keyboard.press('0');
  await page.waitForFunction(() => window.demo.get().camera.distance === 4);
  assert.deepEqual((await state()).camera, { yaw: 0, pitch: 0, distance: 4 });
  const step = await page.evaluate(() => window.demo.get());
  await page.keyboard.press('Enter');
  await settled();
  const [x, y] = (await page.evaluate(() => window.demo.inspected())).pixel;
  await page.keyboard.press('ArrowRight');
  await settled();
  assert.deepEqual((await page.evaluate(() => window.demo.inspected())).pixel, [x + 1, y]);
  assert.deepEqual(await state(), step, 'ArrowRight on the canvas is the inspector\'s, not the tour\'s');
});

// Two lights in colours nothing else on the canvas has: a directional one in pure red and a point one in pure green.
const LIGHTS = validate({
  view: { lights: true },
  lights: [
    { position: [1, 1, 1], diffuse: [1, 0, 0] },
    { type: 'point', position: [-0.6, -0.5, 1.5], diffuse: [0, 1, 0], specular: [0, 0, 0] },
  ],
}).state;

/** The handles as light-handles.js places them for the scene the page drew. */
async function handles() {
  const [scene, current] = await page.evaluate(() => [window.demo.scene(), window.demo.get()]);
  return lightHandles(scene, current.lights);
}

/** How many pixels within `radius` of a pixel have exactly the colour. */
function count(png, [cx, cy], rgb, radius = 3) {
  let n = 0;
  for (let y = Math.round(cy) - radius; y <= Math.round(cy) + radius; y++) {
    for (let x = Math.round(cx) - radius; x <= Math.round(cx) + radius; x++) {
      const k = 4 * (y * png.width + x);
      if (rgb.every((v, c) => png.data[k + c] === v)) n++;
    }
  }
  return n;
}

test('each light\'s handle is drawn in its diffuse colour where the light projects, and only with view.lights', async () => {
  await page.evaluate((s) => window.demo.set(s), LIGHTS);
  const [sun, lamp] = await handles();
  const png = await readCanvasPixels(page);
  assert.ok(count(png, sun.pixel, [255, 0, 0]) >= 3, `red at the arrow's tip ${sun.pixel}`);
  assert.ok(count(png, lamp.pixel, [0, 255, 0]) >= 3, `green at the point light ${lamp.pixel}`);
  const result = compareWithReference('light-handles', png);
  assert.ok(result.ok, result.report);
  await page.evaluate(() => window.demo.set({ view: { lights: false } }));
  const hidden = await readCanvasPixels(page);
  assert.equal(count(hidden, sun.pixel, [255, 0, 0]) + count(hidden, lamp.pixel, [0, 255, 0]), 0);
});

test('dragging the directional handle turns the light toward the drag; the point light moves in the plane facing the camera; the sliders follow', async () => {
  await page.evaluate((s) => window.demo.set(s), LIGHTS);
  const [sun] = await handles();
  // Where the handle of a light toward (−0.3, 0.8, 1) would be: drag the handle there.
  const toward = [-0.3, 0.8, 1];
  const [there] = lightHandles(
    await page.evaluate((p) => window.demo.set({ lights: [{ position: p }, {}] }).then(() => window.demo.scene()), toward),
    [{ enabled: true }]);
  await page.evaluate((s) => window.demo.set(s), LIGHTS);
  await drag(sun.pixel, there.pixel);
  const [moved] = (await state()).lights;
  const length = Math.hypot(...toward);
  // A pixel's worth of the handle's place (the drag lands on whole CSS pixels): about 0.01 of the direction.
  moved.position.forEach((v, i) => assert.ok(Math.abs(v - (toward[i] / length) * Math.sqrt(3)) < 0.03, `${moved.position} toward ${toward}`));
  assert.deepEqual((await state()).camera, LIGHTS.camera, 'grabbing a handle does not orbit');
  const shown = await page.$$eval('[id^="light-0-position-"][id$="-value"]', (fields) => fields.map((f) => Number(f.value)));
  assert.deepEqual(shown, moved.position.map((v) => Number(v.toFixed(2))));

  // The point light at depth 4 − 1.5 = 2.5: 20 px right and 10 px up move it by 20 and 10 pixels' worth.
  const [, lamp] = await handles();
  await drag(lamp.pixel, [lamp.pixel[0] + 20, lamp.pixel[1] - 10]);
  const perPixel = (2 * 2.5 * Math.tan(Math.PI / 8)) / SIZE;
  const [, point] = (await state()).lights;
  const expected = [-0.6 + 20 * perPixel, -0.5 + 10 * perPixel, 1.5];
  // Kept at the position sliders' 0.01 (each expected value is more than 0.002 from a rounding boundary).
  assert.deepEqual(point.position, expected.map((v) => Number(v.toFixed(2))), `${point.position} against ${expected}`);
  assert.equal(await page.$eval('#light-1-position-2-value', (f) => f.value), '1.50');
  assert.deepEqual(target.errors, []);
});
