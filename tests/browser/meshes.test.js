// The Utah teapot and an opened OBJ file on the page: each against the float64 reference renderer, the
// teapot's reference image and its mirror image, the file door's messages for bad files (the mesh before
// stays), drag and drop, and a 2 MB file that loads a chunk per frame.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { presetState } from '../../src/scene/presets.js';
import { validate } from '../../src/scene/state.js';
import { openFileMesh } from '../../src/scene/meshes.js';
import { parseObj } from '../../src/scene/obj.js';
import { CHUNK_CHARS } from '../../src/ui/mesh-file.js';
import { CUBE_OBJ, CUBE_OBJ_WITH_NORMALS } from '../support/obj-files.js';
import { OUTPUT_DIR, compareWithReference, readCanvasPixels, startSession } from './harness.js';
import { compareCanvas, describeResult, measureState, openTarget } from './oracle.js';

const FILES = path.join(OUTPUT_DIR, 'obj-files');
let session;
let target;
before(async () => {
  session = await startSession();
  target = await openTarget(session.browser, session.url, 512);
  mkdirSync(FILES, { recursive: true });
});
after(async () => { await session?.close(); });

const TEAPOT = validate({ mesh: { kind: 'teapot' }, transform: { rotate: [20, -35, 0] }, lights: [{ type: 'point', position: [2, 2, 3] }] }, presetState('lecture')).state;

test('the teapot matches the float64 reference, per fragment and per vertex', async () => {
  for (const shading of ['fragment', 'vertex']) {
    const result = await measureState(target, `meshes-teapot-${shading}`, { ...TEAPOT, shading });
    assert.ok(result.ok, `${shading}: ${describeResult(result)}`);
  }
  assert.deepEqual(target.errors, []);
});

test('the teapot\'s reference image', async () => {
  await target.page.evaluate((s) => window.demo.set(s), TEAPOT);
  const result = compareWithReference('teapot', await readCanvasPixels(target.page));
  assert.ok(result.ok, result.report);
});

test('the mirrored teapot (scale x = −1) differs visibly from the teapot, and matches the reference', async () => {
  await target.page.evaluate((s) => window.demo.set(s), TEAPOT);
  const plain = await readCanvasPixels(target.page);
  const mirrored = { ...TEAPOT, transform: { ...TEAPOT.transform, scale: [-1, 1, 1] } };
  const result = await measureState(target, 'meshes-teapot-mirrored', mirrored);
  assert.ok(result.ok, describeResult(result));
  const flipped = await readCanvasPixels(target.page);
  let differing = 0;
  for (let i = 0; i < plain.data.length; i += 4) {
    if (Math.abs(plain.data[i] - flipped.data[i]) + Math.abs(plain.data[i + 2] - flipped.data[i + 2]) > 24) differing++;
  }
  // The spout changes sides: a large share of the 512 × 512 picture.
  assert.ok(differing > 10000, `${differing} pixels differ`);
});

/** Writes an OBJ (or any bytes) to a file and opens it with the page's file input. */
async function upload(page, name, content) {
  const file = path.join(FILES, name);
  writeFileSync(file, content);
  await page.bringToFront();
  const input = await page.$('#mesh-file');
  await input.uploadFile(file);
}

/** Waits until a message names the file, then for the frame it asked for. */
async function messageFor(page, name) {
  await page.waitForFunction((n) => window.demo.messages().some((m) => m.includes(n)), {}, name);
  await page.evaluate(() => window.demo.settled());
  return (await page.evaluate(() => window.demo.messages())).find((m) => m.includes(name));
}

for (const [name, text] of [['cube-computed-normals.obj', CUBE_OBJ], ['cube-file-normals.obj', CUBE_OBJ_WITH_NORMALS]]) {
  test(`an opened OBJ file (${name}) matches the float64 reference`, async () => {
    await target.page.evaluate((s) => window.demo.set(s), { ...TEAPOT, mesh: { kind: 'sphere', segments: 64 } });
    await upload(target.page, name, text);
    const message = await messageFor(target.page, name);
    assert.match(message, /^file: opened .*: 12 triangles, .*an opened file is not in the link/);
    assert.equal((await target.page.evaluate(() => window.demo.get())).mesh.kind, 'file');
    // The reference renderer draws the same file's mesh, parsed here.
    const { mesh, extent } = parseObj(text);
    openFileMesh(mesh, extent);
    const result = await compareCanvas(target, `meshes-${name}`);
    assert.ok(result.ok, describeResult(result));
    // The link keeps the preset's own mesh.
    const hash = await target.page.evaluate(() => { window.dispatchEvent(new Event('pagehide')); return location.hash; });
    assert.doesNotMatch(decodeURIComponent(hash), /file/);
    assert.deepEqual(target.errors, []);
  });
}

