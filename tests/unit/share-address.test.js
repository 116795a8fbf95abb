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
