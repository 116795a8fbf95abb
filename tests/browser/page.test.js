// The page as a browser sees it: the window.demo hook, rendering on demand, bad input, shader
// errors, a missing WebGL2, shareable links and the controls.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { beforeRenderWorker, expectShaderErrorBox, openPage, readCanvasPixels, screenshotCanvas, startSession } from './harness.js';

let session;
before(async () => { session = await startSession({ source: 'the shader-error test swaps shaders/phong.frag, which the build inlines' }); });
after(async () => { await session?.close(); });

const at = (hash = '') => `${session.url}?size=512${hash}`;
const stateHash = (patch) => `#${new URLSearchParams({ state: JSON.stringify(patch) })}`;
const pixel = (png, x, y) => Array.from(png.data.subarray((y * png.width + x) * 4, (y * png.width + x) * 4 + 4));
const BACKGROUND = [102, 102, 102, 255]; // scene.js BACKGROUND, 0.4, in 8 bits

/** Waits for n animation frames inside the page. */
const animationFrames = (page, n) => page.evaluate((n) => new Promise((resolve) => {
  let left = n;
  const step = () => (--left > 0 ? requestAnimationFrame(step) : resolve());
  requestAnimationFrame(step);
}), n);

async function withPage(url, fn, options) {
  const opened = await openPage(session.browser, url, options);
  try {
    return await fn(opened.page, opened.errors);
  } finally {
    await opened.page.close();
  }
}

test('the canvas screenshot equals gl.readPixels of the drawing buffer', () => withPage(at('#preset=two-lights'), async (page) => {
  const shot = await screenshotCanvas(page);
  const read = await readCanvasPixels(page);
  assert.equal(shot.width, 512);
  assert.equal(shot.height, 512);
  assert.deepEqual([read.width, read.height], [512, 512]);
  let differing = 0;
  for (let i = 0; i < shot.data.length; i++) if (shot.data[i] !== read.data[i]) differing++;
  assert.equal(differing, 0, 'the screenshot is the drawing buffer, byte for byte');
}));

test('window.demo: get() is a copy, set() draws and resolves after the frame, scene() has eye-space lights', () => withPage(at(), async (page, errors) => {
  const result = await page.evaluate(async () => {
    const copy = window.demo.get();
    copy.material.shininess = 999;
    const untouched = window.demo.get().material.shininess;
    const before = window.demo.stats().frames;
    const { messages } = await window.demo.set({ lights: [{ type: 'point', position: [1, 2, 3] }], material: { shininess: 10 } });
    return { untouched, messages, framesDrawn: window.demo.stats().frames - before, scene: window.demo.scene(), state: window.demo.get() };
  });
  assert.equal(result.untouched, 64);
  assert.deepEqual(result.messages, []);
  assert.equal(result.framesDrawn, 1);
  assert.equal(result.state.material.shininess, 10);
  const { scene } = result;
  assert.deepEqual(scene.viewport, [512, 512]);
  assert.equal(scene.projection.length, 16);
  assert.equal(scene.objects[0].modelView.length, 16);
  assert.equal(scene.objects[0].normalMatrix.length, 9);
  assert.deepEqual(scene.lights[0].positionEye, [1, 2, -1, 1], 'world (1, 2, 3) is eye (1, 2, -1) with the eye at z = 4');
  assert.equal(scene.lights[0].type, 'point');
  assert.deepEqual(scene.objects[0].mesh, { kind: 'sphere', segments: 64 });
  assert.equal(scene.shading, 'fragment');
  assert.deepEqual(scene.terms, { ambient: true, diffuse: true, specular: true });
  assert.ok(Array.isArray(scene.globalAmbient) && scene.material.shininess === 10);
  assert.deepEqual(errors, []);
}));

test('an idle page draws nothing, and a burst of changes draws one frame', () => withPage(at(), async (page) => {
  const idle = await page.evaluate(() => window.demo.stats().frames);
  await animationFrames(page, 10);
  assert.equal(await page.evaluate(() => window.demo.stats().frames), idle, 'no frames while nothing changes');
  const burst = await page.evaluate(async () => {
    const before = window.demo.stats().frames;
    await Promise.all([1, 2, 4, 8, 16].map((s) => window.demo.set({ material: { shininess: s } })));
    return { drawn: window.demo.stats().frames - before, shininess: window.demo.get().material.shininess };
  });
  assert.deepEqual(burst, { drawn: 1, shininess: 16 });
}));

