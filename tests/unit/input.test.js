import { test } from 'node:test';
import assert from 'node:assert/strict';
import { historyKey, pageKey } from '../../src/app/input.js';

const on = (tagName) => ({ tagName });

test('the tour keys: arrows and PageUp/PageDown step, P presents, K plays or pauses, Escape leaves', () => {
  for (const target of [null, on('BODY'), on('BUTTON'), on('SUMMARY')]) {
    assert.equal(pageKey({ key: 'ArrowRight' }, target), 'next');
    assert.equal(pageKey({ key: 'ArrowLeft' }, target), 'previous');
    assert.equal(pageKey({ key: 'PageDown' }, target), 'next');
    assert.equal(pageKey({ key: 'PageUp' }, target), 'previous');
    assert.equal(pageKey({ key: 'p' }, target), 'present');
    assert.equal(pageKey({ key: 'P' }, target), 'present');
    assert.equal(pageKey({ key: 'k' }, target), 'play');
    assert.equal(pageKey({ key: 'K' }, target), 'play');
    assert.equal(pageKey({ key: 'Escape' }, target), 'leave');
    assert.equal(pageKey({ key: 'x' }, target), null);
  }
});

test('N opens the presenter view, except where a typed n is a letter', () => {
  for (const target of [null, on('BODY'), on('BUTTON'), on('CANVAS')]) {
    assert.equal(pageKey({ key: 'n' }, target), 'presenter');
    assert.equal(pageKey({ key: 'N' }, target), 'presenter');
  }
  for (const target of [on('INPUT'), on('SELECT'), on('TEXTAREA'), { tagName: 'DIV', isContentEditable: true }]) {
    assert.equal(pageKey({ key: 'n' }, target), null, target.tagName);
  }
  assert.equal(pageKey({ key: 'n', ctrlKey: true }, null), null, 'Ctrl+N is a new window');
});

test('a focused slider, menu, canvas or text field keeps its own keys, and the browser its shortcuts', () => {
  for (const tag of ['INPUT', 'SELECT', 'CANVAS']) {
    assert.equal(pageKey({ key: 'ArrowRight' }, on(tag)), null, tag);
    assert.equal(pageKey({ key: 'ArrowLeft' }, on(tag)), null, tag);
  }
  assert.equal(pageKey({ key: 'PageDown' }, on('CANVAS')), 'next', 'a clicker works with the canvas focused');
  for (const tag of ['INPUT', 'SELECT']) {
    assert.equal(pageKey({ key: 'PageDown' }, on(tag)), null, tag);
    assert.equal(pageKey({ key: 'p' }, on(tag)), null, tag);
    assert.equal(pageKey({ key: 'k' }, on(tag)), null, `${tag}: a typed k is a k`);
  }
  assert.equal(pageKey({ key: 'p' }, on('TEXTAREA')), null);
  assert.equal(pageKey({ key: 'p' }, { tagName: 'DIV', isContentEditable: true }), null);
  assert.equal(pageKey({ key: 'ArrowLeft', altKey: true }, null), null, 'Alt+← is the browser\'s Back');
  assert.equal(pageKey({ key: 'p', ctrlKey: true }, null), null, 'Ctrl+P prints');
  assert.equal(pageKey({ key: 'p', metaKey: true }, null), null);
});

test('Ctrl+Z undoes, Ctrl+Shift+Z and Ctrl+Y redo, except in a text field, whose own undo edits the text', () => {
  const slider = { tagName: 'INPUT', type: 'range' };
  assert.equal(historyKey({ key: 'z', ctrlKey: true }, slider), 'undo');
  assert.equal(historyKey({ key: 'Z', ctrlKey: true, shiftKey: true }, null), 'redo');
  assert.equal(historyKey({ key: 'y', ctrlKey: true }, { tagName: 'BODY' }), 'redo');
  assert.equal(historyKey({ key: 'z', metaKey: true }, { tagName: 'BUTTON' }), 'undo', 'Cmd+Z on a Mac');
  assert.equal(historyKey({ key: 'z' }, null), null, 'a plain z');
  assert.equal(historyKey({ key: 'z', ctrlKey: true }, { tagName: 'INPUT', type: 'text' }), null, 'a number field');
  assert.equal(historyKey({ key: 'y', ctrlKey: true }, { tagName: 'TEXTAREA' }), null);
  assert.equal(pageKey({ key: 'z', ctrlKey: true }, null), null, 'not a tour key');
});

test('a clicker\'s PageUp/PageDown reach the tour from a slider or menu a pointer focused; one tabbed into keeps them', () => {
  for (const target of [{ tagName: 'INPUT', type: 'range' }, on('SELECT'), { tagName: 'INPUT', type: 'checkbox' }]) {
    assert.equal(pageKey({ key: 'PageDown' }, target, 'pointer'), 'next', target.tagName);
    assert.equal(pageKey({ key: 'PageUp' }, target, 'pointer'), 'previous', target.tagName);
    assert.equal(pageKey({ key: 'PageDown' }, target, 'keyboard'), null, `${target.tagName} reached by Tab`);
    assert.equal(pageKey({ key: 'PageDown' }, target), null, 'by the keyboard unless told');
    assert.equal(pageKey({ key: 'ArrowRight' }, target, 'pointer'), null, 'the arrows stay the control\'s');
  }
  assert.equal(pageKey({ key: 'PageDown' }, { tagName: 'INPUT', type: 'number' }, 'pointer'), null, 'a text field keeps its keys');
});

test('R resets the step, except where a typed r is the control\'s', () => {
  for (const target of [null, on('BODY'), on('BUTTON'), on('CANVAS')]) {
    assert.equal(pageKey({ key: 'r' }, target), 'reset');
    assert.equal(pageKey({ key: 'R' }, target), 'reset');
  }
  for (const tag of ['INPUT', 'SELECT', 'TEXTAREA']) assert.equal(pageKey({ key: 'r' }, on(tag), 'pointer'), null, tag);
  assert.equal(pageKey({ key: 'r', ctrlKey: true }, null), null, 'Ctrl+R reloads');
});

test('Q is the room\'s QR code, except in a field, where a q is a letter', () => {
  for (const target of [null, on('BODY'), on('BUTTON'), on('CANVAS')]) {
    assert.equal(pageKey({ key: 'q' }, target), 'qr');
    assert.equal(pageKey({ key: 'Q' }, target), 'qr');
  }
  for (const tag of ['INPUT', 'SELECT', 'TEXTAREA']) assert.equal(pageKey({ key: 'q' }, on(tag)), null, tag);
  assert.equal(pageKey({ key: 'q', ctrlKey: true }, null), null, 'Ctrl+Q is the browser\'s');
});
