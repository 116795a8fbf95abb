// Which address the room's QR code carries: the page's link without presentation mode, the public address
// with the scene on it where phones cannot reach the page, or why there is no code.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readPublicAddress, shareAddress, unreachable } from '../../src/app/share-address.js';

// As the page writes a state: JSON punctuation kept, quotes percent-encoded (src/scene/url.js encodeHash).
const HASH = '#v=3&preset=lecture&state={%22material%22:{%22shininess%22:12}}';

test('a phone opens the scene, not presentation mode: present goes, every other parameter and the hash stay as written', () => {
  const cases = [
    ['https://course.example/phong/?present#v=3&preset=diffuse-only', 'https://course.example/phong/#v=3&preset=diffuse-only'],
    ['https://course.example/phong/?present=&theme=light#step=3', 'https://course.example/phong/?theme=light#step=3'],
    ['https://course.example/phong/?theme=light&present&lecture=z:AbC-_d#x', 'https://course.example/phong/?theme=light&lecture=z:AbC-_d#x'],
    ['https://course.example/phong/?lecture=course%2Fweek1.json&present' + HASH, 'https://course.example/phong/?lecture=course%2Fweek1.json' + HASH],
    ['http://192.168.1.20:5173/index.html?size=512#preset=teapot', 'http://192.168.1.20:5173/index.html?size=512#preset=teapot'],
  ];
  for (const [link, expected] of cases) {
    const share = shareAddress(link, null);
    assert.equal(share.address, expected, link);
    assert.equal(share.from, 'page');
    assert.equal(share.reason, null);
    assert.deepEqual(share.notes, []);
  }
});

test('file:, localhost, 127.0.0.0/8, [::1], 0.0.0.0 and a bare host name are places phones cannot reach', () => {
  const places = {
    'file:///home/me/phong-lighting.html': /file:/,
    'http://localhost:5173/': /localhost, this computer's own address/,
    'http://app.localhost/': /app\.localhost/,
    'http://127.0.0.1:4173/': /127\.0\.0\.1/,
    'http://127.12.0.9/': /127\.12\.0\.9/,
    'http://[::1]:8080/': /\[::1\]/,
    'http://0.0.0.0:5173/': /0\.0\.0\.0, which no phone can open/,
    'http://teachbox:8000/': /"teachbox", a name without a dot/,
    'blob:https://course.example/123': /blob:/,
  };
  for (const [link, why] of Object.entries(places)) assert.match(unreachable(new URL(link)) ?? '', why, link);
  for (const link of ['https://course.example/', 'http://192.168.1.20:5173/', 'http://[2001:db8::1]/', 'http://10.0.0.7/', 'http://128.0.0.1/']) {
    assert.equal(unreachable(new URL(link)), null, link);
  }
});

test('from a place phones cannot reach and no public address: no code, and the reason says what to do', () => {
  const share = shareAddress(`file:///home/me/dist/phong-lighting.html?present${HASH}`, null);
  assert.equal(share.address, null);
  assert.equal(share.from, null);
  assert.equal(share.reason, 'This page runs from file: (a file on this computer); set the public address of the published page to get a code.');
  assert.match(shareAddress('http://localhost:5173/#preset=teapot', null).reason ?? '', /^This page runs from localhost, .*; set the public address/);
});

test('with a public address, the scene\'s query and hash are carried onto it, its own query and hash replaced', () => {
  const publicAddress = 'https://course.example/phong/index.html?old=1#old';
  const share = shareAddress(`file:///home/me/dist/phong-lighting.html?present&theme=dark${HASH}`, publicAddress);
  assert.equal(share.address, `https://course.example/phong/index.html?theme=dark${HASH}`);
  assert.equal(share.from, 'public');
  assert.equal(share.reason, null);
  assert.deepEqual(share.notes, [
    'This page runs from file: (a file on this computer): the code carries the public address, https://course.example/phong/index.html, with this scene on it.',
  ]);
  assert.equal(shareAddress('http://127.0.0.1:4173/?present#step=2', 'https://course.example/phong/').address, 'https://course.example/phong/#step=2');
  // A page phones reach is its own address, whatever public address is kept.
  assert.equal(shareAddress('https://mirror.example/p/#step=2', 'https://course.example/phong/').address, 'https://mirror.example/p/#step=2');
});

test('a draft lecture lives only in this browser: the code carries the scene alone, and says so', () => {
  const share = shareAddress(`https://course.example/phong/?present&lecture=draft&theme=light${HASH}`, null);
  assert.equal(share.address, `https://course.example/phong/?theme=light${HASH}`);
  assert.equal(share.sceneOnly, null, 'already the scene alone');
  assert.equal(share.notes.length, 1);
  assert.match(share.notes[0], /lives only in this browser: the code opens this scene alone, without the lecture/);
  const fromFile = shareAddress(`file:///x/phong-lighting.html?lecture=draft${HASH}`, 'https://course.example/phong/');
  assert.equal(fromFile.address, `https://course.example/phong/${HASH}`);
  assert.equal(fromFile.notes.length, 2);
});

test('a lecture that travels with the link has the scene alone as its shorter form', () => {
  const share = shareAddress(`https://course.example/phong/?lecture=z:QUJD&present&theme=light${HASH}`, null);
  assert.equal(share.address, `https://course.example/phong/?lecture=z:QUJD&theme=light${HASH}`);
  assert.equal(share.sceneOnly, `https://course.example/phong/?theme=light${HASH}`);
  assert.equal(shareAddress(`https://course.example/phong/${HASH}`, null).sceneOnly, null);
});

