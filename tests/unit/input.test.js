import { test } from 'node:test';
import assert from 'node:assert/strict';
import { pageKey } from '../../src/app/input.js';

const on = (tagName) => ({ tagName });

test('the tour keys: arrows and PageUp/PageDown step, P presents, Escape leaves', () => {
  for (const target of [null, on('BODY'), on('BUTTON'), on('SUMMARY')]) {
    assert.equal(pageKey({ key: 'ArrowRight' }, target), 'next');
    assert.equal(pageKey({ key: 'ArrowLeft' }, target), 'previous');
    assert.equal(pageKey({ key: 'PageDown' }, target), 'next');
    assert.equal(pageKey({ key: 'PageUp' }, target), 'previous');
    assert.equal(pageKey({ key: 'p' }, target), 'present');
    assert.equal(pageKey({ key: 'P' }, target), 'present');
    assert.equal(pageKey({ key: 'Escape' }, target), 'leave');
    assert.equal(pageKey({ key: 'x' }, target), null);
  }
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
  }
  assert.equal(pageKey({ key: 'p' }, on('TEXTAREA')), null);
  assert.equal(pageKey({ key: 'p' }, { tagName: 'DIV', isContentEditable: true }), null);
  assert.equal(pageKey({ key: 'ArrowLeft', altKey: true }, null), null, 'Alt+← is the browser\'s Back');
  assert.equal(pageKey({ key: 'p', ctrlKey: true }, null), null, 'Ctrl+P prints');
  assert.equal(pageKey({ key: 'p', metaKey: true }, null), null);
});