const BAD_FILES = {
  'empty.obj': ['', /the file is empty/],
  'binary.obj': [Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0, 0, 0, 13]), /binary/],
  'letter.obj': ['Dear students,\nthe exam is on Monday.\n'.repeat(10), /not OBJ text/],
  'no-faces.obj': ['v 0 0 0\nv 1 0 0\nv 0 1 0\n', /no faces/],
  'out-of-range.obj': ['v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n', /vertex index 9 is out of range/],
  'nan.obj': ['v 0 0 0\nv NaN 0 0\nv 0 1 0\nf 1 2 3\n', /"NaN" is not a number/],
  'huge.obj': ['v 0 0 0\nv 1e300 0 0\nv 0 1 0\nf 1 2 3\n', /beyond ±/],
  'too-many.obj': [`v 0 0 0\nv 1 0 0\nv 0 1 0\n${'f 1 2 3\n'.repeat(500_001)}`, /more than 500,000 triangles/],
};
test('every bad file gets its message, and the mesh before it stays', async () => {
  await target.page.evaluate((s) => window.demo.set(s), TEAPOT);
  const before = await readCanvasPixels(target.page);
  for (const [name, [content, pattern]] of Object.entries(BAD_FILES)) {
    await upload(target.page, name, content);
    const message = await messageFor(target.page, name);
    assert.match(message, pattern, name);
    assert.match(message, /kept the current mesh$/, name);
    assert.equal((await target.page.evaluate(() => window.demo.get())).mesh.kind, 'teapot', name);
  }
  assert.deepEqual((await readCanvasPixels(target.page)).data, before.data, 'the picture is the teapot still');
  assert.deepEqual(target.errors, []);
});

test('a file dropped on the page opens; a PNG goes to the saved picture\'s handler, not the mesh\'s', async () => {
  const { page } = target;
  await page.evaluate((s) => window.demo.set(s), TEAPOT);
  // One drop at a time: each door's message replaces the one before.
  const drop = (text, name, type) => page.evaluate((t, n, ty) => {
    const data = new DataTransfer();
    data.items.add(new File([t], n, { type: ty }));
    const event = new DragEvent('drop', { dataTransfer: data, bubbles: true, cancelable: true });
    document.body.dispatchEvent(event);
    return event.defaultPrevented;
  }, text, name, type);
  assert.equal(await drop('\x89PNG', 'picture.png', 'image/png'), true, 'the PNG is handled (by src/ui/picture-file.js)');
  await page.waitForFunction(() => window.demo.messages().some((m) => m.startsWith('picture: ')));
  assert.equal((await page.evaluate(() => window.demo.get())).mesh.kind, 'teapot', 'a PNG is not a mesh');
  assert.equal(await drop(CUBE_OBJ, 'dropped.obj', ''), true);
  assert.match(await messageFor(page, 'dropped.obj'), /opened dropped\.obj: 12 triangles/);
  assert.equal((await page.evaluate(() => window.demo.get())).mesh.kind, 'file');
});

/** A wavy grid of n × n quads as triangles, without normals: about 2.1 MB for n = 175. */
function gridObj(n) {
  const lines = [];
  for (let i = 0; i <= n; i++) {
    for (let j = 0; j <= n; j++) lines.push(`v ${(i / n - 0.5).toFixed(6)} ${(0.1 * Math.sin(i / 9) * Math.cos(j / 7)).toFixed(6)} ${(j / n - 0.5).toFixed(6)}`);
  }
  for (let i = 0; i < n; i++) {
    for (let j = 0; j < n; j++) {
      const a = i * (n + 1) + j + 1;
      lines.push(`f ${a} ${a + 1} ${a + n + 2}`, `f ${a} ${a + n + 2} ${a + n + 1}`);
    }
  }
  return `${lines.join('\n')}\n`;
}

test('a 2 MB file loads a chunk per animation frame: the page draws frames all through the load', async () => {
  const { page } = target;
  const text = gridObj(175);
  assert.ok(text.length > 2e6, `${text.length} bytes`);
  // Frames from the file input's change event (the load starts) to the message that it is open.
  await page.evaluate(() => {
    window.framesDuringLoad = 0;
    const tick = () => { window.framesDuringLoad++; if (!window.demo.messages().some((m) => m.includes('big.obj'))) requestAnimationFrame(tick); };
    document.getElementById('mesh-file').addEventListener('change', () => requestAnimationFrame(tick), { capture: true, once: true });
  });
  await upload(page, 'big.obj', text);
  assert.match(await messageFor(page, 'big.obj'), /opened big\.obj: 61250 triangles/);
  const frames = await page.evaluate(() => window.framesDuringLoad);
  // One chunk of CHUNK_CHARS a frame: the parse spans as many frames as there are chunks.
  const chunks = Math.ceil(text.length / CHUNK_CHARS);
  assert.ok(frames >= chunks, `${frames} frames drawn during a load of ${chunks} chunks`);
  assert.deepEqual(target.errors, []);
});
