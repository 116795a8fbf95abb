// The scene's link in a PNG's iTXt chunk: CRC-32, where the chunk goes, the round trip, damaged files.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import zlib from 'node:zlib';
import { PNG } from 'pngjs';
import { LINK_KEYWORD, PngError, addTextChunk, crc32, readChunks, readTextChunk } from '../../src/core/png-link.js';

const png = () => new Uint8Array(PNG.sync.write(Object.assign(new PNG({ width: 2, height: 2 }), { data: Buffer.alloc(16, 200) })));
const LINK = 'http://localhost:5173/#preset=lecture&state={"material":{"shininess":10}}&note=n̂·ĥ';

test('crc32 matches the PNG spec and zlib', () => {
  assert.equal(crc32(new TextEncoder().encode('IEND')), 0xae426082);
  const bytes = new Uint8Array(1000).map((_, i) => (i * 37) & 0xff);
  assert.equal(crc32(bytes), zlib.crc32(bytes));
});

test('the link chunk goes just before IEND, with a CRC that checks', () => {
  const out = addTextChunk(png(), LINK);
  const types = readChunks(out).map((c) => c.type);
  assert.deepEqual(types.slice(-2), ['iTXt', 'IEND']);
  assert.equal(types[0], 'IHDR');
  // pngjs (an independent reader) still decodes the picture, and checks every CRC.
  assert.equal(PNG.sync.read(Buffer.from(out)).data[0], 200);
});

test('the link reads back, Unicode and all; a PNG without one reads null', () => {
  assert.equal(readTextChunk(addTextChunk(png(), LINK)), LINK);
  assert.equal(readTextChunk(png()), null);
  assert.equal(readTextChunk(addTextChunk(png(), 'other', 'Comment')), null, 'another keyword is not the link');
  assert.equal(readTextChunk(addTextChunk(png(), 'x', 'Comment'), 'Comment'), 'x');
  assert.equal(LINK_KEYWORD, 'phong-demo-link');
});

test('damaged files throw a PngError that says what is wrong', () => {
  const good = addTextChunk(png(), LINK);
  const flipped = good.slice();
  flipped[good.length - 20] ^= 0xff; // inside the iTXt text
  assert.throws(() => readTextChunk(flipped), (e) => e instanceof PngError && /CRC/.test(e.message) && e.kind === 'crc' && e.part === 'iTXt');
  assert.throws(() => readTextChunk(good.subarray(0, good.length - 5)), (e) => e instanceof PngError && /cut short/.test(e.message) && e.kind === 'short');
  assert.throws(() => readTextChunk(new TextEncoder().encode('v 0 0 0\nf 1 2 3\n')), (e) => e instanceof PngError && /not a PNG/.test(e.message) && e.kind === 'signature');
  assert.throws(() => readTextChunk(new Uint8Array(0)), PngError);
  assert.throws(() => addTextChunk(good.subarray(0, 30), LINK), PngError);
});