test('the public address: an http(s) URL of a place phones reach is kept; anything else is refused with a message', () => {
  assert.deepEqual(readPublicAddress('  https://course.example/phong/  '), { address: 'https://course.example/phong/', message: null });
  assert.deepEqual(readPublicAddress('http://course.example'), { address: 'http://course.example/', message: null });
  assert.deepEqual(readPublicAddress(''), { address: null, message: null }, 'empty forgets it');
  const refused = {
    'course.example/phong': /"course\.example\/phong" is not a web address; give the published page's, starting with https:\/\//,
    'ftp://course.example/phong/': /"ftp:\/\/course\.example\/phong\/" is a ftp: address, not a web page's/,
    'javascript:alert(1)': /is a javascript: address, not a web page's/,
    'file:///home/me/phong.html': /is a file: address/,
    'http://localhost:5173/': /phones cannot open "http:\/\/localhost:5173\/" \(it is localhost, this computer's own address\)/,
    'http://127.0.0.1/': /phones cannot open/,
  };
  for (const [typed, message] of Object.entries(refused)) {
    const read = readPublicAddress(typed);
    assert.equal(read.address, null, typed);
    assert.match(read.message ?? '', message, typed);
    assert.match(read.message ?? '', /^public address: /, typed);
  }
  assert.ok((readPublicAddress(`x${'y'.repeat(500)}`).message ?? '').length < 200, 'a long paste is shortened in the message');
});

// The code drawn from that address (src/ui/qr-code.js' pure parts, with the page's own encoder).
const { codeFor, codeSide, loadEncoder, modulePath } = await import('../../src/ui/qr-code.js');
const encode = await loadEncoder();

/** The modules an SVG path of `M x y h w v1 h-w z` rectangles covers, as rows of booleans. */
function painted(d, size) {
  const rows = Array.from({ length: size }, () => Array(size).fill(false));
  for (const [, x, y, w] of d.matchAll(/M(\d+) (\d+)h(\d+)v1h-\d+z/g)) {
    for (let i = 0; i < Number(w); i++) rows[Number(y)][Number(x) + i] = true;
  }
  return rows;
}

test('the code\'s path paints exactly the dark modules, inside a quiet zone of 4 white modules', () => {
  const matrix = encode('https://course.example/phong/#v=3&preset=diffuse-only');
  assert.equal(matrix.size, 4 * 2 + 17 + 4 * matrix.version, 'the symbol and its quiet zone');
  assert.deepEqual(painted(modulePath(matrix.data), matrix.size), matrix.data);
  for (let i = 0; i < matrix.size; i++) {
    for (const j of [0, 1, 2, 3, matrix.size - 4, matrix.size - 3, matrix.size - 2, matrix.size - 1]) {
      assert.equal(matrix.data[i][j] || matrix.data[j][i], false, `quiet zone at ${i}, ${j}`);
    }
  }
  assert.equal(matrix.data[4][4], true, 'the finder pattern starts after the quiet zone');
});

test('the code\'s side: whole device pixels per module, as many as the room holds, never none', () => {
  assert.deepEqual(codeSide(41, 1030, 1), { side: 1025, perModule: 25 });
  assert.deepEqual(codeSide(41, 1030, 2), { side: 1025, perModule: 50 }, '2060 device pixels: 50 a module');
  assert.deepEqual(codeSide(41, 1000, 1.5), { side: 984, perModule: 36 }, 'a fractional ratio: 1500 device pixels, 36 a module');
  assert.deepEqual(codeSide(57, 330, 1), { side: 285, perModule: 5 });
  assert.deepEqual(codeSide(57, 20, 1), { side: 57, perModule: 1 }, 'a window too small still gets a code');
});

test('a link too long for a code: the scene without its lecture, else the reason and the address to copy', () => {
  const scene = 'https://course.example/phong/#v=3&preset=teapot';
  const long = `https://course.example/phong/?lecture=z:${'A'.repeat(3000)}#v=3&preset=teapot`;
  const withLecture = codeFor({ address: long, reason: null, notes: [], sceneOnly: scene }, encode);
  assert.equal(withLecture.address, scene);
  assert.ok(withLecture.matrix);
  assert.deepEqual(withLecture.notes, ['The lecture makes the link too long for a code: the code opens this scene alone, without the lecture.']);
  const fits = codeFor({ address: scene, reason: null, notes: ['a note'], sceneOnly: null }, encode);
  assert.equal(fits.address, scene);
  assert.deepEqual(fits.notes, ['a note']);
  const tooLong = codeFor({ address: long, reason: null, notes: [], sceneOnly: null }, encode);
  assert.equal(tooLong.matrix, null);
  assert.equal(tooLong.address, long, 'still shown, to copy');
  assert.equal(tooLong.reason, `This link is too long for a QR code (${long.length} characters): copy it, or share a shorter scene.`);
  const none = codeFor({ address: null, reason: 'This page runs from file: …', notes: [], sceneOnly: null }, encode);
  assert.deepEqual(none, { matrix: null, address: null, notes: [], reason: 'This page runs from file: …' });
});