test('a bad URL names each bad field, falls back, and still draws the scene', () => withPage(at(stateHash({
  material: { shininess: 'shiny', diffuse: [0.5, null, 2] },
  mesh: { kind: 'dodecahedron' },
  '<img src=x onerror=window.pwned=1>': 1,
})), async (page, errors) => {
  const messages = await page.evaluate(() => window.demo.messages());
  const text = messages.join('\n');
  assert.match(text, /state\.material\.shininess: expected a number/);
  assert.match(text, /state\.material\.diffuse\[1\]/);
  assert.match(text, /state\.material\.diffuse\[2\]: 2 is outside 0 to 1; clamped to 1/);
  assert.match(text, /state\.mesh\.kind: expected one of sphere, cube, torus, letter-f, teapot, file/);
  assert.match(text, /unknown field '<img src=x onerror/);
  const visible = await page.$eval('#messages', (el) => !el.hidden && el.getBoundingClientRect().height > 0);
  assert.ok(visible, 'the messages are on the page');
  assert.equal(await page.evaluate(() => document.querySelectorAll('#messages img').length), 0, 'nothing from the URL becomes HTML');
  assert.equal(await page.evaluate(() => window.pwned), undefined);
  const state = await page.evaluate(() => window.demo.get());
  assert.equal(state.material.shininess, 64);
  assert.deepEqual(state.material.diffuse, [0.5, 0.35, 1]);
  const shot = await screenshotCanvas(page);
  assert.notDeepEqual(pixel(shot, 256, 256), BACKGROUND, 'the sphere is drawn');
  assert.deepEqual(errors, []);
}));

test('?lang=de: the messages list says what is wrong with a link in German', async () => {
  await withPage(`${session.url}?size=512&lang=de#preset=teapot&colour=1`, async (page, errors) => {
    const shown = await page.$$eval('#messages li', (items) => items.map((li) => li.textContent));
    assert.ok(shown.includes('URL: Unbekannter Parameter „colour“ ignoriert'), shown.join(' | '));
    assert.ok(shown.some((text) => text.startsWith('URL: preset: unbekanntes Preset „teapot“; „lecture“ wurde geladen')), shown.join(' | '));
    assert.equal(await page.evaluate(() => document.documentElement.lang), 'de');
    assert.deepEqual(errors, []);
  });
});

test('an unknown preset and an oversized hash fall back to the lecture scene with a message', async () => {
  await withPage(at('#preset=teapot'), async (page) => {
    assert.match((await page.evaluate(() => window.demo.messages())).join('\n'), /unknown preset "teapot"/);
    assert.equal((await page.evaluate(() => window.demo.get())).mesh.kind, 'sphere');
  });
  await withPage(at(`#state=${'9'.repeat(20000)}`), async (page) => {
    assert.match((await page.evaluate(() => window.demo.messages())).join('\n'), /over the limit of 16384/);
    assert.notDeepEqual(pixel(await screenshotCanvas(page), 256, 256), BACKGROUND);
  });
});

test('window.demo.set() with NaN, Infinity and wrong types keeps a finite scene and says why', () => withPage(at(), async (page) => {
  const { messages, scene } = await page.evaluate(async () => {
    const result = await window.demo.set({ transform: { scale: [NaN, Infinity, -Infinity] }, lights: 'all', shading: null });
    return { messages: result.messages, scene: window.demo.scene() };
  });
  assert.equal(messages.length, 5);
  for (const m of scene.objects[0].modelView.concat(scene.objects[0].normalMatrix)) assert.ok(Number.isFinite(m));
  assert.deepEqual(await page.evaluate(() => window.demo.messages()), messages, 'shown on the page too');
}));

test('a shader that fails to compile shows its name and the log with line numbers', () => withPage(`${session.sourceUrl}?size=512`, async (page) => {
  await expectShaderErrorBox(page);
}, {
  wait: false,
  before: async (page) => {
    // The page's own canvas: the dev server's modules a worker imports are fetched by the worker, which the
    // interception below may miss (render-worker.test.js breaks a shader in the worker itself).
    await page.evaluateOnNewDocument(() => { delete window.OffscreenCanvas; });
    await page.setRequestInterception(true);
    page.on('request', (request) => {
      if (new URL(request.url()).pathname === '/shaders/phong.frag') {
        const broken = '#version 300 es\nprecision highp float;\nout vec4 c;\nvoid main() { c = undefined_function(); }\n';
        request.respond({ status: 200, contentType: 'text/javascript', body: `export default ${JSON.stringify(broken)};` });
      } else {
        request.continue();
      }
    });
  },
}));

test('without WebGL2 the page says so instead of showing a blank canvas', () => withPage(at(), async (page) => {
  await page.waitForSelector('#fatal:not([hidden])');
  const text = await page.$eval('#fatal', (el) => el.textContent);
  assert.match(text, /This page needs WebGL2/);
  assert.ok(await page.evaluate(() => document.querySelectorAll('#controls input').length > 20), 'the controls are still there');
}, {
  wait: false,
  // No WebGL2 anywhere: the render worker says so, and the page's canvas has none either.
  before: async (page) => {
    await beforeRenderWorker(page, null, 'postMessage({ type: \'noWebGL2\' });');
    await page.evaluateOnNewDocument(() => {
      const getContext = HTMLCanvasElement.prototype.getContext;
      HTMLCanvasElement.prototype.getContext = function (type, ...rest) {
        return type === 'webgl2' ? null : getContext.call(this, type, ...rest);
      };
    });
  },
}));

test('a link restores the exact scene: same state, same picture', async () => {
  const { href, state, shot } = await withPage(at('#preset=two-lights'), async (page) => {
    await page.evaluate(() => window.demo.set({ transform: { rotate: [10, 20, 30], scale: [1.2, 0.8, 1] }, shading: 'vertex', mesh: { kind: 'torus', segments: 40 } }));
    await page.waitForFunction(() => location.hash.includes('state=')); // the URL is written a few times a second
    return { href: page.url(), state: await page.evaluate(() => window.demo.get()), shot: await screenshotCanvas(page) };
  });
  assert.match(href, /#v=3&preset=two-lights&state=/, 'the preset and what differs from it');
  await withPage(href, async (page) => {
    assert.deepEqual(await page.evaluate(() => window.demo.get()), state);
    assert.deepEqual(await page.evaluate(() => window.demo.messages()), []);
    assert.ok((await screenshotCanvas(page)).data.equals(shot.data), 'the same pixels');
  });
});

test('editing the hash by hand loads the new scene', () => withPage(at(), async (page) => {
  const before = await page.evaluate(() => window.demo.stats().frames);
  await page.evaluate(() => { location.hash = '#preset=mirrored'; });
  await page.waitForFunction((n) => window.demo.stats().frames > n, {}, before);
  await page.evaluate(() => window.demo.settled()); // the caption shows after the frame
  assert.equal((await page.evaluate(() => window.demo.get())).mesh.kind, 'letter-f');
  assert.match(await page.$eval('#caption', (el) => el.textContent), /mirrors the letter F/);
}));

test('the controls drive the state: drag a slider, press keys, toggle a term, pick a preset', () => withPage(at(), async (page) => {
  // Drag the segments slider to its left end.
  const box = await (await page.$('#segments')).boundingBox();
  await page.mouse.move(box.x + box.width * 0.3, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x - 20, box.y + box.height / 2, { steps: 5 });
  await page.mouse.up();
  await page.evaluate(() => window.demo.settled());
  assert.equal((await page.evaluate(() => window.demo.scene())).objects[0].mesh.segments, 3);

  // Keyboard: shininess up by one step (log2 slider, 0.01 per step).
  await page.focus('#shininess');
  await page.keyboard.press('ArrowRight');
  await page.evaluate(() => window.demo.settled());
  const s = (await page.evaluate(() => window.demo.get())).material.shininess;
  assert.ok(Math.abs(s - Math.round(2 ** 6.01 * 100) / 100) < 1e-9, `shininess ${s}`);

  await page.click('#term-specular');
  await page.evaluate(() => window.demo.settled());
  assert.equal((await page.evaluate(() => window.demo.scene())).terms.specular, false);
  await page.waitForFunction(() => location.hash.includes('specular'));
  assert.match(page.url(), /#v=3&preset=lecture&state=/, 'the URL follows the state');

  await page.select('#preset', 'ambient-only');
  await page.evaluate(() => window.demo.settled());
  assert.equal((await page.evaluate(() => window.demo.get())).terms.diffuse, false);
  await page.waitForFunction(() => location.hash === '#v=3&preset=ambient-only');
  assert.match(page.url(), /#v=3&preset=ambient-only$/);
  // The controls show the new state.
  assert.equal(await page.$eval('#term-diffuse', (el) => el.checked), false);
  assert.equal(await page.$eval('#segments', (el) => el.value), '64');
}));

test('a control that gives an invalid value is clamped as the URL\'s is, and says so in the control\'s own words', async () => {
  // Through the URL: the messages validate() gives for these values.
  const tooBig = { mesh: { segments: 600 }, material: { shininess: 4096 }, lights: [{ position: [25, 1, 1] }] };
  const fromUrl = await withPage(at(stateHash(tooBig)), (page) => page.evaluate(() => window.demo.messages()));
  assert.equal(fromUrl.length, 3, fromUrl.join('\n'));
  const urlMessage = (field) => fromUrl.find((m) => m.startsWith(`URL: state.${field}:`))?.slice('URL: '.length);

  // Through the controls: each slider's max raised in the page, an out-of-range value, an input event.
  await withPage(at(), async (page, errors) => {
    const cases = [
      { id: '#segments', schemaMax: '512', max: '600', value: '600', field: 'mesh.segments', clamped: (s) => s.mesh.segments, limit: 512,
        words: 'segments: 600 is outside 3…512; set to 512' },
      { id: '#shininess', schemaMax: '11', max: '12', value: '12', field: 'material.shininess', clamped: (s) => s.material.shininess, limit: 2048, // log2: 2^12 = 4096
        words: 's (shininess): 4096 is outside 1…2048; set to 2048' },
      { id: '#light-0-position-0', schemaMax: '5', max: '30', value: '25', field: 'lights[0].position[0]', clamped: (s) => s.lights[0].position[0], limit: 20,
        words: 'light 1 position, x: 25 is outside −20…20; set to 20' },
    ];
    for (const { id, schemaMax, max, value, field, clamped, limit, words } of cases) {
      assert.equal(await page.$eval(id, (el) => el.max), schemaMax, `${id} ends at the schema's limit (a light's position at its reach, 5)`);
      const messages = await page.$eval(id, (el, max, value) => {
        el.max = max;
        el.value = value;
        el.dispatchEvent(new Event('input', { bubbles: true }));
        return window.demo.settled().then(() => window.demo.messages()); // shown after the frame
      }, max, value);
      // The URL names the field's path for a link's writer; the control says the same numbers in its words.
      assert.match(urlMessage(field), new RegExp(`is outside .*; clamped to ${limit}$`), `the URL named ${field}`);
      assert.deepEqual(messages, [words], id);
      assert.equal(clamped(await page.evaluate(() => window.demo.get())), limit, `${id} is clamped to the schema's limit`);
    }
    await page.evaluate(() => window.demo.settled());
    assert.equal((await page.evaluate(() => window.demo.scene())).objects[0].mesh.segments, 512, 'the clamped value is drawn');
    assert.deepEqual(errors, []);
  });
});

test('lights can be added up to 8 and removed', () => withPage(at(), async (page) => {
  // Each click rebuilds the lights list after its frame, which moves the button: wait for that (a
  // state, not a time) before the next click, as a person waits to see the new light.
  const settled = () => page.evaluate(() => window.demo.settled());
  for (let i = 0; i < 7; i++) {
    await page.click('xpath/.//button[text()="Add a light"]');
    await settled();
  }
  await page.evaluate(() => window.demo.settled());
  assert.equal((await page.evaluate(() => window.demo.get())).lights.length, 8);
  assert.equal(await page.$eval('xpath/.//button[text()="Add a light"]', (el) => el.disabled), true);
  assert.equal((await page.evaluate(() => window.demo.scene())).lights.length, 8);
  await page.click('xpath/.//summary[text()="Light 8"]'); // open its section, as a person would
  await page.click('[aria-label="Remove light 8"]');
  await settled();
  await page.click('#light-0-enabled');
  await page.evaluate(() => window.demo.settled());
  assert.equal((await page.evaluate(() => window.demo.get())).lights.length, 7);
  assert.equal((await page.evaluate(() => window.demo.scene())).lights.length, 6, 'disabled lights are not drawn');
}));
