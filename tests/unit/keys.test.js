// The page's keys without a page: key events are plain objects, and every door records what it is asked.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { createKeys } from '../../src/app/keys.js';

function fakePage({ presenting = false, practicing = false, camera = ['w'] } = {}) {
  const log = [];
  const keys = createKeys({
    cameraKey: (event) => { if (!camera.includes(event.key)) return false; log.push(`camera ${event.key}`); return true; },
    inspector: { clear: () => log.push('inspector clear'), move: (dx, dy) => log.push(`inspector ${dx},${dy}`) },
    tour: { go: (step) => log.push(`tour ${step}`), reset: () => log.push('tour reset') },
    presenting: () => presenting,
    present: () => log.push('present'),
    qr: () => log.push('qr'),
    leave: () => log.push('leave'),
    play: () => log.push('play'),
    undo: () => log.push('undo'),
    redo: () => log.push('redo'),
    practicing: () => practicing,
  });
  /** A keydown; returns whether it was default-prevented. */
  const press = (key, { focused = null, onPicture = false, prevented = false, ...mods } = {}) => {
    const event = {
      key, shiftKey: false, ctrlKey: false, altKey: false, metaKey: false, ...mods,
      defaultPrevented: prevented, preventDefault() { this.defaultPrevented = true; },
    };
    keys.keyDown(event, focused, onPicture);
    return event.defaultPrevented;
  };
  return { keys, log, press };
}

const CANVAS = { tagName: 'CANVAS' };
const SLIDER = { tagName: 'INPUT', type: 'range' };

test('each page key does its one thing, and is the page\'s (default-prevented)', () => {
  const page = fakePage();
  for (const key of ['ArrowRight', 'PageDown', 'ArrowLeft', 'PageUp', 'r', 'p', 'k']) assert.equal(page.press(key), true, key);
  assert.equal(page.press('z', { ctrlKey: true }), true);
  assert.equal(page.press('Z', { ctrlKey: true, shiftKey: true }), true);
  assert.equal(page.press('y', { metaKey: true }), true);
  assert.deepEqual(page.log, ['tour 1', 'tour 1', 'tour -1', 'tour -1', 'tour reset', 'present', 'play', 'undo', 'redo', 'redo']);
  assert.equal(page.press('x'), false, 'not a page key');
  assert.equal(page.press('Escape'), false, 'Escape leaves only presentation mode');
  assert.equal(fakePage({ presenting: true }).press('Escape'), true);
});

test('the picture\'s keys come first: the camera, then the inspected pixel; Escape lets the pixel go unless presenting', () => {
  const page = fakePage();
  assert.equal(page.press('w', { focused: CANVAS, onPicture: true }), true);
  page.press('ArrowLeft', { focused: CANVAS, onPicture: true, shiftKey: true });
  page.press('Enter', { focused: CANVAS, onPicture: true });
  page.press('Escape', { focused: CANVAS, onPicture: true });
  page.press('PageDown', { focused: CANVAS, onPicture: true });
  assert.deepEqual(page.log, ['camera w', 'inspector -10,0', 'inspector 0,0', 'inspector clear', 'tour 1']);
  const presenting = fakePage({ presenting: true });
  presenting.press('Escape', { focused: CANVAS, onPicture: true });
  assert.deepEqual(presenting.log, ['leave'], 'in presentation mode Escape on the picture leaves');
  const elsewhere = fakePage();
  elsewhere.press('w');
  elsewhere.press('Enter');
  assert.deepEqual(elsewhere.log, [], 'the picture\'s keys only with the picture focused');
});

test('a key the focused element used, or any key while Practice is open, goes no further', () => {
  const page = fakePage();
  assert.equal(page.press('ArrowUp', { focused: { tagName: 'INPUT', type: 'number' }, prevented: true }), true);
  page.press('k', { prevented: true });
  page.press('z', { ctrlKey: true, prevented: true });
  assert.deepEqual(page.log, []);
  const practice = fakePage({ practicing: true });
  practice.press('ArrowRight');
  practice.press('z', { ctrlKey: true });
  assert.deepEqual(practice.log, []);
});

test('PageDown goes to a slider the keyboard reached, and to the tour when a pointer left the focus there', () => {
  const page = fakePage();
  page.keys.focusIn(); // Tab to the slider
  page.press('PageDown', { focused: SLIDER });
  assert.deepEqual(page.log, [], 'the slider\'s own key');
  page.keys.pointerDown(); // the slider dragged with a mouse
  page.keys.focusIn();
  page.press('PageDown', { focused: SLIDER });
  assert.deepEqual(page.log, ['tour 1'], 'the clicker\'s key is the tour\'s');
  page.keys.pointerDown(); // a finger orbits the picture; the slider keeps the focus
  page.press('PageDown', { focused: SLIDER });
  assert.deepEqual(page.log, ['tour 1', 'tour 1']);
  page.press('Tab', { focused: SLIDER });
  page.keys.focusIn(); // a key since the pointer: Tab reached the next slider
  page.press('PageDown', { focused: SLIDER });
  assert.deepEqual(page.log, ['tour 1', 'tour 1'], 'reached by the keyboard again');
});

test('Q opens or closes the room\'s QR code from anywhere but a field, in and out of presentation mode', () => {
  for (const presenting of [false, true]) {
    const page = fakePage({ presenting });
    assert.equal(page.press('q'), true);
    assert.equal(page.press('Q', { focused: { tagName: 'BUTTON' } }), true);
    assert.equal(page.press('q', { focused: { tagName: 'INPUT', type: 'url' } }), false, 'a q typed into the public address');
    assert.deepEqual(page.log, ['qr', 'qr']);
  }
  const practicing = fakePage({ practicing: true });
  practicing.press('q');
  assert.deepEqual(practicing.log, [], 'Practice keeps its keys');
});
